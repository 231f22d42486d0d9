#!/usr/bin/python3
"""Gathers a sweep folder (sweep.csv and the runs U_*/ analysed by `rodbed analyse`) into one
Markdown page: the sweep plot, each run's figures side by side, and the qualitative statements
of Mahajan et al. (2018) (docs/validation-targets.md section 2), each with the check that can be
made from the tables and its outcome.

usage: report.py SWEEP_DIR [--out REPORT_MD] [--ergun-umf M_S]"""

import argparse
import os
import subprocess
import sys

import numpy as np

from batch_means import batch_means_error
import minimum_fluidisation
from plotkit import plt, read_table, save, solids_height_column

HERE = os.path.dirname(os.path.abspath(__file__))
FIGURES = ("timeseries.png", "snapshot.png", "mass_flux.png", "orientation_pdf.png",
           "coalignment.png", "coordination.png")

# Statements of the seed paper, numbered as in docs/validation-targets.md section 2.
STATEMENTS = {
    1: "Two regimes: packed bed below U_mf, bubbling well above it, with gas pockets rising "
       "through the centre (time-averaged voidage in the bed higher in the central third than "
       "next to the side walls at the highest velocities).",
    2: "No channelling regime appears in the simulations (judged from the snapshots).",
    3: "Circulation: time-averaged vertical solids mass flux (Eq. 32) positive in the centre "
       "and negative along the side walls at the highest velocity.",
    4: "Simulated rods are more mobile than in the experiments (no experimental numbers are "
       "available; not checkable here).",
    5: "Without hydrodynamic torque, the orientation PDF of front-wall rods peaks at +-90 deg "
       "(lying) at all flow rates.",
    6: "The orientation autocorrelation decays within a distance much smaller than one rod "
       "length.",
    7: "Higher in the bed, rods move up in dense groups and rain down in dilute regions: the "
       "coordination number is higher for upward- than for downward-moving rods.",
    8: "Fluidised plateau: the pressure drop carries the bed weight per area (+-3 %, "
       "docs/validation-targets.md 3.8); the comparison with experiment needs the measured "
       "curves.",
}


def number(table, column, i=0):
    """table[column][i] as a float; NaN where the column is absent (tables of older versions)."""
    if table is None or column not in table or len(table[column]) <= i:
        return float("nan")
    try:
        return float(table[column][i])
    except ValueError:
        return float("nan")


def se_text(se, reliable, scale=1.0, digits=1):
    """A standard error for a table: '-' when there is none, marked when unreliable."""
    if not np.isfinite(se):
        return "-"
    return f"{scale * se:.{digits}f}" + ("" if reliable else " (unreliable)")


def tau_text(summary):
    tau = number(summary, "pressure_drop_autocorrelation_time_s")
    return f"; autocorrelation time of the pressure drop {tau:.3g} s" if np.isfinite(tau) else ""


def judge(margin, se, reliable):
    """The verdict on a statement that holds when MARGIN > 0, from mean +- 2 SE
    (docs/model.md section 16): holds when even margin - 2 SE > 0, does not hold when even
    margin + 2 SE < 0, cannot tell otherwise or without a reliable standard error."""
    if not np.isfinite(se) or not reliable:
        return "cannot tell (no reliable standard error: the window is too short)"
    if margin - 2 * se > 0:
        return "holds"
    if margin + 2 * se < 0:
        return "does not hold"
    return "cannot tell (within 2 SE)"


def runs_of(sweep_dir):
    """(velocity, run folder) of every analysed run, by velocity."""
    runs = []
    if os.path.isdir(os.path.join(sweep_dir, "analysis")):
        candidates = [sweep_dir]
    else:
        candidates = [os.path.join(sweep_dir, d) for d in sorted(os.listdir(sweep_dir))]
    for d in candidates:
        s = os.path.join(d, "analysis", "summary.csv")
        if os.path.exists(s):
            runs.append((float(read_table(s)["velocity_m_s"][0]), d))
    return sorted(runs)


