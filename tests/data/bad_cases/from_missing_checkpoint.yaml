# expect-key: {tmp}/none.h5
# args: run {case} --from {tmp}/none.h5 --out {tmp}/out
# expect-file: -
particles:
  - {count: 10, diameter: 1.5e-3, length: 6e-3, density: 1395}
