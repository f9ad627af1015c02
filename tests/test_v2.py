"""The -v2 ids: their configuration, the added resistance ramped in from the first step, the speed lost in
waves at fixed throttle, and the faces' model names."""

import json

import gymnasium as gym
import numpy as np
import pytest

import planing_env  # registers the ids
from planing_env.added_resistance import SAVITSKY_BROWN_EXTRAPOLATED, model_table
from planing_env.envs.config import LATEST_VERSION, PlaningEnvConfig, config_for_id, config_for_version
from planing_env.models import model_version
from planing_env.simulation import model_arguments


def test_v2_ids_change_the_dynamics_only():
    assert LATEST_VERSION == 2
    v1, v2 = config_for_version(1), config_for_version(2)
    assert v1 == PlaningEnvConfig() and v1.integrator == "rk4" and v1.added_resistance is None
    assert v2.integrator == "rk3" and v2.added_resistance == SAVITSKY_BROWN_EXTRAPOLATED
    regular = config_for_id("PlaningHullRegular-v2")
    assert regular.sea == "regular" and regular.integrator == "rk3" and regular.added_resistance is None
    # Reward, observation and action as v1's.
    assert v2.reward == v1.reward and v2.with_changes(integrator="rk4", added_resistance=None) == v1
    env1, env2 = gym.make("PlaningHull-v1"), gym.make("PlaningHull-v2")
    assert env2.unwrapped.config == v2 and env1.unwrapped.config == v1
    assert env2.observation_space == env1.observation_space and env2.action_space == env1.action_space
    assert gym.make("PlaningHullRegular-v2").unwrapped.config == regular
    assert planing_env.envs.PlaningHullEnv().config == v2  # the classes' default is the latest id's
    with pytest.raises(ValueError, match="integrator = 'euler' is not valid"):
        PlaningEnvConfig(integrator="euler")
    with pytest.raises(ValueError, match="pass added_resistance=None"):
        v2.with_changes(sea="regular")


def test_the_env_ramps_it_from_the_first_step():
    """The -v2 env with and without the added resistance, same seed and sea, over the first second: the
    speed lost to it is ∫ R_AW f(t) dt / m with the ramp f (3.3% of the unramped R_AW · 1 s / m at T = 5 s)."""
    speeds = {}
    for model in (SAVITSKY_BROWN_EXTRAPOLATED, None):
        env = gym.make("PlaningHull-v2", episode_s=10.0, added_resistance=model, perturbation_scale=0.0)
        env.reset(seed=3, options={"hs_m": 1.5, "tp_s": 6.0, "initial_speed_mps": 15.0})
        for _ in range(20):
            _, _, _, _, info = env.step(np.array([0.2, -1.0], dtype=np.float32))
        speeds[model] = info["speed_mps"]
    config = config_for_version(2)
    r_aw = model_table(SAVITSKY_BROWN_EXTRAPOLATED, config.hull, 1.5)(15.0)
    t = np.linspace(0.0, 1.0, 2001)
    ramped = np.trapezoid(0.5 - 0.5 * np.cos(np.pi * t / 5.0), t) * r_aw / config.hull.mass_kg
    lost = speeds[None] - speeds[SAVITSKY_BROWN_EXTRAPOLATED]
    assert lost == pytest.approx(ramped, rel=0.2), (lost, ramped, r_aw / config.hull.mass_kg)


@pytest.fixture(scope="module")
def speed_loss_rows():
    from planing_env.speed_loss import speed_loss_table

    return speed_loss_table((1, 2), (0.6,), (0.0, 1.0, 1.5, 2.0), (0,), episode_s=100.0, average_from_s=50.0)


