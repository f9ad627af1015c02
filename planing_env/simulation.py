"""The simulation API: time histories, regular-wave responses, irregular-sea statistics.

Every function here drives the one compiled kernel through :class:`planing_env.kernel.Batch`; none
re-implements physics. Definitions follow Fridsma (1969) and docs/physics.md §7:

- heave ratio = heave double amplitude / wave height; pitch ratio = pitch amplitude / (k a);
- accelerations: upward, relative to the static 1 g, at the CG and the bow sensor; in regular waves the
  average of the upward peaks, one per encounter, over at least ten encounter periods after transients.
"""

from __future__ import annotations

import math
from collections.abc import Callable, Sequence
from dataclasses import dataclass, field

import numpy as np

from . import validity
from .actuators import NO_ACTUATORS, Actuators, command_vector
from .equilibrium import calm_water_equilibrium, default_substep
from .hull import Hull
from .hydrodynamics import ZARNICK, Coefficients
from .kernel import Batch
from .layout import (
    CH_ACC_BOW,
    CH_ACC_CG,
    CH_ACC_CREW,
    CH_CG_DEPTH,
    CH_PITCH,
    CH_PRESSURE,
    CH_PRESSURE_STATION,
    CH_SPEED,
    DIAG_NAMES,
    N_CHANNELS,
    N_COMMAND,
    N_DIAG,
    N_STATE,
    STATUS_MESSAGES,
    STATUS_OK,
    pack,
)
from .models import LATEST_MODEL
from .seaway import WC_OMEGA, WC_WAVENUMBER, CalmWater, IrregularSea, RegularWave
from .units import GRAVITY
from .wavefield import DIRECT_COMPONENTS


def encounter_frequency(omega_rad_s: float, wavenumber_rad_m: float, speed_mps: float) -> float:
    """ω_e = ω + k U in head seas (rad/s)."""
    return omega_rad_s + wavenumber_rad_m * speed_mps


@dataclass
class TimeHistory:
    """A simulated record. Sample arrays are at the physics substep rate, control arrays per control step.

    Accelerations are upward, in g, relative to the static 1 g (0 at rest).
    """

    hull_name: str
    sample_rate_hz: float
    time_s: np.ndarray
    acc_cg_g: np.ndarray
    acc_bow_g: np.ndarray
    acc_crew_g: np.ndarray
    cg_depth_m: np.ndarray
    pitch_rad: np.ndarray
    speed_mps: np.ndarray
    control_time_s: np.ndarray
    states: np.ndarray  # (n_control, N_STATE)
    diagnostics: np.ndarray  # (n_control, N_DIAG)
    commands: np.ndarray  # (n_control, N_COMMAND)
    status: int = STATUS_OK
    extra: dict = field(default_factory=dict)
    bottom_pressure_pa: np.ndarray | None = None  # the largest slamming pressure on the bottom (0: none slams)
    pressure_station_m: np.ndarray | None = None  # where it acts, forward of the transom (−1: none slams)

    def __post_init__(self):
        if self.bottom_pressure_pa is None:
            self.bottom_pressure_pa = np.zeros_like(self.time_s)
        if self.pressure_station_m is None:
            self.pressure_station_m = np.full_like(self.time_s, -1.0)

    @property
    def message(self) -> str:
        return STATUS_MESSAGES[self.status]

    @property
    def heave_m(self) -> np.ndarray:
        """CG rise above its mean position (m, positive up)."""
        return -(self.cg_depth_m - self.cg_depth_m.mean())

    def diagnostic(self, name: str) -> np.ndarray:
        """A control-rate diagnostic by name (see planing_env.layout.DIAG_NAMES)."""
        return self.diagnostics[:, DIAG_NAMES.index(name)]

    def after(self, t_s: float) -> TimeHistory:
        """The record from time t_s on (to drop a transient)."""
        m = self.time_s >= t_s
        mc = self.control_time_s >= t_s
        return TimeHistory(
            self.hull_name, self.sample_rate_hz, self.time_s[m], self.acc_cg_g[m], self.acc_bow_g[m],
            self.acc_crew_g[m], self.cg_depth_m[m], self.pitch_rad[m], self.speed_mps[m],
            self.control_time_s[mc], self.states[mc], self.diagnostics[mc], self.commands[mc], self.status,
            dict(self.extra), self.bottom_pressure_pa[m], self.pressure_station_m[m],
        )


