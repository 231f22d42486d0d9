# expect-key: gas.cell_size
particles:
  - {count: 10, diameter: 1.5e-3, length: 6e-3, density: 1395}
gas:
  cell_size: [-0.01, 0.01, 0.01]
