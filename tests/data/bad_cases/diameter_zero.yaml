# expect-key: particles[0].diameter
particles:
  - {count: 10, diameter: 0, length: 6e-3, density: 1395}
