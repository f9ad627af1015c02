"""Severe seas: the exit rule creates no energy, the energy audit, the model's edges, survival.

The first release's exit rule (``clipped-flux``) pushed exiting sections out of the water and made the
hull leap and blow over in seas a towing tank survived; these tests hold the physics that replaced it.
"""

import math

import gymnasium as gym
import numpy as np
import pytest

import planing_env  # noqa: F401 (registers the ids)
from planing_env import energy
from planing_env.actuators import patrol_10m_actuators, propeller_immersion_factor
from planing_env.envs.config import config_for_id, config_for_version
from planing_env.equilibrium import calm_water_equilibrium
from planing_env.forces import evaluate, evaluate_groups, node_pressures
from planing_env.hull import GRAVITY, fridsma, patrol_10m
from planing_env.hydrodynamics import (
    EXIT_CLIPPED_FLUX,
    EXIT_MOMENTUM,
    EXIT_ZARNICK,
    G_FLUX_EXIT,
    G_TOTAL,
    I_NORMAL_FORCE,
    N_INTEGRALS,
    N_KIN,
    NODE_KEEL_ZETA,
    NODE_XI,
    RELEASE_0_1,
    ZARNICK,
    Coefficients,
    _node_loads,
    strip_integrals,
)
from planing_env.kernel import workspace_size
from planing_env.layout import (
    N_EVAL,
    N_STATE,
    S_PITCH,
    S_Q,
    S_THROTTLE,
    S_U,
    S_W,
    S_Z,
    STATUS_OK,
    STATUS_PITCH_LIMIT,
    pack,
)
from planing_env.seaway import IrregularSea
from planing_env.simulation import simulate

RHO = 1000.0
BETA = math.radians(20.0)


def _prismatic_node(h, vn, exit_rule):
    cot = 1.0 / math.tan(BETA)
    cpu_cot = 0.5 * math.pi * cot
    return _node_loads(cpu_cot, 0.1143, 0.0, math.cos(BETA), 0.0, 0.0, 0.1143 * math.tan(BETA), cot,
                       1.0 / math.cos(BETA), 1e30, h, vn, 0.0, 6.0, 0.0, math.pi * RHO, RHO, exit_rule, 1.0)


@pytest.mark.parametrize("vn", [0.5, 2.0])
def test_zarnick_flux_on_an_entering_prismatic_section(vn):
    h = 0.01
    cot = 1.0 / math.tan(BETA)
    c = 0.5 * math.pi * h * cot
    ld = _prismatic_node(h, vn, EXIT_ZARNICK)
    # k π ρ c C_pu cot β V², with k = 1 and C_pu = π/2
    assert ld[4] == pytest.approx(math.pi * RHO * c * 0.5 * math.pi * cot * vn * vn, rel=1e-12)


def test_zarnick_flux_is_zero_on_an_exiting_section_and_the_old_rules_push_it_out():
    h = 0.01
    zarnick = _prismatic_node(h, -1.5, EXIT_ZARNICK)
    clipped = _prismatic_node(h, -1.5, EXIT_CLIPPED_FLUX)
    momentum = _prismatic_node(h, -1.5, EXIT_MOMENTUM)
    assert zarnick[4] == 0.0 and zarnick[5] == 0.0
    # V Dm_a/Dt = (∂m_a/∂h) V² > 0 on exit: the force that pushes the section out (an energy source).
    assert clipped[4] > 0.0 and clipped[4] == pytest.approx(momentum[4])


def test_no_suction_on_a_tapering_exiting_section():
    # V < 0 and Dm_a/Dt > 0 (the beam grows through the plane faster than the section leaves): no flux.
    cot = 1.0 / math.tan(BETA)
    ld = _node_loads(0.5 * math.pi * cot, 0.1, 0.0, math.cos(BETA), -50.0, 0.0, 0.1 * math.tan(BETA), cot,
                     1.0 / math.cos(BETA), 1e30, 0.01, -0.1, 0.0, 6.0, 0.0, math.pi * RHO, RHO, EXIT_ZARNICK, 1.0)
    assert ld[8] > 0.0  # Dm_a/Dt > 0
    assert ld[4] == 0.0


