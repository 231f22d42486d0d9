#!/usr/bin/env python3
"""`rodbed decompose` on the packed small bed: bisection balances the settled bed where equal z
slabs cannot, every rod has one owner, and a rank count the grid cannot be cut into is refused
with an error naming `ranks` (exit 2 when no count works, 0 when another does). With
`--cut-from`, the stale cut of the packed bed evaluated on itself is the fresh bisection exactly,
and the cut of another bed is evaluated on --from's rods."""
import json
import subprocess
import sys

rodbed, src = sys.argv[1], sys.argv[2]
case, state = f"{src}/cases/small_bed.yaml", f"{src}/cases/packed/small_bed_seed1.h5"
failures = []


def run(*args):
    return subprocess.run([rodbed, "decompose", case, "--from", state, *args],
                          capture_output=True, text=True, timeout=120)


def check(cond, what):
    print(("ok   " if cond else "FAIL ") + what)
    if not cond:
        failures.append(what)


r = run("--ranks", "2,4", "--json")
check(r.returncode == 0, "decompose --ranks 2,4 exits 0")
out = json.loads(r.stdout.strip().splitlines()[-1])
check(out["rods"] == 8070, "the state has 8070 rods")
for count in out["counts"]:
    n, bisection, slabs = count["ranks"], count["bisection"], count["slabs"]
    check(bisection["imbalance"] <= 1.1, f"{n} ranks: bisection imbalance "
          f"{bisection['imbalance']:.3f} <= 1.1")
    check(slabs["imbalance"] >= 0.9 * n, f"{n} ranks: equal z slabs put the bed on one rank "
          f"(imbalance {slabs['imbalance']:.3f})")
    for cut in (bisection, slabs):
        check(cut["rods_total"] == 8070, f"{n} ranks: 8070 rods owned in all")
    check(bisection["neighbours_per_rank_max"] >= 1 and bisection["ghost_rods_per_rank_max"] > 0,
          f"{n} ranks: bisection blocks have neighbours and ghosts")
    # what the ghost refresh packs (id 8 + shape 4 + 16 doubles) and the force and torque back
    check(bisection["bytes_per_step_per_rank_max"] ==
          (8 + 4 + 16 * 8 + 6 * 8) * bisection["ghost_rods_per_rank_max"],
          f"{n} ranks: 188 bytes per ghost")
check("bisection" in r.stdout and "z slabs" in r.stdout, "the table names both cuts")

bad = run("--ranks", "100000")
check(bad.returncode == 2, "an impossible rank count alone exits 2")
check("ranks:" in bad.stderr and "use at most" in bad.stderr,
      "the error names `ranks` and says how many fit")
mixed = run("--ranks", "2,100000", "--json")
check(mixed.returncode == 0, "one count that works is enough for exit 0")
counts = json.loads(mixed.stdout.strip().splitlines()[-1])["counts"]
check("error" in counts[1]["bisection"] and "imbalance" in counts[0]["bisection"],
      "the JSON has the error for the impossible count and numbers for the other")

# A stale cut made from the bed itself is the re-cut, number for number and block for block.
same = run("--ranks", "2,4,8", "--cut-from", state, "--json")
check(same.returncode == 0, "decompose --cut-from (the same bed) exits 0")
out = json.loads(same.stdout.strip().splitlines()[-1])
check(out["cut_from"]["state"] == state and out["cut_from"]["rods"] == 8070,
      "the JSON names the state the stale cut is made from")
for count in out["counts"]:
    n = count["ranks"]
    check(count["stale_cut"] == count["bisection"],
          f"{n} ranks: the stale cut of the packed bed on itself equals its bisection exactly")
check("stale cut" in same.stdout and "re-cut" in same.stdout,
      "the table names the stale cut and the re-cut")

# A stale cut from another packing: its blocks, this bed's rods and costs.
other = f"{src}/cases/packed/small_bed_seed1_table6_friction.h5"
diff = run("--ranks", "2,8", "--cut-from", other, "--json")
check(diff.returncode == 0, "decompose --cut-from (another bed) exits 0")
out = json.loads(diff.stdout.strip().splitlines()[-1])
check(out["cut_from"]["contacts_particle"] != out["contacts_particle"],
      "the stale cut's bed is the other one (its own contact count)")
for count in out["counts"]:
    n, stale, recut = count["ranks"], count["stale_cut"], count["bisection"]
    check(stale["rods_total"] == 8070, f"{n} ranks: the stale cut owns --from's 8070 rods")
    check(stale["cell_blocks"] != recut["cell_blocks"],
          f"{n} ranks: another bed's cut is not this bed's re-cut")
    check(stale["imbalance"] >= 1.0, f"{n} ranks: the stale cut's imbalance is a max / mean")
missing = run("--ranks", "2", "--cut-from", f"{src}/no_such_state.h5")
check(missing.returncode == 2 and "no_such_state.h5" in missing.stderr,
      "a missing --cut-from state exits 2 and is named")
sys.exit(1 if failures else 0)
