"""Configuration of the planing-boat environments: one frozen dataclass behind every registered id.

Everything a user may change — hull, actuators, coefficients, seaway and its randomisation, control
rate, episode length, reward weights, observation options, termination limits — lives in
:class:`PlaningEnvConfig`. ``reset(options=...)`` overrides it for one episode (see
:func:`episode_overrides`); randomisation always draws from these stored nominal values, so it never
compounds across episodes.
"""

from __future__ import annotations

import math
from dataclasses import dataclass, field, fields, make_dataclass, replace

from .. import validity
from ..actuators import Actuators, check_trim_device, patrol_10m_actuators
from ..added_resistance import check_model, model_table
from ..hull import Hull, patrol_10m
from ..hydrodynamics import RELEASE_0_1, Coefficients
from ..layout import integrator_code
from ..models import model_version
from ..spectra import SPECTRUM_NAMES
from ..units import KNOT

SEA_KINDS = ("irregular", "regular", "calm")
SPECTRA = SPECTRUM_NAMES  # the names of planing_env.spectra.SPECTRA


def _range(name: str, value, low: float, high: float, *, positive: bool = False) -> tuple[float, float]:
    try:
        lo, hi = (float(v) for v in value)
    except (TypeError, ValueError) as exc:
        raise ValueError(f"{name} must be a (low, high) pair, got {value!r}") from exc
    if not (math.isfinite(lo) and math.isfinite(hi) and low <= lo <= hi <= high) or (positive and lo <= 0):
        raise ValueError(f"{name} = {value!r} must satisfy {low:g} <= low <= high <= {high:g}")
    return lo, hi


def _number(name: str, value, low: float, high: float) -> float:
    return validity.check_range(name, value, low, high)

def _sequence(name: str, value, what: str, high: float, unit: str) -> tuple[float, ...]:
    """Up to 32 finite values in [0, high] as a tuple of floats, or a ValueError naming the field."""
    try:
        values = tuple(float(v) for v in value)
    except (TypeError, ValueError) as exc:
        raise ValueError(f"{name} must be a sequence of {what} in {unit}, got {value!r}") from exc
    if len(values) > 32 or not all(math.isfinite(v) and 0.0 <= v <= high for v in values):
        raise ValueError(f"{name} = {value!r}: up to 32 {what} in [0, {high:g}] {unit}")
    return values



@dataclass(frozen=True)
class RewardTerm:
    """One named term of the reward: r_k = sign · weight · clip(raw, 0, clip), summed over the table.

    ``raw`` is computed in :func:`planing_env.envs.core._raw_terms` (one line per term); everything else (the
    weights' dataclass, the clips, the worst step reward, the ``info`` keys ``reward_<name>``, the docs) is
    derived from :data:`REWARD_TERM_TABLE`.
    """

    name: str
    weight: float  # default weight of the latest env version (≥ 0)
    weight_v0: float  # default weight of the -v0 ids (the first release's reward)
    clip: float  # upper bound of the raw value (the lower is 0)
    sign: float  # +1 a reward, −1 a penalty
    description: str


