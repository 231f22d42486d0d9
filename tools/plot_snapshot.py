#!/usr/bin/python3
"""One snapshot in the front view (style of Fig. 12 of Mahajan et al. 2018): rods drawn as
segments coloured by their vertical velocity, next to the depth-averaged void fraction."""

import os

import numpy as np
from matplotlib.collections import LineCollection

from plotkit import grid_from_columns, need, plt, read_table, run_args, save


def main():
    a = run_args(__doc__, "snapshot.png")
    rods = read_table(need(os.path.join(a.analysis, "snapshot_rods.csv")))
    eps = read_table(need(os.path.join(a.analysis, "snapshot_voidage.csv")))
    info = read_table(need(os.path.join(a.analysis, "snapshot_info.csv")))
    width = info["width_m"][0]
    x, z = rods["x_m"], rods["z_m"]
    half = 0.5 * (rods["length_m"] - rods["diameter_m"])
    ax_x, ax_z = rods["axis_x"], rods["axis_z"]
    top = (np.nanmax(z) + 0.02) if len(z) else info["height_m"][0]
    fig, (ax1, ax2) = plt.subplots(1, 2, figsize=(8, 8), sharey=True)
    # Back rods first so the front layer is on top.
    order = np.argsort(-rods["y_m"]) if len(z) else np.array([], dtype=int)
    segs = np.stack([np.column_stack([x - half * ax_x, z - half * ax_z]),
                     np.column_stack([x + half * ax_x, z + half * ax_z])], axis=1)[order] * 1e3
    vz = rods["vz_m_s"][order]
    lim = max(np.nanmax(np.abs(vz)), 1e-6) if len(vz) else 1.0
    lc = LineCollection(segs, array=vz, cmap="coolwarm", clim=(-lim, lim), capstyle="round")
    ax1.add_collection(lc)
    ax1.set_xlim(0, 1e3 * width)
    ax1.set_ylim(0, 1e3 * top)
    ax1.set_aspect("equal")
    fig.canvas.draw()
    # Line width = rod diameter in display points.
    bbox = ax1.get_window_extent()
    pts_per_mm = bbox.width * 72 / fig.dpi / (1e3 * width)
    lw = pts_per_mm * 1e3 * np.nanmean(rods["diameter_m"]) if len(z) else 1.0
    lc.set_linewidth(lw)
    fig.colorbar(lc, ax=ax1, label="vertical velocity (m/s)", orientation="horizontal",
                 pad=0.08)
    ax1.set_title(f"rods, t = {info['time_s'][0]:.3f} s")
    xs, zs, (e,) = grid_from_columns(eps["x_m"], eps["z_m"], eps["voidage"])
    X, Z = np.meshgrid(xs, zs)
    im = ax2.pcolormesh(1e3 * X, 1e3 * Z, e, shading="nearest", cmap="jet", vmin=0.3, vmax=1.0)
    ax2.set_aspect("equal")
    ax2.set_xlim(0, 1e3 * width)
    fig.colorbar(im, ax=ax2, label="void fraction", orientation="horizontal", pad=0.08)
    ax2.set_title(f"void fraction ({info['voidage_source'][0]})")
    for ax in (ax1, ax2):
        ax.set_xlabel("x (mm)")
    ax1.set_ylabel("z (mm)")
    save(fig, a.out)


if __name__ == "__main__":
    main()