CommandSchedule = Callable[[float, np.ndarray], Sequence[float]]
"""``command(t, state) ->`` one command per actuator of the table (``actuators.COMMAND_NAMES``: throttle,
tab_rad, drive_trim_rad, …), read at every control step of
:func:`simulate`: an open-loop schedule or a state feedback on the kernel state (not the env's
observation-to-action :class:`planing_env.controllers.Policy`; :func:`planing_env.controllers.simulation_command`
turns a policy into one)."""


def simulate(
    hull: Hull,
    seaway=None,
    *,
    duration_s: float,
    speed_mps: float,
    towed: bool = False,
    coefficients: Coefficients = ZARNICK,
    actuators: Actuators = NO_ACTUATORS,
    n_strips: int = 40,
    control_dt_s: float | None = None,
    substep_s: float | None = None,
    command: Sequence[float] | CommandSchedule | None = None,
    initial_state: Sequence[float] | None = None,
    rng: np.random.Generator | int | None = None,
    exact_waves: bool = False,
    added_resistance=None,
    integrator: str | None = None,
    model: str | None = LATEST_MODEL,
) -> TimeHistory:
    """Simulate one hull in a seaway and return its time history.

    Args:
        hull: the hull.
        seaway: ``CalmWater()`` (default), ``RegularWave`` or ``IrregularSea`` (drawn with ``rng``), or
            a (K, 4) component array.
        duration_s: simulated time (s).
        speed_mps: towing speed (towed) or initial speed (free surge), m/s.
        towed: constant speed (Fridsma's towing tank); else free surge driven by thrust.
        coefficients, actuators: the model's coefficient set and actuator hardware.
        n_strips: strips along the hull.
        control_dt_s: interval at which ``command`` is read (default: 50 substeps).
        substep_s: the physics step (default :func:`default_substep`).
        command: one command per actuator of the table (``actuators.COMMAND_NAMES``: throttle, tab_rad,
            drive_trim_rad, …; default None, all at rest), or a :data:`CommandSchedule` (t, state) →
            command called at every control step.
        initial_state: a full kernel state; default the calm-water towed equilibrium at ``speed_mps``
            with the actuators at the (fixed) command, or at rest for a callable.
        rng: Generator or seed for an irregular sea.
        exact_waves: evaluate every wave component at every node and RK stage instead of on the
            moving grid (slower; the energy audit re-evaluates the record this way).
        added_resistance: an empirical mean added resistance in waves (docs/physics.md §5): None (default)
            the ``model``'s (``v2``: ``"savitsky-brown-extrapolated"`` in an ``IrregularSea``; ``v1`` and
            ``model=None``: none); ``"none"`` (:data:`planing_env.added_resistance.NONE`): none, whatever
            the model's; a model name of :data:`planing_env.added_resistance.MODELS`
            (``"savitsky-brown"``: Savitsky & Brown's 1976 regression for the ``IrregularSea``'s H1/3;
            nothing in calm water); or an :class:`~planing_env.added_resistance.AddedResistanceTable`. The
            force −R_AW(ẋ) acts along −X through the CG: a towed hull's tow force grows by R_AW (its
            motions are unchanged), a free one slows down. A model's range is checked at the towing speed;
            a free hull above V/√L 6 keeps the V/√L 6 value.
        integrator: the substep's method, ``"rk4"`` or ``"rk3"`` (:data:`planing_env.layout.INTEGRATORS`);
            None: the model's (RK4 with ``model=None``).
        model: a model version of :data:`planing_env.models.MODEL_NAMES`, default the newest
            (:data:`~planing_env.models.LATEST_MODEL`, ``"v2"``: the ``PlaningHull-v2`` dynamics, RK3 and
            Savitsky & Brown's added resistance, extrapolated above H1/3 = 0.7 b, in an ``IrregularSea``);
            ``"v1"``: the ``PlaningHull-v1`` dynamics, RK4 and the strip theory alone (the records of
            planing-env 0.2 reproduce with it). It supplies ``integrator`` and ``added_resistance`` where
            they are None; an explicit one overrides the model's (``integrator="rk4"``, or
            ``added_resistance="none"`` for v2's integrator without the empirical term). None: the two
            arguments alone (RK4 and no added resistance where they are None, i.e. ``v1``'s).
    """
    validity.check_range("duration_s", duration_s, 0.0, math.inf, low_open=True, unit=" s")
    validity.check_strips(n_strips)
    if towed or initial_state is None:  # a towing speed, or the equilibrium the run starts from
        validity.check_speed(hull, speed_mps)
    validity.check_seaway(hull, n_strips, seaway)
    from .added_resistance import resolve

    integrator, added_resistance = model_arguments(model, seaway, integrator, added_resistance)
    table = resolve(added_resistance, hull, seaway, towed_speed_mps=speed_mps if towed else None)
    components, encounter = _components(seaway, rng, speed_mps)
    h = substep_s if substep_s is not None else default_substep(hull, n_strips, speed_mps, encounter)
    validity.check_range("substep_s", h, 0.0, math.inf, low_open=True, unit=" s")
    validity.check_substeps(duration_s, h)
    if control_dt_s is None:
        n_sub = 50
    else:
        if not (math.isfinite(control_dt_s) and control_dt_s > 0):
            raise ValueError(f"control_dt_s = {control_dt_s!r} must be a positive time in s")
        n_sub = max(1, int(round(control_dt_s / h)))
    dt = n_sub * h
    n_steps = int(math.ceil(duration_s / dt - 1e-9))
    packed = pack(hull, coefficients, actuators, n_strips=n_strips,
                      towed_speed_mps=speed_mps if towed else None,
                      direct_wave_components=max(len(components), 1) if exact_waves else DIRECT_COMPONENTS,
                      added_resistance=table, integrator=integrator)
    batch = Batch([packed], dt=dt, n_substeps=n_sub, max_components=max(len(components), 1))
    controller = command if callable(command) else None
    first_command = command_vector(None if controller else command)
    if initial_state is None:
        eq = calm_water_equilibrium(hull, speed_mps, coefficients, actuators, n_strips=n_strips,
                                    command=first_command)
        state = np.array(eq.state)
    else:
        state = np.asarray(initial_state, dtype=float).copy()
        if state.shape != (N_STATE,):
            raise ValueError(f"initial_state must have {N_STATE} entries, got shape {state.shape}")
    batch.states[0] = state
    batch.set_waves(0, components)
    samples = np.zeros((n_steps, n_sub, N_CHANNELS))
    states = np.zeros((n_steps, N_STATE))
    diags = np.zeros((n_steps, N_DIAG))
    commands = np.zeros((n_steps, N_COMMAND))
    done = n_steps
    for i in range(n_steps):
        cmd = controller(batch.times[0], batch.states[0].copy()) if controller else first_command
        batch.commands[0] = cmd
        commands[i] = cmd
        batch.step()
        samples[i] = batch.samples[0]
        states[i] = batch.states[0]
        diags[i] = batch.diag[0]
        if batch.status[0] != STATUS_OK:
            done = i + 1
            break
    samples = samples[:done].reshape(-1, N_CHANNELS)
    t = (np.arange(samples.shape[0]) + 1) * h
    return TimeHistory(
        hull_name=hull.name,
        sample_rate_hz=1.0 / h,
        time_s=t,
        acc_cg_g=samples[:, CH_ACC_CG],
        acc_bow_g=samples[:, CH_ACC_BOW],
        acc_crew_g=samples[:, CH_ACC_CREW],
        cg_depth_m=samples[:, CH_CG_DEPTH],
        pitch_rad=samples[:, CH_PITCH],
        speed_mps=samples[:, CH_SPEED],
        bottom_pressure_pa=samples[:, CH_PRESSURE],
        pressure_station_m=samples[:, CH_PRESSURE_STATION],
        control_time_s=(np.arange(done) + 1) * dt,
        states=states[:done],
        diagnostics=diags[:done],
        commands=commands[:done],
        status=int(batch.status[0]),
        extra={"substep_s": h, "control_dt_s": dt, "n_components": len(components), "integrator": integrator,
               **({"added_resistance": table} if table is not None else {})},
    )


