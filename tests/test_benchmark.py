"""The benchmark's goal table (the README's performance table is rendered from it): its derived rows."""

import json
from pathlib import Path

from planing_env.benchmark import LEGACY_KEYS, current_results, goal_table

BENCH = Path(__file__).resolve().parents[1] / "docs" / "results" / "bench.json"


def _file_results() -> dict:
    return json.loads(BENCH.read_text())["data"]["results"]


def _results() -> dict:
    return current_results(_file_results())


def _row(rows, start):
    found = [row for row in rows if row[0].startswith(start)]
    assert len(found) == 1, start
    return found[0]


def _as_newest(r: dict) -> dict:
    """The results as a run on the -v2 ids writes them (RK3 the env's integrator, with its rows)."""
    conv = [dict(c, integrator=c.get("integrator", "rk4"), env_integrator="rk3") for c in r["convergence"]]
    if not [c for c in conv if c["integrator"] == "rk3"]:
        conv += [dict(c, integrator="rk3") for c in conv if c["strips"] == c["env_strips"]]
    return {**r, "env_id": "PlaningHull-v2", "regular_env_id": "PlaningHullRegular-v2", "env_integrator": "rk3",
            "ppo_env_id": "PlaningHull-v2", "convergence": conv}


def _as_legacy(r: dict) -> dict:
    """The results as a file written before they named their env id (planing-env 0.2.0, the -v1 ids)."""
    old = {k: v for k, v in r.items() if k not in ("env_id", "regular_env_id", "env_integrator", "ppo_env_id")}
    for key, legacy in LEGACY_KEYS.items():
        old[legacy] = old.pop(key)
    old["convergence"] = [{k: v for k, v in c.items() if k not in ("integrator", "env_integrator")}
                          for c in r["convergence"] if c.get("integrator", "rk4") == "rk4"]
    return old


def test_the_committed_bench_measured_the_newest_ids_and_both_integrators():
    # A version bump owes a regenerated bench: the file names the ids it measured, the newest.
    from planing_env.envs.bench import ENV_ID, REGULAR_ENV_ID
    from planing_env.envs.config import LATEST_VERSION, config_for_id

    r = _file_results()
    assert (ENV_ID, REGULAR_ENV_ID) == (f"PlaningHull-v{LATEST_VERSION}", f"PlaningHullRegular-v{LATEST_VERSION}")
    assert (r["env_id"], r["regular_env_id"], r["ppo_env_id"]) == (ENV_ID, REGULAR_ENV_ID, ENV_ID)
    config = config_for_id(ENV_ID)
    assert r["env_integrator"] == config.integrator and r["env_strips"] == config.n_strips
    assert not [k for k in r if k.startswith("PlaningHull")]  # the keys name no id
    # Convergence: RK4 at the env's strips and fewer, RK3 at the env's, in every sea, one reference per sea.
    conv = r["convergence"]
    seas = {c["hs_m"] for c in conv}
    assert {(c["integrator"], c["strips"]) for c in conv} >= {("rk4", config.n_strips), ("rk3", config.n_strips)}
    for integrator in ("rk4", "rk3"):
        assert {c["hs_m"] for c in conv if c["integrator"] == integrator} == seas
    for hs in seas:
        assert len({c["reference_a1_10_bow_g"] for c in conv if c["hs_m"] == hs}) == 1
    assert 0 < r["rk3_over_rk4_irregular"] < 2


def test_the_rows_name_the_env_id_the_results_record():
    rows = goal_table(_as_newest(_results()))
    labels = " ".join(row[0] + row[2] for row in rows)
    assert "-v1`" not in labels.replace("`Pendulum-v1`", "")
    assert _row(rows, "`PlaningHull-v2` steps/s through `gym.make`")[0].endswith("10 RK3 substeps)")
    assert _row(rows, "`PlaningHullRegular-v2` steps/s")
    assert "a `PlaningHull-v2` step ≤ 1 × Pendulum" in _row(rows, "`Pendulum-v1` steps/s")[2]
    assert "a `PlaningHull-v2` step ≤ 0.33 × HalfCheetah" in _row(rows, "MuJoCo")[2]
    assert _row(rows, "`PlaningHull-v2`'s kernel alone")
    assert "on `PlaningHull-v2`" in _row(rows, "env share of wall time")[0]
    assert _row(rows, "first use, `import` to the first `PlaningHull-v2` step")
    env = [row for row in rows if "(the env" in row[0]]
    assert len(env) == 1 and "RK3 (the env, `PlaningHull-v2`)" in env[0][0]


