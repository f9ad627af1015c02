"""Fuzz the command line, ``gym.make(..., **changes)`` and ``reset(options=...)`` with bad values.

Every subcommand, every numeric option, each value of :data:`VALUES`: the call ends (a hang guard aborts it
after :data:`BUDGET_S`) with status 0 and valid JSON holding no NaN or infinity, or with a non-zero status and
exactly one line on stderr, never a traceback. The cheap commands run for real on short cases; the expensive
ones (train, evaluate, validate, …) run with their work replaced by a stub: their bad values must be refused
before the stub is reached.
"""

import contextlib
import io
import json
import math
import signal
import subprocess
import sys

import gymnasium as gym
import pytest
from hypothesis import given, settings
from hypothesis import strategies as st

import planing_env  # noqa: F401  (registers the ids)
from planing_env import cli

VALUES = ("0", "-1", "1e9", "nan", "inf", "abc", "1e-9")
BUDGET_S = 120  # the hang guard of one in-process call (a real run here takes a second or two)

# A fast valid call of each cheap command, and its numeric options (an option already in the call is replaced).
CHEAP = {
    "equilibrium": (["equilibrium", "--hull", "fridsma-20", "--speed-length-ratio", "4", "--json"],
                    ["--speed-length-ratio", "--speed", "--strips", "--lcg", "--tab-deg"]),
    "free-running": (["equilibrium", "--hull", "patrol-10m", "--throttle", "0.8", "--json"],
                     ["--throttle", "--tab-deg", "--strips"]),
    "rao": (["rao", "--hull", "fridsma-20", "--speed-length-ratio", "4", "--wavelength-over-length", "2", "--json"],
            ["--speed-length-ratio", "--speed", "--wave-height-over-beam", "--wavelength-over-length", "--strips",
             "--lcg"]),
    "irregular": (["irregular", "--hull", "fridsma-20", "--speed-length-ratio", "4", "--duration", "5",
                   "--components", "30", "--json"],
                  ["--speed-length-ratio", "--speed", "--hs-over-beam", "--hs", "--tp", "--components", "--duration",
                   "--seed", "--strips", "--lcg", "--panel-width-mm", "--peak-rejection-g"]),
    "jonswap": (["irregular", "--hull", "fridsma-20", "--speed-length-ratio", "4", "--duration", "5",
                 "--components", "30", "--spectrum", "jonswap", "--json"], ["--gamma"]),
    "drop": (["drop", "--json"], ["--deadrise-deg", "--height-m", "--mass-kg-per-m", "--width-m", "--buoyancy",
                                  "--gauge-diameter-mm", "--gauge-position-mm"]),
}
# The expensive commands: a valid call and its numeric options; the work itself is a stub here.
EXPENSIVE = {
    "train": (["train", "--evaluate", "none"], ["--timesteps", "--n-envs", "--seed", "--history-s",
                                                "--residual-scale", "--wave-preview", "--init-log-std",
                                                "--hs-range", "--tp-range"]),
    "evaluate": (["evaluate", "--controller", "fixed"], ["--seed-offset"]),
    "validate": (["validate", "--quick"], ["--seaway-duration", "--severe-duration"]),
    "curve": (["curve", "runs/x"], []),
    "bench": (["bench", "--quick"], []),
    "reward-sweep": (["reward-sweep"], []),
    "compile": (["compile"], []),
    "speed-loss": (["speed-loss", "--json"],
                   ["--throttle", "--hs", "--seeds", "--tp", "--episode-s", "--average-from-s"]),
    "distil": (["distil", "--out", "runs/x", "--label-rate", "--json"],
               ["--rounds", "--episodes", "--episode-s", "--hs", "--tp", "--seed", "--candidates", "--horizon-s",
                "--temperature", "--label-seeds", "--tab-quantile", "--advantage-weight", "--hidden-sizes",
                "--label-replan-s",
                "--residual-scale", "--epochs", "--beta", "--refit-learning-rate"]),
}


