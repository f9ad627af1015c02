"""Actuators: throttle → thrust, trim tabs and drive trim, with first-order lag and rate limits.

The agent (or a controller) commands throttle ∈ [0, 1], a tab deflection ∈ [0, δ_max] and a drive trim
∈ [ε_min, ε_max]. Commands outside these hardware ranges are **clipped to them** (that is what the
hardware does; it is not an error). Each actuator's position is part of the integrated state and
follows its command with a first-order lag of time constant τ, never faster than its rate limit:

    a_{n+1} = a_n + clip((c − a_n)(1 − e^{−h/τ}), −r h, r h)

applied exactly once per physics substep h (a zero-order hold across the RK4 stages), which is the
exact solution of the lag for any τ ≥ 0 and keeps a stiff (fast) actuator stable.

Forces (docs/physics.md §5):

- Thrust T = throttle · T_max(U) along a line at ε = ε_0 + drive trim to the keel, applied at the
  hull's thrust point. T_max(U) = T_0 + T_1 U + T_2 U² (clipped at ≥ 0) is the full-throttle thrust
  curve of a stated propulsor (:meth:`Propulsor.from_power`).
- Trim tabs (flaps) at the transom, Savitsky & Brown (1976), as in ``openplaning``: lift
  ΔL = 0.046 L_f δ σ b ½ρU² (δ in degrees), drag 0.0052 ΔL (τ + δ) (degrees), lift centred
  0.6 b + L_f (1 − σ) forward of the transom; applied only while the transom is wet.

**The actuator table** (:data:`ACTUATOR_TABLE`, after Fossen's ``fin``: an actuator owns its state, lag and
force). One row per actuator gives it one state slot (after the six rigid-body states), one command slot,
one parameter row of ``N_ACT_FIELDS`` floats (range, lag, rate, kind, kind-specific constants), its force
function (its kind: one per distinct function, dispatched by :func:`actuator_forces`, built from the table),
its observation channel and whether the env's trim action may drive it. The kernel loops the lag step over
the table; the force model calls each row's force function; every command is a vector of one entry per row
(:func:`command_vector`; the solvers' ``throttle=``, ``tab_rad=``, ``drive_trim_rad=`` fill it by name); the
env maps its action to the table through one function
(:func:`planing_env.envs.actions.commands_from_action`); :func:`froude_scaled` scales every ``Actuators``
field by the scaling each field declares. A new actuator is, in this file: its fields on :class:`Actuators`
(with their scaling and checks), a row builder, a force function and one :class:`ActuatorRow`; or, without
editing the package, an extension module named in ``$PLANING_ENV_EXTENSIONS`` that registers the row
(:func:`register_actuator`; tests/test_extensions.py adds a fourth, an interceptor, that way).

Interceptors are not modelled yet: issue 13 asks for a lift/drag/moment model sourced from published
experiments or CFD and validated against them; the sources located so far (Deng et al. 2022, J. Mar. Sci.
Eng. 10(2):211, captive-model lift vs interceptor height; Karimi et al. 2013, Polish Maritime Research
20(2):21–29, resistance only) were available as abstracts only, without data points to fit or check.
"""

from __future__ import annotations

import math
import numbers
from collections.abc import Callable
from dataclasses import dataclass, field, fields

import numpy as np

from ._compile import check_registration, jit, run_extension_hooks

# How a parameter scales under Froude scaling by a length ratio λ (force ∝ ρ λ³, time ∝ √λ); each is the
# sequence of operations froude_scaled has always applied, so the scaled numbers are unchanged.
SCALE_RULES: dict[str, Callable] = {
    "angle": lambda v, s: v,  # angles and ratios
    "length": lambda v, s: v * s["length"],
    "time": lambda v, s: v * s["time"],
    "rate": lambda v, s: v / s["time"],  # per unit time
    "force": lambda v, s: v * s["force"],
    "force_per_speed": lambda v, s: v * s["force"] / s["time"],  # N/(m/s): force / (length / time)
    "force_per_speed2": lambda v, s: v * s["force"] / s["length"],  # N/(m/s)²
}


