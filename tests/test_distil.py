"""`planing-env distil` (DAgger on mpc-oracle's labels): a smoke distillation whose student's error on the
planner's new labels falls across rounds, a student that loads and evaluates as any SB3 model, resume,
Ctrl-C, and training-side seeds only."""

import json
from dataclasses import replace

import numpy as np
import pytest

from planing_env.agents import distil as D
from planing_env.agents import residual_scale as RS
from planing_env.agents.evaluate import EVAL_SEED_BASE, Grid, evaluate, load_model, resolve_policy, run_checkpoints
from planing_env.agents.imitation import label_reliability
from planing_env.agents.progress import TrainingInterrupted
from planing_env.cli import main
from planing_env.envs import PlaningHullEnv

# One sea, short episodes, a small planner: ~20 s of labels per round on a loaded machine.
SMOKE = dict(episodes_per_round=3, episode_s=6.0, hs_m=(1.0,), tp_s=(5.0,), n_candidates=6, horizon_s=1.0,
             epochs=30, progress_every_s=1e9)
TINY = Grid("tiny", 1, (1.0,), (5.0,), (EVAL_SEED_BASE,), 3.0)


def test_a_smoke_distillation_learns_loads_evaluates_and_resumes(tmp_path, capsys):
    out = tmp_path / "run"
    path = D.distil(out, D.DistilSettings(rounds=2, **SMOKE))
    rounds = json.loads((out / "train_info.json").read_text())["distillation"]["rounds"]
    assert [r["round"] for r in rounds] == [0, 1] and rounds[0]["planner_share"] == 1.0
    assert rounds[1]["planner_share"] < 1.0  # round 1 rolls the student out (β = 0.5)
    assert all(r["wall_s"] > 0 for r in rounds)  # each round's wall time (labels and fit) is recorded
    # DAgger's own test: the student's error on the planner's labels of states it has not trained on
    # (each round's new rollouts, before the fit) falls once it has learnt from round 0.
    before = [sum(r["new_labels_mse_before_fit"]) for r in rounds]
    assert before[1] < 0.9 * before[0], before
    assert "error of the student on them before the fit" in capsys.readouterr().out

    # An SB3 PPO that the evaluation protocol's loader takes as it is: a residual on damping, observing
    # with the track's options (the 1 s history), normalised by the VecNormalize beside it.
    assert type(load_model(path)).__name__ == "PPO"
    settings = D.DistilSettings(rounds=1, **SMOKE)
    policy = resolve_policy(str(path), settings.config())
    assert policy.residual is not None and policy.residual[1] == 0.5
    assert policy.observation_changes == {"history_s": 1.0}
    config = settings.config()
    env = PlaningHullEnv(config=config)
    obs, _ = env.reset(seed=3, options={"hs_m": 1.0, "tp_s": 5.0})
    policy.reset(obs)
    from planing_env.agents.oracle import DampingLaw

    law = DampingLaw(config, 1)
    law.reset([0], obs[None])
    model = load_model(path)
    normaliser = D.Normaliser(policy.obs_rms.mean, policy.obs_rms.var, policy.obs_rms.count)
    for _ in range(5):  # the loader's action is the distiller's: damping + 0.5 · π(normalised obs)
        mine = np.clip(law(obs[None])[0] + 0.5 * D.student_residual(model, normaliser(obs))[0], -1, 1)
        theirs = policy(obs)
        assert np.allclose(theirs, mine, atol=1e-6)
        obs, *_ = env.step(theirs)
    report = evaluate(str(path), TINY)
    assert report.track == "standard" and np.isfinite(report.overall["mean_return"])

    # Resume: the dataset grows by a round of new seeds and keeps the old labels as they were.
    old = dict(np.load(out / D.DATASET))
    D.distil(out, D.DistilSettings(rounds=1, refit="scratch", **SMOKE), resume=True)
    new = dict(np.load(out / D.DATASET))
    n = len(old["obs"])
    assert len(new["obs"]) > n and int(new["episodes"]) == 9 and int(new["rounds_done"]) == 3
    assert np.array_equal(new["obs"][:n], old["obs"]) and np.array_equal(new["residual"][:n], old["residual"])
    assert set(np.unique(new["episode_seed"][n:])).isdisjoint(np.unique(old["episode_seed"]))
    rounds = json.loads((out / "train_info.json").read_text())["distillation"]["rounds"]
    assert [r["round"] for r in rounds] == [0, 1, 2] and rounds[2]["refit"] == "scratch"
    assert rounds[1]["refit"] == "warm" and rounds[0]["refit"] == "scratch"  # the default; a first fit is fresh
    # A scratch refit: the resumed round's student is, weight for weight, a new network fitted on the whole
    # dataset, not the last student nudged.
    fresh = D.make_student(settings.config(), seed=settings.seed + 2)
    D.fit(fresh, D.Dataset.load(out / D.DATASET, settings).arrays(), settings, seed=settings.seed + 2)
    resumed = load_model(out / "ppo.zip")
    for name, value in fresh.policy.state_dict().items():
        if name.startswith(("mlp_extractor.policy_net", "action_net")):
            assert np.array_equal(value.numpy(), resumed.policy.state_dict()[name].numpy()), name
    # `planing-env curve` finds a checkpoint per round, indexed by labels, the last being the final student.
    steps = [s for s, _ in run_checkpoints(out)]
    assert len(steps) == 3 and steps[-1] == len(new["obs"]) and steps == sorted(steps)
    with pytest.raises(ValueError, match="resume"):
        D.distil(out, D.DistilSettings(rounds=1, **SMOKE))

    # A student from given labels alone (rounds 0: no planner call), e.g. a shipped dataset: the labels
    # are copied as they are, the fit is recorded and the student is the one a round's fit gives.
    fitted = D.distil(tmp_path / "from_labels", D.DistilSettings(rounds=0, **SMOKE), dataset=out / D.DATASET)
    copied = dict(np.load(tmp_path / "from_labels" / D.DATASET))
    assert np.array_equal(copied["obs"], new["obs"]) and int(copied["episodes"]) == 9
    record = json.loads((tmp_path / "from_labels" / "train_info.json").read_text())["distillation"]
    assert [r["round"] for r in record["rounds"]] == ["fit"] and record["labels"] == len(new["obs"])
    assert record["rounds"][0]["source"] == str(out / D.DATASET)
    assert (record["rounds"][0]["source_rounds_done"], record["rounds"][0]["source_episodes"]) == (3, 9)
    assert sum(record["rounds"][0]["held_out_mse"]) < sum(record["rounds"][0]["held_out_mse_before"])
    assert type(load_model(fitted)).__name__ == "PPO"
    # The command line's way (the README's main command): a student from given labels, then its evaluation
    # beside damping and damping holding its speed.
    capsys.readouterr()
    assert main(["distil", "--out", str(tmp_path / "cli"), "--dataset", str(out / D.DATASET), "--rounds", "0",
                 "--episode-s", "6", "--hs", "1.0,1.5", "--tp", "5", "--evaluate", "smoke"]) == 0
    text = capsys.readouterr().out
    recorded = json.loads((tmp_path / "cli" / "train_info.json").read_text())["distillation"]["settings"]
    assert (recorded["hs_m"], recorded["tp_s"]) == ([1.0, 1.5], [5.0])
    assert "| student | standard |" in text and "| damping | standard |" in text and "| damping@" in text, text
    assert (tmp_path / "cli" / "evaluation" / "student_smoke.json").is_file()
    with pytest.raises(ValueError, match="dataset"):
        D.distil(tmp_path / "nothing", D.DistilSettings(rounds=0, **SMOKE))
    # A shipped dataset is recorded by its zoo name, not by this machine's path to it.
    D.distil(tmp_path / "zoo", D.DistilSettings(rounds=0, **dict(SMOKE, epochs=1)),
             dataset=D.shipped_dataset("distil_standard"))
    record = json.loads((tmp_path / "zoo" / "train_info.json").read_text())["distillation"]
    assert record["rounds"][0]["source"] == "zoo:distil_standard"
    with pytest.raises(ValueError, match="observations"):  # labels of another observation set
        D.distil(tmp_path / "other", D.DistilSettings(rounds=0, observations="instrumented", **SMOKE),
                 dataset=out / D.DATASET)


