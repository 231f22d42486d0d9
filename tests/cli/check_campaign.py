#!/usr/bin/env python3
"""tools/campaign.py: the commands of each tranche carry the windows and settings of
docs/validation.md; `status` tells finished, unfinished and absent points apart; `collect`
analyses the finished points only, copies what validation/ keeps (never the per-rod snapshot
table), writes sweep.csv and report.md, and a second collect leaves the analysis alone.
A tiny sweep stands in for the 10 s runs.

usage: check_campaign.py RODBED SOURCE_DIR"""
import os
import pathlib
import subprocess
import sys
import tempfile

from tiny_case import Checks, pack, write_case

rodbed, source = sys.argv[1], pathlib.Path(sys.argv[2])
campaign = [sys.executable, str(source / "tools" / "campaign.py")]
check = Checks()


def tool(*args):
    return subprocess.run([*campaign, *args, "--rodbed", rodbed], capture_output=True, text=True,
                          cwd=source, timeout=240)


first = tool("print", "1").stdout
check("--velocities 0.2,0.4,0.6,0.8,1,1.2,1.4,1.6,1.8,2,2.2,2.4,2.6" in first and
      "time.end=10 " in first and "time.average_start=2 " in first and
      "initial_state=cases/packed/small_bed_seed1.h5" in first and
      "coupling.preset=HDF" in first, "tranche 1: the 13 velocities, 2 s to settle, 10 s")
second = tool("print", "2").stdout.splitlines()
check(len(second) == 2 and "coupling.preset=STE" in second[0] and
      "coupling.preset=STA" in second[1] and "--velocities 0.4,0.8,1.2,1.6,2,2.6" in second[1],
      "tranche 2: STE and STA at six velocities")
third = tool("print", "3").stdout
check("cases/large_bed.yaml" in third and "time.average_start=3 " in third and
      "--velocities 0.6,1.2,1.6,2,2.5,2.85,3.24" in third, "tranche 3: the large bed, 3 s to settle")
fourth = tool("print", "4", "--jobs", "2", "--threads", "1").stdout.splitlines()
check(len(fourth) == 2 and all("coupling.lift=anisotropic_drag" in x and
                               "coupling.torque=zastawny" in x and "--jobs 2 --threads 1" in x
                               for x in fourth), "tranche 4: lift and torque on, both beds")
res = tool("run")
check(res.returncode == 2 and "needs a TRANCHE" in res.stderr, "run without a tranche: exit 2")

with tempfile.TemporaryDirectory() as tmp:
    tmp = pathlib.Path(tmp)
    case = write_case(tmp)
    packed = pack(rodbed, case, tmp)
    runs, kept = tmp / "runs", tmp / "validation"
    res = subprocess.run([rodbed, "sweep", str(case), "--set", f"initial_state={packed}",
                          "--set", "output.snapshots=true", "--velocities", "1.6", "--threads",
                          "1", "--quiet", "--out", str(runs / "small_HDF_10s")],
                         capture_output=True, text=True, timeout=240)
    check(res.returncode == 0, f"a tiny sweep at 1.6 m/s ({res.stderr.strip()[:200]})")
    # A point under way: its time series so far, no summary yet.
    running = runs / "small_HDF_10s" / "U_0.200"
    running.mkdir()
    (running / "timeseries.csv").write_text("time_s,pressure_drop_pa\n0.5,1.0\n0.75,1.0\n")

    lines = tool("status", "--runs", str(runs)).stdout.splitlines()
    first_line = lines[0] if lines else ""
    check(first_line.startswith("tranche 1 small_HDF_10s:") and "1.6 done" in first_line and
          "0.2 running t=0.75/10 s" in first_line and "0.4 -" in first_line and
          len(lines) == 6, f"status: done, under way, absent ({first_line})")

    res = tool("collect", "1", "--runs", str(runs), "--validation", str(kept))
    check(res.returncode == 0, f"collect ({res.stderr.strip()[-300:]})")
    point = kept / "small_HDF_10s" / "U_1.600"
    analysis = sorted(p.name for p in (point / "analysis").iterdir()) if point.exists() else []
    check(all((point / f).exists() for f in ("case.yaml", "summary.json", "timeseries.csv")) and
          "summary.csv" in analysis and "orientation_pdf.csv" in analysis,
          "the finished point's case, summary, time series and analysis are kept")
    source_analysis = runs / "small_HDF_10s" / "U_1.600" / "analysis"
    check((source_analysis / "snapshot_rods.csv").exists() and
          "snapshot_rods.csv" not in analysis, "the per-rod snapshot table stays behind")
    check(not (kept / "small_HDF_10s" / "U_0.200").exists(), "the unfinished point is not kept")
    table = (kept / "small_HDF_10s" / "sweep.csv").read_text().splitlines()
    check(len(table) == 2 and table[1].startswith("1.6,"), f"sweep.csv has the point ({table})")
    report = (kept / "small_HDF_10s" / "report.md").read_text()
    check("U0 = 1.60 m/s" in report, "report.md covers the point")

    stamp = os.path.getmtime(source_analysis / "summary.csv")
    res = tool("collect", "1", "--runs", str(runs), "--validation", str(kept))
    check(res.returncode == 0 and os.path.getmtime(source_analysis / "summary.csv") == stamp,
          "a second collect does not analyse an analysed point again")

check.exit()
