"""The opt-in empirical added resistance: Savitsky & Brown's (1976) regression (planing_env.added_resistance), its
table in the kernel, its faces, and the default left exactly as it was (docs/physics.md §5, §6)."""

import math

import numpy as np
import pytest

from planing_env import _compile, energy
from planing_env import added_resistance as ar
from planing_env.actuators import patrol_10m_actuators
from planing_env.equilibrium import calm_water_equilibrium, free_running_equilibrium
from planing_env.forces import evaluate
from planing_env.hull import GRAVITY, fridsma, patrol_10m
from planing_env.layout import P_RAW_COUNT, RAW_TABLE_SIZE, S_U, STATUS_OK, pack
from planing_env.seaway import CalmWater, IrregularSea, RegularWave
from planing_env.simulation import simulate

HULLS = {"fridsma-20": lambda: fridsma(20.0, 0.592), "patrol-10m": patrol_10m}


def _weight(hull):
    return hull.mass_kg * GRAVITY


# --- the regression ---------------------------------------------------------------------------------
@pytest.mark.parametrize("name", sorted(HULLS))
def test_regression_equals_openplaning_over_its_range(name):
    """Over V/√L 2–6 and H1/3/b 0.2–0.7, at openplaning's trim, the package's R_AW is openplaning's to 1 %
    (measured: 0.08 %, the unit conversions). At Savitsky's trim as this package solves it (short form) the
    trims differ by up to 0.3° and R_AW (some 19 %/° at V/√L 4) by up to 8.3 % (measured), asserted at 10 %."""
    pytest.importorskip("openplaning")
    from planing_env.validation import savitsky_condition

    hull = HULLS[name]()
    for vl in np.linspace(2.0, 6.0, 9):
        u = hull.speed_from_speed_length_ratio(vl)
        for h in np.linspace(0.2, 0.7, 6):
            hs = h * hull.beam_m
            boat = savitsky_condition(hull, u, h_sig_m=hs)
            theirs = float(boat.R_AW)
            assert ar.savitsky_brown(hull, u, hs, trim_deg=float(boat.tau)) == pytest.approx(theirs, rel=0.01)
            assert ar.savitsky_brown(hull, u, hs) == pytest.approx(theirs, rel=0.10)
        assert abs(ar.savitsky_trim_deg(hull, u) - float(boat.tau)) < 0.35


def test_calm_water_taper_below_a_fifth_of_the_beam():
    """Below H1/3/b 0.2 (S&B's range) R_AW falls linearly to 0 in calm water, where openplaning extrapolates
    the regression (measured 12–46 % above ours at H1/3/b 0.1): half of R_AW(0.2 b) at 0.1 b, 0 at 0."""
    hull = fridsma(20.0, 0.592)
    for vl in (2.0, 4.0, 6.0):
        u = hull.speed_from_speed_length_ratio(vl)
        at_02 = ar.savitsky_brown(hull, u, 0.2 * hull.beam_m)
        assert ar.savitsky_brown(hull, u, 0.1 * hull.beam_m) == pytest.approx(0.5 * at_02, rel=1e-12)
        assert ar.savitsky_brown(hull, u, 0.0) == 0.0
        assert at_02 > 0.0


def test_low_speed_taper_to_rest():
    """Below V/√L 2 R_AW falls as the square of the speed to 0 at rest (the quadratic through 2, 4 and 6
    would turn negative below about 1.8)."""
    hull = patrol_10m()
    hs = 0.5 * hull.beam_m
    at_2 = ar.savitsky_brown(hull, hull.speed_from_speed_length_ratio(2.0), hs)
    assert at_2 > 0.0
    assert ar.savitsky_brown(hull, hull.speed_from_speed_length_ratio(1.0), hs) == pytest.approx(0.25 * at_2,
                                                                                                 rel=1e-9)
    assert ar.savitsky_brown(hull, 0.0, hs) == 0.0
    # Continuous at V/√L 2 from below.
    assert ar.savitsky_brown(hull, hull.speed_from_speed_length_ratio(1.999999), hs) == pytest.approx(at_2, rel=1e-5)


