#!/usr/bin/python3
"""Runs every tools/plot_*.py script and tools/report.py on small synthetic tables in the
formats `rodbed analyse` writes, and checks that each PNG exists and is a non-empty image.

usage: check_plots.py TOOLS_DIR"""

import os
import subprocess
import sys
import shutil
import tempfile

import numpy as np

PNG_MAGIC = b"\x89PNG\r\n\x1a\n"


def write(path, header, rows):
    os.makedirs(os.path.dirname(path), exist_ok=True)
    with open(path, "w", encoding="utf-8") as f:
        f.write(",".join(header) + "\n")
        for r in rows:
            f.write(",".join("" if (isinstance(v, float) and np.isnan(v)) else str(v) for v in r)
                    + "\n")


def make_run(run, u, rng):
    a = os.path.join(run, "analysis")
    t = np.arange(0, 2.0, 1e-3)
    dp = 766 * min(1.0, u / 1.0) + (30 * rng.standard_normal(t.size) if u > 1 else 0)
    h = 0.106 + (0.01 * rng.standard_normal(t.size) if u > 1 else 0)
    write(os.path.join(run, "timeseries.csv"), ["time_s", "pressure_drop_pa", "bed_height_m"],
          zip(t, np.broadcast_to(dp, t.shape), np.broadcast_to(h, t.shape)))
    regime = "bubbling" if u > 1 else "packed"
    columns = ["velocity_m_s", "pressure_drop_mean_pa", "pressure_drop_std_pa", "bed_height_mean_m",
               "bed_height_std_m", "regime", "window_start_s", "window_end_s", "samples",
               "bed_weight_pa"]
    row = [u, np.mean(dp), np.std(dp), 0.106, 0.01, regime, 1.0, 2.0, 1000, 766.7]
    if u > 1:  # the bubbling run with standard errors, the packed one as an older version wrote
        columns += ["pressure_drop_se_pa", "pressure_drop_autocorrelation_time_s",
                    "pressure_drop_se_reliable", "bed_height_se_m",
                    "bed_height_autocorrelation_time_s", "bed_height_se_reliable"]
        row += [1.0, 0.001, 1, 0.0005, 0.001, 1]
    write(os.path.join(a, "summary.csv"), columns, [row])
    nx, nz = 12, 120
    rows = []
    for k in range(nz):
        for i in range(nx):
            x, z = (i + 0.5) / nx * 0.1, (k + 0.5) / nz
            inside = z < 0.12
            vz = -0.2 * np.cos(2 * np.pi * x / 0.1) if inside else 0.0  # up the centre
            rows.append([x, z, 0.5 if inside else 0.0, 0.0, 1395 * 0.5 * vz, 0.01, vz,
                         10 if inside else 0])
    write(os.path.join(a, "mass_flux.csv"),
          ["x_m", "z_m", "solids_fraction", "mass_flux_x_kg_m2_s", "mass_flux_z_kg_m2_s",
           "velocity_x_m_s", "velocity_z_m_s", "rod_samples"], rows)
    alpha = -87.5 + 5 * np.arange(36)
    pdf = 1 + np.abs(alpha) / 30
    pdf /= pdf.sum() * 5
    write(os.path.join(a, "orientation_pdf.csv"),
          ["alpha_deg", "pdf_all", "pdf_side", "pdf_centre", "pdf_z_0.000_0.050",
           "pdf_z_0.050_0.100"], zip(alpha, pdf, pdf, pdf, pdf, pdf))
    write(os.path.join(a, "orientation_shares.csv"),
          ["group_index", "frames", "rods_per_frame", "standing_share", "standing_se",
           "lying_share", "lying_se", "se_reliable"],
          [[0, 50, 700, 0.3, 0.01, 0.4, 0.01, 1], [1, 50, 90, 0.6, np.nan, 0.2, 0.02, 0],
           [2, 50, 610, 0.25, 0.01, 0.45, 0.01, 1]])
    r = (np.arange(24) + 0.5) * 0.5e-3
    s = np.exp(-r / 1e-3)
    write(os.path.join(a, "coalignment.csv"),
          ["r_m", "S_all", "S_side", "S_centre", "pairs_all", "pairs_side", "pairs_centre"],
          zip(r, s, s, [np.nan] + list(s[1:]), r * 0 + 10, r * 0 + 5, r * 0 + 5))
    write(os.path.join(a, "coordination_sections.csv"),
          ["section", "z_low_m", "z_high_m", "frames", "rods_mean", "cn3d", "cn2d", "vz_m_s",
           "cn2d_frame_std"],
          [[0, 0, 0.05, 10, 4000, 6.0, 2.0, -0.01, 0.1], [1, 0.05, 0.1, 10, 3000, 4.5, 1.5, 0.05, 0.2]])
    frames = []
    for f in range(10):
        for sec in (0, 1, 2):
            vz = rng.normal(0, 0.2)
            frames.append([f * 0.05, sec, 0.025 + 0.05 * sec, 100, 5 + 3 * vz, (5 + 3 * vz) / 3, vz])
    write(os.path.join(a, "coordination_frames.csv"),
          ["time_s", "section", "z_mid_m", "rods", "cn3d", "cn2d", "vz_m_s"], frames)
    rods = []
    for n in range(300):
        ang = rng.uniform(0, np.pi)
        rods.append([rng.uniform(0.005, 0.095), rng.uniform(0, 0.014), rng.uniform(0.003, 0.11),
                     np.cos(ang), 0.0, np.sin(ang), rng.normal(0, 0.3), 6e-3, 1.5e-3])
    write(os.path.join(a, "snapshot_rods.csv"),
          ["x_m", "y_m", "z_m", "axis_x", "axis_y", "axis_z", "vz_m_s", "length_m", "diameter_m"],
          rods)
    write(os.path.join(a, "snapshot_voidage.csv"), ["x_m", "z_m", "voidage"],
          [[(i + 0.5) / nx * 0.1, (k + 0.5) / nz, 0.45 if k < 14 else 1.0]
           for k in range(nz) for i in range(nx)])
    write(os.path.join(a, "snapshot_info.csv"), ["time_s", "voidage_source", "width_m", "height_m"],
          [[1.95, "rods", 0.1, 1.0]])


