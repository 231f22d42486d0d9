#!/usr/bin/env bash
# DEM-only rod-steps/s of the settled small (8070), large (32448) and wide (258240) beds.
#   bench/dem_sizes.sh ROUNDS BIN...      (THREADS=1 by default; WIDE_STATE: the tiled wide bed,
#                                          made by the command in cases/wide_bed.yaml)
# One line per run: binary, bed, rod-steps/s. Rounds alternate the binaries.
set -euo pipefail
cd "$(dirname "$0")/.."
rounds=$1
shift
wide=${WIDE_STATE:-runs/wide_bed_packed.h5}
beds=("small cases/small_bed.yaml --from cases/packed/small_bed_seed1.h5 --steps 3000"
      "large cases/large_bed.yaml --from cases/packed/large_bed_seed1.h5 --steps 800"
      "wide cases/wide_bed.yaml --from $wide --steps 100")
for ((round = 1; round <= rounds; ++round)); do
  for bin in "$@"; do
    for bed in "${beds[@]}"; do
      read -r name args <<< "$bed"
      # shellcheck disable=SC2086 # args holds several words
      "$bin" bench $args --threads "${THREADS:-1}" --json 2>/dev/null | tail -1 |
        python3 -c "import json, sys; d = json.load(sys.stdin); print('$bin $name %.3e' % d['particle_steps_per_s'])"
    done
  done
done