def model_arguments(model, seaway, integrator, added_resistance) -> tuple[str, object]:
    """(integrator, added_resistance) of a model version for a seaway: each from the model where the caller
    left it None (the added resistance only in an ``IrregularSea``); RK4 and none without a model;
    ``added_resistance="none"`` gives None whatever the model."""
    from .added_resistance import NONE

    if model is not None:
        from .models import model_version

        version = model_version(model)
        if integrator is None:
            integrator = version.integrator
        if added_resistance is None and isinstance(seaway, IrregularSea):
            added_resistance = version.added_resistance
    return ("rk4" if integrator is None else integrator), (None if added_resistance == NONE else added_resistance)


def _components(seaway, rng, speed_mps):
    """Component array of a seaway and its shortest encounter period (None in calm water)."""
    if seaway is None:
        seaway = CalmWater()
    if isinstance(seaway, np.ndarray):
        comps = np.ascontiguousarray(seaway, dtype=float).reshape(-1, 4)
    elif isinstance(seaway, IrregularSea):
        if rng is None or isinstance(rng, (int, np.integer)):
            rng = np.random.default_rng(rng)
        comps = seaway.components(rng)
    elif hasattr(seaway, "components"):
        comps = seaway.components()
    else:
        raise ValueError(f"seaway must be CalmWater, RegularWave, IrregularSea or a (K, 4) array, got {seaway!r}")
    if len(comps) == 0:
        return comps, None
    we = comps[:, WC_OMEGA] + comps[:, WC_WAVENUMBER] * speed_mps
    return comps, float(2 * math.pi / we.max())


