# expect-key: particles
particles: {count: 10, diameter: 1.5e-3, length: 6e-3}
