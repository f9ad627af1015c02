"""Every script in examples/ runs as a newcomer would run it (``python examples/X.py --fast --out DIR``),
writes its picture and its JSON summary, and prints numbers in physical ranges."""

import json
import math
import os
import subprocess
import sys
from pathlib import Path

import numpy as np
import pytest

from planing_env.units import KNOT

EXAMPLES = Path(__file__).resolve().parent.parent / "examples"


def run_example(name: str, out: Path, *extra: str) -> dict:
    """Run examples/<name>.py --fast --out <out>; return its JSON summary (<name>.json unless renamed)."""
    env = dict(os.environ, MPLBACKEND="Agg")
    cmd = [sys.executable, str(EXAMPLES / f"{name}.py"), "--fast", "--out", str(out), *extra]
    proc = subprocess.run(cmd, capture_output=True, text=True, timeout=600, env=env, cwd=out)
    assert proc.returncode == 0, f"{' '.join(cmd)} failed:\n{proc.stdout}\n{proc.stderr}"
    assert "wrote" in proc.stdout  # each example ends by saying what it wrote
    return json.loads((out / f"{name}.json").read_text())


def assert_picture(path: Path, min_size=(200, 300)):
    """A PNG that exists, has a sensible size and is not blank."""
    import matplotlib.image as mpimg

    assert path.is_file(), path
    img = mpimg.imread(path)
    assert img.shape[0] >= min_size[0] and img.shape[1] >= min_size[1], img.shape
    rgb = img[..., :3]
    assert rgb.std() > 0.02, f"{path.name} looks blank (std {rgb.std():.4f})"
    non_white = np.mean(np.any(rgb < 0.9, axis=-1))
    assert non_white > 0.01, f"{path.name}: only {non_white:.2%} of the pixels are drawn"


def assert_finite(value, where="summary"):
    """Every number in a JSON tree is finite."""
    if isinstance(value, dict):
        for k, v in value.items():
            assert_finite(v, f"{where}.{k}")
    elif isinstance(value, list):
        for i, v in enumerate(value):
            assert_finite(v, f"{where}[{i}]")
    elif isinstance(value, float):
        assert math.isfinite(value), f"{where} = {value}"


def test_every_example_is_tested():
    scripts = {p.stem for p in EXAMPLES.glob("*.py")}
    tested = {"quickstart", "regular_wave_response", "irregular_sea_statistics", "custom_hull", "train_sac",
              "record_video", "train_rllib"}
    assert scripts == tested
    assert (EXAMPLES / "custom_hull.toml").is_file()


def test_quickstart(tmp_path):
    s = run_example("quickstart", tmp_path)
    assert_finite(s)
    assert_picture(tmp_path / "quickstart.png")
    m = s["metrics"]
    assert s["steps"] == 300 and m["termination_reason"] == "time_limit"  # 15 s at 20 Hz, no blow-over
    assert 14.5 < m["duration_s"] < 15.5
    assert 20 * KNOT < m["mean_speed_mps"] < 40 * KNOT
    assert 100.0 < m["distance_m"] < 400.0
    assert 0.0 < m["wk_rms_crew_m_s2"] < 20.0 and 0.0 < m["vdv_crew_m_s175"] < 200.0
    assert 0.0 <= m["a1_10_cg_g"] <= m["a1_10_bow_g"] < 20.0  # the bow takes the harder impacts
    assert -2000.0 < s["episode_return"] < 300 * 1.5  # below the best possible return


def test_regular_wave_response(tmp_path):
    s = run_example("regular_wave_response", tmp_path)
    assert_finite(s)
    assert_picture(tmp_path / "regular_wave_response.png")
    rows = s["comparison"]
    assert [r["wavelength_over_length"] for r in rows] == [1.0, 2.0, 3.0, 4.0, 6.0]
    for r in rows:
        assert 0.0 < r["heave_ratio"] < 2.0 and 0.0 < r["pitch_ratio"] < 2.0
        assert 0.0 < r["cg_acc_g"] < r["bow_acc_g"] < 3.0
        assert r["fridsma_heave_ratio"] is not None and r["zarnick_heave_ratio"] is not None
    long = rows[-1]  # long waves: the boat follows the surface, heave ratio near 1
    assert 0.8 < long["heave_ratio"] < 1.4 and abs(long["heave_ratio"] - long["zarnick_heave_ratio"]) < 0.1
    assert len(s["curve"]) == 6


