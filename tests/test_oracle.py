"""The perfect-information reference (mpc-oracle): exact state copies, damping reproduced, and a gain."""

import numpy as np
import pytest

from planing_env.agents.evaluate import Grid, evaluate
from planing_env.agents.oracle import DampingLaw, OracleController
from planing_env.controllers import make_controller
from planing_env.envs import KNOT, PlaningHullEnv
from planing_env.envs.config import config_for_version
from planing_env.envs.core import Fleet

OPTIONS = {"hs_m": 1.0, "tp_s": 5.0, "initial_speed_mps": 30 * KNOT}


@pytest.mark.parametrize("noise", [{}, {"imu_noise_g": 0.05, "rate_noise_rad_s": 0.01}],
                         ids=["exact sensors", "noisy sensors"])
def test_copy_rows_lists_every_per_hull_array_and_copies_bit_identically(noise):
    # With noisy sensors the copies' generators must draw what the real boat's draws (copy_rows copies
    # the generator's state into each row's own generator).
    cfg = config_for_version(1, episode_s=30.0, history_s=0.5, **noise)
    env = PlaningHullEnv(config=cfg)
    env.reset(seed=11, options=OPTIONS)
    rng = np.random.default_rng(0)
    for _ in range(40):
        env.step(rng.uniform(-1, 1, 2).astype(np.float32))
    n = 7
    planner = Fleet(cfg, n)
    # Every per-hull array is copied (a new one must join the lists); all_rows is an index, not state.
    for owner, names in ((planner, Fleet.FLEET_ROW_ARRAYS), (planner.batch, Fleet.BATCH_ROW_ARRAYS)):
        per_hull = {k for k, v in vars(owner).items() if isinstance(v, np.ndarray) and v.ndim and v.shape[0] == n}
        assert per_hull - {"all_rows"} == set(names)
    planner.copy_rows(env.unwrapped.fleet, 0)
    real = env.unwrapped.fleet
    for _ in range(30):
        a = rng.uniform(-1, 1, 2).astype(np.float32)
        _, reward, te, tr, _ = env.step(a)
        planner.set_actions(np.tile(a.astype(np.float64), (n, 1)))
        planner.step_rows(planner.all_rows)
        for j in range(n):
            assert np.array_equal(planner.batch.states[j], real.batch.states[0])
            assert np.array_equal(planner.obs[j], real.obs[0])
            assert planner.reward[j] == reward
            assert np.array_equal(planner.acc[j], real.acc[0])
        assert not (te or tr)
    generators = {id(g) for g in planner.rngs} | {id(real.rngs[0])}
    assert len(generators) == n + 1  # each row draws from a generator of its own
    with pytest.raises(ValueError, match="cannot copy"):
        Fleet(cfg.with_changes(n_strips=20), 2).copy_rows(real, 0)


def test_the_vectorised_damping_law_is_the_controller_to_the_bit():
    cfg = config_for_version(1, episode_s=20.0)
    env = PlaningHullEnv(config=cfg)
    controller = make_controller("damping", cfg)
    law = DampingLaw(cfg, 1)
    obs, _ = env.reset(seed=2, options=OPTIONS)
    controller.reset(obs)
    law.reset([0], obs[None])
    done = False
    while not done:
        a = np.asarray(controller(obs), dtype=np.float32)
        assert np.array_equal(a, law(obs[None])[0].astype(np.float32))
        obs, _, te, tr, _ = env.step(a)
        done = te or tr


def test_the_oracle_without_noise_is_damping_and_with_it_does_better():
    grid = Grid("oracle-test", 1, (1.0,), (5.0,), (10_000,), 20.0)
    damping = evaluate("damping", grid)
    quiet = evaluate(OracleController(throttle_sigma=0.0, tab_sigma=0.0, n_candidates=4), grid)
    assert quiet.overall["mean_return"] == damping.overall["mean_return"]
    assert quiet.overall["a1_10_bow_g"] == damping.overall["a1_10_bow_g"]
    oracle = evaluate("mpc-oracle", grid)
    assert oracle.controller == "mpc-oracle" and oracle.track == "perfect information"
    assert damping.track == "standard" and damping.as_dict()["track"] == "standard"
    # Planning on the true future beats the feedback law it starts from (it can always keep its zero residual).
    assert oracle.overall["mean_return"] > damping.overall["mean_return"]
    assert oracle.overall["terminations"] == 0


def test_the_oracle_rejects_bad_settings():
    with pytest.raises(ValueError, match="n_candidates"):
        OracleController(n_candidates=1)
    with pytest.raises(ValueError, match="horizon_s"):
        OracleController(horizon_s=0.0)
    with pytest.raises(ValueError, match="tab_sigma"):
        OracleController(tab_sigma=-1.0)
    with pytest.raises(RuntimeError, match="attach"):
        OracleController().reset(np.zeros(12))
    with pytest.raises(ValueError, match="unknown damping gain"):
        DampingLaw(config_for_version(1), 2, k_roll=1.0)


