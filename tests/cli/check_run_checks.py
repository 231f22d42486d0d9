#!/usr/bin/env python3
"""Checks that used to come too late or never: gas.max_cfl stops a run with a checkpoint
(exit 1); a state that turns non-finite ends in the guard's message and last_good.h5, with the
gas on or off, never in solver noise; a case without rods fails at load, before any step;
time.average_start >= time.end is warned about once. (Case-file checks: cli.bad_cases.)"""
import json
import pathlib
import subprocess
import sys
import tempfile
import time

from tiny_case import Checks, pack, write_case

rodbed = sys.argv[1]
check = Checks()


def run(case, out, *extra):
    start = time.monotonic()
    res = subprocess.run([rodbed, "run", str(case), "--out", str(out), "--quiet", *extra],
                         capture_output=True, text=True, timeout=300)
    return res, res.stdout + res.stderr, time.monotonic() - start


with tempfile.TemporaryDirectory() as tmp:
    tmp = pathlib.Path(tmp)
    case = write_case(tmp)
    packed = str(pack(rodbed, case, tmp))

    res, text, _ = run(case, tmp / "cfl", "--from", packed, "--set", "gas.max_cfl=0.001")
    summary = json.loads((tmp / "cfl" / "summary.json").read_text())
    check(res.returncode == 1 and "gas.max_cfl" in res.stderr
          and (tmp / "cfl" / "checkpoint.h5").exists() and summary["status"] == "failed",
          f"gas.max_cfl exceeded: exit 1, checkpoint, named key ({res.returncode}: "
          f"{res.stderr.strip()[:200]})")

    for name, extra, says in [
            ("gas_gravity", ["--set", "gravity=[0,0,-1e300]"], "last good state"),
            ("gas_rods", ["--set", "gravity=[0,0,-1e300]", "--set", "gas.gravity=false"],
             "non-finite"),
            ("no_gas", ["--set", "gravity=[0,0,-1e300]", "--set", "gas.enabled=false"],
             "non-finite")]:
        out = tmp / name
        res, text, _ = run(case, out, "--from", packed, *extra)
        clean = not any(w in text for w in ["hypre", "Hypre", "max_size", "void fraction"])
        check(res.returncode == 1 and says in res.stderr and "last good state" in res.stderr
              and (out / "last_good.h5").exists() and clean,
              f"{name}: a non-finite state ends in the guard's message and last_good.h5 "
              f"({res.returncode}: {text.strip()[:300]})")

    empty = tmp / "no_rods.yaml"
    empty.write_text("particles: []\n")
    res, _, seconds = run(empty, tmp / "no_rods")
    check(res.returncode == 2 and "particles" in res.stderr and str(empty) in res.stderr
          and seconds < 20 and not (tmp / "no_rods" / "timeseries.csv").exists(),
          f"no rods: exit 2 at load, naming the file and key ({seconds:.1f} s)")

    res, _, _ = run(case, tmp / "window", "--from", packed, "--set", "time.end=0.003")
    warnings = [l for l in res.stderr.splitlines() if "warning" in l]
    check(res.returncode == 0 and len(warnings) == 1 and "time.average_start" in warnings[0],
          f"average_start >= end: one warning ({warnings})")

    # bench --coupled goes on from a run's gas state (a bubbling bed keeps bubbling) and starts
    # the gas hydrostatic only from a packed bed; a checkpoint of another grid is refused.
    res, _, _ = run(case, tmp / "gas_state", "--from", packed, "--set", "time.end=0.005")
    state = tmp / "gas_state" / "checkpoint.h5"

    def bench(start, *extra):
        r = subprocess.run([rodbed, "bench", str(case), "--from", str(start), "--coupled",
                            "--steps", "40", "--json", "--quiet", *extra],
                           capture_output=True, text=True, timeout=300)
        lines = r.stdout.strip().splitlines()
        return r, (json.loads(lines[-1]) if r.returncode == 0 and lines else {})

    from_run, j_run = bench(state)
    from_packed, j_packed = bench(packed)
    check(res.returncode == 0 and j_run.get("gas_start") == "checkpoint"
          and j_packed.get("gas_start") == "hydrostatic",
          f"bench --coupled: the run's gas state, or hydrostatic from a packed bed "
          f"({j_run.get('gas_start')}, {j_packed.get('gas_start')}: {from_run.stderr[:200]})")
    other, _ = bench(state, "--set", "gas.cells=[4,3,12]")
    check(other.returncode == 2 and "/gas/cells" in other.stderr and str(state) in other.stderr,
          f"bench --coupled from a checkpoint of another gas grid: exit 2 naming it "
          f"({other.returncode}: {other.stderr.strip()[:200]})")
check.exit()
