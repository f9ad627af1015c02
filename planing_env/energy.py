"""The energy audit: who does work on the hull, and does the water ever give more than the wave brings?

A record is simulated with one RK4 substep per recorded state; every state is evaluated again by the
kernel's own strip integrals (:func:`planing_env.forces.evaluate_groups`), split into load groups,
and the power of each group on the hull is integrated over the record.

Groups: the sectional normal force f_n = m_a DV/Dt + flux + C_DC ρ c V|V| splits into the added-mass
reaction m_a (ẍ sinθ + z̈ cosθ − ξ θ̈), m_a · 2Uθ̇, m_a · ẇ_n, the keel-curvature suction, the crossflow
drag, and the momentum flux on entering (V > 0) and exiting (V ≤ 0) sections; then buoyancy (with the
surge Froude–Krylov force), friction, thrust, trim tabs, air drag and the optional empirical added
resistance (−R_AW ẋ, its own group, zero unless asked for; docs/physics.md §5). The power of a force with
generalised components (F_X, F_Z, M) is F_X ẋ + F_Z ż + M θ̇. For a towed hull the tow holds ẋ and does
all the surge work, so the audit books heave and pitch only (``motion="heave-pitch"``), against the
energy E = ½ m ż² + ½ I θ̇² − m g z_c (z_c down); a free hull adds ½ m ẋ² and the surge power.

**The criterion** (docs/physics.md §4). In the space-fixed plane of a section (2D+t), the body's work on
the water goes into the fluid's kinetic energy e = ½ m_a V² or is lost:

    f_n V = D e / Dt + d,     d = V·flux − ½ V² Dm_a/Dt + C_DC ρ c V² |V|

Integrated along the hull, with V = (the body's normal velocity) + w_n:

    −P_normal + ∫ f_n w_n dξ = dE_f/dt + U e(transom) + ∫ d dξ

so the normal force on the hull never does more work than the wave's input minus the change of the
fluid's energy, **if and only if the dissipation density d is never negative**. ∫ d dξ + U e(transom) is
the rate at which the hull leaves energy in the water (``wake_power_W``); in steady calm planing it is the
induced drag times the speed (the normal force's surge power), and the identity holds at every instant
(``normal_power_full_W``, with the surge velocity, also when towed; a test checks both). Under Zarnick's exit rule
d = ½ V² Dm_a/Dt + drag·V² ≥ 0 on an entering section (the spray-jet loss) and −½ V² Dm_a/Dt ≥ 0 on an
exiting prismatic one (the shed wake). Under the 0.1.0 rule an exiting section keeps the flux and
d = +½ V² Dm_a/Dt < 0: energy is created. The audit reports ∫ d dξ at every sample (``dissipation_W``),
the fluid energy E_f, the wave's input, and the exit-flux work, which Zarnick's rule makes exactly zero.
"""

from __future__ import annotations

import math
from collections.abc import Sequence
from dataclasses import dataclass

import numpy as np

from .actuators import NO_ACTUATORS, Actuators, command_vector
from .equilibrium import calm_water_equilibrium, default_substep
from .forces import evaluate_groups
from .hull import Hull
from .hydrodynamics import (
    FORCE_GROUP_NAMES,
    G_ADDED_MASS_WAVE,
    G_DISSIPATION,
    G_FLUID_ENERGY,
    G_WAVE_POWER,
    GROUP_NAMES,
    I_ADDED_INERTIA,
    I_ADDED_MASS,
    I_ADDED_STATIC_MOMENT,
    I_NORMAL_FORCE,
    I_NORMAL_MOMENT,
    I_TRANSOM_DEPTH,
    KIN_GARME,
    KIN_UW,
    KIN_WZ,
    N_FORCE_GROUPS,
    N_INTEGRALS,
    N_KIN,
    NODE_CPU_COT,
    NODE_HALF_BEAM,
    NODE_KEEL_SLOPE,
    NODE_KEEL_ZETA,
    NODE_XI,
    ZARNICK,
    Coefficients,
)
from .kernel import workspace_size
from .layout import (
    EV_ADDED_RESISTANCE,
    EV_AIR_DRAG,
    EV_BUOYANCY,
    EV_BUOYANCY_MOMENT,
    EV_BUOYANCY_SURGE,
    EV_FRICTION,
    EV_SURGE_FK,
    EV_SURGE_FK_MOMENT,
    EV_TAB_DRAG,
    EV_TAB_LIFT,
    EV_THDD,
    EV_THRUST,
    EV_TOW,
    EV_XDD,
    EV_ZDD,
    N_EVAL,
    P_AIR_ARM,
    P_FRICTION_ARM,
    P_GRAVITY,
    P_HORIZONTAL_ORBITAL,
    P_INERTIA,
    P_KA,
    P_MASS,
    P_RHO,
    P_TAB_XI,
    P_THRUST_EPS0,
    P_THRUST_XI,
    P_THRUST_ZETA,
    S_DRIVE,
    S_PITCH,
    S_Q,
    S_U,
    S_W,
    S_Z,
    pack,
)