def table_or_none(run, name):
    p = os.path.join(run, "analysis", name)
    return read_table(p) if os.path.exists(p) else None


def bed_top(run):
    s = table_or_none(run, "summary.csv")
    h = s["bed_height_mean_m"][0] if s is not None else np.nan
    return h if np.isfinite(h) and h > 0 else np.inf


def solids_height(run):
    """Mean, std and batch-means error over the snapshots of the height below which 95 % of the
    solids lie (bed_height_frames.csv), or None for an analysis without it."""
    t = table_or_none(run, "bed_height_frames.csv")
    column = solids_height_column(t)[0] if t is not None else None
    if column is None or len(t[column]) == 0:
        return None
    return float(np.mean(t[column])), float(np.std(t[column])), batch_means_error(t[column])


def thirds(table, column, run):
    """Mean of a mass_flux.csv column in the central third and the two outer columns of cells,
    over the bed region (below the mean bed height)."""
    x, z = table["x_m"], table["z_m"]
    width = np.max(x) + np.min(x)
    bed = z < bed_top(run)
    centre = bed & (np.abs(x - 0.5 * width) < width / 6)
    outer = bed & ((x == np.min(x)) | (x == np.max(x)))
    return np.nanmean(table[column][centre]), np.nanmean(table[column][outer])


def regime(run):
    s = table_or_none(run, "summary.csv")
    return str(s["regime"][0]) if s is not None else "unknown"


def fluidised(runs):
    """The runs whose bed the gas carries; statements about bubbling beds apply to these only."""
    return [(u, r) for u, r in runs if regime(r) in ("fluidised", "bubbling")]


def not_applicable(runs, fluid):
    if runs and not fluid:
        return ["no run is fluidised (all packed): the statement concerns bubbling beds"]
    return []


def check_voidage(runs):
    lines = []
    for u, run in fluidised(runs)[-2:]:
        m = table_or_none(run, "mass_flux.csv")
        if m is None:
            continue
        c, o = thirds(m, "solids_fraction", run)
        lines.append(f"U0 = {u:.2f} m/s: mean voidage centre {1 - c:.3f}, side walls {1 - o:.3f}"
                     f" -> {'holds' if 1 - c > 1 - o else 'does not hold'} on the means (the map "
                     "is time-averaged: no standard error)")
    return lines


def check_circulation(runs):
    if not fluidised(runs):
        return []
    u, run = fluidised(runs)[-1]
    m = table_or_none(run, "mass_flux.csv")
    if m is None:
        return []
    c, o = thirds(m, "mass_flux_z_kg_m2_s", run)
    ok = c > 0 > o
    return [f"U0 = {u:.2f} m/s: vertical mass flux centre {c:.3g}, side walls {o:.3g} kg/m2/s "
            f"-> {'holds' if ok else 'does not hold'} on the means (the map is time-averaged: "
            "no standard error)"]


def check_orientation(runs):
    lines = []
    for u, run in runs:
        t = table_or_none(run, "orientation_pdf.csv")
        if t is None or "pdf_all" not in t or not np.any(t["pdf_all"] > 0):
            continue
        peak = t["alpha_deg"][int(np.argmax(t["pdf_all"]))]
        lines.append(f"U0 = {u:.2f} m/s: PDF peak at {peak:+.1f} deg -> "
                     f"{'holds' if abs(peak) >= 75 else 'does not hold'}")
    return lines


def rod_length(run):
    r = table_or_none(run, "snapshot_rods.csv")
    return float(np.nanmedian(r["length_m"])) if r is not None and len(r["length_m"]) else None


