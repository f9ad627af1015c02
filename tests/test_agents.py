"""Baseline agents and the benchmark: YAML, smoke training per algorithm, save/load with VecNormalize,
the evaluation protocol, and the classical controllers."""

import json
from pathlib import Path

import numpy as np
import pytest

from planing_env.agents.evaluate import (
    CURVE_GRID,
    EVAL_SEED_BASE,
    GRIDS,
    Grid,
    evaluate,
    load_model,
    speed_matched_baselines,
    vecnormalize_path,
)
from planing_env.agents.train import ALGOS, load_hyperparams, train
from planing_env.cli import main
from planing_env.controllers import CONTROLLERS, make_controller
from planing_env.envs import PlaningEnvConfig, PlaningHullEnv
from planing_env.envs.observation import OBS_PITCH, OBS_SPEED

TINY = Grid("tiny", 1, (0.5,), (6.0,), (EVAL_SEED_BASE,), 3.0)


@pytest.mark.parametrize("algo", ALGOS)
@pytest.mark.parametrize("env_id", ["PlaningHull-v2", "PlaningHullRegular-v2", "PlaningHull-v1",
                                    "PlaningHullRegular-v1"])
def test_hyperparameter_files_load(algo, env_id):
    if algo == "tqc" and "Regular" in env_id:
        pytest.skip("tqc.yml carries the irregular-sea id only")
    hp = load_hyperparams(algo, env_id)
    assert hp["n_timesteps"] > 0 and hp["policy"] == "MlpPolicy"
    assert "norm_obs" in hp["normalize"]


def test_unknown_algorithm_and_env_raise():
    with pytest.raises(ValueError, match="algo"):
        load_hyperparams("dqn")
    with pytest.raises(ValueError, match="no hyperparameters"):
        load_hyperparams("ppo", "CartPole-v1")


@pytest.mark.parametrize("algo", ["ppo", "sac", "td3"])
def test_smoke_training_saves_a_model_with_its_normalisation(tmp_path, algo):
    model_path = train(algo, total_timesteps=1200, n_envs=2, seed=1, out_dir=tmp_path, progress_bar=False,
                       tensorboard=True, eval_freq=300, n_eval_episodes=1,
                       config_changes={"episode_s": 5.0})
    assert model_path.is_file() and vecnormalize_path(model_path).is_file()
    assert (tmp_path / "eval" / "evaluations.npz").is_file()
    assert any((tmp_path / "tb").rglob("events.out.tfevents*"))
    info = json.loads((tmp_path / "train_info.json").read_text())
    assert info["timesteps"] == 1200 and info["algo"] == algo
    model = load_model(model_path)
    assert type(model).__name__.lower() == algo
    report = evaluate(str(model_path), TINY, name=algo)
    assert np.isfinite(report.overall["mean_speed_mps"])


def test_evaluation_writes_its_outputs_and_the_cli_contract(tmp_path, capsys):
    code = main(["evaluate", "--controller", "damping", "--grid", "smoke", "--seed-offset", "3", "--json",
                 "--out", str(tmp_path)])
    assert code == 0
    d = json.loads(capsys.readouterr().out)
    for key in ("mean_speed_mps", "a1_10_cg_g", "a1_10_bow_g", "vdv_crew", "slam_count", "terminations"):
        assert key in d["overall"]
    assert d["seed_offset"] == 3 and len(d["conditions"]) == 1
    for ext in ("json", "md", "csv"):
        assert (tmp_path / f"damping_smoke.{ext}").stat().st_size > 100
    assert (tmp_path / "damping_smoke_comfort_vs_speed.png").stat().st_size > 5000


def test_a_training_side_grid_cannot_be_shifted_onto_the_evaluation_seeds(capsys):
    last = max(GRIDS["rough"].seeds)
    valid = EVAL_SEED_BASE - 1 - last
    for offset in (valid + 1, 7000):
        with pytest.raises(ValueError, match=rf"seed_offset = {offset} .*valid range \[0, {valid}\]"):
            evaluate("damping", "rough", seed_offset=offset)
    assert main(["evaluate", "--controller", "damping", "--grid", "rough", "--seed-offset", "7000"]) == 2
    assert "evaluation seeds" in capsys.readouterr().err
    # The evaluation grids shift freely (the goal's unseen offsets), a training-side grid up to its edge.
    shifted = Grid("one", 1, (1.0,), (5.0,), (last,), 1.0)
    assert evaluate("damping", shifted, seed_offset=valid).overall["mean_speed_mps"] > 0


