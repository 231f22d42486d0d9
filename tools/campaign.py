#!/usr/bin/python3
"""The validation study at the paper's windows (docs/validation.md), as one resumable campaign
of four tranches, each one or more velocity sweeps from a packed bed:

  1  small bed, HDF: the paper's 13 velocities 0.2-2.6 m/s, 2 s to settle, an 8 s window
  2  small bed, STE and STA: 0.4, 0.8, 1.2, 1.6, 2.0, 2.6 m/s, the same windows
  3  large bed, HDF: 0.6, 1.2, 1.6, 2.0, 2.5, 2.85, 3.24 m/s, 3 s to settle, a 7 s window
  4  lift and torque on: the small bed, HDF, at 1.2, 1.6, 2.0, 2.6 m/s and the large bed at
     2.85 m/s, the windows of tranches 1 and 3

Commands (run from the repository root):
  run TRANCHE      runs the tranche's sweeps into RUNS/<sweep>/U_<velocity>; run again after an
                   interruption, it skips finished points and continues unfinished ones from their
                   last checkpoints (`rodbed sweep`)
  collect TRANCHE  analyses each finished point (`rodbed analyse`, where not yet done) and copies
                   what validation/ keeps (case.yaml, summary.json, timeseries.csv, analysis/
                   without the per-rod snapshot table) to VALIDATION/<sweep>/, then writes its
                   sweep.csv (tools/gather_sweep.py) and report.md (tools/report.py, against the
                   case's Ergun U_mf from `rodbed info`)
  status           every point of every tranche: done, reached t = ... s, or not started
  print TRANCHE    the rodbed commands `run` gives, for a README

usage: campaign.py {run,collect,status,print} [TRANCHE] [--runs DIR] [--validation DIR]
                   [--rodbed PATH] [--jobs N] [--threads N]"""

import argparse
import json
import os
import shutil
import subprocess
import sys
from dataclasses import dataclass, field

HERE = os.path.dirname(os.path.abspath(__file__))
PYTHON = "/usr/bin/python3" if os.path.exists("/usr/bin/python3") else sys.executable
# Kept out of validation/: one row per rod and snapshot, about 100 MB a point.
NOT_KEPT = ("snapshot_rods.csv",)
SMALL = ("cases/small_bed.yaml", "cases/packed/small_bed_seed1.h5", 2.0, 10.0)
LARGE = ("cases/large_bed.yaml", "cases/packed/large_bed_seed1.h5", 3.0, 10.0)
LIFT_TORQUE = ("coupling.lift=anisotropic_drag", "coupling.torque=zastawny")


@dataclass
class Sweep:
    name: str  # the folder under RUNS and under VALIDATION
    case: str
    packed: str
    settle: float  # time.average_start (s)
    end: float  # time.end (s)
    preset: str
    velocities: list
    extra: tuple = field(default_factory=tuple)  # further --set KEY=VALUE

    def sets(self):
        return [f"coupling.preset={self.preset}", f"initial_state={self.packed}",
                f"time.end={self.end:g}", f"time.average_start={self.settle:g}",
                "output.checkpoint_interval=0.25", *self.extra]

    def point(self, u):
        return f"U_{u:.3f}"


def tranches():
    plenty = [round(0.2 * i, 1) for i in range(1, 14)]
    drag_sets = [0.4, 0.8, 1.2, 1.6, 2.0, 2.6]
    return {
        1: [Sweep("small_HDF_10s", *SMALL, "HDF", plenty)],
        2: [Sweep("small_STE_10s", *SMALL, "STE", drag_sets),
            Sweep("small_STA_10s", *SMALL, "STA", drag_sets)],
        3: [Sweep("large_HDF_10s", *LARGE, "HDF", [0.6, 1.2, 1.6, 2.0, 2.5, 2.85, 3.24])],
        4: [Sweep("small_HDF_lift_torque_10s", *SMALL, "HDF", [1.2, 1.6, 2.0, 2.6], LIFT_TORQUE),
            Sweep("large_HDF_lift_torque_10s", *LARGE, "HDF", [2.85], LIFT_TORQUE)],
    }


def sweep_command(a, s):
    cmd = [a.rodbed, "sweep", s.case]
    for kv in s.sets():
        cmd += ["--set", kv]
    cmd += ["--velocities", ",".join(f"{u:g}" for u in s.velocities), "--jobs", str(a.jobs)]
    if a.threads:
        cmd += ["--threads", str(a.threads)]
    return cmd + ["--quiet", "--out", os.path.join(a.runs, s.name)]