# The work groups of the audit, in report order.
WORK_GROUPS = (
    "added_mass_reaction",
    *FORCE_GROUP_NAMES,
    "buoyancy",
    "surge_froude_krylov",
    "friction",
    "thrust",
    "tabs",
    "air_drag",
    "added_resistance",
)


@dataclass
class EnergyAudit:
    """Powers and works of every force group over a record (W and J), and the energy they should add up to.

    Attributes:
        time_s: sample times (the initial state first).
        motion: "heave-pitch" (towed: the tow does the surge work) or "all" (free surge).
        power_W: group name → power on the hull at every sample.
        work_J: group name → work over the record (trapezoidal).
        energy_J: the hull's mechanical energy at every sample (see the module docstring).
        fluid_energy_J: E_f = ∫ ½ m_a V² dξ.
        dissipation_W: ∫ d dξ, the rate at which the water takes energy and keeps it (jets, wake, drag).
        wave_power_W: ∫ f_n w_n dξ, the rate of work of the sections' forces on the orbital motion.
        cg_depth_m: the CG's depth below the calm surface at every sample.
        status: the kernel's status at the end of the record.
        transom_flux_W: U e(transom) = U ½ m_a V² at the transom, the fluid energy the sections carry
            into the wake behind the hull (0 while the transom is dry).
        normal_power_full_W: the power of the whole sectional normal force on the hull with the surge
            velocity included, also when towed (where ``power_W`` books heave and pitch only).
        tow_N: the tow force at every sample (0 for a free hull).
        speed_mps: the surge speed ẋ at every sample.
    """

    time_s: np.ndarray
    motion: str
    power_W: dict
    work_J: dict
    energy_J: np.ndarray
    fluid_energy_J: np.ndarray
    dissipation_W: np.ndarray
    wave_power_W: np.ndarray
    cg_depth_m: np.ndarray
    status: int
    transom_flux_W: np.ndarray
    normal_power_full_W: np.ndarray
    tow_N: np.ndarray
    speed_mps: np.ndarray | None = None

    @property
    def wake_power_W(self) -> np.ndarray:
        """∫ d dξ + U e(transom): the rate at which the hull leaves energy in the water (W)."""
        return self.dissipation_W + self.transom_flux_W

    @property
    def total_power_W(self) -> np.ndarray:
        return np.sum([self.power_W[k] for k in WORK_GROUPS], axis=0)

    @property
    def closure_error(self) -> float:
        """r.m.s. of (ΔE − Σ work so far) over the record, relative to the r.m.s. power × the record length.

        The audit's own check: the group powers must account for the energy the state shows.
        """
        work = _cumulative(self.total_power_W, self.time_s)
        residual = (self.energy_J - self.energy_J[0]) - work
        scale = np.sqrt(np.mean(self.total_power_W**2)) * (self.time_s[-1] - self.time_s[0])
        return float(np.sqrt(np.mean(residual**2)) / max(scale, 1e-300))

    def work_in_window(self, group: str, t0: float, t1: float) -> float:
        m = (self.time_s >= t0) & (self.time_s <= t1)
        return float(np.trapezoid(self.power_W[group][m], self.time_s[m]))

    def table(self) -> str:
        rows = [f"{'group':24s} {'work (J)':>12s}"]
        rows += [f"{k:24s} {self.work_J[k]:12.4g}" for k in WORK_GROUPS]
        rows.append(f"{'fluid energy change':24s} {self.fluid_energy_J[-1] - self.fluid_energy_J[0]:12.4g}")
        rows.append(f"{'dissipated by the water':24s} {np.trapezoid(self.dissipation_W, self.time_s):12.4g}")
        rows.append(f"{'wave input':24s} {np.trapezoid(self.wave_power_W, self.time_s):12.4g}")
        rows.append(f"closure error {self.closure_error:.2e}, min dissipation {self.dissipation_W.min():.3g} W")
        return "\n".join(rows)


