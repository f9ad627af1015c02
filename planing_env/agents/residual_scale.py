"""The residual scale of a distilled student (action = damping + scale · π), chosen as the shipped students'
were: the student at each of :data:`RESIDUAL_SCALES` on the training-side ``curve`` grid beside ``damping``
(:func:`choose_residual_scale`), then :func:`chosen_scale`'s rule on the figures."""

from __future__ import annotations

from pathlib import Path

RESIDUAL_SCALES = (0.5, 0.7, 0.85, 1.0)
"""The residual scales tried for each shipped student (:func:`choose_residual_scale`)."""


def chosen_scale(rows: list[dict], speed_kn: float = 0.5, share: float = 0.99) -> float | None:
    """The rule: among the scales whose run holds damping's mean speed within ``speed_kn`` with no
    termination, the smallest whose return is within ``1 − share`` of the best of them (a smaller
    residual is the one that strays less from the bar for the same return). ``rows``: dicts with
    ``scale``, ``return``, ``speed_vs_damping_kn`` and ``terminations``. None when no scale qualifies."""
    ok = [r for r in rows if abs(r["speed_vs_damping_kn"]) <= speed_kn and r["terminations"] == 0]
    if not ok:
        return None
    best = max(r["return"] for r in ok)
    return min(r["scale"] for r in ok if r["return"] >= share * best)


def choose_residual_scale(model_path: str | Path, scales=RESIDUAL_SCALES, grid=None, speed_kn: float = 0.5,
                          share: float = 0.99) -> dict:
    """Run a residual student at each of ``scales`` on ``grid`` (default: the training-side ``curve`` grid,
    seed 7000, never the evaluation seeds) beside ``damping`` and apply :func:`chosen_scale`: how the shipped
    students' scales were chosen (their records say so). The student's record is not changed; returns
    ``{"grid", "damping", "rows", "chosen"}``."""
    from ..envs.config import config_for_id
    from ..units import KNOT
    from .evaluate import BENCHMARK_ENV_ID, CURVE_GRID, SB3Policy, evaluate
    from .residual import check_residual

    grid = CURVE_GRID if grid is None else grid
    policies = []
    for scale in scales:  # the model loaded as evaluate loads it (its base controller reads only the model's
        policy = SB3Policy(model_path, config_for_id(BENCHMARK_ENV_ID))  # step, actuators and target speed)
        if policy.residual is None:
            raise ValueError(f"{model_path} is not a residual policy (its record names no residual base)")
        check_residual(policy.residual[0].name, scale)
        policy.residual = (policy.residual[0], float(scale))  # the one thing changed: the scale
        policies.append(policy)
    bar = evaluate("damping", grid).overall
    rows = []
    for scale, policy in zip(scales, policies):
        o = evaluate(policy, grid).overall
        rows.append({"scale": float(scale), "return": o["mean_return"],
                     "speed_vs_damping_kn": (o["mean_speed_mps"] - bar["mean_speed_mps"]) / KNOT,
                     "terminations": o["terminations"], "a1_10_bow_g": o["a1_10_bow_g"], "vdv_crew": o["vdv_crew"]})
    return {"grid": grid.name, "damping": {"return": bar["mean_return"], "speed_kn": bar["mean_speed_mps"] / KNOT},
            "rows": rows, "chosen": chosen_scale(rows, speed_kn, share)}
