"""Declare once: a fourth actuator and an extra observation channel, added through the tables' public
registration hooks alone (tests/extensions/interceptor_extension.py, one file; no package file edited),
reach the equilibrium, the env's reset and step, the vector env, the simulation API, the observation's
names and bounds, the compiled writer, the env docstring and the evaluation's observation fields.

The extension builds its own kernel (its source is part of the cache key), so the check runs in a new
process with a cache of its own.
"""

import json
import os
import subprocess
import sys
from pathlib import Path

import pytest

HERE = Path(__file__).resolve().parent

SCRIPT = r"""
import json, math
import numpy as np
from planing_env import _compile, actuators as am
from planing_env.envs import observation as ob
from planing_env.envs import PlaningHullEnv, PlaningHullVectorEnv
from planing_env.agents.evaluate import OBSERVATION_FIELDS
from planing_env.equilibrium import free_running_equilibrium
from planing_env.hull import patrol_10m
from planing_env.actuators import patrol_10m_actuators
from planing_env.layout import EVAL_NAMES, N_COMMAND, N_STATE, STATE_NAMES
from planing_env.simulation import simulate

out = {"package_hash": _compile.source_hash(extensions=False), "actuators": list(am.ACTUATOR_NAMES),
       "n_command": N_COMMAND, "n_state": N_STATE, "state_names": list(STATE_NAMES),
       "kinds": list(am.ACTUATOR_KINDS), "eval_has_lift": "interceptor_lift_N" in EVAL_NAMES,
       "trim_devices": list(am.TRIM_DEVICES)}
boat, act = patrol_10m(), patrol_10m_actuators()
k = am.ACTUATOR_NAMES.index("interceptor")
cmd = np.zeros(am.N_ACTUATORS)
eq0 = free_running_equilibrium(boat, act, throttle=0.7)
cmd[k] = 0.01
eq1 = free_running_equilibrium(boat, act, throttle=0.7, command=cmd)
out["eq"] = {"command": list(eq1.command), "trim0_deg": eq0.trim_deg, "trim1_deg": eq1.trim_deg,
             "speed0": eq0.speed_mps, "speed1": eq1.speed_mps}
env = PlaningHullEnv(trim_device="interceptor", observe_sea_state=True, episode_s=5.0)
obs, info = env.reset(seed=3, options={"hs_m": 0.5, "tp_s": 5.0})
names = env.observation_names
i_int = names.index("interceptor_m")
i_time = names.index("time_since_reset_s")
positions = [float(obs[i_int])]
times = []
for _ in range(10):
    obs, r, te, tr, info = env.step(np.array([0.2, 1.0], dtype=np.float32))  # the trim action: full blade
    positions.append(float(obs[i_int]))
    times.append(float(obs[i_time]) - float(np.float32(env.fleet.batch.times[0])))  # (the obs is float32)
out["env"] = {"names": list(names), "positions": positions, "time_minus_clock": times,
              "low": float(env.observation_space.low[i_time]), "high": float(env.observation_space.high[i_time]),
              "high_int": float(env.observation_space.high[i_int]), "commands": list(env.fleet.batch.commands[0]),
              "obs_dim": int(env.observation_space.shape[0])}
out["doc_rows"] = [line.strip() for line in PlaningHullEnv.__doc__.splitlines()
                   if "interceptor blade height" in line or "time since reset" in line]
out["observation_fields"] = list(OBSERVATION_FIELDS)
venv = PlaningHullVectorEnv(num_envs=2, trim_device="interceptor", observe_sea_state=True, episode_s=5.0)
vobs, _ = venv.reset(seed=5)
for _ in range(5):
    vobs, *_ = venv.step(np.tile(np.array([0.0, 1.0], dtype=np.float32), (2, 1)))
out["vector"] = {"positions": [float(v) for v in vobs[:, i_int]], "shape": list(vobs.shape)}
cmd = np.zeros(am.N_ACTUATORS)
cmd[am.A_THROTTLE] = 0.7
cmd[k] = 0.02
hist = simulate(boat, duration_s=2.0, speed_mps=eq0.speed_mps, actuators=act, command=cmd)
out["simulate"] = {"commands_shape": list(hist.commands.shape), "final_position": float(hist.states[-1, 6 + k]),
                   "status": hist.status}
print("RESULT " + json.dumps(out))
"""


@pytest.fixture(scope="module")
def extended(tmp_path_factory):
    env = {**os.environ,
           "PLANING_ENV_EXTENSIONS": "interceptor_extension",
           "PYTHONPATH": os.pathsep.join([str(HERE / "extensions"), str(HERE.parent),
                                          os.environ.get("PYTHONPATH", "")]),
           "NUMBA_CACHE_DIR": str(tmp_path_factory.mktemp("numba")), "PLANING_ENV_QUIET": "1"}
    done = subprocess.run([sys.executable, "-c", SCRIPT], env=env, capture_output=True, text=True, timeout=3600)
    assert done.returncode == 0, done.stderr[-3000:]
    line = next(x for x in done.stdout.splitlines() if x.startswith("RESULT "))
    return json.loads(line[len("RESULT "):])