def _check(name, value, low, high):
    ok = isinstance(value, numbers.Real) and not isinstance(value, bool)
    if not (ok and math.isfinite(value) and low <= value <= high):
        raise ValueError(f"{name} = {value!r} is outside the valid range [{low:g}, {high:g}]")


@dataclass(frozen=True)
class Propulsor:
    """Full-throttle thrust against speed, T_max(U) = T_0 + T_1 U + T_2 U² (N, U in m/s), ≥ 0.

    ``propeller_diameter_m`` > 0 lets the thrust fade as the propeller leaves the water (shaft depth
    at the hull's thrust point below the local surface; :func:`planing_env.actuators.propeller_immersion_factor`);
    0 keeps the thrust whatever the immersion (a towing line, or planing-env 0.1.0).
    """

    thrust_0_N: float = field(default=0.0, metadata={"scale": "force"})
    thrust_1_N_per_mps: float = field(default=0.0, metadata={"scale": "force_per_speed"})
    thrust_2_N_per_mps2: float = field(default=0.0, metadata={"scale": "force_per_speed2"})
    description: str = "none"
    propeller_diameter_m: float = field(default=0.0, metadata={"scale": "length"})

    def __post_init__(self):
        _check("thrust_0_N", self.thrust_0_N, 0.0, 1e8)
        _check("thrust_1_N_per_mps", self.thrust_1_N_per_mps, -1e8, 1e8)
        _check("thrust_2_N_per_mps2", self.thrust_2_N_per_mps2, -1e8, 1e8)
        _check("propeller_diameter_m", self.propeller_diameter_m, 0.0, 20.0)

    @classmethod
    def from_power(
        cls, *, power_W: float, propulsive_efficiency: float, design_speed_mps: float, bollard_thrust_N: float,
        propeller_diameter_m: float = 0.0,
    ) -> Propulsor:
        """Fit the quadratic to a propulsor of delivered power P and efficiency η at speed U_d.

        Three conditions: T(0) = bollard thrust; T(U_d) = η P / U_d; and, at U_d, the slope of the
        constant-power curve, dT/dU = −η P / U_d². Then T_2 = (T_b − 2T_d)/U_d², T_1 = (3T_d − 2T_b)/U_d.
        """
        _check("power_W", power_W, 0.0, 1e9)
        _check("propulsive_efficiency", propulsive_efficiency, 0.05, 0.9)
        _check("design_speed_mps", design_speed_mps, 0.5, 100.0)
        _check("bollard_thrust_N", bollard_thrust_N, 0.0, 1e8)
        thrust_design = propulsive_efficiency * power_W / design_speed_mps
        t2 = (bollard_thrust_N - 2.0 * thrust_design) / design_speed_mps**2
        t1 = (3.0 * thrust_design - 2.0 * bollard_thrust_N) / design_speed_mps
        return cls(
            bollard_thrust_N,
            t1,
            t2,
            description=(
                f"P = {power_W / 1e3:.0f} kW, η = {propulsive_efficiency:.2f} at {design_speed_mps:.1f} m/s, "
                f"bollard {bollard_thrust_N / 1e3:.1f} kN"
            ),
            propeller_diameter_m=propeller_diameter_m,
        )

    @classmethod
    def constant(cls, thrust_N: float) -> Propulsor:
        """A thrust independent of speed (a towing line, or a test)."""
        return cls(thrust_N, 0.0, 0.0, description=f"constant {thrust_N:g} N")

    def max_thrust(self, speed_mps: float) -> float:
        u = speed_mps
        return max(self.thrust_0_N + self.thrust_1_N_per_mps * u + self.thrust_2_N_per_mps2 * u * u, 0.0)


