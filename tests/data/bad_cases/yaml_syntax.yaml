# expect-key: line
gas: [inlet_velocity: 2.0
  cells: 3
