# expect-key: domain.size
domain:
  size: [0.1, 0.014]
