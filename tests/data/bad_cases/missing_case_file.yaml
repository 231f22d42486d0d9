# expect-key: cannot open
# args: info {tmp}/no_such_case.yaml
# expect-file: {tmp}/no_such_case.yaml
particles:
  - {count: 10, diameter: 1.5e-3, length: 6e-3, density: 1395}
