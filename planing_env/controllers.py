"""Classical seakeeping controllers: the bar the learned agents must clear.

Every controller is a :class:`Policy` — the one protocol of everything that drives the env: it maps the
env's observation to its normalised action (throttle and trim in [-1, 1]) and keeps its own small state
(integrators, filters); call ``reset(obs)`` at each episode start. The evaluation protocol
(:mod:`planing_env.agents.evaluate`) runs any Policy: these controllers, an SB3 model wrapped as one, or a
plain ``obs -> action`` function.
They read the observation by name (:data:`planing_env.envs.observation.OBS_NAMES_BASE` order), so any env
configuration works, and :func:`simulation_command` runs one on the simulation API.

- :class:`FixedController`: constant throttle and tab;
- :class:`SpeedPI`: a speed-holding PI on the throttle (tab fixed);
- :class:`DampingController`: the speed PI plus pitch/heave damping on the tabs (PD about the
  calm-water equilibrium: tabs push the bow down while it rises, and a small steady tab);
- :class:`SeamanshipController`: the speed PI whose target eases off while the bow slams, as a skipper
  throttles back in a head sea, and recovers slowly.

Default gains (:data:`TUNED_GAINS`) come from a small documented search
(:func:`planing_env.agents.tuning.tune_controllers`, on tuning seeds that the evaluation never uses); see the
README's results table.
"""

from __future__ import annotations

import math
from dataclasses import dataclass, field, replace
from typing import Protocol, runtime_checkable

import numpy as np

from .actuators import N_ACTUATORS
from .envs.actions import command_of_action, make_action_map
from .envs.config import PlaningEnvConfig
from .envs.observation import (
    N_OBS_BASE,
    OBS_ACT,
    OBS_CG_HEIGHT,
    OBS_HEAVE_RATE,
    OBS_PEAK_BOW,
    OBS_PITCH,
    OBS_PITCH_RATE,
    OBS_SPEED,
    OBS_THROTTLE,
)
from .simulation import CommandSchedule
from .units import KNOT


@runtime_checkable
class Policy(Protocol):
    """What drives the env: ``action = policy(obs)``, ``policy.reset(obs)`` at each episode start.

    ``obs`` is the env's observation, the action its normalised action in [-1, 1]; ``name`` labels the
    policy in reports. The classical controllers below are Policies; so are the evaluation protocol's
    wrappers of SB3 models and of plain functions (:func:`planing_env.agents.evaluate.resolve_policy`).
    """

    name: str

    def reset(self, obs) -> None: ...

    def __call__(self, obs) -> np.ndarray: ...


# Result of `python -m planing_env.agents.tuning` (2026-12-21 on the PlaningHull-v2 model; the search space
# is in planing_env/agents/tuning.py): mean returns over the tuning runs 1606.1 (fixed), 1313.1 (pi),
# 1657.8 (damping), 1371.0 (seamanship).
TUNED_GAINS: dict[str, dict] = {
    "fixed": {"throttle": 0.85, "tab_rad": math.radians(6.0)},
    "pi": {"target_speed_mps": 22 * KNOT, "kp_per_mps": 0.32, "ki_per_m": 0.04},
    "damping": {"target_speed_mps": 30 * KNOT, "tab_base_rad": math.radians(2.0), "k_pitch_rate": 1.0,
                "k_pitch": 1.0},
    "seamanship": {"target_speed_mps": 26 * KNOT, "threshold_g": 3.0, "ease_kn_per_g": 2.0, "min_speed_kn": 18.0},
}
"""The default gains of :func:`make_controller`, by controller name."""


def _throttle_action(throttle: float) -> float:
    return float(np.clip(2.0 * throttle - 1.0, -1.0, 1.0))


def _eased_target(target_mps: float, nominal_mps: float, peak_bow_g: float, threshold_g: float,
                  ease_kn_per_g: float, recover_kn_per_s: float, min_speed_kn: float, dt: float) -> float:
    """A speed target eased on bow slams (a skipper's rule): down by ``ease_kn_per_g`` knots for every g a
    bow peak exceeds ``threshold_g``, back up at ``recover_kn_per_s``, within [``min_speed_kn``, nominal]."""
    excess = peak_bow_g - threshold_g
    if excess > 0.0:
        target_mps -= ease_kn_per_g * KNOT * excess
    else:
        target_mps += recover_kn_per_s * KNOT * dt
    return float(np.clip(target_mps, min_speed_kn * KNOT, nominal_mps))


def _tab_action(tab_rad: float, tab_max_rad: float) -> float:
    if tab_max_rad <= 0.0:
        return -1.0
    return float(np.clip(2.0 * tab_rad / tab_max_rad - 1.0, -1.0, 1.0))


