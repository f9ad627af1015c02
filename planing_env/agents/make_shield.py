"""Making a nose-dive shield (:mod:`planing_env.agents.shield`) for a trained policy: its own rollouts in the
steep seas, each state labelled by whether a nose-dive ends the episode within ``horizon_s``, and the fit of
the risk network; every fifth episode is held out for the record's figures.

    python -m planing_env.agents.make_shield MODEL.zip|zoo:NAME OUT_DIR [--episodes 240] [--horizon-s 2] \
        [--threshold 0.8]
"""

from __future__ import annotations

import argparse
import json
import shutil
import sys
import time
from pathlib import Path

import numpy as np

from .shield import SHIELD_ACTION, NoseDiveRisk, shield_path

SHIELD_SEED_BASE = 4_000
"""The rollouts' first seed (training side: the rough grid has 3000–3059, distil 100 on, curve 7000)."""
SEAS = ((1.5, 5.0), (1.5, 5.0), (1.5, 6.5), (1.2, 5.0))
"""The rollouts' (Hs m, Tp s), cycled: the steep head seas of the grids, the steepest twice."""


def rollouts(model_path: str | Path, episodes: int, seed: int = SHIELD_SEED_BASE, episode_s: float = 120.0) -> dict:
    """The policy's own episodes in :data:`SEAS` (cycled), from the grids' start speed: every observation, its
    episode, the time left to the episode's end (s) and whether a nose-dive ended it."""
    from ..envs import PlaningHullEnv
    from ..envs.config import config_for_id
    from .evaluate import BENCHMARK_ENV_ID, EVAL_SEED_BASE, GRIDS, resolve_policy

    if not (isinstance(episodes, int) and 5 <= episodes <= 100_000):
        raise ValueError(f"episodes = {episodes!r} is outside the valid range [5, 100000]")
    if not 0 <= seed or seed + episodes > EVAL_SEED_BASE:
        raise ValueError(f"seed = {seed}: the rollouts' seeds {seed}…{seed + episodes - 1} must lie in "
                         f"[0, {EVAL_SEED_BASE}) (training side; the evaluation's start at {EVAL_SEED_BASE})")
    config = config_for_id(BENCHMARK_ENV_ID).with_changes(episode_s=episode_s, sea="irregular", spectrum="jonswap")
    policy = resolve_policy(str(model_path), config)
    config = config.with_changes(**getattr(policy, "observation_changes", {}))
    env = PlaningHullEnv(config=config)
    parts = {"obs": [], "episode": [], "time_left_s": [], "nose_dive": []}
    for i in range(episodes):
        hs, tp = SEAS[i % len(SEAS)]
        obs, _ = env.reset(seed=seed + i, options={"hs_m": hs, "tp_s": tp,
                                                    "initial_speed_mps": GRIDS["rough"].initial_speed_mps})
        policy.reset(obs)
        seen = []
        while True:
            seen.append(obs)
            obs, _, terminated, truncated, info = env.step(np.asarray(policy(obs), dtype=np.float32))
            if terminated or truncated:
                break
        n = len(seen)
        parts["obs"].append(np.asarray(seen, np.float32))
        parts["episode"].append(np.full(n, i))
        parts["time_left_s"].append((n - np.arange(n)) * config.dt)
        parts["nose_dive"].append(np.full(n, terminated and info.get("termination_reason") == "nose_dive"))
    return {k: np.concatenate(v) for k, v in parts.items()}


def labels(data: dict, horizon_s: float) -> np.ndarray:
    """1 where a nose-dive ends the episode within ``horizon_s`` of the state, else 0."""
    return (data["nose_dive"] & (data["time_left_s"] <= horizon_s)).astype(np.float32)


def auc(score: np.ndarray, positive: np.ndarray) -> float:
    """The area under the ROC curve (the chance that a positive scores above a negative, ties counting half): the
    Mann–Whitney U of the scores' ranks over the pairs."""
    from scipy.stats import rankdata

    positive = np.asarray(positive, bool)
    if positive.all() or not positive.any():
        return float("nan")
    ranks = rankdata(score)  # tied scores share their mean rank
    return float((ranks[positive].sum() - positive.sum() * (positive.sum() + 1) / 2)
                 / (positive.sum() * (~positive).sum()))


def fit_risk(data: dict, horizon_s: float = 2.0, threshold: float = 0.8, epochs: int = 15,
             seed: int = 0) -> tuple[NoseDiveRisk, dict]:
    """Fit the risk on every episode but each fifth (binary cross-entropy, the rare positives weighted up to
    balance); the held-out episodes give the report."""
    import torch

    x = data["obs"].astype(np.float64)
    y = labels(data, horizon_s)
    if not y.any():
        raise ValueError("no nose-dive in the rollouts: nothing to learn a risk from (more --episodes)")
    mean, std = x.mean(axis=0), x.std(axis=0) + 1e-8
    test = data["episode"] % 5 == 0
    torch.manual_seed(seed)
    net = torch.nn.Sequential(torch.nn.Linear(x.shape[1], 64), torch.nn.Tanh(), torch.nn.Linear(64, 64),
                              torch.nn.Tanh(), torch.nn.Linear(64, 1))
    xt = torch.as_tensor((x[~test] - mean) / std, dtype=torch.float32)
    yt = torch.as_tensor(y[~test])
    share = float(yt.mean())
    loss_fn = torch.nn.BCEWithLogitsLoss(pos_weight=torch.tensor((1.0 - share) / max(share, 1e-6)))
    optimiser = torch.optim.Adam(net.parameters(), lr=1e-3)
    generator = torch.Generator().manual_seed(seed)
    for _ in range(epochs):
        order = torch.randperm(len(xt), generator=generator)
        for i in range(0, len(xt), 512):
            idx = order[i:i + 512]
            loss = loss_fn(net(xt[idx]).squeeze(1), yt[idx])
            optimiser.zero_grad()
            loss.backward()
            optimiser.step()
    risk = from_torch(net, mean, std, horizon_s)
    p = risk(x[test])
    flag, ep, left = p > threshold, data["episode"][test], data["time_left_s"][test]
    dives = np.unique(ep[data["nose_dive"][test]])
    warned = [bool(flag[(ep == e) & (left >= 1.0) & (left <= 3.0)].any()) for e in dives]
    calm = ~data["nose_dive"][test] | (left > 5.0)
    report = {"held_out_episodes": int(len(np.unique(ep))), "held_out_nose_dives": int(len(dives)),
              "train_nose_dives": int(len(np.unique(data["episode"][~test & data["nose_dive"]]))),
              "auc": _finite_or_none(auc(p, y[test].astype(bool))),
              "warned_1_to_3_s_ahead": float(np.mean(warned)) if warned else None,
              "calm_time_flagged": float(flag[calm].mean())}
    return risk, report


