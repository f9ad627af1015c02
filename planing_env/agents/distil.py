"""``planing-env distil``: distil the perfect-information planner (``mpc-oracle``) into a policy that sees
only the boat's sensors, by dataset aggregation (DAgger: Ross, Gordon & Bagnell 2011, "A reduction of
imitation learning and structured prediction to no-regret online learning", AISTATS).

Round k rolls out a mixture of the planner and the current student (at every step the planner acts with
probability β_k, the student otherwise; round 0 is the planner alone), labels every visited state with
the planner's action from that exact state (:meth:`~planing_env.agents.oracle.OracleController.label`:
a fresh plan, not the open-loop remainder of an earlier one; with ``label_seeds`` K > 1, the average of K
planners' labels, :class:`~planing_env.agents.oracle.LabelEnsemble`), adds the labels to the dataset and fits the
student on all of it. Rolling out the student is what makes the labels cover the states the student
reaches, its own mistakes included; mixing in the planner keeps rollouts alive long enough to reach
(and label) the states near a nose-dive. Each label also records the planner's advantage over ``damping``
in that state (its best candidate's horizon return minus its zero residual's: what following the planner
there is worth); ``advantage_weight`` λ weights the fit by it (cost-sensitive imitation, AggreVaTe: Ross &
Bagnell 2014, :func:`~planing_env.agents.imitation.sample_weights`).

The student is a residual on ``damping``, like the shipped agents (:mod:`planing_env.agents.residual`):
action = clip(damping(obs) + ``residual_scale`` · π(obs), −1, 1), with π regressed (mean squared error)
on the planner's residual a_planner − a_damping (clipped to the action range: SB3 clips π there). A
scale of 1 copies the planner; AGENTS-style measurements on release 0.2 found the whole residual
nose-diving (averaging the planner's near-bang-bang tab leaves a bias) and half of it safe more often.
π is the mean-action network of an SB3 PPO ``MlpPolicy`` (2×64 tanh, SB3's default), fitted here and
saved with ``model.save`` beside a ``VecNormalize`` holding the dataset's observation statistics and a
training record (``ppo_train_info.json``, residual and observation options), so ``planing-env evaluate
--controller RUN/ppo.zip``, ``planing-env curve RUN`` (a checkpoint per round, indexed by labels),
the zoo and residual fine-tuning take it as any trained model.

Observation sets are tracks (:data:`OBSERVATION_SETS`): ``standard`` (the boat's sensors with a history),
``instrumented`` (plus the wave radar) and ``privileged`` (the standard sensors and history plus the sea
along the boat's path every 0.5 s over the planner's horizon, read from the simulator:
``privileged_lookahead_s``, :func:`privileged_lookahead`).
The privileged student is the check that distillation works (it should come close to the planner); it
is never compared with the other tracks, whose sensors a boat can carry.

Training-side seeds only: every episode's seed is below
:data:`~planing_env.agents.evaluate.EVAL_SEED_BASE`. The dataset (``dataset.npz``) is saved after every
episode; ``resume=True`` loads it and the student, and continues with the next round and the next seeds.
Ctrl-C saves the dataset and the student and raises
:class:`~planing_env.agents.progress.TrainingInterrupted`.
"""

from __future__ import annotations

import json
import sys
import time
from dataclasses import asdict, dataclass, replace
from pathlib import Path

import numpy as np

from ..envs import PlaningEnvConfig, PlaningHullEnv
from ..envs.config import config_for_id
from .evaluate import BENCHMARK_ENV_ID, EVAL_SEED_BASE, vecnormalize_path
from .imitation import (
    ADVANTAGE,
    FIELDS,
    OPTIONAL_FIELDS,
    SEED_LABELS,
    STUDENT_HIDDEN_SIZES,
    Dataset,
    Normaliser,
    fit,
    make_student,
    student_hidden_sizes,
    student_residual,
    targets,
)

LOOKAHEAD_STEP_S = 0.5


def privileged_lookahead(horizon_s: float) -> tuple[float, ...]:
    """The privileged track's look-ahead times (s): every 0.5 s up to the planner's horizon, and the horizon
    itself, so the student sees the sea its teacher plans over (3 s: 0.5, 1, …, 3; 4.5 s: 0.5, …, 4.5)."""
    times = [LOOKAHEAD_STEP_S * k for k in range(1, int(np.floor(horizon_s / LOOKAHEAD_STEP_S + 1e-9)) + 1)]
    if not times or horizon_s - times[-1] > 1e-9:
        times.append(float(horizon_s))
    return tuple(round(t, 9) for t in times)


