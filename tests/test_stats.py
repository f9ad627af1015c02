"""Statistics of the benchmark: the paired bootstrap interval on known cases, the interquartile mean,
pairing by sea, and each terminated run's cause and time in the evaluation reports."""

import csv
import json

import numpy as np
import pytest

from planing_env.agents.evaluate import EVAL_SEED_BASE, EvaluationReport, Grid, evaluate, paired_comparison
from planing_env.agents.stats import interquartile_mean, paired_bootstrap, paired_runs, wilson_interval


def test_the_interval_of_a_paired_mean_difference_covers_it_with_the_analytic_width():
    rng = np.random.default_rng(42)
    n, mu, sigma = 400, 0.5, 2.0
    b = rng.normal(10.0, 5.0, n)  # the seas' spread: shared by both, it cancels in the pairs
    a = b + rng.normal(mu, sigma, n)
    ci = paired_bootstrap(a, b, "difference")
    d = a - b
    assert ci["estimate"] == pytest.approx(d.mean(), rel=1e-12)
    assert ci["low"] < mu < ci["high"]
    # The normal-theory width 2 · 1.96 · s/√n, within 5% (10 000 resamples: the percentile's own error ~2%).
    analytic = 2 * 1.959964 * d.std(ddof=1) / np.sqrt(n)
    assert ci["high"] - ci["low"] == pytest.approx(analytic, rel=0.05)
    # Unpaired, the interval would be ~5× wider: the pairing is what the statistic uses.
    assert ci["high"] - ci["low"] < 0.5 * 2 * 1.96 * np.sqrt(a.var() / n + b.var() / n)
    assert paired_bootstrap(a, b, "difference") == ci  # fixed seed: the same interval every time


def test_the_interval_covers_the_true_value_at_its_level():
    # Coverage over many small samples (n = 30, as a grid's runs): a 95% interval covers ~95% of the time.
    rng = np.random.default_rng(7)
    trials, covered = 300, 0
    for k in range(trials):
        b = rng.normal(20.0, 2.0, 30)
        a = b * (1.0 + rng.normal(-0.2, 0.05, 30))  # a 20% reduction with noise: relative difference −0.2
        ci = paired_bootstrap(a, b, "relative", n_resamples=1000, seed=k)
        covered += ci["low"] < -0.2 < ci["high"]
    assert 0.90 <= covered / trials <= 0.99


def test_ratio_and_relative_difference_are_of_the_means():
    a, b = np.array([2.0, 4.0, 6.0]), np.array([1.0, 2.0, 2.0])
    assert paired_bootstrap(a, b, "ratio")["estimate"] == pytest.approx(12.0 / 5.0)
    assert paired_bootstrap(a, b, "relative")["estimate"] == pytest.approx(12.0 / 5.0 - 1.0)
    with pytest.raises(ValueError, match="kind"):
        paired_bootstrap(a, b, "median")
    with pytest.raises(ValueError, match="same length"):
        paired_bootstrap(a, b[:2])
    with pytest.raises(ValueError, match="positive reference"):
        paired_bootstrap(a, -b, "ratio")
    # A run of the reference may be negative (a rough sea's penalties); the ratio is of the means.
    c = np.array([2.0, 4.0, 6.0, 5.0, 3.0] * 4)
    d = np.array([3.0, -0.5, 4.0, 4.0, 2.0] * 4)
    assert paired_bootstrap(c, d, "ratio")["estimate"] == pytest.approx(c.mean() / d.mean())
    with pytest.raises(ValueError, match="every resample"):  # a reference whose resampled mean can be ≤ 0
        paired_bootstrap(np.ones(3), np.array([5.0, -4.9, 0.1]), "ratio")
    with pytest.raises(ValueError, match="n_resamples"):
        paired_bootstrap(a, b, n_resamples=10)


def test_the_interquartile_mean_drops_the_outer_quarters():
    assert interquartile_mean([1, 2, 3, 4]) == 2.5
    assert interquartile_mean([1, 2, 3, 4, 5, 6, 7, 8]) == 4.5
    # One run's termination penalty moves the mean by hundreds and the IQM by little.
    returns = [1600.0] * 23 + [-15000.0]
    assert np.mean(returns) < 1000 and interquartile_mean(returns) == 1600.0
    with pytest.raises(ValueError):
        interquartile_mean([])


def test_a_rate_has_the_wilson_interval_scipy_gives():
    """The nose-dive rate's interval against a real peer (scipy's binomtest, method 'wilson'), at k = 0 (not
    empty: 0 of 60 still allows ~6%), inside and at k = n; bad counts are refused."""
    from scipy.stats import binomtest

    for k, n in ((0, 60), (7, 60), (13, 60), (3, 24), (24, 24)):
        ours = wilson_interval(k, n)
        peer = binomtest(k, n).proportion_ci(0.95, method="wilson")
        assert ours["rate"] == k / n
        assert ours["low"] == pytest.approx(peer.low, abs=1e-12) and ours["high"] == pytest.approx(peer.high, abs=1e-12)
    assert wilson_interval(0, 60)["high"] == pytest.approx(0.0602, abs=1e-4)
    # Newcombe (1998, "Two-sided confidence intervals for the single proportion", Stat. Med. 17), Table I,
    # method 3 (the score interval without continuity correction)
    for (k, n), (low, high) in {(81, 263): (0.2553, 0.3662), (15, 148): (0.0624, 0.1605), (0, 20): (0.0, 0.1611),
                                (1, 29): (0.0061, 0.1718)}.items():
        ours = wilson_interval(k, n)
        assert (ours["low"], ours["high"]) == (pytest.approx(low, abs=6e-5), pytest.approx(high, abs=6e-5))
    for bad in ((-1, 10), (11, 10), (1, 0), (1.5, 10)):
        with pytest.raises(ValueError):
            wilson_interval(*bad)


