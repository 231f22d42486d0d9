# expect-key: particles.3.count
# args: info {case} --set particles.3.count=5
# expect-file: --set
particles:
  - {count: 10, diameter: 1.5e-3, length: 6e-3, density: 1395}
