#!/usr/bin/python3
"""Time-averaged particle velocity and solids mass flux in the front view (Eq. 32; style of
Figs 17-18 of Mahajan et al. 2018): left the velocity field, right the vertical mass flux with
the flux vectors."""

import os

import numpy as np

from plotkit import grid_from_columns, need, plt, read_table, run_args, save


def main():
    a = run_args(__doc__, "mass_flux.png")
    m = read_table(need(os.path.join(a.analysis, "mass_flux.csv")))
    xs, zs, (vx, vz, fx, fz, n) = grid_from_columns(
        m["x_m"], m["z_m"], m["velocity_x_m_s"], m["velocity_z_m_s"], m["mass_flux_x_kg_m2_s"],
        m["mass_flux_z_kg_m2_s"], m["rod_samples"])
    seen = n > 0
    # Show the region the rods visited, with a margin.
    rows = np.where(seen.any(axis=1))[0]
    top = zs[min(len(zs) - 1, rows.max() + 2)] if rows.size else zs[-1]
    X, Z = np.meshgrid(xs, zs)
    speed = np.where(seen, np.hypot(vx, vz), np.nan)
    fig, (ax1, ax2) = plt.subplots(1, 2, figsize=(8, 7), sharey=True)
    im1 = ax1.pcolormesh(1e3 * X, 1e3 * Z, speed, shading="nearest", cmap="viridis")
    ax1.quiver(1e3 * X[seen], 1e3 * Z[seen], vx[seen], vz[seen], color="w", scale_units="xy",
               angles="xy")
    fig.colorbar(im1, ax=ax1, label="particle speed (m/s)", orientation="horizontal", pad=0.08)
    ax1.set_title("particle velocity")
    lim = np.nanmax(np.abs(fz)) if np.any(np.isfinite(fz)) and np.nanmax(np.abs(fz)) > 0 else 1.0
    im2 = ax2.pcolormesh(1e3 * X, 1e3 * Z, fz, shading="nearest", cmap="RdBu_r", vmin=-lim,
                         vmax=lim)
    ax2.quiver(1e3 * X[seen], 1e3 * Z[seen], fx[seen], fz[seen], color="k", angles="xy")
    fig.colorbar(im2, ax=ax2, label="vertical solids mass flux (kg/m2/s)",
                 orientation="horizontal", pad=0.08)
    ax2.set_title("mass flux")
    for ax in (ax1, ax2):
        ax.set_xlabel("x (mm)")
        ax.set_aspect("equal")
        ax.set_ylim(0, 1e3 * top)
    ax1.set_ylabel("z (mm)")
    save(fig, a.out)


if __name__ == "__main__":
    main()