def test_runs_pair_by_sea_not_by_order():
    a = [{"hs_m": 1.0, "tp_s": 5.0, "seed": s, "x": s} for s in (1, 2, 3)]
    b = [{"hs_m": 1.0, "tp_s": 5.0, "seed": s, "x": -s} for s in (3, 1, 2)]
    assert [(p["x"], q["x"]) for p, q in paired_runs(a, b)] == [(1, -1), (2, -2), (3, -3)]
    shifted = [dict(r, seed=r["seed"] + 7919) for r in b]
    assert paired_runs(a, shifted) == []
    assert paired_comparison({"runs": a}, {"runs": shifted}) is None
    assert paired_comparison({"overall": {}}, {"runs": b}) is None  # an old file without runs


def test_a_terminated_run_has_its_cause_and_time_in_every_report(tmp_path):
    # Full throttle with the tabs fully down buries the bow in a 1 m sea within seconds.
    grid = Grid("forced", 1, (1.0,), (5.0,), (EVAL_SEED_BASE, EVAL_SEED_BASE + 1), 12.0)
    report = evaluate(lambda obs: np.array([1.0, 1.0]), grid, name="bow-down")
    assert report.overall["terminations"] == 2
    assert report.overall["termination_causes"] == {"nose-dive": 2}
    for run in report.runs:
        assert run["terminated"] and run["termination_reason"] == "nose_dive"
        assert 0.0 < run["duration_s"] < 12.0
    times = [run["duration_s"] for run in report.runs]
    files = report.write(tmp_path)
    assert "bow-down_forced_runs.csv" in files
    doc = json.loads((tmp_path / "bow-down_forced.json").read_text())
    assert [r["duration_s"] for r in doc["runs"]] == times
    md = (tmp_path / "bow-down_forced.md").read_text()
    assert f"nose-dive at {times[0]:.2f} s (Hs 1 m, Tp 5 s, seed {EVAL_SEED_BASE})" in md
    with open(tmp_path / "bow-down_forced.csv") as f:
        row = next(csv.DictReader(f))
    assert row["termination_causes"].count("nose-dive at") == 2
    with open(tmp_path / "bow-down_forced_runs.csv") as f:
        rows = list(csv.DictReader(f))
    assert [r["termination_reason"] for r in rows] == ["nose_dive", "nose_dive"]
    # A report read back from its JSON (as the README's renderers do) keeps its runs, and one written before
    # runs were recorded still builds.
    assert EvaluationReport(**doc).terminated_runs() == doc["runs"]
    old = {k: v for k, v in doc.items() if k != "runs"}
    assert EvaluationReport(**old).runs == []


def test_a_run_to_the_time_limit_has_no_cause():
    grid = Grid("calmish", 1, (0.4,), (6.5,), (EVAL_SEED_BASE,), 3.0)
    report = evaluate("damping", grid)
    (run,) = report.runs
    assert not run["terminated"] and run["termination_reason"] is None
    assert report.overall["termination_causes"] == {} and report.conditions[0]["termination_causes"] == ""
    assert report.overall["return_iqm"] == pytest.approx(run["return"])


def test_the_goal_block_quotes_paired_intervals_and_requires_them_below_zero():
    from tools.readme import render_goal

    rng = np.random.default_rng(3)
    seas = [(hs, tp, EVAL_SEED_BASE + s) for hs in (0.7, 1.5) for tp in (5.0, 6.5) for s in range(6)]
    base_bow = rng.uniform(3.0, 6.0, len(seas))

    def report(name, bow_factor, noise, ret=1100.0):
        runs = [{"hs_m": hs, "tp_s": tp, "seed": seed, "return": ret, "a1_10_bow_g": bow * bow_factor
                 * (1 + noise * rng.standard_normal()), "vdv_crew_m_s175": 16.0 * bow_factor, "terminated": False}
                for (hs, tp, seed), bow in zip(seas, base_bow)]
        overall = {"mean_return": ret, "mean_speed_mps": 15.0, "terminations": 0,
                   "a1_10_bow_g": float(np.mean([r["a1_10_bow_g"] for r in runs])),
                   "vdv_crew": float(np.mean([r["vdv_crew_m_s175"] for r in runs]))}
        return {"controller": name, "track": "standard", "overall": overall, "runs": runs}

    bar = report("damping", 1.0, 0.0, ret=1000.0)
    docs = {"evaluate_damping": {"data": bar}}
    # Both ≥ 20% below on average (the standard goal); the noisy one's bow interval reaches above zero.
    for name, noise in (("steady", 0.02), ("noisy", 0.95)):
        agent = report(f"zoo:{name}", 0.78, noise)
        docs[f"evaluate_zoo_{name}"] = {"data": {"results": [agent, dict(bar, controller="damping@29.2kn")]}}
    rows = {line.split(" | ")[0][2:]: line for line in render_goal(docs).splitlines() if "(zoo)" in line}
    assert "1.100 [1.100, 1.100]" in rows["STEADY (zoo)"] and rows["STEADY (zoo)"].endswith("| met |")
    cells = rows["NOISY (zoo)"].split(" | ")
    low, high = (float(v) for v in cells[5].split("[")[1].rstrip("]").split(", "))
    assert int(cells[5].split("%")[0]) <= -20  # the mean meets the goal: the interval is what fails it
    assert low < 0 < high
    assert rows["NOISY (zoo)"].endswith(f"| not met: bow A1/10's 95% interval reaches +{high:.0f}% |")