def test_labels_averaged_over_planner_seeds(tmp_path):
    """--label-seeds K: K planners (candidate seeds 0…K−1) label every state and the label is their average;
    the first planner acts, so the states (and the first seed's labels) are the single planner's."""
    small = dict(SMOKE, episodes_per_round=2, episode_s=3.0)
    D.distil(tmp_path / "one", D.DistilSettings(rounds=1, **small))
    D.distil(tmp_path / "three", D.DistilSettings(rounds=1, label_seeds=3, **small))
    one, three = np.load(tmp_path / "one" / D.DATASET), np.load(tmp_path / "three" / D.DATASET)
    assert "seed_labels" not in one.files  # K = 1 keeps the dataset as it was
    seeds = three["seed_labels"]
    assert seeds.shape == (len(three["obs"]), 3, 2)
    assert np.array_equal(three["obs"], one["obs"]) and np.array_equal(seeds[:, 0], one["residual"])
    assert np.allclose(seeds.mean(axis=1), three["residual"])
    assert not np.allclose(seeds[:, 1], seeds[:, 0])  # another seed, other candidates, another label
    record = json.loads((tmp_path / "three" / "train_info.json").read_text())["distillation"]
    reliability = record["rounds"][0]["label_reliability"]
    assert reliability["seeds"] == 3 and reliability == label_reliability(seeds)
    assert record["settings"]["label_seeds"] == 3
    with pytest.raises(ValueError, match="label_seeds = 3, not 1"):  # no mixing of single and averaged labels
        D.distil(tmp_path / "three", D.DistilSettings(rounds=1, **small), resume=True)
    with pytest.raises(ValueError, match=r"label_seeds = 0 is outside the valid range \[1, 64\]"):
        D.DistilSettings(label_seeds=0)


