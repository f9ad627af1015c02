"""Tuning of the classical controllers: a small, documented grid search on tuning seeds.

The objective is the env's own return (the same reward the learned agents maximise), averaged over
the tuning conditions below; tuning seeds (1–99) are disjoint from the evaluation seeds (≥ 10 000).
The result of ``python -m planing_env.agents.tuning`` (run 2026-12-21 on the ``PlaningHull-v2`` model, whose
reward is ``-v1``'s) is :data:`planing_env.controllers.TUNED_GAINS`, with the controllers it configures; the
search space is below. On ``-v2`` (added resistance in waves) the best ``pi`` and ``damping`` gains are the
``-v1`` ones; ``fixed`` runs at a higher throttle (0.85, tab 6°, from 0.55, 4°: waves now cost speed) and
``seamanship`` eases off 2 kn per g of bow slam (from 0.5).
"""

from __future__ import annotations

import itertools
import math

import numpy as np

from ..controllers import CONTROLLERS, TUNED_GAINS
from ..units import KNOT

# (Hs m, Tp s); (1.2, 6.0) since the -v1 model, which the standard grid v2 takes to Hs 1.5 m.
TUNING_CONDITIONS = ((0.5, 5.5), (0.8, 5.5), (0.8, 6.5), (1.2, 6.0))
TUNING_SEEDS = (1, 2, 3)
TUNING_DURATION_S = 120.0

KN = KNOT
SEARCH_SPACE = {
    # Wider since -v2, whose best fixed settings lay at the -v1 space's edge (0.65, 4°), then at 0.75, 6°.
    "fixed": {"throttle": (0.45, 0.55, 0.65, 0.75, 0.85, 1.0),
              "tab_rad": tuple(math.radians(d) for d in (0.0, 2.0, 4.0, 6.0, 8.0))},
    "pi": {"target_speed_mps": (22 * KN, 26 * KN, 30 * KN), "kp_per_mps": (0.08, 0.32), "ki_per_m": (0.01, 0.04)},
    "damping": {"target_speed_mps": (22 * KN, 26 * KN, 30 * KN), "tab_base_rad": (0.0, math.radians(2.0)),
                "k_pitch_rate": (0.25, 1.0), "k_pitch": (0.0, 1.0)},
    "seamanship": {"target_speed_mps": (26 * KN, 30 * KN), "threshold_g": (3.0, 6.0), "ease_kn_per_g": (0.5, 2.0),
                   "min_speed_kn": (18.0, 24.0)},
}



def score(name: str, gains: dict, config=None) -> float:
    """Mean return of a controller with these gains over the tuning conditions and seeds.

    Runs the evaluation protocol's own loop (:func:`planing_env.agents.evaluate.evaluate`) on tuning
    grids, so tuning and evaluation cannot differ in anything but the seas and seeds.
    """
    from ..envs.config import config_for_id
    from .evaluate import BENCHMARK_ENV_ID, Grid, evaluate

    config = config or config_for_id(BENCHMARK_ENV_ID)  # the benchmark's own model
    base = dict(TUNED_GAINS.get(name, {}))
    base.update(gains)
    returns = []
    for hs, tp in TUNING_CONDITIONS:
        grid = Grid("tuning", 1, (hs,), (tp,), TUNING_SEEDS, TUNING_DURATION_S, config.target_speed_mps)
        report = evaluate(CONTROLLERS[name](config=config, **base), grid, config=config)
        returns.append(report.overall["mean_return"])
    return float(np.mean(returns))


def tune_controllers(names=None, verbose: bool = True) -> dict:
    """Grid search of SEARCH_SPACE; returns {name: (best gains, best score, all scores)}."""
    results = {}
    for name in names or SEARCH_SPACE:
        space = SEARCH_SPACE[name]
        keys = list(space)
        scores = []
        for values in itertools.product(*(space[k] for k in keys)):
            gains = dict(zip(keys, values))
            s = score(name, gains)
            scores.append((s, gains))
            if verbose:
                print(f"{name:10s} {gains} → {s:.1f}")
        best = max(scores, key=lambda x: x[0])
        results[name] = (best[1], best[0], scores)
        if verbose:
            print(f"best {name}: {best[1]} ({best[0]:.1f})")
    return results


if __name__ == "__main__":  # pragma: no cover
    tune_controllers()