def test_evaluation_is_deterministic_and_the_grid_is_versioned():
    a = evaluate("pi", TINY)
    b = evaluate("pi", TINY)
    assert a.as_dict() == b.as_dict()
    assert GRIDS["smoke"].version == 1 and GRIDS["standard"].version == 2
    assert 1.5 in GRIDS["standard"].hs_m  # grid v2: the rougher sea the v1 model survives
    assert min(GRIDS["standard"].seeds) >= EVAL_SEED_BASE
    # The rough selection grid: the standard grid's steepest sea on training-side seeds, apart from the curve
    # grid's and from the first thousands a distillation's episodes use (seed 100 + episode).
    rough = GRIDS["rough"]
    assert (rough.hs_m, rough.tp_s) == ((1.5,), (5.0,)) and (1.5, 5.0) in GRIDS["standard"].conditions()
    assert len(rough.seeds) == 60 and max(rough.seeds) < EVAL_SEED_BASE and min(rough.seeds) >= 3000
    assert not set(rough.seeds) & set(CURVE_GRID.seeds)
    c = evaluate(lambda obs: np.array([0.3, -1.0]), TINY, name="callable")
    assert c.controller == "callable"


def test_a_controller_given_by_name_is_reported_by_that_name():
    # Without name=, the report names the controller by the registry name it was given (once it said
    # "DampingController", the class name).
    assert evaluate("damping", "smoke").controller == "damping"
    config = PlaningEnvConfig()
    assert {name: make_controller(name, config).name for name in CONTROLLERS} == {n: n for n in CONTROLLERS}

    class MyDamping(CONTROLLERS["damping"]):  # a user's subclass, outside the registry: its class name
        pass

    assert MyDamping(config=config).name == "MyDamping"


def test_bad_controller_and_grid_raise(capsys):
    with pytest.raises(ValueError, match="controller"):
        evaluate("autopilot", TINY)
    with pytest.raises(ValueError, match="grid"):
        evaluate("pi", "huge")
    assert main(["evaluate", "--controller", "nope.zip"]) == 2
    assert "does not exist" in capsys.readouterr().err


@pytest.mark.parametrize("name", sorted(CONTROLLERS))
def test_controllers_keep_the_boat_upright_in_calm_water(name):
    env = PlaningHullEnv(sea="calm", episode_s=20.0)
    controller = make_controller(name, env.config)
    obs, _ = env.reset(seed=0)
    controller.reset(obs)
    for _ in range(env.config.max_episode_steps):
        obs, r, te, tr, info = env.step(controller(obs))
        assert not te, info.get("termination_reason")
        if tr:
            break
    assert tr
    assert 2.0 < np.degrees(obs[OBS_PITCH]) < 8.0  # planing trim
    assert obs[OBS_SPEED] > 10.0


def test_speed_pi_holds_its_target_in_calm_water():
    cfg = PlaningEnvConfig(sea="calm", episode_s=40.0)
    env = PlaningHullEnv(config=cfg)
    pi = make_controller("pi", cfg, target_speed_mps=14.0)
    obs, _ = env.reset(seed=0)
    pi.reset(obs)
    for _ in range(cfg.max_episode_steps):
        obs, r, te, tr, _ = env.step(pi(obs))
        if te or tr:
            break
    assert obs[OBS_SPEED] == pytest.approx(14.0, abs=0.15)


def test_shipped_zoo_models_load_and_evaluate_if_present():
    zoo = Path(__file__).resolve().parents[1] / "planing_env" / "agents" / "zoo"
    models = sorted(zoo.glob("*/*.zip"))
    if not models:
        pytest.skip("no models in the zoo yet")
    for m in models:
        assert vecnormalize_path(m).is_file()
        report = evaluate(str(m), TINY)
        assert np.isfinite(report.overall["a1_10_bow_g"])


def test_training_prints_progress_lines_off_a_terminal_and_announces_evaluations(tmp_path, capsys):
    train("ppo", total_timesteps=1200, n_envs=2, seed=2, out_dir=tmp_path, eval_freq=300, n_eval_episodes=1,
          tensorboard=False, progress_every_s=0.0, config_changes={"episode_s": 5.0})
    out = capsys.readouterr().out
    lines = [line for line in out.splitlines() if line.startswith("[ppo PlaningHull-v2]")]
    assert lines[0].endswith("training for 1,200 steps")
    assert any("steps/s" in line and "ETA" in line for line in lines)
    assert lines[-1].endswith("done")
    assert "[eval] evaluating 1 episodes" in out and "[eval] mean return" in out