@dataclass(frozen=True)
class Actuators:
    """Actuator hardware: propulsor, throttle, trim tabs, drive trim (SI, radians).

    Attributes:
        propulsor: the full-throttle thrust curve.
        throttle_time_constant_s, throttle_rate_per_s: lag τ (s) and rate limit (1/s) of the throttle.
        tab_chord_m: flap chord L_f (m); 0 for no tabs.
        tab_span_ratio: σ, total tab span / beam.
        tab_max_rad: δ_max (rad); Savitsky & Brown's formulas hold for 0–15°.
        tab_time_constant_s, tab_rate_rad_s: lag (s) and rate limit (rad/s) of the tabs.
        drive_min_rad, drive_max_rad: range of the drive trim added to the nominal thrust angle (rad).
        drive_time_constant_s, drive_rate_rad_s: lag (s) and rate limit (rad/s) of the drive trim.
        trim_device: which device the env's trim action drives, "tab" or "drive".
    """

    propulsor: Propulsor = field(default_factory=Propulsor, metadata={"scale": "propulsor"})
    throttle_time_constant_s: float = field(default=0.5, metadata={"scale": "time"})
    throttle_rate_per_s: float = field(default=0.5, metadata={"scale": "rate"})
    tab_chord_m: float = field(default=0.0, metadata={"scale": "length"})
    tab_span_ratio: float = field(default=0.0, metadata={"scale": "angle"})
    tab_max_rad: float = field(default=math.radians(15.0), metadata={"scale": "angle"})
    tab_time_constant_s: float = field(default=0.1, metadata={"scale": "time"})
    tab_rate_rad_s: float = field(default=math.radians(4.0), metadata={"scale": "rate"})
    drive_min_rad: float = field(default=math.radians(-5.0), metadata={"scale": "angle"})
    drive_max_rad: float = field(default=math.radians(5.0), metadata={"scale": "angle"})
    drive_time_constant_s: float = field(default=0.2, metadata={"scale": "time"})
    drive_rate_rad_s: float = field(default=math.radians(2.0), metadata={"scale": "rate"})
    trim_device: str = "tab"

    def __post_init__(self):
        _check("throttle_time_constant_s", self.throttle_time_constant_s, 0.0, 60.0)
        _check("throttle_rate_per_s", self.throttle_rate_per_s, 1e-3, 1e6)
        _check("tab_chord_m", self.tab_chord_m, 0.0, 10.0)
        _check("tab_span_ratio", self.tab_span_ratio, 0.0, 1.0)
        _check("tab_max_rad", self.tab_max_rad, 0.0, math.radians(30.0))
        _check("tab_time_constant_s", self.tab_time_constant_s, 0.0, 60.0)
        _check("tab_rate_rad_s", self.tab_rate_rad_s, 1e-4, 1e3)
        _check("drive_min_rad", self.drive_min_rad, -math.radians(20.0), 0.0)
        _check("drive_max_rad", self.drive_max_rad, 0.0, math.radians(20.0))
        _check("drive_time_constant_s", self.drive_time_constant_s, 0.0, 60.0)
        _check("drive_rate_rad_s", self.drive_rate_rad_s, 1e-4, 1e3)
        if self.trim_device not in TRIM_DEVICES:
            raise ValueError(f"trim_device = {self.trim_device!r} is not valid; choose one of {TRIM_DEVICES}")
        if self.tab_chord_m > 0.0 and self.tab_span_ratio <= 0.0:
            raise ValueError("tab_span_ratio must be in (0, 1] when tab_chord_m > 0")

    @property
    def has_tabs(self) -> bool:
        return self.tab_chord_m > 0.0 and self.tab_span_ratio > 0.0


