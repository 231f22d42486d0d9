"""The standard error of the mean of a correlated series from batch means, the batch length set
by Sokal's windowed integrated autocorrelation time: the estimator of `rodbed analyse`
(src/rodbed/analysis/batch_means.cpp, docs/model.md section 16), for the per-snapshot tables."""

import math

import numpy as np

WINDOW_FACTOR = 5.0   # Sokal's window: the smallest M with M >= 5 tau(M)
BATCH_TAUS = 5.0      # batch length in tau
MIN_BATCHES = 10      # fewer: flagged unreliable (the window is shorter than 50 tau)
MIN_SAMPLES = 100     # fewer: Sokal's tau is too rough to size the batches


def autocorrelation_time(x):
    """(tau, window M, converged): tau = 1 + 2 sum_{t<=M} rho(t) in samples."""
    x = np.asarray(x, dtype=float)
    n = len(x)
    if n < 2:
        return 1.0, 0, True
    if np.all(x == x[0]):  # constant (the rounded mean would leave a spurious fluctuation)
        return 1.0, 0, True
    d = x - x.mean()
    c0 = float(d @ d)
    tau = 1.0
    for lag in range(1, n // 4 + 1):
        tau += 2.0 * float(d[:-lag] @ d[lag:]) / c0
        if lag >= WINDOW_FACTOR * tau:
            return tau, lag, True
    return tau, n // 4, False


def batch_means_error(x):
    """dict(se, tau, batch_length, batches, reliable) of the mean of x (NaNs dropped)."""
    x = np.asarray(x, dtype=float)
    x = x[np.isfinite(x)]
    n = len(x)
    tau, _, converged = autocorrelation_time(x)
    t = max(tau, 1e-12)
    b = max(1, math.ceil(BATCH_TAUS * t))
    batches = n // b
    se = math.nan
    if batches >= 2:
        means = x[n - batches * b:].reshape(batches, b).mean(axis=1)
        se = float(np.sqrt(means.var(ddof=1) / batches))
    return {"se": se, "tau": tau, "batch_length": b, "batches": batches,
            "reliable": bool(converged and batches >= MIN_BATCHES and n >= MIN_SAMPLES)}