OBSERVATION_SETS = {
    "standard": {"history_s": 1.0},
    "instrumented": {"history_s": 1.0, "wave_preview_m": (5.0, 10.0, 20.0, 30.0)},
    "privileged": {"history_s": 1.0, "privileged_lookahead_s": privileged_lookahead(3.0)},
}
"""Observation options of each track (standard and instrumented: those of the shipped ``zoo:ppo`` /
``zoo:ppo_preview``; privileged: the sea on the path every 0.5 s over the planner's default 3 s horizon,
extended to a longer horizon by :meth:`DistilSettings.observation_options`)."""

REFITS = ("warm", "scratch")
"""How each DAgger round refits the student on the aggregate dataset. ``warm`` (the default): from the last
student's weights, with a fresh Adam at ``refit_learning_rate``, keeping the best held-out epoch (epoch 0,
the student unchanged, included). ``scratch``: a fresh network at ``learning_rate``, as DAgger trains each
policy on all the data (Ross et al. 2011). Measured on the main command's dataset (45,418 labels) and on
a rough-sea round's (55,392), the same held-out episodes: warm at 3e-4 lowered the held-out error on both
(best epochs 6 and 5), warm at 1e-3 kept the student unchanged on the first, and scratch refits depend on
the network's initial draw (throttle R² 0.29–0.32 against the first fit's 0.40 and the warm refits'
0.39–0.44). The shipped students were made with warm refits at 1e-3 and a held-out split drawn afresh
per fit, which made the old weights' held-out error optimistic (they had trained on some of it), so
their refits could keep epoch 0 and learn nothing (both rough-sea rounds of 2026-12-21 did)."""
ENV_ID = BENCHMARK_ENV_ID  # students learn on the model they are benchmarked on (the newest)
ALGO = "ppo"  # the saved model's class and file stem (curve and the zoo find it as a PPO run)
DATASET = "dataset.npz"


