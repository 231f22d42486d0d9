# expect-key: particles[0].count
particles:
  - {count: 10, count: 20, diameter: 1.5e-3, length: 6e-3, density: 1395}
