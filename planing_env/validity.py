"""The model's valid ranges, in one place: every face (CLI, simulation API, env config, ``reset(options=...)``)
checks its inputs here before any work.

A value that cannot be simulated, or that lies outside what the model is built for, raises
:class:`ValidityError` (a ``ValueError``) whose message names the parameter, the value and the valid
range. A value that is physically possible and runs, but lies outside the range the model was validated
over, runs with a one-line :class:`ValidityWarning` (only the speed does: see below).

Bounds and where they come from
-------------------------------
Speed (:func:`check_speed`), as the beam Froude number (speed coefficient) C_V = V / √(g b):

- error outside C_V ∈ [0.6, 13]: the range of Savitsky's (1964) planing lift equation ("Hydrodynamic
  design of planing hulls", Marine Technology 1(1), valid for 0.60 ≤ C_V ≤ 13). Below it the hull is
  not planing (a displacement or semi-displacement hull is carried by buoyancy and makes waves, which
  the 2D+t strip theory does not represent); above it no planing data exist. 0.3 m/s on Fridsma's model
  is C_V 0.2.
- warning for C_V < 1.5: a semi-displacement speed, outside the model's planing range (docs/physics.md §6).
  It runs, but on Zarnick's buoyancy rather than planing lift: Fridsma's 20° model (Zarnick's
  coefficients, 40 strips) finds its equilibrium at a trim of 2.97–2.99° for every C_V from 0.7 to 1.3,
  none at 1.6 and 6.0° at 2.0 (measured). V/√L 2 of Fridsma's L/b = 5 models is C_V 1.33.
- warning for C_V > 6: beyond the validation data (Fridsma's V/√L 6 is C_V 4.0), and Zarnick (1978)
  reports under-predicted motions at C_V 5.7 (docs/physics.md §6).
- 100 m/s and V/√L 20 (knots/√ft) are the outer limits before the hull is known.

Seaway:

- resolution (:func:`check_wave_resolution`): the shortest wave of the sea (for an irregular sea the top
  of its band, 4.2 ω_p by default, λ = 2π g / ω²) must span at least two strips, λ ≥ 2 L / N: the strip
  theory samples the waves at its strips, and a shorter wave aliases onto a longer one (Nyquist). This is
  also what made ``--tp 0.1`` run for minutes: the substep follows the shortest encounter period
  (T_e / 200), and a 0.9 mm wave met at 15 m/s has T_e = 59 µs, so 30 s of record needed 10⁸ substeps.
  More strips resolve shorter waves.
- significant steepness S_p = 2π Hs / (g Tp²) of an irregular sea at most 1/15 for Tp ≤ 8 s, 1/25 for
  Tp ≥ 15 s, linear between: DNV-RP-C205 (2010, Environmental conditions and environmental loads) §3.5.5.4,
  the limit of sea states that occur (steeper seas break). The env's corner, Hs 2 m at Tp 4.5 s, is 1/15.8.
- regular waves: H / λ below 1/7, Stokes' limiting steepness of a deep-water wave (Michell 1893: 0.142).
- height against the hull: Hs (or H) at most 2 beams. The strip theory's sections are wedges with chine
  walls and no topside: a sea twice the beam buries or launches the whole hull at every encounter
  (Savitsky & Brown's 1976 regression stops at H1/3/b 0.7, the severe-seas runs reach 1.0).
- Hs at most 20 m: the largest significant wave height measured is about 19 m (WMO, North Atlantic, 2013).
- Tp at most 30 s (the longest ocean swell); wave components 5–2000 on the command line and in the env
  (fewer is no random sea; a substep costs G·K multiply-adds on the moving wave grid, G ≤ 64, so 2000
  components cost 20× the default 100 for a spectral resolution no record length uses).

Runs:

- strips 8–400: fewer cannot follow the keel and chine wetting along the hull; the 10 m boat's statistics
  move < 1 % between 30 and 80 strips (``PlaningEnvConfig``), so 400 only costs.
- at most 5·10⁷ physics substeps per run (:func:`check_substeps`): the kernel runs 40 000–90 000
  substeps/s on one core (the 10 m boat and Fridsma's model in an irregular sea, measured), so that is
  10–20 minutes; longer runs are refused rather than left running. A run of more than
  :data:`ANNOUNCE_SUBSTEPS` substeps is announced on stderr by the command line (:func:`announce`).
- statistics of an irregular sea need a record of at least one peak encounter period.

The wedge drop (``planing-env drop``): deadrise (0°, 90°), height (0, 100] m (44 m/s at impact: far past
any drop test, and the incompressible theory's Wagner pressure ½ ρ ċ² there exceeds the water-hammer
pressure ρ c V that bounds any impact in a compressible liquid), width and mass per length positive and
finite.

Definitions that belong to an object stay with it and use :func:`check_range`: the hull's geometry
(:class:`planing_env.hull.Hull`), the actuators' hardware, the spectra's parameters (γ ≥ 1 defines
JONSWAP), the reward weights.
"""

