#!/bin/bash
# The coupled step at 1 process x 2 threads and at 2 processes x 1 thread with the gas whole on
# every process and cut along the blocks (gas.over_processes), alternating, three rounds.
# Usage: bench/gas_spread.sh (from the repository root, after cmake --build --preset release)
export OMPI_ALLOW_RUN_AS_ROOT=1 OMPI_ALLOW_RUN_AS_ROOT_CONFIRM=1
export OMP_WAIT_POLICY=PASSIVE
B=build/release/apps/rodbed/rodbed
for bed in small large; do
  steps=2000; [ $bed = large ] && steps=600
  for round in 1 2 3; do
    t=$(OMP_NUM_THREADS=2 $B bench cases/${bed}_bed.yaml --from cases/packed/${bed}_bed_seed1.h5 --coupled --steps $steps --threads 2 --json 2>/dev/null | tail -1 | python3 -c "import json,sys; print(json.load(sys.stdin)['particle_steps_per_s'])")
    w=$(OMP_NUM_THREADS=1 mpirun --oversubscribe -np 2 $B bench cases/${bed}_bed.yaml --from cases/packed/${bed}_bed_seed1.h5 --coupled --steps $steps --threads 1 --json --set gas.over_processes=whole 2>/dev/null | tail -1 | python3 -c "import json,sys; print(json.load(sys.stdin)['particle_steps_per_s'])")
    c=$(OMP_NUM_THREADS=1 mpirun --oversubscribe -np 2 $B bench cases/${bed}_bed.yaml --from cases/packed/${bed}_bed_seed1.h5 --coupled --steps $steps --threads 1 --json --set gas.over_processes=cut 2>/dev/null | tail -1 | python3 -c "import json,sys; print(json.load(sys.stdin)['particle_steps_per_s'])")
    echo "$bed round $round threads2 $t whole2 $w cut2 $c"
  done
done
