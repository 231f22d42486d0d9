#!/usr/bin/python3
"""Several velocity sweeps in one figure, as the paper compares its drag models (Figs 13-16 of
Mahajan et al. 2018): mean pressure drop, its fluctuation, mean bed height and its fluctuation
against the superficial gas velocity, one line per sweep, with the bed weight per area.

usage: plot_sweeps_compare.py LABEL=SWEEP_CSV [LABEL=SWEEP_CSV ...] --out PNG [--bed-weight PA]
e.g.   plot_sweeps_compare.py HDF=validation/small_HDF_sweep_short/sweep.csv \\
           STE=validation/small_STE_sweep_short/sweep.csv --out validation/drag_models.png"""

import argparse

import numpy as np

from plotkit import plt, read_table, save

SMALL_BED_WEIGHT_PA = 766.7  # docs/validation-targets.md 3.8


def main():
    p = argparse.ArgumentParser(description=__doc__, formatter_class=argparse.RawTextHelpFormatter)
    p.add_argument("sweeps", nargs="+", metavar="LABEL=SWEEP_CSV")
    p.add_argument("--out", required=True, help="output PNG")
    p.add_argument("--bed-weight", type=float, default=SMALL_BED_WEIGHT_PA,
                   help=f"bed weight per area in Pa (default: the small bed's {SMALL_BED_WEIGHT_PA})")
    a = p.parse_args()
    fig, axes = plt.subplots(2, 2, figsize=(11, 8), sharex=True)
    panels = ((axes[0, 0], "pressure_drop_mean_pa", 1.0, "mean pressure drop (Pa)"),
              (axes[0, 1], "pressure_drop_std_pa", 1.0, "pressure-drop fluctuation, std (Pa)"),
              (axes[1, 0], "bed_height_mean_m", 1e3, "mean bed height (mm)"),
              (axes[1, 1], "bed_height_std_m", 1e3, "bed-height fluctuation, std (mm)"))
    markers = "os^vD<>"
    for n, spec in enumerate(a.sweeps):
        if "=" not in spec:
            p.error(f"{spec}: expected LABEL=SWEEP_CSV")
        label, path = spec.split("=", 1)
        t = read_table(path)
        order = np.argsort(t["velocity_m_s"])
        u = t["velocity_m_s"][order]
        for ax, column, scale, _ in panels:
            ax.plot(u, scale * t[column][order], marker=markers[n % len(markers)], label=label)
    axes[0, 0].axhline(a.bed_weight, color="tab:red", ls=":",
                       label=f"bed weight / area ({a.bed_weight:.0f} Pa)")
    for ax, _, _, ylabel in panels:
        ax.set_ylabel(ylabel)
        ax.set_ylim(bottom=0)
    for ax in axes[1]:
        ax.set_xlabel("superficial gas velocity U0 (m/s)")
    axes[0, 0].legend(fontsize=8, loc="upper left")
    fig.suptitle("velocity sweeps compared")
    save(fig, a.out)


if __name__ == "__main__":
    main()