@dataclass
class DistilSettings:
    """What one distillation run does (every field is recorded in the training record)."""

    observations: str = "standard"
    rounds: int = 4
    episodes_per_round: int = 6
    episode_s: float = 90.0
    hs_m: tuple[float, ...] = (0.7, 1.0, 1.5)
    tp_s: tuple[float, ...] = (5.0, 6.5)
    seed: int = 100  # the first episode's seed; episode i of the run's whole history has seed + i
    beta: tuple[float, ...] = (1.0, 0.5, 0.25, 0.0)  # planner's share per round (the last repeats)
    n_candidates: int = 16
    horizon_s: float = 3.0
    temperature: float | None = None  # fit the denoised label (cost-weighted candidates) instead of the argmax
    label_seeds: int = 1  # planners (candidate seeds) labelling each state; the label is their average
    label_replan_s: float | None = None  # label with the planner's committed plans, one every this (s); None: fresh
    tab_quantile: float | None = None  # fit the tab's τ-quantile instead of its mean (imitation.fit_loss)
    advantage_weight: float | None = None  # λ of the cost-sensitive fit (imitation.sample_weights)
    residual_scale: float = 0.5
    hidden_sizes: tuple[int, ...] = STUDENT_HIDDEN_SIZES  # the student's hidden layers (imitation.make_student)
    epochs: int = 40
    batch_size: int = 256
    learning_rate: float = 1e-3
    validation_share: float = 0.1  # held out of every fit (early stopping, and the error reported)
    refit: str = "warm"  # each round's fit: from the last student ("warm") or a fresh one ("scratch"): REFITS
    refit_learning_rate: float = 3e-4  # Adam's step in warm refits (learning_rate: the first fit and scratch)
    progress_every_s: float = 15.0

    def __post_init__(self):
        from ..envs.config import _number

        if self.observations not in OBSERVATION_SETS:
            raise ValueError(f"observations = {self.observations!r} is not one of {sorted(OBSERVATION_SETS)}")
        for key, lo, hi in (("rounds", 0, 1000), ("episodes_per_round", 1, 10_000), ("epochs", 1, 100_000),
                            ("batch_size", 1, 1_000_000), ("n_candidates", 2, 4096), ("label_seeds", 1, 64)):
            value = getattr(self, key)
            if not (isinstance(value, (int, np.integer)) and lo <= value <= hi):
                raise ValueError(f"{key} = {value!r} is outside the valid range [{lo}, {hi}]")
        sizes = tuple(self.hidden_sizes)
        if not (1 <= len(sizes) <= 4 and all(isinstance(n, (int, np.integer)) and 1 <= n <= 4096 for n in sizes)):
            raise ValueError(f"hidden_sizes = {self.hidden_sizes!r}: 1 to 4 layers of 1 to 4096 units each")
        self.hidden_sizes = tuple(int(n) for n in sizes)
        _number("episode_s", self.episode_s, 0.05, 3600.0)
        _number("horizon_s", self.horizon_s, 0.05, 600.0)
        _number("residual_scale", self.residual_scale, 1e-6, 2.0)
        _number("learning_rate", self.learning_rate, 1e-9, 1.0)
        _number("refit_learning_rate", self.refit_learning_rate, 1e-9, 1.0)
        _number("validation_share", self.validation_share, 0.01, 0.5)
        if self.temperature is not None:
            _number("temperature", self.temperature, 1e-9, 1e9)
        if self.tab_quantile is not None:
            _number("tab_quantile", self.tab_quantile, 0.01, 0.99)
        if self.label_replan_s is not None:
            _number("label_replan_s", self.label_replan_s, 1e-3, self.horizon_s)
        if self.advantage_weight is not None:
            _number("advantage_weight", self.advantage_weight, 1e-6, 1.0)
        if not self.beta or any(not 0.0 <= b <= 1.0 for b in self.beta):
            raise ValueError(f"beta = {self.beta!r}: each planner share must lie in [0, 1]")
        if not (isinstance(self.seed, (int, np.integer)) and 0 <= self.seed < EVAL_SEED_BASE):
            raise ValueError(f"seed = {self.seed!r}: distillation uses training-side seeds in [0, {EVAL_SEED_BASE}) "
                             f"(evaluation uses ≥ {EVAL_SEED_BASE})")
        if not self.hs_m or not self.tp_s:
            raise ValueError("hs_m and tp_s need at least one sea state each")
        if self.refit not in REFITS:
            raise ValueError(f"refit = {self.refit!r} is not valid; choose one of {REFITS}")
        from ..validity import COMMAND_OPTIONS

        for key, option in (("hs_m", "hs"), ("tp_s", "tp")):
            low, high = COMMAND_OPTIONS["distil"][option][:2]
            for value in getattr(self, key):
                _number(key, value, low, high)

    def beta_of(self, round_index: int) -> float:
        return float(self.beta[min(round_index, len(self.beta) - 1)])

    def observation_options(self) -> dict:
        """The track's observation options; the privileged look-ahead reaches the planner's horizon."""
        options = dict(OBSERVATION_SETS[self.observations])
        if "privileged_lookahead_s" in options:
            options["privileged_lookahead_s"] = privileged_lookahead(self.horizon_s)
        return options

    def config(self) -> PlaningEnvConfig:
        """The env the student learns on: :data:`ENV_ID`'s model with the track's observations."""
        return config_for_id(ENV_ID, episode_s=self.episode_s, spectrum="jonswap", **self.observation_options())

    def as_dict(self) -> dict:
        d = asdict(self)
        return {k: list(v) if isinstance(v, tuple) else v for k, v in d.items()}


# --------------------------------------------------------------------------------------------------
# Rollouts and labels
# --------------------------------------------------------------------------------------------------
def make_labeller(settings: DistilSettings, env):
    from .oracle import LabelEnsemble

    committed = {} if settings.label_replan_s is None else {"replan_s": settings.label_replan_s}
    labeller = LabelEnsemble(env.config, settings.label_seeds, fresh=settings.label_replan_s is None,
                             n_candidates=settings.n_candidates, horizon_s=settings.horizon_s, **committed)
    labeller.attach(env)
    return labeller


