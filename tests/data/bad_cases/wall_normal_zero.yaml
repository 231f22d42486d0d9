# expect-key: walls.planes[0].normal
particles:
  - {count: 10, diameter: 1.5e-3, length: 6e-3, density: 1395}
walls:
  planes:
    - {point: [0, 0, 0.5], normal: [0, 0, 0]}
