#!/usr/bin/env bash
# DEM-only speed of the settled small bed (8070 rods), the same bed 4 and 32 times side by side
# (32280 and 258240 rods) and the poured large bed (32448 rods, another case: dt 1.5e-5 s).
#   bench/dem_sizes.sh ROUNDS BIN...
# THREADS=1 by default. The tiled beds are made by the commands in cases/wide_bed.yaml:
#   tile_packed_bed cases/wide_bed.yaml cases/packed/small_bed_seed1.h5 32 1 2000 runs/wide_bed_packed.h5 2
#   tile_packed_bed <wide_bed.yaml with domain.size [0.4, 0.014, 1.0] and count 32280> \
#     cases/packed/small_bed_seed1.h5 4 1 2000 runs/quad_bed_packed.h5 2
# (WIDE_STATE, QUAD_STATE name others). One line per run: binary, bed, rod-steps/s, contacts
# and wall contacts per rod, CPU ns per contact-step (all threads; a touching pair or wall contact).
# Rounds alternate the binaries.
set -euo pipefail
cd "$(dirname "$0")/.."
rounds=$1
shift
wide=${WIDE_STATE:-runs/wide_bed_packed.h5}
quad=${QUAD_STATE:-runs/quad_bed_packed.h5}
beds=("small cases/small_bed.yaml --from cases/packed/small_bed_seed1.h5 --steps 3000"
      "quad cases/wide_bed.yaml --set domain.size=[0.4,0.014,1.0] --set particles.0.count=32280 --from $quad --steps 600"
      "large cases/large_bed.yaml --from cases/packed/large_bed_seed1.h5 --steps 600"
      "wide cases/wide_bed.yaml --from $wide --steps 100")
for ((round = 1; round <= rounds; ++round)); do
  for bin in "$@"; do
    for bed in "${beds[@]}"; do
      read -r name args <<< "$bed"
      # shellcheck disable=SC2086 # args holds several words
      "$bin" bench $args --threads "${THREADS:-1}" --json 2>/dev/null | tail -1 |
        python3 -c "
import json, sys
d = json.load(sys.stdin)
n, c, w = d['rods'], d['contacts_particle'], d['contacts_wall']
print('$bin $name %.3e %.3f %.3f %.1f' % (d['particle_steps_per_s'], c / n, w / n,
      1e9 * d['cpu_s'] / (d['steps'] * (c + w))))"
    done
  done
done
