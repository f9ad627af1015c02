"""The README stays true: its Python blocks run, its commands are the ones CI and the CLI know."""

import re
import subprocess
import sys
from pathlib import Path

README = (Path(__file__).resolve().parents[1] / "README.md").read_text()


def _python_blocks():
    return re.findall(r"```python\n(.*?)```", README, flags=re.S)


def test_python_blocks_run(tmp_path):
    blocks = _python_blocks()
    assert len(blocks) >= 2
    for block in blocks:
        # Keep the vector example small and the simulation short for the test.
        code = block.replace("num_envs=64", "num_envs=2").replace("duration_s=60", "duration_s=5")
        result = subprocess.run([sys.executable, "-c", code], capture_output=True, text=True, cwd=tmp_path,
                                timeout=600)
        assert result.returncode == 0, result.stderr[-2000:]


def test_ci_runs_the_readme_test_command():
    ci = (Path(__file__).resolve().parents[1] / ".ci" / "run").read_text()
    assert "<!-- test-command -->" in ci and "torch==2.13.0" in ci
    assert re.search(r"<!-- test-command -->\n```bash\n.+pytest", README)
    assert re.search(r"<!-- main-command -->\n```bash\n.+planing-env distil", README)


def test_the_main_command_parses_and_its_shipped_labels_exist():
    from planing_env.agents.distil import DistilSettings, shipped_dataset
    from planing_env.agents.imitation import Dataset
    from planing_env.cli import build_parser

    line = re.search(r"<!-- main-command -->\n```bash\n(.+)\n```", README).group(1)
    args = build_parser().parse_args(line.split("&& planing-env ", 1)[1].split())
    assert args.dataset.startswith("zoo:") and args.evaluate == "standard"
    labels = Dataset.load(shipped_dataset(args.dataset[4:]), DistilSettings(observations=args.observations))
    assert len(labels) > 10_000 and labels.rounds_done >= 1
    # The result file the README's line under it is rendered from is written by this very command.
    from tools.readme import MAIN_COMMAND

    words = line.split("&& planing-env distil ", 1)[1].split()
    at = words.index("--out")
    assert tuple(words[:at] + words[at + 2:]) == MAIN_COMMAND


def test_documented_cli_commands_parse():
    from planing_env.cli import build_parser

    parser = build_parser()
    for line in re.findall(r"^planing-env (.+?)(?:\s+#.*)?$", README, flags=re.M):
        args = line.replace("\\", "").split()
        args = [a for a in args if a not in ("[--seaway]",)]
        parser.parse_args(args)


# --------------------------------------------------------------------------------------------------
# The figure tables: rendered from docs/results/*.json (reads files only, runs no simulation).
def test_readme_tables_are_what_the_result_files_give():
    from tools.readme import load_results, render

    rendered = render(README, load_results())
    assert rendered == README, "README.md's tables differ from docs/results/: run `python -m tools.readme`"


def test_every_result_file_is_written_by_its_regeneration_command():
    from planing_env.cli import build_parser
    from planing_env.results import command_line
    from tools.readme import JOBS, load_results

    docs = load_results()
    parser = build_parser()
    assert sorted(docs) == sorted(j.name for j in JOBS)
    for job in JOBS:
        doc = docs[job.name]
        assert doc["command"] == command_line(job.full_argv())
        assert re.fullmatch(r"\d{4}-\d\d-\d\d", doc["date"]) and doc["planing_env_version"]
        parser.parse_args(job.full_argv())
        tables = {"equilibrium": "speed_table", "validate": "validation", "bench": "bench", "evaluate": "evaluate",
                  "reward-sweep": "reward-sweep", "curve": "curve", "drop": "drop_gauge", "speed-loss": "speed_loss",
                  "distil": "distil"}
        assert doc["table"] == tables[job.argv[0]]


def test_a_drifted_table_is_put_back_and_a_missing_marker_is_an_error():
    import pytest

    from tools.readme import load_results, main, render

    docs = load_results()
    start = README.index("<!-- table:performance -->")
    drifted = README[:start] + README[start:].replace(" µs |", "1 µs |", 1)
    assert drifted != README and render(drifted, docs) == README
    with pytest.raises(ValueError, match="table:results"):
        render(README.replace("<!-- /table:results -->", ""), docs)
    assert main(["--check"]) == 0