def test_the_tank_condition_by_hand():
    """V/√L 4 reduces to R_AW/Δ = 0.3 h/(1 + 2h) (1.76 − τ/6 − 2 tan³β): Fridsma 20°, h = 0.667, at the
    4.60° of Savitsky's long form (openplaning), 0.0769; at the short form's 4.48°, 0.0786."""
    hull = fridsma(20.0, 0.592)
    u = hull.speed_from_speed_length_ratio(4.0)
    h = 0.667
    by_hand = 0.3 * h / (1 + 2 * h) * (1.76 - 4.60 / 6 - 2 * math.tan(math.radians(20.0)) ** 3)
    assert ar.savitsky_brown(hull, u, h * hull.beam_m, trim_deg=4.60) / _weight(hull) == pytest.approx(by_hand,
                                                                                                       rel=1e-9)
    assert by_hand == pytest.approx(0.0769, abs=5e-5)
    assert ar.savitsky_trim_deg(hull, u) == pytest.approx(4.48, abs=0.01)
    assert ar.savitsky_brown(hull, u, h * hull.beam_m) / _weight(hull) == pytest.approx(0.0786, abs=5e-4)


@pytest.mark.parametrize(
    "kwargs, words",
    [
        ({"speed_length_ratio": 6.5}, ("V/sqrt(L) = 6.5", "[0, 6]")),
        ({"hs_over_beam": 0.8}, ("H1/3/b = 0.8", "[0, 0.7]", "savitsky-brown-extrapolated")),
        ({"hs_over_beam": 1.1, "extrapolate_wave_height": True}, ("H1/3/b = 1.1", "[0, 1]")),
        ({"trim_deg": 8.0}, ("tau_deg = 8", "[3, 7]")),
        ({"trim_deg": 2.0}, ("tau_deg = 2", "[3, 7]")),
        ({"beam_m": 0.2}, ("L/b = 5.7", "[3, 5]")),
        ({"speed_mps": -1.0}, ("speed_mps",)),
        ({"hs_m": math.nan}, ("hs_m",)),
    ],
)
def test_bad_input_raises_naming_the_parameter_and_the_range(kwargs, words):
    hull = fridsma(20.0, 0.592)
    if "beam_m" in kwargs:
        hull = hull.replace(beam_m=kwargs.pop("beam_m"))
    speed = kwargs.pop("speed_mps", hull.speed_from_speed_length_ratio(kwargs.pop("speed_length_ratio", 4.0)))
    hs = kwargs.pop("hs_m", kwargs.pop("hs_over_beam", 0.5) * hull.beam_m)
    with pytest.raises(ValueError) as info:
        ar.savitsky_brown(hull, speed, hs, **kwargs)
    for word in words:
        assert word in str(info.value)


def test_table_follows_the_regression():
    """The kernel's table (16 points, linear between them) stays within 2 % of the regression's largest
    value over V/√L 2–6 (measured 1.5 %, where the regression rises steeply above V/√L 2) and matches it
    at its points; its speeds run from rest to V/√L 6."""
    for make in HULLS.values():
        hull = make()
        hs = 0.6 * hull.beam_m
        table = ar.savitsky_brown_table(hull, hs)
        assert len(table.speeds_mps) == 16 == RAW_TABLE_SIZE
        assert table.speeds_mps[0] == 0.0 and table.resistance_N[0] == 0.0
        assert hull.speed_length_ratio(table.speeds_mps[-1]) == pytest.approx(6.0, rel=1e-12)
        for u, r in zip(table.speeds_mps, table.resistance_N):
            assert r == ar.savitsky_brown(hull, u, hs)
        speeds = np.linspace(hull.speed_from_speed_length_ratio(2.0), table.speeds_mps[-1], 81)
        exact = np.array([ar.savitsky_brown(hull, u, hs) for u in speeds])
        assert np.max(np.abs([table(u) for u in speeds] - exact)) < 0.02 * exact.max()


def test_table_and_model_names_are_checked():
    with pytest.raises(ValueError, match="strictly increasing"):
        ar.AddedResistanceTable((0.0, 5.0, 5.0), (0.0, 1.0, 2.0))
    with pytest.raises(ValueError, match="2 to 16 points"):
        ar.AddedResistanceTable(tuple(range(17)), tuple(range(17)))
    with pytest.raises(ValueError, match="finite"):
        ar.AddedResistanceTable((0.0, 5.0), (0.0, math.inf))
    with pytest.raises(ValueError, match="not valid"):
        ar.check_model("holtrop")
    with pytest.raises(ValueError, match="AddedResistanceTable"):
        pack(patrol_10m(), added_resistance="savitsky-brown")
    hull = patrol_10m()
    with pytest.raises(ValueError, match="irregular seas"):
        ar.resolve("savitsky-brown", hull, RegularWave(0.5, 30.0))
    assert ar.resolve("savitsky-brown", hull, CalmWater()) is None
    assert ar.resolve(None, hull, IrregularSea("jonswap", 1.0, 6.0)) is None


