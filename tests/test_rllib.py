"""Scale-out on Ray RLlib (the optional ``rllib`` extra): one PPO iteration on a local Ray with two env runners,
each stepping the native vector env, and the runners' seeds folded so that no two hulls meet the same sea."""

import math

import numpy as np
import pytest

pytest.importorskip("ray.rllib", reason="the rllib extra is not installed (pip install planing-env[rllib])")

import ray

from planing_env.rllib import RLlibPlaningVectorEnv, fold_seeds, make_rllib_env, rllib_env_name

NUM_ENV_RUNNERS, NUM_ENVS, SEED = 2, 2, 7
BATCH = 800  # 200 steps per hull: two 5 s episodes (100 steps at 20 Hz) each


def test_fold_seeds_are_disjoint_blocks():
    blocks = [set(fold_seeds(SEED + w, 4)) for w in range(8)]
    assert all(len(b) == 4 for b in blocks)
    assert len(set().union(*blocks)) == 32  # 8 runners × 4 hulls, no seed twice
    assert fold_seeds(3, 4) == [12, 13, 14, 15]


def test_creator_builds_the_native_vector_env():
    env = make_rllib_env({"num_envs": 3, "episode_s": 5.0}, env_id="PlaningHullRegular-v1")
    assert isinstance(env, RLlibPlaningVectorEnv) and env.num_envs == 3
    assert env.config.sea == "regular" and env.config.episode_s == 5.0
    obs, _ = env.reset(seed=5)  # a runner seed: folded
    assert env.seeds == [15, 16, 17] and obs.shape == (3, *env.single_observation_space.shape)
    with pytest.raises(ValueError, match="vector_entry_point"):
        make_rllib_env({"episode_s": 5.0})


@pytest.fixture(scope="module")
def local_ray():
    ray.init(num_cpus=2, include_dashboard=False, log_to_driver=False)
    yield
    ray.shutdown()


def test_one_ppo_iteration_on_two_runners(local_ray):
    from planing_env.rllib import ppo_config

    config = ppo_config(num_env_runners=NUM_ENV_RUNNERS, num_envs_per_env_runner=NUM_ENVS, seed=SEED,
                        train_batch_size=BATCH, minibatch_size=200, num_epochs=2, num_cpus_per_env_runner=0.5,
                        episode_s=5.0)
    assert config.env == rllib_env_name("PlaningHull-v2")  # the newest id by default
    algo = config.build_algo()
    try:
        result = algo.train()
        runners = algo.env_runner_group.foreach_env_runner(
            lambda r: (r.worker_index, type(r.env.unwrapped).__name__, r.env.unwrapped.seeds,
                       r.env.unwrapped.config.episode_s),
            local_env_runner=False)
        # The sea of every hull's current episode: Hs, Tp and the seed of its wave phases.
        seas = algo.env_runner_group.foreach_env_runner(
            lambda r: [(info["hs_m"], info["tp_s"], info["sea_seed"]) for info in r.env.unwrapped.fleet.episode_info],
            local_env_runner=False)
    finally:
        algo.stop()

    sampled = result["env_runners"]
    assert sampled["num_env_steps_sampled"] >= BATCH
    assert sampled["num_episodes"] >= NUM_ENV_RUNNERS * NUM_ENVS  # every hull finished at least one 5 s episode
    assert sampled["episode_len_mean"] == pytest.approx(100.0)
    assert math.isfinite(sampled["episode_return_mean"])
    assert -2000.0 < sampled["episode_return_mean"] < 100 * 1.5  # below the best possible 5 s return
    loss = result["learners"]["default_policy"]["total_loss"]
    assert np.isfinite(loss)

    # Each runner stepped the native vector env, seeded with its own block of seeds.
    assert sorted(w for w, *_ in runners) == [1, 2]
    for worker_index, cls, seeds, episode_s in runners:
        assert cls == "RLlibPlaningVectorEnv" and episode_s == 5.0
        assert seeds == fold_seeds(SEED + worker_index, NUM_ENVS)
    all_seeds = [s for *_, seeds, _ in runners for s in seeds]
    assert len(set(all_seeds)) == NUM_ENV_RUNNERS * NUM_ENVS
    # ... and the hulls met different seas.
    flat = [sea for runner in seas for sea in runner]
    assert len(set(flat)) == len(flat), flat