def test_the_goal_block_checks_every_criterion():
    from tools.readme import render_goal

    def report(name, ret, speed, bow, vdv, terminations=0, track="standard"):
        return {"controller": name, "track": track, "overall": {"mean_return": ret, "mean_speed_mps": speed,
                                                                "a1_10_bow_g": bow, "vdv_crew": vdv,
                                                                "terminations": terminations}}

    bar = report("damping", 1000.0, 15.0, 4.0, 20.0)
    matched = report("damping@29.1kn", 1000.0, 15.0, 4.0, 20.0)
    docs = {"evaluate_damping": {"data": bar}}
    # standard: ≥ 1.10×, 0 ends, within 1 kn, bow and VDV ≥ 20% below; instrumented: ≥ 1.15×, ≥ 30% below.
    cases = {"good": (1120.0, 15.2, 3.1, 15.5, 0, "standard"), "slow": (1120.0, 14.0, 3.1, 15.5, 0, "standard"),
             "ends": (1120.0, 15.2, 3.1, 15.5, 1, "standard"), "bumpy": (1120.0, 15.2, 3.5, 15.5, 0, "standard"),
             "poor": (1080.0, 15.2, 3.1, 15.5, 0, "standard"),
             "radar": (1160.0, 15.2, 2.7, 13.5, 0, "instrumented"),
             "radarweak": (1120.0, 15.2, 3.1, 15.5, 0, "instrumented"),
             "peek": (1300.0, 15.2, 3.1, 15.5, 0, "privileged"),
             "peekshort": (1200.0, 15.2, 3.1, 15.5, 0, "privileged"),
             "peekends": (1300.0, 15.2, 3.1, 15.5, 1, "privileged")}
    for name, (ret, speed, bow, vdv, ends, track) in cases.items():
        docs[f"evaluate_zoo_{name}"] = {"data": {"results": [report(f"zoo:{name}", ret, speed, bow, vdv, ends, track),
                                                             matched]}}
    text = render_goal(docs)
    rows = {line.split(" | ")[0][2:]: line for line in text.splitlines() if "(zoo)" in line}
    assert rows["PEEK (zoo)"].endswith("| no planner file |")  # the privileged goal needs the planner's return
    docs["evaluate_mpc_oracle"] = {"data": {"results": [report("mpc-oracle", 1400.0, 15.1, 2.0, 11.0, 0,
                                                               "perfect information"), matched]}}
    text = render_goal(docs)
    assert "`standard`: return ≥ 1.10 × damping's" in text and "≥ 30% below" in text and "0.90 × the planner's" in text
    rows = {line.split(" | ")[0][2:]: line for line in text.splitlines() if "(zoo)" in line or "oracle" in line}
    for name in ("GOOD", "RADAR", "PEEK"):
        assert rows[f"{name} (zoo)"].endswith("| met |"), rows[f"{name} (zoo)"]
    # speed 1.9 kn off, a termination, bow only −12.5%, return 1.08×; the radar's 1.12× and −22.5%; the
    # privileged 0.857× the planner's, or a termination: each row says what it misses, with its bar
    missed = {"SLOW": "speed -1.9 kn (bar ±1 kn)", "ENDS": "1 termination",
              "BUMPY": "bow A1/10 -12.5% (bar -20%)", "POOR": "return 1.080 × damping's (bar 1.10)",
              "RADARWEAK": "return 1.120 × damping's (bar 1.15); bow A1/10 -22.5% (bar -30%); "
                           "crew VDV -22.5% (bar -30%)",
              "PEEKSHORT": "return 0.857 × the planner's (bar 0.90)", "PEEKENDS": "1 termination"}
    for name, said in missed.items():
        assert rows[f"{name} (zoo)"].endswith(f"| not met: {said} |"), rows[f"{name} (zoo)"]
    assert "| 0.929 |" in rows["PEEK (zoo)"] and rows["mpc-oracle"].endswith("| the ceiling |")
    # Below the table, per track: the rows that meet, what the others miss, and the rough grid's early ends.
    def rough(name, ends, track="standard"):
        runs = [{"hs_m": 1.5, "tp_s": 5.0, "terminated": i < ends, "termination_reason": "nose_dive"}
                for i in range(60)]
        return {"data": dict(report(name, 0.0, 13.0, 7.0, 30.0, ends, track), grid={"name": "rough"}, runs=runs)}

    docs.update(evaluate_damping_rough=rough("damping", 7), evaluate_zoo_ends_rough=rough("zoo:ends", 12),
                evaluate_zoo_good_rough=rough("zoo:good", 9), evaluate_mpc_oracle_rough=rough("mpc-oracle", 4))
    findings = render_goal(docs).split("What each track's agents reach")[1].splitlines()
    assert ("- `standard`: 1 of the 5 rows of its zoo agents meet the rung (GOOD (zoo) on the standard seeds). "
            "Missed by a termination on 1, the return on 1, the speed on 1, the bow A1/10 on 1. On the rough grid "
            "its zoo agents ended 9–12 of 60 runs early (damping 7): at such a rate the standard grid's 3 runs of that "
            "sea all finish with probability 0.51–0.61.") in findings  # 0.8^3 and 0.85^3
    assert ("- `privileged`: 1 of the 3 rows of its zoo agents meet the rung (PEEK (zoo) on the standard seeds). "
            "Missed by a termination on 1, the return on 1.") in findings
    assert "- The planner, on the rough grid: `mpc-oracle` ended 4." in findings
    # A planner with other settings and a higher return is the ceiling the privileged rung is judged against
    # (1300 / 1500 = 0.867 < 0.90); a lower one changes nothing.
    for planner_return, verdict, ratio in ((1500.0, "not met: return 0.867 × the planner's (bar 0.90)", "0.867"),
                                           (1350.0, "met", "0.929")):
        docs["evaluate_mpc_oracle_horizon_s_4_5"] = {"data": {"results": [
            report("mpc-oracle:horizon_s=4.5", planner_return, 15.1, 1.9, 10.0, 0, "perfect information"), matched]}}
        rows = {line.split(" | ")[0][2:]: line for line in render_goal(docs).splitlines() if "oracle" in line
                or "(zoo)" in line}
        assert rows["PEEK (zoo)"].endswith(f"| {verdict} |") and f"| {ratio} |" in rows["PEEK (zoo)"], planner_return
        assert rows["mpc-oracle:horizon_s=4.5"].endswith("| the ceiling |")


