"""A nose-dive shield on a trained policy: a learned risk that the boat nose-dives within ``horizon_s``, read
from the policy's own observation, and a rule that idles the throttle and retracts the tabs while the risk
is above a threshold (shielding: Alshiekh et al. 2018, "Safe reinforcement learning via shielding", AAAI).

The risk is a 2×64 tanh network (logistic output) fitted on the policy's own rollouts in the steep seas
where nose-dives happen (``make_shield.SEAS``, training-side seeds from ``make_shield.SHIELD_SEED_BASE``, apart from the
rough grid's, ``distil``'s and the ``curve`` grid's): each state is labelled 1 if a nose-dive ends the
episode within ``horizon_s``. Every fifth episode is held out, and its figures (AUC; the share of
nose-dives warned 1–3 s ahead; the share of the other time flagged) are in the shield's record.

Measured with the shipped students (2026-12-25): from the standard sensors a nose-dive 2 s ahead is hardly
predictable (held-out AUC 0.6), but with the wave radar (the instrumented track) it is (AUC 0.97): the
radar sees the crest the bow will bury in. Behind the shield (2 s, threshold 0.8) the instrumented student
nose-dived less often in Hs 1.5 m, Tp 5 s, but no less often than at a smaller residual scale with about the
same bow accelerations: along the comfort–safety trade, not off it (README).

A shielded policy is saved as a model beside its shield (``<stem>_shield.npz``, the record's ``shield``
entry); :func:`shielded` wraps any model whose record has one, so ``evaluate``, ``curve`` and the zoo run it
as they run the model.

Making one (the rollouts, the labels, the fit): :mod:`planing_env.agents.make_shield`,

    python -m planing_env.agents.make_shield MODEL.zip OUT_DIR [--episodes 240] [--horizon-s 2] [--threshold 0.8]
"""

from __future__ import annotations

import json
from pathlib import Path

import numpy as np

SHIELD_ACTION = np.array([-1.0, -1.0], dtype=np.float32)
"""What the shield commands while the risk is high: throttle idle, tabs retracted (the env's action units)."""


class NoseDiveRisk:
    """P(a nose-dive within ``horizon_s``) from one observation: a tanh network (the fitted one is 2×64) on
    standardised inputs with a logistic output, evaluated in numpy (deterministic, no torch in the control
    loop)."""

    def __init__(self, layers, mean, std, horizon_s: float):
        self.layers = [(np.asarray(w, np.float64), np.asarray(b, np.float64)) for w, b in layers]
        self.mean, self.std = np.asarray(mean, np.float64), np.asarray(std, np.float64)
        self.horizon_s = float(horizon_s)

    def __call__(self, obs) -> np.ndarray:
        x = (np.atleast_2d(np.asarray(obs, np.float64)) - self.mean) / self.std
        for i, (w, b) in enumerate(self.layers):
            x = x @ w.T + b
            if i < len(self.layers) - 1:
                x = np.tanh(x)
        return 0.5 * (1.0 + np.tanh(0.5 * x[:, 0]))  # the logistic function, without exp's overflow

    def save(self, path: Path) -> None:
        arrays = {f"w{i}": w for i, (w, _) in enumerate(self.layers)}
        arrays.update({f"b{i}": b for i, (_, b) in enumerate(self.layers)})
        np.savez(path, mean=self.mean, std=self.std, horizon_s=self.horizon_s, n_layers=len(self.layers), **arrays)

    @classmethod
    def load(cls, path: Path) -> NoseDiveRisk:
        with np.load(path) as d:
            n = int(d["n_layers"])
            return cls([(d[f"w{i}"], d[f"b{i}"]) for i in range(n)], d["mean"], d["std"], float(d["horizon_s"]))


class ShieldedPolicy:
    """A policy whose action is :data:`SHIELD_ACTION` while ``risk(obs) > threshold``, its own otherwise; every
    other attribute (its observation options, residual, model) is the policy's."""

    def __init__(self, policy, risk: NoseDiveRisk, threshold: float):
        if not 0.0 < threshold < 1.0:
            raise ValueError(f"shield threshold = {threshold!r} is outside the valid range (0, 1)")
        self.policy, self.risk, self.threshold = policy, risk, float(threshold)
        self.name = f"{policy.name}+shield"
        self.steps = self.interventions = 0

    def __getattr__(self, name):  # only for what this class does not define itself
        policy = self.__dict__.get("policy")
        if policy is None:
            raise AttributeError(name)
        return getattr(policy, name)

    def reset(self, obs) -> None:
        self.policy.reset(obs)

    def __call__(self, obs) -> np.ndarray:
        action = np.asarray(self.policy(obs), dtype=np.float32)  # the policy's state advances either way
        self.steps += 1
        if self.risk(obs)[0] > self.threshold:
            self.interventions += 1
            return SHIELD_ACTION.copy()
        return action


def shield_path(model_path: str | Path) -> Path:
    model_path = Path(model_path)
    return model_path.with_name(model_path.stem + "_shield.npz")


def shielded(policy, model_path: str | Path):
    """``policy`` (loaded from ``model_path``) behind its shield if its training record has one, else as is."""
    record = Path(model_path).with_name(Path(model_path).stem + "_train_info.json")
    if not record.is_file():
        return policy
    entry = json.loads(record.read_text()).get("shield")
    if not entry:
        return policy
    path = shield_path(model_path)
    if not path.is_file():
        raise ValueError(f"{model_path}: its record names a shield, but {path} is missing")
    return ShieldedPolicy(policy, NoseDiveRisk.load(path), entry["threshold"])