from __future__ import annotations

import argparse
import contextlib
import math
import numbers
import sys
import warnings

from .units import FOOT_M, GRAVITY, KNOT


class ValidityError(ValueError):
    """A parameter outside the model's valid range (the message names it, its value and the range)."""


class ValidityWarning(UserWarning):
    """A physically possible value outside the range the model was validated over (it runs)."""


def check_range(name: str, value, low: float, high: float, *, low_open: bool = False, high_open: bool = False,
                unit: str = "", integer: bool = False, why: str = ""):
    """``value`` if it is a finite real (an int with ``integer``) in the range, else :class:`ValidityError`.

    The message: ``{name} = {value!r} is outside the valid range [low, high]{unit}`` (round brackets for
    open ends), then `` (why)`` if given.
    """
    if integer:
        ok = isinstance(value, numbers.Integral) and not isinstance(value, bool)
    else:
        ok = isinstance(value, numbers.Real) and not isinstance(value, bool) and math.isfinite(value)
    if ok:
        ok = (value > low if low_open else value >= low) and (value < high if high_open else value <= high)
    if not ok:
        lo, hi = "(" if low_open else "[", ")" if high_open else "]"
        raise ValidityError(f"{name} = {value!r} is outside the valid range {lo}{low:g}, {high:g}{hi}{unit}"
                            + (f" ({why})" if why else ""))
    return int(value) if integer else float(value)


def warn(message: str) -> None:
    """A one-line :class:`ValidityWarning` (the command line prints it as one line on stderr)."""
    warnings.warn(message, ValidityWarning, stacklevel=3)


# ------------------------------------------------------------------------------------------------------
# Speed
# ------------------------------------------------------------------------------------------------------
SPEED_COEFFICIENT_RANGE = (0.6, 13.0)
"""C_V = V/√(g b) of Savitsky's (1964) planing lift equation; outside it: error."""
SPEED_COEFFICIENT_SETTLES = 1.5
"""Below this C_V the hull is not yet planing (docs/physics.md §6): a warning."""
SPEED_COEFFICIENT_VALIDATED = 6.0
"""Above this C_V the model runs beyond its validation data (Fridsma: C_V ≤ 4.0): a warning."""
SPEED_MAX_MPS = 100.0
SPEED_LENGTH_RATIO_MAX = 20.0


def speed_coefficient(hull, speed_mps: float) -> float:
    """C_V = V / √(g b), the beam Froude number."""
    return speed_mps / math.sqrt(GRAVITY * hull.beam_m)


def _speed_length_ratio(hull, speed_mps: float) -> float:
    return speed_mps / KNOT / math.sqrt(hull.length_m / FOOT_M)


