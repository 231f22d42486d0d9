# expect-key: particles[0]
particles: [10]
