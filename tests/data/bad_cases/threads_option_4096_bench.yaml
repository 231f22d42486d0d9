# expect-key: --threads
# args: bench {case} --threads 4096 --steps 10
# expect-file: [0, 1024]
particles:
  - {count: 10, diameter: 1.5e-3, length: 6e-3, density: 1395}
