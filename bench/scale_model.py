#!/usr/bin/env python3
"""Predicted wall time of a coupled run on P cores from a measured run and the halo volumes.

Usage: scale_model.py BENCH.json DECOMPOSE.json CORES_MEASURED SECONDS_SIMULATED
  BENCH.json      the last line of `mpirun -np N rodbed bench CASE --from STATE --coupled --json`
  DECOMPOSE.json  the last line of `rodbed decompose CASE --from STATE --ranks ... --json`
  CORES_MEASURED  the cores the N processes of BENCH shared (N > cores: oversubscribed)

The model (BENCHMARKS.md, "A coupled bed of 10^6 rods over processes"):
  work: each phase of the measured breakdown costs (wall per gas step) x (cores measured) core
  seconds for the whole bed; a rank at P pays its largest share of it: the rods' phases (DEM
  sub-steps, deposition, forces, interpolation) by the busiest rank's rods, the gas phases
  (predictor, correctors, fluxes and checks) by the busiest rank's gas cells. Per-core speed is
  this machine's; the multigrid's iterations are taken as they were measured (PFMG's count
  grows slowly with the grid, not with P).
  messages: latency ALPHA per message, BANDWIDTH per rank;
    DEM, per DEM step: the busiest rank's messages and bytes from decompose;
    gas, per gas step: REFRESHES exchanges of the gas halo (each two messages per neighbour and
    the ghost points it holds, 8 bytes each), and per PCG iteration one halo exchange of the
    pressure on every multigrid level (LEVEL_FACTOR times the finest) and two allreduces
    (2 log2 P latencies each).
"""
import json
import math
import sys

ALPHA = 2e-6         # s per message (InfiniBand class)
BANDWIDTH = 2e9      # bytes/s per rank (a 25 GB/s link shared by about 12 ranks' traffic)
SWEEPS = 6           # red-black sweeps per component and gas step (assumed; each two refreshes)
# refreshes per gas step: the coupler's deposits (2 reverse sums), drag/lift/beta (3), the
# pressure gradient and gas rotation (2), each reverse sum two exchanges; the gas step's fluxes
# (2), predictor (2 x SWEEPS x 3 components), hat and r (2 x 2 correctors), pressure (2),
# velocity (2)
REFRESHES = 2 * 2 + 3 * 2 + 2 + 2 + 2 * SWEEPS * 3 + 4 + 2 + 2
LEVEL_FACTOR = 2.0   # all multigrid levels' halo traffic over the finest level's
ROD_PHASES = ("dem_substeps", "deposition", "drag_exchange", "interpolation")
GAS_PHASES = ("momentum_predictor", "pressure_correction_1", "pressure_correction_2", "gas_checks")

bench = json.loads(open(sys.argv[1]).read().strip().splitlines()[-1])
decomp = json.loads(open(sys.argv[2]).read().strip().splitlines()[-1])
cores = float(sys.argv[3])
seconds = float(sys.argv[4])
gas_steps = seconds / 1e-4 if len(sys.argv) < 6 else seconds / float(sys.argv[5])

ms = {p["phase"]: p["ms_per_gas_step"] for p in bench["phases"]}
rods = bench["rods"]
cells = decomp["gas_cells"][0] * decomp["gas_cells"][1] * decomp["gas_cells"][2]
rod_core_s = sum(ms.get(p, 0.0) for p in ROD_PHASES) * 1e-3 * cores  # whole bed, per gas step
gas_core_s = sum(ms.get(p, 0.0) for p in GAS_PHASES) * 1e-3 * cores
iterations = sum(bench.get("hypre_iterations_per_gas_step", [0, 0]))
sub = bench["dem_substeps"]
measured = sum(ms.values()) * 1e-3

print(f"measured: {bench['processes']} processes on {cores:g} cores, {rods} rods, {cells} gas cells:"
      f" {measured:.3f} s per gas step ({rod_core_s:.3f} core-s rods, {gas_core_s:.3f} core-s gas,"
      f" {iterations:.1f} PCG iterations)")
print("| cores | rods/rank max | gas cells/rank max | rods work | gas work | DEM messages | gas messages |"
      " s per gas step | 20 s simulated |")
print("|---:|---:|---:|---:|---:|---:|---:|---:|---:|")
for entry in decomp["counts"]:
    p = entry["ranks"]
    s = entry.get("bisection", {})
    if "error" in s or not s:
        continue
    rods_work = rod_core_s * s["rods_per_rank_max"] / rods
    gas_work = gas_core_s * s["gas_cells_per_rank_max"] / cells
    dem_comm = sub * (s["messages_per_step_per_rank_max"] * ALPHA
                      + s["bytes_per_step_per_rank_max"] / BANDWIDTH)
    neighbours = s["neighbours_per_rank_max"]
    ghost_bytes = 8.0 * (s["gas_ghost_cells_per_rank_max"] + s["gas_ghost_faces_per_rank_max"] / 3)
    gas_comm = REFRESHES * (2 * neighbours * ALPHA + ghost_bytes / BANDWIDTH)
    layer_bytes = 8.0 * s["gas_ghost_cells_per_rank_max"] / max(1, s["gas_ghost_layers"])
    pcg = iterations * (LEVEL_FACTOR * (2 * neighbours * ALPHA + layer_bytes / BANDWIDTH)
                        + 2 * 2 * math.log2(max(2, p)) * ALPHA)
    total = rods_work + gas_work + dem_comm + gas_comm + pcg
    hours = total * gas_steps / 3600
    print(f"| {p} | {s['rods_per_rank_max']} | {s['gas_cells_per_rank_max']} | {rods_work * 1e3:.1f} ms |"
          f" {gas_work * 1e3:.1f} ms | {dem_comm * 1e3:.2f} ms | {(gas_comm + pcg) * 1e3:.2f} ms |"
          f" {total:.4f} | {hours:.1f} h |")