def test_the_v2_boat_at_fixed_throttle_is_slower_in_every_sea(speed_loss_rows):
    """Throttle 0.6 (24.0 kn in calm water), JONSWAP T_p 6 s, sea seed 0, mean speed over 50–100 s: the
    -v2 boat loses speed in Hs 1.0, 1.5 and 2.0 m, more the higher the sea, and within 15% of Savitsky &
    Brown's quasi-steady estimate (the strip theory's own mean surge force adds to the regression's); the
    -v1 boat (no added resistance) runs faster in Hs 1.5 m than in calm water."""
    by = {(r["version"], r["hs_m"]): r for r in speed_loss_rows}
    calm = by[2, 0.0]["mean_speed_mps"]
    assert calm == pytest.approx(by[2, 0.0]["calm_speed_mps"], rel=0.01)
    v2 = [by[2, hs]["mean_speed_mps"] for hs in (1.0, 1.5, 2.0)]
    assert v2[0] < calm - 0.5 and v2[0] > v2[1] > v2[2]
    for hs, speed in zip((1.0, 1.5, 2.0), v2):
        estimate = by[2, hs]["regression_speed_mps"]
        assert estimate is not None and abs(speed / estimate - 1.0) < 0.15, (hs, speed, estimate)
        assert by[2, hs]["terminations"] == 0
    assert by[1, 1.5]["mean_speed_mps"] > by[1, 0.0]["mean_speed_mps"]


def test_model_names_resolve_and_are_checked():
    from planing_env.seaway import IrregularSea, RegularWave

    sea = IrregularSea("jonswap", 1.0, 6.0)
    assert model_arguments(None, sea, None, None) == ("rk4", None)
    assert model_arguments("v2", sea, None, None) == ("rk3", SAVITSKY_BROWN_EXTRAPOLATED)
    assert model_arguments("v2", RegularWave(0.5, 30.0), None, None) == ("rk3", None)
    assert model_arguments("v2", sea, "rk4", "savitsky-brown") == ("rk4", "savitsky-brown")
    assert model_arguments("v1", sea, None, None) == ("rk4", None)
    assert model_arguments("v2", sea, None, "none") == ("rk3", None)  # v2's integrator without the empirical term
    assert model_arguments(None, sea, None, "none") == ("rk4", None)
    assert model_version("v2").integrator == config_for_version(2).integrator
    with pytest.raises(ValueError, match=r"model = 'v9' is not valid; choose one of \('v1', 'v2'\)"):
        model_version("v9")


def test_the_simulation_api_defaults_to_the_newest_model():
    """simulate's default is model=LATEST_MODEL (RK3 and the extrapolated S&B term in an irregular sea);
    model="v1" is RK4 without added resistance, bit for bit; added_resistance="none" keeps v2's RK3 alone."""
    import inspect

    from planing_env.actuators import patrol_10m_actuators
    from planing_env.hull import patrol_10m
    from planing_env.layout import S_U
    from planing_env.models import LATEST_MODEL
    from planing_env.seaway import IrregularSea
    from planing_env.simulation import irregular_sea_statistics, regular_wave_response, simulate

    assert LATEST_MODEL == "v2"
    for face in (simulate, regular_wave_response, irregular_sea_statistics):
        assert inspect.signature(face).parameters["model"].default == LATEST_MODEL, face.__name__
    boat, sea = patrol_10m(), IrregularSea("jonswap", 1.0, 6.0, n_components=20)
    kw = dict(duration_s=2.0, speed_mps=15.0, actuators=patrol_10m_actuators(), command=(0.7, 0.0, 0.0),
              n_strips=20, rng=1)
    default, latest = simulate(boat, sea, **kw), simulate(boat, sea, model=LATEST_MODEL, **kw)
    np.testing.assert_array_equal(default.states, latest.states)
    assert default.extra["integrator"] == "rk3"
    assert default.extra["added_resistance"](15.0) == model_table(SAVITSKY_BROWN_EXTRAPOLATED, boat, 1.0)(15.0) > 0
    v1 = simulate(boat, sea, model="v1", **kw)
    bare = simulate(boat, sea, model=None, integrator="rk4", added_resistance=None, **kw)
    np.testing.assert_array_equal(v1.states, bare.states)
    assert v1.extra["integrator"] == "rk4" and "added_resistance" not in v1.extra
    plain = simulate(boat, sea, added_resistance="none", **kw)
    np.testing.assert_array_equal(plain.states, simulate(boat, sea, model=None, integrator="rk3", **kw).states)
    assert plain.extra["integrator"] == "rk3" and "added_resistance" not in plain.extra
    assert default.states[-1, S_U] < plain.states[-1, S_U]  # the free boat slowed by the empirical term
    assert not np.array_equal(plain.states, v1.states)  # RK3 against RK4
    stats = irregular_sea_statistics(boat, 15.0, sea, duration_s=3.0, transient_s=0.5, n_strips=20,
                                     added_resistance="none")
    assert "added_resistance_N" not in stats