def check_speed(hull, speed_mps, name: str = "speed_mps", *, as_speed_length_ratio: bool = False) -> float:
    """A planing speed for this hull (m/s): C_V in :data:`SPEED_COEFFICIENT_RANGE` (error), a
    :class:`ValidityWarning` below :data:`SPEED_COEFFICIENT_SETTLES` or above :data:`SPEED_COEFFICIENT_VALIDATED`.

    ``as_speed_length_ratio`` words the message in V/√L (knots/√ft), for a speed given that way.
    """
    speed = check_range(name, speed_mps, 0.0, SPEED_MAX_MPS, low_open=True, unit=" m/s")
    cv = speed_coefficient(hull, speed)
    lo, hi = (c * math.sqrt(GRAVITY * hull.beam_m) for c in SPEED_COEFFICIENT_RANGE)
    if as_speed_length_ratio:
        value, lo, hi, unit = _speed_length_ratio(hull, speed), *(_speed_length_ratio(hull, v) for v in (lo, hi)), ""
    else:
        value, unit = speed, " m/s"
    if not SPEED_COEFFICIENT_RANGE[0] <= cv <= SPEED_COEFFICIENT_RANGE[1]:
        raise ValidityError(
            f"{name} = {value:.4g} is outside the valid range [{lo:.4g}, {hi:.4g}]{unit} for {hull.name} "
            f"(beam Froude number C_V = V/√(g b) = {cv:.3g}; the planing range of the model is "
            f"{SPEED_COEFFICIENT_RANGE[0]:g}–{SPEED_COEFFICIENT_RANGE[1]:g}, Savitsky 1964)")
    if cv < SPEED_COEFFICIENT_SETTLES:
        warn(f"{name} = {value:.4g}{unit}: C_V = {cv:.3g} < {SPEED_COEFFICIENT_SETTLES:g}, a semi-displacement speed "
             "outside the model's planing range (docs/physics.md §6)")
    elif cv > SPEED_COEFFICIENT_VALIDATED:
        warn(f"{name} = {value:.4g}{unit}: C_V = {cv:.3g} > {SPEED_COEFFICIENT_VALIDATED:g}, beyond the validation "
             "data (Fridsma's reach C_V 4.0; the model under-predicts motions at C_V 5.7)")
    return speed


# ------------------------------------------------------------------------------------------------------
# Seaway
# ------------------------------------------------------------------------------------------------------
SINGLE_WAVE_STEEPNESS_MAX = 1.0 / 7.0
"""Stokes' limiting steepness H/λ of a deep-water wave (Michell 1893: 0.142); a regular wave must be below."""
HEIGHT_OVER_BEAM_MAX = 2.0
"""Hs/b or H/b at most 2: a sea twice the beam buries or launches the whole hull at every encounter."""
HS_MAX_M = 20.0
"""The largest significant wave height measured is about 19 m (WMO, North Atlantic buoy, 2013)."""
TP_MAX_S = 30.0
"""The longest ocean swell periods are 25–30 s."""
STRIPS_PER_WAVELENGTH_MIN = 2.0
"""The shortest wave must span at least two strips (Nyquist on the strip grid)."""
N_STRIPS_RANGE = (8, 400)
N_COMPONENTS_RANGE = (5, 2000)
MAX_SUBSTEPS = 50_000_000
"""At most this many physics substeps in one run (10–20 minutes at the measured 40–90 k substeps/s)."""
ANNOUNCE_SUBSTEPS = 200_000
"""A run of more substeps than this (about 2–5 s) is announced on stderr by the command line."""


def sea_steepness_limit(tp_s: float) -> float:
    """The limiting significant steepness S_p = 2π Hs/(g Tp²) of a sea of peak period Tp (DNV-RP-C205 §3.5.5.4):
    1/15 for Tp ≤ 8 s, 1/25 for Tp ≥ 15 s, linear in between."""
    if tp_s <= 8.0:
        return 1.0 / 15.0
    if tp_s >= 15.0:
        return 1.0 / 25.0
    return 1.0 / 15.0 + (tp_s - 8.0) / 7.0 * (1.0 / 25.0 - 1.0 / 15.0)


def check_strips(n_strips, name: str = "n_strips") -> int:
    """Strips along the hull: an int in :data:`N_STRIPS_RANGE`."""
    return check_range(name, n_strips, *N_STRIPS_RANGE, integer=True)


def check_components(n_components, name: str = "n_components") -> int:
    """Wave components of an irregular sea (command line, env): an int in :data:`N_COMPONENTS_RANGE`."""
    return check_range(name, n_components, *N_COMPONENTS_RANGE, integer=True)


def shortest_resolved_wavelength_m(hull, n_strips: int) -> float:
    """The shortest wave the strips resolve: :data:`STRIPS_PER_WAVELENGTH_MIN` strip lengths (m)."""
    return STRIPS_PER_WAVELENGTH_MIN * hull.length_m / n_strips


def _omega_of_wavelength(length_m: float) -> float:
    return math.sqrt(2.0 * math.pi * GRAVITY / length_m)


