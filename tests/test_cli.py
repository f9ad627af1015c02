"""The command line: JSON contracts, bad arguments (one line, exit 2)."""

import json
import subprocess
import sys

import pytest

from planing_env.cli import main


def run_cli(capsys, *args):
    code = main(list(args))
    out, err = capsys.readouterr()
    return code, out, err


def test_equilibrium_json(capsys):
    code, out, _ = run_cli(capsys, "equilibrium", "--hull", "fridsma-20", "--lcg", "0.62",
                           "--speed-length-ratio", "4", "--json")
    assert code == 0
    d = json.loads(out)
    for key in ("trim_deg", "cg_rise_m", "resistance_N", "wetted_keel_length_m", "wetted_chine_length_m"):
        assert key in d
    assert 3.0 < d["trim_deg"] < 9.0 and d["resistance_N"] > 0


def test_equilibrium_free_running_with_tab(capsys):
    code, out, _ = run_cli(capsys, "equilibrium", "--hull", "patrol-10m", "--throttle", "0.8", "--tab-deg", "4",
                           "--json")
    assert code == 0
    d = json.loads(out)
    assert 10.0 < d["speed_mps"] < 25.0
    assert d["tab_deg"] == pytest.approx(4.0)
    assert abs(d["tow_force_N"]) < 1e-3 * d["resistance_N"]


def test_speed_against_throttle_table(capsys):
    code, out, _ = run_cli(capsys, "equilibrium", "--hull", "patrol-10m", "--throttle", "0.5,0.9", "--tab-deg", "0,4",
                           "--json")
    assert code == 0
    rows = json.loads(out)["table"]
    assert len(rows) == 4
    assert rows[0]["speed_mps"] < rows[1]["speed_mps"]  # more throttle, more speed
    assert rows[2]["trim_deg"] < rows[0]["trim_deg"]  # tabs trim the bow down


def test_rao_json(capsys):
    code, out, _ = run_cli(capsys, "rao", "--hull", "fridsma-20", "--lcg", "0.62", "--speed-length-ratio", "6",
                           "--wave-height-over-beam", "0.111", "--wavelength-over-length", "2,4", "--json")
    assert code == 0
    d = json.loads(out)
    assert [p["wavelength_over_length"] for p in d["points"]] == [2.0, 4.0]
    for p in d["points"]:
        for key in ("heave_ratio", "pitch_ratio", "cg_acc_g", "bow_acc_g", "mean_trim_deg"):
            assert key in p
    assert d["points"][1]["pitch_ratio"] == pytest.approx(2.2, abs=0.15)


def test_irregular_json(capsys):
    code, out, _ = run_cli(capsys, "irregular", "--hull", "fridsma-20", "--lcg", "0.592", "--speed-length-ratio",
                           "4", "--hs-over-beam", "0.444", "--spectrum", "pm", "--duration", "30", "--seed", "0",
                           "--json")
    assert code == 0
    d = json.loads(out)
    for key in ("mean_peak_cg_g", "mean_peak_bow_g", "a1_10_cg_g", "a1_10_bow_g", "rms_cg_g", "rms_bow_g",
                "significant_heave_m", "significant_pitch_deg", "mean_trim_deg", "n_impacts", "max_bow_g", "max_cg_g",
                "airborne_share"):
        assert key in d
    assert d["a1_10_bow_g"] > d["a1_10_cg_g"] > 0 and d["n_impacts"] > 10
    # The worst single impact after the low-pass, not a raw physics-rate sample.
    assert d["max_bow_g"] >= d["a1_10_bow_g"] and d["max_cg_g"] >= d["a1_10_cg_g"]
    assert 0.0 <= d["airborne_share"] < 1.0


def test_irregular_with_the_empirical_added_resistance(capsys):
    """Towed, the option leaves the motions alone and adds S&B's R_AW to the tow force (docs/physics.md §5)."""
    from planing_env.added_resistance import savitsky_brown
    from planing_env.hull import fridsma

    args = ["irregular", "--hull", "fridsma-20", "--lcg", "0.592", "--speed-length-ratio", "4", "--hs-over-beam",
            "0.667", "--spectrum", "pm", "--duration", "5", "--seed", "0", "--json"]
    code, out, _ = run_cli(capsys, *args, "--added-resistance", "none")  # (the v2 model's default is on)
    assert code == 0
    off = json.loads(out)
    assert "added_resistance_N" not in off and "mean_tow_force_N" not in off
    code, out, _ = run_cli(capsys, *args, "--added-resistance", "savitsky-brown")
    assert code == 0
    on = json.loads(out)
    hull = fridsma(20.0, 0.592)
    expected = savitsky_brown(hull, hull.speed_from_speed_length_ratio(4.0), 0.667 * hull.beam_m)
    assert on["added_resistance"] == "savitsky-brown"
    assert on["added_resistance_N"] == pytest.approx(expected, rel=1e-12)
    assert on["mean_tow_force_N"] > on["added_resistance_N"] > 0.0
    assert on["a1_10_bow_g"] == off["a1_10_bow_g"] and on["mean_trim_deg"] == off["mean_trim_deg"]


