# expect-key: particles[0].lenght
particles:
  - {count: 10, diameter: 1.5e-3, lenght: 6e-3, density: 1395}
