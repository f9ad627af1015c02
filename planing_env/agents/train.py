"""Train a baseline agent with Stable-Baselines3 on the native batched env.

Hyperparameters come from rl-zoo3-format YAML (``planing_env/agents/hyperparams/<algo>.yml``, one block
per env id): ``n_envs``, ``n_timesteps``, ``policy``, ``normalize`` (VecNormalize options), ``policy_kwargs``
(a Python expression, as rl-zoo3 writes it), ``noise_type``/``noise_std`` for TD3, and the algorithm's own
keyword arguments. The run writes, under its folder: the final model ``<algo>.zip`` with
``<algo>_vecnormalize.pkl`` beside it, the best model by evaluation (``best/best_model.zip`` and its
statistics), checkpoints, EvalCallback logs (``eval/evaluations.npz``) and TensorBoard logs (``tb/``).

Training seeds are below :data:`planing_env.agents.evaluate.EVAL_SEED_BASE`: the evaluation grid never
sees a training sea.
"""

from __future__ import annotations

import ast
import json
import math
import sys
import time
from dataclasses import dataclass
from importlib import resources
from pathlib import Path

import numpy as np

ALGOS = ("ppo", "sac", "td3", "tqc")
EVAL_ENV_SEED = 5_000  # the callback's evaluation env: training-side seeds, not the evaluation grid's


def load_hyperparams(algo: str, env_id: str = "PlaningHull-v2", path: str | Path | None = None) -> dict:
    """The hyperparameter block of ``env_id`` in an rl-zoo3-style YAML file."""
    import yaml

    if algo not in ALGOS:
        raise ValueError(f"algo = {algo!r} is not one of {ALGOS}")
    if path is None:
        text = resources.files("planing_env.agents").joinpath(f"hyperparams/{algo}.yml").read_text()
    else:
        path = Path(path)
        if not path.is_file():
            raise ValueError(f"hyperparameter file {str(path)!r} does not exist")
        text = path.read_text()
    data = yaml.safe_load(text)
    if env_id not in data:
        raise ValueError(f"no hyperparameters for {env_id!r} in {path or algo + '.yml'}; ids: {sorted(data)}")
    return dict(data[env_id])


def _expression(text):
    """rl-zoo3 writes policy_kwargs and normalize as Python expressions; evaluate them without builtins."""
    if not isinstance(text, str):
        return text
    tree = ast.parse(text, mode="eval")
    for node in ast.walk(tree):
        if isinstance(node, ast.Call) and not (isinstance(node.func, ast.Name) and node.func.id == "dict"):
            raise ValueError(f"only dict(...) calls are allowed in hyperparameter expressions, got {text!r}")
    return eval(compile(tree, "<hyperparams>", "eval"), {"__builtins__": {}}, {"dict": dict})


@dataclass
class HyperparamSetup:
    """An rl-zoo3 block split into what the training script reads itself and the model's arguments."""

    n_envs: int
    n_timesteps: int
    policy: str
    normalize: dict | bool  # VecNormalize's arguments, or False for none
    noise_type: str | None
    noise_std: float
    model_kwargs: dict  # for the SB3 algorithm (policy_kwargs evaluated)


def split_hyperparams(hp: dict) -> HyperparamSetup:
    """Split a block of :func:`load_hyperparams` (rl-zoo3's keys: n_envs, n_timesteps, policy, normalize,
    noise_type, noise_std; the rest go to the algorithm)."""
    hp = dict(hp)
    normalize = _expression(hp.pop("normalize", False))
    setup = HyperparamSetup(
        n_envs=int(hp.pop("n_envs", 1)), n_timesteps=int(hp.pop("n_timesteps", 1e5)),
        policy=hp.pop("policy", "MlpPolicy"), normalize={} if normalize is True else normalize,
        noise_type=hp.pop("noise_type", None), noise_std=float(hp.pop("noise_std", 0.1)), model_kwargs=hp)
    if "policy_kwargs" in hp:
        hp["policy_kwargs"] = _expression(hp["policy_kwargs"])
    return setup