def patrol_10m_actuators(trim_device: str = "tab", *, propeller_emergence: bool = True) -> Actuators:
    """Hardware of the 10 m boat: twin stern drives of 150 kW each and hydraulic trim tabs.

    Propulsor: 300 kW delivered, propulsive efficiency 0.55 at 40 kn (20.6 m/s), bollard thrust 13 kN,
    giving about 9.8 kN at 30 kn; propellers of 0.37 m (14.5 in, the size of a 150 kW stern drive's),
    whose thrust fades as they leave the water (``propeller_emergence=False``: planing-env 0.1.0's
    thrust, whatever the immersion). Tabs: 0.30 m chord spanning 80% of the beam, 0–15°, 4°/s (typical
    electro-hydraulic tabs move 3–5°/s). Drive trim ±5° at 2°/s. Throttle lag 0.5 s, 0.5 per second.
    """
    return Actuators(
        propulsor=Propulsor.from_power(
            power_W=300e3, propulsive_efficiency=0.55, design_speed_mps=20.6, bollard_thrust_N=13e3,
            propeller_diameter_m=0.37 if propeller_emergence else 0.0,
        ),
        tab_chord_m=0.30,
        tab_span_ratio=0.8,
        trim_device=trim_device,
    )


@jit(inline="always")
def lag_gain(time_constant, dt):
    """Share of the remaining error a first-order lag of τ closes in dt: 1 − e^{−dt/τ} (1 for τ = 0)."""
    if time_constant > 0.0:
        return 1.0 - math.exp(-dt / time_constant)
    return 1.0


@jit(inline="always")
def lag_step_gain(position, command, low, high, gain, rate, dt):
    """One lag step with a precomputed :func:`lag_gain` (the kernel computes it once per control step)."""
    if math.isnan(command):
        command = position
    if command < low:
        command = low
    elif command > high:
        command = high
    move = (command - position) * gain
    limit = rate * dt
    if move > limit:
        move = limit
    elif move < -limit:
        move = -limit
    return position + move


@jit(inline="always")
def lag_step(position, command, low, high, time_constant, rate, dt):
    """One exact first-order-lag step with a rate limit; the command is clipped to [low, high].

    A NaN command holds the actuator where it is (the faces reject NaN actions before this).
    """
    return lag_step_gain(position, command, low, high, lag_gain(time_constant, dt), rate, dt)


@jit(inline="always")
def flap_forces(speed_along, deflection_rad, trim_rad, chord, span_ratio, beam, rho):
    """Savitsky & Brown (1976) flap lift (N, normal to the keel) and drag (N, along it)."""
    if deflection_rad <= 0.0 or chord <= 0.0:
        return 0.0, 0.0
    deflection_deg = math.degrees(deflection_rad)
    lift = 0.046 * chord * deflection_deg * span_ratio * beam * 0.5 * rho * speed_along * abs(speed_along)
    drag = 0.0052 * lift * (math.degrees(trim_rad) + deflection_deg)
    return lift, drag


# ==================================================================================================
# The actuator table
# ==================================================================================================
# Fields of an actuator's parameter row: hardware range [low, high], lag τ (s), rate limit (1/s), kind,
# and up to AF_N_CONST constants of its kind.
AF_LOW, AF_HIGH, AF_TAU, AF_RATE, AF_KIND = range(5)
AF_CONST = 5
AF_N_CONST = 8
N_ACT_FIELDS = AF_CONST + AF_N_CONST

RIGID_PITCH = 2  # layout.S_PITCH (the layout asserts it): the force functions read the trim from y
# Constants of a thrust row: T_0, T_1, T_2 (Propulsor), propeller radius, thrust line ε_0, the thrust point
# ξ, ζ relative to the CG (hull), and the state offset from the throttle to the actuator whose position
# tilts the thrust line (the drive; 0: none). A tab row: chord, span ratio, lift centre ξ (from the CG).
K_T0, K_T1, K_T2, K_PROP_RADIUS, K_THRUST_EPS0, K_THRUST_XI, K_THRUST_ZETA, K_THRUST_TILT = range(AF_CONST,
                                                                                              AF_CONST + 8)
K_TAB_CHORD, K_TAB_SPAN, K_TAB_XI = range(AF_CONST, AF_CONST + 3)