def check_wave_resolution(hull, n_strips: int, sea, name: str = "tp_s") -> None:
    """The shortest wave of ``sea`` (an IrregularSea: the top of its band; a RegularWave: its length) spans
    at least two strips; else :class:`ValidityError` naming ``name`` with the shortest valid Tp (irregular)
    or wavelength (regular)."""
    from .seaway import IrregularSea, RegularWave

    shortest = shortest_resolved_wavelength_m(hull, n_strips)
    why = (f"with {n_strips} strips on the {hull.length_m:g} m hull the shortest wave must span two strips, "
           f"≥ {shortest:.3g} m; more strips resolve shorter waves")
    if isinstance(sea, RegularWave):
        check_range(name, float(sea.length_m), shortest, math.inf, unit=" m", why=why)
    elif isinstance(sea, IrregularSea):
        top = sea.omega_band_rad_s[1]
        if 2.0 * math.pi * GRAVITY / top**2 < shortest:
            # The valid Tp: the band's top over ωp stays as it is (4.2 by default).
            tp_min = 2.0 * math.pi * top / (sea.peak_omega_rad_s * _omega_of_wavelength(shortest))
            raise ValidityError(f"{name} = {sea.peak_period_s:.4g} is outside the valid range [{tp_min:.3g}, "
                                f"{TP_MAX_S:g}] s ({why}: the band reaches {top:.3g} rad/s, "
                                f"{2.0 * math.pi * GRAVITY / top**2:.3g} m)")


def tp_min_for_resolution(hull, n_strips: int, band_top_over_peak: float = 4.2) -> float:
    """The shortest Tp (s) whose default band (up to ``band_top_over_peak`` ω_p) the strips resolve."""
    return 2.0 * math.pi * band_top_over_peak / _omega_of_wavelength(shortest_resolved_wavelength_m(hull, n_strips))


def check_sea_state(hull, hs_m, tp_s, names: tuple[str, str] = ("hs_m", "tp_s")) -> None:
    """An irregular sea's Hs (m) and Tp (s): Hs ≤ :data:`HS_MAX_M` and ≤ :data:`HEIGHT_OVER_BEAM_MAX` beams,
    Tp ≤ :data:`TP_MAX_S`, steepness ≤ :func:`sea_steepness_limit`."""
    hs_name, tp_name = names
    hs_max = min(HS_MAX_M, HEIGHT_OVER_BEAM_MAX * hull.beam_m)
    hs = check_range(hs_name, hs_m, 0.0, hs_max, low_open=True, unit=" m",
                     why=f"at most {HS_MAX_M:g} m, the largest sea measured, and {HEIGHT_OVER_BEAM_MAX:g} beams of "
                         f"{hull.name}")
    tp = check_range(tp_name, tp_s, 0.0, TP_MAX_S, low_open=True, unit=" s")
    steepness = 2.0 * math.pi * hs / (GRAVITY * tp**2)
    limit = sea_steepness_limit(tp)
    if steepness > limit:
        raise ValidityError(
            f"{hs_name} = {hs:g} is outside the valid range (0, {limit * GRAVITY * tp**2 / (2.0 * math.pi):.3g}] m "
            f"at {tp_name} = {tp:g} s: the sea's steepness 2π Hs/(g Tp²) = 1/{1.0 / steepness:.3g} is past the "
            f"breaking limit 1/{1.0 / limit:.3g} (DNV-RP-C205 §3.5.5.4)")


def check_irregular_sea(hull, n_strips: int, sea, names: tuple[str, str] = ("hs_m", "tp_s")) -> None:
    """:func:`check_sea_state` and :func:`check_wave_resolution` of an IrregularSea."""
    check_sea_state(hull, sea.hs_m, sea.peak_period_s, names)
    check_wave_resolution(hull, n_strips, sea, names[1])


def check_regular_wave(hull, n_strips: int, height_m, length_m,
                       names: tuple[str, str] = ("wave_height_m", "wavelength_m")) -> None:
    """A regular wave: H ≤ :data:`HEIGHT_OVER_BEAM_MAX` beams, H/λ < 1/7, λ resolved by the strips."""
    from .seaway import RegularWave

    h_name, l_name = names
    height = check_range(h_name, height_m, 0.0, HEIGHT_OVER_BEAM_MAX * hull.beam_m, low_open=True, unit=" m",
                         why=f"{HEIGHT_OVER_BEAM_MAX:g} beams of {hull.name}")
    length = check_range(l_name, length_m, 0.0, math.inf, low_open=True, unit=" m")
    if height / length >= SINGLE_WAVE_STEEPNESS_MAX:
        raise ValidityError(f"{l_name} = {length:g} is outside the valid range ({7.0 * height:.4g}, inf) m for "
                            f"{h_name} = {height:g} m: the steepness H/λ = {height / length:.3g} is past the "
                            "breaking limit 1/7 (Stokes)")
    check_wave_resolution(hull, n_strips, RegularWave(height, length), l_name)