def from_torch(net, mean, std, horizon_s: float) -> NoseDiveRisk:
    """The risk of a torch ``Sequential`` of Linear and Tanh layers (the fitted network), for numpy."""
    import torch

    linears = [m for m in net if isinstance(m, torch.nn.Linear)]
    return NoseDiveRisk([(m.weight.detach().double().numpy(), m.bias.detach().double().numpy()) for m in linears],
                        mean, std, horizon_s)


def _finite_or_none(value: float):
    return float(value) if np.isfinite(value) else None  # no NaN in a record (JSON has none)


def make_shielded(model_path: str | Path, out_dir: str | Path, *, episodes: int = 240, horizon_s: float = 2.0,
                  threshold: float = 0.8, seed: int = SHIELD_SEED_BASE, stream=None) -> Path:
    """The model and its statistics copied into ``out_dir`` as ``ppo.zip`` etc. with a shield fitted on its own
    rollouts, and the record's ``shield`` entry; returns the shielded model's path."""
    from .evaluate import vecnormalize_path

    stream = stream or sys.stdout
    model_path, out = Path(model_path), Path(out_dir)
    if not model_path.is_file():
        raise ValueError(f"model file {str(model_path)!r} does not exist")
    if not 0.05 <= horizon_s <= 30.0:
        raise ValueError(f"horizon_s = {horizon_s!r} is outside the valid range [0.05, 30] s")
    if not 0.0 < threshold < 1.0:
        raise ValueError(f"threshold = {threshold!r} is outside the valid range (0, 1)")
    started = time.perf_counter()
    data = rollouts(model_path, episodes, seed)
    print(f"[shield] {episodes} episodes, {int(len(np.unique(data['episode'][data['nose_dive']])))} nose-dives, "
          f"{time.perf_counter() - started:.0f} s", file=stream, flush=True)
    risk, report = fit_risk(data, horizon_s, threshold)
    out.mkdir(parents=True, exist_ok=True)
    target = out / "ppo.zip"
    shutil.copyfile(model_path, target)
    shutil.copyfile(vecnormalize_path(model_path), vecnormalize_path(target))
    record_path = model_path.with_name(model_path.stem + "_train_info.json")
    record = json.loads(record_path.read_text()) if record_path.is_file() else {}
    record["shield"] = {"threshold": threshold, "horizon_s": horizon_s, "action": SHIELD_ACTION.tolist(),
                        "episodes": episodes, "seeds": [seed, seed + episodes - 1],
                        "seas": [list(s) for s in SEAS], "source_model": str(model_path), **report,
                        "wall_s": round(time.perf_counter() - started, 1)}
    risk.save(shield_path(target))
    text = json.dumps(record, indent=2)
    (out / "ppo_train_info.json").write_text(text)
    (out / "train_info.json").write_text(text)
    auc_text = "none (no nose-dive held out)" if report["auc"] is None else f"{report['auc']:.3f}"
    print(f"[shield] held-out AUC {auc_text}, nose-dives warned 1–3 s ahead "
          f"{report['warned_1_to_3_s_ahead']}, calm time flagged {report['calm_time_flagged']:.2%} → {target}",
          file=stream, flush=True)
    return target


def main(argv=None) -> int:
    p = argparse.ArgumentParser(prog="python -m planing_env.agents.make_shield", description=__doc__.split("\n\n")[0])
    p.add_argument("model", help="a trained model (.zip, or zoo:NAME)")
    p.add_argument("out", help="folder for the shielded model (ppo.zip, its statistics, record and shield)")
    p.add_argument("--episodes", type=int, default=240, help="the policy's rollouts to learn the risk from")
    p.add_argument("--horizon-s", type=float, default=2.0, help="a nose-dive within this time counts (s)")
    p.add_argument("--threshold", type=float, default=0.8, help="the risk above which the shield acts")
    p.add_argument("--seed", type=int, default=SHIELD_SEED_BASE, help="the first rollout's seed")
    args = p.parse_args(argv)
    model = args.model
    try:
        if model.startswith("zoo:"):
            from .train import zoo_model

            model = zoo_model(model[4:])
        make_shielded(model, args.out, episodes=args.episodes, horizon_s=args.horizon_s, threshold=args.threshold,
                      seed=args.seed)
    except ValueError as exc:  # bad input: one line naming the parameter, no traceback
        p.error(str(exc))
    return 0


if __name__ == "__main__":  # pragma: no cover
    raise SystemExit(main())
