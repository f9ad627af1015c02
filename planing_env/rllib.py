"""Scale-out on Ray RLlib (the optional ``rllib`` extra: ``pip install planing-env[rllib]``).

RLlib's env runners here step the *native* vector env: each runner builds one
:class:`RLlibPlaningVectorEnv` (a :class:`~planing_env.envs.PlaningHullVectorEnv`, all of its hulls in one
kernel call) through the creator's vector entry point, with
``config.env_runners(gym_env_vectorize_mode="vector_entry_point")``, RLlib's mode for creators that return a
``gymnasium.vector.VectorEnv`` (ray-project/ray#58410; tested with ray 2.61.0, which pins gymnasium 1.2.2);
the default SYNC/ASYNC modes would wrap one single env per hull instead.

Seeds, folded with the runner index. RLlib seeds each runner's env once, at its first reset, with
``config.seed + worker_index`` (+ 1 000 000 on evaluation runners). A plain vector env would then seed its
hull ``i`` with ``runner seed + i``, so runner 1's second hull and runner 2's first hull would meet the same
sea. :class:`RLlibPlaningVectorEnv` folds the runner seed instead: hull ``i`` of a runner seeded ``s`` gets

    seed = num_envs · s + i = num_envs · (config.seed + worker_index) + i,

one block of ``num_envs`` seeds per runner, disjoint between runners, so no two hulls of a training start
on the same sea; later episodes draw from each hull's own generator. With ``seed=0`` the training seeds stay
below the evaluation protocol's (:data:`planing_env.agents.evaluate.EVAL_SEED_BASE`) while
``num_envs · (num_env_runners + 1) ≤ 10 000``. Without ``config.debugging(seed=...)`` RLlib passes no seed
and the seas are drawn from fresh entropy (distinct, not reproducible); :func:`ppo_config` always sets one.

(The worker index cannot reach the creator in this mode: in ray 2.61 the vector entry point receives
``env_context | {"num_envs": n}``, a plain dict without ``worker_index``; the folding therefore uses the
per-runner seed that RLlib passes to ``reset``.)

    from planing_env.rllib import ppo_config
    algo = ppo_config(num_env_runners=2, num_envs_per_env_runner=4).build_algo()
    algo.train()

Ray is imported only inside the functions that need it; ``import planing_env`` never imports it.
"""

from __future__ import annotations

import functools

import numpy as np

from . import ENV_IDS, LATEST_ENV_ID
from .envs.config import config_for_id
from .envs.vector import PlaningHullVectorEnv


def rllib_env_name(env_id: str = LATEST_ENV_ID) -> str:
    """The name under which :func:`register_rllib_envs` registers a planing-env id with RLlib (Tune's
    registry): ``planing_env/<id>``, distinct from the Gymnasium id, so that an unregistered name fails
    instead of silently building the plain vector env with unfolded seeds."""
    return f"planing_env/{env_id}"


def fold_seeds(runner_seed: int, num_envs: int) -> list[int]:
    """The seeds of a runner's hulls: ``num_envs · runner_seed + i`` (one disjoint block per runner)."""
    if runner_seed < 0:
        raise ValueError(f"runner seed must be non-negative, got {runner_seed}")
    return [num_envs * int(runner_seed) + i for i in range(num_envs)]


class RLlibPlaningVectorEnv(PlaningHullVectorEnv):
    """The native vector env as an RLlib runner steps it: an int seed at reset is the *runner's* seed and is
    folded by :func:`fold_seeds`; ``seeds`` keeps the hulls' seeds of the last seeded reset (None before)."""

    seeds: list[int] | None = None

    def reset(self, *, seed=None, options=None):
        if isinstance(seed, (int, np.integer)):
            seed = fold_seeds(int(seed), self.num_envs)
            self.seeds = seed
        elif seed is not None:
            self.seeds = [int(s) for s in seed]
        return super().reset(seed=seed, options=options)