# A row builder returns (low, high, τ, rate, *constants of its kind); actuator_rows adds the kind.
def _throttle_row(a: Actuators, hull) -> tuple:
    p = a.propulsor
    tilt = ACTUATOR_NAMES.index("drive") - ACTUATOR_NAMES.index("throttle")
    return (0.0, 1.0, a.throttle_time_constant_s, a.throttle_rate_per_s,
            p.thrust_0_N, p.thrust_1_N_per_mps, p.thrust_2_N_per_mps2, 0.5 * p.propeller_diameter_m,
            hull.thrust_angle_rad, hull.thrust_x_m - hull.lcg_m, hull.vcg_m - hull.thrust_z_m, tilt)


def _tab_row(a: Actuators, hull) -> tuple:
    # Savitsky & Brown: the flap's lift is centred 0.6 b + L_f (1 − σ) forward of the transom.
    xi = 0.6 * hull.beam_m + a.tab_chord_m * (1.0 - a.tab_span_ratio) - hull.lcg_m
    return (0.0, a.tab_max_rad if a.has_tabs else 0.0, a.tab_time_constant_s, a.tab_rate_rad_s,
            a.tab_chord_m, a.tab_span_ratio, xi)


def _drive_row(a: Actuators, hull) -> tuple:
    return (a.drive_min_rad, a.drive_max_rad, a.drive_time_constant_s, a.drive_rate_rad_s)


# --- force functions, one per kind ----------------------------------------------------------------
# Fixed signature: (y, slot, params, row, transom_depth, keel_zeta_transom, u_along, c, beam, rho, f_xi,
# f_zeta, f3) → (f_xi, f_zeta, f3, output_a, output_b). y[slot] is the actuator's own position; row is the
# first parameter index of its row; f_xi (forward) and f_zeta (down, normal to the keel) are the body-frame
# force sums, f3 the pitch moment about the CG (bow-up), each added to in place of the sum.
@jit(inline="always")
def propeller_immersion_factor(depth_over_radius):
    """Thrust left to a propeller whose shaft is ``depth_over_radius`` radii below the surface.

    The ventilation/emergence thrust-loss form attributed to Minsaas et al. (1983), as it is widely
    quoted (we have not read the original): β = 1 − 0.675 (1 − 0.769 h/R)^1.258 for h/R < 1.3, 1 deeper;
    clamped at 0 where it would go negative (h/R below about −0.48, the disc nearly out of the water).
    """
    if depth_over_radius >= 1.3:
        return 1.0
    base = 1.0 - 0.769 * depth_over_radius
    factor = 1.0 - 0.675 * math.pow(base, 1.258)
    return factor if factor > 0.0 else 0.0


@jit(inline="always")
def thrust_forces(y, slot, params, row, transom_depth, keel_zeta_transom, u_along, c, beam, rho, f_xi, f_zeta, f3):
    """Thrust (N) along the thrust line at ε = ε₀ + drive trim (the actuator ``K_THRUST_TILT`` slots on tilts
    it): throttle × T_max(U) (:class:`Propulsor`), faded as the propeller leaves the water (shaft depth
    below the surface at the transom; :func:`propeller_immersion_factor`). Outputs: thrust (N), immersion
    factor."""
    thrust_max = params[row + K_T0] + params[row + K_T1] * u_along + params[row + K_T2] * u_along * u_along
    if thrust_max < 0.0:
        thrust_max = 0.0
    thrust = y[slot] * thrust_max
    eps = params[row + K_THRUST_EPS0]
    tilt = int(params[row + K_THRUST_TILT])
    if tilt != 0:
        eps = eps + y[slot + tilt]
    se = math.sin(eps)
    ce = math.cos(eps)
    immersion = 1.0
    radius = params[row + K_PROP_RADIUS]
    if radius > 0.0:
        shaft_depth = (transom_depth + params[row + K_THRUST_ZETA] - keel_zeta_transom) * c
        immersion = propeller_immersion_factor(shaft_depth / radius)
        thrust *= immersion
    f_xi = f_xi + thrust * ce
    f_zeta = f_zeta - thrust * se
    f3 = f3 + thrust * (params[row + K_THRUST_XI] * se + params[row + K_THRUST_ZETA] * ce)
    return f_xi, f_zeta, f3, thrust, immersion