def test_every_numeric_option_of_every_subcommand_is_fuzzed():
    """A new numeric option (float, int or a list of them) cannot slip past the lists above."""
    import argparse

    from planing_env import validity

    numeric = (float, int, validity.float_list, validity.int_list)
    listed = {}
    for base, options in (*CHEAP.values(), *EXPENSIVE.values()):
        listed.setdefault(base[0], set()).update(options)
    sub = next(a for a in cli.build_parser()._actions if isinstance(a, argparse._SubParsersAction))
    missing = [(name, a.option_strings[0]) for name, parser in sub.choices.items() for a in parser._actions
               if a.type in numeric and a.option_strings and a.option_strings[0] not in listed.get(name, set())]
    assert missing == []
    in_table = {**validity.CLI_OPTIONS, **{k: v for t in validity.COMMAND_OPTIONS.values() for k, v in t.items()}}
    # checked where the concept lives, before any work: --lcg by the preset's hull options, distil's by
    # DistilSettings (both fuzzed above)
    elsewhere = {("equilibrium", "lcg"), ("rao", "lcg"), ("irregular", "lcg"), ("distil", "rounds"),
                 ("distil", "episodes"), ("distil", "candidates"), ("distil", "horizon_s"), ("distil", "temperature"),
                 ("distil", "epochs"), ("distil", "refit_learning_rate"), ("distil", "label_seeds"),
                 ("distil", "tab_quantile"), ("distil", "advantage_weight"), ("distil", "hidden_sizes"),
                 ("distil", "label_replan_s")}
    unchecked = {(name, a.dest) for name, parser in sub.choices.items() for a in parser._actions
                 if a.type in numeric and a.option_strings and a.dest not in in_table}
    assert unchecked == elsewhere


EXCLUSIVE = {"--speed": "--speed-length-ratio", "--speed-length-ratio": "--speed"}


class Hang(Exception):
    pass


def _with(base, option, value):
    """``base`` with ``option`` set to ``value`` (replacing it, or its mutually exclusive twin)."""
    args = list(base)
    for name in (option, EXCLUSIVE.get(option)):
        if name in args:
            i = args.index(name)
            del args[i:i + 2]
    return args + [option, value]


def run(argv):
    """``cli.main(argv)`` in this process: (status, stdout, stderr), a hang guard around it."""
    out, err = io.StringIO(), io.StringIO()

    def alarm(*_):
        raise Hang(f"{argv} ran over {BUDGET_S} s")

    previous = signal.signal(signal.SIGALRM, alarm)
    signal.alarm(BUDGET_S)
    try:
        with contextlib.redirect_stdout(out), contextlib.redirect_stderr(err):
            try:
                code = cli.main(argv)
            except SystemExit as exc:  # argparse
                code = exc.code
    finally:
        signal.alarm(0)
        signal.signal(signal.SIGALRM, previous)
    return code, out.getvalue(), err.getvalue()


def _no_constant(name):
    raise AssertionError(f"{name} in the output")


def check_outcome(argv, code, out, err):
    """Status 0 and JSON without NaN/inf, or a non-zero status and one line on stderr, no traceback."""
    assert "Traceback" not in err, (argv, err)
    if code == 0:
        if "--json" in argv and out.strip():
            json.loads(out, parse_constant=_no_constant)
        assert not {"nan", "inf"} & set(out.lower().replace(",", " ").split()), (argv, out)
    else:
        lines = [line for line in err.splitlines() if not line.startswith("planing-env: compiling")]
        errors = [line for line in lines if ": warning: " not in line]
        assert len(errors) == 1, (argv, err)
        assert errors[0].startswith("planing-env"), (argv, err)


