"""Reference trajectories: a refactor must leave every number where it was.

``tests/data/reference_trajectories.npz`` holds records made by this file's ``make()``: an env rollout, a
vector-env rollout, a towed regular-wave record, an irregular-sea record and calm-water equilibria. The
test recomputes them in a new process and asserts them bit for bit on the CPU that wrote them when that
process loaded the kernels from numba's cache (as every process does: a cache miss is filled by a child
process, see ``planing_env._compile``), and to 1e-8 (1e-5 for the long irregular record) otherwise:
numba compiles for the host, so another CPU may vectorise, and round, differently, and a kernel compiled
in the process itself rounds some last bits differently from the same kernel loaded from the cache.

A deliberate change of the physics regenerates the file: ``python tests/test_reference_trajectory.py``
with a warm cache (it refuses to write records from a kernel compiled in its own process), and says so
in the commit.
"""

from __future__ import annotations

import os
import sys
from pathlib import Path

import numpy as np
import pytest

REFERENCE = Path(__file__).parent / "data" / "reference_trajectories.npz"
# The info entries recorded per env step (a fixed list: a new reward term adds a key, not a column).
REFERENCE_INFO_KEYS = ("reward_comfort", "reward_effort", "reward_pressure", "reward_progress", "reward_slam",
                       "bottom_pressure_kpa")


def _host_cpu() -> str:
    import llvmlite.binding as llvm

    return f"{llvm.get_host_cpu_name()}"


def _actions(n_steps: int, n_envs: int = 1) -> np.ndarray:
    t = np.arange(n_steps)[:, None] + 7.0 * np.arange(n_envs)[None, :]
    return np.stack([0.4 + 0.5 * np.sin(0.05 * t), -0.2 + 0.7 * np.sin(0.11 * t + 1.0)], axis=-1).astype(np.float32)


def make() -> dict:
    import gymnasium as gym

    import planing_env  # noqa: F401
    from planing_env.actuators import patrol_10m_actuators
    from planing_env.equilibrium import calm_water_equilibrium, free_running_equilibrium
    from planing_env.hull import fridsma, patrol_10m
    from planing_env.seaway import IrregularSea, RegularWave
    from planing_env.simulation import simulate

    out = {}
    env = gym.make("PlaningHull-v1", episode_s=10.0)
    obs, _ = env.reset(seed=0, options={"hs_m": 1.5, "tp_s": 5.5})
    rows = [obs]
    rewards = []
    terms = []
    for a in _actions(200)[:, 0]:
        obs, r, te, tr, info = env.step(a)
        rows.append(obs)
        rewards.append(r)
        terms.append([info[k] for k in REFERENCE_INFO_KEYS])
        if te or tr:
            break
    out["env_obs"] = np.array(rows)
    out["env_rewards"] = np.array(rewards)
    out["env_terms"] = np.array(terms)
    venv = gym.make_vec("PlaningHull-v1", num_envs=3, episode_s=5.0)
    obs, _ = venv.reset(seed=11)
    vrows = [obs]
    vrewards = []
    for a in _actions(60, 3):
        obs, r, *_ = venv.step(a)
        vrows.append(obs)
        vrewards.append(r)
    out["vector_obs"] = np.array(vrows)
    out["vector_rewards"] = np.array(vrewards)
    model = fridsma(20.0, 0.59)
    u = model.speed_from_speed_length_ratio(6.0)
    # The records are the -v1 dynamics (RK4, no added resistance): model="v1", not the API's newest default.
    hist = simulate(model, RegularWave(0.111 * 2 * model.beam_m, 3 * model.length_m), duration_s=4.0, speed_mps=u,
                    towed=True, model="v1")
    # Every 7th sample is enough to see any change (a change moves every later sample).
    out["regular_samples"] = np.stack([hist.acc_cg_g, hist.acc_bow_g, hist.cg_depth_m, hist.pitch_rad,
                                       hist.bottom_pressure_pa])[:, ::7]
    out["regular_diagnostics"] = hist.diagnostics
    boat = patrol_10m()
    hist = simulate(boat, IrregularSea("jonswap", 1.5, 6.0, gamma=3.3), duration_s=20.0, speed_mps=15.0,
                    actuators=patrol_10m_actuators(), command=(0.7, 0.05, 0.0), n_strips=30, rng=4, model="v1")
    out["irregular_samples"] = np.stack([hist.acc_cg_g, hist.acc_bow_g, hist.cg_depth_m, hist.pitch_rad,
                                         hist.speed_mps, hist.bottom_pressure_pa])[:, ::7]
    out["irregular_states"] = hist.states
    eq = [calm_water_equilibrium(model, model.speed_from_speed_length_ratio(v)) for v in (3.0, 4.0, 6.0)]
    out["equilibria"] = np.array([[e.trim_rad, e.cg_depth_m, e.resistance_N] for e in eq])
    free = free_running_equilibrium(boat, patrol_10m_actuators(), throttle=0.7, tab_rad=0.05)
    out["free_running"] = np.array(free.state)
    return out


