# expect-key: coupling.torque_factor
particles:
  - {count: 10, diameter: 1.5e-3, length: 6e-3, density: 1395}
coupling:
  torque_factor: -1
