#!/usr/bin/env bash
# The settled small and large beds at 1 process x 2 threads against 2 processes x 1 thread,
# alternating, ROUNDS rounds (default 5): the DEM alone, then LIGGGHTS on 2 ranks three times;
# with --coupled the whole coupled step instead (gas whole on every process), without LIGGGHTS.
# Prints one line per run: round, bed, configuration, and `rodbed bench --json`'s line.
# usage: bench/processes_vs_threads.sh [ROUNDS] [--coupled]   (repository root, release build)
set -eu
rounds=${1:-5}
mode=${2:-}
R=build/release/apps/rodbed/rodbed
export OMPI_ALLOW_RUN_AS_ROOT=1 OMPI_ALLOW_RUN_AS_ROOT_CONFIRM=1
for round in $(seq "$rounds"); do
  for bed in small large; do
    B="bench cases/${bed}_bed.yaml --from cases/packed/${bed}_bed_seed1.h5 --quiet --json"
    if [ "$mode" = --coupled ]; then
      if [ "$bed" = small ]; then B="$B --coupled --steps 4000"; else B="$B --coupled --steps 1000"; fi
    else
      if [ "$bed" = small ]; then B="$B --steps 20000"; else B="$B --steps 5000"; fi
    fi
    echo "$round $bed threads2 $($R $B --threads 2 | tail -1)"
    echo "$round $bed ranks2 $(mpirun --oversubscribe -np 2 $R $B --threads 1 | tail -1)"
  done
done
if [ "$mode" != --coupled ]; then
  for k in 1 2 3; do echo "liggghts $(bash ../shared/peers/liggghts/speed.sh 20000 2)"; done
fi
