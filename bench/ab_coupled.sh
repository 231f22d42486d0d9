#!/usr/bin/env bash
# A/B of the coupled step in one sitting: for ROUNDS rounds, at 1 and 2 threads, the DEM-only
# step (NEW) and the coupled step of OLD and NEW, on the settled small bed and, if BUBBLING (a
# checkpoint of a run at 2.0 m/s) is given, on the bubbling one. Prints one JSON line per run,
# prefixed by "round R BED BINARY tT"; summarise the medians of particle_steps_per_s and of
# performance.phases from these lines.
#   bench/ab_coupled.sh OLD_RODBED NEW_RODBED [ROUNDS] [BUBBLING.h5] > ab.log
set -u
OLD=$1 NEW=$2 ROUNDS=${3:-5} BUBBLING=${4:-}
cd "$(dirname "$0")/.."
P=cases/packed/small_bed_seed1.h5
S="--set gas.inlet_velocity=2.0"
for r in $(seq "$ROUNDS"); do
  for t in 1 2; do
    echo "round $r settled-dem new t$t $($NEW bench cases/small_bed.yaml --from $P --steps 20000 --threads $t --quiet --json | tail -1)"
    for which in old new; do
      bin=$OLD; [ $which = new ] && bin=$NEW
      echo "round $r settled-coupled $which t$t $($bin bench cases/small_bed.yaml --from $P --coupled --steps 4000 --threads $t --quiet --json | tail -1)"
    done
    [ -z "$BUBBLING" ] && continue
    echo "round $r bubbling-dem new t$t $($NEW bench cases/small_bed.yaml $S --from "$BUBBLING" --steps 10000 --threads $t --quiet --json | tail -1)"
    for which in old new; do
      bin=$OLD; [ $which = new ] && bin=$NEW
      echo "round $r bubbling-coupled $which t$t $($bin bench cases/small_bed.yaml $S --from "$BUBBLING" --coupled --steps 4000 --threads $t --quiet --json | tail -1)"
    done
  done
done