# --------------------------------------------------------------------------------------------------
# Regular-wave response
# --------------------------------------------------------------------------------------------------
@dataclass(frozen=True)
class ResponsePoint:
    """Response in one regular head wave (Fridsma's definitions)."""

    wavelength_over_length: float
    heave_ratio: float  # heave double amplitude / wave height
    pitch_ratio: float  # pitch amplitude / (k a)
    cg_acc_g: float  # mean upward acceleration peak at the CG (g above static)
    bow_acc_g: float  # same at the bow sensor
    mean_trim_deg: float
    encounter_period_s: float
    n_encounters: int

    def as_dict(self) -> dict:
        return {k: getattr(self, k) for k in self.__dataclass_fields__}


def per_cycle(signal: np.ndarray, time_s: np.ndarray, period_s: float, t_start: float, n_cycles: int):
    """Per-cycle (max, min) of a signal over n_cycles consecutive periods from t_start."""
    edges = t_start + period_s * np.arange(n_cycles + 1)
    idx = np.searchsorted(time_s, edges)
    maxima = np.array([signal[a:b].max() for a, b in zip(idx[:-1], idx[1:])])
    minima = np.array([signal[a:b].min() for a, b in zip(idx[:-1], idx[1:])])
    return maxima, minima


def regular_wave_response(
    hull: Hull,
    speed_mps: float,
    wave_height_m: float,
    wavelengths_over_length: Sequence[float],
    *,
    coefficients: Coefficients = ZARNICK,
    n_strips: int = 40,
    substep_s: float | None = None,
    transient_cycles: int = 25,
    measured_cycles: int = 20,
    integrator: str | None = None,
    model: str | None = LATEST_MODEL,
) -> list[ResponsePoint]:
    """Towed responses in regular head waves (Fridsma's experiment), one point per wavelength.

    Each run starts from the calm-water equilibrium, discards ``transient_cycles`` encounter periods
    (and at least 20 √(L/g) s), then averages over ``measured_cycles`` (≥ 10) encounter periods: heave
    double amplitude and pitch amplitude as the mean per-cycle range, accelerations as the mean of the
    per-cycle upward peak. ``integrator`` and ``model`` as in :func:`simulate` (default the newest model;
    a regular wave has no added resistance, so a model supplies its integrator alone).
    """
    validity.check_range("measured_cycles", measured_cycles, 10, 10**6, integer=True)
    validity.check_range("transient_cycles", transient_cycles, 0, 10**6, integer=True)
    validity.check_strips(n_strips)
    validity.check_speed(hull, speed_mps)
    for ratio in wavelengths_over_length:  # every wave before the first run
        validity.check_range("wavelength_over_length", ratio, 0.2, 50.0)
        validity.check_regular_wave(hull, n_strips, wave_height_m, ratio * hull.length_m)
    eq = calm_water_equilibrium(hull, speed_mps, coefficients, n_strips=n_strips)
    points = []
    for ratio in wavelengths_over_length:
        wave = RegularWave(wave_height_m, ratio * hull.length_m)
        te, n_before, duration = validity.regular_run(hull, speed_mps, ratio, transient_cycles, measured_cycles)
        hist = simulate(hull, wave, duration_s=duration, speed_mps=speed_mps, towed=True,
                        coefficients=coefficients, n_strips=n_strips, substep_s=substep_s,
                        initial_state=eq.state, integrator=integrator, model=model)
        if hist.status != STATUS_OK:
            raise RuntimeError(f"λ/L = {ratio}: {hist.message}")
        t0 = n_before * te
        zmax, zmin = per_cycle(hist.cg_depth_m, hist.time_s, te, t0, measured_cycles)
        pmax, pmin = per_cycle(hist.pitch_rad, hist.time_s, te, t0, measured_cycles)
        acg, _ = per_cycle(hist.acc_cg_g, hist.time_s, te, t0, measured_cycles)
        abow, _ = per_cycle(hist.acc_bow_g, hist.time_s, te, t0, measured_cycles)
        window = (hist.time_s >= t0) & (hist.time_s < t0 + measured_cycles * te)
        ka = wave.wavenumber_rad_m * wave.amplitude_m
        points.append(
            ResponsePoint(
                wavelength_over_length=float(ratio),
                heave_ratio=float(np.mean(zmax - zmin) / wave_height_m),
                pitch_ratio=float(np.mean(pmax - pmin) / 2.0 / ka),
                cg_acc_g=float(np.mean(acg)),
                bow_acc_g=float(np.mean(abow)),
                mean_trim_deg=float(np.degrees(hist.pitch_rad[window].mean())),
                encounter_period_s=te,
                n_encounters=measured_cycles,
            )
        )
    return points