PRESSURE_REFERENCE_PA = 100e3
# The reference VDV of the vdv4 term (m/s^1.75): about the crew VDV of the tuned `damping` controller over a
# 120 s episode of the standard grid, so that near it a unit of the term's episode sum is a unit of VDV.
VDV_REFERENCE_M_S175 = 20.0
REWARD_TERM_TABLE = (
    # name, weight (-v1), weight in -v0, clip, sign, what the raw value is. Terms are summed in this order
    # (the -v0 reward's bits depend on it): new terms go last.
    RewardTerm("progress", 0.0, 1.0, 1.5, +1.0, "speed over the target speed, U/U_target, clipped to [0, 1.5]"),
    RewardTerm("comfort", 0.05, 0.1, 25.0, -1.0, "mean square of the Wk-weighted vertical acceleration at the crew "
               "station over the step / (1 m/s²)², clipped at 25: the body of the ride (Wk r.m.s.); the tail the "
               "clip cuts is vdv4's"),
    RewardTerm("slam", 4.0, 0.5, 10.0, -1.0, "Σ over the slams ending in the step (crew-station impact peaks above "
               "the threshold) of (peak − threshold) in g, clipped at 10 (a bound no measured step reached)"),
    RewardTerm("effort", 0.05, 0.05, 2.0, -1.0, "|Δaction|² / 4, the change of the normalised action, in [0, 2]"),
    RewardTerm("pressure", 0.0, 0.0, 10.0, -1.0, "the step's largest bottom slamming pressure / 100 kPa, clipped at "
               "10: a structural-load objective, weight 0 by default (info['bottom_pressure_kpa'] reports the "
               "pressure whatever the weight)"),
    RewardTerm("vdv", 0.0, 0.0, math.inf, -1.0, "the step's increase of the crew station's VDV (m/s^1.75), unclipped: "
               "the episode sum is the episode's VDV; not Markov (an impact's increment shrinks as the episode's dose "
               "grows), so for analysis rather than training"),
    RewardTerm("slam_bow", 2.0, 0.0, math.inf, -1.0, "Σ over the bow slams ending in the step of (peak − threshold) "
               "in g, unclipped: the episode sum is the bow's slam excess"),
    RewardTerm("vdv4", 20.0, 0.0, math.inf, -1.0, "the step's Σ a_w⁴ Δt at the crew station / (4 VDV_ref³), VDV_ref "
               f"= {VDV_REFERENCE_M_S175:g} m/s^1.75, unclipped and Markov (a function of the step alone): the episode "
               "sum VDV⁴ / (4 VDV_ref³) ranks episodes as their VDV does and changes as the VDV itself near VDV_ref"),
    RewardTerm("making_way", 1.0, 0.0, 1.0, +1.0, "speed over the target speed, U/U_target, clipped to [0, 1]: making "
               "way up to the target speed, no credit beyond it (the passage speed a skipper is asked for)"),
)
REWARD_TERMS = tuple(t.name for t in REWARD_TERM_TABLE)


def _check_weights(self):
    for f in fields(self):
        _number(f"reward weight {f.name}", getattr(self, f.name), 0.0, 1e3)


RewardWeights = make_dataclass(
    "RewardWeights",
    [(t.name, float, field(default=t.weight)) for t in REWARD_TERM_TABLE],
    frozen=True,
    namespace={"__post_init__": _check_weights, "__module__": __name__},
)
RewardWeights.__doc__ = "Weights of the named reward terms (all ≥ 0); the reward is their signed, clipped sum:\n\n" + (
    "\n".join(f"- ``{t.name}`` ({'+' if t.sign > 0 else '−'}, default {t.weight:g}, -v0 {t.weight_v0:g}): "
               f"{t.description}" for t in REWARD_TERM_TABLE))


def reward_weights_for_version(version: int) -> RewardWeights:
    """The default reward weights of the env ids ``-v{version}`` (v0: the first release's reward)."""
    if version == 0:
        return RewardWeights(**{t.name: t.weight_v0 for t in REWARD_TERM_TABLE})
    return RewardWeights()


