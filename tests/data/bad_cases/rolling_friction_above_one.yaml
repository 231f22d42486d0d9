# expect-key: contact.rolling_friction_wall
particles:
  - {count: 10, diameter: 1.5e-3, length: 6e-3, density: 1395}
contact:
  rolling_friction_wall: 1.5