def make_rllib_env(env_config, env_id: str = LATEST_ENV_ID) -> RLlibPlaningVectorEnv:
    """RLlib env creator: the native vector env of ``num_envs`` hulls (RLlib adds ``num_envs`` to the env
    config in ``vector_entry_point`` mode). Other keys of ``env_config`` are config changes
    (``episode_s=20.0``, ``hs_range_m=(0.5, 1.0)``, ...) on the default config of ``env_id``, or ``config``,
    a whole :class:`~planing_env.envs.PlaningEnvConfig`."""
    changes = dict(env_config or {})
    if "num_envs" not in changes:
        raise ValueError("the planing-env RLlib creator builds a native vector env: set "
                         "config.env_runners(gym_env_vectorize_mode='vector_entry_point') (ppo_config does)")
    num_envs = int(changes.pop("num_envs"))
    config = changes.pop("config", None)
    if config is None:
        config = config_for_id(env_id)
    return RLlibPlaningVectorEnv(num_envs=num_envs, config=config, **changes)


def register_rllib_envs() -> list[str]:
    """Register every planing-env id with RLlib under :func:`rllib_env_name` (idempotent); return the names.

    Ray's registry, not Gymnasium's, is what reaches the env runners' processes."""
    from ray.tune.registry import register_env

    names = []
    for env_id in ENV_IDS:
        register_env(rllib_env_name(env_id), functools.partial(make_rllib_env, env_id=env_id))
        names.append(rllib_env_name(env_id))
    return names


def observation_filter(env=None, spaces=None, device=None):
    """Env-to-module connector: running mean/std normalisation of the observation (RLlib's MeanStdFilter,
    its statistics merged over the runners), as ``VecNormalize`` does for the SB3 agents."""
    from ray.rllib.connectors.env_to_module import MeanStdFilter

    return MeanStdFilter()


def ppo_config(env_id: str = LATEST_ENV_ID, *, num_env_runners: int = 2, num_envs_per_env_runner: int = 4,
               seed: int = 0, train_batch_size: int | None = None, minibatch_size: int = 256, num_epochs: int = 5,
               lr: float = 3e-4, hidden: tuple[int, ...] = (64, 64), num_cpus_per_env_runner: float = 1.0,
               **env_changes):
    """A small PPO config (RLlib's new API stack) for a planing-env id.

    ``num_env_runners`` runners of ``num_envs_per_env_runner`` hulls each (native vector env, seeds folded as
    in the module docstring); ``train_batch_size`` env steps per iteration (default: 200 steps per hull); a
    ``hidden`` tanh MLP for policy and value, not shared; observations normalised by :func:`observation_filter`.
    ``env_changes`` are config changes of the env (e.g. ``episode_s=20.0``).
    """
    import gymnasium as gym
    from ray.rllib.algorithms.ppo import PPOConfig
    from ray.rllib.core.rl_module.default_model_config import DefaultModelConfig

    register_rllib_envs()
    if train_batch_size is None:
        train_batch_size = 200 * max(num_env_runners, 1) * num_envs_per_env_runner
    return (
        PPOConfig()
        .environment(rllib_env_name(env_id), env_config=dict(env_changes))
        .env_runners(
            num_env_runners=num_env_runners,
            num_envs_per_env_runner=num_envs_per_env_runner,
            gym_env_vectorize_mode=gym.VectorizeMode.VECTOR_ENTRY_POINT,
            num_cpus_per_env_runner=num_cpus_per_env_runner,
            env_to_module_connector=observation_filter,
        )
        .training(train_batch_size_per_learner=train_batch_size, minibatch_size=min(minibatch_size, train_batch_size),
                  num_epochs=num_epochs, lr=lr, gamma=0.99, lambda_=0.95, clip_param=0.2, entropy_coeff=0.0)
        .rl_module(model_config=DefaultModelConfig(fcnet_hiddens=list(hidden), fcnet_activation="tanh",
                                                   vf_share_layers=False))
        .debugging(seed=seed)
    )
