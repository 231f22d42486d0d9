#!/usr/bin/python3
"""Spatial autocorrelation of the front-wall orientation, S(r) = <cos 2(alpha_i - alpha_j)>
(style of Fig. 21 of Mahajan et al. 2018), for all rods, those near a side wall and those in
the centre."""

import os

import numpy as np

from plotkit import need, plt, read_table, run_args, save


def main():
    a = run_args(__doc__, "coalignment.png")
    t = read_table(need(os.path.join(a.analysis, "coalignment.csv")))
    fig, ax = plt.subplots(figsize=(6, 4))
    r = 1e3 * t["r_m"]
    for name, style in (("all", "k-o"), ("side", "b--s"), ("centre", "r-.^")):
        s = t["S_" + name]
        ok = np.isfinite(s)
        if ok.any():
            ax.plot(r[ok], s[ok], style, ms=3, label=name)
    ax.axhline(0, color="0.5", lw=0.5)
    ax.set_xlabel("in-plane distance r (mm)")
    ax.set_ylabel("S(r) = <cos 2(alpha_i - alpha_j)>")
    ax.set_ylim(-0.2, 1.05)
    ax.legend(fontsize=8)
    save(fig, a.out)


if __name__ == "__main__":
    main()
