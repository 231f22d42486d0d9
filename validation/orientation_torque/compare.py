#!/usr/bin/python3
"""The orientation study's table: for each run of run.sh, the window means (batch-means standard
errors, docs/model.md section 16) of the inlet pressure drop and the bed height against the
buoyant bed weight per area, and the front-wall shares of standing (|alpha| < 30 deg) and lying
(|alpha| > 60 deg) rods, all / near a side wall / centre, from `rodbed analyse`. The small bed's
run without torque is also measured over 1.5-3.0 s, the window of the HDF 2.0 m/s point rerun,
against the committed ../small_HDF_U2.0 and ../small_HDF_U2.0_direct.

usage: compare.py [RUNS_DIR]   (default runs/orientation_torque, from the repository root; or
validation/orientation_torque, which holds each run's tables);
writes validation/orientation_torque/results.csv (printed as a Markdown table) and
standing_vs_time.png (the share of standing front-wall rods per frame, side and centre)."""
import csv
import os
import sys

here = os.path.dirname(os.path.abspath(__file__))
sys.path.insert(0, os.path.join(here, "..", "..", "tools"))
from batch_means import batch_means_error  # noqa: E402
from plotkit import plt, read_table, save  # noqa: E402

SETTINGS = ("none", "pitching", "pitching_rotational", "pitching_rotational_lift",
            "large_none")
GROUPS = ("all", "side", "centre")


def rows_of(path):
    with open(path, encoding="utf-8") as f:
        return list(csv.DictReader(f))


def window_stat(series, key, t0, t1, scale=1.0):
    inside = [scale * float(r[key]) for r in series if t0 <= float(r["time_s"]) <= t1]
    stat = batch_means_error(inside)
    return sum(inside) / len(inside), stat["se"], stat["reliable"]


def fmt(mean, se, digits=1):
    """mean +- SE; 'no SE' where the frames are too few for batch means."""
    if se != se:  # NaN
        return f"{mean:.{digits}f} (no SE)"
    return f"{mean:.{digits}f} +- {se:.{digits}f}"


def tables_of(runs_dir, setting):
    tables = os.path.join(runs_dir, setting, "analysis")
    return tables if os.path.isdir(tables) else os.path.join(runs_dir, setting)


def plot_standing_vs_time(runs_dir, settings):
    fig, axes = plt.subplots(1, 2, figsize=(13, 4.5), sharey=True)
    for setting in settings:
        frames = read_table(os.path.join(tables_of(runs_dir, setting), "orientation_frames.csv"))
        for ax, group in zip(axes, ("side", "centre")):
            share = frames["standing_" + group] / frames["rods_" + group]
            ax.plot(frames["time_s"], share, lw=0.9, label=setting)
    for ax, group in zip(axes, ("side", "centre")):
        ax.axhline(1 / 3, color="grey", lw=0.8, ls=":", label="uniform")
        ax.axvline(1.5, color="grey", lw=0.8)
        ax.set_title(f"front-wall rods near {'a side wall' if group == 'side' else 'the centre'}")
        ax.set_xlabel("time (s)")
        ax.legend(fontsize=7)
    axes[0].set_ylabel("share standing, |alpha| < 30 deg")
    save(fig, os.path.join(here, "standing_vs_time.png"))


def main():
    runs_dir = sys.argv[1] if len(sys.argv) > 1 else "runs/orientation_torque"
    table = []
    analysed = []
    for setting in SETTINGS:
        run = os.path.join(runs_dir, setting)
        tables = os.path.join(run, "analysis")  # a run folder; the committed copies are flat
        if not os.path.isdir(tables):
            tables = run
        if not os.path.exists(os.path.join(tables, "orientation_shares.csv")):
            print(f"compare: {run} is not analysed yet; skipped", file=sys.stderr)
            continue
        analysed.append(setting)
        summary = rows_of(os.path.join(tables, "summary.csv"))[0]
        series = rows_of(os.path.join(run, "timeseries.csv"))
        windows = [(float(summary["window_start_s"]), float(summary["window_end_s"]))]
        if setting == "none":
            windows.append((1.5, 3.0))
        shares = rows_of(os.path.join(tables, "orientation_shares.csv"))
        for t0, t1 in windows:
            dp, dp_se, dp_ok = window_stat(series, "pressure_drop_pa", t0, t1)
            h, h_se, h_ok = window_stat(series, "bed_height_m", t0, t1, 1e3)
            row = {"setting": setting, "window_start_s": t0, "window_end_s": t1,
                   "bed_weight_pa": float(summary["bed_weight_pa"]),
                   "pressure_drop_pa": dp, "pressure_drop_se_pa": dp_se,
                   "bed_height_mm": h, "bed_height_se_mm": h_se,
                   "se_reliable": int(dp_ok and h_ok)}
            if (t0, t1) == windows[0]:
                for g, name in enumerate(GROUPS):
                    s = shares[g]
                    for what in ("standing", "lying"):
                        row[f"{name}_{what}"] = float(s[f"{what}_share"])
                        row[f"{name}_{what}_se"] = float(s[f"{what}_se"] or "nan")
            table.append(row)
    if not table:
        sys.exit("compare: no analysed run")
    plot_standing_vs_time(runs_dir, analysed)
    keys = list(dict.fromkeys(k for row in table for k in row))
    with open(os.path.join(here, "results.csv"), "w", newline="", encoding="utf-8") as f:
        w = csv.DictWriter(f, fieldnames=keys, restval="")
        w.writeheader()
        w.writerows(table)
    print("| setting | window | pressure drop (Pa) | vs weight | bed height (mm) |"
          " standing: all / side / centre | lying: all / side / centre |")
    print("|---|---|---|---|---|---|---|")
    for r in table:
        ratio = r["pressure_drop_pa"] / r["bed_weight_pa"] - 1.0
        cells = [r["setting"], f"{r['window_start_s']:.1f}-{r['window_end_s']:.1f} s",
                 fmt(r["pressure_drop_pa"], r["pressure_drop_se_pa"]), f"{100 * ratio:+.1f} %",
                 fmt(r["bed_height_mm"], r["bed_height_se_mm"])]
        for what in ("standing", "lying"):
            if f"all_{what}" in r:
                cells.append(" / ".join(
                    fmt(100 * r[f"{g}_{what}"], 100 * r[f"{g}_{what}_se"]) + " %" for g in GROUPS))
            else:
                cells.append("")
        print("| " + " | ".join(cells) + " |")


if __name__ == "__main__":
    main()