def check_seaway(hull, n_strips: int, seaway) -> None:
    """The seaway of a simulation (CalmWater, RegularWave, IrregularSea or a (K, 4) component array)."""
    from .seaway import IrregularSea, RegularWave

    if isinstance(seaway, IrregularSea):
        check_irregular_sea(hull, n_strips, seaway)
    elif isinstance(seaway, RegularWave):
        check_regular_wave(hull, n_strips, seaway.height_m, seaway.length_m)


def check_substeps(duration_s: float, substep_s: float, name: str = "duration_s", *, extra_s: float = 0.0) -> int:
    """The substeps a run of ``duration_s`` (plus ``extra_s``, a transient) at ``substep_s`` needs;
    :class:`ValidityError` beyond :data:`MAX_SUBSTEPS`."""
    n = int(math.ceil((duration_s + extra_s) / substep_s))
    if n > MAX_SUBSTEPS:
        raise ValidityError(
            f"{name} = {duration_s:g} is outside the valid range (0, {MAX_SUBSTEPS * substep_s - extra_s:.4g}] s for "
            "this run: "
            f"it needs {n:.3g} substeps of {substep_s:.3g} s, more than the {MAX_SUBSTEPS:.0e} a run may take "
            "(about 15 minutes)")
    return n


def announce(what: str, n_substeps: int, file=None) -> None:
    """One line on stderr before a run of more than :data:`ANNOUNCE_SUBSTEPS` substeps (the command line)."""
    if n_substeps > ANNOUNCE_SUBSTEPS:
        seconds = n_substeps / 60_000.0
        print(f"{what}: {n_substeps:.3g} physics substeps (about {seconds:.0f} s)…", file=file or sys.stderr,
              flush=True)


# ------------------------------------------------------------------------------------------------------
# The command line's numeric options (hull-independent bounds; the hull's are checked once it is built)
# ------------------------------------------------------------------------------------------------------
DROP_HEIGHT_MAX_M = 100.0
"""A 100 m drop meets the water at 44 m/s, where the Wagner pressure exceeds the water-hammer bound ρ c V."""

