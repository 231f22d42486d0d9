# expect-key: packing.dem_step
particles:
  - {count: 10, diameter: 1.5e-3, length: 6e-3, density: 1395}
packing:
  dem_step: 1.0e-4
