# expect-key: particles
# args: run {case} --out {tmp}/out
particles: []
