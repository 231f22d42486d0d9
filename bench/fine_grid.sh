#!/usr/bin/env bash
# The settled small bed on the 8x finer gas grid (24 x 6 x 240 = 34560 cells), coupled, at 1
# and 2 threads: rod-steps/s, the two pressure correctors and gas + coupling, ms per gas step.
#   bench/fine_grid.sh ROUNDS NAME=BIN[:PRESSURE_SOLVER] ...
set -euo pipefail
cd "$(dirname "$0")/.."
rounds=$1
shift
for ((round = 1; round <= rounds; ++round)); do
  for threads in 1 2; do
    for spec in "$@"; do
      name=${spec%%=*}
      rest=${spec#*=}
      bin=${rest%%:*}
      solver=""
      [[ $rest == *:* ]] && solver="--set gas.pressure_solver=${rest#*:}"
      # shellcheck disable=SC2086 # solver is empty or two words
      "$bin" bench cases/small_bed.yaml --from cases/packed/small_bed_seed1.h5 --coupled \
        --steps 800 --threads "$threads" --set "gas.cells=[24,6,240]" $solver 2>&1 |
        awk -v name="$name" -v t="$threads" '
          /^particle-steps\/s/ {rate = $2}
          /pressure correction/ {pc += $NF}
          /gas \+ coupling \(sum\)/ {gas = $NF}
          END {printf "%s threads %d rod-steps/s %s correctors %.1f gas+coupling %s ms\n", name, t, rate, pc, gas}'
    done
  done
done
