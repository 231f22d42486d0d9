# expect-key: gas.inlet_velocity
gas:
  inlet_velocity: fast
