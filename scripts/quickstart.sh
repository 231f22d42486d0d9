#!/usr/bin/env bash
# Installs the dependencies, builds rodbed (Release) and runs the default case: the paper's small
# bed at U0 = 2.0 m/s (bubbling) for 0.2 s of simulated time. Quick-start command 1.
set -euo pipefail
cd "$(dirname "$0")/.."
bash scripts/install-deps.sh
cmake --preset release
cmake --build --preset release -j "$(nproc)"
out=runs/quickstart
./build/release/apps/rodbed/rodbed info cases/small_bed.yaml
# Starts from the shipped packed bed (rodbed pack cases/small_bed.yaml makes a new one).
./build/release/apps/rodbed/rodbed run cases/small_bed.yaml --out "$out" \
  --from cases/packed/small_bed_seed1.h5 --set time.end=0.2 --set time.average_start=0.1
echo "results are in $out (summary.json, timeseries.csv, snapshots/*.pvd for ParaView)"