def _all_exiting_integral(coefficients):
    hull = fridsma(20.0, 0.59)
    packed = pack(hull, coefficients, n_strips=40)
    kin = np.zeros((N_KIN, packed.n_nodes))
    out = np.zeros(N_INTEGRALS)
    th = math.radians(4.0)
    # The CG 5 cm above the surface (the keel a few cm deep aft, before chine wetting) and rising at
    # 1.5 m/s: every wet section exits.
    strip_integrals(packed.nodes, -0.05, math.sin(th), math.cos(th), kin, 0.0, 4.0, -1.5, 0.0, RHO, 1.0, 0.0,
                    coefficients.exit_rule_code, False, G_TOTAL, out)
    return out[I_NORMAL_FORCE]


def test_exit_rules_differ_at_an_all_exiting_state():
    """The test that would have caught the first release's defect: its rule was inert there."""
    zarnick = _all_exiting_integral(ZARNICK)
    clipped = _all_exiting_integral(Coefficients(exit_rule="clipped-flux"))
    assert clipped > zarnick + 1.0  # N: the clipped product pushes the rising hull up


def test_non_physical_exit_rules_are_named_and_the_old_name_is_gone():
    with pytest.raises(ValueError, match="exit_rule"):
        Coefficients(exit_rule="separation")
    assert ZARNICK.exit_rule == "zarnick"
    assert RELEASE_0_1.exit_rule == "clipped-flux"


def test_no_buoyant_area_above_the_deck():
    hull = patrol_10m()
    capped = pack(hull, ZARNICK, n_strips=30)
    uncapped = pack(hull, Coefficients(deck_buoyancy_cap=False), n_strips=30)
    kin = np.zeros((N_KIN, capped.n_nodes))
    outs = []
    for packed in (capped, uncapped):
        out = np.zeros(N_INTEGRALS)
        # Bow down 10°, CG 0.8 m deep: the forebody is under water past its deck.
        th = math.radians(-10.0)
        strip_integrals(packed.nodes, 0.8, math.sin(th), math.cos(th), kin, 0.0, 15.0, 0.0, 0.0, 1025.0, 1.0,
                        0.0, 0, False, G_TOTAL, out)
        outs.append(out)
    from planing_env.hydrodynamics import I_AREA, I_DECK_IMMERSION

    assert outs[0][I_DECK_IMMERSION] > 0.0
    assert outs[0][I_AREA] < outs[1][I_AREA]
    # Above the deck the section's area is that of the hull up to the deck, no more.
    b = hull.beam_m / 2
    rise = b * math.tan(hull.transom_deadrise_rad)
    full = b * rise + 2 * b * (hull.deck_height_m - rise)
    assert outs[0][I_AREA] <= full * hull.length_m * (1 + 1e-9)


def test_propeller_thrust_fades_as_it_leaves_the_water():
    f = propeller_immersion_factor
    assert f(1.3) == 1.0 and f(5.0) == 1.0
    assert f(0.0) == pytest.approx(1.0 - 0.675, rel=1e-12)
    assert f(-1.0) == 0.0
    values = [f(x) for x in np.linspace(-1, 1.3, 40)]
    assert all(b >= a for a, b in zip(values, values[1:]))
    # In the kernel: the 10 m boat lifted clear of the water keeps no thrust.
    hull, hardware = patrol_10m(), patrol_10m_actuators()
    packed = pack(hull, ZARNICK, hardware, n_strips=30)
    y = np.zeros(N_STATE)
    y[S_Z] = -2.0
    y[S_U] = 15.0
    y[S_THROTTLE] = 1.0
    out = evaluate(packed, y)
    assert out["thrust_N"] == 0.0 and out["propeller_immersion"] == 0.0
    legacy = evaluate(pack(hull, ZARNICK, patrol_10m_actuators(propeller_emergence=False), n_strips=30), y)
    assert legacy["thrust_N"] > 1000.0


def test_airborne_hull_is_ballistic():
    hull = fridsma(20.0, 0.59)
    packed = pack(hull, ZARNICK, n_strips=40, towed_speed_mps=4.0)
    y = np.zeros(N_STATE)
    y[S_Z] = -0.5
    y[S_U] = 4.0
    out = evaluate(packed, y)
    assert out["heave_acc_mps2"] == pytest.approx(GRAVITY, rel=1e-12)
    assert out["pitch_acc_rad_s2"] == 0.0