def test_ctrl_c_saves_the_model_and_says_so(tmp_path, monkeypatch):
    import json

    from planing_env.agents import progress

    def interrupt(self):
        if self.num_timesteps >= 400:
            raise KeyboardInterrupt
        return True

    monkeypatch.setattr(progress.ProgressLines, "_on_step", interrupt)
    with pytest.raises(progress.TrainingInterrupted) as stop:
        train("ppo", total_timesteps=5000, n_envs=2, seed=3, out_dir=tmp_path, tensorboard=False,
              config_changes={"episode_s": 5.0})
    assert Path(stop.value.model_path).is_file()
    assert vecnormalize_path(stop.value.model_path).is_file()
    info = json.loads((tmp_path / "train_info.json").read_text())
    assert info["interrupted"] is True and 400 <= info["timesteps_done"] < 5000


def test_a_zero_residual_is_the_base_controller():
    """ResidualVecEnv with a zero residual drives every env exactly as the base controller does."""
    from planing_env.agents.residual import ResidualVecEnv, residual_action
    from planing_env.envs.sb3 import PlaningHullSB3VecEnv

    cfg = PlaningEnvConfig(episode_s=3.0)
    wrapped = ResidualVecEnv(PlaningHullSB3VecEnv(num_envs=2, config=cfg), cfg, "damping", 0.5)
    wrapped.seed(7)
    plain = PlaningHullSB3VecEnv(num_envs=2, config=cfg)
    plain.seed(7)
    obs_w = wrapped.reset()
    obs_p = plain.reset()
    controllers = [make_controller("damping", cfg) for _ in range(2)]
    for c, o in zip(controllers, obs_p):
        c.reset(o)
    for _ in range(90):  # crosses an episode end (60 steps) and its autoreset
        obs_w, r_w, d_w, _ = wrapped.step(np.zeros((2, 2), dtype=np.float32))
        actions = np.stack([c(o) for c, o in zip(controllers, obs_p)]).astype(np.float32)
        obs_p, r_p, d_p, _ = plain.step(actions)
        for i in np.flatnonzero(d_p):
            controllers[i].reset(obs_p[i])
        assert np.array_equal(obs_w, obs_p) and np.array_equal(r_w, r_p) and np.array_equal(d_w, d_p)
    assert np.allclose(residual_action([0.2, -0.9], [1.0, -1.0], 0.5), [0.7, -1.0])
    with pytest.raises(ValueError, match="residual base controller"):
        ResidualVecEnv(PlaningHullSB3VecEnv(num_envs=1, config=cfg), cfg, "nope", 0.5)


def test_residual_training_records_and_evaluates_its_base(tmp_path):
    model_path = train("ppo", total_timesteps=600, n_envs=2, seed=4, out_dir=tmp_path, tensorboard=False,
                       residual="damping", residual_scale=0.3, config_changes={"episode_s": 5.0})
    from planing_env.agents.evaluate import SB3Policy

    policy = SB3Policy(model_path)
    assert policy.residual is not None and policy.residual[1] == 0.3
    # The base's gains are recorded, so a later retune of TUNED_GAINS does not change a trained model's base.
    import json

    from planing_env.controllers import TUNED_GAINS

    record = json.loads(model_path.with_name(model_path.stem + "_train_info.json").read_text())
    assert record["residual_gains"] == pytest.approx(TUNED_GAINS["damping"])
    assert policy.residual[0].k_pitch_rate == TUNED_GAINS["damping"]["k_pitch_rate"]
    report = evaluate(str(model_path), "smoke")
    assert report.overall["terminations"] == 0


def test_learning_curves_evaluate_every_checkpoint_on_one_grid(tmp_path, capsys):
    """A run's checkpoints and final model, each evaluated on the same seas, beside the baselines' lines."""
    from planing_env.agents.evaluate import Grid, learning_curves, learning_curves_text, run_checkpoints

    run = tmp_path / "run"
    train("ppo", total_timesteps=1024, n_envs=2, seed=5, out_dir=run, tensorboard=False, progress_bar=False,
          config_changes={"episode_s": 5.0})
    staged = run_checkpoints(run)
    steps = [s for s, _ in staged]
    assert steps == sorted(steps) and len(steps) >= 2 and steps[-1] == 1024
    for _, path in staged:
        assert path.is_file() and path.with_name(path.stem + "_vecnormalize.pkl").is_file()
    grid = Grid("curve-test", 1, (0.7,), (5.0,), (7_000,), 5.0)
    result = learning_curves([run], baselines=("damping",), grid=grid, plot=str(tmp_path / "curve.png"))
    rows = result["curves"]["run"]
    assert [r["timesteps"] for r in rows] == steps and all(np.isfinite(r["mean_return"]) for r in rows)
    assert (tmp_path / "curve.png").stat().st_size > 0
    assert evaluate("damping", grid).overall["mean_return"] == result["baselines"]["damping"]["mean_return"]
    assert "| damping |" in learning_curves_text(result)
    with pytest.raises(ValueError, match="not a finished training run"):
        run_checkpoints(tmp_path)