# --------------------------------------------------------------------------------------------------
# Irregular seas: seakeeping statistics
# --------------------------------------------------------------------------------------------------
def impact_lowpass_hz(hull: Hull) -> float:
    """The default low-pass for impact peaks: 10 Hz on a 10 m boat, Froude-scaled (10 √(10 m / L) Hz)."""
    return 10.0 * math.sqrt(10.0 / hull.length_m)


def seakeeping_statistics(history: TimeHistory, *, transient_s: float = 0.0, lowpass_hz: float | None = None,
                          hull: Hull | None = None, peak_definition: str = "env",
                          rejection_g: float | None = None) -> dict:
    """Irregular-sea statistics of a record: impact peaks (one per impact) and motion amplitudes.

    Accelerations are low-passed (default :func:`impact_lowpass_hz`) and every positive excursion above
    the static 1 g counts one impact with its peak; ``max_cg_g`` and ``max_bow_g`` are the worst single
    impact peaks after that low-pass (raw samples at the physics rate are never quoted: a flat landing
    reaches several times its low-passed peak for a few milliseconds). ``airborne_share`` is the share
    of time with the whole keel out of the water. Bottom pressure: ``p_max_kpa`` the largest slamming
    pressure of the record, ``p_a1_10_kpa`` the mean of the highest tenth of the per-slam peaks,
    ``p_max_station_m`` where the largest acted (forward of the transom). Significant amplitudes are
    2 × r.m.s. about the mean (the Rayleigh value of the mean of the highest third of the amplitudes).
    ``peak_definition`` (``"env"``, the env's and the benchmark's, or ``"peak-trough"``, the towing tanks'
    peak–trough identification with the rejection height ``rejection_g``; :mod:`planing_env.peaks`) picks
    which maxima of the low-passed accelerations are the impact peaks.
    """
    from .impacts import impact_peaks, peak_statistics

    h = history.after(transient_s)
    if h.time_s.size < 10:
        raise ValueError("the record is too short after the transient for statistics")
    if lowpass_hz is None:
        lowpass_hz = impact_lowpass_hz(hull) if hull is not None else 10.0
    lowpass_hz = min(lowpass_hz, 0.45 * h.sample_rate_hz)
    out = {}
    for where, acc in (("cg", h.acc_cg_g), ("bow", h.acc_bow_g)):
        peaks = impact_peaks(acc, h.sample_rate_hz, lowpass_hz=lowpass_hz, threshold_g=0.0,
                             definition=peak_definition, rejection_g=rejection_g)
        stats = peak_statistics(peaks.peaks_g)
        out[f"mean_peak_{where}_g"] = stats["mean"]
        out[f"a1_3_{where}_g"] = stats["a1_3"]
        out[f"a1_10_{where}_g"] = stats["a1_10"]
        out[f"a1_100_{where}_g"] = stats["a1_100"]
        # The worst single impact, after the low-pass (a raw sample at the physics rate is no impact peak).
        out[f"max_{where}_g"] = float(peaks.peaks_g.max()) if peaks.peaks_g.size else 0.0
        out[f"rms_{where}_g"] = float(np.sqrt(np.mean(acc**2)))
        out[f"n_impacts_{where}"] = int(stats["n"])
    out["n_impacts"] = out["n_impacts_bow"]
    # Bottom slamming pressure: one peak per slam (a positive excursion of the peak-pressure record).
    pressure = impact_peaks(h.bottom_pressure_pa, h.sample_rate_hz, lowpass_hz=None, threshold_g=0.0)
    p_stats = peak_statistics(pressure.peaks_g)
    out["p_max_kpa"] = float(h.bottom_pressure_pa.max() / 1e3)
    out["p_a1_10_kpa"] = float(p_stats["a1_10"] / 1e3)
    out["p_max_station_m"] = float(h.pressure_station_m[int(np.argmax(h.bottom_pressure_pa))])
    out["significant_heave_m"] = float(2.0 * np.std(h.cg_depth_m))
    out["significant_pitch_deg"] = float(np.degrees(2.0 * np.std(h.pitch_rad)))
    out["mean_trim_deg"] = float(np.degrees(np.mean(h.pitch_rad)))
    out["min_trim_deg"] = float(np.degrees(np.min(h.pitch_rad)))
    # Share of control steps with water over the deck forward of the CG (a dive shows here).
    out["deck_immersed_fraction"] = float(np.mean(h.diagnostic("deck_immersion_m") > 0.0))
    # Share of control steps with the whole keel out of the water (a launch).
    out["airborne_share"] = float(np.mean(h.diagnostic("wetted_keel_length_m") <= 0.0))
    out["mean_speed_mps"] = float(np.mean(h.speed_mps))
    out["duration_s"] = float(h.time_s[-1] - h.time_s[0])
    return out


