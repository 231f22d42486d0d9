# expect-key: particles[0].length
domain:
  size: [0.1, 0.005, 1.0]
particles:
  - {count: 10, diameter: 1.5e-3, length: 6e-3, density: 1395}
