# expect-key: HDF5
# args: run {case} --from {case} --out {tmp}/out
particles:
  - {count: 10, diameter: 1.5e-3, length: 6e-3, density: 1395}
