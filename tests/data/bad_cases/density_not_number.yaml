# expect-key: particles[0].density
particles:
  - {count: 10, diameter: 1.5e-3, length: 6e-3, density: heavy}
