#!/usr/bin/env python3
"""`mpirun rodbed run` of the DEM (gas off) on the packed small bed, checked as a user sees it:
- a run checkpointed at 2 processes and continued at 2 ends bit for bit where the uninterrupted
  run ends (every particle, contact and neighbour dataset);
- the same checkpoint loaded at 3 processes and at 1 and saved at once (no step) gives the same
  rods, contacts and list reference: the file does not depend on the process count;
- one time series, one summary, one snapshot collection, written once;
- bad input stops all processes with one message and exit code 2: more processes than the grid
  can be cut into, a ghost width wider than a block, another case's checkpoint;
- a coupled run (gas whole on every process, and cut): continued at 2 bit for bit, at 1 and 3;
- `rodbed sweep --ranks 2`: a point stopped by a signal continues from its checkpoint;
- `mpirun rodbed pack`: the pour follows one process's, the packed bed is one process's within
  the scatter between seeds, and runs at other process counts.
Usage: check_mpi_runs.py RODBED MPIEXEC SOURCE_DIR TEST_MPI"""
import json
import os
import pathlib
import signal
import subprocess
import sys
import tempfile
import time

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
    wide = run(2, tmp / "wide", packed, 0.001, "--set", "neighbour.skin=0.6")
    text = wide.stdout + wide.stderr
    check(wide.returncode == 2 and "ghost width (606 mm)" in text
          and text.count("rodbed: error") == 1,
          f"a ghost width wider than half the box at 2 processes: exit 2, one message "
          f"({text.strip()[-300:]})")
    foreign = subprocess.run([mpiexec, "--oversubscribe", "-np", "3", rodbed, "run",
                              str(source / "cases" / "large_bed.yaml"), "--from", str(packed),
                              "--out", str(tmp / "foreign"), "--quiet",
                              "--set", "gas.enabled=false", "--set", "coupling.enabled=false",
                              "--set", "time.end=0.001"],
                             capture_output=True, text=True, timeout=600, env=env)
    text = foreign.stdout + foreign.stderr
    check(foreign.returncode == 2 and str(packed.name) in text and "particles[0]" in text
          and text.count("rodbed: error") == 1,
          f"another case's checkpoint at 3 processes: exit 2, one message naming the file and "
          f"key ({text.strip()[-300:]})")
    # A coupled run, the gas whole on every process (the rods' deposits summed over all) and cut
    # along the rods' blocks (gas.over_processes): checkpointed at 2 processes and continued at 2
    # it ends bit for bit where the uninterrupted run ends, gas fields included; the checkpoint
    # continues at 1 and 3 processes, and loaded at 3 and saved at once its state is the saved one.
    def coupled(np_, out, start, end, spread):
        cmd = [mpiexec, "--oversubscribe", "-np", str(np_), rodbed, "run", str(case), "--from",
               str(start), "--out", str(out), "--threads", "1", "--quiet",
               "--set", "gas.inlet_velocity=2.0", "--set", f"time.end={end}",
               "--set", f"gas.over_processes={spread}",
               "--set", "output.checkpoint_interval=1", "--set", "output.snapshots=false"]
        return subprocess.run(cmd, capture_output=True, text=True, timeout=600, env=env)

    def gas_datasets(path):
        with h5py.File(path) as f:
            return {"gas/" + k: d[()] for k, d in f["gas"].items() if isinstance(d, h5py.Dataset)}

    for spread in ("whole", "cut"):
        cwhole = coupled(2, tmp / f"cwhole_{spread}", packed, 0.002, spread)
        check(cwhole.returncode == 0,
              f"coupled ({spread} gas), 2 processes, 0.002 s: exit 0 ({cwhole.stderr.strip()[-300:]})")
        cfirst = coupled(2, tmp / f"cfirst_{spread}", packed, 0.001, spread)
        csaved = tmp / f"cfirst_{spread}" / "checkpoint.h5"
        cmore = coupled(2, tmp / f"cmore_{spread}", csaved, 0.002, spread)
        check(cfirst.returncode == 0 and cmore.returncode == 0,
              f"coupled ({spread} gas), continued at 2: exit 0")
        a_end, b_end = tmp / f"cwhole_{spread}" / "checkpoint.h5", tmp / f"cmore_{spread}" / "checkpoint.h5"
        check(same(datasets(a_end), datasets(b_end)) and same(gas_datasets(a_end), gas_datasets(b_end)),
              f"coupled ({spread} gas), continued at 2 processes: rods and gas bit-identical to the "
              "uninterrupted run")
        for np_ in (1, 3):
            r = coupled(np_, tmp / f"cat{np_}_{spread}", csaved, 0.002, spread)
            check(r.returncode == 0, f"coupled ({spread} gas) checkpoint of 2 processes continued "
                                     f"at {np_}: exit 0 ({r.stderr.strip()[-200:]})")
        kept = tmp / f"kept_{spread}.h5"
        still = subprocess.run(
            [mpiexec, "--oversubscribe", "-np", "3", test_mpi,
             "--gtest_filter=DistributedCoupling.ResavesACoupledStateUnchanged"],
            capture_output=True, text=True, timeout=600,
            env=dict(env, RODBED_RESAVE_COUPLED_FROM=str(csaved), RODBED_RESAVE_COUPLED_TO=str(kept),
                     RODBED_RESAVE_SPREAD=spread))
        check(still.returncode == 0 and kept.exists() and same(gas_datasets(csaved), gas_datasets(kept))
              and same(datasets(csaved), datasets(kept)),
              f"coupled ({spread} gas) checkpoint of 2 processes loaded at 3 and saved: the same "
              f"rods and gas ({still.stdout.strip()[-200:]})")
        summary = json.loads((tmp / f"cwhole_{spread}" / "summary.json").read_text())
        check(summary["performance"]["processes"] == 2 and summary["rods"] == 8070
              and summary.get("pressure_drop_mean_pa", 0) > 0,
              f"coupled ({spread} gas) at 2 processes: one summary of the whole bed with its "
              "pressure drop")

    # rodbed sweep --ranks 2: each point an mpirun job; stopped by SIGTERM it keeps its
    # checkpoint, and the same command continues it to the end with one seamless time series.
    sweep_cmd = [rodbed, "sweep", str(case), "--set", f"initial_state={packed}",
                 "--set", "time.end=0.05", "--set", "output.snapshots=false",
                 "--set", "output.timeseries_interval=0.001", "--velocities", "2.0",
                 "--jobs", "1", "--ranks", "2", "--mpiexec", mpiexec, "--threads", "1",
                 "--out", str(tmp / "sweep")]
    series = tmp / "sweep" / "U_2.000" / "timeseries.csv"
    first_sweep = subprocess.Popen(sweep_cmd, stdout=subprocess.PIPE, stderr=subprocess.STDOUT,
                                   text=True, env=env)
    for _ in range(1200):  # until the point has stepped a few ms (at most 120 s)
        if series.exists() and len(series.read_text().splitlines()) > 4:
            break
        time.sleep(0.1)
    first_sweep.send_signal(signal.SIGTERM)
    text = first_sweep.communicate(timeout=600)[0]
    status = json.loads((tmp / "sweep" / "U_2.000" / "summary.json").read_text())["status"]
    check(first_sweep.returncode == 143 and "stopped with a checkpoint" in text
          and status == "interrupted",
          f"sweep --ranks 2 stopped by SIGTERM: exit 143, the point's checkpoint kept ({text[-300:]})")
    again = subprocess.run(sweep_cmd, capture_output=True, text=True, timeout=600, env=env)
    times = [float(r.split(",")[0]) for r in series.read_text().splitlines()[1:]]
    steps = [b - a for a, b in zip(times, times[1:])]
    check(again.returncode == 0 and "continuing U0 = 2.000" in again.stdout
          and abs(times[-1] - 0.05) < 1e-9 and min(steps) > 0.9e-3 and max(steps) < 1.1e-3,
          f"sweep --ranks 2 rerun: the point continued to 0.05 s, one row per ms throughout "
          f"({again.stdout[-300:]})")

    # Packing over processes: 1000 small-bed rods in a 0.03 m slice (as tests/integration's
    # PackBed). Every process inserts the same lattice and keeps its block.
    def pack(np_, out, *extra):
        cmd = [mpiexec, "--oversubscribe", "-np", str(np_), rodbed, "pack", str(case),
               "--out", str(out), "--threads", "1", "--quiet",
               "--set", "particles.0.count=1000", "--set", "domain.size=[0.03,0.014,1.0]",
               "--set", "gas.cells=[3,1,100]", *extra]
        return subprocess.run(cmd, capture_output=True, text=True, timeout=600, env=env)

    def rods(path):
        with h5py.File(path) as f:
            ids = f["particles/id"][()]
            order = np.argsort(ids, kind="stable")
            return ids[order], f["particles/position"][()][order], f["particles/velocity"][()][order]

    # The first 0.1 s of the pour (10^4 steps: the fall and the first impacts on the floor,
    # contacts across the cuts) follow one process's to round-off growth, which stays far below
    # 1e-9 m in that time (measured: equal to the bit at 2 and 3 processes).
    poured = {}
    for np_ in (1, 2, 3):
        r = pack(np_, tmp / f"pour{np_}", "--set", "packing.max_time=0.1",
                 "--set", "output.snapshots=false")
        check(r.returncode == 1 and "NOT settled" in r.stdout,
              f"0.1 s of pouring at {np_} process(es): written, not settled, exit 1")
        poured[np_] = rods(tmp / f"pour{np_}" / "packed.h5")
    for np_ in (2, 3):
        ids, x, v = poured[np_]
        check(np.array_equal(ids, np.arange(1000)) and np.abs(x - poured[1][1]).max() < 1e-9
              and np.abs(v - poured[1][2]).max() < 1e-6,
              f"0.1 s of pouring at {np_} processes: every rod once, positions within 1e-9 m "
              f"of one process's (largest {np.abs(x - poured[1][1]).max():.2e} m)")

    # A whole pack at 2 processes against one: the runs part chaotically once the bed piles up,
    # so the packed beds are two realisations. Five one-process seeds gave heights 43.7-44.2 mm
    # (sd 0.2 mm) and solids fractions 0.5175-0.5237 (sd 0.0026): the two must agree within
    # 4 sd of a difference (4 sqrt(2) sd = 1.1 mm and 0.015).
    one, two = pack(1, tmp / "pack1"), pack(2, tmp / "pack2")
    check(one.returncode == 0 and two.returncode == 0,
          f"pack at 1 and 2 processes: settled, exit 0 ({two.stderr.strip()[-300:]})")
    summaries = [json.loads((tmp / d / "summary.json").read_text()) for d in ("pack1", "pack2")]
    a, b = summaries
    check(b["rods"] == 1000 and b["rods_outside"] == 0 and b["performance"]["processes"] == 2
          and b["max_overlap_fraction"] < 0.01,
          "pack at 2 processes: 1000 rods, none outside, overlaps under 1 % of d_p")
    check(abs(a["bed_height_m"] - b["bed_height_m"]) < 1.1e-3
          and abs(a["mean_solids_fraction"] - b["mean_solids_fraction"]) < 0.015,
          f"pack at 2 processes against 1: bed height {b['bed_height_m']:.4f} against "
          f"{a['bed_height_m']:.4f} m, solids fraction {b['mean_solids_fraction']:.4f} "
          f"against {a['mean_solids_fraction']:.4f}")
    ids, x, v = rods(tmp / "pack2" / "packed.h5")
    check(np.array_equal(ids, np.arange(1000)), "the packed state holds every rod once, by ID")
    frames = list((tmp / "pack2" / "snapshots").glob("rods_*.vtp"))
    check(len(frames) == 1, f"one snapshot of the packed bed ({len(frames)})")
    # the packed bed runs in one process and in three
    for np_ in (1, 3):
        r = subprocess.run([mpiexec, "--oversubscribe", "-np", str(np_), rodbed, "run", str(case),
                            "--from", str(tmp / "pack2" / "packed.h5"),
                            "--out", str(tmp / f"packrun{np_}"), "--threads", "1", "--quiet",
                            "--set", "particles.0.count=1000",
                            "--set", "domain.size=[0.03,0.014,1.0]", "--set", "gas.cells=[3,1,100]",
                            "--set", "gas.enabled=false", "--set", "coupling.enabled=false",
                            "--set", "time.end=0.001"],
                           capture_output=True, text=True, timeout=600, env=env)
        check(r.returncode == 0, f"run from the 2-process pack at {np_} process(es): exit 0 "
                                 f"({r.stderr.strip()[-200:]})")

print(f"{len(failures)} failed")
sys.exit(1 if failures else 0)