def test_hull_file(capsys, tmp_path):
    f = tmp_path / "hull.toml"
    f.write_text("length_m = 6.0\nbeam_m = 1.8\ndeadrise_deg = 20\nmass_kg = 1400\nlcg_from_stem = 0.62\n"
                 "vcg_m = 0.5\npitch_gyradius_m = 1.5\n")
    code, out, _ = run_cli(capsys, "equilibrium", "--hull-file", str(f), "--speed", "12", "--json")
    assert code == 0 and json.loads(out)["trim_deg"] > 0


@pytest.mark.parametrize(
    "args, word",
    [
        (["equilibrium", "--hull", "nope", "--speed", "3"], "nope"),
        (["equilibrium", "--hull", "fridsma-20", "--speed", "-3"], "--speed"),
        (["equilibrium", "--hull", "fridsma-20", "--lcg", "1.4", "--speed", "3"], "lcg"),
        (["rao", "--speed-length-ratio", "4", "--wave-height-over-beam", "-1"], "wave-height"),
        (["rao", "--speed-length-ratio", "4", "--wavelength-over-length", "0.01"], "--wavelength-over-length"),
        (["equilibrium", "--hull-file", "/nonexistent.toml", "--speed", "3"], "does not exist"),
        (["irregular", "--speed-length-ratio", "4", "--hs-over-beam", "0.8", "--added-resistance", "savitsky-brown"],
         "H1/3/b = 0.8"),
        (["irregular", "--speed-length-ratio", "6.5", "--added-resistance", "savitsky-brown"], "V/sqrt(L) = 6.5"),
    ],
)
def test_bad_arguments_give_one_line_and_exit_2(capsys, args, word):
    code, out, err = run_cli(capsys, *args)
    assert code == 2
    assert word in err
    assert len(err.strip().splitlines()) == 1
    assert "Traceback" not in err


def test_console_script_runs_and_argparse_errors_exit_2():
    ok = subprocess.run([sys.executable, "-m", "planing_env.cli", "--version"], capture_output=True, text=True)
    assert ok.returncode == 0 and "planing-env" in ok.stdout
    bad = subprocess.run([sys.executable, "-m", "planing_env.cli", "rao"], capture_output=True, text=True)
    assert bad.returncode == 2 and "Traceback" not in bad.stderr


def test_results_file_of_the_speed_table(capsys, tmp_path):
    from planing_env.results import read_results
    from tools.readme import render_speed

    path = tmp_path / "speed.json"
    code, out, _ = run_cli(capsys, "equilibrium", "--hull", "patrol-10m", "--throttle", "0.5,0.9", "--tab-deg", "0,4",
                           "--results", str(path))
    assert code == 0 and "speed against throttle" in out
    doc = read_results(path)
    assert doc["command"] == ("planing-env equilibrium --hull patrol-10m --throttle 0.5,0.9 --tab-deg 0,4 "
                              f"--results {path}")
    assert doc["table"] == "speed_table" and len(doc["data"]["table"]) == 4
    table = render_speed({"speed_table": doc})
    assert "| throttle | 0.5 | 0.9 |" in table and "| trim, tabs 4° (°) |" in table
    code, _, err = run_cli(capsys, "equilibrium", "--hull", "patrol-10m", "--throttle", "0.5", "--results", str(path))
    assert code == 2 and "several --throttle" in err


def test_evaluate_speed_matched_results_file(capsys, tmp_path):
    from planing_env.results import read_results
    from tools.readme import render_results

    path = tmp_path / "evaluate_fixed.json"
    code, out, _ = run_cli(capsys, "evaluate", "--controller", "fixed", "--grid", "smoke", "--speed-matched",
                           "--results", str(path))
    assert code == 0
    doc = read_results(path)
    names = [r["controller"] for r in doc["data"]["results"]]
    assert names[0] == "fixed" and names[1].startswith("pi@") and names[2].startswith("damping@")
    table = render_results({"evaluate_fixed": doc})
    assert table.count("\n| ") == 4 and "`smoke` grid v1, model `PlaningHull-v2` (1 run of 30 s" in table


def test_compile_loads_every_env_kernel_and_names_the_cache(capsys):
    from planing_env import kernel
    from planing_env._compile import cache_dir

    assert main(["compile", "--json"]) == 0
    out = json.loads(capsys.readouterr().out)
    assert out["cache_dir"] == (str(cache_dir()) if cache_dir() else None)
    assert 0.0 < out["single_env_s"] <= out["total_s"]
    # Both kernels of the vector env are ready: a training run's measured thread choice compiles nothing.
    assert kernel.advance.signatures and kernel.advance_parallel.signatures