def rollout(env, labeller, settings: DistilSettings, beta: float, seed: int, hs: float, tp: float, rng,
            student=None, normaliser=None, on_step=None) -> dict:
    """One episode under the β-mixture, every state labelled by the planner. Returns the dataset rows."""
    obs, _ = env.reset(seed=int(seed), options={"hs_m": hs, "tp_s": tp})
    labeller.reset(obs)
    rows = {k: [] for k in (*FIELDS, *OPTIONAL_FIELDS)}
    steps = 0
    while True:
        labels = labeller.label(obs, settings.temperature)
        label = labels[0]  # the first planner acts; the label is the average of all of them
        planner_acts = student is None or rng.random() < beta
        if planner_acts:
            action = label.action
        else:
            residual = student_residual(student, normaliser(obs))[0]
            action = np.clip(label.damping + settings.residual_scale * residual, -1.0, 1.0)
        rows["obs"].append(np.asarray(obs, dtype=np.float32))
        # The residuals the planners' actions make over damping after the action clip, averaged over the seeds.
        rows["damping"].append(label.damping)
        residuals = np.array([one.action - one.damping for one in labels])
        denoised = np.array([one.denoised_action - one.damping if one.denoised_action is not None
                             else np.full(2, np.nan) for one in labels])
        rows["residual"].append(residuals.mean(axis=0))
        rows["denoised"].append(denoised.mean(axis=0))
        if len(labels) > 1:
            rows[SEED_LABELS].append(denoised if settings.temperature is not None else residuals)
        rows["planner_acted"].append(planner_acts)
        rows[ADVANTAGE].append(label.advantage)
        obs, _, terminated, truncated, info = env.step(action.astype(np.float32))
        steps += 1
        if on_step is not None:
            on_step()
        if terminated or truncated:
            break
    n = len(rows["obs"])
    out = {k: np.asarray(v) for k, v in rows.items() if v}
    out["round"] = np.zeros(n, dtype=np.int32)
    out["episode_seed"] = np.full(n, int(seed), dtype=np.int64)
    out["terminated"] = bool(terminated)
    out["termination_reason"] = info.get("termination_reason") if terminated else None
    out["time_s"] = float(info.get("time_s", steps * env.config.dt))
    return out


class _Progress:
    def __init__(self, total_labels: int, label: str, every_s: float, stream=None):
        self.total, self.label, self.every_s = total_labels, label, every_s
        self.stream = stream if stream is not None else sys.stdout
        self.done = 0
        self.start = self.last = time.perf_counter()
        self.where = ""

    def step(self):
        self.done += 1
        now = time.perf_counter()
        if now - self.last >= self.every_s:
            self.last = now
            self.say(self.line(now))

    def line(self, now):
        from .progress import _duration

        elapsed = now - self.start
        rate = self.done / elapsed if elapsed > 0 else 0.0
        left = (self.total - self.done) / rate if rate > 0 else float("inf")
        return (f"[{self.label}] {self.where}: {self.done:,}/{self.total:,} labels at most "
                f"({100.0 * self.done / max(self.total, 1):.0f}%), {rate:.1f} labels/s, elapsed {_duration(elapsed)}, "
                f"ETA {_duration(left)} at most")

    def say(self, text):
        print(text, file=self.stream, flush=True)