@dataclass(frozen=True)
class PlaningEnvConfig:
    """The full description of a planing-boat environment (SI units; speeds in m/s).

    Attributes:
        hull, actuators, coefficients: the boat and its model. The env's default coefficient set is
            Zarnick's (exit rule, deck-capped buoyancy, surge Froude–Krylov force) with the low-speed
            buoyancy blend on, so that a slowing boat stays in the model; the propellers lose thrust as
            they leave the water. These defaults are the ``-v1`` model; :func:`config_for_version`
            gives ``-v0``'s.
        n_strips: strips along the hull. 30 by default: against 80 strips, the 10 m boat's irregular-sea
            A1/10 moves < 1% and its significant heave and pitch 2% (the validation runs 40).
        control_hz: policy (control) rate; the physics runs ``substeps`` integrator steps per control step.
        integrator: the physics substep's method, ``"rk4"`` (classical Runge–Kutta, the ``-v0``/``-v1``
            ids) or ``"rk3"`` (Kutta's third-order method, the ``-v2`` ids: three stages instead of four; at
            the env's 5 ms substep and 30 strips its irregular-sea statistics are within 0.35% of 80 strips
            at Courant 0.125, RK4's within 0.39%; ``planing-env bench``).
        substeps: physics substeps per control step; None picks the validated rule (Courant number
            ≤ 0.25 at ``max_speed_mps``; ≥ 200 Hz so the ISO weighting runs at the physics rate).
        episode_s: episode duration (truncation).
        sea: "irregular" (default), "regular" or "calm".
        spectrum, hs_range_m, tp_range_s, gamma, n_components: the irregular sea, Hs and Tp drawn
            uniformly per episode (a seeded sea, new each episode); γ = 3.3, the mean JONSWAP peak
            enhancement (None applies DNV's rule, which gives γ = 1 — a Pierson–Moskowitz sea — for most
            of these Hs/Tp pairs).
        wave_height_range_m, wavelength_range_m: the regular sea, drawn per episode.
        initial_speed_range_mps: initial speed drawn per episode (25–35 kn by default).
        target_speed_mps: the speed of the progress term (30 kn).
        trim_device: which device the second action drives, one of actuators.TRIM_DEVICES (overrides the
            actuators' own choice).
        reward: :class:`RewardWeights`.
        slam_threshold_g: an impact peak above this (g above the static 1 g) at the crew station is a
            slam (reward, ``info["cost"]``).
        impact_lowpass_hz: low-pass of the accelerations for impact detection (causal 2nd-order
            Butterworth, streaming).
        imu_noise_g, rate_noise_rad_s: standard deviation of white noise on the observed accelerations
            and rates (0: exact).
        wave_preview_m: distances ahead of the stem (m) where the observation gives the wave elevation,
            as a bow wave radar would; () for none.
        privileged_lookahead_s: look-ahead times τ (s) where the observation gives the sea along the
            boat's path, read from the simulator (a privileged observation, no sensor gives it): the wave
            elevation and upward orbital velocity at the point the CG reaches at its current speed,
            X + U τ, at time t + τ (the exact component sum, scaled by the sea's ramp at t + τ as the
            kernel does); () for none (default).
        observe_sea_state: append the episode's sea-state descriptors (Hs, Tp or H, λ) to the
            observation.
        history_s, history_hz: an observation history (an agent can predict from it): the pitch, the heave
            rate and the bow's peak acceleration of the last ``history_s`` seconds at ``history_hz``
            (a divisor of the control rate), most recent first, appended last; 0 s for none.
        max_pitch_rad: |pitch| beyond this is a blow-over (terminated).
        nose_dive_depth_m: the bow buried past the deck by more than this (m of water over the deck
            forward of the CG, normal to the keel) is a nose-dive (terminated); green water over the bow
            that the boat shakes off is not.
        min_speed_mps: a boat slower than this has come off the plane and out of the model's range
            (terminated, "stopped"); 0 disables.
        max_speed_mps: top of the speed range used for bounds and the substep rule.
        perturbation_scale: scale of the small seeded perturbation of the initial equilibrium (1: σ of
            0.3° pitch, 1 cm heave, 0.05 m/s and 0.5°/s rates); 0 for none.
        wave_ramp_s: the sea rises smoothly from calm over the first seconds of an episode, so the boat,
            released from its calm-water equilibrium, is not thrown into a full sea at once; 0 for none.
        parallel_kernel: spread the fleet's hulls over numba threads (True) or not (False). None (default)
            measures: with at least 16 hulls on a machine of at least 2 cores the fleet times both and keeps
            the faster, trying the other now and then (``planing_env.kernel.ThreadChoice``), since on a
            2-core machine the threaded kernel ran 2× faster idle and 10× slower under load (a training
            run's learner, other jobs). Trajectories are the same bit for bit in every mode.
        termination_penalty: reward of a terminating step; None gives the bound that makes terminating
            at least as bad as the worst achievable return from that step on:
            (steps left + 1) × worst per-step reward.
        added_resistance: an empirical mean added resistance in waves, opt-in (docs/physics.md §5): None
            (default: the strip theory alone, whose own added resistance is near zero or negative, so a
            boat at fixed throttle does not slow down in waves), ``"savitsky-brown"`` (Savitsky & Brown's
            1976 regression, H1/3/b up to 0.7: for the 10 m boat Hs ≤ 1.4 m, so ``hs_range_m`` must stay
            below that) or ``"savitsky-brown-extrapolated"`` (its formulas up to H1/3/b 1.0, the default
            Hs range's 2 m). At every reset the hull gets the table R_AW(U) for the episode's Hs
            (:func:`planing_env.added_resistance.savitsky_brown_table`), applied as −R_AW along −X
            through the CG, scaled by the sea's ramp (``wave_ramp_s``) as the waves are, so it grows with
            the sea (in planing-env 0.2.0 it applied in full from t = 0). Irregular seas only: with
            ``sea="regular"`` it raises ValueError; in calm water it is zero. The ``-v2`` irregular ids use
            ``"savitsky-brown-extrapolated"`` (the regression where H1/3 ≤ 0.7 b, its formulas
            extrapolated above: the env's Hs range reaches 2 m = 1.0 b).
    """

    hull: Hull = field(default_factory=patrol_10m)
    actuators: Actuators = field(default_factory=patrol_10m_actuators)
    coefficients: Coefficients = field(default_factory=lambda: Coefficients(low_speed_buoyancy_blend=True))
    n_strips: int = 30
    control_hz: float = 20.0
    substeps: int | None = None
    integrator: str = "rk4"
    episode_s: float = 120.0
    sea: str = "irregular"
    spectrum: str = "jonswap"
    hs_range_m: tuple[float, float] = validity.ENV_HS_RANGE_M
    tp_range_s: tuple[float, float] = validity.ENV_TP_RANGE_S
    gamma: float | None = 3.3
    n_components: int = 100
    wave_height_range_m: tuple[float, float] = (0.3, 1.0)
    wavelength_range_m: tuple[float, float] = (15.0, 60.0)
    initial_speed_range_mps: tuple[float, float] = (25.0 * KNOT, 35.0 * KNOT)
    target_speed_mps: float = 30.0 * KNOT
    trim_device: str = "tab"
    reward: RewardWeights = field(default_factory=RewardWeights)
    slam_threshold_g: float = 1.0
    impact_lowpass_hz: float = 10.0
    imu_noise_g: float = 0.0
    rate_noise_rad_s: float = 0.0
    wave_preview_m: tuple[float, ...] = ()
    privileged_lookahead_s: tuple[float, ...] = ()
    observe_sea_state: bool = False
    history_s: float = 0.0
    history_hz: float = 10.0
    max_pitch_rad: float = math.radians(30.0)
    nose_dive_depth_m: float = 0.5
    min_speed_mps: float = 3.0
    max_speed_mps: float = 25.0
    perturbation_scale: float = 1.0
    wave_ramp_s: float = 5.0
    termination_penalty: float | None = None
    parallel_kernel: bool | None = None
    added_resistance: str | None = None

    def __post_init__(self):
        if not isinstance(self.hull, Hull):
            raise ValueError(f"hull must be a planing_env.hull.Hull, got {type(self.hull).__name__}")
        if not isinstance(self.actuators, Actuators):
            raise ValueError(f"actuators must be a planing_env.actuators.Actuators, got {self.actuators!r}")
        if not isinstance(self.coefficients, Coefficients):
            raise ValueError(f"coefficients must be a Coefficients, got {self.coefficients!r}")
        if not isinstance(self.reward, RewardWeights):
            raise ValueError(f"reward must be a RewardWeights, got {self.reward!r}")
        validity.check_strips(self.n_strips)
        _number("control_hz", self.control_hz, 1.0, 200.0)
        integrator_code(self.integrator)
        if self.substeps is not None and not (isinstance(self.substeps, int) and 1 <= self.substeps <= 1000):
            raise ValueError(f"substeps = {self.substeps!r} is outside the valid range [1, 1000] (or None)")
        _number("episode_s", self.episode_s, 1.0, 36000.0)
        if self.sea not in SEA_KINDS:
            raise ValueError(f"sea = {self.sea!r} is not valid; choose one of {SEA_KINDS}")
        if self.spectrum not in SPECTRA:
            raise ValueError(f"spectrum = {self.spectrum!r} is not valid; choose one of {SPECTRA}")
        object.__setattr__(self, "hs_range_m", _range("hs_range_m", self.hs_range_m, 0.0, 20.0, positive=True))
        object.__setattr__(self, "tp_range_s", _range("tp_range_s", self.tp_range_s, 0.5, 30.0, positive=True))
        if self.gamma is not None:
            _number("gamma", self.gamma, 1.0, 20.0)
        validity.check_components(self.n_components)
        object.__setattr__(self, "wave_height_range_m",
                           _range("wave_height_range_m", self.wave_height_range_m, 0.0, 20.0, positive=True))
        object.__setattr__(self, "wavelength_range_m",
                           _range("wavelength_range_m", self.wavelength_range_m, 0.1, 2000.0, positive=True))
        object.__setattr__(self, "initial_speed_range_mps",
                           _range("initial_speed_range_mps", self.initial_speed_range_mps, 0.0, 60.0, positive=True))
        _number("target_speed_mps", self.target_speed_mps, 0.1, 60.0)
        check_trim_device(self.actuators, self.hull, self.trim_device)
        _number("slam_threshold_g", self.slam_threshold_g, 0.0, 50.0)
        _number("impact_lowpass_hz", self.impact_lowpass_hz, 0.1, 1000.0)
        _number("imu_noise_g", self.imu_noise_g, 0.0, 10.0)
        _number("rate_noise_rad_s", self.rate_noise_rad_s, 0.0, 10.0)
        object.__setattr__(self, "wave_preview_m", _sequence("wave_preview_m", self.wave_preview_m, "distances", 1000.0,
                                                             "m"))
        object.__setattr__(self, "privileged_lookahead_s",
                           _sequence("privileged_lookahead_s", self.privileged_lookahead_s, "times", 60.0, "s"))
        _number("history_s", self.history_s, 0.0, 10.0)
        _number("history_hz", self.history_hz, 0.1, self.control_hz)
        stride = self.control_hz / self.history_hz
        if abs(stride - round(stride)) > 1e-9:
            raise ValueError(f"history_hz = {self.history_hz:g} must divide control_hz = {self.control_hz:g}")
        _number("max_pitch_rad", self.max_pitch_rad, math.radians(5.0), math.radians(55.0))
        _number("nose_dive_depth_m", self.nose_dive_depth_m, 0.0, 10.0)
        _number("max_speed_mps", self.max_speed_mps, 1.0, 60.0)
        _number("min_speed_mps", self.min_speed_mps, 0.0, self.max_speed_mps)
        if self.initial_speed_range_mps[1] > self.max_speed_mps:
            raise ValueError(
                f"initial_speed_range_mps = {self.initial_speed_range_mps} exceeds max_speed_mps = {self.max_speed_mps}"
            )
        if self.initial_speed_range_mps[0] <= self.min_speed_mps:
            raise ValueError(
                f"initial_speed_range_mps = {self.initial_speed_range_mps} must lie above min_speed_mps"
                f" = {self.min_speed_mps}"
            )
        _number("perturbation_scale", self.perturbation_scale, 0.0, 10.0)
        _number("wave_ramp_s", self.wave_ramp_s, 0.0, 3600.0)
        if self.termination_penalty is not None:
            _number("termination_penalty", self.termination_penalty, -1e9, 0.0)
        if self.parallel_kernel not in (None, True, False):
            raise ValueError(f"parallel_kernel = {self.parallel_kernel!r} must be None, True or False")
        if check_model(self.added_resistance) is not None:
            if self.sea == "regular":
                raise ValueError(f"added_resistance = {self.added_resistance!r} is a regression for irregular seas "
                                 "(H1/3); it cannot be used with sea = 'regular' (pass added_resistance=None)")
            if self.sea == "irregular":
                # The table at the top of the Hs range: every check a reset can meet (hull, trims, H1/3/b).
                try:
                    model_table(self.added_resistance, self.hull, self.hs_range_m[1])
                except ValueError as exc:
                    raise ValueError(f"added_resistance = {self.added_resistance!r} with hs_range_m = "
                                     f"{self.hs_range_m}: {exc}") from exc
        validity.check_env_config(self)  # the model's ranges: speeds, the sea's worst corner

    @property
    def history_samples(self) -> int:
        """Samples per history channel (0: no history)."""
        return int(round(self.history_s * self.history_hz))

    @property
    def dt(self) -> float:
        return 1.0 / self.control_hz

    @property
    def max_episode_steps(self) -> int:
        return int(round(self.episode_s * self.control_hz))

    @property
    def n_substeps(self) -> int:
        if self.substeps is not None:
            return self.substeps
        from ..equilibrium import default_substep

        h = default_substep(self.hull, self.n_strips, self.max_speed_mps)
        return max(int(math.ceil(self.dt / h)), int(math.ceil(200.0 * self.dt)))

    @property
    def worst_step_reward(self) -> float:
        """The lowest reward one step can get: every penalty at its clip (−inf with an unclipped penalty)."""
        total = 0.0
        for t in REWARD_TERM_TABLE:
            weight = getattr(self.reward, t.name)
            if t.sign < 0 and weight != 0.0:
                total += weight * t.clip
        return -total

    @property
    def termination_step_reward(self) -> float:
        """What each step left costs a terminating episode (the terminating step gets (steps left + 1) ×
        it): the worst per-step reward while every penalty is bounded, so that ending early is never
        better than carrying on; with an unclipped penalty in the reward, the progress forfeited, minus
        the progress weight at the target speed per step."""
        worst = self.worst_step_reward
        return worst if math.isfinite(worst) else -(self.reward.progress + self.reward.making_way)

    @property
    def best_step_reward(self) -> float:
        """The highest reward one step can get: every reward term at its clip, no penalty."""
        total = 0.0
        for t in REWARD_TERM_TABLE:
            if t.sign > 0:
                total += getattr(self.reward, t.name) * t.clip
        return total

    def with_changes(self, **changes) -> PlaningEnvConfig:
        """A copy with some fields changed (validated again); ``reward`` may be a dict of weights."""
        if isinstance(changes.get("reward"), dict):
            changes["reward"] = replace(self.reward, **changes["reward"])
        unknown = sorted(set(changes) - {f.name for f in fields(self)})
        if unknown:
            raise ValueError(f"unknown config field(s) {unknown}; valid: {sorted(f.name for f in fields(self))}")
        return replace(self, **changes)


