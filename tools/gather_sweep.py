#!/usr/bin/python3
"""Writes DIR/sweep.csv, in the format `rodbed sweep` writes, from the analysed runs DIR/*/
(each with analysis/summary.csv from `rodbed analyse`): for velocity points that were run one
by one, with different lengths or continued from a checkpoint, rather than by one sweep.

usage: gather_sweep.py DIR
e.g.   gather_sweep.py validation/large_HDF"""

import argparse
import os

from plotkit import read_table

COLUMNS = ("velocity_m_s", "pressure_drop_mean_pa", "pressure_drop_std_pa", "bed_height_mean_m",
           "bed_height_std_m", "regime", "pressure_drop_se_pa", "pressure_drop_se_reliable",
           "bed_height_se_m", "bed_height_se_reliable")


def field(value):
    """A table field: strings as they are, numbers as %.9g, NaN (or absent) empty."""
    if isinstance(value, str):
        return value
    if value != value:  # NaN: a summary.csv from before the standard errors, or none computed
        return ""
    return f"{value:.9g}"


def main():
    p = argparse.ArgumentParser(description=__doc__, formatter_class=argparse.RawTextHelpFormatter)
    p.add_argument("sweep_dir")
    a = p.parse_args()
    rows = []
    for d in sorted(os.listdir(a.sweep_dir)):
        path = os.path.join(a.sweep_dir, d, "analysis", "summary.csv")
        if os.path.exists(path):
            s = read_table(path)
            rows.append([s[c][0] if c in s else float("nan") for c in COLUMNS])
    if not rows:
        raise SystemExit(f"{a.sweep_dir}: no */analysis/summary.csv (run `rodbed analyse` first)")
    rows.sort(key=lambda r: float(r[0]))
    out = os.path.join(a.sweep_dir, "sweep.csv")
    with open(out, "w", encoding="utf-8") as f:
        f.write(",".join(COLUMNS) + "\n")
        for r in rows:
            f.write(",".join(field(v) for v in r) + "\n")
    print(f"wrote {out} ({len(rows)} velocities)")


if __name__ == "__main__":
    main()
