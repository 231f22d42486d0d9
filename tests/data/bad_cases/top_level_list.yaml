# expect-key: (top level)
- gas
- particles
