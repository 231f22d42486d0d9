#!/usr/bin/python3
"""Front-wall orientation of several runs in one figure (Eq. 33 of Mahajan et al. 2018, the
style of its Figs 19-20): top row the PDFs of all front-wall rods, of those near a side wall and
of those in the centre, one line per run; bottom row the shares of standing (|alpha| < 30 deg)
and lying (|alpha| > 60 deg) rods with error bars of two standard errors, against the 1/3 of a
uniform distribution. -90 and 90 deg are lying rods, 0 deg upright ones.

usage: plot_orientation_compare.py LABEL=ANALYSIS_DIR [LABEL=ANALYSIS_DIR ...] --out PNG
       [--csv CSV]   (the shares of every run and group as one table)"""

import argparse
import csv
import os

import numpy as np

from plotkit import plt, read_table, save

GROUPS = ("all", "side", "centre")


def main():
    p = argparse.ArgumentParser(description=__doc__, formatter_class=argparse.RawTextHelpFormatter)
    p.add_argument("runs", nargs="+", metavar="LABEL=ANALYSIS_DIR")
    p.add_argument("--out", required=True, help="output PNG")
    p.add_argument("--csv", help="write the shares of every run and group to this CSV")
    a = p.parse_args()
    runs = []
    for spec in a.runs:
        if "=" not in spec:
            p.error(f"{spec}: expected LABEL=ANALYSIS_DIR")
        label, path = spec.split("=", 1)
        runs.append((label, read_table(os.path.join(path, "orientation_pdf.csv")),
                     read_table(os.path.join(path, "orientation_shares.csv"))))
    fig, axes = plt.subplots(2, 3, figsize=(14, 8))
    for g, name in enumerate(GROUPS):
        ax = axes[0, g]
        for label, pdf, _ in runs:
            ax.plot(pdf["alpha_deg"], pdf["pdf_" + name], label=label)
        ax.axhline(1 / 180, color="grey", lw=0.8, ls=":", label="uniform")
        ax.set_title(f"front-wall rods: {name}")
        ax.set_xlim(-90, 90)
        ax.set_xticks(range(-90, 91, 30))
        ax.set_xlabel("alpha (deg)")
        ax.set_ylabel("PDF (1/deg)")
        ax.legend(fontsize=7)
    width = 0.8 / len(runs)
    rows = []
    for k, (what, ax) in enumerate((("standing", axes[1, 0]), ("lying", axes[1, 1]))):
        for n, (label, _, shares) in enumerate(runs):
            x = np.arange(len(GROUPS)) + (n - (len(runs) - 1) / 2) * width
            mean = shares[what + "_share"]
            se = shares[what + "_se"]
            ax.bar(x, mean, width, yerr=2 * np.nan_to_num(se, nan=0.0), capsize=3, label=label)
            for xi, m, s in zip(x, mean, se):  # too few frames for batch means
                if np.isnan(s):
                    ax.text(xi, m, "no SE", ha="center", va="bottom", fontsize=6)
            if k == 0:
                for g, name in enumerate(GROUPS):
                    rows.append([label, name, shares["frames"][g], shares["rods_per_frame"][g],
                                 shares["standing_share"][g], shares["standing_se"][g],
                                 shares["lying_share"][g], shares["lying_se"][g]])
        ax.axhline(1 / 3, color="grey", lw=0.8, ls=":", label="uniform")
        ax.set_xticks(range(len(GROUPS)), GROUPS)
        ax.set_ylabel(f"share {what} (+- 2 SE)")
        ax.legend(fontsize=7)
    axes[1, 2].axis("off")
    save(fig, a.out)
    if a.csv:
        with open(a.csv, "w", newline="") as f:
            w = csv.writer(f)
            w.writerow(["run", "group", "frames", "rods_per_frame", "standing_share",
                        "standing_se", "lying_share", "lying_se"])
            w.writerows(rows)


if __name__ == "__main__":
    main()
