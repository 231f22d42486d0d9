# expect-key: particles[].count
# args: run {case} --out {tmp}/out
particles:
  - {count: 0, diameter: 1.5e-3, length: 6e-3, density: 1395}
