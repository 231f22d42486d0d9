#!/usr/bin/env bash
# Same-sitting speed comparison on the paper's small bed: LIGGGHTS 3.8 on volume-equivalent
# spheres (the peer anchor in PEER_DIR) against rodbed on rods, on 1 and 2 cores.
# usage: bench/compare_liggghts.sh [STEPS] [REPEATS]   (needs scripts/install-peer-tools.sh)
# Prints one line per run and the ratio of medians rodbed / LIGGGHTS per core count.
set -euo pipefail
steps=${1:-20000} repeats=${2:-3}
here=$(cd "$(dirname "$0")/.." && pwd)
peer=${PEER_DIR:-$here/../shared/peers/liggghts}
rodbed=${RODBED:-$here/build/release/apps/rodbed/rodbed}
work=$(mktemp -d)
trap 'rm -rf "$work"' EXIT
"$rodbed" pack "$here/cases/small_bed.yaml" --out "$work/packed" --quiet >/dev/null
median() { sort -g | awk '{a[NR]=$1} END{print (NR%2)?a[(NR+1)/2]:(a[NR/2]+a[NR/2+1])/2}'; }
for cores in 1 2; do
  : >"$work/l$cores"; : >"$work/r$cores"
  for ((i = 0; i < repeats; i++)); do
    l=$(bash "$peer/speed.sh" "$steps" "$cores" | awk '{print $5}')
    r=$("$rodbed" bench "$here/cases/small_bed.yaml" --from "$work/packed/packed.h5" \
          --steps "$steps" --threads "$cores" --json --quiet | tail -n 1 |
        python3 -c 'import json,sys; print(json.load(sys.stdin)["particle_steps_per_s"])')
    echo "cores=$cores run=$i liggghts=$l rodbed=$r"
    echo "$l" >>"$work/l$cores"; echo "$r" >>"$work/r$cores"
  done
  ml=$(median <"$work/l$cores"); mr=$(median <"$work/r$cores")
  awk -v c="$cores" -v l="$ml" -v r="$mr" \
    'BEGIN{printf "cores=%d median liggghts=%.4g rodbed=%.4g ratio=%.3f\n", c, l, r, r/l}'
done
