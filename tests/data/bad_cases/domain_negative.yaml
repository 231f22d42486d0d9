# expect-key: domain.size
particles:
  - {count: 10, diameter: 1.5e-3, length: 6e-3, density: 1395}
domain:
  size: [-0.1, 0.014, 1.0]
