"""Empirical added resistance in irregular head seas, opt-in: Savitsky & Brown (1976) (docs/physics.md §5, §6).

The strip theory leaves the mean surge force in waves almost unchanged, and in the severe towing-tank
sea it even falls (docs/physics.md §6: −0.014 W at V/√L 4 where Savitsky & Brown's regression gives
+0.077 W; nothing sourced in the 2D+t theory fixes the sign). With the option a hull feels, in addition,
a mean force −R_AW(U) along the earth's −X through the CG, R_AW taken from the regression of

    Savitsky, D. & Brown, P. W. (1976), "Procedures for hydrodynamic evaluation of planing hulls in
    smooth and rough water", Marine Technology 13(4), 381–400,

fitted to Fridsma's (1971) towing-tank tests of prismatic hulls in irregular head seas (the form
openplaning 0.4.9 implements; written here from the formulas, in SI):

    V/√L = 2:  R_AW / (w b³) = 66·10⁻⁶ (H1/3/b + 0.5) (L/b)³ / C_Δ + 0.0043 (τ − 4)
    V/√L = 4:  R_AW / Δ      = 0.3 (H1/3/b) / (1 + 2 H1/3/b) · (1.76 − τ/6 − 2 tan³β)
    V/√L = 6:  R_AW / (w b³) = 0.158 (H1/3/b) / (1 + (H1/3/b) [0.12 β − 21 C_Δ (5.6 − L/b) + 7.5 (6 − L/b)])

with w = ρ g, C_Δ = Δ / (w b³), τ and β in degrees and V/√L in knots/√ft; between the three speeds the
quadratic through the three values (S&B fair a curve through them). τ is the calm-water running trim,
by default Savitsky's (1964) at that speed (:func:`savitsky_trim_deg`), as in S&B's procedure.

**Range.** The regression holds for L/b 3–5, β 10–30°, τ 3–7°, Δ_LT/(0.01 L_ft)³ 100–250,
H1/3/b 0.2–0.7 and V/√L 2–6 (S&B p. 395); outside it a ValueError names the parameter and the range,
except at the two ends where the physics is clear and the regression is not:

- **calm water:** below H1/3/b = 0.2 R_AW falls linearly to 0 at H1/3 = 0 (R_AW(0.2 b) · H1/3/(0.2 b); the
  V/√L 2 regression would keep a resistance in calm water). Linear is the regression's own small-height
  form at V/√L 4 and 6.
- **low speed:** below V/√L 2 R_AW falls as the square of the speed to 0 at rest
  (R_AW(V/√L 2) · (V/√L / 2)², a dynamic-pressure scaling; the quadratic through 2, 4, 6 turns negative
  below about V/√L 1.8). A boat below V/√L 2 is off the plane, outside the strip theory's range too.

Both tapers are choices, not measurements. Above H1/3/b = 0.7 the regression is not defined; the
model ``savitsky-brown-extrapolated`` (``extrapolate_wave_height=True``) evaluates its formulas up to
H1/3/b = 1.0 (the 10 m boat's Hs 2 m), where the V/√L 4 and 6 forms saturate. In the kernel the
table holds its V/√L 6 value at higher speeds, for a free hull passing through (R_AW changes slowly
there); a towing speed above V/√L 6 raises (:func:`resolve`).

The force acts through the CG along −X (S&B give no moment): towed, the motions are those without it
and the tow force grows by R_AW(U₀); free, the boat slows down. It is an empirical correlation added to
the model, with S&B's scatter of about ±25 %, not a property the strip theory predicts.
"""

from __future__ import annotations

import math
from functools import lru_cache

from .hull import Hull
from .layout import AddedResistanceTable
from .units import FOOT_M, GRAVITY

SAVITSKY_BROWN = "savitsky-brown"
SAVITSKY_BROWN_EXTRAPOLATED = "savitsky-brown-extrapolated"
MODELS = (SAVITSKY_BROWN, SAVITSKY_BROWN_EXTRAPOLATED)
"""The names the faces accept (``PlaningEnvConfig.added_resistance``, ``planing-env irregular
--added-resistance``, ``simulate(added_resistance=...)``)."""
NONE = "none"
"""``simulate(added_resistance="none")``, ``--added-resistance none``: no empirical term, whatever the model
version's (None leaves the choice to the model)."""

SAVITSKY_BROWN_RANGE = {
    "L/b": (3.0, 5.0),
    "tau_deg": (3.0, 7.0),
    "beta_deg": (10.0, 30.0),
    "H1/3/b": (0.2, 0.7),
    "V/sqrt(L)": (2.0, 6.0),
    "Delta_LT/(0.01 L_ft)^3": (100.0, 250.0),
}
"""Savitsky & Brown's (1976) range of applicability (p. 395), as openplaning 0.4.9 checks it."""

