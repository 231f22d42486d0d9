# expect-key: particles
domain:
  size: [0.01, 0.01, 0.01]
particles:
  - {count: 100000, diameter: 1.5e-3, length: 6e-3, density: 1395}