@jit(inline="always")
def tab_forces(y, slot, params, row, transom_depth, keel_zeta_transom, u_along, c, beam, rho, f_xi, f_zeta, f3):
    """Trim-tab lift (N, normal to the keel, at the lift centre) and drag (N, along it, at the keel of the
    transom), Savitsky & Brown (1976) (:func:`flap_forces`), only while the transom is wet. Outputs: lift,
    drag (N)."""
    lift = 0.0
    drag = 0.0
    if transom_depth > 0.0:
        pitch = y[RIGID_PITCH]
        lift, drag = flap_forces(u_along, y[slot], pitch, params[row + K_TAB_CHORD], params[row + K_TAB_SPAN],
                                 beam, rho)
    f_xi = f_xi - drag
    f_zeta = f_zeta - lift
    f3 = f3 + lift * params[row + K_TAB_XI]
    f3 = f3 - drag * keel_zeta_transom
    return f_xi, f_zeta, f3, lift, drag


@jit(inline="always")
def drive_forces(y, slot, params, row, transom_depth, keel_zeta_transom, u_along, c, beam, rho, f_xi, f_zeta, f3):
    """Drive trim: no force of its own; it tilts the thrust line (:func:`thrust_forces`)."""
    return f_xi, f_zeta, f3, 0.0, 0.0


@dataclass(frozen=True)
class ActuatorRow:
    """One actuator of the table: everything of it the package derives (state and command slots, parameter
    row, force, observation channel, env action).

    Attributes:
        name: its name (the env's ``trim_device`` names it).
        state_name: name of its state slot (``layout.STATE_NAMES``), of its observation channel and of its
            keyword in the solvers' command conveniences (``throttle=``, ``tab_rad=``).
        row: ``row(actuators, hull)`` → (low, high, τ, rate, *constants of its kind); missing constants
            are 0.
        force: its kind's force function (the fixed signature above, compiled ``inline="always"``); rows
            sharing one function are one kind.
        outputs: names of the two diagnostics its force function returns ("" for none); names already
            in the layout's core lists keep their place, new ones are appended to EVAL/DIAG names.
        trim: the env's trim action may drive it.
        hint: what fitting it takes (the error when it is asked to trim but not fitted).
        label, unit, low_text, high_text: its observation channel's row in the env docstring.
    """

    name: str
    state_name: str
    row: Callable
    force: Callable
    outputs: tuple = ("", "")
    trim: bool = False
    hint: str = ""
    label: str = ""
    unit: str = "–"
    low_text: str = "low"
    high_text: str = "high"


ACTUATOR_TABLE: tuple[ActuatorRow, ...] = (
    ActuatorRow("throttle", "throttle", _throttle_row, thrust_forces, ("thrust_N", "propeller_immersion"),
                label="throttle position", low_text="0", high_text="1"),
    ActuatorRow("tab", "tab_rad", _tab_row, tab_forces, ("tab_lift_N", "tab_drag_N"), trim=True,
                hint="actuators with trim tabs (tab_chord_m > 0)", label="tab deflection", unit="rad",
                low_text="0", high_text="δ_max"),
    ActuatorRow("drive", "drive_trim_rad", _drive_row, drive_forces, trim=True, label="drive trim", unit="rad",
                low_text="ε_min", high_text="ε_max"),
)


def register_actuator(row: ActuatorRow) -> None:
    """Append an actuator to the table: the public way to add one without editing this file.

    The table is read once, when the package's compiled layout is built, so a registration runs from an
    extension module named in ``$PLANING_ENV_EXTENSIONS`` (comma-separated module names), whose
    ``register_actuators(register)`` this module calls with this function before it freezes the table;
    the extension's source is part of the kernel cache's key (:mod:`planing_env._compile`). Afterwards
    (the table frozen), a registration raises RuntimeError.
    """
    global ACTUATOR_TABLE
    check_registration(row, ActuatorRow, [r.name for r in ACTUATOR_TABLE], frozen=_frozen, param="row",
                       noun="actuator", table="actuator", hook_name="register_actuators")
    ACTUATOR_TABLE = (*ACTUATOR_TABLE, row)