# --- the energy audit ------------------------------------------------------------------------------
TANK = {"hull": fridsma(20.0, 0.64), "vl": 6.0, "hs_over_beam": 0.444}


def _tank_sea(hull, hs_over_beam, n_components=100):
    hs = hs_over_beam * hull.beam_m
    return IrregularSea("pm", hs, 15.63 * math.sqrt(hs / GRAVITY), n_components=n_components)


@pytest.fixture(scope="module")
def tank_audits():
    hull = TANK["hull"]
    u = hull.speed_from_speed_length_ratio(TANK["vl"])
    sea = _tank_sea(hull, TANK["hs_over_beam"], n_components=30)
    return {name: energy.audit(hull, sea, duration_s=12.0, speed_mps=u, coefficients=c, rng=0)
            for name, c in (("zarnick", ZARNICK), ("clipped", RELEASE_0_1))}


def test_energy_audit_closes(tank_audits):
    for a in tank_audits.values():
        assert a.status == STATUS_OK
        assert a.closure_error < 1e-4


def test_exit_flux_does_no_work_under_zarnicks_rule(tank_audits):
    z = tank_audits["zarnick"]
    assert np.all(z.power_W["flux_exit"] == 0.0)
    clipped = tank_audits["clipped"]
    assert clipped.work_J["flux_exit"] > 0.5  # J: the first release's energy source, at work in this record


def test_the_water_never_gives_back_more_than_it_took(tank_audits):
    """The criterion (planing_env.energy): the sectional dissipation density is never negative, so the
    normal force on the hull never does more work than the wave's input less the fluid's energy change."""
    z = tank_audits["zarnick"]
    scale = np.abs(z.dissipation_W).max()
    assert z.dissipation_W.min() >= -1e-9 * scale
    assert np.trapezoid(z.dissipation_W, z.time_s) > 0.0
    clipped = tank_audits["clipped"]
    assert clipped.dissipation_W.min() < -1e-4 * scale  # energy created on exit


def test_groups_sum_to_the_kernel_force():
    hull = fridsma(20.0, 0.64)
    u = hull.speed_from_speed_length_ratio(6.0)
    packed = pack(hull, ZARNICK, n_strips=40, towed_speed_mps=u)
    sea = _tank_sea(hull, 0.444, 20).components(np.random.default_rng(3))
    eq = calm_water_equilibrium(hull, u)
    rng = np.random.default_rng(0)
    work = np.zeros(workspace_size(packed.n_nodes, len(sea)))
    from planing_env.hydrodynamics import GROUP_NAMES, N_FORCE_GROUPS

    for _ in range(20):
        y = np.array(eq.state)
        y[S_Z] += rng.normal(0, 0.02)
        y[S_PITCH] += rng.normal(0, 0.03)
        y[S_W] = rng.normal(0, 0.5)
        y[S_Q] = rng.normal(0, 1.0)
        ev = np.zeros(N_EVAL)
        integ = np.zeros(N_INTEGRALS)
        groups = np.zeros((len(GROUP_NAMES), 2))
        evaluate_groups(y, rng.uniform(0, 10), packed.params, packed.nodes, sea, len(sea), work, ev, integ,
                            groups)
        total = integ[I_NORMAL_FORCE]
        assert groups[:N_FORCE_GROUPS, 0].sum() == pytest.approx(total, rel=1e-9, abs=1e-9)
        assert groups[G_FLUX_EXIT, 0] == 0.0 or total != 0.0


def test_a_hull_dropped_on_calm_water_loses_energy():
    """The 10 m boat towed at 30 kn, released with its lowest keel point on the surface and sinking at
    3 m/s: the hull and the water's added-mass energy together fall, the water never gives energy back,
    and the hull rebounds less than 6 cm above its running depth (it does not jump clear)."""
    hull = patrol_10m()
    for level in (True, False):
        result, summary = energy.drop(hull, speed_mps=30 * 1852 / 3600, sink_speed_mps=3.0, duration_s=3.0,
                                      level=level, n_strips=30)
        assert result.status == STATUS_OK
        assert result.closure_error < 5e-3
        assert summary["energy_after_J"] < 0.6 * summary["energy_before_J"]
        assert summary["rebound_above_rest_m"] < 0.06
        assert result.dissipation_W.min() >= 0.0
        assert result.work_J["flux_exit"] == 0.0


