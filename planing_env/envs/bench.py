"""Environment timings for ``planing-env bench`` (figures printed, never asserted)."""

from __future__ import annotations

import gc
import math
import resource
import time
from functools import partial

import gymnasium as gym
import numpy as np

from .config import LATEST_VERSION

# The ids the bench measures: the newest model's (the results record them: "env_id", "regular_env_id").
ENV_ID = f"PlaningHull-v{LATEST_VERSION}"
REGULAR_ENV_ID = f"PlaningHullRegular-v{LATEST_VERSION}"


def _steps_per_second(env, n_steps: int, repeats: int, vector: bool = False) -> float:
    """Best steps/s over ``repeats`` runs of ``n_steps`` random actions (resets included as they come)."""
    rng = np.random.default_rng(0)
    env.reset(seed=0)
    space = env.action_space
    shape = space.shape
    actions = rng.uniform(space.low, space.high, (256, *shape)).astype(np.float32)
    # Gentle actions (full throttle band, tabs mostly in) so episodes run long, as a trained policy's do.
    if not vector and shape == (2,):
        actions[:, 0] = np.abs(actions[:, 0])
        actions[:, 1] = -1.0 + 0.2 * np.abs(actions[:, 1])
    best = 0.0
    for _ in range(repeats):
        t0 = time.perf_counter()
        for k in range(n_steps):
            out = env.step(actions[k % 256])
            if not vector and (out[2] or out[3]):
                env.reset()
        best = max(best, n_steps / (time.perf_counter() - t0))
    return best


def _vector_actions(n_envs):
    a = np.empty((n_envs, 2), dtype=np.float32)
    a[:, 0] = 0.6
    a[:, 1] = -0.9
    return a


def _vector_hull_steps_per_second(env, n_envs: int, n_steps: int, repeats: int) -> float:
    env.reset(seed=0)
    a = _vector_actions(n_envs)
    best = 0.0
    for _ in range(repeats):
        t0 = time.perf_counter()
        for _ in range(n_steps):
            env.step(a)
        best = max(best, n_steps * n_envs / (time.perf_counter() - t0))
    return best


def _kernel_hull_steps_per_second(env, n_envs: int, n_steps: int, repeats: int) -> float:
    """Best hull-steps/s of the env's compiled kernel alone (``Batch.step``: no Python of the env, no
    signals, no bookkeeping), on the commands of one env step with the gentle actions. Each repeat starts
    from a reset, and one in which a hull failed (its later steps return at once) is not counted."""
    fleet = env.unwrapped.fleet
    batch = fleet.batch
    best = 0.0
    for _ in range(repeats):
        env.reset(seed=0)
        env.step(_vector_actions(n_envs).reshape(env.action_space.shape))
        t0 = time.perf_counter()
        for _ in range(n_steps):
            batch.step()
        seconds = time.perf_counter() - t0
        if np.all(batch.status == 0):
            best = max(best, n_steps * n_envs / seconds)
    return best


def _interleaved_best(measures: dict, rounds: int) -> dict:
    """The best (largest) value of each zero-argument measure over ``rounds`` rounds, the measures taken
    in turn within each round: the machine's load (which moves its speed by 2× within a minute here)
    then falls on all of them alike, and their ratios hold."""
    best = dict.fromkeys(measures, 0.0)
    for _ in range(rounds):
        for name, measure in measures.items():
            best[name] = max(best[name], measure())
    return best


def _rss_mb() -> float:
    return resource.getrusage(resource.RUSAGE_SELF).ru_maxrss / 1024.0


def memory_growth(n_small: int = 10_000, n_large: int = 1_000_000) -> tuple[float, float]:
    """Peak RSS (MB) after ``n_small`` and after ``n_large`` steps of one env (with resets)."""
    env = gym.make(f"planing_env:{ENV_ID}")
    env.reset(seed=0)
    a = np.array([0.6, -0.9], dtype=np.float32)
    small = large = 0.0
    for k in range(n_large):
        _, _, te, tr, _ = env.step(a)
        if te or tr:
            env.reset()
        if k + 1 == n_small:
            gc.collect()
            small = _rss_mb()
    gc.collect()
    large = _rss_mb()
    return small, large


FIRST_USE_SCRIPT = """
import time
t0 = time.perf_counter()
import gymnasium as gym
import planing_env
env = gym.make({env_id!r})
env.reset(seed=0)
env.step(env.action_space.sample())
print(time.perf_counter() - t0)
"""


def first_use_seconds() -> dict:
    """Wall time from ``import planing_env`` to the first env step in a fresh process, with an empty numba
    cache (what a user sees right after install) and again with the cache that run wrote; and whether the
    compile message was printed."""
    import os
    import subprocess
    import sys
    import tempfile

    from .. import _compile  # (not `from .._compile import`: that marks a module as compiled)

    out = {}
    with tempfile.TemporaryDirectory() as cache:
        env = {**os.environ, "NUMBA_CACHE_DIR": cache}
        env.pop(_compile.QUIET_ENV, None)
        for label in ("cold", "warm"):
            run = subprocess.run([sys.executable, "-c", FIRST_USE_SCRIPT.format(env_id=ENV_ID)], env=env,
                                 capture_output=True, text=True, timeout=900, check=True)
            out[f"first_use_{label}_s"] = float(run.stdout.strip().splitlines()[-1])
            if label == "cold":
                out["first_use_message_printed"] = _compile.COMPILE_MESSAGE.split("(")[0].strip() in run.stderr
    return out