def test_a_wave_radar_puts_a_policy_in_the_instrumented_track():
    from planing_env.agents.evaluate import TRACKS, track_of

    cfg = config_for_version(1)
    assert track_of(make_controller("damping", cfg), cfg) == "standard"
    assert track_of(make_controller("damping", cfg), cfg.with_changes(wave_preview_m=(10.0, 20.0))) == "instrumented"
    # The sea on the path (read from the simulator) is a track of its own, even with the radar beside it.
    assert track_of(make_controller("damping", cfg), cfg.with_changes(
        wave_preview_m=(10.0,), privileged_lookahead_s=(1.0,))) == "privileged"
    assert set(TRACKS) == {"standard", "instrumented", "privileged", "perfect information"}


def test_a_label_is_a_fresh_plan_from_the_exact_state_with_its_damping_part_apart():
    cfg = config_for_version(1, episode_s=6.0)
    env = PlaningHullEnv(config=cfg)
    labeller = OracleController(n_candidates=6, horizon_s=1.0)
    labeller.attach(env)
    # The same planner replanning every step as a controller: labels are its actions, bit for bit.
    driver = OracleController(n_candidates=6, horizon_s=1.0, replan_s=cfg.dt)
    shadow = PlaningHullEnv(config=cfg)
    driver.attach(shadow)
    damping = make_controller("damping", cfg)
    obs, _ = env.reset(seed=4, options=OPTIONS)
    shadow_obs, _ = shadow.reset(seed=4, options=OPTIONS)
    labeller.reset(obs)
    driver.reset(shadow_obs)
    damping.reset(obs)
    for _ in range(30):
        label = labeller.label(obs)
        assert np.array_equal(label.action.astype(np.float32), driver(shadow_obs))
        assert np.array_equal(label.damping.astype(np.float32), np.float32(damping(obs)))
        assert np.allclose(label.action, np.clip(label.damping + label.residual, -1, 1))
        assert label.denoised_action is None
        obs, *_ = env.step(label.action.astype(np.float32))
        shadow_obs, *_ = shadow.step(label.action.astype(np.float32))
    assert labeller.replans == 30
    # Whoever acts (here random actions), every state gets a label, and the damping part follows the
    # scalar law fed the same observations.
    rng = np.random.default_rng(1)
    for _ in range(10):
        label = labeller.label(obs, temperature=1e-9)
        assert np.array_equal(label.damping.astype(np.float32), np.float32(damping(obs)))
        # A vanishing temperature puts all the weight on the best candidate: the denoised label is the argmax.
        assert np.allclose(label.denoised_residual, label.residual) and label.weights.max() == pytest.approx(1.0)
        wide = labeller.label(obs := env.step(rng.uniform(-1, 1, 2).astype(np.float32))[0], temperature=1e9)
        damping(obs)
        assert np.allclose(wide.weights, 1.0 / 6.0)  # a huge temperature: the plain mean of the candidates
        obs, *_ = env.step(rng.uniform(-1, 1, 2).astype(np.float32))
    with pytest.raises(ValueError, match="temperature"):
        labeller.label(obs, temperature=-1.0)


def test_committed_labels_are_the_planner_acting_and_cost_a_plan_per_replan():
    """label(fresh=False): the planner's own schedule. Driving the env with those labels is the evaluated
    mpc-oracle (replanning every replan_s, its plan open loop on the damping law between), action for action;
    a plan is made every replan_s only; and the denoised label commits the cost-weighted average plan."""
    cfg = config_for_version(2, episode_s=6.0)
    env, shadow = PlaningHullEnv(config=cfg), PlaningHullEnv(config=cfg)
    labeller = OracleController(n_candidates=6, horizon_s=1.0, replan_s=0.25)
    driver = OracleController(n_candidates=6, horizon_s=1.0, replan_s=0.25)
    labeller.attach(env)
    driver.attach(shadow)
    obs, _ = env.reset(seed=4, options=OPTIONS)
    shadow_obs, _ = shadow.reset(seed=4, options=OPTIONS)
    labeller.reset(obs)
    driver.reset(shadow_obs)
    steps = 40
    per_plan = labeller.replan_steps
    assert per_plan == 5
    for k in range(steps):
        label = labeller.label(obs, temperature=1.0, fresh=False)
        assert np.array_equal(label.action.astype(np.float32), driver(shadow_obs)), k
        if k % per_plan == 0:  # a plan from this state: the denoised label is its candidates' first step averaged
            residuals, weights = labeller._residuals, label.weights
            assert np.allclose(label.denoised_residual, weights @ residuals[:, 0, :])
        else:  # later steps of the plan: the committed average plan's later steps, the weights as planned
            assert np.allclose(label.denoised_residual, weights @ residuals[:, k % per_plan, :])
            assert label.weights is weights
        obs, *_ = env.step(label.action.astype(np.float32))
        shadow_obs, *_ = shadow.step(label.action.astype(np.float32))
    assert labeller.replans == driver.replans == steps // per_plan