def test_label_reliability_is_spearman_brown_on_a_known_case():
    """Labels = a function of the state + independent noise per seed: the seeds' agreement is the share of a
    label's variance that is the state's, and the K-average's reliability is what its correlation with
    the noiseless label says."""
    rng = np.random.default_rng(0)
    signal = rng.standard_normal((100_000, 1, 2))
    labels = signal + rng.standard_normal((100_000, 4, 2)) * np.array([1.0, 0.5])  # shares 1/2 and 4/5
    reliability = label_reliability(labels)
    assert reliability["single_label"] == pytest.approx([0.5, 0.8], abs=0.01)
    truth = [np.corrcoef(labels.mean(axis=1)[:, a], signal[:, 0, a])[0, 1] ** 2 for a in range(2)]
    assert reliability["average"] == pytest.approx(truth, abs=0.01)
    assert reliability["average"] == pytest.approx([0.8, 16 / 17], abs=0.01)
    with pytest.raises(ValueError, match="at least 2 planner seeds"):
        label_reliability(labels[:, :1])


def test_a_tab_quantile_fits_a_quantile_of_a_bang_bang_label_not_its_mean():
    """The planner's tab label in a state it cannot time is near bang-bang: its mean is a bias neither label
    is, its τ-quantile one of the two. A tab label of +1 with probability 0.6 and −1 otherwise, whatever the
    state: MSE fits 0.2, τ = 0.3 fits −1 (below P(−1) = 0.4), τ = 0.7 fits +1; the throttle is fitted by
    MSE either way."""
    settings = D.DistilSettings(epochs=30, **{k: v for k, v in SMOKE.items() if k != "epochs"})
    config = settings.config()
    rng = np.random.default_rng(0)
    n = 3000
    obs = rng.standard_normal((n, D.PlaningHullEnv(config=config).observation_space.shape[0])).astype(np.float32)
    residual = np.stack([np.full(n, 0.25), np.where(rng.random(n) < 0.6, 1.0, -1.0)], axis=1)
    data = {"obs": obs, "residual": residual, "denoised": np.full((n, 2), np.nan),
            "episode_seed": np.repeat(np.arange(30), n // 30)}
    fitted = {}
    for tau in (None, 0.3, 0.7):
        model = D.make_student(config, seed=1)
        result = D.fit(model, data, replace(settings, tab_quantile=tau), seed=1)
        assert ("held_out_loss" in result) == (tau is not None) and len(result["held_out_r2"]) == 2
        fitted[tau] = D.student_residual(model, result["normaliser"](obs)).mean(axis=0)
    assert fitted[None] == pytest.approx([0.25, 0.2], abs=0.08)
    assert fitted[0.3][1] < -0.6 and fitted[0.7][1] > 0.6  # (the network also fits some of the draws)
    assert fitted[0.3][0] == pytest.approx(0.25, abs=0.08) and fitted[0.7][0] == pytest.approx(0.25, abs=0.08)
    import torch

    from planing_env.agents.imitation import fit_loss

    error = torch.tensor([[0.0, 0.5], [0.0, -0.5]])  # label − π = −0.5 and +0.5: τ = 0.5 is the absolute error
    assert fit_loss(error * 0, error, 0.5).tolist() == pytest.approx([0.0, 0.5])
    assert fit_loss(error * 0, error, 0.2).tolist() == pytest.approx([0.0, 0.5])  # 2·(0.2·0.5 + 0.8·0.5)/2
    for bad in (0.0, 1.0, float("nan")):
        with pytest.raises(ValueError, match="tab_quantile"):
            D.DistilSettings(tab_quantile=bad)


def test_each_label_records_the_planners_advantage_over_damping(tmp_path):
    """The dataset keeps, per state, the planner's horizon return of its best candidate minus that of its zero
    residual (damping alone from that state), recomputed here from a fresh planner at the first state; a
    dataset that has none (shipped before it) loads as it was."""
    from planing_env.agents.imitation import ADVANTAGE
    from planing_env.agents.oracle import OracleController

    small = dict(SMOKE, episodes_per_round=2, episode_s=3.0)
    settings = D.DistilSettings(rounds=1, temperature=0.1, **small)
    D.distil(tmp_path / "run", settings)
    data = D.Dataset.load(tmp_path / "run" / D.DATASET, settings).arrays()
    advantage = data[ADVANTAGE]
    assert advantage.shape == (len(data["obs"]),) and (advantage >= 0).all() and advantage.max() > 0
    env = PlaningHullEnv(config=settings.config())
    obs, _ = env.reset(seed=settings.seed, options={"hs_m": 1.0, "tp_s": 5.0})
    planner = OracleController(env.config, n_candidates=settings.n_candidates, horizon_s=settings.horizon_s)
    planner.attach(env)
    planner.reset(obs)
    label = planner.label(obs, 0.1)
    assert advantage[0] == pytest.approx(label.returns.max() - label.returns[0], rel=1e-12)
    assert np.allclose(data["obs"][0], obs)
    shipped = D.Dataset.load(D.shipped_dataset("distil_standard"), D.DistilSettings()).arrays()
    assert ADVANTAGE not in shipped and len(shipped["obs"]) > 0


def test_committed_labels_make_round_0_the_evaluated_planners_rollout(tmp_path):
    """--label-replan-s 0.25: the planners label with their committed plans (a plan every 0.25 s), so round 0,
    the planner alone, rolls out exactly what `mpc-oracle` does when evaluated, state for state."""
    from planing_env.agents.oracle import OracleController

    small = dict(SMOKE, episodes_per_round=1, episode_s=3.0)
    settings = D.DistilSettings(rounds=1, temperature=0.1, label_replan_s=0.25, **small)
    D.distil(tmp_path / "run", settings)
    data = D.Dataset.load(tmp_path / "run" / D.DATASET, settings).arrays()
    record = json.loads((tmp_path / "run" / "train_info.json").read_text())["distillation"]["settings"]
    assert record["label_replan_s"] == 0.25
    env = PlaningHullEnv(config=settings.config())
    planner = OracleController(env.config, n_candidates=settings.n_candidates, horizon_s=settings.horizon_s,
                               replan_s=0.25)
    planner.attach(env)
    obs, _ = env.reset(seed=settings.seed, options={"hs_m": 1.0, "tp_s": 5.0})
    planner.reset(obs)
    states = []
    while True:
        states.append(obs)
        obs, _, terminated, truncated, _ = env.step(planner(obs))
        if terminated or truncated:
            break
    assert np.array_equal(np.array(states), data["obs"])
    assert planner.replans == -(-len(states) // planner.replan_steps)
    with pytest.raises(ValueError, match="label_replan_s"):
        D.DistilSettings(label_replan_s=0.0)


def test_a_cost_sensitive_fit_follows_the_labels_where_they_matter_most():
    """AggreVaTe's weighting: states the student cannot tell apart, labelled +1 where following the planner is
    worth 9 and −1 where it is worth 1, half each. The plain fit regresses their mean 0; weighted by the
    advantage (λ = 1) the student follows the label that matters, (9 − 1)/(9 + 1) = 0.8; λ = 0.5 weights
    them 0.5 + 0.5·9/5 = 1.4 and 0.5 + 0.5·1/5 = 0.6 (mean advantage 5), so (1.4 − 0.6)/2 = 0.4. The held-out
    MSE is still the unweighted one, beside the weighted loss."""
    from planing_env.agents.imitation import ADVANTAGE, sample_weights

    settings = D.DistilSettings(epochs=30, **{k: v for k, v in SMOKE.items() if k != "epochs"})
    config = settings.config()
    rng = np.random.default_rng(0)
    n = 3000
    obs = rng.standard_normal((n, D.PlaningHullEnv(config=config).observation_space.shape[0])).astype(np.float32)
    matters = rng.random(n) < 0.5
    residual = np.stack([np.full(n, 0.25), np.where(matters, 1.0, -1.0)], axis=1)
    data = {"obs": obs, "residual": residual, "denoised": np.full((n, 2), np.nan),
            "episode_seed": np.repeat(np.arange(30), n // 30), ADVANTAGE: np.where(matters, 9.0, 1.0)}
    assert sample_weights(data, None) is None
    assert sample_weights(data, 1.0).mean() == pytest.approx(1.0)
    fitted = {}
    for weight in (None, 0.5, 1.0):
        model = D.make_student(config, seed=1)
        result = D.fit(model, data, replace(settings, advantage_weight=weight), seed=1)
        assert ("held_out_loss" in result) == (weight is not None)
        fitted[weight] = D.student_residual(model, result["normaliser"](obs)).mean(axis=0)
    assert fitted[None][1] == pytest.approx(0.0, abs=0.1)
    assert fitted[0.5][1] == pytest.approx(0.4, abs=0.1) and fitted[1.0][1] == pytest.approx(0.8, abs=0.1)
    assert all(f[0] == pytest.approx(0.25, abs=0.08) for f in fitted.values())  # the throttle label is one
    with pytest.raises(ValueError, match="advantage_weight needs the planner's advantage in every state"):
        D.fit(D.make_student(config, seed=1), {k: v for k, v in data.items() if k != ADVANTAGE},
              replace(settings, advantage_weight=1.0))
    for bad in (0.0, 1.5, float("nan")):
        with pytest.raises(ValueError, match="advantage_weight"):
            D.DistilSettings(advantage_weight=bad)


def test_the_students_hidden_layers_are_a_setting(tmp_path):
    """--hidden-sizes: the student's policy network has those layers, loads and evaluates as any student, and a
    run is resumed only with its own; the default is SB3's MlpPolicy exactly (2×64)."""
    from planing_env.agents.imitation import student_hidden_sizes

    config = D.DistilSettings().config()
    default = D.make_student(config, seed=3)
    assert student_hidden_sizes(default) == (64, 64)
    assert "policy_kwargs" not in default.__dict__ or not default.policy_kwargs.get("net_arch")
    small = dict(SMOKE, episodes_per_round=2, episode_s=3.0)
    path = D.distil(tmp_path / "wide", D.DistilSettings(rounds=1, hidden_sizes=(96, 32, 16), **small))
    model = load_model(path)
    assert student_hidden_sizes(model) == (96, 32, 16)
    assert student_hidden_sizes(D.make_student(config, hidden_sizes=(8,))) == (8,)
    record = json.loads((tmp_path / "wide" / "train_info.json").read_text())["distillation"]["settings"]
    assert record["hidden_sizes"] == [96, 32, 16]
    report = evaluate(str(path), TINY)
    assert np.isfinite(report.overall["mean_return"])
    with pytest.raises(ValueError, match=r"hidden layers \(96, 32, 16\)"):
        D.distil(tmp_path / "wide", D.DistilSettings(rounds=1, **small), resume=True)
    for bad in ((), (0,), (64,) * 5, (64.5,)):
        with pytest.raises(ValueError, match="hidden_sizes"):
            D.DistilSettings(hidden_sizes=bad)


def test_every_fit_holds_out_the_same_episodes():
    """An episode is held out in every fit or in none, so a warm refit's held-out error is of states the old
    student never trained on (a split drawn afresh per fit made it optimistic: the refit kept epoch 0)."""
    from planing_env.agents.imitation import held_out_episodes

    seeds = np.arange(100, 400)
    held = held_out_episodes(seeds, 0.1)
    assert 0.05 < held.mean() < 0.15
    for n in (30, 100, 250):  # a growing dataset: the first n episodes' split is the whole one's, restricted
        assert np.array_equal(held_out_episodes(seeds[:n], 0.1), held[:n])
    assert np.array_equal(held_out_episodes(seeds[::-1], 0.1), held[::-1])  # by seed, not by position
    assert held_out_episodes(seeds[:2], 0.01).sum() == 1  # too few episodes for the share: one is held out


def test_a_fit_that_kept_its_starting_weights_is_said_in_the_progress_line():
    # Best held-out epoch 0: the refit learnt nothing from the round's labels (a warm refit's trap).
    assert "WARNING" in D._kept_warning({"best_epoch": 0}, "warm") and "--refit-learning-rate" in \
        D._kept_warning({"best_epoch": 0}, "warm")
    assert "WARNING" in D._kept_warning({"best_epoch": 0}, "scratch")
    assert D._kept_warning({"best_epoch": 3}, "warm") == ""
    with pytest.raises(ValueError, match="refit"):
        D.DistilSettings(refit="hot")


def test_ctrl_c_keeps_the_dataset_and_the_student(tmp_path, monkeypatch):
    real = D.rollout
    calls = []

    def interrupted_after_one(*args, **kwargs):
        if calls:
            raise KeyboardInterrupt
        calls.append(1)
        return real(*args, **kwargs)

    monkeypatch.setattr(D, "rollout", interrupted_after_one)
    with pytest.raises(TrainingInterrupted) as stop:
        D.distil(tmp_path, D.DistilSettings(rounds=2, **dict(SMOKE, episode_s=2.0)))
    data = np.load(tmp_path / D.DATASET)
    assert int(data["episodes"]) == 1 and len(data["obs"]) == 40
    assert stop.value.model_path.is_file() and type(load_model(stop.value.model_path)).__name__ == "PPO"
    assert json.loads((tmp_path / "train_info.json").read_text())["interrupted"] is True


@pytest.mark.parametrize("refit", D.REFITS)
def test_ctrl_c_in_a_fit_saves_the_best_weights_with_their_statistics(tmp_path, monkeypatch, refit):
    import pickle

    import torch

    step, calls = torch.optim.Adam.step, []

    def stepping(self, *args, **kwargs):  # Ctrl-C in round 1's fit (round 0's takes 30 minibatches here)
        calls.append(1)
        if len(calls) == 35:
            raise KeyboardInterrupt
        return step(self, *args, **kwargs)

    monkeypatch.setattr(torch.optim.Adam, "step", stepping)
    with pytest.raises(TrainingInterrupted):
        D.distil(tmp_path, D.DistilSettings(rounds=2, refit=refit,
                                            **dict(SMOKE, episode_s=2.0, episodes_per_round=2)))
    data = np.load(tmp_path / D.DATASET)
    assert int(data["episodes"]) == 4 and len(calls) == 35
    with open(tmp_path / "ppo_vecnormalize.pkl", "rb") as f:
        saved = pickle.load(f).obs_rms
    if refit == "warm":  # the weights fitted so far, with the statistics of the whole dataset they were fitted on
        assert np.allclose(saved.mean, data["obs"].astype(np.float64).mean(axis=0))
    else:  # a fresh student half fitted is not kept: round 0's student, with round 0's statistics
        first = data["obs"][data["round"] == 0].astype(np.float64)
        assert len(first) < len(data["obs"]) and np.allclose(saved.mean, first.mean(axis=0))


def test_only_training_side_seeds_and_valid_settings(tmp_path, capsys):
    with pytest.raises(ValueError, match="training-side seeds"):
        D.DistilSettings(seed=EVAL_SEED_BASE)
    with pytest.raises(ValueError, match="evaluation"):  # seeds that would run into the evaluation grid's
        D.distil(tmp_path, D.DistilSettings(seed=EVAL_SEED_BASE - 2, rounds=1, episodes_per_round=3))
    assert not (tmp_path / D.DATASET).exists()
    assert main(["distil", "--out", str(tmp_path), "--seed", "10000"]) == 2
    assert "seed" in capsys.readouterr().err
    with pytest.raises(ValueError, match="observations"):
        D.DistilSettings(observations="oracle")
    for bad in (dict(beta=(1.5,)), dict(residual_scale=0.0), dict(rounds=-1), dict(temperature=-1.0)):
        with pytest.raises(ValueError):
            D.DistilSettings(**bad)
    # the rollouts' seas: the env's ranges (Hs 0.3–2 m, Tp 4.5–7.5 s), named in the error
    for key, bad in (("hs_m", (1.0, 2.5)), ("tp_s", (3.0,)), ("hs_m", (float("nan"),))):
        with pytest.raises(ValueError, match=key):
            D.DistilSettings(**{key: bad})
    assert main(["distil", "--out", str(tmp_path), "--hs", "1.0,2.5"]) == 2
    err = capsys.readouterr().err
    assert "--hs" in err and "2" in err, err
    # --results writes the evaluation: without one it is refused before any label
    assert main(["distil", "--out", str(tmp_path), "--results", str(tmp_path / "r.json")]) == 2
    assert "--evaluate" in capsys.readouterr().err and not (tmp_path / D.DATASET).exists()


def test_a_smoke_privileged_distillation_observes_the_path_and_evaluates_in_its_own_track(tmp_path):
    """The privileged track: standard sensors, the history and the sea on the path (read from the simulator)
    every 0.5 s over the planner's horizon (the smoke's 1 s: 0.5 and 1 s); its student brings that
    observation to the evaluation, whose report puts it in the privileged track."""
    out = tmp_path / "privileged"
    path = D.distil(out, D.DistilSettings(observations="privileged", rounds=1, **SMOKE))
    data = np.load(out / D.DATASET)
    config = D.DistilSettings(observations="privileged", **SMOKE).config()
    assert config.privileged_lookahead_s == (0.5, 1.0) and config.history_s == 1.0
    env = PlaningHullEnv(config=config)
    assert data["obs"].shape[1] == env.observation_space.shape[0] == 12 + 2 * 2 + 3 * 10
    policy = resolve_policy(str(path), PlaningHullEnv().unwrapped._fleet.config)
    assert policy.observation_changes["privileged_lookahead_s"] == (0.5, 1.0)
    report = evaluate(str(path), TINY)
    assert report.track == "privileged" and np.isfinite(report.overall["mean_return"])


def test_the_privileged_look_ahead_reaches_the_planners_horizon():
    """The privileged student sees the sea its teacher plans over: every 0.5 s up to the horizon and the
    horizon itself; at the default 3 s that is the set the shipped student was made with."""
    assert D.privileged_lookahead(3.0) == D.OBSERVATION_SETS["privileged"]["privileged_lookahead_s"]
    assert D.DistilSettings(observations="privileged").config().privileged_lookahead_s == (
        0.5, 1.0, 1.5, 2.0, 2.5, 3.0)
    assert D.privileged_lookahead(4.5) == (0.5, 1.0, 1.5, 2.0, 2.5, 3.0, 3.5, 4.0, 4.5)
    assert D.privileged_lookahead(3.2) == (0.5, 1.0, 1.5, 2.0, 2.5, 3.0, 3.2)
    assert D.privileged_lookahead(0.3) == (0.3,)
    # the other tracks do not depend on the horizon
    for track in ("standard", "instrumented"):
        assert (D.DistilSettings(observations=track, horizon_s=4.5).observation_options()
                == D.OBSERVATION_SETS[track])


def test_the_residual_scale_rule_and_its_runs(tmp_path):
    """The rule the shipped records state, on their own figures: privileged 1463/1515/1580/1396 with the
    largest scale nose-diving → 0.85; standard 1484/1518/1556/1445 with 0.85 and 1 too slow → 0.7. Then a
    smoke student run at two scales on a tiny grid: the runs differ, its record is left as it was."""
    def rows(returns, speeds, ends):
        return [{"scale": s, "return": r, "speed_vs_damping_kn": v, "terminations": e}
                for s, r, v, e in zip(RS.RESIDUAL_SCALES, returns, speeds, ends)]

    assert RS.chosen_scale(rows((1463, 1515, 1580, 1396), (0, 0, 0, 0), (0, 0, 0, 1))) == 0.85
    assert RS.chosen_scale(rows((1484, 1518, 1556, 1445), (0.1, -0.3, -0.9, -2.4), (0, 0, 0, 0))) == 0.7
    assert RS.chosen_scale(rows((1490, 1510, 1512, 1400), (0, 0, 0, 0), (0, 0, 0, 0))) == 0.7  # 1% of 1512: 1496.9
    assert RS.chosen_scale(rows((1, 2, 3, 4), (1, 1, 1, 1), (0, 0, 0, 0))) is None
    path = D.distil(tmp_path / "s", D.DistilSettings(rounds=1, **SMOKE))
    record = (tmp_path / "s" / "ppo_train_info.json").read_text()
    result = RS.choose_residual_scale(path, scales=(0.3, 1.0), grid=TINY)
    assert [r["scale"] for r in result["rows"]] == [0.3, 1.0] and result["grid"] == "tiny"
    assert result["rows"][0]["return"] != result["rows"][1]["return"]
    assert result["chosen"] in (0.3, 1.0, None)
    assert (tmp_path / "s" / "ppo_train_info.json").read_text() == record
    with pytest.raises(ValueError, match="scale"):
        RS.choose_residual_scale(path, scales=(0.0,), grid=TINY)


def test_residual_ppo_starts_from_a_distilled_student(tmp_path):
    """`train --init-from`: PPO's actor and observation statistics are the student's at the start (the same
    deterministic action on the same observation), its log std the one asked for, and a few hundred steps
    of residual PPO run from there with the student's residual and observation options."""
    import pickle

    import torch

    from planing_env.agents.train import _student, init_policy_from, train

    student = D.distil(tmp_path / "student", D.DistilSettings(rounds=1, **SMOKE))
    model = D.make_student(D.DistilSettings().config(), seed=5)  # a fresh PPO of the same observation
    obs = torch.as_tensor(np.random.default_rng(0).standard_normal((4, model.observation_space.shape[0])),
                          dtype=torch.float32)
    theirs = load_model(student).policy.get_distribution(obs).distribution.mean
    assert not torch.allclose(model.policy.get_distribution(obs).distribution.mean, theirs, atol=1e-3)
    init_policy_from(model, student, log_std=-1.5)
    assert torch.allclose(model.policy.get_distribution(obs).distribution.mean, theirs, atol=1e-6)
    assert torch.allclose(model.policy.log_std, torch.full((2,), -1.5))
    assert _student(tmp_path / "student", "ppo")["config_changes"] == {"history_s": 1.0}
    with pytest.raises(ValueError, match="algo must be 'ppo'"):
        _student(tmp_path / "student", "sac")
    with pytest.raises(ValueError, match="residual"):
        train("ppo", init_from=tmp_path / "student", residual="pi", total_timesteps=10, out_dir=tmp_path / "x")

    with pytest.raises(ValueError, match="observation options differ"):  # another observation than the student's
        train("ppo", init_from=tmp_path / "student", config_changes={"history_s": 0.5}, total_timesteps=10,
              out_dir=tmp_path / "x")
    # Fine-tuning in chosen seas: options besides the observation are added to the student's.
    rough = train("ppo", total_timesteps=64, n_envs=1, out_dir=tmp_path / "rough", progress_bar=False,
                  tensorboard=False, init_from=tmp_path / "student", progress_every_s=1e9,
                  config_changes={"hs_range_m": (1.2, 1.8), "tp_range_s": (4.5, 5.5)})
    recorded = json.loads((tmp_path / "rough" / "train_info.json").read_text())["config_changes"]
    assert recorded == {"history_s": 1.0, "hs_range_m": [1.2, 1.8], "tp_range_s": [4.5, 5.5]}
    assert resolve_policy(rough, D.DistilSettings().config()).observation_changes == {"history_s": 1.0}
    path = train("ppo", total_timesteps=256, n_envs=1, out_dir=tmp_path / "ft", progress_bar=False,
                 tensorboard=False, init_from=tmp_path / "student", init_log_std=-1.5, progress_every_s=1e9)
    info = json.loads((tmp_path / "ft" / "train_info.json").read_text())
    assert info["init_from"].endswith("ppo.zip") and info["init_log_std"] == -1.5
    assert info["residual"] == "damping" and info["residual_scale"] == 0.5
    assert info["config_changes"] == {"history_s": 1.0} and info["timesteps_done"] >= 256
    tuned = load_model(path)
    assert tuned.observation_space.shape == load_model(student).observation_space.shape
    with open(tmp_path / "student" / "ppo_vecnormalize.pkl", "rb") as f:
        fitted = pickle.load(f).obs_rms
    with open(tmp_path / "ft" / "ppo_vecnormalize.pkl", "rb") as f:
        after = pickle.load(f).obs_rms
    assert after.count > fitted.count  # the statistics continued from the student's, not from scratch