@pytest.fixture
def stubbed(monkeypatch):
    """The expensive commands' work replaced by a stub that records that it was reached."""
    from planing_env.agents import distil

    reached = []
    for name in EXPENSIVE:
        if name != "distil":
            monkeypatch.setattr(cli, f"cmd_{name.replace('-', '_')}", lambda args: reached.append(args.command))

    def label_rate(*_, **__):  # distil's work (its settings are checked before it)
        reached.append("distil")
        return {"labels_per_s": 1.0, "n_candidates": 1, "horizon_s": 1.0, "labels": 1, "wall_s": 1.0}

    monkeypatch.setattr(distil, "label_rate", label_rate)
    return reached


CHEAP_CASES = [(name, option, value) for name, (_, options) in CHEAP.items() for option in options for value in VALUES]


@pytest.mark.parametrize("name, option, value", CHEAP_CASES, ids=[f"{n}{o}={v}" for n, o, v in CHEAP_CASES])
def test_cheap_command_with_a_bad_value(name, option, value):
    argv = _with(CHEAP[name][0], option, value)
    code, out, err = run(argv)
    check_outcome(argv, code, out, err)
    if value in ("nan", "inf", "abc", "-1"):  # never valid for any of these options
        assert code != 0, (argv, out)


EXPENSIVE_CASES = [(name, option, value) for name, (_, options) in EXPENSIVE.items() for option in options
                   for value in VALUES]


@pytest.mark.parametrize("name, option, value", EXPENSIVE_CASES, ids=[f"{n}{o}={v}" for n, o, v in EXPENSIVE_CASES])
def test_expensive_command_refuses_bad_values_before_work(stubbed, name, option, value):
    argv = _with(EXPENSIVE[name][0], option, value)
    code, out, err = run(argv)
    check_outcome(argv, code, out, err)
    if code != 0:
        assert stubbed == [], f"{argv}: the work started before the bad value was refused"
    else:
        assert stubbed == [EXPENSIVE[name][0][0]]
    valid = (("--temperature", "1e9"), ("--init-log-std", "-1"))  # a flat softmax; a log std of −1
    if value in ("nan", "inf", "abc", "-1", "1e9") and (option, value) not in valid:
        named = option in err or option[2:].replace("-", "_") in err or (option == "--episodes" and "episodes" in err)
        assert code == 2 and named, (argv, err)


@pytest.mark.parametrize("name", sorted(EXPENSIVE))
def test_every_command_refuses_a_stray_value_in_one_line(stubbed, name):
    for value in VALUES:
        code, out, err = run(EXPENSIVE[name][0] + ["--no-such-option", value])
        assert code == 2 and stubbed == []
        assert len(err.strip().splitlines()) == 1 and "Traceback" not in err


def test_the_valid_expensive_calls_reach_their_work(stubbed):
    for name, (base, _) in EXPENSIVE.items():
        code, _, err = run(base)
        assert code in (0, None), (name, err)
    assert stubbed == list(EXPENSIVE)


NUMBERS = st.sampled_from(VALUES) | st.floats(allow_nan=True, allow_infinity=True, width=32).map(repr)


@settings(max_examples=12, deadline=None, derandomize=True)
@given(st.lists(st.tuples(st.sampled_from(CHEAP["irregular"][1]), NUMBERS), min_size=2, max_size=3))
def test_random_combinations_of_irregular_options(pairs):
    argv = CHEAP["irregular"][0]
    for option, value in pairs:
        argv = _with(argv, option, value)
    code, out, err = run(argv)
    check_outcome(argv, code, out, err)


@settings(max_examples=12, deadline=None, derandomize=True)
@given(st.lists(st.tuples(st.sampled_from(CHEAP["rao"][1] + CHEAP["drop"][1]), NUMBERS), min_size=1, max_size=3))
def test_random_combinations_of_rao_and_drop_options(pairs):
    drop = [p for p in pairs if p[0] in CHEAP["drop"][1]]
    name = "drop" if drop else "rao"
    argv = CHEAP[name][0]
    for option, value in drop or pairs:
        argv = _with(argv, option, value)
    code, out, err = run(argv)
    check_outcome(argv, code, out, err)