# --------------------------------------------------------------------------------------------------
# The run
# --------------------------------------------------------------------------------------------------
def distil(out_dir: str | Path, settings: DistilSettings | None = None, *, resume: bool = False,
           dataset: str | Path | None = None, stream=None) -> Path:
    """Run DAgger (see the module docstring) into ``out_dir`` and return the student's path
    (``out_dir/ppo.zip``).

    ``dataset``: start from the labels of another run (a ``dataset.npz`` of the same observation set, e.g.
    a shipped one: :func:`dataset_path`), copied into ``out_dir``; the student is fitted on them first, and
    ``settings.rounds`` = 0 stops there (a student from labels alone, no planner call).
    """
    import torch

    from .progress import TrainingInterrupted

    settings = settings or DistilSettings()
    out = Path(out_dir)
    out.mkdir(parents=True, exist_ok=True)
    dataset_path = out / DATASET
    model_path = out / f"{ALGO}.zip"
    if not resume and dataset_path.exists():
        raise ValueError(f"{dataset_path} exists: resume it (--resume) or choose another --out")
    if settings.rounds == 0 and dataset is None:
        raise ValueError("rounds = 0 fits a student on given labels only: pass a dataset (--dataset)")
    source = None if dataset is None else Path(dataset)
    if source is not None:
        if resume:
            raise ValueError("start from a dataset or resume a run, not both")
        if not source.is_file():
            raise ValueError(f"dataset {str(source)!r} does not exist")
        Dataset.load(source, settings).save(dataset_path, settings)
    torch.set_num_threads(1)
    config = settings.config()
    env = PlaningHullEnv(config=config)
    labeller = make_labeller(settings, env)
    obs_dim = env.observation_space.shape[0]
    history = []
    if (resume or source is not None) and dataset_path.exists():
        dataset = Dataset.load(dataset_path, settings)
        if (out / "train_info.json").is_file():
            history = json.loads((out / "train_info.json").read_text()).get("distillation", {}).get("rounds", [])
    else:
        dataset = Dataset(obs_dim)
    if dataset.obs_dim != obs_dim:
        raise ValueError(f"the dataset's observations have {dataset.obs_dim} values, the env's {obs_dim}")
    if settings.rounds and len(dataset) and dataset.label_seeds != settings.label_seeds:
        raise ValueError(f"the dataset's labels average {dataset.label_seeds} planner seed(s): extend it with "
                         f"label_seeds = {dataset.label_seeds}, not {settings.label_seeds}")
    last_seed = settings.seed + dataset.episodes + settings.rounds * settings.episodes_per_round - 1
    if last_seed >= EVAL_SEED_BASE:
        raise ValueError(f"this run would reach episode seed {last_seed} ≥ {EVAL_SEED_BASE} (the evaluation "
                         "seeds): lower --seed, --rounds or --episodes")
    model = make_student(config, seed=settings.seed, hidden_sizes=settings.hidden_sizes)
    normaliser = None
    if resume and model_path.is_file() and vecnormalize_path(model_path).is_file():
        from .evaluate import load_model

        model = load_model(model_path)
        if student_hidden_sizes(model) != settings.hidden_sizes:
            raise ValueError(f"the student in {out} has hidden layers {student_hidden_sizes(model)}: resume it with "
                             f"hidden_sizes = {student_hidden_sizes(model)}, not {settings.hidden_sizes}")
        import pickle

        with open(vecnormalize_path(model_path), "rb") as f:
            rms = pickle.load(f).obs_rms
        normaliser = Normaliser(rms.mean, rms.var, rms.count)
    elif len(dataset):  # a dataset without its student (given, or interrupted in round 0): fit it first
        started = time.perf_counter()
        result = fit(model, dataset.arrays(), settings, seed=settings.seed)
        result["wall_s"] = round(time.perf_counter() - started, 1)
        normaliser = result.pop("normaliser")
        # The labels' own history (a given dataset's rounds and episodes), then this fit.
        history.append({"round": "fit", "beta": None, "new_labels": 0, **result,
                        "source": None if source is None else _dataset_name(source),
                        "source_rounds_done": dataset.rounds_done, "source_episodes": dataset.episodes})

    seas = [(hs, tp) for hs in settings.hs_m for tp in settings.tp_s]
    steps_per_episode = config.max_episode_steps
    progress = _Progress(settings.rounds * settings.episodes_per_round * steps_per_episode,
                         f"distil {settings.observations}", settings.progress_every_s, stream)
    progress.say(f"[distil {settings.observations}] {settings.rounds} rounds × {settings.episodes_per_round} "
                 f"episodes of {settings.episode_s:g} s, {settings.n_candidates} candidates over "
                 f"{settings.horizon_s:g} s; dataset {len(dataset):,} labels from {dataset.episodes} episodes")
    rng = np.random.default_rng(settings.seed + dataset.episodes)
    interrupted = False
    try:
        for _ in range(settings.rounds):
            k = dataset.rounds_done
            started = time.perf_counter()
            beta = 1.0 if normaliser is None else settings.beta_of(k)
            new, ends = [], []
            for e in range(settings.episodes_per_round):
                seed = settings.seed + dataset.episodes
                hs, tp = seas[dataset.episodes % len(seas)]
                progress.where = f"round {k} (β {beta:g}), episode {e + 1}/{settings.episodes_per_round}"
                rows = rollout(env, labeller, settings, beta, seed, hs, tp, rng,
                               student=None if normaliser is None else model, normaliser=normaliser,
                               on_step=progress.step)
                rows["round"][:] = k
                if rows["terminated"]:
                    ends.append(f"{rows['termination_reason']} at {rows['time_s']:.1f} s (Hs {hs:g}, Tp {tp:g}, "
                                f"seed {seed})")
                dataset.add_episode(rows)
                new.append(rows)
                dataset.save(dataset_path, settings)
            # The student's error on this round's new labels before it trains on them (DAgger's own test).
            new_obs = np.concatenate([n["obs"] for n in new])
            new_y = targets({k2: np.concatenate([n[k2] for n in new]) for k2 in ("residual", "denoised")}, settings)
            before = (np.mean((student_residual(model, normaliser(new_obs)) - new_y) ** 2, axis=0)
                      if normaliser is not None else np.mean((student_residual(model, Normaliser.of(new_obs)(new_obs))
                                                              - new_y) ** 2, axis=0))
            # A first fit is of the fresh network already there, at learning_rate; a later one starts from the
            # last student (warm, at refit_learning_rate) or from a new network (scratch), which replaces the
            # old student only once its fit is done: Ctrl-C in the fit keeps the last student and its statistics.
            warm = normaliser is not None and settings.refit == "warm"
            fresh = normaliser is not None and not warm
            student = (make_student(config, seed=settings.seed + k, hidden_sizes=settings.hidden_sizes) if fresh
                       else model)
            how = replace(settings, learning_rate=settings.refit_learning_rate) if warm else settings
            try:
                result = fit(student, dataset.arrays(), how, seed=settings.seed + k)
            except KeyboardInterrupt as stop:
                if fresh:
                    stop.normaliser = normaliser
                raise
            model = student
            normaliser = result.pop("normaliser")
            dataset.rounds_done = k + 1
            dataset.save(dataset_path, settings)
            entry = {"round": k, "beta": beta, "new_labels": int(len(new_obs)),
                     "refit": "warm" if warm else "scratch", **result,
                     "new_labels_mse_before_fit": before.tolist(),
                     "planner_share": float(np.mean(np.concatenate([n["planner_acted"] for n in new]))),
                     "terminations": ends, "wall_s": round(time.perf_counter() - started, 1)}
            if settings.label_seeds > 1:
                from .imitation import label_reliability

                entry["label_reliability"] = label_reliability(np.concatenate([n[SEED_LABELS] for n in new]))
            history.append(entry)
            _save_student(model, normaliser, config, settings, out, history, len(dataset), checkpoint=True)
            progress.say(f"[distil {settings.observations}] round {k}: {len(new_obs):,} new labels "
                         f"({len(ends)} rollouts terminated), error of the student on them before the fit "
                         f"{_pair(before)}; fitted on {len(dataset):,}: held-out MSE {_pair(result['held_out_mse'])}, "
                         f"R² {_pair(result['held_out_r2'])} (throttle, tab){_reliability(entry)}"
                         f"{_kept_warning(result, settings.refit)}")
    except KeyboardInterrupt as stop:
        interrupted = True
        normaliser = getattr(stop, "normaliser", normaliser)  # interrupted in a fit: the weights' statistics
        print(f"\ninterrupted: saving the dataset ({len(dataset):,} labels) and the student", file=sys.stderr,
              flush=True)
        dataset.save(dataset_path, settings)
    if normaliser is None:  # interrupted before any fit: fit what there is, if anything
        if len(dataset) >= 10:
            normaliser = fit(model, dataset.arrays(), settings)["normaliser"]
        else:
            normaliser = Normaliser(np.zeros(obs_dim), np.ones(obs_dim), 1.0)
    _save_student(model, normaliser, config, settings, out, history, len(dataset), interrupted=interrupted)
    if interrupted:
        raise TrainingInterrupted(model_path, len(dataset))
    return model_path