_frozen = False
run_extension_hooks("register_actuators", register_actuator)
_frozen = True

N_ACTUATORS = len(ACTUATOR_TABLE)
ACTUATOR_NAMES = tuple(r.name for r in ACTUATOR_TABLE)
A_THROTTLE, A_TAB, A_DRIVE = (ACTUATOR_NAMES.index(n) for n in ("throttle", "tab", "drive"))
TRIM_DEVICES = tuple(r.name for r in ACTUATOR_TABLE if r.trim)
COMMAND_NAMES = tuple(r.state_name for r in ACTUATOR_TABLE)  # the solvers' command keywords
# Kinds: one per distinct force function, in the table's order (thrust 0, tab 1, drive 2).
FORCE_FUNCTIONS = tuple(dict.fromkeys(r.force for r in ACTUATOR_TABLE))
ACTUATOR_KINDS = tuple(FORCE_FUNCTIONS.index(r.force) for r in ACTUATOR_TABLE)
NO_ACTUATORS = Actuators()


def actuator_rows(actuators: Actuators, hull) -> np.ndarray:
    """The table's parameter rows for this hardware on this hull, (N_ACTUATORS, N_ACT_FIELDS)."""
    rows = np.zeros((N_ACTUATORS, N_ACT_FIELDS))
    for k, r in enumerate(ACTUATOR_TABLE):
        values = r.row(actuators, hull)
        if len(values) > N_ACT_FIELDS - 1:
            raise ValueError(f"actuator {r.name!r}: its row has {len(values) - 4} constants, at most {AF_N_CONST}")
        rows[k, :AF_KIND] = values[:AF_KIND]
        rows[k, AF_KIND] = ACTUATOR_KINDS[k]
        rows[k, AF_CONST : AF_CONST + len(values) - AF_KIND] = values[AF_KIND:]
    return rows


def command_vector(command=None, **named) -> np.ndarray:
    """A command per actuator of the table (the kernel's command row), N_ACTUATORS floats.

    ``command``: a full vector (table order), or None for every actuator at rest (0); ``named``: commands
    by the actuators' state names (``throttle=``, ``tab_rad=``, ``drive_trim_rad=`` …), which replace the
    vector's entries.
    """
    vector = np.zeros(N_ACTUATORS) if command is None else np.array(command, dtype=float)
    if vector.shape != (N_ACTUATORS,):
        raise ValueError(f"command must have one entry per actuator {COMMAND_NAMES}, got {command!r}")
    for name, value in named.items():
        if name not in COMMAND_NAMES:
            raise ValueError(f"{name!r} is no actuator command; valid: {COMMAND_NAMES}")
        vector[COMMAND_NAMES.index(name)] = value
    return vector


def check_commands(actuators: Actuators, hull, command, skip=()) -> None:
    """Raise ValueError unless every command (but those of the actuators named in ``skip``) lies in its
    actuator's hardware range on this hull."""
    rows = actuator_rows(actuators, hull)
    for k, r in enumerate(ACTUATOR_TABLE):
        if r.name in skip:
            continue
        low, high = rows[k, AF_LOW], rows[k, AF_HIGH]
        if not (low <= command[k] <= high):
            raise ValueError(f"{r.state_name} = {command[k]!r} is outside the hardware range [{low:g}, {high:g}]")