def check_png(path):
    if not os.path.exists(path):
        raise SystemExit(f"FAIL: {path} was not written")
    with open(path, "rb") as f:
        head = f.read(8)
    if os.path.getsize(path) < 1000 or head != PNG_MAGIC:
        raise SystemExit(f"FAIL: {path} is not a non-empty PNG")
    print(f"ok: {os.path.basename(path)} ({os.path.getsize(path)} bytes)")


def main():
    tools = sys.argv[1]
    rng = np.random.default_rng(3)
    py = sys.executable
    with tempfile.TemporaryDirectory() as tmp:
        sweep = os.path.join(tmp, "sweep")
        velocities = (0.6, 2.6)
        for u in velocities:
            make_run(os.path.join(sweep, f"U_{u:.3f}"), u, rng)
        run = os.path.join(sweep, f"U_{velocities[-1]:.3f}")
        # Two snapshots' bed heights: 95 % of the solids below 120 and 140 mm -> 130 +- 10 mm.
        write(os.path.join(run, "analysis", "bed_height_frames.csv"),
              ["time_s", "bed_height_max_gradient_m", "bed_height_95pct_solids_m"],
              [[1.0, 0.11, 0.12], [1.5, 0.15, 0.14]])
        scripts = {"plot_timeseries.py": "timeseries.png", "plot_mass_flux.py": "mass_flux.png",
                   "plot_orientation.py": "orientation_pdf.png",
                   "plot_coalignment.py": "coalignment.png",
                   "plot_coordination.py": "coordination.png", "plot_snapshot.py": "snapshot.png"}
        found = sorted(f for f in os.listdir(tools) if f.startswith("plot_") and f.endswith(".py"))
        missing = set(found) - set(scripts) - {"plot_sweep.py", "plot_sweeps_compare.py",
                                               "plot_orientation_compare.py"}
        if missing:
            raise SystemExit(f"FAIL: no check for {sorted(missing)}")
        for script, png in scripts.items():
            subprocess.run([py, os.path.join(tools, script), run], check=True)
            check_png(os.path.join(run, "analysis", png))
        # gather_sweep.py: one row per analysed run, by velocity, in the sweep's columns.
        subprocess.run([py, os.path.join(tools, "gather_sweep.py"), sweep], check=True)
        with open(os.path.join(sweep, "sweep.csv"), encoding="utf-8") as f:
            gathered = [ln.rstrip("\n").split(",") for ln in f]
        if (gathered[0] != ["velocity_m_s", "pressure_drop_mean_pa", "pressure_drop_std_pa",
                            "bed_height_mean_m", "bed_height_std_m", "regime",
                            "pressure_drop_se_pa", "pressure_drop_se_reliable", "bed_height_se_m",
                            "bed_height_se_reliable"]
                or [r[0] for r in gathered[1:]] != ["0.6", "2.6"]
                or [r[5] for r in gathered[1:]] != ["packed", "bubbling"]
                or abs(float(gathered[1][3]) - 0.106) > 1e-12
                or gathered[1][6:] != ["", "", "", ""]
                or gathered[2][6:] != ["1", "1", "0.0005", "1"]):
            raise SystemExit(f"FAIL: gather_sweep.py wrote {gathered}")
        print("ok: gather_sweep.py")
        # The plateau (766.7 Pa +- 3 %, 23 Pa) judged on mean +- 2 SE: inside, outside, across
        # the edge, and with an unreliable SE.
        write(os.path.join(sweep, "sweep.csv"),
              ["velocity_m_s", "pressure_drop_mean_pa", "pressure_drop_std_pa",
               "bed_height_mean_m", "bed_height_std_m", "regime", "pressure_drop_se_pa",
               "pressure_drop_se_reliable", "bed_height_se_m", "bed_height_se_reliable"],
              [[0.6, 450.0, 1.0, 0.106, 0.0001, "packed", np.nan, np.nan, np.nan, np.nan],
               [2.6, 760.0, 60.0, 0.13, 0.01, "bubbling", 2.0, 1, 0.001, 1],
               [3.0, 700.0, 60.0, 0.13, 0.01, "bubbling", 5.0, 1, 0.001, 1],
               [3.4, 740.0, 60.0, 0.13, 0.01, "bubbling", 5.0, 1, 0.001, 1],
               [3.8, 760.0, 60.0, 0.13, 0.01, "bubbling", 2.0, 0, 0.001, 0]])
        subprocess.run([py, os.path.join(tools, "plot_sweep.py"), os.path.join(sweep, "sweep.csv")],
                       check=True)
        check_png(os.path.join(sweep, "sweep.png"))
        compare = os.path.join(tmp, "compare.png")
        subprocess.run([py, os.path.join(tools, "plot_sweeps_compare.py"),
                        "A=" + os.path.join(sweep, "sweep.csv"),
                        "B=" + os.path.join(sweep, "sweep.csv"), "--out", compare], check=True)
        check_png(compare)
        orientation = os.path.join(tmp, "orientation_compare.png")
        shares = os.path.join(tmp, "orientation_shares.csv")
        subprocess.run([py, os.path.join(tools, "plot_orientation_compare.py"),
                        "A=" + os.path.join(run, "analysis"), "B=" + os.path.join(run, "analysis"),
                        "--out", orientation, "--csv", shares], check=True)
        check_png(orientation)
        with open(shares, encoding="utf-8") as f:
            lines = f.read().splitlines()
        if len(lines) != 7 or not lines[2].startswith("A,side,50"):
            raise SystemExit(f"FAIL: plot_orientation_compare.py --csv wrote {lines}")
        subprocess.run([py, os.path.join(tools, "report.py"), sweep, "--ergun-umf", "1.05"],
                       check=True)
        with open(os.path.join(sweep, "report.md"), encoding="utf-8") as f:
            report = f.read()
        # The synthetic run circulates up the centre (cos profile) and its PDF peaks at lying.
        check_png(os.path.join(sweep, "orientation_by_velocity.png"))
        for needle in ("![sweep](sweep.png)", "mass_flux.png", "orientation_by_velocity.png", "U0 = 2.60 m/s: vertical mass flux",
                       "PDF peak at", "-> holds", "| 130.0 +- 10.0 |",
                       "U0 = 2.60 m/s (bubbling): 760 Pa (SE 2) = weight -0.9 %; the weight is "
                       "outside mean +- 2 SE -> holds",
                       "U0 = 3.00 m/s (bubbling): 700 Pa (SE 5) = weight -8.7 %; the weight is "
                       "outside mean +- 2 SE -> does not hold",
                       "U0 = 3.40 m/s (bubbling): 740 Pa (SE 5) = weight -3.5 %; the weight is "
                       "outside mean +- 2 SE -> cannot tell (within 2 SE)",
                       "U0 = 3.80 m/s (bubbling): 760 Pa (SE 2 (unreliable)) = weight -0.9 % -> "
                       "cannot tell (no reliable standard error",
                       "| 2.60 | 760.0 | 2.0 | 60.0 | 130.0 | 1.0 |",
                       "Pa (SE 1.0, std", "(SE 0.5, std 10.0), regime bubbling",
                       # one packed point: the line 750 U; the plateau, one SE unreliable: the
                       # plain mean 740 Pa, SE 28.3 / sqrt(4) = 14.1 Pa; U_mf 740 / 750
                       "## Minimum fluidisation", "U_mf = 0.987 +- 0.019 m/s (SE)",
                       "the Ergun estimate 1.050 m/s is -6.0 % away, outside U_mf +- 2 SE"):
            if needle not in report:
                shutil.copy(os.path.join(sweep, "report.md"), "/tmp/failed_report.md")
                raise SystemExit(f"FAIL: report.md lacks {needle!r}")
        print("ok: report.md")


if __name__ == "__main__":
    main()
