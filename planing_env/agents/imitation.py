"""The supervised half of distillation (:mod:`planing_env.agents.distil`): the aggregated labels, the student
network and its fit.

The student is the mean-action network of an SB3 PPO ``MlpPolicy``, regressed (mean squared error) on the
planner's residual over ``damping``; its observation statistics are kept as ``VecNormalize`` applies them, so
the saved model and statistics load as any trained SB3 model. ``settings`` below is a
:class:`FitSettings` (a run's fitting fields and observation set).
"""

from __future__ import annotations

from pathlib import Path
from typing import Protocol

import numpy as np

from ..envs import PlaningEnvConfig


class FitSettings(Protocol):
    """What the fit and the dataset read of a run's settings (:class:`~planing_env.agents.distil.DistilSettings`)."""

    observations: str
    temperature: float | None
    epochs: int
    batch_size: int
    learning_rate: float
    validation_share: float
    tab_quantile: float | None
    advantage_weight: float | None

DATASET_FORMAT = 1

# --------------------------------------------------------------------------------------------------
# The dataset
# --------------------------------------------------------------------------------------------------
FIELDS = ("obs", "damping", "residual", "denoised", "round", "episode_seed", "planner_acted")
SEED_LABELS = "seed_labels"
"""The optional field of labels averaged over K > 1 planner seeds (``label_seeds``): (n, K, 2), each seed's own
target (its denoised residual with a temperature, its argmax otherwise); ``residual`` and ``denoised`` are
then the averages over the seeds."""
ADVANTAGE = "advantage"
"""The optional field (n,) of how much the planner's action matters in each state: the first planner's horizon
return of its best candidate minus that of its zero residual (``damping`` alone from this state), in the
reward's units, ≥ 0 (with committed labels, ``label_replan_s``, that of the last plan). Large where ``damping``
would end the run within the horizon (the making way forfeited) or slam hard; near 0 where the planner cannot
improve on it. Cost-sensitive imitation weights the fit by it
(AggreVaTe: Ross & Bagnell 2014)."""
OPTIONAL_FIELDS = (SEED_LABELS, ADVANTAGE)


class Dataset:
    """Aggregated labels: per state the raw observation, the damping action, the planner's residual
    (argmax) and its denoised residual (NaN without a temperature), the round, the episode's seed and
    whether the planner acted at that step."""

    def __init__(self, obs_dim: int):
        self.obs_dim = obs_dim
        self.parts = {k: [] for k in FIELDS}
        self.episodes = 0  # episodes rolled out so far (the next seed is seed + episodes)
        self.rounds_done = 0

    def add_episode(self, rows: dict) -> None:
        for k in FIELDS:
            self.parts[k].append(np.asarray(rows[k]))
        for k in OPTIONAL_FIELDS:
            if k in rows:
                self.parts.setdefault(k, []).append(np.asarray(rows[k]))
        self.episodes += 1

    @property
    def label_seeds(self) -> int:
        """How many planner seeds each label averages (1: a single planner's)."""
        return int(self.parts[SEED_LABELS][0].shape[1]) if self.parts.get(SEED_LABELS) else 1

    def arrays(self) -> dict:
        out = {}
        for k in FIELDS:
            if self.parts[k]:
                out[k] = np.concatenate(self.parts[k])
            else:
                out[k] = np.zeros((0, self.obs_dim) if k == "obs" else (0, 2) if k in ("damping", "residual",
                                                                                        "denoised") else (0,))
        if self.parts.get(SEED_LABELS):
            out[SEED_LABELS] = np.concatenate(self.parts[SEED_LABELS])
        if self.parts.get(ADVANTAGE) and sum(len(p) for p in self.parts[ADVANTAGE]) == len(self):
            out[ADVANTAGE] = np.concatenate(self.parts[ADVANTAGE])  # only when every state has one
        return out

    def __len__(self) -> int:
        return int(sum(len(p) for p in self.parts["round"]))

    def save(self, path: Path, settings: FitSettings) -> None:
        tmp = path.with_name(path.stem + ".tmp.npz")
        np.savez_compressed(tmp, format=DATASET_FORMAT, episodes=self.episodes, rounds_done=self.rounds_done,
                            observations=settings.observations, **self.arrays())
        tmp.replace(path)  # never a half-written dataset (Ctrl-C during the write)

    @classmethod
    def load(cls, path: Path, settings: FitSettings) -> Dataset:
        with np.load(path) as data:
            if int(data["format"]) != DATASET_FORMAT:
                raise ValueError(f"{path}: dataset format {int(data['format'])}, expected {DATASET_FORMAT}")
            if str(data["observations"]) != settings.observations:
                raise ValueError(f"{path} holds {str(data['observations'])!r} observations, not "
                                 f"{settings.observations!r}")
            ds = cls(int(data["obs"].shape[1]))
            for k in FIELDS:
                ds.parts[k].append(np.asarray(data[k]))
            for k in OPTIONAL_FIELDS:
                if k in data.files:
                    ds.parts[k] = [np.asarray(data[k])]
            ds.episodes, ds.rounds_done = int(data["episodes"]), int(data["rounds_done"])
        return ds


