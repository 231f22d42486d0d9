# expect-key: packing.insert_solids_fraction
particles:
  - {count: 10, diameter: 1.5e-3, length: 6e-3, density: 1395}
packing:
  insert_solids_fraction: 0.5
