#!/usr/bin/env python3
"""`mpirun rodbed run` of the DEM (gas off) on the packed small bed, checked as a user sees it:
- a run checkpointed at 2 processes and continued at 2 ends bit for bit where the uninterrupted
  run ends (every particle, contact and neighbour dataset);
- the same checkpoint loaded at 3 processes and at 1 and saved at once (no step) gives the same
  rods, contacts and list reference: the file does not depend on the process count;
- one time series, one summary, one snapshot collection, written once;
- bad input stops all processes with one message and exit code 2: more processes than the grid
  can be cut into, a run with the gas on (not yet spread over processes), packing (one process).
Usage: check_mpi_runs.py RODBED MPIEXEC SOURCE_DIR TEST_MPI"""
import os
import pathlib
import subprocess
import sys
import tempfile

import h5py
import numpy as np

rodbed, mpiexec, source, test_mpi = sys.argv[1], sys.argv[2], pathlib.Path(sys.argv[3]), sys.argv[4]
case = source / "cases" / "small_bed.yaml"
packed = source / "cases" / "packed" / "small_bed_seed1.h5"
env = dict(os.environ, OMPI_ALLOW_RUN_AS_ROOT="1", OMPI_ALLOW_RUN_AS_ROOT_CONFIRM="1",
           OMP_NUM_THREADS="1", OMP_WAIT_POLICY="PASSIVE")
failures = []


def check(ok, what):
    print(("ok   " if ok else "FAIL ") + what)
    if not ok:
        failures.append(what)


def run(np_, out, start, end, *extra):
    cmd = [mpiexec, "--oversubscribe", "-np", str(np_), rodbed, "run", str(case), "--from",
           str(start), "--out", str(out), "--threads", "1", "--quiet",
           "--set", "gas.enabled=false", "--set", "coupling.enabled=false",
           "--set", f"time.end={end}", "--set", "output.checkpoint_interval=1",
           "--set", "output.snapshot_interval=0.002", *extra]
    return subprocess.run(cmd, capture_output=True, text=True, timeout=600, env=env)


def datasets(path):
    """Particle, contact and neighbour-reference datasets, rods and records by ID."""
    out = {}
    with h5py.File(path) as f:
        ids = f["particles/id"][()]
        order = np.argsort(ids, kind="stable")
        for name, d in f["particles"].items():
            if isinstance(d, h5py.Dataset) and d.shape and d.shape[0] == len(ids):
                out["particles/" + name] = d[()][order]
        for name in ("position", "axis"):
            out["neighbours/" + name] = f["neighbours/" + name][()][order]
        c = f["contacts"]
        keys = np.lexsort((c["end"][()], c["wall"][()], c["id_j"][()], c["id_i"][()]))
        for name, d in c.items():
            out["contacts/" + name] = d[()][keys]
    return out


def same(a, b):
    return a.keys() == b.keys() and all(np.array_equal(a[k], b[k]) for k in a)


with tempfile.TemporaryDirectory() as tmp:
    tmp = pathlib.Path(tmp)
    whole = run(2, tmp / "whole", packed, 0.006)
    check(whole.returncode == 0, f"2 processes, 0.006 s: exit 0 ({whole.stderr.strip()[-300:]})")
    first = run(2, tmp / "first", packed, 0.003)
    check(first.returncode == 0, "2 processes, 0.003 s: exit 0")
    saved = tmp / "first" / "checkpoint.h5"
    with h5py.File(saved) as f:
        check(int(f["neighbours/ranks"][0]) == 2 and len(f["particles/id"]) == 8070
              and np.array_equal(f["particles/id"][()], np.arange(8070)),
              "the checkpoint holds every rod once, by ID, and the cut of 2 processes")
    more = run(2, tmp / "more", saved, 0.006)
    check(more.returncode == 0, "continued at 2 processes: exit 0")
    check(same(datasets(tmp / "whole" / "checkpoint.h5"), datasets(tmp / "more" / "checkpoint.h5")),
          "continued at 2 processes: bit-identical to the uninterrupted run")
    for np_ in (3, 1):
        resaved = tmp / f"resaved{np_}.h5"
        again = subprocess.run(
            [mpiexec, "--oversubscribe", "-np", str(np_), test_mpi,
             "--gtest_filter=DistributedDem.ResavesAStateUnchanged"], capture_output=True,
            text=True, timeout=600,
            env=dict(env, RODBED_RESAVE_FROM=str(saved), RODBED_RESAVE_TO=str(resaved)))
        check(again.returncode == 0 and resaved.exists(), f"loaded at {np_} process(es), saved")
        check(resaved.exists() and same(datasets(saved), datasets(resaved)),
              f"loaded at {np_} process(es) and saved: the same rods, contacts and reference")
        cont = run(np_, tmp / f"at{np_}", saved, 0.006)
        check(cont.returncode == 0, f"continued at {np_} process(es) to 0.006 s: exit 0")
    rows = (tmp / "whole" / "timeseries.csv").read_text().splitlines()
    check(len(rows) == 1 + 7 and rows[0].startswith("time"),
          f"one time series, a row per 1 ms ({len(rows)} lines)")
    frames = list((tmp / "whole" / "snapshots").glob("rods_*.vtp"))
    check(len(frames) == 4, f"one snapshot collection, 4 frames ({len(frames)})")

    too_many = run(4, tmp / "many", packed, 0.001, "--set", "gas.cells=[1,1,1]")
    text = too_many.stdout + too_many.stderr
    check(too_many.returncode == 2 and "ranks" in text and text.count("rodbed: error") == 1,
          f"4 processes on a 1x1x1 grid: exit 2, one message naming ranks ({text.strip()[-300:]})")
    gas = subprocess.run([mpiexec, "--oversubscribe", "-np", "2", rodbed, "run", str(case),
                          "--from", str(packed), "--out", str(tmp / "gas"), "--quiet",
                          "--set", "time.end=0.001"],
                         capture_output=True, text=True, timeout=600, env=env)
    text = gas.stdout + gas.stderr
    check(gas.returncode == 2 and "gas.enabled" in text and text.count("rodbed: error") == 1,
          f"gas on over 2 processes: exit 2, one message naming gas.enabled ({text.strip()[-300:]})")

    pack = subprocess.run([mpiexec, "--oversubscribe", "-np", "2", rodbed, "pack", str(case),
                           "--out", str(tmp / "pack"), "--quiet"],
                          capture_output=True, text=True, timeout=600, env=env)
    text = pack.stdout + pack.stderr
    check(pack.returncode == 2 and "without mpirun" in text and text.count("rodbed: error") == 1,
          f"pack over 2 processes: refused, exit 2, one message ({text.strip()[-200:]})")

print(f"{len(failures)} failed")
sys.exit(1 if failures else 0)