def _algorithm(algo: str):
    if algo == "tqc":
        from sb3_contrib import TQC

        return TQC
    import stable_baselines3 as sb3

    return {"ppo": sb3.PPO, "sac": sb3.SAC, "td3": sb3.TD3}[algo]


def train(
    algo: str = "ppo",
    env_id: str = "PlaningHull-v2",
    *,
    total_timesteps: int | None = None,
    n_envs: int | None = None,
    seed: int = 0,
    out_dir: str | Path | None = None,
    hyperparams: str | Path | None = None,
    eval_freq: int | None = None,
    n_eval_episodes: int = 4,
    progress_bar: bool = True,
    tensorboard: bool = True,
    verbose: int = 0,
    config_changes: dict | None = None,
    torch_threads: int | None = 1,
    progress_every_s: float = 15.0,
    residual: str | None = None,
    residual_scale: float = 0.5,
    init_from: str | Path | None = None,
    init_log_std: float | None = None,
) -> Path:
    """Train ``algo`` on ``env_id`` and return the path of the saved final model (``.zip``).

    Progress: a progress bar on a terminal (``progress_bar``), one line every ``progress_every_s`` seconds
    otherwise (steps, steps/s, ETA, the last evaluation), and a line at every evaluation. Ctrl-C stops the
    run, saves the model and its VecNormalize statistics as at the end, and raises
    :class:`~planing_env.agents.progress.TrainingInterrupted` (a KeyboardInterrupt carrying the model's path).
    ``residual`` (a controller name, e.g. "damping") trains a residual policy: the env's action is
    clip(controller(obs) + ``residual_scale`` · π(obs), −1, 1) (:mod:`planing_env.agents.residual`), so
    learning starts at the controller; the model's training record says so and the evaluation protocol
    runs it the same way. ``torch_threads`` caps PyTorch's threads (1 by default: the small MLPs gain
    nothing from more, and extra threads fight the batched env and any other process for the cores; None
    leaves PyTorch's default).
    ``init_from`` (a run folder or its ``ppo.zip``, e.g. a ``planing-env distil`` student) starts PPO from
    that model's policy: its actor (the mean-action network) and its observation statistics, with its
    residual, residual scale and observation options (which must agree with any given here; other
    ``config_changes``, e.g. the seas ``hs_range_m``, ``tp_range_s``, are added to them); the value
    network starts fresh and the log standard deviation at ``init_log_std`` (default: the YAML's
    ``log_std_init``), so exploration starts narrower than a fresh policy's.
    """
    from stable_baselines3.common.callbacks import CallbackList, CheckpointCallback
    from stable_baselines3.common.noise import NormalActionNoise
    from stable_baselines3.common.vec_env import VecMonitor, VecNormalize

    from ..envs.config import config_for_id
    from ..envs.sb3 import PlaningHullSB3VecEnv
    from .evaluate import EVAL_SEED_BASE, vecnormalize_path
    from .progress import AnnouncedEval, ProgressLines, TrainingInterrupted

    if not (isinstance(seed, int) and 0 <= seed < EVAL_SEED_BASE // 2):
        raise ValueError(
            f"seed = {seed!r}: training seeds lie in [0, {EVAL_SEED_BASE // 2}) (evaluation uses ≥ {EVAL_SEED_BASE})"
        )
    if torch_threads is not None:
        import torch

        torch.set_num_threads(int(torch_threads))
    setup = split_hyperparams(load_hyperparams(algo, env_id, hyperparams))
    n_envs = int(n_envs or setup.n_envs)
    steps = int(total_timesteps or setup.n_timesteps)
    if steps < 1:
        raise ValueError(f"total_timesteps = {steps} must be positive")
    policy, normalize, hp = setup.policy, setup.normalize, setup.model_kwargs
    noise_type, noise_std = setup.noise_type, setup.noise_std
    if noise_type not in (None, "normal"):
        raise ValueError(f"noise_type = {noise_type!r}: only 'normal' is supported")

    student = None
    if init_from is not None:
        student = _student(init_from, algo)
        if residual is None:
            residual, residual_scale = student["residual"], student["residual_scale"]
        elif (residual, residual_scale) != (student["residual"], student["residual_scale"]):
            raise ValueError(f"residual = {residual!r} × {residual_scale:g} differs from the init_from model's "
                             f"{student['residual']!r} × {student['residual_scale']}")
        # The observation must be the student's; other options (the seas, e.g. hs_range_m) may be added.
        from ..envs.observation import CONFIG_FIELDS

        given = {k: tuple(v) if isinstance(v, list) else v for k, v in (config_changes or {}).items()}
        observation = {k: v for k, v in given.items() if k in CONFIG_FIELDS}
        if observation and observation != student["config_changes"]:
            raise ValueError(f"config_changes = {config_changes!r}: the observation options differ from the "
                             f"init_from model's {student['config_changes']!r}")
        extra = {k: v for k, v in given.items() if k not in CONFIG_FIELDS}
        config_changes = {**student["config_changes"], **extra} or None
    if init_log_std is not None and not (math.isfinite(init_log_std) and -10.0 <= init_log_std <= 2.0):
        raise ValueError(f"init_log_std = {init_log_std!r} is outside the valid range [-10, 2]")

    base = config_for_id(env_id)
    if config_changes:
        base = base.with_changes(**config_changes)
    out = Path(out_dir or f"runs/{algo}_{env_id}_{seed}")
    out.mkdir(parents=True, exist_ok=True)

    venv = PlaningHullSB3VecEnv(num_envs=n_envs, config=base)
    venv.seed(seed * 1000)
    eval_env = PlaningHullSB3VecEnv(num_envs=1, config=base)
    eval_env.seed(EVAL_ENV_SEED + seed)
    if residual is not None:
        from .residual import ResidualVecEnv

        venv = ResidualVecEnv(venv, base, residual, residual_scale)
        eval_env = ResidualVecEnv(eval_env, base, residual, residual_scale)
    venv = VecMonitor(venv)
    eval_env = VecMonitor(eval_env)
    if normalize is not False:
        venv = VecNormalize(venv, gamma=hp.get("gamma", 0.99), **normalize)
        eval_env = VecNormalize(eval_env, training=False, norm_reward=False,
                                **{k: v for k, v in normalize.items() if k not in ("norm_reward",)})
    if noise_type == "normal":
        hp["action_noise"] = NormalActionNoise(np.zeros(2), noise_std * np.ones(2))

    cls = _algorithm(algo)
    model = cls(policy, venv, seed=seed, device="cpu", verbose=verbose,
                tensorboard_log=str(out / "tb") if tensorboard else None, **hp)
    if student is not None:
        init_policy_from(model, student["path"], init_log_std)
        if isinstance(venv, VecNormalize):
            venv.obs_rms = student["obs_rms"].copy()
            eval_env.obs_rms = student["obs_rms"].copy()
    elif init_log_std is not None and hasattr(model.policy, "log_std"):
        _set_log_std(model, init_log_std)
    episode_steps = base.max_episode_steps
    eval_every = int(eval_freq or max(episode_steps, steps // (10 * n_envs)))
    evaluation = AnnouncedEval(eval_env, best_model_save_path=str(out / "best"), log_path=str(out / "eval"),
                               eval_freq=max(1, eval_every), n_eval_episodes=n_eval_episodes, deterministic=True,
                               verbose=0)
    callbacks = [
        evaluation,
        CheckpointCallback(save_freq=max(1, steps // (4 * n_envs)), save_path=str(out / "checkpoints"),
                           name_prefix=algo, save_vecnormalize=True),
    ]
    # A bar only where it draws (a terminal); progress lines everywhere else.
    bar = bool(progress_bar) and sys.stdout.isatty()
    if not bar:
        callbacks.append(ProgressLines(steps, f"{algo} {env_id}", every_s=progress_every_s, evaluation=evaluation))
    t0 = time.perf_counter()
    interrupted = False
    try:
        model.learn(total_timesteps=steps, callback=CallbackList(callbacks), progress_bar=bar, tb_log_name=algo)
    except KeyboardInterrupt:
        interrupted = True
        print(f"\ninterrupted at {model.num_timesteps:,} steps: saving the model", file=sys.stderr, flush=True)
    wall = time.perf_counter() - t0
    model_path = out / f"{algo}.zip"
    model.save(model_path)
    if isinstance(venv, VecNormalize):
        venv.save(str(vecnormalize_path(model_path)))
        best = out / "best" / "best_model.zip"
        if best.is_file():
            venv.save(str(vecnormalize_path(best)))
    meta = {"algo": algo, "env_id": env_id, "timesteps": steps, "timesteps_done": int(model.num_timesteps),
            "interrupted": interrupted, "n_envs": n_envs, "seed": seed, "residual": residual,
            "residual_scale": residual_scale if residual is not None else None,
            # the base controller's gains as trained on (TUNED_GAINS may be retuned later)
            "residual_gains": _jsonable_gains(residual) if residual is not None else None,
            "init_from": str(student["path"]) if student is not None else None, "init_log_std": init_log_std,
            "wall_s": wall, "steps_per_s": steps / wall if wall > 0 else math.nan,
            "config_changes": {k: list(v) if isinstance(v, tuple) else v for k, v in (config_changes or {}).items()}}
    (out / "train_info.json").write_text(json.dumps(meta, indent=2))
    train_info_path(model_path).write_text(json.dumps(meta, indent=2))
    if interrupted:
        raise TrainingInterrupted(model_path, int(model.num_timesteps))
    return model_path


def _student(init_from, algo: str) -> dict:
    """The model ``init_from`` names (a run folder, a .zip or ``zoo:NAME``): path, residual, observation
    options, the observation statistics it was fitted with."""
    import pickle

    from .evaluate import vecnormalize_path

    if algo != "ppo":
        raise ValueError(f"init_from loads a PPO policy (a distil student or a PPO run): algo must be 'ppo', not "
                         f"{algo!r}")
    path = zoo_model(str(init_from)[4:]) if str(init_from).startswith("zoo:") else Path(init_from)
    if path.is_dir():
        path = path / "ppo.zip"
    if not path.is_file():
        raise ValueError(f"init_from = {str(init_from)!r}: no PPO model there (expected a run folder with ppo.zip)")
    info_path = train_info_path(path)
    if not info_path.is_file():
        info_path = path.parent / "train_info.json"
    info = json.loads(info_path.read_text()) if info_path.is_file() else {}
    stats = vecnormalize_path(path)
    if not Path(stats).is_file():
        raise ValueError(f"init_from = {str(init_from)!r}: no observation statistics ({stats}) beside the model")
    with open(stats, "rb") as f:
        obs_rms = pickle.load(f).obs_rms
    changes = {k: tuple(v) if isinstance(v, list) else v for k, v in (info.get("config_changes") or {}).items()}
    return {"path": path, "residual": info.get("residual"), "residual_scale": info.get("residual_scale") or 0.5,
            "config_changes": changes, "obs_rms": obs_rms}


def init_policy_from(model, path, log_std: float | None = None) -> None:
    """Copy the actor (features, policy MLP, action head) of the PPO model at ``path`` into ``model``'s
    policy; the value network stays as it is; the log std becomes ``log_std`` (None: unchanged)."""
    from stable_baselines3 import PPO

    source = PPO.load(path, device="cpu").policy.state_dict()
    target = model.policy.state_dict()
    actor = [k for k in source if k.startswith(("mlp_extractor.policy_net.", "action_net."))]
    for k in actor:
        if k not in target or target[k].shape != source[k].shape:
            raise ValueError(f"init_from model {str(path)!r}: its policy's {k} "
                             f"{tuple(source[k].shape)} does not fit this PPO's "
                             f"{tuple(target[k].shape) if k in target else 'absent'} (net_arch and observation "
                             "must match)")
        target[k] = source[k].clone()
    model.policy.load_state_dict(target)
    if log_std is not None:
        _set_log_std(model, log_std)


def _set_log_std(model, log_std: float) -> None:
    import torch

    with torch.no_grad():
        model.policy.log_std.fill_(log_std)


def _jsonable_gains(name: str) -> dict:
    from ..controllers import TUNED_GAINS

    return {k: float(v) for k, v in TUNED_GAINS.get(name, {}).items()}


def train_info_path(model_path: str | Path) -> Path:
    """Where a model's training record lives: ``<stem>_train_info.json`` beside it, else the run's file."""
    model_path = Path(model_path)
    own = model_path.with_name(model_path.stem + "_train_info.json")
    return own


def zoo_model(algo: str) -> Path:
    """Path of a shipped baseline model (``planing_env/agents/zoo/<algo>/<algo>.zip``)."""
    path = Path(str(resources.files("planing_env.agents").joinpath(f"zoo/{algo}/{algo}.zip")))
    if not path.is_file():
        raise ValueError(f"no shipped {algo} model (expected {path}); train one with `planing-env train --algo {algo}`")
    return path


def add_arguments(p) -> None:
    """The options of ``planing-env train`` (its parser is the command line's; the work is :func:`train`)."""
    from .. import validity

    p.add_argument("--algo", choices=("ppo", "sac", "td3", "tqc"), default="ppo")
    from .. import ENV_IDS, LATEST_ENV_ID

    p.add_argument("--env", default=LATEST_ENV_ID, choices=ENV_IDS,
                   help=f"the env id to train on (default {LATEST_ENV_ID}, the newest)")
    p.add_argument("--timesteps", type=int, default=None, help="default: the YAML's n_timesteps")
    p.add_argument("--n-envs", type=int, default=None, help="default: the YAML's n_envs")
    p.add_argument("--seed", type=int, default=0)
    p.add_argument("--out", default=None, help="run folder (default runs/<algo>_<env>_<seed>)")
    p.add_argument("--hyperparams", default=None, help="an rl-zoo3-format YAML file")
    p.add_argument("--evaluate", choices=("none", "smoke", "standard"), default="standard")
    p.add_argument("--wave-preview", type=validity.float_list, default=None,
                   help="observe the wave elevation at these distances ahead of the stem (m), e.g. 5,10,20,30")
    p.add_argument("--hs-range", type=validity.float_list, default=None, metavar="LO,HI",
                   help="the training episodes' significant wave heights (m), drawn uniformly in [LO, HI] "
                        "(default the env id's, 0.3,2 for -v1/-v2): e.g. 1.2,1.8 to fine-tune in rough seas")
    p.add_argument("--tp-range", type=validity.float_list, default=None, metavar="LO,HI",
                   help="the training episodes' peak periods (s), drawn uniformly in [LO, HI] (default the env id's)")
    p.add_argument("--no-progress", action="store_true", help="no progress bar")
    p.add_argument("--history-s", type=float, default=0.0,
                   help="observe the last S seconds of pitch, heave rate and bow peak acceleration at 10 Hz")
    p.add_argument("--residual", default=None, metavar="CONTROLLER",
                   help="train a residual policy on a classical controller (e.g. damping): "
                        "action = controller(obs) + scale · policy(obs), so learning starts at the bar")
    p.add_argument("--residual-scale", type=float, default=0.5, help="the residual's scale (default 0.5)")
    p.add_argument("--init-from", default=None, metavar="RUN_DIR|zoo:NAME",
                   help="start PPO from a trained policy (e.g. a `planing-env distil` student, or a shipped one: "
                        "zoo:distil_standard): its actor, "
                        "observation statistics, residual and observation options; a fresh value network")
    p.add_argument("--init-log-std", type=float, default=None,
                   help="the initial log std of the policy's actions (e.g. -1.5; default the YAML's)")
    p.add_argument("--json", action="store_true")
