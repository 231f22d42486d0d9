#!/usr/bin/env python3
"""One process per output folder: while a run writes into OUT, a second run, pack or sweep into
OUT stops at once with exit code 2, naming OUT and the first one's pid, and leaves the first
run's time series alone; once the first is killed (SIGKILL) the folder is free again."""
import os
import pathlib
import signal
import subprocess
import sys
import tempfile
import time

from tiny_case import Checks, pack, rows, wait_for, write_case

rodbed = sys.argv[1]
check = Checks()

with tempfile.TemporaryDirectory() as tmp:
    case = write_case(tmp)
    packed = pack(rodbed, case, tmp)
    out = pathlib.Path(tmp) / "out"
    first = subprocess.Popen([rodbed, "run", str(case), "--from", str(packed), "--out", str(out),
                              "--quiet", "--set", "time.end=100"],
                             stdout=subprocess.DEVNULL, stderr=subprocess.PIPE, text=True)
    series = out / "timeseries.csv"
    wait_for(lambda: series.exists() and len(rows(series)) >= 3, 60, "the first run's rows")
    for sub, extra in [("run", ["--from", str(packed)]), ("pack", []),
                       ("sweep", ["--velocities", "1.0"])]:
        before = len(rows(series))
        start = time.monotonic()
        res = subprocess.run([rodbed, sub, str(case), "--out", str(out), "--quiet", *extra],
                             capture_output=True, text=True, timeout=60)
        seconds = time.monotonic() - start
        check(res.returncode == 2 and str(out) in res.stderr
              and f"pid {first.pid}" in res.stderr and seconds < 20,
              f"a second {sub} into the folder stops at once, naming it and the pid "
              f"({res.returncode}, {seconds:.1f} s: {res.stderr.strip()[:200]})")
        after = rows(series)
        times = [float(r.split(",")[0]) for r in after]
        check(len(after) >= before and times == sorted(times) and len(set(times)) == len(times),
              f"the first run's time series is untouched by the second {sub}")
    check(first.poll() is None, "the first run is still running")
    os.kill(first.pid, signal.SIGKILL)
    first.wait(timeout=30)
    res = subprocess.run([rodbed, "run", str(case), "--from", str(packed), "--out", str(out),
                          "--quiet", "--set", "time.end=0.002"],
                         capture_output=True, text=True, timeout=120)
    check(res.returncode == 0, f"after SIGKILL of the holder the folder is free ({res.stderr})")
check.exit()