# --------------------------------------------------------------------------------------------------
# The student
# --------------------------------------------------------------------------------------------------
STUDENT_HIDDEN_SIZES = (64, 64)
"""The student network's hidden layers by default: SB3's MlpPolicy's own (2×64 tanh)."""


def make_student(config: PlaningEnvConfig, seed: int = 0, hidden_sizes: tuple[int, ...] = STUDENT_HIDDEN_SIZES):
    """An untrained SB3 PPO with an MlpPolicy (tanh) on the env's observation space: its policy network's hidden
    layers are ``hidden_sizes`` (the default: SB3's own 2×64, built exactly as SB3 builds it); the value
    network keeps SB3's 2×64 (a student has none to fit; residual fine-tuning starts one afresh)."""
    import torch
    from stable_baselines3 import PPO

    from ..envs.sb3 import PlaningHullSB3VecEnv

    torch.set_num_threads(1)
    kwargs = {}
    if tuple(hidden_sizes) != STUDENT_HIDDEN_SIZES:
        kwargs["policy_kwargs"] = {"net_arch": {"pi": [int(n) for n in hidden_sizes], "vf": list(STUDENT_HIDDEN_SIZES)}}
    return PPO("MlpPolicy", PlaningHullSB3VecEnv(num_envs=1, config=config), seed=seed, device="cpu", verbose=0,
               **kwargs)


def student_hidden_sizes(model) -> tuple[int, ...]:
    """The hidden layers' widths of a student's policy network (as :func:`make_student` takes them)."""
    import torch

    return tuple(m.out_features for m in model.policy.mlp_extractor.policy_net if isinstance(m, torch.nn.Linear))


def student_residual(model, obs_norm: np.ndarray) -> np.ndarray:
    """π(obs) as SB3's deterministic predict gives it (the mean action, clipped to [−1, 1])."""
    import torch

    with torch.no_grad():
        mean = _mean_action(model.policy, torch.as_tensor(np.atleast_2d(obs_norm), dtype=torch.float32))
    return np.clip(mean.numpy().astype(np.float64), -1.0, 1.0)


def _mean_action(policy, obs):
    features = policy.extract_features(obs, policy.pi_features_extractor)
    return policy.action_net(policy.mlp_extractor.forward_actor(features))


class Normaliser:
    """Observation statistics as VecNormalize applies them (so the saved VecNormalize reproduces them)."""

    clip_obs = 10.0
    epsilon = 1e-8

    def __init__(self, mean, var, count):
        self.mean, self.var, self.count = np.asarray(mean, np.float64), np.asarray(var, np.float64), float(count)

    @classmethod
    def of(cls, obs: np.ndarray) -> Normaliser:
        obs = obs.astype(np.float64)
        return cls(obs.mean(axis=0), obs.var(axis=0), len(obs))

    def __call__(self, obs) -> np.ndarray:
        x = np.asarray(obs, dtype=np.float64)
        return np.clip((x - self.mean) / np.sqrt(self.var + self.epsilon), -self.clip_obs, self.clip_obs)

    def save(self, config: PlaningEnvConfig, path: Path) -> None:
        from stable_baselines3.common.vec_env import VecNormalize

        from ..envs.sb3 import PlaningHullSB3VecEnv

        vn = VecNormalize(PlaningHullSB3VecEnv(num_envs=1, config=config), training=False, norm_obs=True,
                          norm_reward=False, clip_obs=self.clip_obs, epsilon=self.epsilon)
        vn.obs_rms.mean, vn.obs_rms.var, vn.obs_rms.count = self.mean.copy(), self.var.copy(), self.count
        vn.save(str(path))


