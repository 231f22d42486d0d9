#!/usr/bin/env bash
# Runs the tests that are too long for the normal suite: every test behind RODBED_SLOW_TESTS=1
# (the 4000-rod fluidised column, CouplingFluidisedBed.FluidisedBedCarriesItsWeight, about 12 min
# on one idle core; its CI-sized version SmallColumnBalancesItsWeight runs in the normal suite
# and again here; both again over 2 processes, DistributedColumn.*, about as long) and the long
# gas-stability run behind RODBED_LONG_TESTS=1. Run it, and
# report its output, before landing a change to the physics (dem/, cfd/, coupling/).
#   usage: scripts/slow-tests.sh [BUILD_DIR]      (default build/release; build it first)
# On a shared machine prefix it with nice. Exit code: 0 if every part passed.
set -euo pipefail
cd "$(dirname "$0")/.."
build="${1:-build/release}"
if [[ ! -x "$build/tests/test_integration" ]]; then
  echo "slow-tests: no test binaries in $build; build first (cmake --build --preset release)" >&2
  exit 2
fi
export RODBED_SLOW_TESTS=1 RODBED_LONG_TESTS=1
status=0
ctest --test-dir "$build" --output-on-failure -V \
  -R 'FluidisedBedCarriesItsWeight|SmallColumnBalancesItsWeight|GasStability' || status=$?
# The same columns with their rods spread over 2 processes (the gas whole on each).
OMPI_ALLOW_RUN_AS_ROOT=1 OMPI_ALLOW_RUN_AS_ROOT_CONFIRM=1 OMP_NUM_THREADS=1 \
  mpiexec --oversubscribe -np 2 "$build/tests/test_mpi" --gtest_filter='DistributedColumn.*' ||
  status=$?
exit "$status"
