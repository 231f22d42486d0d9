#!/usr/bin/env python3
"""SIGINT and SIGTERM stop `rodbed run` at the end of a step with a checkpoint, print the exact
command that continues it and exit 130 / 143; the printed command finishes the run with one
seamless time series. `rodbed pack` stops with 130 / 143 and says that it starts afresh."""
import json
import pathlib
import shlex
import signal
import subprocess
import sys
import tempfile

from tiny_case import TINY, Checks, pack, rows, wait_for, write_case

rodbed = sys.argv[1]
check = Checks()

with tempfile.TemporaryDirectory() as tmp:
    case = write_case(tmp)
    packed = pack(rodbed, case, tmp)
    end = 0.1
    for sig, code in [(signal.SIGINT, 130), (signal.SIGTERM, 143)]:
        out = pathlib.Path(tmp) / f"out_{sig.name}"
        series = out / "timeseries.csv"
        proc = subprocess.Popen([rodbed, "run", str(case), "--from", str(packed), "--out",
                                 str(out), "--quiet", "--set", f"time.end={end}"],
                                stdout=subprocess.PIPE, stderr=subprocess.PIPE, text=True)
        wait_for(lambda: series.exists() and len(rows(series)) >= 5, 60, "rows of the run")
        proc.send_signal(sig)
        _, err = proc.communicate(timeout=60)
        summary = json.loads((out / "summary.json").read_text())
        check(proc.returncode == code, f"{sig.name}: exit {code} (got {proc.returncode})")
        check(summary["status"] == "interrupted" and 0 < summary["time_s"] < end,
              f"{sig.name}: summary says interrupted at {summary.get('time_s')} s")
        check((out / "checkpoint.h5").exists() and sig.name in err,
              f"{sig.name}: a checkpoint is written and the signal named: {err.strip()[:300]}")
        lines = err.splitlines()
        again = lines[lines.index("rodbed: continue with:") + 1].strip() \
            if "rodbed: continue with:" in lines else ""
        check("--from" in again and str(out / "checkpoint.h5") in again,
              f"{sig.name}: the continuation command is printed: {again}")
        if not again:
            continue
        res = subprocess.run(shlex.split(again), capture_output=True, text=True, timeout=300)
        summary = json.loads((out / "summary.json").read_text())
        check(res.returncode == 0 and summary["status"] == "completed",
              f"{sig.name}: the printed command finishes the run ({res.stderr.strip()[:200]})")
        times = [float(r.split(",")[0]) for r in rows(series)]
        steps = [round(t / 1e-3) for t in times]
        check(steps == list(range(0, round(end / 1e-3) + 1)),
              f"{sig.name}: the continued time series has every row once, 0 to {end} s")

    # Packing: nothing to continue from, so it says how to start again.
    slow = pathlib.Path(tmp) / "slow.yaml"
    slow.write_text(TINY.replace("packing: {kinetic_energy_threshold: 1.0, max_time: 0.2}",
                                 "packing: {kinetic_energy_threshold: 1.0e-30, max_time: 50}"))
    proc = subprocess.Popen([rodbed, "pack", str(slow), "--out", f"{tmp}/slow", "--quiet"],
                            stdout=subprocess.PIPE, stderr=subprocess.PIPE, text=True)
    wait_for(lambda: (pathlib.Path(tmp) / "slow" / "case.yaml").exists(), 60, "the pack start")
    proc.send_signal(signal.SIGTERM)
    _, err = proc.communicate(timeout=60)
    check(proc.returncode == 143 and "cannot be continued" in err and "pack" in err,
          f"pack: SIGTERM gives exit 143 and says to pack afresh ({proc.returncode}: "
          f"{err.strip()[:200]})")
check.exit()