def test_validate_takes_the_model_by_name_and_records_it(monkeypatch, tmp_path, capsys):
    """`validate --model v1` (and its default, v2) reaches every table's computation and is recorded in the
    payload and the report; the tables' work is stubbed here (tests/test_validation.py runs the real one)."""
    from planing_env import drop_test, validation, validation_seas
    from planing_env.agents import reward_audit
    from planing_env.cli import main

    seen = []

    def recorder(name, result):
        def stub(*args, model, **kwargs):
            seen.append((name, model))
            return result
        return stub

    monkeypatch.setattr(validation, "response_comparison", recorder("responses", []))
    monkeypatch.setattr(validation, "calm_water_comparison", lambda **kwargs: [])
    monkeypatch.setattr(validation_seas, "seaway_comparison", recorder("seaway", []))
    monkeypatch.setattr(validation_seas, "severe_seas", recorder("severe", []))
    monkeypatch.setattr(validation_seas, "severe_seas_text", lambda rows: "severe")
    monkeypatch.setattr(reward_audit, "reward_audit", lambda **kwargs: [])
    monkeypatch.setattr(reward_audit, "reward_audit_text", lambda rows: "")
    monkeypatch.setattr(drop_test, "drop_test_comparison", lambda: [])
    monkeypatch.setattr(drop_test, "drop_test_comparison_text", lambda rows: "")
    for extra, model in ((["--model", "v1"], "v1"), ([], "v2")):
        seen.clear()
        out = tmp_path / model
        assert main(["validate", "--quick", "--no-plots", "--seaway", "--out", str(out), "--json", *extra]) == 0
        payload = json.loads(capsys.readouterr().out)
        assert payload["model"] == model
        assert seen == [("responses", model), ("seaway", model), ("severe", model)]
        assert json.loads((out / "report.json").read_text())["model"] == model
        assert f"model {model} (RK{4 if model == 'v1' else 3}," in (out / "report.md").read_text()
    # Without --quick: the model checks and the env discretisation's convergence rows, on the model named.
    from planing_env import benchmark

    monkeypatch.setattr(validation, "model_checks", recorder("checks", {"resonant_pitch_ratio": 2.2}))
    monkeypatch.setattr(benchmark, "model_convergence", lambda model: [{"integrator": model_version(model).integrator}])
    seen.clear()
    assert main(["validate", "--no-plots", "--out", str(tmp_path / "full"), "--json", "--model", "v1"]) == 0
    checks = json.loads(capsys.readouterr().out)["checks"]
    assert seen == [("responses", "v1"), ("checks", "v1")] and checks["convergence"] == [{"integrator": "rk4"}]
    with pytest.raises(SystemExit):
        main(["validate", "--quick", "--model", "v0"])
    assert "--model" in capsys.readouterr().err


def test_cli_model_option(capsys):
    from planing_env.cli import main

    args = ["irregular", "--hull", "patrol-10m", "--speed", "15", "--hs", "1.0", "--duration", "10", "--json"]
    assert main(args) == 0
    v2 = json.loads(capsys.readouterr().out)
    assert v2["model"] == "v2" and v2["added_resistance"] == SAVITSKY_BROWN_EXTRAPOLATED
    assert v2["added_resistance_N"] > 0
    assert main([*args, "--model", "v1"]) == 0
    v1 = json.loads(capsys.readouterr().out)
    assert v1["model"] == "v1" and "added_resistance" not in v1
    assert main([*args, "--added-resistance", "none"]) == 0
    assert "added_resistance" not in json.loads(capsys.readouterr().out)
    with pytest.raises(SystemExit):
        main([*args, "--model", "v7"])
    assert "--model" in capsys.readouterr().err
    for bad, word in ((["--hs", "2.5"], "--hs"), (["--throttle", "1.5"], "--throttle"), (["--tp", "3"], "--tp"),
                      (["--models", "v0"], "--models"), (["--average-from-s", "500"], "--average-from-s")):
        assert main(["speed-loss", *bad]) == 2
        assert word in capsys.readouterr().err