def point_state(folder):
    """(state, t) of a point's folder, None if absent: ('done', t_end); ('stopped', t) where its
    summary.json says it was interrupted or failed; ('running', t) where it has none yet;
    ('not started', 0) for an empty folder. t: the last time in its series."""
    summary = os.path.join(folder, "summary.json")
    stopped = False
    if os.path.exists(summary):
        with open(summary, encoding="utf-8") as f:
            j = json.load(f)
        if j.get("status") == "completed":
            return "done", j.get("time_s", float("nan"))
        stopped = True
    series = os.path.join(folder, "timeseries.csv")
    if not os.path.exists(series):
        return ("not started", 0.0) if os.path.isdir(folder) else None
    with open(series, "rb") as f:
        f.seek(0, os.SEEK_END)
        f.seek(max(0, f.tell() - 4096))
        lines = f.read().decode("utf-8", "replace").splitlines()
    last = lines[-1].split(",")[0] if lines else ""
    try:
        t = float(last)
    except ValueError:
        t = 0.0
    return ("stopped" if stopped else "running"), t


def ergun_umf(a, case):
    out = subprocess.run([a.rodbed, "info", case], capture_output=True, text=True, check=True)
    for line in out.stdout.splitlines():
        if line.startswith("Ergun minimum fluidisation"):
            return float(line.split()[3])
    raise SystemExit(f"`rodbed info {case}` printed no Ergun minimum fluidisation")


def collect_point(a, src, dst):
    analysed = os.path.join(src, "analysis", "summary.csv")
    series = os.path.join(src, "timeseries.csv")
    if not os.path.exists(analysed) or os.path.getmtime(analysed) < os.path.getmtime(series):
        subprocess.run([a.rodbed, "analyse", src, "--quiet"], check=True)
    os.makedirs(os.path.join(dst, "analysis"), exist_ok=True)
    for name in ("case.yaml", "summary.json", "timeseries.csv"):
        shutil.copy2(os.path.join(src, name), os.path.join(dst, name))
    for name in sorted(os.listdir(os.path.join(src, "analysis"))):
        path = os.path.join(src, "analysis", name)
        if name not in NOT_KEPT and os.path.isfile(path):
            shutil.copy2(path, os.path.join(dst, "analysis", name))


def collect(a, tranche):
    for s in tranche:
        runs = os.path.join(a.runs, s.name)
        dst = os.path.join(a.validation, s.name)
        done = [u for u in s.velocities
                if (point_state(os.path.join(runs, s.point(u))) or ("",))[0] == "done"]
        if not done:
            print(f"{s.name}: no finished point yet")
            continue
        os.makedirs(dst, exist_ok=True)
        if os.path.exists(os.path.join(runs, "case.yaml")):
            shutil.copy2(os.path.join(runs, "case.yaml"), os.path.join(dst, "case.yaml"))
        for u in done:
            collect_point(a, os.path.join(runs, s.point(u)), os.path.join(dst, s.point(u)))
        subprocess.run([PYTHON, os.path.join(HERE, "gather_sweep.py"), dst], check=True)
        subprocess.run([PYTHON, os.path.join(HERE, "report.py"), dst, "--ergun-umf",
                        f"{ergun_umf(a, s.case):g}"], check=True)
        print(f"{s.name}: {len(done)} of {len(s.velocities)} points in {dst}")


def status(a):
    for number, tranche in tranches().items():
        for s in tranche:
            cells = []
            for u in s.velocities:
                state = point_state(os.path.join(a.runs, s.name, s.point(u)))
                if state is None:
                    cells.append(f"{u:g} -")
                elif state[0] == "done":
                    cells.append(f"{u:g} done")
                else:
                    cells.append(f"{u:g} {state[0]} t={state[1]:.2f}/{s.end:g} s")
            print(f"tranche {number} {s.name}: " + ", ".join(cells))


def main():
    p = argparse.ArgumentParser(description=__doc__, formatter_class=argparse.RawTextHelpFormatter)
    p.add_argument("command", choices=("run", "collect", "status", "print"))
    p.add_argument("tranche", nargs="?", type=int, choices=sorted(tranches()))
    p.add_argument("--runs", default="runs/campaign", help="run folders (default runs/campaign)")
    p.add_argument("--validation", default="validation",
                   help="where collect puts what is kept (default validation)")
    p.add_argument("--rodbed", default="build/release/apps/rodbed/rodbed")
    p.add_argument("--jobs", type=int, default=1, help="points at once (default 1)")
    p.add_argument("--threads", type=int, default=0,
                   help="OpenMP threads per point (default: rodbed's, all cores)")
    a = p.parse_args()
    if a.command in ("run", "collect", "print") and a.tranche is None:
        p.error(f"{a.command} needs a TRANCHE (one of {sorted(tranches())})")
    if a.command == "status":
        status(a)
        return
    tranche = tranches()[a.tranche]
    if a.command == "print":
        for s in tranche:
            print(" ".join(sweep_command(a, s)))
    elif a.command == "run":
        for s in tranche:
            code = subprocess.run(sweep_command(a, s)).returncode
            if code != 0:
                sys.exit(f"campaign: the sweep {s.name} stopped (exit {code}); its points' "
                         f"summary.json say why; `campaign.py run {a.tranche}` continues it")
    else:
        collect(a, tranche)


if __name__ == "__main__":
    main()
