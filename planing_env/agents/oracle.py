"""``mpc-oracle``: a perfect-information reference controller, the measured ceiling of the benchmark.

Random-shooting model-predictive control on exact copies of the simulator. Every ``replan_s`` the
planner copies the real boat's whole state (kernel, sea, filters, episode bookkeeping:
:meth:`planing_env.envs.core.Fleet.copy_rows`) into ``n_candidates`` rows of its own fleet and rolls
each forward ``horizon_s`` under the ``damping`` law plus an open-loop residual on the throttle and
tab actions. The residuals are piecewise linear between knots every ``knot_s``; the candidates are
the zero residual (which reproduces ``damping`` exactly), the previous best plan shifted by the
elapsed steps, and that plan plus Gaussian knot noise (σ = ``throttle_sigma``, ``tab_sigma`` in
action units). The cost is the env's own reward summed over the horizon (its termination penalty
included); the best candidate's first ``replan_s`` is applied. It knows the future sea exactly, so no
sensor-based controller can be expected to reach it: it bounds what an agent could gain.

Documented limits: a horizon under about 2 s defers impacts past its end (measured on the first
release: horizons of 1.5 s blew over in Tp 6.5 s seas); the residual is open loop within a replan.
"""

from __future__ import annotations

from dataclasses import dataclass, field

import numpy as np

from ..controllers import make_controller
from ..envs import PlaningEnvConfig
from ..envs.config import _number
from ..envs.core import Fleet
from ..envs.observation import OBS_HEAVE_RATE, OBS_PITCH, OBS_PITCH_RATE, OBS_SPEED, OBS_THROTTLE


class DampingLaw:
    """:class:`planing_env.controllers.DampingController` for many rows at once, operation for operation,
    so that a row's actions equal the scalar controller's to the last bit (its PI integrator, base
    throttle and calm-water trim per row)."""

    def __init__(self, config: PlaningEnvConfig, n: int, **gains):
        # The gains as the scalar controller resolves them (its defaults, TUNED_GAINS, then ``gains``).
        try:
            law = make_controller("damping", config, **gains)
        except TypeError as exc:
            raise ValueError(f"unknown damping gain(s) in {sorted(gains)}: {exc}") from None
        if law.ease_threshold_g is not None:
            raise ValueError("ease_threshold_g: the planner's damping law holds its target speed (no easing)")
        self.target = law.nominal_target_mps
        self.kp, self.ki = law.kp_per_mps, law.ki_per_m
        self.tab_base, self.k_q = law.tab_base_rad, law.k_pitch_rate
        self.k_w, self.k_theta = law.k_heave_rate, law.k_pitch
        self.dt = config.dt
        act = config.actuators
        self.tab_max = act.tab_max_rad if act.has_tabs else 0.0
        self.integral = np.zeros(n)
        self.base = np.full(n, 0.7)
        self.trim0 = np.full(n, 0.08)

    def reset(self, rows, obs) -> None:
        obs = np.asarray(obs, dtype=np.float32).astype(np.float64).reshape(len(rows), -1)
        self.integral[rows] = 0.0
        self.base[rows] = obs[:, OBS_THROTTLE]
        self.trim0[rows] = obs[:, OBS_PITCH]

    def copy(self, source: DampingLaw, i: int) -> None:
        self.integral[:] = source.integral[i]
        self.base[:] = source.base[i]
        self.trim0[:] = source.trim0[i]

    def __call__(self, obs) -> np.ndarray:
        """Actions (n, 2) for observations (n, obs_dim) as the env hands them out (float32)."""
        obs = np.asarray(obs, dtype=np.float32).astype(np.float64)
        error = self.target - obs[:, OBS_SPEED]
        raw = self.base + self.kp * error + self.ki * self.integral
        integrate = ((raw > 0.0) & (raw < 1.0)) | ((raw >= 1.0) & (error < 0.0)) | ((raw <= 0.0) & (error > 0.0))
        self.integral = np.where(integrate, self.integral + error * self.dt, self.integral)
        throttle = np.clip(raw, 0.0, 1.0)
        tab = (self.tab_base + self.k_q * np.maximum(obs[:, OBS_PITCH_RATE], 0.0)
               + self.k_w * np.maximum(obs[:, OBS_HEAVE_RATE], 0.0))
        tab = tab + self.k_theta * np.maximum(obs[:, OBS_PITCH] - self.trim0, 0.0)
        tab = np.clip(tab, 0.0, self.tab_max)
        actions = np.empty((obs.shape[0], 2))
        actions[:, 0] = np.clip(2.0 * throttle - 1.0, -1.0, 1.0)
        actions[:, 1] = np.clip(2.0 * tab / self.tab_max - 1.0, -1.0, 1.0) if self.tab_max > 0.0 else -1.0
        return actions


