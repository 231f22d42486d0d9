#!/usr/bin/env python3
"""Independent check of a rodbed checkpoint with h5py.

usage: check_checkpoint.py CHECKPOINT.h5 EXPECTED.json

EXPECTED holds what the test stored: time, step counters, rng_state, rod ids, positions and
orientation quaternions (w,x,y,z), contact records and the gas voidage. Doubles must match
exactly (the JSON carries them with round-trip precision). Exit status 0 when all match.
"""
import json
import sys

import h5py
import numpy as np

failures = []


def check(condition, what):
    if not condition:
        failures.append(what)


def text(ds):
    v = ds[()]
    return v.decode() if isinstance(v, bytes) else str(v)


def main():
    path, expected_path = sys.argv[1], sys.argv[2]
    with open(expected_path) as f:
        e = json.load(f)
    with h5py.File(path, "r") as h:
        check(text(h["format"]) == "rodbed-checkpoint", "format")
        check(h["meta/time"][()] == e["time"], f"time {h['meta/time'][()]}")
        check(h["meta/dem_steps"][()] == e["dem_steps"], "dem_steps")
        check(h["meta/gas_steps"][()] == e["gas_steps"], "gas_steps")
        check(text(h["meta/rng_state"]) == e["rng_state"], "rng_state")
        check(h["particles/position"].dtype == np.float64, "position is not float64")
        check(np.array_equal(h["particles/id"][:], e["id"]), f"id {h['particles/id'][:]}")
        check(np.array_equal(h["particles/position"][:], np.array(e["position"])), "position")
        check(np.array_equal(h["particles/orientation"][:], np.array(e["orientation_wxyz"])),
              "orientation (w,x,y,z)")
        check(h["particles/n_owned"][()] == e["n_owned"], "n_owned")
        check(np.array_equal(h["contacts/id_i"][:], e["contact_id_i"]), "contacts/id_i")
        check(np.array_equal(h["contacts/id_j"][:], e["contact_id_j"]), "contacts/id_j")
        check(np.array_equal(h["contacts/tangential_displacement"][:],
                             np.array(e["contact_delta"])), "contacts/tangential_displacement")
        check(np.array_equal(h["gas/voidage"][:], e["voidage"]), "gas/voidage")
        check(list(h["gas/cells"][:]) == e["cells"], "gas/cells")
    for f in failures:
        print("FAIL:", f)
    print(f"check_checkpoint: {len(failures)} failures")
    return 1 if failures else 0


if __name__ == "__main__":
    sys.exit(main())