# --- the kernel ----------------------------------------------------------------------------------
def test_kernel_applies_the_table_along_minus_x_through_the_cg():
    """At one state: the surge row gets −R(ẋ), interpolated as the table's own __call__; towed, the tow force
    grows by exactly R and the heave and pitch accelerations do not move."""
    hull = patrol_10m()
    table = ar.savitsky_brown_table(hull, 1.2)
    eq = calm_water_equilibrium(hull, 12.0, n_strips=30)
    for towed in (12.0, None):
        off = evaluate(pack(hull, n_strips=30, towed_speed_mps=towed), eq.state)
        on = evaluate(pack(hull, n_strips=30, towed_speed_mps=towed, added_resistance=table), eq.state)
        assert off["added_resistance_N"] == 0.0
        assert on["added_resistance_N"] == pytest.approx(table(12.0), rel=1e-12)
        if towed:
            assert on["heave_acc_mps2"] == off["heave_acc_mps2"]
            assert on["pitch_acc_rad_s2"] == off["pitch_acc_rad_s2"]
            assert on["tow_force_N"] - off["tow_force_N"] == pytest.approx(table(12.0), rel=1e-9)
        else:
            assert on["surge_acc_mps2"] < off["surge_acc_mps2"]
    # Held at the ends of the table.
    y = np.array(eq.state)
    for u, expected in ((30.0, table.resistance_N[-1]), (-0.5, 0.0)):
        y[S_U] = u
        assert evaluate(pack(hull, n_strips=30, added_resistance=table), y)["added_resistance_N"] == expected


# --- the default is left exactly as it was --------------------------------------------------------------
def _reference():
    from test_reference_trajectory import REFERENCE, _host_cpu

    if not REFERENCE.exists():
        pytest.skip("no reference file")
    ref = np.load(REFERENCE)
    return ref, str(ref["cpu"]) == _host_cpu()


def _assert_as_reference(value, expected, same_cpu, rtol):
    """Bit for bit where that is defined: on the CPU that wrote the file with the kernel loaded from the
    cache (a kernel compiled in this process rounds a few last bits differently, measured up to 1e-12
    relative, before and after this option alike); else to the reference test's tolerance."""
    if same_cpu and not _compile.compiled_in_process():
        np.testing.assert_array_equal(value, expected)
    else:
        np.testing.assert_allclose(value, expected, rtol=rtol, atol=1e-9)


def test_option_off_reproduces_the_reference_records_and_a_zero_table_is_off():
    """The records of tests/test_reference_trajectory.py (made before the option existed), run again with
    ``added_resistance=None`` spelled out; and a table of zeros gives bit-identical records to no table."""
    ref, same_cpu = _reference()
    model = fridsma(20.0, 0.59)
    u = model.speed_from_speed_length_ratio(6.0)
    wave = RegularWave(0.111 * 2 * model.beam_m, 3 * model.length_m)
    zeros = ar.AddedResistanceTable((0.0, 10.0, 50.0), (0.0, 0.0, 0.0))
    regular = [simulate(model, wave, duration_s=4.0, speed_mps=u, towed=True, added_resistance=a, model="v1")
               for a in (None, zeros)]
    _assert_as_reference(regular[0].diagnostics, ref["regular_diagnostics"], same_cpu, 1e-8)
    boat = patrol_10m()
    sea = IrregularSea("jonswap", 1.5, 6.0, gamma=3.3)
    free = [simulate(boat, sea, duration_s=20.0, speed_mps=15.0, actuators=patrol_10m_actuators(),
                     command=(0.7, 0.05, 0.0), n_strips=30, rng=4, added_resistance=a, model="v1")
            for a in (None, zeros)]
    _assert_as_reference(free[0].states, ref["irregular_states"], same_cpu, 1e-5)
    for off, zero in (regular, free):
        np.testing.assert_array_equal(zero.states, off.states)
        np.testing.assert_array_equal(zero.diagnostics, off.diagnostics)
        np.testing.assert_array_equal(zero.acc_bow_g, off.acc_bow_g)