def test_the_benchmark_runs_on_the_newest_model_and_records_it():
    # The grid's model is the newest id's unless told otherwise, and every report says which it ran on:
    # at fixed throttle the -v2 boat (added resistance in waves) is slower than the -v1 boat on the same sea.
    from planing_env.agents.evaluate import BENCHMARK_ENV_ID
    from planing_env.cli import BENCHMARK_ENV_ID as CLI_DEFAULT
    from planing_env.envs.config import LATEST_VERSION

    assert BENCHMARK_ENV_ID == CLI_DEFAULT == f"PlaningHull-v{LATEST_VERSION}"
    grid = Grid("tiny-rough", 1, (1.5,), (5.5,), (EVAL_SEED_BASE,), 20.0)
    new, old = evaluate("fixed", grid), evaluate("fixed", grid, env_id="PlaningHull-v1")
    assert (new.env_id, old.env_id) == (BENCHMARK_ENV_ID, "PlaningHull-v1")
    assert new.as_dict()["env_id"] == BENCHMARK_ENV_ID and "PlaningHull-v2" in new.markdown()
    assert new.overall["mean_speed_mps"] < old.overall["mean_speed_mps"] - 0.05
    matched = speed_matched_baselines(old, grid, names=("damping",))
    assert matched[0].env_id == "PlaningHull-v1"


def test_the_cli_offers_every_grid_the_protocol_has():
    """`evaluate --grid` lists the grids by name without importing the agents: the same names as GRIDS."""
    import argparse

    from planing_env.cli import build_parser

    sub = next(a for a in build_parser()._actions if isinstance(a, argparse._SubParsersAction))
    grid = next(a for a in sub.choices["evaluate"]._actions if a.dest == "grid")
    assert sorted(grid.choices) == sorted(GRIDS)
    after_distil = next(a for a in sub.choices["distil"]._actions if a.dest == "evaluate")
    assert sorted(after_distil.choices) == sorted(["none", *GRIDS])


def test_train_chooses_its_seas_on_the_command_line(tmp_path, capsys):
    """`train --hs-range/--tp-range`: the training episodes' seas (e.g. fine-tuning in rough seas), recorded."""
    out = tmp_path / "rough"
    assert main(["train", "--timesteps", "300", "--n-envs", "1", "--evaluate", "none", "--no-progress",
                 "--hs-range", "1.2,1.8", "--tp-range", "5,5.5", "--out", str(out)]) == 0
    changes = json.loads((out / "train_info.json").read_text())["config_changes"]
    assert changes["hs_range_m"] == [1.2, 1.8] and changes["tp_range_s"] == [5.0, 5.5]
    assert main(["train", "--evaluate", "none", "--hs-range", "1.8,1.2", "--out", str(tmp_path / "x")]) == 2
    assert "--hs-range" in capsys.readouterr().err
    assert main(["train", "--evaluate", "none", "--tp-range", "3,5", "--out", str(tmp_path / "y")]) == 2
    assert "--tp-range" in capsys.readouterr().err


def test_the_learners_normalised_reward_cuts_most_of_a_nose_dives_cost():
    """SB3's VecNormalize with the shipped -v2 hyperparameters (clip ±10) divides each reward by the std σ of
    the discounted return; a nose-dive's terminating step (the env's making way forfeited: ~1,700 at 35 s)
    is then cut to 10 σ. σ measured on a damping episode here (and 46 in a 3 M-step fine-tune's statistics):
    the learner sees well under half of the cost the benchmark's return charges."""
    import math

    from planing_env.agents.train import _expression

    clip = _expression(load_hyperparams("ppo", "PlaningHull-v2")["normalize"])["clip_reward"]
    env = PlaningHullEnv(config=PlaningEnvConfig(episode_s=60.0))  # the -v1/-v2 reward (the same weights)
    policy = make_controller("damping", env.config)
    obs, _ = env.reset(seed=77, options={"hs_m": 1.0, "tp_s": 6.5})
    policy.reset(obs)
    rewards, done = [], False
    while not done:
        obs, reward, te, tr, _ = env.step(policy(obs))
        rewards.append(reward)
        done = te or tr
    ret, acc = [], 0.0
    for r in rewards:
        acc = 0.99 * acc + r
        ret.append(acc)
    sigma = math.sqrt(np.var(ret[100:]))
    config = PlaningEnvConfig()
    cost = (config.max_episode_steps - 35 * 20 + 1) * -config.termination_step_reward
    assert 1600 < cost < 1800
    for s in (sigma, 46.0):
        seen = min(cost / s, clip) * s
        assert seen < 0.5 * cost, (s, seen, cost)