@dataclass
class OracleController:
    """Random-shooting MPC with perfect information (see the module docstring). ``attach(env)`` before use;
    the evaluation protocol does it (``planing-env evaluate --controller mpc-oracle``)."""

    config: PlaningEnvConfig = field(default_factory=PlaningEnvConfig)
    n_candidates: int = 16
    horizon_s: float = 3.0
    replan_s: float = 0.25
    knot_s: float = 0.25
    throttle_sigma: float = 0.3
    tab_sigma: float = 0.5
    seed: int = 0
    damping_gains: dict = field(default_factory=dict)
    name: str = "mpc-oracle"
    track: str = "perfect information"

    def __post_init__(self):
        if not (isinstance(self.n_candidates, int) and 2 <= self.n_candidates <= 4096):
            raise ValueError(f"n_candidates = {self.n_candidates!r} is outside the valid range [2, 4096]")
        dt = self.config.dt
        for key in ("horizon_s", "replan_s", "knot_s"):
            _number(key, getattr(self, key), dt - 1e-12, 600.0)
        for key in ("throttle_sigma", "tab_sigma"):
            _number(key, getattr(self, key), 0.0, 2.0)
        self.horizon_steps = max(int(round(self.horizon_s / dt)), 1)
        self.replan_steps = min(max(int(round(self.replan_s / dt)), 1), self.horizon_steps)
        self.knot_steps = max(int(round(self.knot_s / dt)), 1)
        self._env = None

    def attach(self, env) -> None:
        """Plan on copies of ``env`` (a ``PlaningHullEnv``, wrapped or not)."""
        env = env.unwrapped
        self._env = env
        self.config = env.config
        self._planner = Fleet(env.config.with_changes(parallel_kernel=False), self.n_candidates)
        self._law = DampingLaw(env.config, 1, **self.damping_gains)
        self._plan_law = DampingLaw(env.config, self.n_candidates, **self.damping_gains)

    def reset(self, obs) -> None:
        if self._env is None:
            raise RuntimeError("mpc-oracle plans on the env's state: call attach(env) first")
        self._law.reset([0], obs)
        self._plan = np.zeros((self.horizon_steps, 2))
        self._rng = np.random.default_rng(self.seed)  # the same candidates in every run of an episode
        self._step = 0
        self.replans = 0

    def _candidates(self) -> np.ndarray:
        """(n, H, 2) residuals: zero, the previous plan, and the previous plan plus knot noise."""
        n, h = self.n_candidates, self.horizon_steps
        out = np.zeros((n, h, 2))
        out[1] = self._plan
        knots = np.arange(0, h + self.knot_steps, self.knot_steps)
        t = np.arange(h)
        sigma = np.array([self.throttle_sigma, self.tab_sigma])
        noise = self._rng.standard_normal((n - 2, knots.size, 2)) * sigma
        for c in range(n - 2):
            for a in range(2):
                out[c + 2, :, a] = self._plan[:, a] + np.interp(t, knots, noise[c, :, a])
        return out

    def _replan(self) -> tuple[np.ndarray, np.ndarray]:
        """Plan from the env's current state: the candidates' residuals (n, H, 2) and their horizon returns."""
        planner, law = self._planner, self._plan_law
        planner.copy_rows(self._env.fleet, 0)
        law.copy(self._law, 0)
        residuals = self._candidates()
        total = np.zeros(self.n_candidates)
        alive = np.ones(self.n_candidates, dtype=bool)
        for h in range(self.horizon_steps):
            actions = np.clip(law(planner.obs) + residuals[:, h], -1.0, 1.0).astype(np.float32)
            planner.set_actions(actions.astype(np.float64))
            planner.step_rows(planner.all_rows)
            total += np.where(alive, planner.reward, 0.0)
            alive &= planner.ended == 0
            if not alive.any():
                break
        best = int(np.argmax(total))  # ties go to the lower index: the zero residual first
        self._plan = residuals[best].copy()
        self.replans += 1
        return residuals, total

    def __call__(self, obs) -> np.ndarray:
        if self._step % self.replan_steps == 0:
            self._replan()
        action = np.clip(self._law(np.asarray(obs).reshape(1, -1))[0] + self._plan[0], -1.0, 1.0)
        self._plan = np.vstack([self._plan[1:], np.zeros((1, 2))])
        self._step += 1
        return action.astype(np.float32)

    def label(self, obs, temperature: float | None = None, fresh: bool = True) -> Label:
        """The planner's action from the env's current state, for labelling states someone else visits
        (DAgger), with the damping part and the residual apart.

        ``fresh`` (the default): a fresh plan from this exact state (not the open-loop remainder of an
        earlier plan), warm-started from the previous plan shifted by the steps since. ``fresh=False``: the
        planner's own schedule, as :meth:`__call__` acts: a plan every ``replan_s`` from the state then, and
        in between the committed plan's next residual on the damping law's action of this state (a label
        that is the planner's had it been in control since its last plan; ``replan_s``/dt times cheaper, and
        the label of a rollout the planner drives is its evaluated action, step for step).

        Call it once per env step of the episode (after :meth:`reset`, with the observation the env
        returned): it advances the damping law's state (its speed integrator) as :meth:`__call__` does,
        whoever acts. ``temperature`` (in units of the horizon return, > 0) also gives the denoised
        label: the candidates' residuals averaged with weights exp(−(c − c_min)/T) on their costs c (the
        negative horizon return), instead of the best one alone (random shooting's argmax is noisy:
        AGENTS.md measured a residual autocorrelation of 0.3 at 0.25 s); committed plans commit that
        average plan too. ``returns`` are those of the last plan's candidates.
        """
        if temperature is not None:
            _number("temperature", temperature, 1e-9, 1e9)
        if fresh or self._step % self.replan_steps == 0:
            self._residuals, self._returns = self._replan()
            self._denoised_plan = self._weights = None
            if temperature is not None:
                cost = -self._returns
                weights = np.exp(-(cost - cost.min()) / float(temperature))
                self._weights = weights / weights.sum()
                # A fresh label needs the first step only (computed so, as it always was); a committed plan all.
                self._denoised_plan = (self._weights @ self._residuals[:, 0, :])[None] if fresh else np.einsum(
                    "c,chk->hk", self._weights, self._residuals)
        damping = self._law(np.asarray(obs).reshape(1, -1))[0]
        residual = self._plan[0].copy()
        denoised = None if self._denoised_plan is None else self._denoised_plan[0].copy()
        self._plan = np.vstack([self._plan[1:], np.zeros((1, 2))])
        if self._denoised_plan is not None and not fresh:
            self._denoised_plan = np.vstack([self._denoised_plan[1:], np.zeros((1, 2))])
        self._step += 1
        return Label(action=np.clip(damping + residual, -1.0, 1.0), damping=damping, residual=residual,
                     denoised_residual=denoised,
                     denoised_action=None if denoised is None else np.clip(damping + denoised, -1.0, 1.0),
                     weights=self._weights, returns=self._returns)