def check_coalignment(runs):
    lines = []
    for u, run in fluidised(runs)[-1:]:
        t = table_or_none(run, "coalignment.csv")
        length = rod_length(run)
        if t is None or length is None:
            continue
        r, s = t["r_m"], t["S_all"]
        ok = np.isfinite(s)
        if not ok.any():
            continue
        far = s[ok & (r > length)]
        baseline = np.nanmean(far) if far.size else 0.0
        # Distance where S has lost half its excess over the far-field value.
        start = s[ok][0]
        half = baseline + 0.5 * (start - baseline)
        below = r[ok][s[ok] <= half]
        d = below[0] if below.size else np.inf
        lines.append(f"U0 = {u:.2f} m/s: S falls half-way to its far value {baseline:.2f} at "
                     f"r = {1e3 * d:.2f} mm, rod length {1e3 * length:.1f} mm -> "
                     f"{'holds' if d < 0.5 * length else 'does not hold'}")
    return lines


def check_coordination(runs):
    lines = []
    for u, run in fluidised(runs)[-1:]:
        f = table_or_none(run, "coordination_frames.csv")
        if f is None:
            continue
        upper = f["section"] >= 1
        up = f["cn2d"][upper & (f["vz_m_s"] > 0)]
        down = f["cn2d"][upper & (f["vz_m_s"] < 0)]
        if up.size == 0 or down.size == 0:
            lines.append(f"U0 = {u:.2f} m/s: not enough moving sections above the lowest one")
            continue
        # Per snapshot: rising minus falling mean CN; its standard error over the snapshots.
        diffs = []
        for t in np.unique(f["time_s"]):
            frame = upper & (f["time_s"] == t)
            fu, fd = f["cn2d"][frame & (f["vz_m_s"] > 0)], f["cn2d"][frame & (f["vz_m_s"] < 0)]
            if fu.size and fd.size:
                diffs.append(np.mean(fu) - np.mean(fd))
        e = batch_means_error(diffs) if diffs else {"se": np.nan, "reliable": False}
        margin = float(np.mean(diffs)) if diffs else np.nan
        lines.append(f"U0 = {u:.2f} m/s, sections above the lowest: mean 2D CN rising "
                     f"{np.mean(up):.2f}, falling {np.mean(down):.2f}; per snapshot rising minus "
                     f"falling {margin:.2f} (SE {se_text(e['se'], e['reliable'], digits=2)}, "
                     f"{len(diffs)} snapshots) -> {judge(margin, e['se'], e['reliable'])}")
    return lines


PLATEAU_TOLERANCE = 0.03  # docs/validation-targets.md 3.8


def check_plateau(sweep_csv, runs):
    """Within +-3 % of the bed weight, judged on mean +- 2 SE; and whether the weight itself lies
    inside mean +- 2 SE."""
    if not runs:
        return []
    weight = float(read_table(os.path.join(runs[0][1], "analysis", "summary.csv"))["bed_weight_pa"][0])
    lines = []
    source = read_table(sweep_csv) if os.path.exists(sweep_csv) else None
    rows = []
    if source is not None:
        for i in range(len(source["velocity_m_s"])):
            rows.append((source["velocity_m_s"][i], source["pressure_drop_mean_pa"][i],
                         source["regime"][i], number(source, "pressure_drop_se_pa", i),
                         number(source, "pressure_drop_se_reliable", i) == 1))
    else:
        for u, run in runs:
            s = read_table(os.path.join(run, "analysis", "summary.csv"))
            rows.append((u, s["pressure_drop_mean_pa"][0], s["regime"][0],
                         number(s, "pressure_drop_se_pa"), number(s, "pressure_drop_se_reliable") == 1))
    for u, dp, regime, se, reliable in rows:
        if str(regime) in ("fluidised", "bubbling"):
            dev = dp / weight - 1
            margin = PLATEAU_TOLERANCE * weight - abs(dp - weight)
            inside = (f"; the weight is {'inside' if abs(dp - weight) <= 2 * se else 'outside'} "
                      "mean +- 2 SE" if np.isfinite(se) and reliable else "")
            lines.append(f"U0 = {u:.2f} m/s ({regime}): {dp:.0f} Pa (SE {se_text(se, reliable, digits=0)})"
                         f" = weight {100 * dev:+.1f} %{inside} -> {judge(margin, se, reliable)}")
    return lines or ["no fluidised velocity in the sweep"]


