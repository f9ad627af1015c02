"""Physics validated against data: Fridsma (1969) measurements, Zarnick (1978) computation, Savitsky via
openplaning. Tolerances are stated with each test; known deviations of the model are asserted at the
level the model reaches and explained."""

import json
import math
from importlib import resources

import pytest

from planing_env.actuators import savitsky1976_actuators
from planing_env.equilibrium import calm_water_equilibrium
from planing_env.forces import evaluate
from planing_env.hull import fridsma, savitsky1976
from planing_env.layout import S_PITCH, pack
from planing_env.simulation import regular_wave_response
from planing_env.validation import (
    calm_water_comparison,
    fridsma_case,
    response_comparison,
    run_validation,
    savitsky_condition,
)


@pytest.fixture(scope="module")
def responses():
    return response_comparison()


def test_reproduces_zarnick_computed_ratios(responses):
    """Prismatic bow, Zarnick's coefficients: within 0.10 of his computed heave and pitch ratios.

    Known deviation: at λ/L = 1 our heave ratio is 0.24 against Zarnick's 0.12 (Fridsma measured 0.18;
    the digitised values carry ±0.05). The model is converged there (strips and steps), the pitch ratio
    agrees, and the deviation is asserted at 0.13 so that any change shows.
    """
    for r in responses:
        tol_heave = 0.13 if r["wavelength_over_length"] == 1.0 else 0.10
        assert abs(r["heave_ratio"] - r["zarnick_heave_ratio"]) <= tol_heave, r
        assert abs(r["pitch_ratio"] - r["zarnick_pitch_ratio"]) <= 0.10, r


def test_against_fridsma_measurements_within_30_percent_for_long_waves(responses):
    for r in responses:
        if r["wavelength_over_length"] < 2.0:
            continue
        assert r["heave_ratio"] == pytest.approx(r["fridsma_heave_ratio"], rel=0.30), r
        assert r["pitch_ratio"] == pytest.approx(r["fridsma_pitch_ratio"], rel=0.30), r


def test_accelerations_fall_with_wavelength_and_bow_exceeds_cg(responses):
    """The measured trend: both accelerations fall as waves lengthen, the bow above the CG."""
    cg = [r["cg_acc_g"] for r in responses]
    bow = [r["bow_acc_g"] for r in responses]
    assert all(a > b for a, b in zip(cg, cg[1:]))
    assert all(a > b for a, b in zip(bow, bow[1:]))
    assert all(b > c for b, c in zip(bow, cg))
    for r in responses:  # long waves: within 0.1 g or 30% of the measurement, whichever is larger
        if r["wavelength_over_length"] >= 2:
            for key in ("cg_acc_g", "bow_acc_g"):
                measured = r["fridsma_" + key]
                assert abs(r[key] - measured) <= max(0.1, 0.3 * measured), (key, r)


def test_two_u_theta_dot_terms_give_the_resonant_pitch():
    """docs/physics.md §4: Fridsma 20°, V/√L = 6, λ/L = 4 gives a pitch ratio of 2.2 with both Uθ̇ terms
    (4.1 if one is dropped)."""
    hull = fridsma(20.0, 0.62)
    speed = hull.speed_from_speed_length_ratio(6.0)
    (p,) = regular_wave_response(hull, speed, 0.111 * hull.beam_m, [4.0])
    assert p.pitch_ratio == pytest.approx(2.2, abs=0.15)


def test_calm_water_against_fridsma():
    """Calm water at V/√L = 4: trim within 2.5°, resistance within 20% of Fridsma's measurement."""
    (row,) = calm_water_comparison(ratios=(4.0,))
    assert abs(row["trim_deg"] - row["fridsma_trim_deg"]) <= 2.5
    assert row["resistance_over_weight"] == pytest.approx(row["fridsma_resistance_over_weight"], rel=0.20)
    assert 0.0 < row["cg_rise_over_beam"] < 0.2


def test_calm_water_against_savitsky_through_openplaning():
    """V/√L = 3…6: trim within 2.5° of Savitsky; resistance within 20% from V/√L = 3.5 on.

    Known deviation: at V/√L = 3 our resistance is 26% below Savitsky's. Zarnick's buoyancy is vertical,
    so the 60% of the weight it carries at C_V = 2 brings no drag, while Savitsky's pressure lift acts
    normal to the bottom (its drag is Δ tan τ). Asserted at 30% there.
    """
    rows = calm_water_comparison(ratios=(3.0, 3.5, 4.0, 5.0, 6.0))
    for row in rows:
        assert abs(row["trim_deg"] - row["savitsky_trim_deg"]) <= 2.5, row
        tol = 0.30 if row["speed_length_ratio"] < 3.5 else 0.20
        assert row["resistance_over_weight"] == pytest.approx(row["savitsky_resistance_over_weight"], rel=tol), row
    # Both say trim falls with speed past the hump, and the two converge at high speed.
    assert rows[-1]["trim_deg"] < rows[2]["trim_deg"]
    gaps = [abs(r["trim_deg"] - r["savitsky_trim_deg"]) for r in rows]
    assert gaps[-1] < gaps[0]


