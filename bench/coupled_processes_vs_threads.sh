#!/usr/bin/env bash
# The coupled step (gas whole on every process) on the settled small and large beds at 1 process
# x 2 threads against 2 processes x 1 thread, alternating, ROUNDS rounds (default 5). One line
# per run: round, bed, configuration, then `rodbed bench --coupled --json`'s line.
# usage: bench/coupled_processes_vs_threads.sh [ROUNDS]   (repository root, after a release build)
set -eu
rounds=${1:-5}
R=build/release/apps/rodbed/rodbed
export OMPI_ALLOW_RUN_AS_ROOT=1 OMPI_ALLOW_RUN_AS_ROOT_CONFIRM=1
for round in $(seq "$rounds"); do
  for bed in small large; do
    B="bench cases/${bed}_bed.yaml --from cases/packed/${bed}_bed_seed1.h5 --coupled --quiet --json"
    if [ "$bed" = small ]; then B="$B --steps 4000"; else B="$B --steps 1000"; fi
    echo "$round $bed threads2 $($R $B --threads 2 | tail -1)"
    echo "$round $bed ranks2 $(mpirun --oversubscribe -np 2 $R $B --threads 1 | tail -1)"
  done
done
