# expect-key: contact.friction_particle
particles:
  - {count: 10, diameter: 1.5e-3, length: 6e-3, density: 1395}
contact:
  friction_particle: 11