def orientation_by_velocity(runs, png):
    """Front-wall orientation PDFs of all runs on one axis (style of Fig. 20 top); False if none."""
    fig, ax = plt.subplots(figsize=(7, 4))
    colours = plt.cm.plasma(np.linspace(0, 0.9, max(1, len(runs))))
    drawn = False
    for (u, run), colour in zip(runs, colours):
        t = table_or_none(run, "orientation_pdf.csv")
        if t is None or "pdf_all" not in t or not np.any(t["pdf_all"] > 0):
            continue
        ax.plot(t["alpha_deg"], t["pdf_all"], color=colour, label=f"U0 = {u:.2f} m/s")
        drawn = True
    if not drawn:
        plt.close(fig)
        return False
    ax.set_xlim(-90, 90)
    ax.set_xticks(range(-90, 91, 30))
    ax.set_xlabel("orientation angle alpha (deg): 0 upright, +-90 lying")
    ax.set_ylabel("PDF (1/deg)")
    ax.legend(fontsize=8)
    ax.set_title("front-wall rods at each velocity")
    save(fig, png)
    return True


def figure_rows(run):
    present = [f for f in FIGURES if os.path.exists(os.path.join(run, "analysis", f))]
    out = []
    for i in range(0, len(present), 3):
        chunk = present[i:i + 3]
        out.append("| " + " | ".join(f"![{f}]({os.path.relpath(os.path.join(run, 'analysis', f), REPORT_DIR)})"
                                     for f in chunk) + " |")
        if i == 0:
            out.insert(0, "| " + " | ".join(" " for _ in chunk) + " |")
            out.insert(1, "|" + "---|" * len(chunk))
    return out


REPORT_DIR = "."