_OPEN, _CLOSED = True, False
ENV_HS_RANGE_M = (0.3, 2.0)
ENV_TP_RANGE_S = (4.5, 7.5)
"""The irregular envs' sea ranges since -v1 (``PlaningEnvConfig.hs_range_m``, ``tp_range_s``): the seas the
command line's training and distillation options may choose from."""
CLI_OPTIONS = {
    # dest: (low, high, low open, high open, unit, integer, why)
    "speed": (0.0, SPEED_MAX_MPS, _OPEN, _CLOSED, " m/s", False, ""),
    "speed_length_ratio": (0.0, SPEED_LENGTH_RATIO_MAX, _OPEN, _CLOSED, " knots/√ft", False, ""),
    "strips": (*N_STRIPS_RANGE, _CLOSED, _CLOSED, "", True, "strips along the hull"),
    "throttle": (0.0, 1.0, _OPEN, _CLOSED, "", False, ""),
    "tab_deg": (0.0, 30.0, _CLOSED, _CLOSED, "°", False, "trim tabs deflect 0–30°"),
    "wave_height_over_beam": (0.0, HEIGHT_OVER_BEAM_MAX, _OPEN, _CLOSED, "", False, ""),
    "wavelength_over_length": (0.2, 50.0, _CLOSED, _CLOSED, "", False, ""),
    "hs_over_beam": (0.0, HEIGHT_OVER_BEAM_MAX, _OPEN, _CLOSED, "", False, ""),
    "hs": (0.0, HS_MAX_M, _OPEN, _CLOSED, " m", False, "the largest sea measured is about 19 m"),
    "tp": (0.0, TP_MAX_S, _OPEN, _CLOSED, " s", False, ""),
    "gamma": (1.0, 20.0, _CLOSED, _CLOSED, "", False, "JONSWAP peak enhancement"),
    "components": (*N_COMPONENTS_RANGE, _CLOSED, _CLOSED, "", True, ""),
    "duration": (0.0, 1e6, _OPEN, _CLOSED, " s", False, ""),
    "seed": (0, 2**63 - 1, _CLOSED, _CLOSED, "", True, ""),
    "seed_offset": (0, 10**9, _CLOSED, _CLOSED, "", True, ""),
    "seaway_duration": (10.0, 3600.0, _CLOSED, _CLOSED, " s", False, "per condition, model scale"),
    "severe_duration": (10.0, 3600.0, _CLOSED, _CLOSED, " s", False, "per seed, model scale"),
    "timesteps": (1, 10**9, _CLOSED, _CLOSED, "", True, ""),
    "n_envs": (1, 1024, _CLOSED, _CLOSED, "", True, ""),
    "history_s": (0.0, 10.0, _CLOSED, _CLOSED, " s", False, ""),
    "residual_scale": (0.0, 2.0, _OPEN, _CLOSED, "", False, "actions are normalised to [-1, 1]"),
    "init_log_std": (-10.0, 2.0, _CLOSED, _CLOSED, "", False, "the log of the actions' std (normalised to [-1, 1])"),
    "wave_preview": (0.0, 1000.0, _CLOSED, _CLOSED, " m", False, ""),
    "deadrise_deg": (0.0, 90.0, _OPEN, _OPEN, "°", False, ""),
    "height_m": (0.0, DROP_HEIGHT_MAX_M, _OPEN, _CLOSED, " m", False,
                 "beyond, the impact exceeds the water-hammer pressure"),
    "mass_kg_per_m": (0.0, 1e5, _OPEN, _CLOSED, " kg/m", False, ""),
    "width_m": (0.0, 100.0, _OPEN, _CLOSED, " m", False, ""),
    "buoyancy": (0.0, 1.0, _CLOSED, _CLOSED, "", False, "the buoyancy factor a_B"),
    # the drop's gauge face (its fit between keel and chine is checked against the wedge by drop_test) and the
    # irregular run's structural panel and peak-trough rejection height
    "gauge_diameter_mm": (0.0, 1000.0, _OPEN, _CLOSED, " mm", False, ""),
    "gauge_position_mm": (0.0, 1e5, _OPEN, _CLOSED, " mm", False, "from the keel along the bottom"),
    "panel_width_mm": (0.0, 1e5, _OPEN, _CLOSED, " mm", False, ""),
    "peak_rejection_g": (0.0, 100.0, _OPEN, _CLOSED, " g", False, ""),
}
"""Every numeric option of the command line (by its argparse dest) and its valid range."""
COMMAND_OPTIONS = {
    # speed-loss runs the env boat: the env's Hs and Tp ranges (Hs 0 is its calm-water row), a throttle the
    # free-running equilibrium holds, whole episodes (planing_env.speed_loss checks the averaging window).
    "speed-loss": {
        "hs": (0.0, 2.0, _CLOSED, _CLOSED, " m", False, "the env's Hs range; 0 is calm water"),
        "tp": (4.5, 7.5, _CLOSED, _CLOSED, " s", False, "the env's Tp range"),
        "throttle": (0.05, 1.0, _CLOSED, _CLOSED, "", False, ""),
        "seeds": (0, 2**31 - 1, _CLOSED, _CLOSED, "", True, ""),
        "episode_s": (10.0, 3600.0, _CLOSED, _CLOSED, " s", False, ""),
        "average_from_s": (0.0, 3599.0, _CLOSED, _CLOSED, " s", False, "and at least 1 s before the episode's end"),
    },
    # distil's rollouts: the seas the env draws from (PlaningEnvConfig's hs_range_m and tp_range_s defaults).
    "distil": {
        "hs": (*ENV_HS_RANGE_M, _CLOSED, _CLOSED, " m", False, "the env's Hs range"),
        "tp": (*ENV_TP_RANGE_S, _CLOSED, _CLOSED, " s", False, "the env's Tp range"),
    },
    "train": {
        "hs_range": (*ENV_HS_RANGE_M, _CLOSED, _CLOSED, " m", False, "the env's Hs range"),
        "tp_range": (*ENV_TP_RANGE_S, _CLOSED, _CLOSED, " s", False, "the env's Tp range"),
    },
}
"""A subcommand's own ranges for its options, over :data:`CLI_OPTIONS`'s."""


