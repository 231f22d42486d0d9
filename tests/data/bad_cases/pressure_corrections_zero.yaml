# expect-key: gas.pressure_corrections
particles:
  - {count: 10, diameter: 1.5e-3, length: 6e-3, density: 1395}
gas:
  pressure_corrections: 0