def test_env_default_is_off_and_matches_the_reference():
    import gymnasium as gym
    from test_reference_trajectory import _actions

    from planing_env.envs import PlaningEnvConfig

    assert PlaningEnvConfig().added_resistance is None
    ref, same_cpu = _reference()
    env = gym.make("PlaningHull-v1", episode_s=10.0, added_resistance=None)
    obs, info = env.reset(seed=0, options={"hs_m": 1.5, "tp_s": 5.5})
    assert "added_resistance" not in info
    fleet = env.unwrapped.fleet
    assert np.all(fleet.batch.params[:, P_RAW_COUNT:] == 0.0)
    rows = [obs]
    for a in _actions(200)[:, 0]:
        obs, _, te, tr, _ = env.step(a)
        rows.append(obs)
        if te or tr:
            break
    _assert_as_reference(np.array(rows), ref["env_obs"], same_cpu, 1e-8)


def test_env_option_builds_the_table_of_each_episode():
    """The env builds each episode's table for its hull and Hs at reset; the boat at the equilibrium throttle
    slows down with it; a sea the regression does not cover raises at construction, naming the field."""
    from planing_env.envs import PlaningEnvConfig
    from planing_env.envs.core import Fleet

    with pytest.raises(ValueError, match="hs_range_m"):
        PlaningEnvConfig(added_resistance="savitsky-brown")  # the default Hs range reaches 2 m = 1.0 b
    with pytest.raises(ValueError, match="regular"):
        PlaningEnvConfig(added_resistance="savitsky-brown", sea="regular")
    with pytest.raises(ValueError, match="not valid"):
        PlaningEnvConfig(added_resistance="savitsky")
    PlaningEnvConfig(added_resistance="savitsky-brown-extrapolated")  # its formulas up to 1.0 b
    speeds = {}
    for model in (None, "savitsky-brown"):
        config = PlaningEnvConfig(added_resistance=model, hs_range_m=(0.3, 1.4), episode_s=10.0)
        fleet = Fleet(config, 1)
        fleet.seed_row(0, 3)
        fleet.reset_rows([0], {"hs_m": 1.2, "tp_s": 6.0, "initial_speed_mps": 15.0})
        params = fleet.batch.params[0]
        if model is None:
            assert np.all(params[P_RAW_COUNT:] == 0.0)
            assert "added_resistance" not in fleet.reset_info(0)
        else:
            expected = pack(config.hull, added_resistance=ar.savitsky_brown_table(config.hull, 1.2)).params
            np.testing.assert_array_equal(params[P_RAW_COUNT:], expected[P_RAW_COUNT:])
            assert fleet.reset_info(0)["added_resistance"] == model
            np.testing.assert_array_equal(fleet._nominal.params[P_RAW_COUNT:], 0.0)  # the nominal is untouched
        rows = np.array([0])
        for _ in range(100):  # 5 s at the equilibrium's actions
            fleet.step_rows(rows)
        speeds[model] = fleet.batch.states[0, S_U]
    assert speeds["savitsky-brown"] < speeds[None] - 0.5


# --- the physics it gives --------------------------------------------------------------------------
def test_towed_tank_model_in_the_severe_sea():
    """Fridsma 20°, LCG 0.592, towed at V/√L 4 in his H1/3 = 0.667 b sea (15 s after the transient, seed 0).

    Asserted: (1) the motions are bit-identical with the option on and off (the force is a mean surge force
    through the CG, and towing prescribes the surge); (2) so at every step the tow force with it is the tow
    force without it plus the table's R_AW(U₀): the mean tow minus calm resistance is exactly S&B's R_AW plus
    the strip theory's own (−0.0141 W here, −0.0144 W over 3 × 100 s), to rounding, far inside the ±25 % of
    R_AW asked for; (3) that total, +0.0645 W, lies within S&B's own scatter (±25 %) of their regression at
    Savitsky's trim (0.0786 W at the short form's 4.48°): the strip theory's negative share takes 18 % of it,
    so the margin is 7 %."""
    hull = fridsma(20.0, 0.592)
    u = hull.speed_from_speed_length_ratio(4.0)
    hs = 0.667 * hull.beam_m
    sea = IrregularSea("pm", hs, 15.63 * math.sqrt(hs / GRAVITY))
    weight = _weight(hull)
    transient = 20.0 * math.sqrt(hull.length_m / GRAVITY)
    off, on = (simulate(hull, sea, duration_s=15.0 + transient, speed_mps=u, towed=True, rng=0, added_resistance=a,
                        model="v1") for a in (None, "savitsky-brown"))
    assert off.status == on.status == STATUS_OK
    np.testing.assert_array_equal(on.states, off.states)
    r_aw = ar.savitsky_brown(hull, u, hs)
    assert on.extra["added_resistance"](u) == pytest.approx(r_aw, rel=1e-12)
    np.testing.assert_allclose(on.diagnostic("tow_force_N") - off.diagnostic("tow_force_N"), r_aw, rtol=0,
                               atol=1e-12 * weight)
    m = off.control_time_s >= transient
    calm = calm_water_equilibrium(hull, u).resistance_N
    own = off.diagnostic("tow_force_N")[m].mean() - calm
    total = on.diagnostic("tow_force_N")[m].mean() - calm
    assert -0.03 * weight < own < 0.0  # the known bias (docs/physics.md §6)
    assert abs(total - (r_aw + own)) < 0.25 * r_aw
    assert abs(total / r_aw - 1.0) < 0.25