ENV_VERSIONS = (0, 1, 2)
LATEST_VERSION = 2
# What the -v2 ids change from -v1's defaults (planing_env.models; reward, observation and action are -v1's).
V2_CHANGES = {"integrator": model_version("v2").integrator, "added_resistance": model_version("v2").added_resistance}


def config_for_version(version: int = LATEST_VERSION, **changes) -> PlaningEnvConfig:
    """The default configuration of the env ids ``-v{version}``, with ``changes``.

    - v2 (after planing-env 0.2.0): v1 with Kutta's third-order integrator (RK3, ~0.9× RK4's kernel time, within the 1%
      convergence criterion) and Savitsky & Brown's empirical added resistance on in irregular seas
      (``"savitsky-brown-extrapolated"``: the regression up to H1/3 = 0.7 b, extrapolated above; it
      follows the sea's ramp), so a boat at fixed throttle is slower in every sea than in calm water. A
      regular sea (``sea="regular"``, ``PlaningHullRegular-v2``) has no added resistance (the regression
      is of irregular seas): there v2 differs from v1 by the integrator alone. Reward, observation and
      action as v1's.
    - v1 (planing-env 0.2): Zarnick's exit rule (no energy created on water exit), no buoyancy above
      the deck, the surge Froude–Krylov force, thrust lost as the propellers emerge; Hs 0.3–2.0 m.
    - v0 (planing-env 0.1.0): the clipped-flux exit rule (non-physical: it pushes exiting sections out
      of the water), buoyancy past the deck, no surge Froude–Krylov force, thrust whatever the
      propellers' immersion; Hs 0.3–1.0 m. Kept so that v0 results reproduce.
    """
    if version not in ENV_VERSIONS:
        raise ValueError(f"version = {version!r} is not valid; choose one of {ENV_VERSIONS}")
    if version == 0:
        base = PlaningEnvConfig(
            coefficients=replace(RELEASE_0_1, low_speed_buoyancy_blend=True),
            actuators=patrol_10m_actuators(propeller_emergence=False),
            hs_range_m=(0.3, 1.0),
            reward=reward_weights_for_version(0),
        )
    elif version == 1:
        base = PlaningEnvConfig()
    else:
        v2 = dict(V2_CHANGES)
        if changes.get("sea", "irregular") == "regular":
            v2["added_resistance"] = None
        base = PlaningEnvConfig(**v2)
    return base.with_changes(**changes) if changes else base