def test_the_validation_tables_say_which_model_they_used():
    """The validation file's model version in the tables' captions (a file without one is v1's), and the
    model checks' convergence rows (the env's strips with the model's integrator) where the file has them."""
    from tools.readme import render_fidelity_checks, render_fidelity_waves

    keys = ("heave_ratio", "pitch_ratio", "cg_acc_g", "bow_acc_g")
    row = {"wavelength_over_length": 2.0, **dict.fromkeys(keys, 0.5), **dict.fromkeys(
        [f"{who}_{k}" for who in ("zarnick", "fridsma") for k in keys], None)}
    checks = {"resonant_pitch_ratio": 2.19, "strips": 40, "max_change_doubling_strips": 0.001,
              "max_change_quarter_substep": 0.0001,
              "convergence": [{"hs_m": hs, "strips": 30, "substep_s": 0.005, "integrator": "rk3", "max_abs_percent": v}
                              for hs, v in ((1.0, 0.064), (2.0, 0.346))]}
    doc = {"command": "planing-env validate", "date": "2026-12-21", "planing_env_version": "0.2.0",
           "data": {"model": "v2", "responses": [row], "checks": checks}}
    assert "model v2." in render_fidelity_waves({"validation": doc})
    text = render_fidelity_checks({"validation": doc})
    assert "model v2" in text and "with RK3 (30 strips, substep 5 ms)" in text and "0.06% / 0.35%" in text
    old = {**doc, "data": {"responses": [row], "checks": {k: v for k, v in checks.items() if k != "convergence"}}}
    assert "model v1." in render_fidelity_waves({"validation": old})
    assert "model v1" in render_fidelity_checks({"validation": old}) and "RK" not in render_fidelity_checks(
        {"validation": old})


