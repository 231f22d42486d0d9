#!/usr/bin/env bash
# The settled small and large beds at 1 process x 2 threads against 2 processes x 1 thread,
# alternating, ROUNDS rounds (default 5), then LIGGGHTS on 2 ranks three times. Prints one line
# per run: round, bed, configuration, and `rodbed bench --json`'s line.
# usage: bench/processes_vs_threads.sh [ROUNDS]   (from the repository root, after a release build)
set -eu
rounds=${1:-5}
R=build/release/apps/rodbed/rodbed
export OMPI_ALLOW_RUN_AS_ROOT=1 OMPI_ALLOW_RUN_AS_ROOT_CONFIRM=1
for round in $(seq "$rounds"); do
  for bed in small large; do
    B="bench cases/${bed}_bed.yaml --from cases/packed/${bed}_bed_seed1.h5 --quiet --json"
    if [ "$bed" = small ]; then B="$B --steps 20000"; else B="$B --steps 5000"; fi
    echo "$round $bed threads2 $($R $B --threads 2 | tail -1)"
    echo "$round $bed ranks2 $(mpirun --oversubscribe -np 2 $R $B --threads 1 | tail -1)"
  done
done
for k in 1 2 3; do echo "liggghts $(bash ../shared/peers/liggghts/speed.sh 20000 2)"; done
