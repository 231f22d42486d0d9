# expect-key: particles[0].length
particles:
  - {count: 10, diameter: 3e-3, length: 2e-3, density: 1395}
