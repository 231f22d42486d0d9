# expect-key: gas.wall_condition
particles:
  - {count: 10, diameter: 1.5e-3, length: 6e-3, density: 1395}
gas:
  wall_condition: periodic
