"""Statistics a benchmark user can trust: paired bootstrap intervals and the interquartile mean.

Two controllers evaluated on the same grid meet the same seas (the same Hs, Tp and seed per run), so
their difference is measured run by run and the run-to-run spread of the seas cancels in part. The
uncertainty left is that of the few runs: :func:`paired_bootstrap` resamples the runs (pairs kept
together) with replacement and reports the percentile interval of a statistic of the two samples
(Efron & Tibshirani 1993, ch. 13). The interquartile mean (the mean of the middle 50% of the runs) is
the aggregate Agarwal et al. (2021, "Deep reinforcement learning at the edge of the statistical
precipice", NeurIPS) recommend for RL benchmarks: robust to one outlying run (a termination's large
penalty), and less noisy than the median.
"""

from __future__ import annotations

import numpy as np

BOOTSTRAP_RESAMPLES = 10_000
BOOTSTRAP_SEED = 0
STATISTICS = ("difference", "ratio", "relative")


def interquartile_mean(values) -> float:
    """The mean of the middle 50% of ``values``: the sorted sample without its ⌊n/4⌋ lowest and highest
    values (scipy's ``trim_mean(x, 0.25)``, rliable's IQM); the mean itself for n < 4."""
    x = np.sort(np.asarray(values, dtype=np.float64).ravel())
    if x.size == 0:
        raise ValueError("interquartile_mean of no values")
    if not np.all(np.isfinite(x)):
        raise ValueError("interquartile_mean: values must be finite")
    k = x.size // 4
    return float(x[k:x.size - k].mean())


def _statistic(a_mean, b_mean, kind: str):
    if kind == "difference":
        return a_mean - b_mean
    if kind == "ratio":
        return a_mean / b_mean
    return a_mean / b_mean - 1.0


def paired_bootstrap(a, b, kind: str = "difference", *, n_resamples: int = BOOTSTRAP_RESAMPLES,
                     seed: int = BOOTSTRAP_SEED, level: float = 0.95) -> dict:
    """A statistic of paired samples ``a`` and ``b`` (run i of one against run i of the other) with its
    percentile bootstrap interval.

    ``kind``: ``"difference"`` mean(a) − mean(b), ``"ratio"`` mean(a)/mean(b), ``"relative"``
    mean(a)/mean(b) − 1 (a relative difference: −0.3 is 30% below). Returns ``{"estimate", "low",
    "high", "level", "n", "resamples"}``; deterministic under ``seed``.
    """
    a = np.asarray(a, dtype=np.float64).ravel()
    b = np.asarray(b, dtype=np.float64).ravel()
    if kind not in STATISTICS:
        raise ValueError(f"kind = {kind!r} is not one of {STATISTICS}")
    if a.size != b.size or a.size < 2:
        raise ValueError(f"paired samples need the same length ≥ 2, got {a.size} and {b.size}")
    if not (np.all(np.isfinite(a)) and np.all(np.isfinite(b))):
        raise ValueError("paired_bootstrap: samples must be finite")
    # A ratio of means needs a positive reference mean (single runs may be negative: a rough sea's penalties
    # can outweigh its making way), in the sample and in every resample.
    if kind != "difference" and not b.mean() > 0.0:
        raise ValueError(f"a {kind} needs a positive reference mean of sample b (got {b.mean():g})")
    if not (isinstance(n_resamples, (int, np.integer)) and 100 <= n_resamples <= 10_000_000):
        raise ValueError(f"n_resamples = {n_resamples!r} is outside the valid range [100, 10 000 000]")
    if not 0.5 <= level < 1.0:
        raise ValueError(f"level = {level!r} is outside the valid range [0.5, 1)")
    rng = np.random.default_rng(seed)
    n = a.size
    stats = np.empty(n_resamples)
    chunk = max(1, 2_000_000 // n)  # bound the index array's memory
    for start in range(0, n_resamples, chunk):
        idx = rng.integers(0, n, size=(min(chunk, n_resamples - start), n))
        mean_b = b[idx].mean(axis=1)
        if kind != "difference" and np.any(mean_b <= 0.0):
            raise ValueError(f"a {kind} needs a positive reference mean of sample b in every resample (a resample's "
                             f"is {mean_b.min():g}): compare differences instead")
        stats[start:start + idx.shape[0]] = _statistic(a[idx].mean(axis=1), mean_b, kind)
    tail = 50.0 * (1.0 - level)
    low, high = np.percentile(stats, [tail, 100.0 - tail])
    return {"estimate": float(_statistic(a.mean(), b.mean(), kind)), "low": float(low), "high": float(high),
            "level": level, "n": int(n), "resamples": int(n_resamples)}


def wilson_interval(k: int, n: int, level: float = 0.95) -> dict:
    """A rate k/n (e.g. of nose-dives) with its Wilson score interval (Wilson 1927, "Probable inference, the
    law of succession, and statistical inference", JASA 22; scipy's ``binomtest(...).proportion_ci(method=
    "wilson")``): unlike the normal approximation it stays inside [0, 1] and is not empty at k = 0 (0 of 60
    still allows up to 6%). Returns ``{"k", "n", "rate", "low", "high", "level"}``."""
    from scipy.stats import binomtest

    if not (isinstance(n, (int, np.integer)) and n >= 1):
        raise ValueError(f"n = {n!r} must be a positive integer")
    if not (isinstance(k, (int, np.integer)) and 0 <= k <= n):
        raise ValueError(f"k = {k!r} is outside the valid range [0, n = {n}]")
    if not 0.5 <= level < 1.0:
        raise ValueError(f"level = {level!r} is outside the valid range [0.5, 1)")
    ci = binomtest(int(k), int(n)).proportion_ci(level, method="wilson")
    return {"k": int(k), "n": int(n), "rate": k / n, "low": float(ci.low), "high": float(ci.high), "level": level}


def run_key(run: dict) -> tuple:
    """What makes two runs the same sea: Hs, Tp and the seed (offset included)."""
    return (float(run["hs_m"]), float(run["tp_s"]), int(run["seed"]))


def paired_runs(runs_a: list[dict], runs_b: list[dict]) -> list[tuple[dict, dict]]:
    """The runs of ``a`` and ``b`` that met the same sea, paired in ``a``'s order (empty when a report
    predates per-run records, or when the two did not meet the same seas)."""
    by_key = {run_key(r): r for r in runs_b}
    return [(r, by_key[run_key(r)]) for r in runs_a if run_key(r) in by_key]
