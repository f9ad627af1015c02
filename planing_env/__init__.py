"""planing-env: a high-speed planing boat in head seas, for reinforcement learning and seakeeping.

The physics is the nonlinear time-domain strip theory of Zarnick (1978) for a hard-chine V hull in
surge, heave and pitch, compiled once (numba) and shared by every face of the package: the simulation
API, the Gymnasium environments, the native vector environment and the command line.
"""

from ._version import __version__ as __version__  # the public attribute; defined once in _version

ENV_IDS = ("PlaningHull-v2", "PlaningHullRegular-v2", "PlaningHull-v1", "PlaningHullRegular-v1", "PlaningHull-v0",
           "PlaningHullRegular-v0")
LATEST_ENV_ID = ENV_IDS[0]
"""The newest irregular-sea id: what training, the benchmark and RLlib run unless told otherwise."""
UNRECORDED_ENV_ID = "PlaningHull-v1"
"""The model of a result file that names none (written before -v2, when everything ran -v1)."""


def register_envs() -> None:
    """Register the environment ids with Gymnasium (idempotent; runs on import)."""
    import gymnasium

    from .envs.config import LATEST_VERSION, PlaningEnvConfig, config_for_id

    steps = PlaningEnvConfig().max_episode_steps
    entries = {
        "PlaningHull": ("PlaningHullEnv", "PlaningHullVectorEnv"),
        "PlaningHullRegular": ("PlaningHullRegularEnv", "PlaningHullRegularVectorEnv"),
    }
    for env_id in ENV_IDS:
        if env_id in gymnasium.registry:
            continue
        entry, vector_entry = entries[env_id.rpartition("-v")[0]]
        latest = env_id.endswith(f"-v{LATEST_VERSION}")
        gymnasium.register(
            id=env_id,
            entry_point=f"planing_env.envs:{entry}",
            vector_entry_point=f"planing_env.envs:{vector_entry}",
            max_episode_steps=steps,
            # An older version is its own default configuration; the latest is the classes' default.
            kwargs={} if latest else {"config": config_for_id(env_id)},
        )


register_envs()
