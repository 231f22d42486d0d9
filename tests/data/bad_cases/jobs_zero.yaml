# expect-key: --jobs
# args: sweep {case} --jobs 0 --out {tmp}/out
# expect-file: -
particles:
  - {count: 10, diameter: 1.5e-3, length: 6e-3, density: 1395}