# --- the model's range ------------------------------------------------------------------------------
def test_env_versions():
    v0 = config_for_version(0)
    v1 = config_for_version(1)
    assert v0.coefficients.exit_rule == "clipped-flux" and v1.coefficients.exit_rule == "zarnick"
    assert v0.hs_range_m == (0.3, 1.0) and v1.hs_range_m == (0.3, 2.0)
    assert v0.actuators.propulsor.propeller_diameter_m == 0.0 < v1.actuators.propulsor.propeller_diameter_m
    assert config_for_id("PlaningHullRegular-v0").sea == "regular"
    for env_id, rule in (("PlaningHull-v0", "clipped-flux"), ("PlaningHull-v1", "zarnick"),
                         ("PlaningHullRegular-v0", "clipped-flux")):
        env = gym.make(env_id, episode_s=1.0)
        assert env.unwrapped.config.coefficients.exit_rule == rule
        venv = gym.make_vec(env_id, num_envs=2, episode_s=1.0)
        assert venv.config.coefficients.exit_rule == rule
    with pytest.raises(ValueError, match="version"):
        config_for_version(7)


@pytest.mark.slow
@pytest.mark.parametrize("vl, hs_over_beam, lcg", [(6.0, 0.444, 0.64), (4.0, 0.667, 0.592)])
def test_towing_tank_conditions_survive(vl, hs_over_beam, lcg):
    """Fridsma (1971) ran these in the towing tank: 300 s at model scale, three seeds, no failure."""
    hull = fridsma(20.0, lcg)
    u = hull.speed_from_speed_length_ratio(vl)
    sea = _tank_sea(hull, hs_over_beam)
    for seed in range(3):
        hist = simulate(hull, sea, duration_s=300.0, speed_mps=u, towed=True, rng=seed)
        assert hist.status == STATUS_OK, (seed, hist.message, hist.time_s[-1])
        rise = -(hist.cg_depth_m - np.median(hist.cg_depth_m))
        assert rise.max() < 0.30
        assert np.degrees(np.abs(hist.pitch_rad).max()) < 20.0


@pytest.mark.slow
def test_the_first_release_rule_fails_the_tank_condition():
    """The regression this issue fixed, kept visible: the clipped-flux rule blows the model over."""
    hull = fridsma(20.0, 0.64)
    u = hull.speed_from_speed_length_ratio(6.0)
    hist = simulate(hull, _tank_sea(hull, 0.444), duration_s=300.0, speed_mps=u, towed=True, rng=0,
                    coefficients=RELEASE_0_1, model="v1")  # RK4, the first release's integrator
    assert hist.status == STATUS_PITCH_LIMIT


@pytest.mark.slow
@pytest.mark.parametrize("hs_m", [1.2, 1.5, 2.0])
def test_ten_metre_boat_towed_at_30_knots_survives(hs_m):
    hull = patrol_10m()
    u = 30.0 * 1852 / 3600
    sea = IrregularSea("jonswap", hs_m, 6.0, gamma=3.3)
    hist = simulate(hull, sea, duration_s=600.0, speed_mps=u, towed=True, n_strips=30, rng=1)
    assert hist.status == STATUS_OK, (hist.message, hist.time_s[-1])


@pytest.mark.slow
def test_damping_controller_finishes_six_episodes_at_hs_1_5():
    from planing_env.controllers import make_controller

    env = gym.make("PlaningHull-v1")
    controller = make_controller("damping", env.unwrapped.config)
    for episode in range(6):
        obs, info = env.reset(seed=100 + episode, options={"hs_m": 1.5, "tp_s": 5.0 + 0.5 * episode})
        controller.reset() if hasattr(controller, "reset") else None
        done = False
        while not done:
            obs, reward, terminated, truncated, info = env.step(controller(obs))
            done = terminated or truncated
        assert truncated and not terminated, (episode, info.get("termination_reason"))


