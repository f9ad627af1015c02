"""tools.zoo ships a finished run into the zoo under a name, where the evaluation finds it as it is."""

import json
import shutil
from pathlib import Path

import numpy as np
import pytest

from planing_env.agents.evaluate import EVAL_SEED_BASE, Grid, evaluate
from tools.zoo import ship

SHIPPED = Path(__file__).resolve().parents[1] / "planing_env" / "agents" / "zoo" / "ppo"


def test_a_run_ships_under_its_name_with_its_record_and_evaluates(tmp_path):
    run = tmp_path / "run"
    run.mkdir()
    shutil.copyfile(SHIPPED / "ppo.zip", run / "ppo.zip")
    shutil.copyfile(SHIPPED / "ppo_vecnormalize.pkl", run / "ppo_vecnormalize.pkl")
    shutil.copyfile(SHIPPED / "ppo_train_info.json", run / "train_info.json")
    np.savez(run / "dataset.npz", format=1)
    zoo = tmp_path / "zoo"
    path = ship(run, "mine", dataset=True, command="planing-env train --algo ppo", zoo=zoo)
    assert path == zoo / "mine" / "mine.zip"
    assert sorted(p.name for p in (zoo / "mine").iterdir()) == [
        "dataset.npz", "mine.zip", "mine_train_info.json", "mine_vecnormalize.pkl"]
    record = json.loads((zoo / "mine" / "mine_train_info.json").read_text())
    assert record["shipped"]["name"] == "mine" and record["shipped"]["command"] == "planing-env train --algo ppo"
    assert record["residual"] == "damping"  # the run's own record, kept
    report = evaluate(str(path), Grid("tiny", 1, (0.5,), (6.0,), (EVAL_SEED_BASE,), 2.0))
    assert report.controller == "mine" and np.isfinite(report.overall["mean_return"])
    with pytest.raises(ValueError, match=r"dataset\.npz"):
        (run / "dataset.npz").unlink()
        ship(run, "again", dataset=True, zoo=zoo)
    with pytest.raises(ValueError, match="not a finished run"):
        ship(tmp_path, "nothing", zoo=zoo)


def test_a_shielded_run_ships_with_its_shield_and_loads_behind_it(tmp_path):
    """A run whose record names a nose-dive shield ships its ``<algo>_shield.npz`` as ``<name>_shield.npz``, where
    the loader finds it; without the file the run is refused before anything is copied."""
    from planing_env.agents.evaluate import resolve_policy
    from planing_env.agents.shield import NoseDiveRisk, ShieldedPolicy
    from planing_env.envs import PlaningEnvConfig

    run = tmp_path / "run"
    run.mkdir()
    shutil.copyfile(SHIPPED / "ppo.zip", run / "ppo.zip")
    shutil.copyfile(SHIPPED / "ppo_vecnormalize.pkl", run / "ppo_vecnormalize.pkl")
    record = json.loads((SHIPPED / "ppo_train_info.json").read_text())
    record["shield"] = {"threshold": 0.8}
    (run / "train_info.json").write_text(json.dumps(record))
    zoo = tmp_path / "zoo"
    with pytest.raises(ValueError, match=r"ppo_shield\.npz is missing"):
        ship(run, "guarded", zoo=zoo)
    assert not (zoo / "guarded").exists()
    n_obs = 6
    risk = NoseDiveRisk([(np.zeros((1, n_obs)), np.array([5.0]))], np.zeros(n_obs), np.ones(n_obs), 2.0)
    risk.save(run / "ppo_shield.npz")
    path = ship(run, "guarded", zoo=zoo)
    assert (zoo / "guarded" / "guarded_shield.npz").is_file()
    policy = resolve_policy(str(path), PlaningEnvConfig())
    assert isinstance(policy, ShieldedPolicy) and policy.threshold == 0.8
