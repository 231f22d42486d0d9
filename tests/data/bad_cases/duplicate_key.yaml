# expect-key: gas.inlet_velocity
gas:
  inlet_velocity: 1.0
  inlet_velocity: 2.0
particles:
  - {count: 10, diameter: 1.5e-3, length: 6e-3, density: 1395}