def test_an_old_format_file_still_renders_as_the_v1_ids():
    new = _results()
    old = _as_legacy(new)
    assert "env_id" not in old and "PlaningHull-v1_steps_per_s" in old
    frozen = json.dumps(old, sort_keys=True)
    rows, new_rows = goal_table(old), goal_table(new)
    assert json.dumps(old, sort_keys=True) == frozen  # read, not changed
    assert _row(rows, "`PlaningHull-v1` steps/s through `gym.make`")[1] == _row(
        new_rows, f"`{new['env_id']}` steps/s through `gym.make`")[1]
    assert _row(rows, "`PlaningHullRegular-v1` steps/s")[1] == _row(new_rows, f"`{new['regular_env_id']}` steps/s")[1]
    assert _row(rows, "`PlaningHull-v1`'s kernel alone")[1] == _row(new_rows, f"`{new['env_id']}`'s kernel alone")[1]
    assert "on `PlaningHull-v1`" in _row(rows, "env share of wall time")[0]
    # Its convergence rows (no integrator recorded) are RK4's, and RK4 was the env's.
    env = [row for row in rows if "(the env" in row[0]]
    assert len(env) == 1 and "RK4 (the env, `PlaningHull-v1`)" in env[0][0] and "met" in env[0][2]
    assert not [row for row in rows if "RK3, " in row[0] or "RK3 (" in row[0]]
    # and the README's renderer takes it.
    from tools.readme import load_results, render_performance

    doc = load_results()["bench"]
    text = render_performance({"bench": {**doc, "data": {**doc["data"], "results": old}}})
    assert "the env rows on `PlaningHull-v1`" in text and "| `PlaningHullRegular-v1` steps/s |" in text


def test_the_kernel_only_rows_give_the_floors_and_ceiling_their_figures_imply():
    r = _results()
    r.update({
        "kernel_only_steps_per_s": 20_000.0,
        "kernel_only_over_pendulum": r["pendulum_v1_steps_per_s"] / 20_000.0,
        "kernel_only_over_halfcheetah": r["halfcheetah_v5_steps_per_s"] / 20_000.0,
        "vector_N64_kernel_only_hull_steps_per_s": 40_000.0,
        "native_over_sync_N64_kernel_only": 40_000.0 / r["sync_vector_N64_hull_steps_per_s"],
        "ppo_kernel_s": 0.5 * r["ppo_env_s"],
        "ppo_env_share_kernel_only": 0.123,
    })
    rows = goal_table(r)
    single = _row(rows, f"`{r['env_id']}`'s kernel alone")
    assert single[1] == "20 000"
    assert f"{r['pendulum_v1_steps_per_s'] / 20_000:.1f} × Pendulum" in single[2]
    assert f"{r['halfcheetah_v5_steps_per_s'] / 20_000:.2f} × HalfCheetah" in single[2]
    native = _row(rows, "the native N = 64 env's kernel alone")
    assert native[1] == "40 000" and native[2].endswith(f"{40_000 / r['sync_vector_N64_hull_steps_per_s']:.1f} ×")
    ppo = _row(rows, "the kernel's part of that env time")
    assert ppo[1] == "50%" and ppo[2].endswith("12%")
    # Each follows the row it bounds.
    labels = [row[0] for row in rows]
    assert labels.index(single[0]) == labels.index(_row(rows, "MuJoCo")[0]) + 1
    assert labels.index(native[0]) == labels.index(_row(rows, "`SyncVectorEnv`")[0]) + 1
    assert labels.index(ppo[0]) == labels.index(_row(rows, "env share of wall time")[0]) + 1


def test_a_result_file_without_the_kernel_only_figures_renders_without_those_rows():
    r = {k: v for k, v in _results().items() if "kernel_only" not in k and not k.startswith("ppo_kernel")}
    labels = [row[0] for row in goal_table(r)]
    assert not [x for x in labels if "kernel alone" in x or "kernel's part" in x]
    assert any(x.startswith("`SyncVectorEnv`") for x in labels)


def test_the_rk3_convergence_rows_and_time_ratio_get_their_own_rows():
    r = _as_newest(_results())
    base = [c for c in r["convergence"] if c["strips"] == c["env_strips"] and c["integrator"] == "rk4"]
    rk3 = [dict(c, integrator="rk3", max_abs_percent=0.5 * c["max_abs_percent"]) for c in base]
    others = [c for c in r["convergence"] if c["integrator"] != "rk3"]
    r.update({"convergence": others + rk3, "rk3_over_rk4_irregular": 0.9})
    rows = goal_table(r)
    env_rows = [row for row in rows if row[0].startswith(f"irregular-sea statistics, {base[0]['strips']} strips")]
    # Both integrators at the env's strips are held to the criterion; the env's own (RK3 in -v2) says so.
    assert len(env_rows) == 2 and all("≤ 1%" in row[2] for row in env_rows)
    assert "RK4," in env_rows[0][0] and "(the env" not in env_rows[0][0]
    assert "RK3 (the env, `PlaningHull-v2`)" in env_rows[1][0]
    assert env_rows[1][1] == " / ".join(f"{c['max_abs_percent']:.2f}%" for c in sorted(rk3, key=lambda c: c["hs_m"]))
    assert _row(rows, "kernel control step, irregular sea, RK3 / RK4")[1] == "0.90"
