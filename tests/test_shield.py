"""The nose-dive shield (planing_env.agents.shield, made by planing_env.agents.make_shield): its labels, its
AUC, its risk network evaluated in numpy as torch fitted it, the rule it applies, and a shielded model that
the evaluation protocol runs behind its shield."""

import json

import numpy as np
import pytest

from planing_env.agents import make_shield as M
from planing_env.agents import shield as S
from planing_env.agents.evaluate import evaluate, resolve_policy
from planing_env.agents.train import zoo_model
from planing_env.envs.config import config_for_id


def test_labels_and_auc_on_known_cases():
    data = {"nose_dive": np.array([True, True, True, False, False]),
            "time_left_s": np.array([3.0, 2.0, 0.5, 1.0, 0.5])}
    assert M.labels(data, 2.0).tolist() == [0, 1, 1, 0, 0]  # only a nose-dive's last 2 s, never a calm end's
    score = np.array([0.1, 0.4, 0.35, 0.8])
    assert M.auc(score, np.array([False, False, False, True])) == 1.0
    assert M.auc(score, np.array([True, False, False, False])) == 0.0
    assert M.auc(score, np.array([False, False, True, True])) == pytest.approx(0.75)  # 3 of the 4 pairs ordered
    assert np.isnan(M.auc(score, np.zeros(4, bool)))


class _Fixed:
    name = "fixed-action"
    observation_changes = {"history_s": 1.0}

    def __init__(self):
        self.calls = 0

    def reset(self, obs):
        self.calls = 0

    def __call__(self, obs):
        self.calls += 1
        return np.array([0.5, 0.5], dtype=np.float32)


def test_the_shield_idles_and_retracts_above_its_threshold_and_passes_the_policy_through_below():
    # A "risk" that is the sigmoid of the first observation value (one linear layer of weight 1).
    risk = S.NoseDiveRisk([(np.array([[1.0, 0.0]]), np.array([0.0]))], mean=np.zeros(2), std=np.ones(2),
                          horizon_s=2.0)
    policy = S.ShieldedPolicy(_Fixed(), risk, threshold=0.8)
    assert policy.observation_changes == {"history_s": 1.0} and policy.name == "fixed-action+shield"
    assert policy(np.array([0.0, 5.0])).tolist() == [0.5, 0.5]  # risk 0.5
    assert policy(np.array([3.0, 0.0])).tolist() == [-1.0, -1.0]  # risk 0.95: throttle idle, tabs up
    assert (policy.steps, policy.interventions, policy.policy.calls) == (2, 1, 2)  # the policy ran both times
    with pytest.raises(ValueError, match=r"threshold = 1.5 is outside the valid range \(0, 1\)"):
        S.ShieldedPolicy(_Fixed(), risk, threshold=1.5)


def test_the_numpy_risk_is_the_torch_network():
    import torch

    torch.manual_seed(0)
    net = torch.nn.Sequential(torch.nn.Linear(5, 64), torch.nn.Tanh(), torch.nn.Linear(64, 64), torch.nn.Tanh(),
                              torch.nn.Linear(64, 1))
    x = np.random.default_rng(0).standard_normal((100, 5))
    mean, std = np.full(5, 0.3), np.full(5, 2.0)
    with torch.no_grad():
        expected = torch.sigmoid(net(torch.as_tensor((x - mean) / std, dtype=torch.float32))).squeeze(1).numpy()
    assert np.allclose(M.from_torch(net, mean, std, 2.0)(x), expected, atol=1e-6)


def test_a_shield_from_the_students_rollouts_loads_with_the_model_and_evaluates(tmp_path):
    """A small shield on the shipped instrumented student (12 episodes; the seeds' nose-dives are fixed):
    the risk in numpy is the fitted network, the record carries the shield, and loading the saved model gives
    the student behind its shield, which the protocol evaluates."""
    model = zoo_model("distil_instrumented")
    data = M.rollouts(model, 12, episode_s=60.0)
    assert data["nose_dive"].any() and len(np.unique(data["episode"])) == 12
    risk, report = M.fit_risk(data, horizon_s=2.0, epochs=2)
    assert report["held_out_episodes"] == 3 and (report["auc"] is None or 0.0 <= report["auc"] <= 1.0)
    risk.save(tmp_path / "risk.npz")
    again = S.NoseDiveRisk.load(tmp_path / "risk.npz")
    assert np.array_equal(again(data["obs"][:50]), risk(data["obs"][:50])) and again.horizon_s == 2.0

    out = M.make_shielded(model, tmp_path / "shielded", episodes=12, threshold=0.8)
    record = json.loads((tmp_path / "shielded" / "ppo_train_info.json").read_text())
    assert record["shield"]["threshold"] == 0.8 and record["shield"]["action"] == [-1.0, -1.0]
    assert record["residual"] == "damping" and record["config_changes"]["wave_preview_m"]  # the student's own
    config = config_for_id("PlaningHull-v2")
    policy = resolve_policy(str(out), config)
    assert isinstance(policy, S.ShieldedPolicy) and policy.residual[1] == 0.85
    plain = resolve_policy(str(model), config)
    assert not isinstance(plain, S.ShieldedPolicy)
    report = evaluate(str(out), "smoke")
    assert report.track == "instrumented" and np.isfinite(report.overall["mean_return"])
    S.shield_path(out).unlink()
    with pytest.raises(ValueError, match="names a shield"):
        resolve_policy(str(out), config)
    with pytest.raises(ValueError, match="evaluation"):
        M.rollouts(model, 10, seed=9_995)
