#!/usr/bin/env bash
# The orientation study of validation/orientation_torque: one setting of the hydrodynamic torque
# per call, on one core. Usage: run.sh SETTING [RUNS_DIR]
#   none | pitching | pitching_rotational | pitching_rotational_lift   small bed, 2.0 m/s, 4 s
#   large_<setting>                                                    large bed, 2.85 m/s, 3 s
# RODBED (default build/release/apps/rodbed/rodbed) is the binary. A stopped run is continued
# from its checkpoint by calling this again with the same arguments.
set -euo pipefail
cd "$(dirname "$0")/../.."
rodbed=${RODBED:-build/release/apps/rodbed/rodbed}
setting=$1
runs=${2:-runs/orientation_torque}
case_file=cases/small_bed.yaml
start=(--from cases/packed/small_bed_seed1_table6_friction.h5)
window=(--set gas.inlet_velocity=2.0 --set time.end=4.0 --set time.average_start=1.5)
model=${setting}
if [[ $setting == large_* ]]; then
  model=${setting#large_}
  case_file=cases/large_bed.yaml
  packed=$runs/large_pack/packed.h5
  [ -f "$packed" ] || nice "$rodbed" pack "$case_file" --out "$runs/large_pack" --threads 1 --quiet
  start=(--from "$packed")
  window=(--set gas.inlet_velocity=2.85 --set time.end=3.0 --set time.average_start=1.5)
fi
torque=()
case $model in
  none) ;;
  pitching) torque=(--set coupling.torque=zastawny) ;;
  pitching_rotational)
    torque=(--set coupling.torque=zastawny --set coupling.rotational_torque=stokes_dennis) ;;
  pitching_rotational_lift)
    torque=(--set coupling.torque=zastawny --set coupling.rotational_torque=stokes_dennis
            --set coupling.lift=anisotropic_drag) ;;
  *) echo "run.sh: unknown setting '$setting'" >&2; exit 2 ;;
esac
# The Zastawny torque is fitted for AR 2.5 spheroids (docs/model.md section 10): allowed here.
[ ${#torque[@]} -eq 0 ] || torque+=(--set coupling.allow_shape_mismatch=true)
out=$runs/$setting
[ ! -f "$out/checkpoint.h5" ] || start=(--from "$out/checkpoint.h5")
nice "$rodbed" run "$case_file" "${start[@]}" "${window[@]}" "${torque[@]}" \
  --set output.checkpoint_interval=0.1 --out "$out" --threads 1 --quiet
"$rodbed" analyse "$out"
