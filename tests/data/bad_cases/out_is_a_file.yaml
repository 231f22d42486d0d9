# expect-key: --out
# args: run {case} --out {case}
# expect-file: not a folder
particles:
  - {count: 10, diameter: 1.5e-3, length: 6e-3, density: 1395}
