#!/usr/bin/python3
"""Minimum fluidisation velocity from a velocity sweep: where the packed-bed pressure drop
reaches the fluidised plateau (the construction of Kunii & Levenspiel, Fluidization Engineering,
2nd ed., ch. 3; docs/validation.md).

- The packed-bed curve: dp = a U + b U^2 (the form of the Ergun equation at fixed voidage, a
  viscous and an inertial term; docs/model.md section 9, Eq. 30) by least squares through the
  packed points, or the line dp = a U through the origin where only one packed point exists.
- The plateau: the mean of the fluidised and bubbling points' pressure drops, each weighted by
  1 / SE^2 (batch-means standard errors, docs/model.md section 16); where the points scatter
  more than their SEs allow (reduced chi^2 > 1) the SE is scaled by sqrt(chi^2), so a plateau
  that is not flat does not claim a precision it lacks. Where some point lacks a reliable SE:
  the plain mean, with the larger of the scatter's SE and the part the reliable SEs carry,
  sqrt(sum SE_i^2) / n, stated as a lower bound.
- U_mf solves a U + b U^2 = plateau; its SE is the plateau's divided by the slope there,
  a + 2 b U_mf (the packed points are steady, their SE ~ 0 Pa; the fit's largest relative
  residual is reported to show how well the Ergun form carries them).

usage: minimum_fluidisation.py SWEEP_CSV [--ergun-umf M_S]"""

import argparse
import math
import sys

import numpy as np

from plotkit import read_table

PACKED = ("packed",)
PLATEAU = ("fluidised", "bubbling")


def packed_fit(u, dp):
    """(a, b) of dp = a u + b u^2 by least squares; b = 0 for a single point."""
    u = np.asarray(u, float)
    dp = np.asarray(dp, float)
    if len(u) == 0:
        raise ValueError("no packed point in the sweep: the packed-bed curve needs one at least")
    if len(u) == 1:
        return float(dp[0] / u[0]), 0.0
    design = np.column_stack([u, u * u])
    (a, b), *_ = np.linalg.lstsq(design, dp, rcond=None)
    return float(a), float(b)


def plateau(dp, se, reliable):
    """(mean, SE, reduced chi^2 or NaN, points without a reliable SE) of the plateau points."""
    dp = np.asarray(dp, float)
    se = np.asarray(se, float)
    if len(dp) == 0:
        raise ValueError("no fluidised or bubbling point in the sweep: there is no plateau")
    known = np.isfinite(se) & (se > 0) & np.asarray(reliable, bool)
    if bool(np.all(known)):
        w = 1 / se**2
        mean = float(np.sum(w * dp) / np.sum(w))
        error = float(1 / math.sqrt(np.sum(w)))
        chi2 = float(np.sum(w * (dp - mean) ** 2) / (len(dp) - 1)) if len(dp) > 1 else float("nan")
        if np.isfinite(chi2) and chi2 > 1:
            error *= math.sqrt(chi2)
        return mean, error, chi2, 0
    # The plain mean. Its SE is at least the scatter's, and at least what the points with a
    # reliable SE alone put into the mean, sqrt(sum SE_i^2) / n (the others add more, unknown):
    # two points that happen to agree must not hide the SE one of them is known to carry.
    mean = float(np.mean(dp))
    scatter = float(np.std(dp, ddof=1) / math.sqrt(len(dp))) if len(dp) > 1 else float("nan")
    carried = float(math.sqrt(np.sum(se[known] ** 2)) / len(dp)) if np.any(known) else float("nan")
    bounds = [x for x in (scatter, carried) if math.isfinite(x)]
    error = max(bounds) if bounds else float("nan")
    return mean, error, float("nan"), int(np.sum(~known))


def crossing(a, b, level):
    """The positive root of a U + b U^2 = level."""
    if b == 0:
        return level / a
    return (-a + math.sqrt(a * a + 4 * b * level)) / (2 * b)


