# expect-key: time.gas_step
time:
  dem_step: 5.0e-6
  gas_step: 1.23e-4
