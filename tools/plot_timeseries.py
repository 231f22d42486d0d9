#!/usr/bin/python3
"""Pressure drop and bed height of a run against time, with the measuring window shaded and
the bed weight per area marked (style of Figs 13-16 of Mahajan et al. 2018, one velocity)."""

import os

import numpy as np

from plotkit import need, plt, read_table, run_args, save, solids_height_column


def main():
    a = run_args(__doc__, "timeseries.png")
    ts = read_table(need(os.path.join(a.run_dir, "timeseries.csv")))
    summary_path = os.path.join(a.analysis, "summary.csv")
    s = read_table(summary_path) if os.path.exists(summary_path) else None
    t = ts["time_s"]
    fig, (ax1, ax2) = plt.subplots(2, 1, figsize=(8, 6), sharex=True)
    ax1.plot(t, ts["pressure_drop_pa"], lw=0.6, color="k")
    ax1.set_ylabel("pressure drop (Pa)")
    ax2.plot(t, 1e3 * ts["bed_height_m"], lw=0.6, color="k")
    ax2.set_ylabel("bed height (mm)")
    ax2.set_xlabel("time (s)")
    if s is not None:
        t0, t1 = s["window_start_s"][0], s["window_end_s"][0]
        for ax in (ax1, ax2):
            ax.axvspan(t0, t1, color="0.9", zorder=0, label="measuring window")
        ax1.axhline(s["bed_weight_pa"][0], color="tab:red", ls="--", lw=1, label="bed weight / area")
        ax1.axhline(s["pressure_drop_mean_pa"][0], color="tab:blue", lw=1,
                    label=f"mean {s['pressure_drop_mean_pa'][0]:.0f} +- "
                          f"{s['pressure_drop_std_pa'][0]:.0f} Pa")
        ax2.axhline(1e3 * s["bed_height_mean_m"][0], color="tab:blue", lw=1,
                    label=f"mean {1e3 * s['bed_height_mean_m'][0]:.1f} +- "
                          f"{1e3 * s['bed_height_std_m'][0]:.1f} mm")
        ax1.set_title(f"U0 = {s['velocity_m_s'][0]:.2f} m/s, regime: {s['regime'][0]}")
        ax1.legend(fontsize=8, loc="best")
        ax2.legend(fontsize=8, loc="best")
    frames_path = os.path.join(a.analysis, "bed_height_frames.csv")
    if os.path.exists(frames_path):  # the snapshots' heights: the paper's rule and 95 % of solids
        h = read_table(frames_path)
        ax2.plot(h["time_s"], 1e3 * h["bed_height_max_gradient_m"], "o", ms=3, color="tab:orange",
                 label="snapshots, steepest fall of solids fraction")
        column, percent = solids_height_column(h)
        if column:
            ax2.plot(h["time_s"], 1e3 * h[column], "s", ms=3, color="tab:green",
                     label=f"snapshots, {percent} % of solids below")
        ax2.legend(fontsize=8, loc="best")
    if np.all(np.isnan(ts["bed_height_m"])):
        ax2.text(0.5, 0.5, "no bed height recorded", transform=ax2.transAxes, ha="center")
    save(fig, a.out)


if __name__ == "__main__":
    main()