def check_trim_device(actuators: Actuators, hull, trim_device: str) -> None:
    """Raise ValueError unless ``trim_device`` names a trim actuator that this hardware has fitted."""
    if trim_device not in TRIM_DEVICES:
        choices = " or ".join(repr(n) for n in TRIM_DEVICES)
        raise ValueError(f"trim_device = {trim_device!r} is not valid; choose {choices}")
    k = ACTUATOR_NAMES.index(trim_device)
    row = actuator_rows(actuators, hull)[k]
    if not row[AF_HIGH] > row[AF_LOW]:
        raise ValueError(f"trim_device = {trim_device!r} needs {ACTUATOR_TABLE[k].hint or 'that device fitted'}")


def _dispatch_level(kind, force, rest):
    @jit(inline="always")
    def dispatch(k, y, slot, params, row, transom_depth, keel_zeta_transom, u_along, c, beam, rho, f_xi, f_zeta, f3):
        if k == kind:
            return force(y, slot, params, row, transom_depth, keel_zeta_transom, u_along, c, beam, rho, f_xi,
                         f_zeta, f3)
        return rest(k, y, slot, params, row, transom_depth, keel_zeta_transom, u_along, c, beam, rho, f_xi,
                    f_zeta, f3)

    return dispatch


def _dispatch_last(force):
    @jit(inline="always")
    def dispatch(k, y, slot, params, row, transom_depth, keel_zeta_transom, u_along, c, beam, rho, f_xi, f_zeta, f3):
        return force(y, slot, params, row, transom_depth, keel_zeta_transom, u_along, c, beam, rho, f_xi, f_zeta,
                     f3)

    return dispatch


def _force_dispatch(forces):
    """``actuator_forces(kind, …)``: the force function of each kind, chosen by an if-chain in kind order
    (the last kind without a test), built from the table's force functions (inlined in the caller)."""
    dispatch = _dispatch_last(forces[-1])
    for kind in range(len(forces) - 2, -1, -1):
        dispatch = _dispatch_level(kind, forces[kind], dispatch)
    return dispatch


actuator_forces = _force_dispatch(FORCE_FUNCTIONS)
actuator_forces.__doc__ = "The force function of an actuator's kind (the dispatch the force model loops over)."


def _scale_fields(obj, rules: dict):
    """``obj`` with every field that declares a scale (``metadata["scale"]``) scaled by its rule."""
    changes = {}
    for f in fields(obj):
        scale = f.metadata.get("scale")
        if scale is None:
            continue
        value = getattr(obj, f.name)
        changes[f.name] = _scale_fields(value, rules) if scale == "propulsor" else SCALE_RULES[scale](value, rules)
    return changes


def froude_scaled(actuators: Actuators, length_ratio: float, density_ratio: float = 1.0) -> Actuators:
    """The same hardware Froude-scaled by a length ratio λ (model = λ × full scale, say).

    Forces scale as ρ λ³, speeds and times as √λ, lengths as λ; angles are unchanged. Every field
    declares its scaling (``field(metadata={"scale": rule})``, :data:`SCALE_RULES`), so a new actuator's fields
    scale without touching this function.
    """
    _check("length_ratio", length_ratio, 1e-3, 1e3)
    _check("density_ratio", density_ratio, 0.5, 2.0)
    lam = length_ratio
    rules = {"length": lam, "time": math.sqrt(lam), "force": density_ratio * lam**3}
    changes = _scale_fields(actuators, rules)
    p = actuators.propulsor
    changes["propulsor"] = Propulsor(**changes["propulsor"],
                                     description=f"{p.description}, Froude-scaled ×{lam:.4g}")
    return Actuators(**changes, trim_device=actuators.trim_device)


def savitsky1976_actuators(deflection_limit_deg: float = 15.0) -> Actuators:
    """The flap of Savitsky & Brown's (1976) worked example: 0.3048 m chord across the full beam.

    No propulsor curve is given in the example; a constant 100 kN of available thrust (about 1.4 × the
    resistance at 13 m/s) stands in for free-running studies.
    """
    return Actuators(
        propulsor=Propulsor.constant(100e3),
        tab_chord_m=0.3048,
        tab_span_ratio=1.0,
        tab_max_rad=math.radians(deflection_limit_deg),
    )