EXTRAPOLATED_MAX_WAVE_HEIGHT_OVER_BEAM = 1.0
LONG_TON_N = 2240.0 * 0.45359237 * GRAVITY  # one long ton-force (N)
# The table's speeds, as V/√L: the low-speed taper, then the regression, densest where it rises steeply
# above V/√L 2 (16 points, the kernel's RAW_TABLE_SIZE).
TABLE_SPEED_LENGTH_RATIOS = (0.0, 1.0, 1.5, 2.0, 2.2, 2.4, 2.6, 2.8, 3.0, 3.3, 3.6, 4.0, 4.5, 5.0, 5.5, 6.0)
_TOL = 1e-9


def _outside(name: str, value: float, low: float, high: float, what: str) -> ValueError:
    return ValueError(f"{name} = {value:.4g} is outside the valid range [{low:g}, {high:g}] of Savitsky & Brown's "
                      f"(1976) added-resistance regression{what}")


def range_parameters(hull: Hull, speed_mps: float | None = None, hs_m: float | None = None,
                     trim_deg: float | None = None) -> dict:
    """The quantities :data:`SAVITSKY_BROWN_RANGE` bounds, for a hull and those of the condition given."""
    length_ft = hull.length_m / FOOT_M
    values = {
        "L/b": hull.length_m / hull.beam_m,
        "beta_deg": math.degrees(hull.transom_deadrise_rad),
        "Delta_LT/(0.01 L_ft)^3": hull.displacement_N / LONG_TON_N / (0.01 * length_ft) ** 3,
    }
    if trim_deg is not None:
        values["tau_deg"] = trim_deg
    if hs_m is not None:
        values["H1/3/b"] = hs_m / hull.beam_m
    if speed_mps is not None:
        values["V/sqrt(L)"] = hull.speed_length_ratio(speed_mps)
    return values


def _check_hull(hull: Hull) -> None:
    if not isinstance(hull, Hull):
        raise ValueError(f"hull must be a planing_env.hull.Hull, got {type(hull).__name__}")
    for name, value in range_parameters(hull).items():
        low, high = SAVITSKY_BROWN_RANGE[name]
        if not (low * (1 - _TOL) <= value <= high * (1 + _TOL)):
            raise _outside(name, value, low, high, f" (hull {hull.name!r})")


def savitsky_trim_deg(hull: Hull, speed_mps: float) -> float:
    """Savitsky's (1964) calm-water running trim (degrees) of a prismatic hull, short form.

    Savitsky, D. (1964), "Hydrodynamic design of planing hulls", Marine Technology 1(1), 71–95, with all
    forces through the CG: the lift coefficient C_Lβ = Δ / (½ ρ V² b²) = C_L0 − 0.0065 β C_L0^0.6, the
    centre of pressure at the LCG, l_p / (λ b) = 0.75 − 1 / (5.21 C_V²/λ² + 2.39) with l_p = LCG (from the
    transom), and C_L0 = τ^1.1 (0.0120 λ^0.5 + 0.0055 λ^2.5 / C_V²), solved for the mean wetted length λ
    (beams) and τ. β is the transom deadrise. For the Fridsma 20° model and the 10 m boat at V/√L 2–6
    it runs 0.05–0.3° below openplaning's long form (thrust line, friction moment, Faltinsen's wetted
    lengths). Near V/√L 2, λ exceeds Savitsky's range (λ ≤ 4) and the trim is an extrapolation, as there
    in openplaning.
    """
    if not isinstance(hull, Hull):
        raise ValueError(f"hull must be a planing_env.hull.Hull, got {type(hull).__name__}")
    if not (isinstance(speed_mps, (int, float)) and math.isfinite(speed_mps) and 0.0 < speed_mps <= 100.0):
        raise ValueError(f"speed_mps = {speed_mps!r} is outside the valid range (0, 100] m/s")
    return _savitsky_trim_deg(hull, float(speed_mps))


@lru_cache(maxsize=1024)
def _savitsky_trim_deg(hull: Hull, speed_mps: float) -> float:
    from scipy.optimize import brentq

    b = hull.beam_m
    beta = math.degrees(hull.transom_deadrise_rad)
    cv2 = speed_mps**2 / (GRAVITY * b)
    cl_beta = hull.displacement_N / (0.5 * hull.water_density_kg_m3 * speed_mps**2 * b * b)
    # C_L0 − 0.0065 β C_L0^0.6 grows with C_L0 above (0.0039 β)^(1/0.4) and equals C_Lβ there.
    cl0 = brentq(lambda x: x - 0.0065 * beta * x**0.6 - cl_beta, (0.0039 * beta) ** 2.5, 10.0 * cl_beta + 10.0,
                 xtol=1e-14, rtol=1e-13)
    lcg_over_b = hull.lcg_m / b
    lam = brentq(lambda x: x * (0.75 - 1.0 / (5.21 * cv2 / (x * x) + 2.39)) - lcg_over_b, 1e-6, 1e3,
                 xtol=1e-13, rtol=1e-13)
    return float((cl0 / (0.0120 * math.sqrt(lam) + 0.0055 * lam**2.5 / cv2)) ** (1.0 / 1.1))