@dataclass(frozen=True)
class Label:
    """What :meth:`OracleController.label` says of one state (actions in the env's units, [−1, 1]).

    ``action`` = clip(``damping`` + ``residual``, −1, 1): the planner's action from this state;
    ``denoised_action`` = clip(``damping`` + ``denoised_residual``): the cost-weighted average of the
    candidates' first residuals (None without a temperature), ``weights`` those weights; ``returns``
    every candidate's return over the horizon.
    """

    action: np.ndarray
    damping: np.ndarray
    residual: np.ndarray
    denoised_residual: np.ndarray | None
    denoised_action: np.ndarray | None
    weights: np.ndarray | None
    returns: np.ndarray

    @property
    def advantage(self) -> float:
        """The best candidate's horizon return minus the zero residual's (candidate 0: ``damping`` alone), ≥ 0:
        what following the planner from this state is worth over ``damping``, in the reward's units."""
        return float(self.returns.max() - self.returns[0])


class LabelEnsemble:
    """Several planners labelling the same states, each with its own candidate seed (0 … ``n_seeds`` − 1) and
    its own warm start: :meth:`label` returns their :class:`Label` s, the first planner's first. Random
    shooting's label is partly the draw of its candidates: between two seeds the tab residuals correlated
    0.58 in Hs 1.5 m, Tp 5 s (so 42% of a label's variance was the draw); the average of K seeds' labels has
    reliability Kr/(1 + (K − 1)r) (Spearman–Brown). The first planner's action is the one to act on, so a
    rollout's states are those of one planner whatever K (K = 1: the single planner, bit for bit). ``fresh``: as
:meth:`OracleController.label` takes it."""

    def __init__(self, config: PlaningEnvConfig, n_seeds: int = 1, fresh: bool = True, **planner):
        if not (isinstance(n_seeds, (int, np.integer)) and 1 <= n_seeds <= 64):
            raise ValueError(f"label_seeds = {n_seeds!r} is outside the valid range [1, 64]")
        self.planners = [OracleController(config, seed=s, **planner) for s in range(int(n_seeds))]
        self.fresh = bool(fresh)  # a fresh plan per label, or the planners' own replanning (OracleController.label)

    @property
    def horizon_steps(self) -> int:
        return self.planners[0].horizon_steps

    def attach(self, env) -> None:
        for planner in self.planners:
            planner.attach(env)

    def reset(self, obs) -> None:
        for planner in self.planners:
            planner.reset(obs)

    def label(self, obs, temperature: float | None = None) -> list[Label]:
        return [planner.label(obs, temperature, self.fresh) for planner in self.planners]