def test_the_safety_table_pairs_each_controller_with_damping_on_the_same_seas():
    """Rates with their Wilson interval, the discordant runs against damping counted by sea (not by order),
    and only the rough grid's files in it (nor any rough file in the results table)."""
    from tools.readme import render_results, render_safety

    def report(name, ends, grid="rough"):
        runs = [{"hs_m": 1.5, "tp_s": 5.0, "seed": 3000 + i, "terminated": i in ends, "return": 0.0,
                 "termination_reason": "nose_dive" if i in ends else None} for i in range(4)]
        causes = {"nose_dive": len(ends)} if ends else {}
        return {"controller": name, "track": "standard", "grid": {"name": grid, "version": 1, "hs_m": [1.5],
                                                                  "tp_s": [5.0], "seeds": [3000], "duration_s": 120.0},
                "env_id": "PlaningHull-v2", "seed_offset": 0,
                "overall": {"mean_return": 1.0, "mean_speed_mps": 13.0, "a1_10_bow_g": 5.0, "vdv_crew": 20.0,
                            "terminations": len(ends), "termination_causes": causes}, "runs": runs}

    other = report("pi", {1, 2})
    other["runs"] = other["runs"][::-1]  # paired by sea: the order of the runs does not matter
    docs = {"evaluate_damping_rough": {"data": report("damping", {0, 1}), "date": "2026-12-21"},
            "evaluate_pi_rough": {"data": other, "date": "2026-12-21"}}
    text = render_safety(docs)
    rows = {line.split(" | ")[0][2:]: line for line in text.splitlines() if line.startswith("| ") and "---" not in line}
    assert "| 2/4 | 50% [15, 85] | 2 nose-dives | — |" in rows["damping"]
    assert "| 2/4 | 50% [15, 85] | 2 nose-dives | 1 / 1 | +0 [" in rows["pi"]
    assert render_results(docs) == "(No evaluation result files in docs/results/.)"
    assert "No damping file" in render_safety({"evaluate_pi_rough": docs["evaluate_pi_rough"]})
    # A safe controller below a risky one: the price per early end that would reverse the ranking is the
    # return difference over the rate: (1 − (−599)) / (2/4) = 1,200.
    safe = report("seamanship", set())
    safe["overall"]["mean_return"] = -599.0
    docs["evaluate_seamanship_rough"] = {"data": safe, "date": "2026-12-21"}
    text = render_safety(docs)
    assert "ranks 2 of the controllers that ended early above the best that never did (seamanship" in text
    assert "to rank seamanship above each: damping 1,200, pi 1,200 (" in text and "run of making way" in text


def test_the_goal_blocks_pooled_rows_put_every_seed_offset_together():
    """An agent on two seed offsets of one grid: one pooled row, its runs paired by sea with damping's and
    damping@speed's on the same seeds (return ratio of the pooled means: (2+4)/(1+2) = 2)."""
    from tools.readme import _grid_key, _pooled_goal_rows

    def report(controller, offset, values, ended=()):
        runs = [{"hs_m": 1.0, "tp_s": 5.0, "seed": 10000 + offset + i, "terminated": i in ended, "return": v,
                 "a1_10_bow_g": v, "vdv_crew_m_s175": v} for i, v in enumerate(values)]
        return {"controller": controller, "track": "standard", "seed_offset": offset, "env_id": "PlaningHull-v2",
                "grid": {"name": "standard", "version": 2}, "runs": runs,
                "overall": {"mean_speed_mps": 15.0, "terminations": len(ended)}}

    files, bars = [], {}
    for offset, scale in ((0, 1.0), (7, 2.0)):
        agent = report("zoo:distil_standard", offset, [2 * scale, 2 * scale], ended=(1,) if offset else ())
        files.append([agent, report("damping@29.2kn", offset, [scale, scale])])
        bars[_grid_key(agent, seeds=True)] = report("damping", offset, [scale, scale])
    (row,) = _pooled_goal_rows(files, bars)
    assert row.startswith("| distilled standard (zoo), 2 grids pooled (seeds 0, +7) | standard | 2.000 [")
    assert "| +100% [+100, +100] | +100% [+100, +100] | 1 (damping 0) |" in row
    assert _pooled_goal_rows(files[:1], bars) == []  # one grid: nothing to pool