def _regression_N(hull: Hull, speed_length_ratio: float, h: float, tau_deg: float) -> float:
    """The regression at V/√L in [2, 6], H1/3/b = h and trim τ (N): the quadratic through 2, 4 and 6."""
    weight = hull.displacement_N
    wb3 = hull.water_density_kg_m3 * GRAVITY * hull.beam_m**3
    c_delta = weight / wb3
    lb = hull.length_m / hull.beam_m
    beta = math.degrees(hull.transom_deadrise_rad)
    r2 = wb3 * (66e-6 * (h + 0.5) * lb**3 / c_delta + 0.0043 * (tau_deg - 4.0))
    r4 = weight * 0.3 * h / (1.0 + 2.0 * h) * (1.76 - tau_deg / 6.0 - 2.0 * math.tan(hull.transom_deadrise_rad) ** 3)
    r6 = wb3 * 0.158 * h / (1.0 + h * (0.12 * beta - 21.0 * c_delta * (5.6 - lb) + 7.5 * (6.0 - lb)))
    x = speed_length_ratio
    return (r2 * (x - 4.0) * (x - 6.0) / 8.0 - r4 * (x - 2.0) * (x - 6.0) / 4.0
            + r6 * (x - 2.0) * (x - 4.0) / 8.0)


def savitsky_brown(hull: Hull, speed_mps: float, hs_m: float, *, trim_deg: float | None = None,
                   extrapolate_wave_height: bool = False) -> float:
    """Savitsky & Brown's (1976) mean added resistance in irregular head seas (N) at a speed and H1/3.

    The regression of the module docstring, with its range checked: a ValueError names any parameter
    outside it (hull: L/b, β, displacement; V/√L above 6; H1/3/b above 0.7, or 1.0 with
    ``extrapolate_wave_height``; τ outside 3–7°), except the tapers to 0 in calm water (H1/3/b < 0.2) and
    at low speed (V/√L < 2). ``trim_deg``: the calm-water trim the regression takes; None (default)
    Savitsky's at the speed (:func:`savitsky_trim_deg`; at V/√L 2 below it), as S&B's procedure does.
    """
    _check_hull(hull)
    for name, value in (("speed_mps", speed_mps), ("hs_m", hs_m)):
        if isinstance(value, bool) or not isinstance(value, (int, float)) or not (math.isfinite(value) and value >= 0):
            raise ValueError(f"{name} = {value!r} must be a finite number >= 0")
    x = hull.speed_length_ratio(speed_mps)
    h = hs_m / hull.beam_m
    x_high = SAVITSKY_BROWN_RANGE["V/sqrt(L)"][1]
    if x > x_high * (1 + _TOL):
        raise _outside("V/sqrt(L)", x, 0.0, x_high, " (knots/√ft; below 2 tapered to 0 at rest)")
    h_low, h_high = SAVITSKY_BROWN_RANGE["H1/3/b"]
    top = EXTRAPOLATED_MAX_WAVE_HEIGHT_OVER_BEAM if extrapolate_wave_height else h_high
    if h > top * (1 + _TOL):
        hint = "" if extrapolate_wave_height else (
            f"; the model {SAVITSKY_BROWN_EXTRAPOLATED!r} (extrapolate_wave_height=True) evaluates its formulas up to "
            f"{EXTRAPOLATED_MAX_WAVE_HEIGHT_OVER_BEAM:g}")
        raise _outside("H1/3/b", h, 0.0, top, f" (H1/3 = {hs_m:g} m, beam {hull.beam_m:g} m; below {h_low:g} "
                       f"tapered to 0 in calm water{hint})")
    x_low = SAVITSKY_BROWN_RANGE["V/sqrt(L)"][0]
    x_eval = max(x, x_low)
    if trim_deg is None:
        trim_deg = savitsky_trim_deg(hull, speed_mps if x >= x_low else hull.speed_from_speed_length_ratio(x_low))
        source = f" (Savitsky's calm-water trim at V/sqrt(L) {x_eval:.3g}; give trim_deg to use another)"
    else:
        source = ""
    t_low, t_high = SAVITSKY_BROWN_RANGE["tau_deg"]
    if isinstance(trim_deg, bool) or not isinstance(trim_deg, (int, float)) or not (
            math.isfinite(trim_deg) and t_low * (1 - _TOL) <= trim_deg <= t_high * (1 + _TOL)):
        raise _outside("tau_deg", float(trim_deg) if isinstance(trim_deg, (int, float)) else math.nan, t_low, t_high,
                       source)
    if speed_mps == 0.0 or hs_m == 0.0:
        return 0.0
    h_eval = max(h, h_low)
    r = _regression_N(hull, x_eval, h_eval, float(trim_deg))
    return float(r * (x / x_eval) ** 2 * (h / h_eval))


