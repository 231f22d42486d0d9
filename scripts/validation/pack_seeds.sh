#!/usr/bin/env bash
# Packs a bed for several seeds and tabulates the bed height against the paper's measured one.
# usage: scripts/validation/pack_seeds.sh CASE OUT_DIR [SEEDS...]   (default seeds 1 2 3)
set -euo pipefail
case_file=$1 out=$2
shift 2
seeds=("$@")
[ ${#seeds[@]} -gt 0 ] || seeds=(1 2 3)
rodbed=${RODBED:-build/release/apps/rodbed/rodbed}
mkdir -p "$out"
echo "seed,rods,bed_height_m,reference_height_m,height_deviation,mean_solids_fraction,max_overlap_fraction,rods_outside,settle_time_s" >"$out/packing.csv"
for s in "${seeds[@]}"; do
  "$rodbed" pack "$case_file" --set seed="$s" --out "$out/seed_$s" --quiet
  /usr/bin/python3 - "$out/seed_$s/summary.json" "$s" >>"$out/packing.csv" <<'PY'
import json, sys
j = json.load(open(sys.argv[1]))
print(",".join(str(x) for x in [sys.argv[2], j["rods"], j["bed_height_m"], j.get("reference_height_m", ""),
      j.get("height_deviation", ""), j["mean_solids_fraction"], j["max_overlap_fraction"],
      j["rods_outside"], j["settle_time_s"]]))
PY
done
cat "$out/packing.csv"