def targets(data: dict, settings: FitSettings) -> np.ndarray:
    """The regression target of π: the planner's residual (denoised with a temperature), clipped to [−1, 1]."""
    label = data["denoised"] if settings.temperature is not None else data["residual"]
    return np.clip(label, -1.0, 1.0)


def label_reliability(seed_labels: np.ndarray) -> dict:
    """How repeatable the labels are, from K ≥ 2 planner seeds' labels of the same states ((n, K, 2)): r, the
    mean correlation between two seeds' labels per action (throttle, tab), is the share of one label's
    variance that is a function of the state (a ceiling on any student's held-out R² against such labels);
    the K-average's reliability is Kr/(1 + (K − 1)r). NaN where a label does not vary."""
    labels = np.asarray(seed_labels, dtype=np.float64)
    k = labels.shape[1]
    if k < 2:
        raise ValueError(f"label reliability needs labels of at least 2 planner seeds, not {k}")
    r = np.full(2, np.nan)
    for a in range(2):
        pairs = [np.corrcoef(labels[:, i, a], labels[:, j, a])[0, 1] for i in range(k) for j in range(i + 1, k)
                 if labels[:, i, a].std() > 0 and labels[:, j, a].std() > 0]
        if pairs:
            r[a] = float(np.mean(pairs))
    return {"seeds": int(k), "single_label": r.tolist(), "average": (k * r / (1.0 + (k - 1) * r)).tolist()}


def held_out_episodes(seeds, share: float) -> np.ndarray:
    """Which episodes (by seed) every fit holds out: those whose seed's uniform draw u(seed) is below ``share``,
    so an episode is held out in every fit or in none. A later round's warm refit then starts from weights
    that never saw its held-out states (with a split drawn afresh per fit, the old student had trained on
    some of them, its "held-out" error was optimistic and no epoch could beat it: the warm refit kept it).
    Too few episodes for any draw below ``share``: the one with the least draw."""
    seeds = np.asarray(seeds, dtype=np.int64)
    u = np.array([np.random.default_rng([int(s), 0x5EED]).random() for s in seeds])
    held = u < share
    if not held.any() and len(seeds):
        held[np.argmin(u)] = True
    return held


def fit_loss(pred, target, tab_quantile: float | None, weight=None):
    """The fit's loss per action (throttle, tab), each a mean over the rows (weighted by ``weight``, (n,) of
    mean about 1, if given): the squared error, or, with a ``tab_quantile`` τ, twice the pinball loss
    max(τe, (τ − 1)e) of the tab's error e = label − π (τ = 0.5: the absolute error). π then fits the
    τ-quantile of the planner's tab label in each state instead of its mean: τ < 0.5 deflects the tab less
    where the labels disagree (a near-bang-bang tab the student cannot time, whose mean is a bias that buries
    the bow in a steep sea)."""
    import torch

    per_row = (pred - target) ** 2
    if tab_quantile is not None:
        error = target[:, 1] - pred[:, 1]
        per_row = torch.stack([per_row[:, 0], 2.0 * torch.maximum(tab_quantile * error, (tab_quantile - 1.0) * error)],
                              dim=1)
    if weight is None:
        return per_row.mean(dim=0)
    return (weight[:, None] * per_row).sum(dim=0) / weight.sum()


def sample_weights(data: dict, advantage_weight: float | None) -> np.ndarray | None:
    """Cost-sensitive weights of the fit's rows, (1 − λ) + λ·A/mean(A) with λ = ``advantage_weight`` and A the
    planner's advantage over ``damping`` in each state (:data:`ADVANTAGE`): λ = 1 weights each state by what
    following the planner there is worth (AggreVaTe's cost-sensitive imitation, Ross & Bagnell 2014), λ → 0 is
    the plain fit. None (no weights) without λ."""
    if advantage_weight is None:
        return None
    if ADVANTAGE not in data:
        raise ValueError("advantage_weight needs the planner's advantage in every state (the dataset field "
                         f"{ADVANTAGE!r}, which distil records with each new label); this dataset has none")
    advantage = np.maximum(np.asarray(data[ADVANTAGE], dtype=np.float64), 0.0)
    if not advantage.mean() > 0.0:
        raise ValueError("advantage_weight: every state's advantage is 0, so it gives no weights")
    return (1.0 - advantage_weight) + advantage_weight * advantage / advantage.mean()