def from_table(t):
    """U_mf and what it rests on, from a sweep table (the columns `rodbed sweep` writes)."""
    regime = [str(r) for r in t["regime"]]
    u = np.asarray(t["velocity_m_s"], float)
    dp = np.asarray(t["pressure_drop_mean_pa"], float)
    n = len(u)
    se = np.asarray(t["pressure_drop_se_pa"], float) if "pressure_drop_se_pa" in t else np.full(n, np.nan)
    rel = (np.asarray(t["pressure_drop_se_reliable"], float) == 1 if "pressure_drop_se_reliable" in t
           else np.zeros(n, bool))
    packed = [i for i in range(n) if regime[i] in PACKED]
    fluid = [i for i in range(n) if regime[i] in PLATEAU]
    a, b = packed_fit(u[packed], dp[packed])
    level, level_se, chi2, unknown = plateau(dp[fluid], se[fluid], [bool(rel[i]) for i in fluid])
    umf = crossing(a, b, level)
    fitted = a * u[packed] + b * u[packed] ** 2
    residual = float(np.max(np.abs(fitted / dp[packed] - 1))) if len(packed) > 1 else 0.0
    return {"u_mf": umf, "u_mf_se": level_se / (a + 2 * b * umf), "plateau_pa": level,
            "plateau_se_pa": level_se, "plateau_reduced_chi2": chi2,
            "plateau_points_without_se": unknown, "a": a, "b": b,
            "packed_points": len(packed), "plateau_points": len(fluid),
            "packed_fit_max_relative_residual": residual,
            "last_packed_m_s": float(max(u[packed])), "first_plateau_m_s": float(min(u[fluid]))}


def estimate(t):
    """from_table(t) where the sweep has a packed point and a fluidised one, else None."""
    regimes = [str(r) for r in t["regime"]] if "regime" in t else []
    if any(r in PACKED for r in regimes) and any(r in PLATEAU for r in regimes):
        return from_table(t)
    return None


def describe(r, ergun=None):
    """One line for a report."""
    text = (f"U_mf = {r['u_mf']:.3f} +- {r['u_mf_se']:.3f} m/s (SE), where the packed-bed curve "
            f"{r['a']:.1f} U + {r['b']:.1f} U^2 Pa ({r['packed_points']} packed points, largest "
            f"residual {100 * r['packed_fit_max_relative_residual']:.1f} %) meets the plateau "
            f"{r['plateau_pa']:.1f} +- {r['plateau_se_pa']:.1f} Pa ({r['plateau_points']} points)")
    if r.get("plateau_points_without_se", 0):
        n = r["plateau_points_without_se"]
        text += (f"; {n} plateau point{'s' if n > 1 else ''} without a reliable SE, so both SEs "
                 f"are lower bounds")
    if not (r["last_packed_m_s"] < r["u_mf"] < r["first_plateau_m_s"]):
        text += (f"; it lies outside the gap between the last packed point "
                 f"({r['last_packed_m_s']:.2f} m/s) and the first fluidised one "
                 f"({r['first_plateau_m_s']:.2f} m/s)")
    if ergun is not None:
        dev = r["u_mf"] / ergun - 1
        inside = abs(r["u_mf"] - ergun) <= 2 * r["u_mf_se"]
        text += (f"; the Ergun estimate {ergun:.3f} m/s is {100 * dev:+.1f} % away, "
                 f"{'inside' if inside else 'outside'} U_mf +- 2 SE")
    return text


def main():
    p = argparse.ArgumentParser(description=__doc__, formatter_class=argparse.RawTextHelpFormatter)
    p.add_argument("sweep_csv")
    p.add_argument("--ergun-umf", type=float, help="the Ergun estimate to compare with (m/s; "
                   "`rodbed info CASE` prints it)")
    a = p.parse_args()
    umf = estimate(read_table(a.sweep_csv))
    if umf is None:
        sys.exit(f"{a.sweep_csv}: U_mf needs a packed point and a fluidised one (column regime)")
    print(describe(umf, a.ergun_umf))


if __name__ == "__main__":
    main()
