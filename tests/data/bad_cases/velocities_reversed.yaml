# expect-key: --velocities
# args: sweep {case} --velocities 1.0:0.2:0.2 --out {tmp}/out
# expect-file: 1.0:0.2:0.2
particles:
  - {count: 10, diameter: 1.5e-3, length: 6e-3, density: 1395}
