# expect-key: gas.inlet_velocty
gas:
  inlet_velocty: 2.0