def fit(model, data: dict, settings: FitSettings, seed: int = 0) -> dict:
    """Fit π's mean-action network on the whole dataset (Adam, minibatches; the loss :func:`fit_loss`, MSE
    unless ``settings.tab_quantile``), from its current weights, keeping the epoch with the least loss on a
    held-out share (whole episodes held out, the same in every fit: :func:`held_out_episodes`; so the error
    is of states from seas no fit saw). ``seed`` orders the minibatches. Returns the fit's figures (the
    held-out MSE and R² whatever the loss)."""
    import torch

    obs, y = data["obs"], targets(data, settings)
    if len(obs) < 10:
        raise ValueError(f"{len(obs)} labels are too few to fit a student")
    normaliser = Normaliser.of(obs)
    x = normaliser(obs)
    seeds = np.unique(data["episode_seed"])
    val = np.isin(data["episode_seed"], seeds[held_out_episodes(seeds, settings.validation_share)])
    if val.all() or not val.any():  # a single episode: hold out its last share of steps instead
        val = np.zeros(len(obs), dtype=bool)
        val[-max(1, int(settings.validation_share * len(obs))):] = True
    xt, yt = torch.as_tensor(x[~val], dtype=torch.float32), torch.as_tensor(y[~val], dtype=torch.float32)
    xv, yv = torch.as_tensor(x[val], dtype=torch.float32), torch.as_tensor(y[val], dtype=torch.float32)
    policy = model.policy
    params = [*policy.mlp_extractor.policy_net.parameters(), *policy.action_net.parameters()]
    optimiser = torch.optim.Adam(params, lr=settings.learning_rate)
    generator = torch.Generator().manual_seed(seed)
    quantile = settings.tab_quantile
    weight = sample_weights(data, settings.advantage_weight)
    wt = wv = None
    if weight is not None:
        wt, wv = torch.as_tensor(weight[~val], dtype=torch.float32), torch.as_tensor(weight[val], dtype=torch.float32)
    plain = quantile is None and weight is None  # the loss is the MSE

    def val_error(loss_quantile=quantile, loss_weight=wv):  # the held-out loss per action
        with torch.no_grad():
            return fit_loss(torch.clamp(_mean_action(policy, xv), -1.0, 1.0), yv, loss_quantile, loss_weight).numpy()

    def val_mse():  # the unweighted MSE whatever the loss (the plain fit's loss itself)
        return best_err if plain else val_error(None, None)

    best_err, best_state, best_epoch = val_error(), _actor_state(policy), 0
    start_err, start_mse = best_err.copy(), val_mse().copy()
    try:
        for epoch in range(1, settings.epochs + 1):
            order = torch.randperm(len(xt), generator=generator)
            for i in range(0, len(xt), settings.batch_size):
                idx = order[i:i + settings.batch_size]
                if plain:
                    loss = ((_mean_action(policy, xt[idx]) - yt[idx]) ** 2).mean()
                else:
                    loss = fit_loss(_mean_action(policy, xt[idx]), yt[idx], quantile,
                                    None if wt is None else wt[idx]).mean()
                optimiser.zero_grad()
                loss.backward()
                optimiser.step()
            err = val_error()
            if err.mean() < best_err.mean():
                best_err, best_state, best_epoch = err, _actor_state(policy), epoch
    except KeyboardInterrupt as stop:  # keep the best weights so far, with the statistics they were fitted on
        _load_actor_state(policy, best_state)
        stop.normaliser = normaliser
        raise
    _load_actor_state(policy, best_state)
    var = y[val].var(axis=0)
    mse = val_mse()
    out = {"labels": int(len(obs)), "held_out": int(val.sum()), "best_epoch": best_epoch,
           "held_out_mse": mse.tolist(), "held_out_mse_before": start_mse.tolist(),
           "held_out_r2": (1.0 - mse / np.maximum(var, 1e-12)).tolist(), "normaliser": normaliser}
    if not plain:
        out.update(held_out_loss=best_err.tolist(), held_out_loss_before=start_err.tolist())
    if quantile is not None:
        out["tab_quantile"] = quantile
    if weight is not None:
        out["advantage_weight"] = settings.advantage_weight
    return out


def _actor_state(policy) -> dict:
    return {k: v.detach().clone() for k, v in policy.state_dict().items()}


def _load_actor_state(policy, state: dict) -> None:
    policy.load_state_dict(state)