def test_irregular_sea_statistics(tmp_path):
    s = run_example("irregular_sea_statistics", tmp_path)
    assert_finite(s)
    assert_picture(tmp_path / "irregular_sea_statistics.png")
    assert abs(s["hs_of_synthesised_record_m"] / s["hs_m"] - 1.0) < 0.1
    for run in (s["towed"], s["free_running"]):
        assert 0.1 < run["a1_10_cg_g"] < run["a1_10_bow_g"] < 20.0
        assert run["a1_3_cg_g"] <= run["a1_10_cg_g"]
        assert run["n_impacts_bow"] > 20  # one per wave encounter or so, ~1.3 Hz over 60 s
        assert 0.0 < run["significant_heave_m"] < 2.0 and 0.5 < run["mean_trim_deg"] < 10.0
    assert s["towed"]["mean_speed_mps"] == pytest.approx(30 * KNOT, rel=1e-6)
    # The simulation API's default model (v2) adds Savitsky & Brown's added resistance: at the calm-water
    # throttle of 30 kn the free boat slows in the Hs 0.6 m sea (21.6 kn measured, --fast), as a boat does.
    assert 15 * KNOT < s["free_running"]["mean_speed_mps"] < 28 * KNOT
    assert 0.3 < s["free_running_throttle"] < 1.0


def test_custom_hull(tmp_path):
    s = run_example("custom_hull", tmp_path)
    assert_finite(s)
    assert_picture(tmp_path / "custom_hull.png")
    assert s["hull"]["name"] == "workboat-8m" and len(s["hull"]["station_x_m"]) == 6
    for rows in s["calm_water"].values():
        assert [r["speed_kn"] for r in rows] == [20.0, 30.0, 40.0]
        trims = [r["trim_deg"] for r in rows]
        assert all(0.5 < t < 10.0 for t in trims) and trims == sorted(trims, reverse=True)  # trim falls with speed
        assert all(0.05 < r["resistance_over_weight"] < 0.4 and r["cg_rise_m"] > 0.0 for r in rows)
    for points in s["regular_waves"]["points"].values():
        assert [p["wavelength_over_length"] for p in points] == [1.0, 2.0, 3.0, 6.0]
        assert 0.8 < points[-1]["heave_ratio"] < 1.5
        assert all(0.0 < p["cg_acc_g"] < 10.0 and 0.0 < p["bow_acc_g"] < 20.0 for p in points)


def test_train_sac(tmp_path):
    s = run_example("train_sac", tmp_path)
    assert_finite(s)
    assert s["timesteps"] == 3000
    assert (tmp_path / "sac_model.zip").stat().st_size > 10_000
    assert (tmp_path / "vecnormalize.pkl").is_file()
    assert set(s["policies"]) == {"SAC", "damping"}  # the controller by its registry name
    for policy in s["policies"].values():
        assert len(policy["episodes"]) == 2
        assert [e["seed"] for e in policy["episodes"]] == s["seeds"]
        mean = policy["mean"]
        assert mean["return"] < 400 * 1.5  # 20 s × 20 Hz × best step reward
        assert 0.0 < mean["mean_speed_mps"] < 25.0
    # Both policies met the same seas: same seeds, same episode length.
    durations = {tuple(e["duration_s"] for e in p["episodes"]) for p in s["policies"].values()}
    assert all(d <= 20.0 + 1e-6 for ds in durations for d in ds)


def test_train_rllib(tmp_path):
    pytest.importorskip("ray.rllib", reason="the rllib extra is not installed (pip install planing-env[rllib])")
    s = run_example("train_rllib", tmp_path)
    assert_finite(s)
    assert s["iterations"] == 1 and s["num_env_runners"] == 2 and s["envs_per_runner"] == 2
    (row,) = s["history"]
    assert row["env_steps"] >= 800 and row["episodes"] >= 4  # 200 steps per hull: one 10 s episode each
    assert row["episode_len_mean"] == 200.0 and row["episode_return_mean"] < 200 * 1.5
    # Each runner's hulls got their own block of seeds: no two hulls of the run on the same sea.
    seeds = [r["seeds"] for r in s["runner_seeds"]]
    assert [r["worker_index"] for r in s["runner_seeds"]] == [1, 2]
    assert seeds == [[2, 3], [4, 5]]  # num_envs · (seed + runner index) + hull index, seed 0
    assert (tmp_path / "rllib_checkpoint" / "rllib_checkpoint.json").is_file()


def test_train_rllib_without_the_extra_says_so(tmp_path):
    try:
        import ray.rllib  # noqa: F401
    except ImportError:
        pass
    else:
        pytest.skip("the rllib extra is installed: test_train_rllib runs the example")
    proc = subprocess.run([sys.executable, str(EXAMPLES / "train_rllib.py"), "--fast", "--out", str(tmp_path)],
                          capture_output=True, text=True, timeout=120, cwd=tmp_path)
    assert proc.returncode == 1 and "pip install" in proc.stderr and "rllib" in proc.stderr


@pytest.mark.parametrize("gif", [False, True], ids=["mp4", "gif"])
def test_record_video(tmp_path, gif):
    s = run_example("record_video", tmp_path, *(["--gif"] if gif else []))
    assert_finite(s)
    assert_picture(tmp_path / "record_video.png")
    video = tmp_path / s["video"]
    data = video.read_bytes()
    assert len(data) > 10_000 and len(data) == s["bytes"]
    if gif:
        assert video.suffix == ".gif" and data[:6] == b"GIF89a"
    else:
        assert video.suffix == ".mp4" and data[4:8] == b"ftyp"  # the ISO base media file signature
    assert s["steps"] == 60 and s["frame_shape"] == [360, 640, 3]
