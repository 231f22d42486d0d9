#!/usr/bin/python3
"""Pressure drop and bed height of a velocity sweep (style of Figs 13-16 of Mahajan et al.
2018): time mean (black, left axis) and standard deviation of the fluctuations (grey, right
axis) against the superficial gas velocity, with the bed weight per area as a line and, where
the sweep has packed and fluidised points, the packed-bed curve and U_mf of
tools/minimum_fluidisation.py.

usage: plot_sweep.py SWEEP_CSV [--out PNG] [--bed-weight PA]"""

import argparse
import os

import numpy as np

import minimum_fluidisation
from plotkit import plt, read_table, save

SMALL_BED_WEIGHT_PA = 766.7  # docs/validation-targets.md 3.8: 8070 rods over 0.1 m x 0.014 m


def bed_weight_from_runs(sweep_dir):
    """The bed weight a run recorded in its analysis/summary.csv, if any run has one."""
    for name in sorted(os.listdir(sweep_dir)):
        p = os.path.join(sweep_dir, name, "analysis", "summary.csv")
        if os.path.exists(p):
            return float(read_table(p)["bed_weight_pa"][0])
    return None


def main():
    p = argparse.ArgumentParser(description=__doc__, formatter_class=argparse.RawTextHelpFormatter)
    p.add_argument("sweep_csv")
    p.add_argument("--out", help="output PNG (default: next to the CSV, sweep.png)")
    p.add_argument("--bed-weight", type=float,
                   help="bed weight per area in Pa (default: from the runs' summaries, else the "
                        f"small bed's {SMALL_BED_WEIGHT_PA} Pa)")
    a = p.parse_args()
    out = a.out or os.path.join(os.path.dirname(os.path.abspath(a.sweep_csv)), "sweep.png")
    t = read_table(a.sweep_csv)
    order = np.argsort(t["velocity_m_s"])
    u = t["velocity_m_s"][order]
    weight = a.bed_weight or bed_weight_from_runs(os.path.dirname(os.path.abspath(a.sweep_csv)))
    weight = weight or SMALL_BED_WEIGHT_PA

    fig, (ax1, ax2) = plt.subplots(2, 1, figsize=(7, 8), sharex=True)
    pairs = ((ax1, "pressure_drop_mean_pa", "pressure_drop_std_pa", 1.0, "pressure drop (Pa)"),
             (ax2, "bed_height_mean_m", "bed_height_std_m", 1e3, "bed height (mm)"))
    for ax, mean, std, scale, label in pairs:
        ax.plot(u, scale * t[mean][order], "ks-", label="mean")
        ax.set_ylabel(label)
        twin = ax.twinx()
        twin.plot(u, scale * t[std][order], "o--", color="0.55", label="fluctuation (std)")
        twin.set_ylabel("standard deviation", color="0.4")
        twin.set_ylim(bottom=0)
        ax.set_ylim(bottom=0)
    ax1.axhline(weight, color="tab:red", ls=":", label=f"bed weight / area ({weight:.0f} Pa)")
    umf = minimum_fluidisation.estimate(t)
    if umf is not None:
        grid = np.linspace(0, umf["u_mf"], 50)
        ax1.plot(grid, umf["a"] * grid + umf["b"] * grid ** 2, "-", color="tab:blue", lw=0.8,
                 label="packed-bed curve (Ergun form)")
        ax1.axvline(umf["u_mf"], color="tab:blue", ls="--", lw=0.8,
                    label=f"U_mf {umf['u_mf']:.2f} +- {umf['u_mf_se']:.2f} m/s (SE)")
    if "regime" in t:
        for x, r in zip(u, t["regime"][order]):
            ax1.annotate(str(r)[:1].upper(), (x, 0), xytext=(0, 3), textcoords="offset points",
                         ha="center", fontsize=7, color="0.3")
    ax1.legend(fontsize=8, loc="upper left")
    ax2.set_xlabel("superficial gas velocity U0 (m/s)")
    ax1.set_title("velocity sweep (letters: Packed / Fluidised / Bubbling)")
    save(fig, out)


if __name__ == "__main__":
    main()