def _cumulative(power, time):
    out = np.zeros_like(power)
    out[1:] = np.cumsum(0.5 * (power[1:] + power[:-1]) * np.diff(time))
    return out


def audit(
    hull: Hull,
    seaway=None,
    *,
    duration_s: float,
    speed_mps: float,
    towed: bool = True,
    coefficients: Coefficients = ZARNICK,
    actuators: Actuators = NO_ACTUATORS,
    n_strips: int = 40,
    substep_s: float | None = None,
    command: Sequence[float] | None = None,
    initial_state: Sequence[float] | None = None,
    rng: np.random.Generator | int | None = None,
    added_resistance=None,
) -> EnergyAudit:
    """Simulate a record (waves evaluated exactly, one substep per sample) and audit its energy.

    Arguments as :func:`planing_env.simulation.simulate`, without a model version: the audit integrates
    with RK4 and applies the empirical added resistance only if ``added_resistance`` asks for it (None
    or ``"none"``: off; it books it as its own group when on).
    """
    from .added_resistance import resolve
    from .simulation import _components, simulate

    table = resolve(added_resistance, hull, seaway, towed_speed_mps=speed_mps if towed else None)
    components, encounter = _components(seaway, rng, speed_mps)
    # One substep per recorded state (simulate reads the command once per control step).
    h = substep_s if substep_s is not None else default_substep(hull, n_strips, speed_mps, encounter)
    first = _first_state(hull, coefficients, actuators, n_strips, speed_mps, command, initial_state, towed)
    hist = simulate(hull, components, duration_s=duration_s, speed_mps=speed_mps, towed=towed,
                    coefficients=coefficients, actuators=actuators, n_strips=n_strips, substep_s=h,
                    control_dt_s=h, command=command, initial_state=first, exact_waves=True,
                    added_resistance=table, model=None)  # RK4 and the table above alone: no model's defaults
    packed = pack(hull, coefficients, actuators, n_strips=n_strips,
                      towed_speed_mps=speed_mps if towed else None, added_resistance=table)
    states = np.vstack([first, hist.states])
    times = np.concatenate([[0.0], hist.control_time_s])
    return _audit_states(packed, states, times, components, towed, hist.status)


def _first_state(hull, coefficients, actuators, n_strips, speed_mps, command, initial_state, towed):
    if initial_state is not None:
        y = np.asarray(initial_state, float).copy()
    else:
        eq = calm_water_equilibrium(hull, speed_mps, coefficients, actuators, n_strips=n_strips,
                                        command=command_vector(command))
        y = np.array(eq.state)
    if towed:
        y[S_U] = speed_mps
    return y


def _normal_power(vel, force, moment):
    """Power of a normal force N resisting penetration, (F_X, F_Z) = −N (sinθ, cosθ), and its moment M."""
    s, c, xv, zd, qd = vel
    return -force * (s * xv + c * zd) + moment * qd


def _body_power(vel, f_xi, f_zeta, moment):
    """Power of a force along the keel (ξ, forward) and its normal (ζ, down), with its moment."""
    s, c, xv, zd, qd = vel
    return (f_xi * c + f_zeta * s) * xv + (-f_xi * s + f_zeta * c) * zd + moment * qd


