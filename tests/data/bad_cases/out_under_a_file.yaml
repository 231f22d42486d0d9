# expect-key: --out
# args: pack {case} --out {case}/sub
# expect-file: {case}/sub
particles:
  - {count: 10, diameter: 1.5e-3, length: 6e-3, density: 1395}
