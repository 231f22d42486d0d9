#!/usr/bin/python3
"""tools/minimum_fluidisation.py against sweeps with a known answer: packed points on an exact
Ergun-form curve dp = a U + b U^2 and a plateau at the bed weight W give U_mf as the positive root
of b U^2 + a U = W (exactly without noise); with the plateau points drawn N(W, se), the estimate
must fall within 2 of its SEs of that root in about 95 % of sweeps (the SE is honest), and a
plateau that slopes more than its SEs allow must have its SE widened (reduced chi^2 > 1).

usage: check_minimum_fluidisation.py TOOLS_DIR"""

import math
import sys

import numpy as np

sys.path.insert(0, sys.argv[1])
from minimum_fluidisation import estimate, from_table  # noqa: E402

A, B, WEIGHT = 400.0, 150.0, 766.0  # Pa s/m, Pa s^2/m^2, Pa
PACKED_U = [0.2, 0.4, 0.6, 0.8, 1.0]
PLATEAU_U = [1.4, 1.6, 1.8, 2.0, 2.2, 2.4, 2.6]
TRUE_UMF = (-A + math.sqrt(A * A + 4 * B * WEIGHT)) / (2 * B)


def sweep(plateau_dp, se):
    u = PACKED_U + PLATEAU_U
    dp = [A * x + B * x * x for x in PACKED_U] + list(plateau_dp)
    return {"velocity_m_s": np.array(u), "pressure_drop_mean_pa": np.array(dp),
            "regime": np.array(["packed"] * len(PACKED_U) + ["bubbling"] * len(PLATEAU_U)),
            "pressure_drop_se_pa": np.array([0.001] * len(PACKED_U) + [se] * len(PLATEAU_U)),
            "pressure_drop_se_reliable": np.ones(len(u))}


def check(name, ok, detail):
    if not ok:
        raise SystemExit(f"FAIL: {name}: {detail}")
    print(f"ok: {name}: {detail}")


def main():
    r = from_table(sweep([WEIGHT] * len(PLATEAU_U), 10.0))
    check("exact without noise", abs(r["u_mf"] - TRUE_UMF) < 1e-9 * TRUE_UMF,
          f"{r['u_mf']:.12f} against {TRUE_UMF:.12f} m/s")
    check("fit recovers the curve", abs(r["a"] - A) < 1e-6 and abs(r["b"] - B) < 1e-6,
          f"a {r['a']:.9f}, b {r['b']:.9f}")
    # SE of the plateau: 10 / sqrt(7) Pa; of U_mf: that over the slope a + 2 b U_mf.
    expected_se = 10.0 / math.sqrt(len(PLATEAU_U)) / (A + 2 * B * TRUE_UMF)
    check("standard error propagated", abs(r["u_mf_se"] - expected_se) < 1e-9,
          f"{r['u_mf_se']:.6g} against {expected_se:.6g} m/s")

    rng = np.random.default_rng(11)
    trials, inside = 2000, 0
    for _ in range(trials):
        r = from_table(sweep(rng.normal(WEIGHT, 10.0, len(PLATEAU_U)), 10.0))
        inside += abs(r["u_mf"] - TRUE_UMF) <= 2 * r["u_mf_se"]
    coverage = inside / trials
    # The chi^2 widening only ever enlarges the SE, so coverage sits a little above 95 %;
    # binomial spread of 2000 trials about 0.5 %.
    check("2-SE coverage", 0.93 <= coverage <= 0.995, f"{100 * coverage:.1f} % of {trials} sweeps")

    sloped = [WEIGHT + 30.0 * (x - 2.0) for x in PLATEAU_U]  # +-18 Pa against SEs of 2 Pa
    r = from_table(sweep(sloped, 2.0))
    plain = 2.0 / math.sqrt(len(PLATEAU_U))
    check("a sloping plateau widens its SE", r["plateau_reduced_chi2"] > 10 and
          r["plateau_se_pa"] > 3 * plain,
          f"reduced chi^2 {r['plateau_reduced_chi2']:.1f}, SE {r['plateau_se_pa']:.2f} Pa "
          f"against {plain:.2f} from the SEs alone")

    r = from_table({**sweep([WEIGHT] * len(PLATEAU_U), 10.0),
                    "pressure_drop_se_reliable": np.zeros(len(PACKED_U) + len(PLATEAU_U))})
    check("without reliable SEs: the scatter's SE", r["plateau_se_pa"] == 0.0 and
          abs(r["u_mf"] - TRUE_UMF) < 1e-9, f"SE {r['plateau_se_pa']} Pa for identical points")

    # One plateau point with SE 25 Pa, one without: however well the two agree, the mean
    # carries at least 25 / 2 Pa, and the estimate says its SE is a lower bound.
    pair = {"velocity_m_s": np.array([0.8, 1.0, 1.2, 2.0]),
            "pressure_drop_mean_pa": np.array([A * 0.8 + B * 0.64, A + B, WEIGHT + 1, WEIGHT - 1]),
            "regime": np.array(["packed", "packed", "fluidised", "bubbling"]),
            "pressure_drop_se_pa": np.array([0.001, 0.001, np.nan, 25.0]),
            "pressure_drop_se_reliable": np.array([1, 1, 0, 1])}
    r = from_table(pair)
    check("a point without an SE: the known SEs bound it from below",
          abs(r["plateau_se_pa"] - 12.5) < 1e-9 and r["plateau_points_without_se"] == 1,
          f"SE {r['plateau_se_pa']:.3f} Pa against 25 / 2 (the scatter alone gives 1)")

    full = sweep([WEIGHT] * len(PLATEAU_U), 10.0)
    n_packed = len(PACKED_U)
    only_packed = {k: v[:n_packed] for k, v in full.items()}
    only_bubbling = {k: v[n_packed:] for k, v in full.items()}
    check("an estimate only where the sweep has packed and fluidised points",
          estimate(only_packed) is None and estimate(only_bubbling) is None and
          estimate({k: v for k, v in full.items() if k != "regime"}) is None and
          estimate(full) == from_table(full),
          "None without a packed point, a fluidised one or the regime column; else from_table")


if __name__ == "__main__":
    main()