def _kept_warning(result: dict, refit: str) -> str:
    """Say so when a fit kept its starting weights (best held-out epoch 0): it learnt nothing."""
    if result["best_epoch"] != 0:
        return ""
    hint = "; a lower --refit-learning-rate, or --refit scratch" if refit == "warm" else ""
    return (f"; WARNING: no epoch lowered the held-out error, so the fit kept its starting weights (the round "
            f"learnt nothing from its labels{hint})")


def _reliability(entry: dict) -> str:
    if "label_reliability" not in entry:
        return ""
    rel = entry["label_reliability"]
    return (f"; the new labels' agreement between planner seeds r {_pair(rel['single_label'])}, reliability of "
            f"their {rel['seeds']}-seed average {_pair(rel['average'])}")


def _pair(values) -> str:
    return ", ".join(f"{v:.3f}" for v in values)


def _save_student(model, normaliser, config, settings, out: Path, history, labels: int, checkpoint=False,
                  interrupted=False) -> None:
    from .train import _jsonable_gains

    path = out / f"{ALGO}.zip"
    model.save(path)
    normaliser.save(config, vecnormalize_path(path))
    changes = settings.observation_options()
    meta = {"algo": ALGO, "env_id": ENV_ID, "method": "distil", "timesteps": labels,
            "timesteps_done": labels, "interrupted": interrupted, "seed": settings.seed, "residual": "damping",
            "residual_scale": settings.residual_scale, "residual_gains": _jsonable_gains("damping"),
            "config_changes": {k: list(v) if isinstance(v, tuple) else v for k, v in changes.items()},
            "distillation": {"settings": settings.as_dict(), "labels": labels, "rounds": history}}
    text = json.dumps(meta, indent=2)
    (out / "train_info.json").write_text(text)
    path.with_name(path.stem + "_train_info.json").write_text(text)
    if checkpoint:  # `planing-env curve` reads these: the student after each round, indexed by labels
        folder = out / "checkpoints"
        folder.mkdir(exist_ok=True)
        model.save(folder / f"{ALGO}_{labels}_steps.zip")
        normaliser.save(config, folder / f"{ALGO}_vecnormalize_{labels}_steps.pkl")


