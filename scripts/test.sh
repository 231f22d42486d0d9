#!/usr/bin/env bash
# Installs the dependencies, builds rodbed (Release, warnings as errors) and runs the whole test
# suite through ctest. This is quick-start command 2 and what CI runs.
set -euo pipefail
cd "$(dirname "$0")/.."
bash scripts/install-deps.sh
cmake --preset ci
cmake --build --preset ci -j "$(nproc)"
ctest --preset ci
