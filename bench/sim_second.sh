#!/usr/bin/env bash
# Time for one simulated second of the small and large beds at 2.0 m/s on 2 threads: 0.02 s
# from the packed bed (t = 0), then (DEM steps per simulated second) x rods / the run's rod-steps
# per second, the steps per second from the run (1 / dem_step: 2e5 for the small bed, 66667 for
# the large one).
#   bench/sim_second.sh ROUNDS NAME=BIN:SOURCE_TREE ...
# SOURCE_TREE is the checkout whose cases/ BIN reads (an older build reads its own case files).
# BEDS="small large" by default; LARGE_STATE replaces the large packed bed (an older build may
# need a copy it can read, BENCHMARKS.md).
set -euo pipefail
root=$(cd "$(dirname "$0")/.." && pwd)
rounds=$1
shift
for ((round = 1; round <= rounds; ++round)); do
  for spec in "$@"; do
    name=${spec%%=*}
    rest=${spec#*=}
    bin=${rest%%:*}
    tree=${rest#*:}
    for bed in ${BEDS:-small large}; do
      state=$root/cases/packed/${bed}_bed_seed1.h5
      if [ "$bed" = large ] && [ -n "${LARGE_STATE:-}" ]; then state=$LARGE_STATE; fi
      out=$(mktemp -d)
      if ! "$bin" run "$tree/cases/${bed}_bed.yaml" --set initial_state="$state" \
        --set gas.inlet_velocity=2.0 --set time.end=0.02 --set output.snapshot_interval=1 \
        --set output.checkpoint_interval=1 --threads 2 --out "$out/run" > "$out/log" 2>&1; then
        echo "$name $bed FAILED: $(tail -1 "$out/log")"
        continue
      fi
      python3 - "$out/run/summary.json" "$name" "$bed" <<'PY'
import json, sys
d = json.load(open(sys.argv[1]))
p = d['performance']
rate = p['particle_steps_per_s']
share = p.get('gas_coupling_percent_of_loop')
steps_per_second = p['dem_steps'] / d['time_s']  # the run starts at t = 0
print(sys.argv[2], sys.argv[3], 'rod-steps/s %.3e' % rate,
      'simulated second %.0f s' % (steps_per_second * d['rods'] / rate),
      'gas+coupling %s %%' % (('%.1f' % share) if share is not None else '-'))
PY
      rm -rf "$out"
    done
  done
done