def config_for_id(env_id: str, **changes) -> PlaningEnvConfig:
    """The default configuration behind a registered id (``PlaningHull-v1``, ``PlaningHullRegular-v0``, …)."""
    name, _, version = env_id.split(":")[-1].rpartition("-v")
    if name not in ("PlaningHull", "PlaningHullRegular") or not version.isdigit():
        raise ValueError(f"env id {env_id!r} is not a planing-env id (PlaningHull-vN or PlaningHullRegular-vN)")
    sea = "regular" if name == "PlaningHullRegular" else "irregular"
    return config_for_version(int(version), sea=sea, **changes)


def episode_overrides(config: PlaningEnvConfig, options: dict | None) -> tuple[PlaningEnvConfig, dict]:
    """Split ``reset(options=...)`` into a config for this episode and exact values.

    Accepted keys: any config field (ranges such as ``hs_range_m`` or scalars such as ``sea``), the exact
    values ``hs_m``, ``tp_s``, ``wave_height_m``, ``wavelength_m``, ``initial_speed_mps``, ``sea_seed``,
    and ``hull`` as a dict of :class:`~planing_env.hull.Hull` fields to change for this episode (e.g.
    ``{"mass_kg": 5200, "lcg_m": 3.6}``) or a Hull. Unknown keys raise ValueError.
    """
    if not options:
        return config, {}
    if not isinstance(options, dict):
        raise ValueError(f"options must be a dict, got {type(options).__name__}")
    exact_keys = {"hs_m", "tp_s", "wave_height_m", "wavelength_m", "initial_speed_mps", "sea_seed"}
    exact = {k: options[k] for k in options if k in exact_keys}
    changes = {k: v for k, v in options.items() if k not in exact_keys}
    if "hull" in changes and isinstance(changes["hull"], dict):
        changes["hull"] = config.hull.replace(**changes["hull"])
    for key in ("hs_m", "tp_s", "wave_height_m", "wavelength_m", "initial_speed_mps"):
        if key in exact:
            _number(key, exact[key], 1e-6, 1e4)
    if "sea_seed" in exact:
        validity.check_range("sea_seed", exact["sea_seed"], 0, 2**63 - 1, integer=True)
    cfg = config.with_changes(**changes) if changes else config
    if "initial_speed_mps" in exact:
        validity.check_speed(cfg.hull, exact["initial_speed_mps"], "initial_speed_mps")
    return cfg, exact
