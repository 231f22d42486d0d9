# expect-key: particles[0].count
particles:
  - {count: -5, diameter: 1.5e-3, length: 6e-3, density: 1395}
