# expect-key: gas.inlet_velocity
# args: info {case} --set gas.inlet_velocity
# expect-file: --set
particles:
  - {count: 10, diameter: 1.5e-3, length: 6e-3, density: 1395}
