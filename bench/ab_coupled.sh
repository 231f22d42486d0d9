#!/usr/bin/env bash
# A/B of the coupled step in one sitting: for ROUNDS rounds, at 1 and 2 threads, the DEM-only
# step and the coupled step of OLD and NEW, on a settled bed and, if BUBBLING (a checkpoint of a
# run at 2.0 m/s) is given, on the bubbling one. Prints one JSON line per run, prefixed by
# "round R BED BINARY tT"; bench/ab_summary.py LOG prints the medians of particle_steps_per_s
# and of performance.phases.
#   bench/ab_coupled.sh OLD_RODBED NEW_RODBED [ROUNDS] [BUBBLING.h5] > ab.log
# CASE and PACKED name another bed (default: the small bed and its packed state); DEM_STEPS and
# COUPLED_STEPS the DEM steps timed (default 20000 and 4000; the bubbling bed's DEM-only run
# times half of DEM_STEPS).
set -u
OLD=$1 NEW=$2 ROUNDS=${3:-5} BUBBLING=${4:-}
cd "$(dirname "$0")/.."
C=${CASE:-cases/small_bed.yaml}
P=${PACKED:-cases/packed/small_bed_seed1.h5}
DEM=${DEM_STEPS:-20000} COUPLED=${COUPLED_STEPS:-4000}
S="--set gas.inlet_velocity=2.0"
for r in $(seq "$ROUNDS"); do
  for t in 1 2; do
    for which in old new; do
      bin=$OLD; [ $which = new ] && bin=$NEW
      echo "round $r settled-dem $which t$t $($bin bench "$C" --from "$P" --steps "$DEM" --threads $t --quiet --json | tail -1)"
      echo "round $r settled-coupled $which t$t $($bin bench "$C" --from "$P" --coupled --steps "$COUPLED" --threads $t --quiet --json | tail -1)"
    done
    [ -z "$BUBBLING" ] && continue
    for which in old new; do
      bin=$OLD; [ $which = new ] && bin=$NEW
      echo "round $r bubbling-dem $which t$t $($bin bench "$C" $S --from "$BUBBLING" --steps $((DEM / 2)) --threads $t --quiet --json | tail -1)"
      echo "round $r bubbling-coupled $which t$t $($bin bench "$C" $S --from "$BUBBLING" --coupled --steps "$COUPLED" --threads $t --quiet --json | tail -1)"
    done
  done
done