def test_damping_can_ease_its_speed_on_bow_slams_as_seamanship_does():
    """`ease_threshold_g` (off by default): the speed target drops by ease_kn_per_g knots per g of a bow peak
    above the threshold and recovers at ease_recover_kn_per_s, never below ease_min_speed_kn; a threshold no
    peak reaches is plain damping to the bit. The planner's vectorised law refuses it."""
    from planing_env.agents.oracle import DampingLaw
    from planing_env.envs.observation import OBS_PEAK_BOW
    from planing_env.units import KNOT

    config = PlaningEnvConfig(episode_s=30.0)
    eased = make_controller("damping", config, ease_threshold_g=5.0, ease_kn_per_g=2.0, ease_min_speed_kn=20.0)
    env = PlaningHullEnv(config=config)
    obs, _ = env.reset(seed=3, options={"hs_m": 1.0, "tp_s": 5.0})
    eased.reset(obs)
    nominal = eased.nominal_target_mps
    slam = obs.copy()
    slam[OBS_PEAK_BOW] = 6.5  # 1.5 g over: 3 kn down
    assert eased.target(slam) == pytest.approx(nominal - 3.0 * KNOT)
    calm = obs.copy()
    calm[OBS_PEAK_BOW] = 0.0
    assert eased.target(calm) == pytest.approx(nominal - 3.0 * KNOT + 0.2 * KNOT * config.dt)
    slam[OBS_PEAK_BOW] = 50.0
    assert eased.target(slam) == pytest.approx(20.0 * KNOT)  # the floor
    # A threshold no bow peak reaches: damping's actions to the bit.
    plain, never = make_controller("damping", config), make_controller("damping", config, ease_threshold_g=99.0)
    obs, _ = env.reset(seed=3, options={"hs_m": 1.0, "tp_s": 5.0})
    plain.reset(obs)
    never.reset(obs)
    for _ in range(200):
        a = plain(obs)
        assert np.array_equal(a, never(obs))
        obs, *_ = env.step(a)
    with pytest.raises(ValueError, match="ease_threshold_g"):
        make_controller("damping", config, ease_threshold_g=float("nan"))
    with pytest.raises(ValueError, match="ease_threshold_g"):
        DampingLaw(config, 2, ease_threshold_g=5.0)


def test_a_controller_or_the_planner_evaluates_with_options(capsys):
    """`--controller damping:k_pitch=0,tab_base_rad=0` or `mpc-oracle:horizon_s=4.5`: changed gains or planner
    settings, reported under the name as given; an unknown option names the valid ones; non-numbers refused."""
    from planing_env.agents.evaluate import controller_options, resolve_policy

    assert controller_options("mpc-oracle:n_candidates=8,horizon_s=4.5") == (
        "mpc-oracle", {"n_candidates": 8, "horizon_s": 4.5})
    config = PlaningEnvConfig()
    planner = resolve_policy("mpc-oracle:n_candidates=8,horizon_s=4.5", config)
    assert (planner.n_candidates, planner.horizon_s) == (8, 4.5) and isinstance(planner.n_candidates, int)
    untabbed = resolve_policy("damping:tab_base_rad=0,k_pitch=0", config)
    assert (untabbed.tab_base_rad, untabbed.k_pitch, untabbed.k_pitch_rate) == (0.0, 0.0, 1.0)
    report = evaluate("damping:tab_base_rad=0,k_pitch=0", TINY)
    plain = evaluate("damping", TINY)
    assert report.controller == "damping:tab_base_rad=0,k_pitch=0" and plain.controller == "damping"
    assert report.overall["a1_10_bow_g"] != plain.overall["a1_10_bow_g"]
    for bad, words in (("damping:k_pich=0", ("k_pich", "k_pitch_rate")), ("damping:k_pitch", ("key=value",)),
                       ("damping:k_pitch=nan", ("finite",)), ("mpc-oracle:horizon_s=x", ("not a number",))):
        with pytest.raises(ValueError) as error:
            resolve_policy(bad, config)
        assert all(w in str(error.value) for w in words), (bad, error.value)
    assert main(["evaluate", "--controller", "damping:k_pich=0", "--grid", "smoke"]) == 2
    assert "k_pich" in capsys.readouterr().err
