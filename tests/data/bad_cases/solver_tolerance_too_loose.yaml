# expect-key: gas.solver_tolerance
particles:
  - {count: 10, diameter: 1.5e-3, length: 6e-3, density: 1395}
gas:
  solver_tolerance: 0.5