def test_openplaning_is_installed_and_called_as_in_the_savitsky_example():
    """The shared file's numbers within 3%: its thrust geometry (ε, thrust point) is not recorded, and
    with ε = 0 at the transom keel openplaning gives τ = 2.95° against the file's 2.88°."""
    data = json.loads(resources.files("planing_env.data").joinpath("savitsky1976_example.json").read_text())
    inp, out = data["inputs"], data["outputs"]
    boat = savitsky_condition(savitsky1976(), inp["speed_m_s"], tab_chord_m=inp["flap_chord_m"],
                              tab_span_ratio=inp["flap_span_over_beam"], tab_deg=inp["flap_deflection_deg"],
                              h_sig_m=inp["H_sig_m"], wetted_lengths_type=3, hull_roughness_m=150e-6)
    assert boat.tau == pytest.approx(out["trim_deg"], rel=0.03)
    assert boat.z_wl == pytest.approx(out["z_wl_m"], rel=0.03)
    assert -boat.thrust_force[0] == pytest.approx(out["resistance_N"], rel=0.03)
    assert boat.avg_impact_acc[0] == pytest.approx(out["n_cg_g"], rel=0.03)
    assert boat.avg_impact_acc[1] == pytest.approx(out["n_bow_g"], rel=0.03)


def test_flap_force_matches_openplaning():
    """The kernel's Savitsky & Brown flap lift at the example's speed, trim, chord, span and deflection."""
    data = json.loads(resources.files("planing_env.data").joinpath("savitsky1976_example.json").read_text())
    inp = data["inputs"]
    hull = savitsky1976()
    act = savitsky1976_actuators()
    boat = savitsky_condition(hull, inp["speed_m_s"], tab_chord_m=inp["flap_chord_m"],
                              tab_span_ratio=inp["flap_span_over_beam"], tab_deg=inp["flap_deflection_deg"],
                              wetted_lengths_type=3)
    eq = calm_water_equilibrium(hull, inp["speed_m_s"], actuators=act,
                                    tab_rad=math.radians(inp["flap_deflection_deg"]))
    state = list(eq.state)
    state[S_PITCH] = math.radians(boat.tau)  # same trim as the peer
    ours = evaluate(pack(hull, actuators=act, towed_speed_mps=inp["speed_m_s"]), state)
    lift_peer, drag_peer = boat.flap_force[1], boat.flap_force[0]
    assert ours["tab_lift_N"] == pytest.approx(lift_peer, rel=0.05)
    assert ours["tab_drag_N"] == pytest.approx(drag_peer, rel=0.05)


def test_tabs_trim_the_bow_down_like_savitsky_and_within_1p5_degrees_on_the_example_boat():
    data = json.loads(resources.files("planing_env.data").joinpath("savitsky1976_example.json").read_text())
    inp, out = data["inputs"], data["outputs"]
    hull = savitsky1976()
    act = savitsky1976_actuators()
    trims, peer = [], []
    for tab in (0.0, 2.5, 5.0):
        trims.append(calm_water_equilibrium(hull, inp["speed_m_s"], actuators=act,
                                                tab_rad=math.radians(tab)).trim_deg)
        peer.append(savitsky_condition(hull, inp["speed_m_s"], tab_chord_m=inp["flap_chord_m"],
                                       tab_span_ratio=1.0, tab_deg=tab, wetted_lengths_type=3).tau)
    assert trims[0] > trims[1] > trims[2]
    assert peer[0] > peer[1] > peer[2]
    assert abs(trims[2] - out["trim_deg"]) <= 1.5


@pytest.mark.slow
def test_converged_in_strips_and_time_step():
    """Doubling the strips and halving the substep changes the ratios by at most 0.02."""
    hull, speed, height, _ = fridsma_case()
    base = regular_wave_response(hull, speed, height, [1.0, 2.0, 4.0], n_strips=40)
    fine = regular_wave_response(hull, speed, height, [1.0, 2.0, 4.0], n_strips=80,
                                 substep_s=0.5 * min(1e-3, 0.25 * hull.length_m / 40 / speed))
    for a, b in zip(base, fine):
        assert abs(a.heave_ratio - b.heave_ratio) <= 0.02
        assert abs(a.pitch_ratio - b.pitch_ratio) <= 0.02


def test_validation_report_writes_its_files(tmp_path):
    report = run_validation(tmp_path, plots=True, quick=True)
    for name in ("report.md", "report.json", "response_vs_wavelength.png", "time_history_lambda2.png"):
        assert (tmp_path / name).stat().st_size > 1000
    assert "Zarnick" in (tmp_path / "report.md").read_text()
    assert len(report.responses) == 5
    # the newest model by default, recorded in the payload and the report
    assert report.as_dict()["model"] == json.loads((tmp_path / "report.json").read_text())["model"] == "v2"
    assert "model v2 (RK3," in (tmp_path / "report.md").read_text()
