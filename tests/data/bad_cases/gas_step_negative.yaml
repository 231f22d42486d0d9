# expect-key: time.gas_step
particles:
  - {count: 10, diameter: 1.5e-3, length: 6e-3, density: 1395}
time:
  gas_step: -1.0e-4
