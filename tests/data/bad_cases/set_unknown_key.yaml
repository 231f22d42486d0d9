# expect-key: gas.inlet_velocty
# args: info {case} --set gas.inlet_velocty=2
# expect-file: --set
particles:
  - {count: 10, diameter: 1.5e-3, length: 6e-3, density: 1395}
