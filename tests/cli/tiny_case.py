"""A small coupled case for the command-line fault tests: 120 rods in a narrow column with gas,
packed in a fraction of a second (the packing threshold is loose on purpose), so that a run of
a few hundred gas steps takes seconds."""
import pathlib
import subprocess
import time

TINY = """name: tiny
domain: {size: [0.02, 0.014, 0.12]}
particles: [{count: 120, diameter: 1.5e-3, length: 6.0e-3, density: 1395}]
gas: {cells: [4, 3, 24], inlet_velocity: 1.5}
time: {dem_step: 5.0e-6, gas_step: 1.0e-4, end: 0.04, average_start: 0.01}
packing: {kinetic_energy_threshold: 1.0, max_time: 0.2}
output: {snapshot_interval: 0.01, checkpoint_interval: 0.005, timeseries_interval: 0.001,
         snapshots: false}
threads: 1
"""


def write_case(folder, extra=""):
    """TINY (plus EXTRA YAML appended) as FOLDER/tiny.yaml."""
    path = pathlib.Path(folder) / "tiny.yaml"
    path.write_text(TINY + extra)
    return path


def pack(rodbed, case, folder):
    """Packs CASE into FOLDER/packed; returns the packed state."""
    out = pathlib.Path(folder) / "packed"
    res = subprocess.run([rodbed, "pack", str(case), "--out", str(out), "--quiet"],
                         capture_output=True, text=True, timeout=120)
    if res.returncode != 0:
        raise SystemExit(f"packing the tiny case failed: {res.stderr}")
    return out / "packed.h5"


def wait_for(condition, timeout, what):
    """Polls CONDITION until true; fails the test after TIMEOUT seconds."""
    end = time.monotonic() + timeout
    while time.monotonic() < end:
        if condition():
            return
        time.sleep(0.05)
    raise SystemExit(f"timed out waiting for {what}")


def rows(path):
    """Data lines of a time series (header dropped)."""
    return pathlib.Path(path).read_text().splitlines()[1:]


class Checks:
    def __init__(self):
        self.failures = []

    def __call__(self, cond, what):
        print(("ok   " if cond else "FAIL ") + what, flush=True)
        if not cond:
            self.failures.append(what)

    def exit(self):
        raise SystemExit(1 if self.failures else 0)