def _files_of_the_extension():
    return sorted(p.name for p in (HERE / "extensions").glob("*.py"))


@pytest.mark.slow
def test_a_fourth_actuator_reaches_every_face(extended):
    from planing_env import _compile
    from planing_env.actuators import N_ACTUATORS

    # No package source changed (the hash of the package's compiled sources is this process's), one file added.
    assert extended["package_hash"] == _compile.source_hash(extensions=False)
    assert _files_of_the_extension() == ["interceptor_extension.py"]
    assert extended["actuators"] == ["throttle", "tab", "drive", "interceptor"]
    assert extended["n_command"] == N_ACTUATORS + 1 and extended["n_state"] == 6 + N_ACTUATORS + 1
    assert extended["state_names"][-1] == "interceptor_m"
    assert extended["kinds"] == [0, 1, 2, 3]  # its own force function is its own kind
    assert extended["eval_has_lift"] and "interceptor" in extended["trim_devices"]
    # Equilibrium: the blade holds its command, and its lift at the transom trims the bow down.
    eq = extended["eq"]
    assert eq["command"][3] == 0.01
    assert eq["trim1_deg"] < eq["trim0_deg"] - 0.05
    # Env: the trim action drives the blade (lag, rate 0.05 m/s: 5 mm per 0.1 s ... up to its 0.02 m).
    e = extended["env"]
    assert e["positions"][0] == 0.0
    assert all(b > a for a, b in zip(e["positions"][:5], e["positions"][1:6]))
    assert e["commands"][3] == pytest.approx(0.02) and e["high_int"] == pytest.approx(0.02)
    v = extended["vector"]
    assert v["shape"] == [2, e["obs_dim"]] and all(p > 0.0 for p in v["positions"])
    s = extended["simulate"]
    assert s["commands_shape"][1] == N_ACTUATORS + 1 and s["status"] == 0
    assert 0.0 < s["final_position"] <= 0.02


@pytest.mark.slow
def test_an_extra_observation_channel_is_seen_everywhere(extended):
    from planing_env.envs.config import PlaningEnvConfig
    from planing_env.envs.observation import CONFIG_FIELDS, observation_names

    e = extended["env"]
    base = list(observation_names(PlaningEnvConfig(observe_sea_state=True)))
    # Names: the new channel after the sea-state descriptors, the blade's position after the drive trim.
    assert e["names"] == (base[:12] + ["interceptor_m"] + base[12:] + ["time_since_reset_s"])
    # The compiled writer fills it (the hull's clock), within its bounds.
    assert e["time_minus_clock"] == [0.0] * 10
    assert (e["low"], e["high"]) == (0.0, 1e4)
    # The docstring's table has its row and the blade's; the evaluation's fields are the table's.
    assert extended["doc_rows"] == ["| 12 | interceptor blade height | 0 | 0.02 | m |",
                             "| then 1 | time since reset (optional, with the sea state) | 0 | 10⁴ | s |"]
    assert extended["observation_fields"] == list(CONFIG_FIELDS) and "observe_sea_state" in CONFIG_FIELDS



# The tables' registration guards (one helper, planing_env._compile.check_registration), each message naming
# its own function's parameter and table.
GUARDS = {
    "actuator": ("register_actuator", "ACTUATOR_TABLE",
                 "the actuator table is frozen (the package is imported): register an actuator from an extension "
                 "module named in $PLANING_ENV_EXTENSIONS (register_actuators(register))",
                 "row must be an ActuatorRow, got str", "actuator 'throttle' is in the table already"),
    "observation": ("register_channel", "OBSERVATION_TABLE",
                    "the observation table is frozen (the package is imported): register a channel from an "
                    "extension module named in $PLANING_ENV_EXTENSIONS (register_channels(register))",
                    "channel must be a Channel, got str", "channel 'speed_mps' is in the table already"),
}


@pytest.mark.parametrize("table", sorted(GUARDS))
def test_a_registration_when_frozen_or_of_a_wrong_or_known_row_raises_naming_it(table, monkeypatch):
    from planing_env import actuators
    from planing_env.envs import observation

    module = actuators if table == "actuator" else observation
    function, table_name, frozen, wrong, known = GUARDS[table]
    register, before = getattr(module, function), getattr(module, table_name)
    row = before[0]  # a row of the table: its name is taken
    with pytest.raises(RuntimeError) as err:  # the package is imported: the table is frozen
        register(row)
    assert str(err.value) == frozen
    monkeypatch.setattr(module, "_frozen", False)  # as inside an extension's hook
    with pytest.raises(ValueError) as err:
        register("throttle")
    assert str(err.value) == wrong
    with pytest.raises(ValueError) as err:
        register(row)
    assert str(err.value) == known
    if table == "observation":  # the row to insert before must exist: the error names it and the rows
        import dataclasses

        fresh = dataclasses.replace(row, name="fresh_channel")
        with pytest.raises(ValueError, match=r"before = 'nowhere' is not a row of the observation table: one of "):
            register(fresh, before="nowhere")
    assert getattr(module, table_name) is before  # nothing registered
