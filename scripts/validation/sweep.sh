#!/usr/bin/env bash
# One velocity sweep of the validation study, from a packed bed, then its analysis and report.
# usage: scripts/validation/sweep.sh CASE PRESET VELOCITIES OUT_DIR [extra --set options...]
#   e.g. scripts/validation/sweep.sh cases/small_bed.yaml HDF 0.2:2.6:0.2 validation/small_HDF
set -euo pipefail
case_file=$1 preset=$2 velocities=$3 out=$4
shift 4
rodbed=${RODBED:-build/release/apps/rodbed/rodbed}
"$rodbed" --version >"$out.version" 2>/dev/null || true
"$rodbed" sweep "$case_file" --set coupling.preset="$preset" "$@" \
  --velocities "$velocities" --jobs "${JOBS:-1}" --out "$out"
"$rodbed" analyse "$out"