# --- slamming pressure on the hull ------------------------------------------------------------------
def _pressure_at(hull, y, coefficients=ZARNICK, components=None):
    packed = pack(hull, coefficients, n_strips=40)
    return node_pressures(packed, y, 0.0, components), packed


def test_bottom_pressure_is_wagners_spray_root_peak_on_a_prismatic_section():
    hull = fridsma(20.0, 0.59)
    eq = calm_water_equilibrium(hull, 4.0)
    y = np.array(eq.state)
    y[S_W] = 1.0  # sinking at 1 m/s on top of the planing motion
    p, packed = _pressure_at(hull, y)
    s, c = math.sin(y[S_PITCH]), math.cos(y[S_PITCH])
    xi = packed.nodes[NODE_XI]
    zeta = packed.nodes[NODE_KEEL_ZETA]
    h = (y[S_Z] - xi * s + zeta * c) / c
    v = y[S_U] * s + y[S_W] * c
    cot = 1 / math.tan(math.radians(20.0))
    spray_root = (h > 0) & (0.5 * math.pi * cot * h < hull.beam_m / 2)
    expected = 0.5 * hull.water_density_kg_m3 * (0.5 * math.pi * cot * v) ** 2
    assert spray_root.any()
    np.testing.assert_allclose(p[spray_root], expected, rtol=1e-12)
    assert np.all(p[~spray_root] == 0.0)  # dry, or the chine wetted: no spray root on the bottom


def test_bottom_pressure_follows_chuang_below_eleven_degrees():
    from planing_env import slam_pressure

    hull = fridsma(10.0, 0.59)
    eq = calm_water_equilibrium(hull, 4.0)
    y = np.array(eq.state)
    y[S_PITCH] = 0.0  # level: the impact angle is the deadrise, 10°
    y[S_U] = 1e-9
    y[S_W] = 2.0
    y[S_Z] = -np.max(hull.vcg_m - hull.sections_at(np.array([0.0]))["keel_height_m"]) + 0.002
    p, _ = _pressure_at(hull, y)
    expected = slam_pressure.chuang_peak_pressure(2.0, math.radians(10.0))
    assert p.max() == pytest.approx(expected, rel=1e-9)


def test_simulated_records_carry_the_pressure():
    hull = TANK["hull"]
    u = hull.speed_from_speed_length_ratio(TANK["vl"])
    hist = simulate(hull, _tank_sea(hull, TANK["hs_over_beam"], 30), duration_s=10.0, speed_mps=u, towed=True, rng=0)
    from planing_env.simulation import seakeeping_statistics

    st = seakeeping_statistics(hist, transient_s=2.0, hull=hull)
    assert st["p_max_kpa"] >= st["p_a1_10_kpa"] > 0.0
    assert 0.0 <= st["p_max_station_m"] <= hull.length_m
    assert np.all((hist.pressure_station_m == -1.0) == (hist.bottom_pressure_pa == 0.0))


def test_env_reports_bottom_pressure_and_its_reward_term_is_off_by_default():
    env = gym.make("PlaningHull-v1", episode_s=3.0)
    obs, info = env.reset(seed=3, options={"hs_m": 1.5, "tp_s": 5.0})
    assert info["bottom_pressure_kpa"] == 0.0 and info["reward_pressure"] == 0.0
    seen = []
    done = False
    while not done:
        obs, r, te, tr, info = env.step(np.array([0.4, -1.0], dtype=np.float32))
        seen.append(info["bottom_pressure_kpa"])
        assert info["reward_pressure"] == 0.0
        done = te or tr
    assert max(seen) > 0.0
    m = info["episode_metrics"]
    assert m["p_max_kpa"] == pytest.approx(max(seen))
    # With a weight, the term is −w · min(p / 100 kPa, 10).
    env = gym.make("PlaningHull-v1", episode_s=3.0, reward={"pressure": 0.5})
    env.reset(seed=3, options={"hs_m": 1.5, "tp_s": 5.0})
    for _ in range(60):
        _, _, te, tr, info = env.step(np.array([0.4, -1.0], dtype=np.float32))
        assert info["reward_pressure"] == pytest.approx(-0.5 * min(info["bottom_pressure_kpa"] / 100.0, 10.0))
        if te or tr:
            break