def _audit_states(packed, states, times, components, towed, status) -> EnergyAudit:
    p = packed.params
    nodes = packed.nodes
    comps = np.ascontiguousarray(components if len(components) else np.zeros((1, 4)), float)
    n_comps = len(components)
    n = len(times)
    work = np.zeros(workspace_size(packed.n_nodes, max(n_comps, 1)))
    ev = np.zeros(N_EVAL)
    integ = np.zeros(N_INTEGRALS)
    groups = np.zeros((len(GROUP_NAMES), 2))
    power = {k: np.zeros(n) for k in WORK_GROUPS}
    fluid = np.zeros(n)
    dissipation = np.zeros(n)
    wave_power = np.zeros(n)
    energy = np.zeros(n)
    transom_flux = np.zeros(n)
    normal_full = np.zeros(n)
    tow = np.zeros(n)
    kin = work[: N_KIN * packed.n_nodes].reshape((N_KIN, packed.n_nodes))  # evaluate_groups fills it
    mass, inertia, g = p[P_MASS], p[P_INERTIA], p[P_GRAVITY]
    for i in range(n):
        y = states[i]
        evaluate_groups(y, times[i], p, nodes, comps, n_comps, work, ev, integ, groups)
        th, xd, zd, qd = y[S_PITCH], y[S_U], y[S_W], y[S_Q]
        s, c = math.sin(th), math.cos(th)
        xv = 0.0 if towed else xd  # the surge velocity whose work the audit books
        xdd, zdd, thdd = ev[EV_XDD], ev[EV_ZDD], ev[EV_THDD]

        vel = (s, c, xv, zd, qd)
        acc_n = s * xdd + c * zdd
        reaction_force = integ[I_ADDED_MASS] * acc_n - integ[I_ADDED_STATIC_MOMENT] * thdd
        reaction_moment = integ[I_ADDED_STATIC_MOMENT] * acc_n - integ[I_ADDED_INERTIA] * thdd
        power["added_mass_reaction"][i] = _normal_power(vel, reaction_force, reaction_moment)
        normal_full[i] = _normal_power((s, c, xd, zd, qd), reaction_force + integ[I_NORMAL_FORCE],
                                       reaction_moment + integ[I_NORMAL_MOMENT])
        transom_flux[i] = _transom_flux(p, nodes, kin, integ[I_TRANSOM_DEPTH], xd, zd, qd, s, c)
        tow[i] = ev[EV_TOW]
        for k in range(N_FORCE_GROUPS):
            power[GROUP_NAMES[k]][i] = _normal_power(vel, groups[k, 0], groups[k, 1])
        # Vertical (up) and earth-X parts: the keel-normal option tilts the force (forces.buoyancy_forces).
        power["buoyancy"][i] = ev[EV_BUOYANCY_SURGE] * xv - ev[EV_BUOYANCY] * zd + ev[EV_BUOYANCY_MOMENT] * qd
        power["surge_froude_krylov"][i] = ev[EV_SURGE_FK] * xv + ev[EV_SURGE_FK_MOMENT] * qd
        friction = ev[EV_FRICTION]
        power["friction"][i] = _body_power(vel, -friction, 0.0, -friction * p[P_FRICTION_ARM])
        thrust = ev[EV_THRUST]
        eps = p[P_THRUST_EPS0] + y[S_DRIVE]
        se, ce = math.sin(eps), math.cos(eps)
        power["thrust"][i] = _body_power(vel, thrust * ce, -thrust * se,
                                  thrust * (p[P_THRUST_XI] * se + p[P_THRUST_ZETA] * ce))
        lift, drag = ev[EV_TAB_LIFT], ev[EV_TAB_DRAG]
        power["tabs"][i] = _body_power(vel, -drag, -lift, lift * p[P_TAB_XI] - drag * nodes[NODE_KEEL_ZETA, 0])
        power["air_drag"][i] = -ev[EV_AIR_DRAG] * xv + ev[EV_AIR_DRAG] * p[P_AIR_ARM] * qd
        power["added_resistance"][i] = -ev[EV_ADDED_RESISTANCE] * xv  # along −X through the CG
        fluid[i] = groups[G_FLUID_ENERGY, 0]
        dissipation[i] = groups[G_DISSIPATION, 0]
        # ∫ f_n w_n dξ with the whole f_n: the acceleration-free part, and the added-mass reaction
        # m_a (ẍ sinθ + z̈ cosθ − ξ θ̈), which the kernel keeps on the left-hand side.
        wave_power[i] = groups[G_WAVE_POWER, 0] + groups[G_ADDED_MASS_WAVE, 0] * acc_n \
            - groups[G_ADDED_MASS_WAVE, 1] * thdd
        energy[i] = 0.5 * mass * zd * zd + 0.5 * inertia * qd * qd - mass * g * y[S_Z]
        if not towed:
            energy[i] += 0.5 * mass * xd * xd
    work_j = {k: float(np.trapezoid(v, times)) for k, v in power.items()}
    return EnergyAudit(times, "heave-pitch" if towed else "all", power, work_j, energy, fluid, dissipation,
                       wave_power, states[:, S_Z].copy(), int(status), transom_flux, normal_full, tow,
                       states[:, S_U].copy())


