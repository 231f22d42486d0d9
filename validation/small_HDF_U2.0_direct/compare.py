#!/usr/bin/python3
"""Pressure drop and bed height of the direct-solver run against validation/small_HDF_U2.0
(hypre PCG + PFMG), with the window means and their batch-means standard errors.
usage: compare.py  (from the repository root; writes validation/small_HDF_U2.0_direct/compare.png)"""
import csv
import os
import sys

here = os.path.dirname(os.path.abspath(__file__))
sys.path.insert(0, os.path.join(here, "..", "..", "tools"))
from batch_means import batch_means_error  # noqa: E402
from plotkit import plt, save  # noqa: E402

RUNS = (("hypre PCG (e5b3cac)", os.path.join(here, "..", "small_HDF_U2.0", "timeseries.csv")),
        ("direct (de93366)", os.path.join(here, "timeseries.csv")))
WINDOW = (0.8, 2.0)
fig, axes = plt.subplots(2, 1, figsize=(9, 6), sharex=True)
for label, path in RUNS:
    rows = list(csv.DictReader(open(path, encoding="utf-8")))
    t = [float(r["time_s"]) for r in rows]
    for ax, key, scale in ((axes[0], "pressure_drop_pa", 1.0), (axes[1], "bed_height_m", 1e3)):
        x = [scale * float(r[key]) for r in rows]
        inside = [v for ti, v in zip(t, x) if WINDOW[0] <= ti <= WINDOW[1]]
        mean = sum(inside) / len(inside)
        se = batch_means_error(inside)["se"]
        line, = ax.plot(t, x, lw=0.6, label=f"{label}: {mean:.1f} +- {se:.1f}")
        ax.hlines(mean, *WINDOW, color=line.get_color(), ls="--")
        print(f"{label} {key}: {mean:.2f} +- {se:.2f} over {WINDOW[0]}-{WINDOW[1]} s")
axes[0].set_ylabel("pressure drop (Pa)")
axes[1].set_ylabel("bed height (mm)")
axes[1].set_xlabel("time (s)")
for ax in axes:
    ax.axvspan(*WINDOW, color="grey", alpha=0.1)
    ax.legend(fontsize=8)
save(fig, os.path.join(here, "compare.png"))