def irregular_sea_statistics(
    hull: Hull,
    speed_mps: float,
    sea: IrregularSea,
    *,
    duration_s: float,
    seed: int | None = 0,
    towed: bool = True,
    coefficients: Coefficients = ZARNICK,
    actuators: Actuators = NO_ACTUATORS,
    n_strips: int = 40,
    transient_s: float | None = None,
    command: Sequence[float] | None = None,
    added_resistance=None,
    substep_s: float | None = None,
    panel_width_m: float | None = None,
    peak_definition: str = "env",
    rejection_g: float | None = None,
    integrator: str | None = None,
    model: str | None = LATEST_MODEL,
) -> dict:
    """Run a hull in an irregular head sea and return :func:`seakeeping_statistics` of the record.

    ``duration_s`` is the recorded time after a transient (default 20 √(L/g) s) that is simulated
    first and discarded. The sea is drawn from ``numpy.random.default_rng(seed)``. ``added_resistance``
    as in :func:`simulate`; with it the statistics add ``added_resistance_N``, the table's R_AW at
    ``speed_mps``, and, towed, the record's ``mean_tow_force_N`` (with the default model ``v2`` it is on;
    ``added_resistance="none"`` turns it off). ``substep_s``, ``integrator`` and ``model`` as in
    :func:`simulate`. ``panel_width_m`` adds the bottom pressure averaged over a plate panel
    of that width at mid-girth (:func:`planing_env.gauge.bottom_panel_pressure`, post-processing):
    ``p_panel_max_kpa`` and ``p_panel_a1_10_kpa`` beside the point values ``p_max_kpa`` and ``p_a1_10_kpa``.
    ``peak_definition`` and ``rejection_g`` as in :func:`seakeeping_statistics`.
    """
    if transient_s is None:
        transient_s = 20.0 * math.sqrt(hull.length_m / GRAVITY)
    if not isinstance(sea, IrregularSea):
        raise ValueError(f"sea must be an IrregularSea, got {sea!r}")
    validity.check_irregular_sea(hull, n_strips, sea)
    if substep_s is None:
        validity.irregular_run_substeps(hull, speed_mps, sea, duration_s, n_strips=n_strips,
                                        transient_s=transient_s)
    hist = simulate(hull, sea, duration_s=duration_s + transient_s, speed_mps=speed_mps, towed=towed,
                    coefficients=coefficients, actuators=actuators, n_strips=n_strips, rng=seed,
                    command=command, added_resistance=added_resistance, substep_s=substep_s,
                    integrator=integrator, model=model)
    if hist.status != STATUS_OK:
        raise RuntimeError(f"the run stopped at t = {hist.time_s[-1]:.2f} s: {hist.message}")
    stats = seakeeping_statistics(hist, transient_s=transient_s, hull=hull, peak_definition=peak_definition,
                                  rejection_g=rejection_g)
    if panel_width_m is not None:
        from .gauge import bottom_panel_pressure
        from .impacts import impact_peaks, peak_statistics

        h = hist.after(transient_s)
        panel = bottom_panel_pressure(h, hull, panel_width_m, coefficients=coefficients)
        slams = impact_peaks(panel["panel_pressure_pa"], h.sample_rate_hz, lowpass_hz=None, threshold_g=0.0)
        stats["p_panel_max_kpa"] = panel["p_panel_max_kpa"]
        stats["p_panel_a1_10_kpa"] = float(peak_statistics(slams.peaks_g)["a1_10"] / 1e3)
        stats["panel_width_m"] = float(panel_width_m)
    table = hist.extra.get("added_resistance")
    if table is not None or added_resistance not in (None, "none"):
        stats["added_resistance_N"] = table(speed_mps) if table is not None else 0.0  # the kernel's value
        if towed:
            stats["mean_tow_force_N"] = float(hist.after(transient_s).diagnostic("tow_force_N").mean())
    stats["hs_m"] = sea.hs_m
    stats["tp_s"] = sea.peak_period_s
    stats["speed_mps"] = speed_mps
    return stats