def main():
    global REPORT_DIR
    p = argparse.ArgumentParser(description=__doc__, formatter_class=argparse.RawTextHelpFormatter)
    p.add_argument("sweep_dir")
    p.add_argument("--out", help="Markdown file (default SWEEP_DIR/report.md)")
    p.add_argument("--ergun-umf", type=float,
                   help="the Ergun U_mf estimate (m/s, `rodbed info CASE`) to compare with")
    a = p.parse_args()
    out = a.out or os.path.join(a.sweep_dir, "report.md")
    REPORT_DIR = os.path.dirname(os.path.abspath(out))
    runs = runs_of(a.sweep_dir)
    sweep_csv = os.path.join(a.sweep_dir, "sweep.csv")
    md = [f"# Analysis report: {os.path.basename(os.path.abspath(a.sweep_dir))}", ""]
    if os.path.exists(sweep_csv):
        png = os.path.join(a.sweep_dir, "sweep.png")
        subprocess.run([sys.executable, os.path.join(HERE, "plot_sweep.py"), sweep_csv, "--out", png],
                       check=True, stdout=subprocess.DEVNULL)
        md += ["## Velocity sweep", "", f"![sweep]({os.path.relpath(png, REPORT_DIR)})", ""]
        t = read_table(sweep_csv)
        heights = {round(u, 6): solids_height(run) for u, run in runs}
        md += ["| U0 (m/s) | dP mean (Pa) | dP SE (Pa) | dP std (Pa) | h mean (mm) | h SE (mm) | "
               "h std (mm) | h, 95 % of solids below (mm) | its SE (mm) | regime |",
               "|---|---|---|---|---|---|---|---|---|---|"]
        for i in np.argsort(t["velocity_m_s"]):
            h95 = heights.get(round(float(t["velocity_m_s"][i]), 6))
            h95_text = f"{1e3 * h95[0]:.1f} +- {1e3 * h95[1]:.1f}" if h95 else "-"
            h95_se = se_text(h95[2]["se"], h95[2]["reliable"], 1e3) if h95 else "-"
            dp_se = se_text(number(t, "pressure_drop_se_pa", i),
                            number(t, "pressure_drop_se_reliable", i) == 1)
            h_se = se_text(number(t, "bed_height_se_m", i),
                           number(t, "bed_height_se_reliable", i) == 1, 1e3)
            md.append(f"| {t['velocity_m_s'][i]:.2f} | {t['pressure_drop_mean_pa'][i]:.1f} | {dp_se} | "
                      f"{t['pressure_drop_std_pa'][i]:.1f} | {1e3 * t['bed_height_mean_m'][i]:.1f} | "
                      f"{h_se} | {1e3 * t['bed_height_std_m'][i]:.1f} | {h95_text} | {h95_se} | "
                      f"{t['regime'][i]} |")
        md += ["", "h: the paper's bed height (steepest fall of the solids fraction) from the time "
               "series; the 95 % height from the rod snapshots of the window (mean +- std). SE: "
               "standard error of the mean from batch means, batches of 5 integrated "
               "autocorrelation times (docs/model.md section 16); '(unreliable)' where the window "
               "holds fewer than 20 of them, '-' where none was computed.", ""]
        umf = minimum_fluidisation.estimate(t)
        if umf is not None:
            md += ["## Minimum fluidisation", "",
                   minimum_fluidisation.describe(umf, a.ergun_umf) + " "
                   "(tools/minimum_fluidisation.py: the packed-bed curve in the Ergun form, the "
                   + ("plain mean of the plateau)." if umf["plateau_points_without_se"]
                      else "plateau weighted by 1 / SE^2)."), ""]
    md += ["## Statements of the paper and what the results show", ""]
    fluid = fluidised(runs)
    checks = {1: check_voidage(runs) or not_applicable(runs, fluid),
              3: check_circulation(runs) or not_applicable(runs, fluid),
              5: check_orientation(runs),
              6: check_coalignment(runs) or not_applicable(runs, fluid),
              7: check_coordination(runs) or not_applicable(runs, fluid),
              8: check_plateau(sweep_csv, runs)}
    overlay = os.path.join(REPORT_DIR, "orientation_by_velocity.png")
    has_overlay = orientation_by_velocity(runs, overlay)
    for n, text in STATEMENTS.items():
        md.append(f"{n}. **{text}**")
        for line in checks.get(n, []) or ["no automatic check; see the figures"]:
            md.append(f"   - {line}")
        if n == 5 and has_overlay:
            md.append(f"\n   ![orientation by velocity]({os.path.relpath(overlay, REPORT_DIR)})")
    md.append("")
    for u, run in runs:
        md += [f"## U0 = {u:.2f} m/s ({os.path.relpath(run, REPORT_DIR)})", ""]
        s = read_table(os.path.join(run, "analysis", "summary.csv"))
        dp_se = se_text(number(s, "pressure_drop_se_pa"), number(s, "pressure_drop_se_reliable") == 1)
        h_se = se_text(number(s, "bed_height_se_m"), number(s, "bed_height_se_reliable") == 1, 1e3)
        md += [f"Window {s['window_start_s'][0]:.3g}-{s['window_end_s'][0]:.3g} s: pressure drop "
               f"{s['pressure_drop_mean_pa'][0]:.1f} Pa (SE {dp_se}, std "
               f"{s['pressure_drop_std_pa'][0]:.1f}; bed weight {s['bed_weight_pa'][0]:.1f} Pa), "
               f"bed height {1e3 * s['bed_height_mean_m'][0]:.1f} mm (SE {h_se}, std "
               f"{1e3 * s['bed_height_std_m'][0]:.1f}), regime {s['regime'][0]}{tau_text(s)}.", ""]
        md += figure_rows(run) + [""]
    with open(out, "w", encoding="utf-8") as f:
        f.write("\n".join(md) + "\n")
    print(f"wrote {out}")


if __name__ == "__main__":
    main()