def _number_list(text: str, kind: type, what: str) -> list:
    try:
        values = [kind(v) for v in text.split(",") if v.strip()]
    except ValueError as exc:
        raise argparse.ArgumentTypeError(f"expected comma-separated {what}s, got {text!r}") from exc
    if not values:
        raise argparse.ArgumentTypeError(f"expected at least one {what}")
    return values


def float_list(text: str) -> list[float]:
    """An argparse type: comma-separated numbers (each option's range is checked by :func:`check_cli_options`)."""
    return _number_list(text, float, "number")


def int_list(text: str) -> list[int]:
    """An argparse type: comma-separated integers (ranges as for :func:`float_list`)."""
    return _number_list(text, int, "integer")


def check_cli_options(args) -> None:
    """Check every numeric option the parsed ``args`` carry against :data:`CLI_OPTIONS` (and their command's
    :data:`COMMAND_OPTIONS`) before any work."""
    table = {**CLI_OPTIONS, **COMMAND_OPTIONS.get(getattr(args, "command", None), {})}
    for dest, (low, high, low_open, high_open, unit, integer, why) in table.items():
        value = getattr(args, dest, None)
        if value is None or isinstance(value, bool):  # unset, or a flag of the same name (validate --buoyancy)
            continue
        for v in value if isinstance(value, (list, tuple)) else (value,):
            check_range("--" + dest.replace("_", "-"), v, low, high, low_open=low_open, high_open=high_open,
                        unit=unit, integer=integer, why=why)
    if len(getattr(args, "wave_preview", None) or ()) > 32:
        raise ValidityError(f"--wave-preview has {len(args.wave_preview)} distances; at most 32")


# ------------------------------------------------------------------------------------------------------
# The env's configuration
# ------------------------------------------------------------------------------------------------------
def check_env_config(config) -> None:
    """The model's ranges for a :class:`~planing_env.envs.config.PlaningEnvConfig` (after its own field checks):
    the initial speeds, and the worst corner of the active sea's ranges (highest wave, shortest period or
    wavelength)."""
    hull, strips = config.hull, config.n_strips
    for end, speed in zip(("low", "high"), config.initial_speed_range_mps):
        check_speed(hull, speed, f"initial_speed_range_mps ({end})")
    if config.sea == "irregular":
        hs, tp = config.hs_range_m[1], config.tp_range_s[0]
        check_sea_state(hull, hs, tp, ("hs_range_m (high)", "tp_range_s (low)"))
        tp_min = tp_min_for_resolution(hull, strips, 4.2)
        check_range("tp_range_s (low)", tp, tp_min, TP_MAX_S, unit=" s",
                    why=f"with n_strips = {strips} the shortest wave of the band must span two strips; more strips "
                        "resolve shorter waves")
    elif config.sea == "regular":
        check_regular_wave(hull, strips, config.wave_height_range_m[1], config.wavelength_range_m[0],
                           ("wave_height_range_m (high)", "wavelength_range_m (low)"))


# ------------------------------------------------------------------------------------------------------
# The command line's plumbing: one-line errors and warnings, announcements of long work
# ------------------------------------------------------------------------------------------------------
class OneLineParser(argparse.ArgumentParser):
    """argparse with its usage errors in one line (``planing-env rao: error: …``), exit status 2."""

    def error(self, message):
        self.exit(2, f"{self.prog}: error: {one_line(message)}\n")


def one_line(message) -> str:
    """A message on one line (a library's multi-line message, e.g. scipy's, joined)."""
    return " ".join(str(message).split())


@contextlib.contextmanager
def one_line_warnings(prefix: str):
    """Warnings inside print as ``{prefix}: warning: …`` on stderr, a ValidityWarning once (the simulation API
    repeats the command line's check)."""
    seen = set()

    def show(message, category, *_, **__):
        text = one_line(message)
        key = text.partition(": ")[2] if category is ValidityWarning else text
        if key not in seen:
            seen.add(key)
            print(f"{prefix}: warning: {text}", file=sys.stderr, flush=True)

    with warnings.catch_warnings():
        warnings.simplefilter("always", ValidityWarning)
        warnings.showwarning = show
        yield