@dataclass
class Controller:
    """Base class of the classical controllers, each a :class:`Policy`: ``action = controller(obs)``,
    ``reset(obs)`` at each episode start; ``config`` is the env configuration it controls."""

    config: PlaningEnvConfig = field(default_factory=PlaningEnvConfig)

    @property
    def dt(self) -> float:
        return self.config.dt

    @property
    def tab_max_rad(self) -> float:
        act = self.config.actuators
        return act.tab_max_rad if act.has_tabs else 0.0

    def reset(self, obs=None) -> None:
        pass

    def __call__(self, obs) -> np.ndarray:
        raise NotImplementedError

    def predict(self, obs, state=None, episode_start=None, deterministic=True):
        """SB3-style ``predict`` so evaluation code can treat controllers and models alike."""
        obs = np.asarray(obs)
        if obs.ndim == 2:
            return np.stack([self(o) for o in obs]).astype(np.float32), None
        return self(obs).astype(np.float32), None

    @property
    def name(self) -> str:
        """The name :func:`make_controller` builds it by (``"damping"``), else (a class outside
        :data:`CONTROLLERS`, e.g. a user's subclass) the class name; reports label the controller by it."""
        cls = type(self)
        return next((name for name, registered in CONTROLLERS.items() if registered is cls), cls.__name__)


@dataclass
class FixedController(Controller):
    """Constant throttle (0…1) and tab deflection (rad)."""

    throttle: float = 0.75
    tab_rad: float = 0.0

    def __call__(self, obs) -> np.ndarray:
        return np.array([_throttle_action(self.throttle), _tab_action(self.tab_rad, self.tab_max_rad)])


@dataclass
class SpeedPI(Controller):
    """PI on the throttle holding ``target_speed_mps`` (default: the env's target), tab fixed.

    throttle = throttle₀ + k_p e + k_i ∫e dt, e = target − U; the integrator is frozen while the
    throttle saturates (anti-windup). throttle₀ is the throttle reading at reset (the equilibrium).
    """

    target_speed_mps: float | None = None
    kp_per_mps: float = 0.08
    ki_per_m: float = 0.02
    tab_rad: float = 0.0
    _integral: float = 0.0
    _base: float = 0.7

    def reset(self, obs=None) -> None:
        self._integral = 0.0
        if obs is not None:
            self._base = float(obs[OBS_THROTTLE])

    @property
    def nominal_target_mps(self) -> float:
        return self.config.target_speed_mps if self.target_speed_mps is None else self.target_speed_mps

    def target(self, obs) -> float:
        return self.nominal_target_mps

    def throttle(self, obs) -> float:
        error = self.target(obs) - float(obs[OBS_SPEED])
        raw = self._base + self.kp_per_mps * error + self.ki_per_m * self._integral
        if 0.0 < raw < 1.0 or (raw >= 1.0 and error < 0.0) or (raw <= 0.0 and error > 0.0):
            self._integral += error * self.dt
        return float(np.clip(raw, 0.0, 1.0))

    def __call__(self, obs) -> np.ndarray:
        return np.array([_throttle_action(self.throttle(obs)), _tab_action(self.tab_rad, self.tab_max_rad)])


