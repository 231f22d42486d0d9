# expect-key: --threads
# args: pack {case} --threads -1 --out {tmp}/out
# expect-file: [0, 1024]
particles:
  - {count: 10, diameter: 1.5e-3, length: 6e-3, density: 1395}