_MAKE_SCRIPT = """
import sys
import numpy as np
sys.path.insert(0, sys.argv[1])
from test_reference_trajectory import make
from planing_env import _compile
records = make()
np.savez(sys.argv[2], compiled_in_process=np.array(_compile.compiled_in_process()), **records)
"""


def _make_in_a_new_process(tmp_path) -> tuple[dict, bool]:
    """make() in a fresh process: it loads the kernels from the cache (filled by a child process on a
    miss), whatever this test process compiled before; and whether it had to compile any itself."""
    import subprocess

    out = tmp_path / "records.npz"
    subprocess.run([sys.executable, "-c", _MAKE_SCRIPT, str(Path(__file__).parent), str(out)], check=True,
                   timeout=1800)
    with np.load(out) as f:
        records = {k: f[k] for k in f.files}
    return records, bool(records.pop("compiled_in_process"))


@pytest.mark.skipif(not REFERENCE.exists(), reason="no reference file: run python tests/test_reference_trajectory.py")
def test_reference_trajectories_are_reproduced(tmp_path):
    ref = np.load(REFERENCE)
    from planing_env import _compile

    now, compiled = _make_in_a_new_process(tmp_path)
    if _compile.cache_dir() is not None and os.environ.get(_compile.IN_PROCESS_ENV, "").strip() in ("", "0"):
        # Everything make() runs is what `planing-env compile` builds: a new process loads it all.
        assert not compiled, "a new process compiled a kernel itself: the child compile did not cover it"
    assert set(now) == set(ref.files) - {"cpu"}
    bit_for_bit = str(ref["cpu"]) == _host_cpu() and not compiled
    identical = []
    for key, value in now.items():
        expected = ref[key]
        assert value.shape == expected.shape, key
        if bit_for_bit:
            np.testing.assert_array_equal(value, expected, err_msg=key)
        # The long irregular record amplifies last-bit differences (see the module docstring).
        rtol = 1e-5 if key.startswith("irregular") else 1e-8
        np.testing.assert_allclose(value, expected, rtol=rtol, atol=1e-9, err_msg=key)
        identical.append(np.array_equal(value, expected))
    checked = "asserted" if bit_for_bit else "not asserted: the kernel was compiled in that process or the CPU differs"
    print(f"reference records bit-identical: {all(identical)} (written on {ref['cpu']}, here {_host_cpu()}; {checked})")


if __name__ == "__main__":
    from planing_env import _compile

    REFERENCE.parent.mkdir(exist_ok=True)
    records = make()
    if _compile.compiled_in_process():
        sys.exit("the kernel was compiled in this process (its rounding can differ from the cached kernel the "
                 "test reads): run this again, with the cache it just wrote, to write the records")
    np.savez_compressed(REFERENCE, cpu=np.array(_host_cpu()), **records)
    print(f"wrote {REFERENCE} ({', '.join(records)}) on {_host_cpu()}", file=sys.stderr)