def savitsky_brown_table(hull: Hull, hs_m: float, *, extrapolate_wave_height: bool = False,
                         trim_deg: float | None = None) -> AddedResistanceTable:
    """The kernel's table of :func:`savitsky_brown` for a hull in a sea of H1/3 ``hs_m``: 16 speeds from
    rest to V/√L 6 (:data:`TABLE_SPEED_LENGTH_RATIOS`: the low-speed taper, then the regression), each at
    Savitsky's trim at its speed (or at ``trim_deg`` throughout). Linear interpolation between the
    points stays within 1.5 % of the largest value of the regression over V/√L 2–6 for the Fridsma 20°
    model and the 10 m boat (measured; a test checks 2 %)."""
    speeds = [hull.speed_from_speed_length_ratio(x) if x > 0 else 0.0 for x in TABLE_SPEED_LENGTH_RATIOS]
    # (the top point is V/√L 6 exactly; rounding in the unit conversion must not push it past the range)
    speeds[-1] = min(speeds[-1], hull.speed_from_speed_length_ratio(TABLE_SPEED_LENGTH_RATIOS[-1]))
    forces = [savitsky_brown(hull, u, hs_m, trim_deg=trim_deg, extrapolate_wave_height=extrapolate_wave_height)
              for u in speeds]
    label = (f"Savitsky & Brown (1976), H1/3 = {hs_m:g} m"
             + (" (extrapolated above 0.7 b)" if extrapolate_wave_height else ""))
    return AddedResistanceTable(tuple(speeds), tuple(forces), label)


def check_model(name) -> str | None:
    """``name`` if it is one of :data:`MODELS` or None, else ValueError."""
    if name is not None and name not in MODELS:
        raise ValueError(f"added_resistance = {name!r} is not valid; choose None or one of {MODELS}")
    return name


def model_table(name: str | None, hull: Hull, hs_m: float) -> AddedResistanceTable | None:
    """The table of the model ``name`` (:data:`MODELS`) for a hull in a sea of H1/3 ``hs_m``; None for no model."""
    if check_model(name) is None:
        return None
    return savitsky_brown_table(hull, hs_m, extrapolate_wave_height=name == SAVITSKY_BROWN_EXTRAPOLATED)


def resolve(added_resistance, hull: Hull, seaway, towed_speed_mps: float | None = None) -> AddedResistanceTable | None:
    """What ``simulate(added_resistance=...)`` packs: None or :data:`NONE` (off); an
    :class:`AddedResistanceTable` as given; or a model name of :data:`MODELS`, made into the table for the
    seaway's H1/3 (an ``IrregularSea``; in calm water none). S&B's is an irregular-sea regression: a
    regular wave or a component array with a model name raises ValueError (give a table instead). A
    towing speed (``towed_speed_mps``) is checked against the regression's range too: the kernel would
    hold the V/√L 6 value above it, which is fine for a free hull passing through but not for a speed the
    user prescribes."""
    if added_resistance is None or added_resistance == NONE:
        return None
    if isinstance(added_resistance, AddedResistanceTable):
        return added_resistance
    if not isinstance(added_resistance, str):
        raise ValueError(f"added_resistance must be None, {NONE!r}, an AddedResistanceTable or one of {MODELS}, "
                         f"got {added_resistance!r}")
    check_model(added_resistance)
    from .seaway import CalmWater, IrregularSea

    if seaway is None or isinstance(seaway, CalmWater):
        return None
    if not isinstance(seaway, IrregularSea):
        raise ValueError(f"added_resistance = {added_resistance!r} is Savitsky & Brown's regression for irregular "
                         f"seas (H1/3): give an IrregularSea, or an AddedResistanceTable for {type(seaway).__name__}")
    extrapolate = added_resistance == SAVITSKY_BROWN_EXTRAPOLATED
    if towed_speed_mps is not None:
        savitsky_brown(hull, towed_speed_mps, seaway.hs_m, extrapolate_wave_height=extrapolate)
    return savitsky_brown_table(hull, seaway.hs_m, extrapolate_wave_height=extrapolate)


__all__ = ["MODELS", "NONE", "SAVITSKY_BROWN", "SAVITSKY_BROWN_EXTRAPOLATED", "SAVITSKY_BROWN_RANGE",
           "AddedResistanceTable", "check_model", "model_table", "range_parameters", "resolve", "savitsky_brown",
           "savitsky_brown_table", "savitsky_trim_deg"]
