# expect-key: gas.cell_size
gas:
  cell_size: [0.03, 0.014, 0.01]
