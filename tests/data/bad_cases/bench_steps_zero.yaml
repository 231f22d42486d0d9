# expect-key: --steps
# args: bench {case} --steps 0
# expect-file: -
particles:
  - {count: 10, diameter: 1.5e-3, length: 6e-3, density: 1395}