LONG_COMMANDS = {
    "validate": "the fidelity report against Fridsma, Zarnick, Savitsky and the drop tests (minutes; --seaway "
                "adds the irregular seas)",
    "evaluate": "the controller on every sea state of the grid",
    "bench": "timing the kernel and the envs (minutes)",
    "reward-sweep": "a controller's return against its target speed in each sea (--verbose: a line per episode)",
    "curve": "every checkpoint of the runs and the baselines on one fixed grid",
}
"""Commands that always take more than a few seconds: what they do, said on stderr as they start (train has its
progress bar, compile its own message, the simulation commands :func:`announce` their substeps)."""


def preflight(args, hull, speed_mps: float, sea=None) -> None:
    """The hull-dependent checks of ``rao`` (every wave) or ``irregular`` (the sea, the empirical added
    resistance's range, the record's length and cost) before any run; announces a long run on stderr."""
    if sea is None:
        for r in args.wavelength_over_length:
            check_regular_wave(hull, args.strips, args.wave_height_over_beam * hull.beam_m, r * hull.length_m,
                               ("wave height (--wave-height-over-beam × b)",
                                f"wavelength (--wavelength-over-length {r:g} × L)"))
        announce(f"simulating {len(args.wavelength_over_length)} regular-wave runs",
                 response_substeps(hull, speed_mps, args.wavelength_over_length, n_strips=args.strips))
        return
    from .added_resistance import resolve

    check_irregular_sea(hull, args.strips, sea, ("--hs" if args.hs is not None else "Hs (--hs-over-beam × b)",
                                                 "--tp" if args.tp is not None else "Tp (fully developed)"))
    added = args.added_resistance  # the --model's unless given; 'none' turns the model's off
    if added is None and getattr(args, "model", None) is not None:
        from .models import model_version

        added = model_version(args.model).added_resistance
    resolve(None if added == "none" else added, hull, sea, towed_speed_mps=speed_mps)  # its range, before the run
    announce(f"simulating {args.duration:g} s in an irregular sea",
             irregular_run_substeps(hull, speed_mps, sea, args.duration, n_strips=args.strips, name="--duration"))


# ------------------------------------------------------------------------------------------------------
# The cost of a simulation run, known before it starts
# ------------------------------------------------------------------------------------------------------
def regular_run(hull, speed_mps: float, ratio: float, transient_cycles: int, measured_cycles: int):
    """A regular-wave response run (λ = ratio · L, head seas): its encounter period (s), the encounters before
    the measurement and its duration (s) (``simulation.regular_wave_response``)."""
    from .seaway import RegularWave

    wave = RegularWave(1e-3 * ratio * hull.length_m, ratio * hull.length_m)
    te = 2 * math.pi / (wave.omega_rad_s + wave.wavenumber_rad_m * speed_mps)
    n_before = int(math.ceil(max(transient_cycles * te, 20.0 * math.sqrt(hull.length_m / GRAVITY)) / te))
    return te, n_before, (n_before + measured_cycles + 1) * te


def response_substeps(hull, speed_mps: float, wavelengths_over_length, *, n_strips: int = 40,
                      transient_cycles: int = 25, measured_cycles: int = 20) -> int:
    """The physics substeps ``simulation.regular_wave_response`` takes (its default substeps), before running it."""
    from .equilibrium import default_substep

    total = 0
    for ratio in wavelengths_over_length:
        te, _, duration = regular_run(hull, speed_mps, ratio, transient_cycles, measured_cycles)
        total += int(math.ceil(duration / default_substep(hull, n_strips, speed_mps, te)))
    return total


def irregular_run_substeps(hull, speed_mps: float, sea, duration_s: float, *, n_strips: int = 40,
                           transient_s: float | None = None, name: str = "duration_s") -> int:
    """The physics substeps ``simulation.irregular_sea_statistics`` takes at its default substep, before running
    it; ValidityError naming ``name`` if the record is shorter than one peak encounter period or the run needs
    more than :data:`MAX_SUBSTEPS`."""
    from .equilibrium import default_substep

    wp = sea.peak_omega_rad_s
    te_peak = 2 * math.pi / (wp + wp * wp / GRAVITY * speed_mps)
    check_range(name, duration_s, te_peak, 1e6, unit=" s", why="statistics need at least one peak encounter period")
    top = sea.omega_band_rad_s[1]
    h = default_substep(hull, n_strips, speed_mps, 2 * math.pi / (top + top * top / GRAVITY * speed_mps))
    if transient_s is None:
        transient_s = 20.0 * math.sqrt(hull.length_m / GRAVITY)
    return check_substeps(duration_s, h, name, extra_s=transient_s)
