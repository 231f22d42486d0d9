#!/usr/bin/env bash
# Builds rodbed with AddressSanitizer, LeakSanitizer and UndefinedBehaviourSanitizer (the
# `sanitize` preset: undefined behaviour stops the program, so a finding fails its test) and
# runs the whole test suite under them. Extra arguments go to ctest, e.g. `-R BatchMeans`.
# JOBS sets the parallelism (default: all cores).
set -euo pipefail
cd "$(dirname "$0")/.."
jobs="${JOBS:-$(nproc)}"
start=$(date +%s)
cmake --preset sanitize
cmake --build --preset sanitize -j "$jobs"
built=$(date +%s)
ctest --preset sanitize -j "$jobs" "$@"
end=$(date +%s)
echo "sanitize: build $((built - start)) s, tests $((end - built)) s"
