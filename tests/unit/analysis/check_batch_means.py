#!/usr/bin/python3
"""tools/batch_means.py (the estimator report.py applies to per-snapshot tables) against series
with a known standard error of the mean: white noise, sigma / sqrt(N); AR(1) with coefficient
phi, sigma sqrt((1 + phi) / ((1 - phi) N)) less the batch-edge shortfall; and a window too short
for its autocorrelation time, which must be flagged (docs/model.md section 16).

usage: check_batch_means.py TOOLS_DIR"""

import math
import sys

import numpy as np

sys.path.insert(0, sys.argv[1])
from batch_means import batch_means_error  # noqa: E402


def ar1(phi, sigma, n, rng):
    e = rng.normal(0.0, sigma * math.sqrt(1 - phi * phi), n)
    x = np.empty(n)
    x[0] = rng.normal(0.0, sigma)
    for i in range(1, n):
        x[i] = phi * x[i - 1] + e[i]
    return x


def spread(batches):
    """Relative standard deviation of a batch-means SE from B near-independent batches."""
    return 1 / math.sqrt(2 * (batches - 1))


def check(name, ok, detail):
    if not ok:
        raise SystemExit(f"FAIL: {name}: {detail}")
    print(f"ok: {name}: {detail}")


def main():
    rng = np.random.default_rng(5)
    n = 20000
    e = batch_means_error(rng.normal(3.0, 2.0, n))
    ratio = e["se"] / (2.0 / math.sqrt(n))
    check("white noise", e["reliable"] and abs(ratio - 1) <= 4 * spread(e["batches"]),
          f"SE / (sigma / sqrt N) = {ratio:.4f}, {e['batches']} batches")

    phi, sigma, n = 0.9, 1.5, 200000
    tau = (1 + phi) / (1 - phi)
    e = batch_means_error(ar1(phi, sigma, n, rng))
    b = e["batch_length"]
    edge = 2 * phi * (1 - phi ** b) / (1 - phi) ** 2
    expected = math.sqrt(1 - edge / (b * tau))
    ratio = e["se"] / (sigma * math.sqrt(tau / n))
    check("AR(1)", e["reliable"] and b >= 5 * e["tau"]
          and abs(ratio - expected) <= 4 * spread(e["batches"]),
          f"tau {e['tau']:.2f} (exact {tau:.0f}), SE ratio {ratio:.4f} against {expected:.4f}")

    e = batch_means_error(ar1(0.995, 1.0, 2000, rng))  # 5 autocorrelation times
    check("short window flagged", not e["reliable"], f"tau {e['tau']:.0f} samples of 2000")


if __name__ == "__main__":
    main()