@pytest.mark.parametrize("argv", [
    ["irregular", "--hull", "patrol-10m", "--speed", "15", "--hs", "1", "--tp", "0.1", "--duration", "10"],
    ["irregular", "--hull", "patrol-10m", "--speed", "15", "--hs", "0.0005", "--tp", "0.1", "--duration", "10"],
    ["irregular", "--speed", "4", "--duration", "1e6"],
])
def test_in_a_new_process_it_ends_in_time_with_one_line(argv):
    """The subprocess's timeout is the hang guard (the first issue: --tp 0.1 ran for minutes)."""
    done = subprocess.run([sys.executable, "-m", "planing_env.cli", *argv], capture_output=True, text=True, timeout=120)
    assert done.returncode == 2 and "Traceback" not in done.stderr
    lines = [line for line in done.stderr.splitlines() if not line.startswith("planing-env: compiling")]
    assert len(lines) == 1 and lines[0].startswith(f"planing-env {argv[0]}: error: ")


# --------------------------------------------------------------------------------------------------
# gym.make(..., **changes) and reset(options=...)
# --------------------------------------------------------------------------------------------------
BAD_NUMBERS = (0, -1, 1e9, math.nan, math.inf, "abc", 1e-9)
SCALAR_FIELDS = ("n_strips", "control_hz", "episode_s", "n_components", "target_speed_mps", "slam_threshold_g",
                 "impact_lowpass_hz", "imu_noise_g", "history_s", "max_pitch_rad", "max_speed_mps",
                 "perturbation_scale", "wave_ramp_s", "gamma")
RANGE_FIELDS = ("hs_range_m", "tp_range_s", "initial_speed_range_mps", "wave_height_range_m", "wavelength_range_m")


def _valid(field, value):
    """Whether PlaningEnvConfig takes ``field = value`` (the small positive values some fields allow)."""
    from planing_env.envs.config import PlaningEnvConfig

    try:
        PlaningEnvConfig(**{field: value})
    except ValueError:
        return False
    return True


@pytest.mark.parametrize("field", SCALAR_FIELDS + RANGE_FIELDS)
def test_make_with_a_bad_value_names_the_field(field):
    for bad in BAD_NUMBERS:
        value = (bad, bad) if field in RANGE_FIELDS else bad
        if _valid(field, value):  # e.g. imu_noise_g = 0, wave_ramp_s = 1e-9: valid, nothing to refuse
            continue
        with pytest.raises(ValueError, match=field):
            gym.make("PlaningHull-v1", **{field: value})
    sea = "PlaningHullRegular-v1" if field in ("wave_height_range_m", "wavelength_range_m") else "PlaningHull-v1"
    with pytest.raises(ValueError, match=field):
        gym.make(sea, **{field: (5.0, 1.0) if field in RANGE_FIELDS else -1})


@pytest.fixture(scope="module")
def env():
    e = gym.make("PlaningHull-v1").unwrapped
    yield e
    e.close()


@pytest.mark.parametrize("key", ["hs_m", "tp_s", "initial_speed_mps", "hs_range_m", "tp_range_s", "sea_seed"])
def test_reset_with_a_bad_option_names_it(env, key):
    for bad in BAD_NUMBERS:
        value = (bad, bad) if key.endswith("_range_m") or key.endswith("_range_s") else bad
        if (key == "sea_seed" and bad == 0) or (key.endswith(("_range_m", "_range_s")) and _valid(key, value)):
            continue  # a valid seed, a valid range (e.g. 1e-9 m of Hs)
        with pytest.raises(ValueError, match=key):
            env.reset(seed=0, options={key: value})
    obs, _ = env.reset(seed=0)  # and the env still resets after a refused option
    assert obs.shape == env.observation_space.shape


def test_reset_refuses_an_impossible_sea_before_simulating(env):
    with pytest.raises(ValueError, match="breaking limit"):
        env.reset(seed=0, options={"hs_m": 3.0, "tp_s": 4.0})
    with pytest.raises(ValueError, match="initial_speed_mps"):
        env.reset(seed=0, options={"initial_speed_mps": 0.5})
