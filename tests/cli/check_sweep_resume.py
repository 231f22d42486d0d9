#!/usr/bin/env python3
"""Sweeps: killing a sweep (SIGKILL) kills its running point too; the rerun continues the point
from its checkpoint, and the continued point gives the same time series and means, bit for bit,
as an uninterrupted sweep. A changed setting is refused (exit 2, naming the folder and the key,
sweep.csv untouched); a longer time.end continues the completed points; SIGTERM is passed on to
the running points, which stop with a checkpoint, and the sweep exits 143."""
import json
import os
import pathlib
import signal
import subprocess
import sys
import tempfile
import time

from tiny_case import Checks, rows, wait_for, write_case

rodbed = sys.argv[1]
check = Checks()
END = 0.04


def sweep(case, out, *extra, timeout=300):
    return subprocess.run([rodbed, "sweep", str(case), "--velocities", "1.5", "--out", str(out),
                           "--threads", "1", *extra], capture_output=True, text=True,
                          timeout=timeout)


def alive(pid):
    try:
        os.kill(pid, 0)
    except ProcessLookupError:
        return False
    # A zombie is dead, only not yet reaped by its (dead) parent's successor.
    stat = pathlib.Path(f"/proc/{pid}/stat")
    return stat.exists() and stat.read_text().split(")")[-1].split()[0] != "Z"


with tempfile.TemporaryDirectory() as tmp:
    case = write_case(tmp)
    tmp = pathlib.Path(tmp)
    whole = tmp / "whole"
    res = sweep(case, whole)
    check(res.returncode == 0, f"uninterrupted sweep ({res.stderr.strip()[:200]})")
    point = "U_1.500"

    # Killed in the middle: the point dies with the sweep and continues when it is rerun.
    cut = tmp / "cut"
    proc = subprocess.Popen([rodbed, "sweep", str(case), "--velocities", "1.5", "--out", str(cut),
                             "--threads", "1"], stdout=subprocess.DEVNULL,
                            stderr=subprocess.DEVNULL)
    series = cut / point / "timeseries.csv"
    wait_for(lambda: (cut / point / "checkpoint.h5").exists() and series.exists()
             and len(rows(series)) > 12, 120, "the point's first checkpoint")
    child = int((cut / point / ".rodbed.lock").read_text())
    os.kill(proc.pid, signal.SIGKILL)
    proc.wait(timeout=30)
    deadline = time.monotonic() + 10
    while alive(child) and time.monotonic() < deadline:
        time.sleep(0.05)
    check(not alive(child), "the point's run died with the killed sweep")
    check(not (cut / point / "summary.json").exists()
          or json.loads((cut / point / "summary.json").read_text())["status"] != "completed",
          "the killed point is not complete")
    res = sweep(case, cut)
    check(res.returncode == 0 and "continuing U0 = 1.500" in res.stdout,
          f"the rerun continues the point from its checkpoint: {res.stdout.strip()[:300]}")
    a = json.loads((whole / point / "summary.json").read_text())
    b = json.loads((cut / point / "summary.json").read_text())
    check(b["performance"]["gas_steps"] < a["performance"]["gas_steps"],
          f"the continued run did only the rest ({b['performance']['gas_steps']} of "
          f"{a['performance']['gas_steps']} gas steps)")
    check((whole / point / "timeseries.csv").read_text() == series.read_text(),
          "the continued time series equals the uninterrupted one, row for row")
    keys = ["pressure_drop_mean_pa", "pressure_drop_std_pa", "bed_height_mean_m",
            "bed_height_std_m", "samples", "averaging_window_s"]
    check(all(a[k] == b[k] for k in keys),
          f"the analysis covers the whole window, identically: {[(a[k], b[k]) for k in keys]}")
    check((whole / "sweep.csv").read_text() == (cut / "sweep.csv").read_text(),
          "sweep.csv is the same")

    # A changed setting: refused, nothing touched.
    before = (cut / "sweep.csv").read_text()
    res = sweep(case, cut, "--set", "gas.density=1.3")
    check(res.returncode == 2 and str(cut / point) in res.stderr
          and "gas.density 1.2 -> 1.3" in res.stderr,
          f"a changed setting is refused, naming the point and key: {res.stderr.strip()[:300]}")
    check((cut / "sweep.csv").read_text() == before, "sweep.csv is not touched by the refusal")
    res = sweep(case, cut, "--set", f"time.end={END / 2}")
    check(res.returncode == 2 and "time.end" in res.stderr, "a shorter time.end is refused")

    # A longer time.end: the completed point continues, its row is renewed.
    res = sweep(case, cut, "--set", f"time.end={END + 0.01}")
    longer = json.loads((cut / point / "summary.json").read_text())
    check(res.returncode == 0 and "continuing" in res.stdout
          and abs(longer["time_s"] - (END + 0.01)) < 1e-12,
          f"a longer time.end continues the completed point ({res.stdout.strip()[:200]})")
    row = (cut / "sweep.csv").read_text().splitlines()[1].split(",")
    check(float(row[1]) == float(f"{longer['pressure_drop_mean_pa']:.9g}"),
          "sweep.csv holds the continued point's new mean, not the stale one")

    # SIGTERM to the sweep reaches the point, which stops with a checkpoint.
    term = tmp / "term"
    proc = subprocess.Popen([rodbed, "sweep", str(case), "--velocities", "1.5", "--out",
                             str(term), "--threads", "1", "--set", "time.end=1"],
                            stdout=subprocess.PIPE, stderr=subprocess.PIPE, text=True)
    series = term / point / "timeseries.csv"
    wait_for(lambda: series.exists() and len(rows(series)) > 5, 120, "the point's rows")
    proc.send_signal(signal.SIGTERM)
    _, err = proc.communicate(timeout=60)
    summary = json.loads((term / point / "summary.json").read_text())
    check(proc.returncode == 143 and summary["status"] == "interrupted"
          and "continue the sweep with" in err,
          f"SIGTERM: the point stops with a checkpoint, the sweep exits 143 ({proc.returncode}: "
          f"{err.strip()[:200]})")
check.exit()