def _dataset_name(path: Path) -> str:
    """``zoo:NAME`` for a shipped dataset (a record names it so, not by this machine's path), else the path."""
    try:
        if path.resolve() == shipped_dataset(path.parent.name).resolve():
            return f"zoo:{path.parent.name}"
    except ValueError:
        pass
    return str(path)


def shipped_dataset(name: str) -> Path:
    """The labels a shipped student was distilled from (``planing_env/agents/zoo/<name>/dataset.npz``)."""
    from importlib import resources

    path = Path(str(resources.files("planing_env.agents").joinpath(f"zoo/{name}/{DATASET}")))
    if not path.is_file():
        raise ValueError(f"no shipped dataset {name!r} (expected {path})")
    return path


# --------------------------------------------------------------------------------------------------
# The cost of a label
# --------------------------------------------------------------------------------------------------
def label_rate(n_candidates: int = 16, horizon_s: float = 3.0, labels: int = 200, seed: int = 100, hs_m=1.0,
               tp_s=5.0, temperature=None, observations="standard", label_seeds=1, label_replan_s=None) -> dict:
    """Labels per second of the planner driving one episode (one core: the planner's rows run serially); a
    label of K ``label_seeds`` is K plans; with ``label_replan_s`` a plan every that many seconds."""
    settings = DistilSettings(observations=observations, n_candidates=n_candidates, horizon_s=horizon_s,
                              episode_s=labels * config_for_id(ENV_ID).dt + 1.0, temperature=temperature,
                              label_seeds=label_seeds, label_replan_s=label_replan_s)
    env = PlaningHullEnv(config=settings.config())
    labeller = make_labeller(settings, env)
    obs, _ = env.reset(seed=seed, options={"hs_m": hs_m, "tp_s": tp_s})
    labeller.reset(obs)
    t0 = time.perf_counter()
    done = 0
    for _ in range(labels):
        label = labeller.label(obs, temperature)[0]
        obs, _, te, tr, _ = env.step(label.action.astype(np.float32))
        done += 1
        if te or tr:
            break
    wall = time.perf_counter() - t0
    return {"n_candidates": n_candidates, "horizon_s": horizon_s, "label_seeds": label_seeds,
            "label_replan_s": label_replan_s, "labels": done,
            "wall_s": wall, "labels_per_s": done / wall,
            "hull_steps_per_s": sum(p.replans for p in labeller.planners) * n_candidates * labeller.horizon_steps
            / wall}