def _transom_flux(p, nodes, kin, depth, xd, zd, qd, s, c):
    """U ½ m_a V² at the transom node (W): the sections' fluid energy carried past the transom into the wake,
    m_a = k_a (π/2) ρ c² with c = min(C_pu cot β h, b_c) and V the relative normal velocity (§3, §4)."""
    if depth <= 0.0:
        return 0.0
    u_along = xd * c - zd * s
    half_beam = min(nodes[NODE_CPU_COT, 0] * depth, nodes[NODE_HALF_BEAM, 0])
    added_mass = 0.5 * p[P_KA] * math.pi * p[P_RHO] * half_beam * half_beam * kin[KIN_GARME, 0]
    w_n = kin[KIN_WZ, 0] * c - p[P_HORIZONTAL_ORBITAL] * kin[KIN_UW, 0] * s
    v = xd * s + zd * c - nodes[NODE_XI, 0] * qd + w_n + u_along * nodes[NODE_KEEL_SLOPE, 0]
    return u_along * 0.5 * added_mass * v * v


def drop(
    hull: Hull,
    *,
    speed_mps: float,
    sink_speed_mps: float,
    duration_s: float,
    coefficients: Coefficients = ZARNICK,
    n_strips: int = 40,
    level: bool = True,
) -> tuple[EnergyAudit, dict]:
    """A towed hull dropped onto calm water: released with its lowest keel point on the surface, sinking
    at ``sink_speed_mps``, level (``level=True``) or at its calm-water trim.

    Returns the audit and a summary: the CG's rest depth (the calm-water equilibrium), its deepest
    point, its highest rebound above rest after the first impact (m, positive up), and the hull + fluid
    energy before the impact and after it.
    """
    if not (math.isfinite(sink_speed_mps) and 0.0 < sink_speed_mps <= 50.0):
        raise ValueError(f"sink_speed_mps = {sink_speed_mps!r} is outside the valid range (0, 50] m/s")
    eq = calm_water_equilibrium(hull, speed_mps, coefficients, n_strips=n_strips)
    pitch = 0.0 if level else eq.trim_rad
    packed = pack(hull, coefficients, n_strips=n_strips, towed_speed_mps=speed_mps)
    xi = packed.nodes[NODE_XI]
    zeta = packed.nodes[NODE_KEEL_ZETA]
    # Keel point depth z − ξ sinθ + ζ cosθ; put the lowest at the surface.
    z0 = -np.max(-xi * math.sin(pitch) + zeta * math.cos(pitch))
    state = np.array(eq.state)
    state[S_Z] = z0
    state[S_PITCH] = pitch
    state[S_W] = sink_speed_mps
    state[S_Q] = 0.0
    result = audit(hull, None, duration_s=duration_s, speed_mps=speed_mps, towed=True, coefficients=coefficients,
                   n_strips=n_strips, initial_state=state)
    depth = result.cg_depth_m
    deepest = int(np.argmax(depth))
    total = result.energy_J + result.fluid_energy_J
    summary = {
        "rest_depth_m": float(eq.cg_depth_m),
        "deepest_depth_m": float(depth[deepest]),
        "rebound_above_rest_m": float(max(eq.cg_depth_m - depth[deepest:].min(), 0.0)),
        "energy_before_J": float(total[0]),
        "energy_after_J": float(total[-1]),
    }
    return result, summary


__all__ = ["WORK_GROUPS", "EnergyAudit", "audit", "drop"]
