#!/usr/bin/python3
"""Coordination number by height section (sections of half the bed width): left the 3D and 2D
values against height, right the 2D value of every frame and section against the section's
mean vertical velocity with a running mean and standard deviation (style of Figs 23-24 of
Mahajan et al. 2018)."""

import os

import numpy as np

from plotkit import need, plt, read_table, run_args, save


def running(x, y, bins=15):
    edges = np.linspace(np.nanmin(x), np.nanmax(x), bins + 1)
    centre, mean, std = [], [], []
    for lo, hi in zip(edges[:-1], edges[1:]):
        sel = (x >= lo) & (x <= hi)
        if sel.sum() >= 3:
            centre.append(0.5 * (lo + hi))
            mean.append(np.mean(y[sel]))
            std.append(np.std(y[sel]))
    return np.array(centre), np.array(mean), np.array(std)


def main():
    a = run_args(__doc__, "coordination.png")
    s = read_table(need(os.path.join(a.analysis, "coordination_sections.csv")))
    f = read_table(need(os.path.join(a.analysis, "coordination_frames.csv")))
    fig, (ax1, ax2) = plt.subplots(1, 2, figsize=(10, 4.5))
    zmid = 0.5e3 * (s["z_low_m"] + s["z_high_m"])
    ax1.plot(s["cn3d"], zmid, "k-o", label="3D")
    ax1.errorbar(s["cn2d"], zmid, xerr=s["cn2d_frame_std"], fmt="r-s", label="2D (3D / layers)")
    ax1.set_xlabel("mean coordination number")
    ax1.set_ylabel("section centre height (mm)")
    ax1.legend(fontsize=8)
    vz, cn = f["vz_m_s"], f["cn2d"]
    sc = ax2.scatter(vz, cn, c=1e3 * f["z_mid_m"], s=6, cmap="viridis")
    fig.colorbar(sc, ax=ax2, label="section height (mm)")
    if len(vz) >= 3 and np.nanmax(vz) > np.nanmin(vz):
        c, m, sd = running(vz, cn)
        ax2.plot(c, m, "k-", lw=1.5, label="running mean")
        ax2.plot(c, m + sd, "k--", lw=1, label="+- standard deviation")
        ax2.plot(c, m - sd, "k--", lw=1)
        ax2.legend(fontsize=8)
    ax2.set_xlabel("section mean vertical velocity (m/s)")
    ax2.set_ylabel("2D coordination number")
    save(fig, a.out)


if __name__ == "__main__":
    main()
