# expect-key: guards.check_interval
particles:
  - {count: 10, diameter: 1.5e-3, length: 6e-3, density: 1395}
guards:
  check_interval: 0
