# expect-key: particles
# args: pack {case} --out {tmp}/out
gas:
  inlet_velocity: 1.0