def test_fixed_throttle_boat_slows_in_waves_with_the_option():
    """The 10 m boat at throttle 0.6 (12.37 m/s in calm water at 30 strips), JONSWAP Hs 1.2 m, T_p 6 s: the
    strip theory alone runs faster than in calm water (the known bias), with Savitsky & Brown slower
    (measured from 100 to 300 s, 40 strips, seeds 0–2: 13.25–13.44 m/s off, 8.55 m/s on)."""
    hull, hardware = patrol_10m(), patrol_10m_actuators()
    calm = free_running_equilibrium(hull, hardware, throttle=0.6, n_strips=30)
    sea = IrregularSea("jonswap", 1.2, 6.0, gamma=3.3)
    speeds = {}
    for model in (None, "savitsky-brown"):
        hist = simulate(hull, sea, duration_s=60.0, speed_mps=calm.speed_mps, actuators=hardware,
                        command=(0.6, 0.0, 0.0), n_strips=30, rng=0, initial_state=calm.state, added_resistance=model,
                        model="v1")
        assert hist.status == STATUS_OK
        speeds[model] = hist.states[hist.control_time_s >= 40.0, S_U].mean()
    assert speeds[None] > calm.speed_mps
    assert speeds["savitsky-brown"] < calm.speed_mps - 1.0


def test_energy_audit_books_the_added_resistance_as_its_own_group():
    """A free-running boat with the option: the audit still balances, and the new group's power is
    −R_AW(ẋ) ẋ; without the option it is zero."""
    hull, hardware = patrol_10m(), patrol_10m_actuators()
    sea = IrregularSea("jonswap", 1.0, 6.0, gamma=3.3, n_components=12)
    eq = free_running_equilibrium(hull, hardware, throttle=0.6, n_strips=20)
    kw = dict(duration_s=2.0, speed_mps=eq.speed_mps, towed=False, actuators=hardware, n_strips=20,
              command=(0.6, 0.0, 0.0), initial_state=eq.state, rng=0)
    off = energy.audit(hull, sea, **kw)
    on = energy.audit(hull, sea, added_resistance="savitsky-brown", **kw)
    assert off.status == on.status == STATUS_OK
    assert "added_resistance" in energy.WORK_GROUPS
    assert np.all(off.power_W["added_resistance"] == 0.0)
    table = ar.savitsky_brown_table(hull, 1.0)
    expected = -np.interp(on.speed_mps, table.speeds_mps, table.resistance_N) * on.speed_mps
    np.testing.assert_allclose(on.power_W["added_resistance"], expected, rtol=1e-12)
    assert on.work_J["added_resistance"] < 0.0
    assert on.closure_error < 1e-3 and off.closure_error < 1e-3


def test_the_added_resistance_follows_the_seas_ramp():
    """The table's force × (1 − cos(π t / T)) / 2 while t < T = wave_ramp_s, × 1 (exactly) after; without a
    ramp it applies in full from t = 0 as before."""
    hull = patrol_10m()
    table = ar.model_table(ar.SAVITSKY_BROWN_EXTRAPOLATED, hull, 1.5)
    state = calm_water_equilibrium(hull, 15.0, n_strips=20).state
    full = table(15.0)
    assert full > 1000.0
    ramped = pack(hull, n_strips=20, wave_ramp_s=5.0, added_resistance=table)
    for t in (0.0, 1.25, 2.5, 4.0, 5.0, 30.0):
        expected = 0.5 - 0.5 * math.cos(math.pi * t / 5.0) if t < 5.0 else 1.0
        assert evaluate(ramped, state, t)["added_resistance_N"] == pytest.approx(expected * full, rel=1e-12, abs=1e-9)
    assert evaluate(ramped, state, 30.0)["added_resistance_N"] == full
    unramped = pack(hull, n_strips=20, added_resistance=table)
    assert evaluate(unramped, state, 0.0)["added_resistance_N"] == full
