# expect-key: particles
particles: []
