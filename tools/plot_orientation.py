#!/usr/bin/python3
"""Orientation PDF (Eq. 33) of the rods near and parallel to the front wall (style of Figs
19-20 of Mahajan et al. 2018): top by position across the bed (all, near a side wall, centre),
bottom by height section. -90 and 90 deg are lying rods, 0 deg upright ones."""

import os

import numpy as np

from plotkit import need, plt, read_table, run_args, save


def main():
    a = run_args(__doc__, "orientation_pdf.png")
    t = read_table(need(os.path.join(a.analysis, "orientation_pdf.csv")))
    alpha = t["alpha_deg"]
    fig, (ax1, ax2) = plt.subplots(2, 1, figsize=(7, 7), sharex=True)
    for name, style in (("pdf_all", "k-"), ("pdf_side", "b--"), ("pdf_centre", "r-.")):
        if name in t:
            ax1.plot(alpha, t[name], style, label=name[4:])
    sections = [n for n in t if n.startswith("pdf_z_")]
    colours = plt.cm.viridis(np.linspace(0, 1, max(1, len(sections))))
    for name, c in zip(sections, colours):
        lo, hi = name[6:].split("_")
        ax2.plot(alpha, t[name], color=c, label=f"z {1e3 * float(lo):.0f}-{1e3 * float(hi):.0f} mm")
    for ax in (ax1, ax2):
        ax.set_ylabel("PDF (1/deg)")
        ax.set_xlim(-90, 90)
        ax.set_xticks(range(-90, 91, 30))
        ax.legend(fontsize=8)
    ax2.set_xlabel("orientation angle alpha (deg): 0 upright, +-90 lying")
    ax1.set_title("front-wall rods")
    save(fig, a.out)


if __name__ == "__main__":
    main()