@dataclass
class DampingController(SpeedPI):
    """Speed PI on the throttle, and tabs damping pitch and heave about the calm-water trim.

    tab = tab₀ + k_q max(θ̇, 0) + k_w max(ẇ_up, 0) + k_θ max(θ − θ₀, 0): tabs can only push the bow
    down, so they act while the bow rises (θ̇ > 0), the boat is lifted (heave rate up) or trims above its
    calm-water trim θ₀ (read at reset).

    ``ease_threshold_g`` (default None: off) eases the speed target on bow slams as ``seamanship`` does
    (``ease_kn_per_g`` knots per g of a bow peak above it, back at ``ease_recover_kn_per_s``, never below
    ``ease_min_speed_kn``): a residual student on this base then slows in the seas that slam it.
    """

    tab_base_rad: float = math.radians(1.0)
    k_pitch_rate: float = 0.5  # rad of tab per rad/s of pitch rate
    k_heave_rate: float = 0.0  # rad of tab per m/s of upward heave rate
    k_pitch: float = 1.0  # rad of tab per rad of trim above θ₀
    ease_threshold_g: float | None = None
    ease_kn_per_g: float = 2.0
    ease_recover_kn_per_s: float = 0.2
    ease_min_speed_kn: float = 18.0
    _trim0: float = 0.08
    _eased_mps: float = 0.0

    def __post_init__(self):
        if self.ease_threshold_g is not None:
            from .envs.config import _number

            _number("ease_threshold_g", self.ease_threshold_g, 0.0, 100.0)
            _number("ease_kn_per_g", self.ease_kn_per_g, 0.0, 100.0)
            _number("ease_recover_kn_per_s", self.ease_recover_kn_per_s, 0.0, 100.0)
            _number("ease_min_speed_kn", self.ease_min_speed_kn, 0.0, self.nominal_target_mps / KNOT)

    def reset(self, obs=None) -> None:
        super().reset(obs)
        if obs is not None:
            self._trim0 = float(obs[OBS_PITCH])
        self._eased_mps = self.nominal_target_mps

    def target(self, obs) -> float:
        if self.ease_threshold_g is None:
            return self.nominal_target_mps
        self._eased_mps = _eased_target(self._eased_mps, self.nominal_target_mps, float(obs[OBS_PEAK_BOW]),
                                        self.ease_threshold_g, self.ease_kn_per_g, self.ease_recover_kn_per_s,
                                        self.ease_min_speed_kn, self.dt)
        return self._eased_mps

    def tab(self, obs) -> float:
        q = float(obs[OBS_PITCH_RATE])
        w_up = float(obs[OBS_HEAVE_RATE])
        dth = float(obs[OBS_PITCH]) - self._trim0
        tab = self.tab_base_rad + self.k_pitch_rate * max(q, 0.0) + self.k_heave_rate * max(w_up, 0.0)
        tab += self.k_pitch * max(dth, 0.0)
        return float(np.clip(tab, 0.0, self.tab_max_rad))

    def __call__(self, obs) -> np.ndarray:
        return np.array([_throttle_action(self.throttle(obs)), _tab_action(self.tab(obs), self.tab_max_rad)])


@dataclass
class SeamanshipController(SpeedPI):
    """Ease the throttle when the bow slams: the speed PI's target drops by ``ease_kn_per_g`` knots for
    every g a bow peak exceeds ``threshold_g`` (never below ``min_speed_kn``), and recovers at
    ``recover_kn_per_s``."""

    threshold_g: float = 3.0
    ease_kn_per_g: float = 2.0
    recover_kn_per_s: float = 0.2
    min_speed_kn: float = 18.0
    _target: float = 0.0

    def reset(self, obs=None) -> None:
        super().reset(obs)
        self._target = self.nominal_target_mps

    def target(self, obs) -> float:
        self._target = _eased_target(self._target, self.nominal_target_mps, float(obs[OBS_PEAK_BOW]),
                                     self.threshold_g, self.ease_kn_per_g, self.recover_kn_per_s,
                                     self.min_speed_kn, self.dt)
        return self._target


CONTROLLERS = {
    "fixed": FixedController,
    "pi": SpeedPI,
    "damping": DampingController,
    "seamanship": SeamanshipController,
}


def make_controller(name: str, config: PlaningEnvConfig | None = None, **gains) -> Controller:
    """A classical controller by name (``fixed``, ``pi``, ``damping``, ``seamanship``) with tuned defaults."""
    if name not in CONTROLLERS:
        raise ValueError(f"unknown controller {name!r}; valid: {sorted(CONTROLLERS)}")
    kwargs = dict(TUNED_GAINS.get(name, {}))
    kwargs.update(gains)
    return CONTROLLERS[name](config=config or PlaningEnvConfig(), **kwargs)


def simulation_command(controller: Controller, config: PlaningEnvConfig | None = None) -> CommandSchedule:
    """A :data:`~planing_env.simulation.CommandSchedule` for :func:`planing_env.simulation.simulate`
    driven by a controller.

    The controller sees the observation the env would build from the kernel state (accelerations
    are not part of the simulation API's callback, so they read 0). Returns one command per actuator of
    the table, through the env's own map (:func:`planing_env.envs.actions.commands_from_action`).
    """
    from .layout import S_ACT, S_PITCH, S_Q, S_U, S_W, S_Z

    config = config or controller.config
    action_map = make_action_map(replace(config.actuators, trim_device=config.trim_device), config.hull,
                                 config.trim_device)
    started = [False]

    def command(t, state):
        obs = np.zeros(N_OBS_BASE)
        obs[OBS_SPEED] = state[S_U]
        obs[OBS_CG_HEIGHT] = -state[S_Z]
        obs[OBS_PITCH] = state[S_PITCH]
        obs[OBS_HEAVE_RATE] = -state[S_W]
        obs[OBS_PITCH_RATE] = state[S_Q]
        obs[OBS_ACT : OBS_ACT + N_ACTUATORS] = state[S_ACT : S_ACT + N_ACTUATORS]
        if not started[0]:
            controller.reset(obs)
            started[0] = True
        return tuple(command_of_action(controller(obs), action_map))

    return command
