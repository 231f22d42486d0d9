#!/usr/bin/env python3
"""--help and --version work, every subcommand is listed, `info --json` matches the
validation targets, and --set overrides reach the resolved case."""
import json
import subprocess
import sys

rodbed, src = sys.argv[1], sys.argv[2]
failures = []


def run(*args):
    return subprocess.run([rodbed, *args], capture_output=True, text=True, timeout=120)


def check(cond, what):
    print(("ok   " if cond else "FAIL ") + what)
    if not cond:
        failures.append(what)


h = run("--help")
check(h.returncode == 0, "--help exits 0")
for sub in ["info", "pack", "run", "bench", "sweep", "analyse", "decompose"]:
    check(sub in h.stdout, f"--help lists {sub}")
v = run("--version")
check(v.returncode == 0 and v.stdout.startswith("rodbed "), "--version prints the version")
j = run("info", f"{src}/cases/small_bed.yaml", "--json")
check(j.returncode == 0, "info --json exits 0")
info = json.loads(j.stdout)
check(abs(info["species"][0]["mass_kg"] - 1.355843e-5) < 1e-10, "small rod mass 1.356e-5 kg")
check(abs(info["pressure_drop_buoyant_pa"] - 766.04) < 0.05, "small bed plateau 766 Pa")
jl = json.loads(run("info", f"{src}/cases/large_bed.yaml", "--json").stdout)
check(abs(jl["pressure_drop_buoyant_pa"] - 2299.81) < 0.05, "large bed plateau 2300 Pa")
o = json.loads(run("info", f"{src}/cases/small_bed.yaml", "--json",
                   "--set", "particles.0.count=4035").stdout)
check(abs(o["pressure_drop_buoyant_pa"] - 766.04 / 2) < 0.05, "--set changes the rod count")
bad = run("info", f"{src}/cases/small_bed.yaml", "--set", "gas.inlet_velocity=-3")
check(bad.returncode == 2 and "gas.inlet_velocity" in bad.stderr, "bad --set gives exit 2")
sys.exit(1 if failures else 0)
