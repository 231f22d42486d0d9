# expect-key: time.dem_step
particles:
  - {count: 10, diameter: 1.5e-3, length: 6e-3, density: 1395}
time:
  dem_step: 2.0e-5
  gas_step: 1.0e-4