def _vector_modes_n64(n_steps: int, repeats: int) -> dict:
    """Native N = 64 with the kernel serial, threaded and on the measured choice (the default), and
    Gymnasium's SyncVectorEnv of the same env, and the native env's kernel alone, interleaved repeat by
    repeat (:func:`_interleaved_best`)."""
    rows: dict = {}
    envs = {mode: gym.make_vec(ENV_ID, num_envs=64, parallel_kernel=flag)
            for mode, flag in (("serial", False), ("threaded", True), ("measured", None))}
    envs["sync"] = gym.make_vec(ENV_ID, num_envs=64, vectorization_mode="sync")
    # The same native env's kernel alone: what native / sync would be if the env's Python cost nothing.
    envs["kernel"] = gym.make_vec(ENV_ID, num_envs=64)
    measures = {mode: partial(_vector_hull_steps_per_second, venv, 64, n_steps, 1) for mode, venv in envs.items()}
    measures["sync"] = partial(_vector_hull_steps_per_second, envs["sync"], 64, max(20, n_steps // 4), 1)
    measures["kernel"] = partial(_kernel_hull_steps_per_second, envs["kernel"], 64, n_steps, 1)
    best = _interleaved_best(measures, repeats)
    rows["sync_vector_N64_hull_steps_per_s"] = best.pop("sync")
    rows["vector_N64_kernel_only_hull_steps_per_s"] = best.pop("kernel")
    rows["native_over_sync_N64_kernel_only"] = (rows["vector_N64_kernel_only_hull_steps_per_s"]
                                                / rows["sync_vector_N64_hull_steps_per_s"])
    rows["native_over_sync_N64"] = best["measured"] / rows["sync_vector_N64_hull_steps_per_s"]
    for mode, rate in best.items():
        rows[f"vector_N64_{mode}_hull_steps_per_s"] = rate
    batch = envs["measured"].unwrapped.fleet.batch
    rows["vector_N64_measured_threaded_share"] = batch.threaded_calls / max(batch.calls, 1)
    return rows


def _halfcheetah():
    """MuJoCo ``HalfCheetah-v5`` through ``gym.make`` (None without mujoco: the ``bench`` extra)."""
    try:
        return gym.make("HalfCheetah-v5")
    except (ImportError, gym.error.DependencyNotInstalled):
        return None


def env_benchmark(quick: bool = False) -> dict:
    import planing_env  # noqa: F401  (registers the ids)

    from .config import config_for_id

    repeats = 2 if quick else 5
    n = 300 if quick else 2000
    config = config_for_id(ENV_ID)
    rows: dict = {"env_id": ENV_ID, "regular_env_id": REGULAR_ENV_ID, "env_integrator": config.integrator,
                  "env_strips": config.n_strips, "env_substeps": config.n_substeps, "env_repeats": repeats}
    # The single-env rows are ratios of each other: measured round by round, interleaved. (Their keys name
    # no id: the results record which ids they measured.)
    singles = {"pendulum_v1": gym.make("Pendulum-v1"), "env": gym.make(ENV_ID),
               "regular_env": gym.make(REGULAR_ENV_ID)}
    cheetah = _halfcheetah()
    if cheetah is not None:
        singles["halfcheetah_v5"] = cheetah
    # The env's kernel alone (the single env's batch of one hull): a floor under the step ratios, what they
    # would be if everything of the step outside the compiled kernel cost nothing.
    measures = {f"{name}_steps_per_s": partial(_steps_per_second, env, n, 1) for name, env in singles.items()}
    measures["kernel_only_steps_per_s"] = partial(_kernel_hull_steps_per_second, gym.make(ENV_ID), 1,
                                                  max(100, n // 4), 4)
    rows.update(_interleaved_best(measures, repeats))
    best_kernel = rows["kernel_only_steps_per_s"]
    rows["step_cost_over_pendulum"] = rows["pendulum_v1_steps_per_s"] / rows["env_steps_per_s"]
    rows["kernel_only_over_pendulum"] = rows["pendulum_v1_steps_per_s"] / best_kernel
    if cheetah is not None:
        rows["step_cost_over_halfcheetah"] = rows["halfcheetah_v5_steps_per_s"] / rows["env_steps_per_s"]
        rows["kernel_only_over_halfcheetah"] = rows["halfcheetah_v5_steps_per_s"] / best_kernel
    # Native vector env against Gymnasium's SyncVectorEnv of the same env.
    sizes = (1, 16, 64) if quick else (1, 16, 64, 256)
    for size in sizes:
        venv = gym.make_vec(ENV_ID, num_envs=size)
        steps = max(20, (n if not quick else 100) // max(1, size // 4))
        rows[f"vector_N{size}_hull_steps_per_s"] = _vector_hull_steps_per_second(venv, size, steps, repeats)
    rows.update(_vector_modes_n64(40 if quick else 150, repeats))
    small, large = memory_growth(10_000, 100_000 if quick else 1_000_000)
    rows["rss_mb_after_1e4_steps"] = small
    rows[f"rss_mb_after_{'1e5' if quick else '1e6'}_steps"] = large
    if not quick:  # a cold compile takes longer than the quick mode's minute
        rows.update(first_use_seconds())
    return {k: (float(v) if isinstance(v, (int, float, np.floating)) and not math.isnan(v) else v)
            for k, v in rows.items()}
