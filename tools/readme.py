"""The README's figure tables, rendered from the result files in ``docs/results/`` (never typed).

Every figure table of README.md sits between marker comments, ``<!-- table:NAME -->`` … ``<!-- /table:NAME -->``,
and is rendered, with the command, date and version quoted beside it, from a result file that the command
computing the figures wrote (``--results PATH``, see :mod:`planing_env.results`)::

    python -m tools.readme                 # rewrite README.md's tables from docs/results/*.json
    python -m tools.readme --check         # exit 1 if README.md differs from what the files give
    python -m tools.readme --list          # the commands --regenerate runs
    python -m tools.readme --regenerate    # run them all (about 6 min on 2 cores), then render
    python -m tools.readme --regenerate --quick          # only the fast ones (speed table, fidelity)
    python -m tools.readme --regenerate --only bench     # only some result files

It works on a checkout (the README and ``docs/results/`` beside the package), not on an installed wheel.
"""

from __future__ import annotations

import argparse
import re
import shutil
import subprocess
import sys
import time
from dataclasses import dataclass
from pathlib import Path

from planing_env import UNRECORDED_ENV_ID
from planing_env.results import read_results

ROOT = Path(__file__).resolve().parents[1]
README = ROOT / "README.md"
RESULTS_DIR = "docs/results"


@dataclass(frozen=True)
class Job:
    """One result file and the command that writes it (``--results`` is appended)."""

    name: str
    argv: tuple[str, ...]
    slow: bool = True
    inputs: tuple[str, ...] = ()  # files the command reads that a fresh clone does not hold (training runs)
    clean: tuple[str, ...] = ()  # folders the command writes and refuses to overwrite: removed before it runs

    @property
    def path(self) -> str:
        return f"{RESULTS_DIR}/{self.name}.json"

    def full_argv(self) -> list[str]:
        return [*self.argv, "--results", self.path]


def _evaluate(controller: str, *extra: str, shift: int = 0, grid: str = "standard") -> Job:
    stem = "evaluate_" + re.sub(r"[^A-Za-z0-9_]+", "_", controller).strip("_")
    if grid != "standard":  # a selection grid (training-side seeds): its own table
        return Job(f"{stem}_{grid}", ("evaluate", "--controller", controller, "--grid", grid, *extra))
    if shift:  # the same grid with every seed shifted (seeds no model was trained or tuned on)
        return Job(f"{stem}_seeds{shift}", ("evaluate", "--controller", controller, "--grid", "standard", *extra,
                                            "--seed-offset", str(shift)))
    return Job(stem, ("evaluate", "--controller", controller, "--grid", "standard", *extra))


SEED_SHIFTS = (4271, 8111, 6353)
"""The shifted grids' seed offsets, each fixed before any model ran on it. 4271 was then seen: the first
students' nose-dive there (Hs 1.5 m, Tp 5 s) is why they got a fifth DAgger round; 8111 was seen by no
choice of a model. 6353 was fixed on 2026-12-21 before anything ran on it: the eased student's threshold
was chosen on training-side grids, but after two of its candidates had run on the standard grid, so
6353 (with 4271 and 8111, where nothing eased had run) is where it is judged."""
DISTILLED = ("distil_standard", "distil_instrumented", "distil_privileged", "distil_standard_eased",
             "distil_standard_cautious")
"""The shipped students of `planing-env distil`, one per track (planing_env/agents/zoo/<name>/), the
standard one on a base that eases its speed on bow slams, and the standard one's labels fitted with the
tab's 0.3-quantile instead of its mean (`--tab-quantile 0.3`)."""
SHIFTED = ("distil_standard", "distil_instrumented", "distil_standard_eased", "distil_standard_cautious")
"""The students evaluated on every shifted grid (the standard and instrumented rungs' goal asks for it)."""
TAB_FREE_DAMPING = "damping:tab_base_rad=0,k_pitch=0"
"""damping without its tab bias and trim term (only the pitch-rate tab left): what taking the tabs away buys."""
LONG_HORIZON_PLANNER = "mpc-oracle:horizon_s=4.5"
"""The planner looking 4.5 s ahead instead of 3 s (1.5× its cost)."""
ROUGH = ("damping", "fixed", "pi", "seamanship", TAB_FREE_DAMPING, *(f"zoo:{name}" for name in DISTILLED),
         "mpc-oracle", LONG_HORIZON_PLANNER)
"""The controllers on the rough selection grid (the safety table), damping first: the others pair with it."""


MAIN_COMMAND = ("--dataset", "zoo:distil_standard", "--rounds", "1", "--episodes", "2", "--temperature", "0.1",
                "--residual-scale", "0.7", "--evaluate", "standard")
"""The README's main command after ``planing-env distil --out DIR`` (a test holds the two equal)."""
MAIN_COMMAND_OUT = "runs/readme_main_command"

# The training runs behind the shipped agents (`planing-env train ... --out runs/<name>`): not in the repository.
LEARNING_CURVE_RUNS = ("runs/ppo_res_s0", "runs/ppo_res_s1", "runs/ppo_res_s2", "runs/ppo_res_preview_s1",
                       "runs/ppo_res_preview_s0", "runs/sac_res_s0")

JOBS: tuple[Job, ...] = (
    Job("speed_table", ("equilibrium", "--hull", "patrol-10m", "--throttle", "0.4,0.6,0.8,1", "--tab-deg", "0,4"),
        slow=False),
    Job("speed_loss", ("speed-loss",)),
    Job("validation", ("validate", "--no-plots", "--seaway", "--out", "validation_report"), slow=False),
    # The buoyancy-direction study (vertical against keel-normal) beside a quick validation: not a README table.
    Job("buoyancy_direction", ("validate", "--quick", "--no-plots", "--buoyancy", "--out", "validation_report"),
        slow=False),
    Job("drop_gauge", ("drop", "--gauge-sweep"), slow=False),
    Job("bench", ("bench",)),
    Job("reward_sweep", ("reward-sweep",)),
    _evaluate("zoo:ppo", "--speed-matched"),
    _evaluate("zoo:ppo_preview", "--speed-matched"),
    _evaluate("zoo:sac", "--speed-matched"),
    *(_evaluate(f"zoo:{name}", "--speed-matched") for name in DISTILLED),
    *(_evaluate(f"zoo:{name}", "--speed-matched", shift=k) for k in SEED_SHIFTS for name in SHIFTED),
    *(_evaluate("damping", shift=k) for k in SEED_SHIFTS),
    _evaluate("fixed"),
    _evaluate("pi"),
    _evaluate("damping"),
    _evaluate("seamanship"),
    _evaluate("mpc-oracle", "--speed-matched"),
    _evaluate(LONG_HORIZON_PLANNER, "--speed-matched"),
    *(_evaluate(controller, grid="rough") for controller in ROUGH),
    Job("learning_curves", ("curve", *LEARNING_CURVE_RUNS, "--plot", "docs/images/learning_curves.png"),
        inputs=LEARNING_CURVE_RUNS),
    Job("main_command", ("distil", "--out", MAIN_COMMAND_OUT, *MAIN_COMMAND), clean=(MAIN_COMMAND_OUT,)),
)
"""What ``--regenerate`` runs, in this order, each in a fresh process (the benchmark measures peak memory)."""


# --------------------------------------------------------------------------------------------------
# Formatting helpers
# --------------------------------------------------------------------------------------------------
def _source(doc: dict) -> str:
    """`command` (date, planing-env version): how a table's figures were made."""
    return f"`{doc['command']}` ({doc['date']}, planing-env {doc['planing_env_version']})"


def _same_file(doc: dict, name: str) -> str:
    """A short reference to a result file already quoted with its command."""
    return f"`{RESULTS_DIR}/{name}.json`, {doc['date']}"


def _model(doc: dict) -> str:
    """'model v2': the model version a validation file ran (files written before it was recorded: v1)."""
    return f"model {doc['data'].get('model', 'v1')}"


def _validation_file(doc: dict) -> str:
    """The validation file's short reference with its model version."""
    return f"{_same_file(doc, 'validation')}, {_model(doc)}"


def _range(values: list[float], fmt: str) -> str:
    lo, hi = min(values), max(values)
    a, b = fmt.format(lo), fmt.format(hi)
    return a if a == b else f"{a}–{b}"


def _signed_range(values: list[float], fmt: str, unit: str, above: str, below: str) -> str:
    """'0.2–1.9° above' / '9–26% below', or 'from −1.0 to +2.0° off' when the signs differ."""
    if all(v > 0 for v in values):
        return f"{_range(values, fmt)}{unit} {above}"
    if all(v < 0 for v in values):
        return f"{_range([-v for v in values], fmt)}{unit} {below}"
    return f"from {fmt.format(min(values))} to {fmt.format(max(values))}{unit} off"


def _dates(docs: list[dict]) -> str:
    dates = sorted({d["date"] for d in docs})
    return dates[0] if len(dates) == 1 else f"{dates[0]} to {dates[-1]}"


def _versions(docs: list[dict]) -> str:
    return ", ".join(sorted({d["planing_env_version"] for d in docs}))


# --------------------------------------------------------------------------------------------------
# The tables
# --------------------------------------------------------------------------------------------------
def render_speed(docs: dict) -> str:
    doc = docs["speed_table"]
    rows = doc["data"]["table"]
    throttles = list(dict.fromkeys(r["throttle"] for r in rows))
    tabs = list(dict.fromkeys(r["tab_deg"] for r in rows))
    by = {(r["tab_deg"], r["throttle"]): r for r in rows}
    lines = [f"Calm-water speed against throttle of `{doc['data']['hull']}`, {_source(doc)}:", "",
             "| throttle | " + " | ".join(f"{t:.1f}" for t in throttles) + " |",
             "|---|" + "---|" * len(throttles)]
    for tab in tabs:
        label = "tabs up" if tab == 0 else f"tabs {tab:g}°"
        lines.append(f"| speed, {label} (kn) | " + " | ".join(f"{by[tab, t]['speed_kn']:.1f}" for t in throttles)
                     + " |")
        lines.append(f"| trim, {label} (°) | " + " | ".join(f"{by[tab, t]['trim_deg']:.1f}" for t in throttles)
                     + " |")
    return "\n".join(lines)


def render_fidelity_waves(docs: dict) -> str:
    from planing_env.validation import responses_table

    doc = docs["validation"]
    return "\n".join([
        f"{_source(doc)}, {_model(doc)}. Regular head waves: Fridsma 20°, LCG 0.59 L, V/√L = 4, H/b = 0.111, "
        "prismatic bow, Zarnick's coefficients:", "", responses_table(doc["data"]["responses"])])


def render_fidelity_calm(docs: dict) -> str:
    doc = docs["validation"]
    data = doc["data"]
    rows = [r for r in data["calm_water"] if r.get("savitsky_trim_deg") is not None]
    if not rows:
        return f"{_source(doc)}: openplaning was not installed, no comparison with Savitsky's method."
    ratios = [r["speed_length_ratio"] for r in rows]
    dtrim = [r["trim_deg"] - r["savitsky_trim_deg"] for r in rows]
    dres = [100.0 * (r["resistance_over_weight"] / r["savitsky_resistance_over_weight"] - 1.0) for r in rows]
    text = (f"Calm water against Savitsky's method (openplaning {data.get('openplaning_version') or '?'}), "
            f"V/√L = {min(ratios):g} … {max(ratios):g} ({_validation_file(doc)}): our trim runs "
            f"{_signed_range(dtrim, '{:.1f}', '°', 'above', 'below')} Savitsky's and our resistance "
            f"{_signed_range(dres, '{:.0f}', '%', 'above', 'below')} it")
    fridsma = [r for r in data["calm_water"] if r.get("fridsma_trim_deg") is not None]
    for r in fridsma:
        text += (f"; at V/√L = {r['speed_length_ratio']:g} against Fridsma: trim {r['trim_deg']:.1f}° "
                 f"({r['fridsma_trim_deg']:.1f}° measured), R/W {r['resistance_over_weight']:.3f} "
                 f"({r['fridsma_resistance_over_weight']:.3f})")
    lines = [text + ".", "",
             "| V/√L | " + " | ".join(f"{v:g}" for v in ratios) + " |",
             "|---|" + "---|" * len(rows),
             "| trim ours / Savitsky (°) | "
             + " | ".join(f"{r['trim_deg']:.2f} / {r['savitsky_trim_deg']:.2f}" for r in rows) + " |",
             "| R/W ours / Savitsky | "
             + " | ".join(f"{r['resistance_over_weight']:.3f} / {r['savitsky_resistance_over_weight']:.3f}"
                          for r in rows) + " |"]
    return "\n".join(lines)


def render_fidelity_seaway(docs: dict) -> str:
    doc = docs["validation"]
    rows = doc["data"].get("seaway_comparison")
    if not rows:
        return "(No irregular-sea comparison in the result file: `planing-env validate --seaway` writes it.)"
    parts = []
    for bow in dict.fromkeys(r["bow"] for r in rows):
        ok = [r for r in rows if r["bow"] == bow and r["status"] == "ok"
              and r.get("sb_cg_g_at_savitsky_trim") and r.get("sb_bow_g_at_savitsky_trim")]
        failed = sum(1 for r in rows if r["bow"] == bow and r["status"] != "ok")
        if not ok:
            parts.append(f"no completed runs for the {bow} bow")
            continue
        cg = [r["a1_10_cg_g"] / r["sb_cg_g_at_savitsky_trim"] for r in ok]
        bw = [r["a1_10_bow_g"] / r["sb_bow_g_at_savitsky_trim"] for r in ok]
        waves = [r for r in ok if r.get("sb_cg_g_at_our_trim") and r["mean_trim_deg"] > 0]
        cg_w = [r["a1_10_cg_g"] / r["sb_cg_g_at_our_trim"] for r in waves]
        bw_w = [r["a1_10_bow_g"] / r["sb_bow_g_at_our_trim"] for r in waves]
        part = (f"for the {bow} bow {_range(cg, '{:.1f}')}× theirs at the CG and {_range(bw, '{:.1f}')}× at the "
                "bow at Savitsky's calm-water trim")
        if waves:
            part += f" ({_range(cg_w, '{:.1f}')}× and {_range(bw_w, '{:.1f}')}× at our mean trim in the waves)"
        part += f" over {len(ok)} conditions"
        if failed:
            part += f" ({failed} stopped by the kernel)"
        parts.append(part)
    r0 = rows[0]
    return (f"In irregular head seas (`planing-env validate --seaway`; {_validation_file(doc)}; "
            f"{r0['duration_s']:.0f} s of record per condition at model scale, Pierson–Moskowitz, seed {r0['seed']}) "
            "our A1/10 impact accelerations against Savitsky & Brown's (1976) regression run "
            + "; ".join(parts) + ".")


def render_fidelity_checks(docs: dict) -> str:
    doc = docs["validation"]
    c = doc["data"].get("checks")
    if not c:
        return "(No model checks in the result file: `planing-env validate` without --quick writes them.)"
    text = (f"The resonant case that pins the 2Uθ̇ terms ({_validation_file(doc)}): Fridsma 20°, LCG 0.62 L, "
            f"V/√L = 6, λ/L = 4 gives a pitch ratio of {c['resonant_pitch_ratio']:.2f} (2.2 expected; 4.1 if one "
            f"term is dropped). Doubling the strips ({c['strips']} → {2 * c['strips']}) changes the V/√L = 4 "
            f"ratios at λ/L = 2 and 4 by {c['max_change_doubling_strips']:.4f} at most, a quarter of the substep "
            f"by {c['max_change_quarter_substep']:.5f}.")
    conv = c.get("convergence")  # (files written before the validation measured it have none)
    if conv:
        integrator = conv[0].get("integrator", "rk4").upper()
        text += (f" The env's discretisation with {integrator} ({conv[0]['strips']} strips, substep "
                 f"{1e3 * conv[0]['substep_s']:g} ms) against 80 strips at Courant 0.125, the 10 m boat towed at "
                 "30 kn: the largest difference of bow/CG A1/10 and significant heave/pitch is "
                 + " / ".join(f"{r['max_abs_percent']:.2f}%" for r in conv) + " at JONSWAP Hs "
                 + " / ".join(f"{r['hs_m']:g}" for r in conv) + " m (criterion 1%).")
    return text


def render_fidelity_deviations(docs: dict) -> str:
    doc = docs["validation"]
    waves = {r["wavelength_over_length"]: r for r in doc["data"]["responses"]}
    calm = {r["speed_length_ratio"]: r for r in doc["data"]["calm_water"]}
    short, slow = waves.get(1.0), calm.get(3.0)
    if short is None or slow is None or slow.get("savitsky_resistance_over_weight") is None:
        return "(The validation file lacks λ/L = 1 or V/√L = 3 with Savitsky's figures.)"
    deficit = 100.0 * (slow["resistance_over_weight"] / slow["savitsky_resistance_over_weight"] - 1.0)
    share = slow.get("buoyancy_share")
    tail = (f", where Zarnick's vertical buoyancy carries {100 * share:.0f}% of the weight without drag"
            if share is not None else "")
    return (f"Known deviations, kept visible in the tests: heave at λ/L = 1 ({short['heave_ratio']:.2f} against "
            f"Zarnick's {short['zarnick_heave_ratio']:.2f} and Fridsma's {short['fridsma_heave_ratio']:.2f}; "
            f"converged, the pitch agrees); resistance at V/√L = 3 ({deficit:+.0f}% against Savitsky){tail}.")


def _validation_table(docs: dict, key: str, text, command: str, model: bool = True) -> str:
    """A table of the validation file's ``key`` rows, rendered by ``text`` (validation's own renderer);
    ``model``: say the file's model version (not for the env-based reward audit, whose text names its ids)."""
    doc = docs["validation"]
    rows = doc["data"].get(key)
    if not rows:
        return f"(No {key.replace('_', ' ')} in the result file: `{command}` writes it.)"
    return f"({_validation_file(doc) if model else _same_file(doc, 'validation')}) " + text(rows)


def render_severe(docs: dict) -> str:
    from planing_env.validation_seas import severe_seas_text

    return _validation_table(docs, "severe_seas", severe_seas_text, "planing-env validate --seaway")


def render_reward_audit(docs: dict) -> str:
    from planing_env.agents.reward_audit import reward_audit_text

    return _validation_table(docs, "reward_audit", reward_audit_text, "planing-env validate", model=False)


def render_drop_gauge(docs: dict) -> str:
    from planing_env.drop_test import drop_gauge_text, drop_gauge_verdict

    doc = docs.get("drop_gauge")
    if doc is None:
        return "(No drop-gauge result file: `planing-env drop --gauge-sweep --results docs/results/drop_gauge.json`.)"
    return f"({_source(doc)})\n\n" + drop_gauge_text(doc["data"]) + "\n\n" + drop_gauge_verdict(doc["data"])


def render_performance(docs: dict) -> str:
    from planing_env.benchmark import current_results, goal_table

    doc = docs["bench"]
    r = current_results(doc["data"]["results"])  # (a file from before the results named their env id: -v1's)
    env_rows = f"; the env rows on `{r['env_id']}`" if "env_steps_per_s" in r else ""
    m = doc.get("machine") or {}
    cores = f"{m['cpu_count']}-core " if m.get("cpu_count") else ""
    load = m.get("load_average")
    busy = bool(load and m.get("cpu_count") and load[1] > 0.5 * m["cpu_count"])
    load = f" (5-min load average {load[1]:.1f} when it finished)" if load else ""
    lines = [
        f"{_source(doc)}, on a {cores}{m.get('machine', '?')} machine{load}; best of {r['repeats']:.0f} (kernel) and "
        f"{r.get('env_repeats', 0):.0f} (env) repeats, measured side by side in one run{env_rows}:",
        *(["", "**Measured while other work loaded the machine; the timings are not representative: rerun "
               "`python -m tools.readme --regenerate --only bench` on a quiet machine.**"] if busy else []),
        "",
        "| figure | value | goal |",
        "|---|---|---|",
        *(f"| {figure} | {value} | {goal} |" if goal else f"| {figure} | {value} | |"
          for figure, value, goal in goal_table(r)),
    ]
    return "\n".join(lines)


def _display_name(controller: str) -> str:
    if controller.startswith("zoo:distil_"):
        track, _, variant = controller[len("zoo:distil_"):].partition("_")
        return f"distilled {track}{', ' + variant if variant else ''} (zoo)"
    if controller.startswith("zoo:"):
        algo, _, variant = controller[4:].partition("_")
        return f"{algo.upper()}{' + ' + variant if variant else ''} (zoo)"
    return controller


def _reports(doc: dict) -> list[dict]:
    """An evaluation file's reports: its one report, or a --speed-matched file's list (the agent's first)."""
    data = doc["data"]
    return data.get("results") or [data]


def _doc_grid(doc: dict) -> str:
    """The grid name of an evaluation file."""
    return _reports(doc)[0].get("grid", {}).get("name", "standard")


def _evaluation_docs(docs: dict, grid: str | None = None) -> list[dict]:
    """The evaluation files on ``grid``; by default those of every grid but the rough selection grid (its
    training-side seeds have a table of their own)."""
    names = [j.name for j in JOBS if j.name.startswith("evaluate_")]
    extra = sorted(k for k in docs if k.startswith("evaluate_") and k not in names)
    wanted = (lambda g: g != "rough") if grid is None else (lambda g: g == grid)
    return [docs[k] for k in names + extra if k in docs and wanted(_doc_grid(docs[k]))]


def render_safety(docs: dict) -> str:
    """Nose-dive rates on the rough selection grid with Wilson intervals, each controller paired with damping
    on the same seas (the runs where one ends and the other does not, and the rate difference's paired
    bootstrap interval)."""
    import numpy as np

    from planing_env.agents.evaluate import GRIDS
    from planing_env.agents.stats import BOOTSTRAP_RESAMPLES, paired_bootstrap, paired_runs, wilson_interval
    from planing_env.envs.config import config_for_id
    from planing_env.units import KNOT

    files = {_reports(doc)[0]["controller"]: doc for doc in _evaluation_docs(docs, "rough")}
    if "damping" not in files:
        return ("(No damping file on the rough grid: "
                "`python -m tools.readme --regenerate --only evaluate_damping_rough`.)")
    g = GRIDS["rough"]
    base = _reports(files["damping"])[0]
    model = base.get("env_id", UNRECORDED_ENV_ID)
    lines = [f"The rough selection grid, model `{model}`: {len(g.seeds)} runs of {g.duration_s:g} s in Hs "
             f"{g.hs_m[0]:g} m, Tp {g.tp_s[0]:g} s (JONSWAP), training-side seeds {g.seeds[0]}–{g.seeds[-1]} "
             f"({_dates(list(files.values()))}; `planing-env evaluate --controller <name> --grid rough`). Rate: "
             "the runs that ended early, with the Wilson 95% interval; against damping: the runs where only this "
             "controller ended / only damping ended, and the rate difference with its paired bootstrap 95% interval "
             f"({BOOTSTRAP_RESAMPLES:,} resamples):", "",
             "| controller | track | ended early | rate [95%] | causes | vs damping: only this / only damping | "
             "rate − damping's | speed (kn) | bow A1/10 (g) | crew VDV | return |",
             "|---|---|---|---|---|---|---|---|---|---|---|"]
    summary = []
    for controller in [c for c in ROUGH if c in files] + sorted(set(files) - set(ROUGH)):
        report = _reports(files[controller])[0]
        o = report["overall"]
        runs = report["runs"]
        ends = sum(r["terminated"] for r in runs)
        summary.append((_display_name(controller), ends, o["mean_return"], o["a1_10_bow_g"], len(runs)))
        rate = wilson_interval(ends, len(runs))
        causes = ", ".join(_counted(n, c) for c, n in (o.get("termination_causes") or {}).items()) or "—"
        pairs = paired_runs(runs, base["runs"])
        if controller == "damping" or len(pairs) < 2:
            versus = difference = "—"
        else:
            mine = np.array([a["terminated"] for a, _ in pairs], dtype=float)
            theirs = np.array([b["terminated"] for _, b in pairs], dtype=float)
            versus = f"{int(np.sum((mine == 1) & (theirs == 0)))} / {int(np.sum((mine == 0) & (theirs == 1)))}"
            d = paired_bootstrap(mine, theirs, "difference")
            difference = f"{100 * d['estimate']:+.0f} [{100 * d['low']:+.0f}, {100 * d['high']:+.0f}] pts"
        track = report.get("track", "standard")
        lines.append(f"| {_display_name(controller)} | {track} | {ends}/{len(runs)} | {100 * rate['rate']:.0f}% "
                     f"[{100 * rate['low']:.0f}, {100 * rate['high']:.0f}] | {causes} | {versus} | {difference} | "
                     f"{o['mean_speed_mps'] / KNOT:.1f} | {o['a1_10_bow_g']:.2f} | {o['vdv_crew']:.1f} | "
                     f"{o['mean_return']:.0f} |")
    # Where the benchmark's own terminations fell (every file of the other grids on this model).
    where = {}
    for doc in _evaluation_docs(docs):
        for r in _reports(doc):
            if r.get("env_id", UNRECORDED_ENV_ID) == model:
                for run in r.get("runs", []):
                    if run["terminated"]:
                        key = (run["hs_m"], run["tp_s"])
                        where[key] = where.get(key, 0) + 1
    if where:
        here = where.get((g.hs_m[0], g.tp_s[0]), 0)
        others = ", ".join(f"{n} in Hs {hs:g} m, Tp {tp:g} s" for (hs, tp), n in sorted(where.items())
                           if (hs, tp) != (g.hs_m[0], g.tp_s[0]))
        lines += ["", f"Of the {sum(where.values())} terminations in the other evaluation files on `{model}`, {here} "
                      f"fell in this sea{' (' + others + ')' if others else ''}."]
    safe = [row for row in summary if row[1] == 0]
    risky = [row for row in summary if row[1] > 0]
    if safe and risky:
        best_safe = max(safe, key=lambda row: row[2])
        above = [row for row in risky if row[2] > best_safe[2]]
        lines += ["", f"Never ended early: {', '.join(r[0] for r in safe)} (bow A1/10 "
                      f"{_range([r[3] for r in safe], '{:.1f}')} g); ended early: {', '.join(r[0] for r in risky)} "
                      f"(bow A1/10 {_range([r[3] for r in risky], '{:.1f}')} g)."]
        bar = next((r for r in summary if r[0] == "damping"), None)
        per_grid = _rough_sea_runs_per_standard_grid()
        if bar and bar[1] and per_grid:
            p = bar[1] / len(base["runs"])
            lines.append(f"The standard grid holds {per_grid} runs of this sea: a controller with damping's rate here "
                         f"ends none of them with probability (1 − {p:.3f})^{per_grid} = {(1 - p) ** per_grid:.2f}, "
                         f"and none on two such grids with {(1 - p) ** (2 * per_grid):.2f}.")
        if above:
            lines.append(f"The reward ranks {len(above)} of the controllers that ended early above the best that "
                         f"never did ({best_safe[0]}, return {best_safe[2]:.0f}): "
                         + ", ".join(f"{r[0]} {r[2]:.0f} with {r[1]} ended" for r in above) + ".")
            # The extra cost per early end at which the mean return would put each below the best safe one:
            # (return − safe return) / rate. Exact for controllers that do not see the reward (their runs are
            # the same under any reward); a planner that maximises it would plan otherwise.
            config = config_for_id(model)
            making_way = config.reward.making_way * g.duration_s * config.control_hz
            prices = sorted(((r[2] - best_safe[2]) / (r[1] / r[4]), r[0]) for r in above)
            lines.append(f"An early end would have to cost this much more than the making way it forfeits for the "
                         f"mean return to rank {best_safe[0]} above each: "
                         + ", ".join(f"{name} {price:,.0f}" for price, name in prices)
                         + f" (the return's units; a whole {g.duration_s:g}-s run of making way at the target "
                           f"speed is {making_way:,.0f}). The planner maximises the reward, so under another it "
                           "would plan otherwise; the others' runs would be the same.")
    return "\n".join(lines)


def render_results(docs: dict) -> str:
    from planing_env.agents.evaluate import EvaluationReport, comparison_table

    files = _evaluation_docs(docs)
    if not files:
        return "(No evaluation result files in docs/results/.)"
    first, matched = [], []
    for doc in files:
        reports = [EvaluationReport(**r) for r in _reports(doc)]
        reports[0].controller = _display_name(reports[0].controller)
        for r in reports:
            if r.seed_offset:
                r.controller += f", seeds +{r.seed_offset}"
        first.append(reports[0])
        for r in reports[1:]:  # speed-matched rows name the row whose speed they hold
            r.controller = f"{r.controller} (as {reports[0].controller})"
            matched.append(r)
    grids = {(r.grid["name"], r.grid["version"]) for r in first + matched}
    models = sorted({r.env_id for r in first + matched})
    g = first[0].grid
    runs = len(g["hs_m"]) * len(g["tp_s"]) * len(g["seeds"])
    grid = f"`{g['name']}` grid v{g['version']}" if len(grids) == 1 else "grids " + ", ".join(
        f"`{n}` v{v}" for n, v in sorted(grids))
    plural = "s" if runs != 1 else ""
    head = (f"Results on the {grid}, model {' and '.join(f'`{m}`' for m in models)} ({runs} run{plural} of "
            f"{g['duration_s']:g} s per controller; {_dates(files)}, "
            f"planing-env {_versions(files)}; each row from `planing-env evaluate --controller <name> "
            f"--grid {g['name']} --results {RESULTS_DIR}/evaluate_<name>.json`, the agents' with "
            "`--speed-matched`):")
    text = head + "\n\n" + comparison_table(first + matched)
    if any("return_iqm" not in r.overall for r in first + matched):
        text += ("\n\nIQM: the interquartile mean of the runs' returns (the mean of the middle 50%, robust to one "
                 "run's termination penalty; Agarwal et al. 2021); \"—\" where the result file predates per-run "
                 "records.")
    else:
        text += ("\n\nIQM: the interquartile mean of the runs' returns (the mean of the middle 50%, robust to one "
                 "run's termination penalty; Agarwal et al. 2021).")
    return text


def _interval(stat: dict | None, fmt) -> str:
    return "" if stat is None else f" [{fmt(stat['low'])}, {fmt(stat['high'])}]"


def render_main_command(docs: dict) -> str:
    """What the README's main command printed when it was last run: the student against damping (return)
    and against damping holding its speed (bow A1/10, crew VDV), paired, and where its terminations fell."""
    from planing_env.units import KNOT

    doc = docs.get("main_command")
    if doc is None:
        return "(No result file of the main command: `python -m tools.readme --regenerate --only main_command`.)"
    d = doc["data"]
    student, bar, matched = d["results"]
    against_bar, against_matched = d["comparison"]["against_damping"], d["comparison"]["against_matched"]

    def cell(stat, fmt):
        return fmt(stat["estimate"]) + _interval(stat, fmt)

    def percent(v):
        return f"{100 * v:+.0f}%"

    ended = _terminations_said(student["runs"]) or "none"
    last = d["rounds"][-1]
    kept = " (it kept its starting weights)" if last.get("best_epoch") == 0 else ""
    load = (doc.get("machine") or {}).get("load_average")
    return (f"Last run {doc['date']} (planing-env {doc['planing_env_version']}, {doc['wall_s']:.0f} s of wall time"
            + (f" at a load of {load[0]:.1f} on {doc['machine']['cpu_count']} cores" if load else "")
            + f"; `{RESULTS_DIR}/main_command.json`): {d['labels']:,} labels, the round's refit "
            f"{last.get('refit') or 'warm'} with its best held-out epoch {last.get('best_epoch')}{kept}. On grid "
            f"`{d['grid']}` ({len(student['runs'])} runs, `{student.get('env_id', UNRECORDED_ENV_ID)}`): return "
            f"{cell(against_bar['return'], '{:.3f}'.format)} × damping's, speed "
            f"{student['overall']['mean_speed_mps'] / KNOT:.1f} kn against "
            f"{bar['overall']['mean_speed_mps'] / KNOT:.1f}; "
            f"against {matched['controller']} bow A1/10 "
            f"{cell(against_matched['bow'], percent)}, crew VDV {cell(against_matched['vdv'], percent)} (paired "
            f"bootstrap 95% intervals); terminations: {ended}.")


def _counted(n: int, cause: str) -> str:
    """"1 nose-dive", "2 nose-dives": a count of a termination cause (its name as a record or a report gives it)."""
    return f"{n} {cause.replace('_', '-')}{'s' if n > 1 else ''}"


def _terminations_said(runs: list) -> str:
    """The terminated runs by cause and sea ("1 nose-dive in Hs 1.5 m, Tp 5 s, …"; "" if none ended)."""
    where: dict = {}
    for r in runs:
        if r["terminated"]:
            key = (r["hs_m"], r["tp_s"], r.get("termination_reason") or "ended")
            where[key] = where.get(key, 0) + 1
    return ", ".join(f"{_counted(n, reason)} in Hs {hs:g} m, Tp {tp:g} s"
                     for (hs, tp, reason), n in sorted(where.items()))


def _rough_sea_runs_per_standard_grid() -> int:
    """How many runs of the rough grid's sea the standard grid holds (its count of terminations rests on them)."""
    from planing_env.agents.evaluate import GRIDS

    rough, standard = GRIDS["rough"], GRIDS["standard"]
    return len(standard.seeds) * standard.conditions().count((rough.hs_m[0], rough.tp_s[0]))


def render_goal(docs: dict) -> str:
    """The agents issue's goal per track (:data:`planing_env.agents.goals.GOALS`), checked from the
    evaluation files: each agent (and the oracle) against `damping` (return, speed), against `damping`
    holding the agent's speed (bow A1/10, crew VDV) and against the planner (the `mpc-oracle` with the highest
    return on the same grid: :func:`_is_planner`), each
    figure with its paired percentile bootstrap 95% interval over the runs where the files hold per-run
    records (:func:`planing_env.agents.evaluate.paired_comparison`)."""
    from planing_env.agents.evaluate import paired_comparison
    from planing_env.agents.goals import GOALS
    from planing_env.agents.stats import BOOTSTRAP_RESAMPLES
    from planing_env.units import KNOT

    if docs.get("evaluate_damping") is None:
        return "(No damping evaluation file.)"
    bars = {_grid_key(doc["data"], seeds=True): doc["data"] for doc in _evaluation_docs(docs)
            if doc["data"].get("controller") == "damping"}
    files = [doc["data"]["results"] for doc in _evaluation_docs(docs) if doc["data"].get("results")]
    planners: dict = {}  # per grid the planner with the highest return (3 s or 4.5 s ahead): the ceiling
    for r in files:
        key = _grid_key(r[0], seeds=True)
        if _is_planner(r[0]["controller"]) and (
                key not in planners or r[0]["overall"]["mean_return"] > planners[key]["overall"]["mean_return"]):
            planners[key] = r[0]
    lines = ["The bar each track has to clear, computed from the result files above (\"damping@speed\": `damping` "
             "holding the agent's mean speed; the planner: the `mpc-oracle` with the highest return on the same "
             "grid, of those evaluated there):", ""]
    lines += [f"- `{track}`: {goal.text()}." for track, goal in GOALS.items() if goal is not None]
    lines += ["", "The privileged track reads the simulator and is never compared with the other tracks; the "
              "planner is the ceiling, not a controller. In brackets: the percentile bootstrap 95% interval over "
              f"the runs, paired by sea (the same Hs, Tp and seed; {BOOTSTRAP_RESAMPLES:,} resamples, seed 0). "
              "The pooled rows put an agent's runs on every seed offset together (with damping's and damping@speed's "
              "on the same seeds): a steadier estimate than one grid's, while the goal is judged grid by grid.", "",
              "| controller | track | return / damping's | return / planner's | speed − damping's (kn) | "
              "bow A1/10 vs damping@speed | crew VDV vs damping@speed | terminations | goal |",
              "|---|---|---|---|---|---|---|---|---|"]
    undated = False
    verdicts: dict = {}  # per track, every zoo agent's row: (its report, what it misses)
    for results in files:
        agent = results[0]
        matched = _damping_at_speed(results)
        if matched is None:
            continue
        track = agent.get("track", "standard")
        base = bars.get(_grid_key(agent, seeds=True))
        if base is None:  # no damping run on these seeds and this model
            continue
        bar = base["overall"]
        o, m = agent["overall"], matched["overall"]
        ratio = o["mean_return"] / bar["mean_return"]
        dv = (o["mean_speed_mps"] - bar["mean_speed_mps"]) / KNOT
        bow = o["a1_10_bow_g"] / m["a1_10_bow_g"] - 1.0
        vdv = o["vdv_crew"] / m["vdv_crew"] - 1.0
        against_bar = paired_comparison(agent, base)
        against_matched = paired_comparison(agent, matched)
        undated |= against_bar is None or against_matched is None
        ratio_ci = _interval(against_bar and against_bar["return"], "{:.3f}".format)
        bow_ci = _interval(against_matched and against_matched["bow"], lambda v: f"{100 * v:+.0f}")
        vdv_ci = _interval(against_matched and against_matched["vdv"], lambda v: f"{100 * v:+.0f}")
        planner = planners.get(_grid_key(agent, seeds=True))
        planner_ratio = None if planner is None else o["mean_return"] / planner["overall"]["mean_return"]
        if planner is None or planner is agent:
            planner_cell = "—"
        else:
            against_planner = paired_comparison(agent, planner)
            planner_cell = f"{planner_ratio:.3f}" + _interval(against_planner and against_planner["return"],
                                                             "{:.3f}".format)
        goal = GOALS.get(track)
        if goal is None:
            verdict = "the ceiling" if _is_planner(agent["controller"]) else "—"
        else:
            missed = goal.shortfalls(return_ratio=ratio, terminations=o["terminations"], speed_kn=dv, bow=bow,
                                     vdv=vdv, bow_high=against_matched and against_matched["bow"]["high"],
                                     vdv_high=against_matched and against_matched["vdv"]["high"],
                                     planner_ratio=planner_ratio)
            said = [words + (f" ({_terminations_said(agent['runs'])})" if key == "terminations" and agent.get("runs")
                              else "") for key, words in missed or ()]  # how and where the runs ended
            verdict = "no planner file" if missed is None else "not met: " + "; ".join(said) if missed else "met"
        shift = f", seeds +{agent['seed_offset']}" if agent.get("seed_offset") else ""
        if goal is not None and missed is not None and str(agent["controller"]).startswith("zoo:"):
            verdicts.setdefault(track, []).append((agent, missed))
        lines.append(f"| {_display_name(agent['controller'])}{shift} | {track} | {ratio:.3f}{ratio_ci} | "
                     f"{planner_cell} | "
                     f"{dv:+.1f} | {100 * bow:+.0f}%{bow_ci} | {100 * vdv:+.0f}%{vdv_ci} | {o['terminations']} | "
                     f"{verdict} |")
    lines += _pooled_goal_rows(files, bars)
    lines += _goal_findings(verdicts, docs)
    if undated:
        lines += ["", "Rows without an interval come from result files written before the evaluation recorded each "
                      "run: regenerate them for the paired intervals."]
    return "\n".join(lines)


def _goal_findings(verdicts: dict, docs: dict) -> list[str]:
    """Per track, what its zoo agents reach: the rows that meet the rung, what the others miss (counted per
    criterion, the terminations by cause and sea) and the track's nose-dive rates on the rough grid, where
    almost every termination falls, beside damping's and the planner's."""
    from planing_env.agents.goals import CRITERIA

    rough = {}
    for doc in _evaluation_docs(docs, "rough"):
        report = _reports(doc)[0]
        rough[report["controller"]] = (report.get("track", "standard"), report["overall"]["terminations"],
                                       len(report.get("runs") or ()))
    per_grid = _rough_sea_runs_per_standard_grid()
    lines = ["", "What each track's agents reach, from the rows above (all grids but the pooled rows) and the "
                 "rough grid's early ends (the safety table below):", ""]
    for track, rows in verdicts.items():
        met = [f"{_display_name(a['controller'])}"
               + (f" on seeds +{a['seed_offset']}" if a.get("seed_offset") else " on the standard seeds")
               for a, missed in rows if not missed]
        missing = [missed for _, missed in rows if missed]
        counts = [(words, sum(any(k == key for k, _ in missed) for missed in missing))
                  for key, words in CRITERIA.items()]
        ended = _terminations_said([r for a, missed in rows for r in a.get("runs") or () if missed])
        said = ", ".join(f"{words} on {n}" for words, n in sorted(counts, key=lambda c: -c[1]) if n)
        text = (f"- `{track}`: {len(met)} of the {len(rows)} row{'s' if len(rows) > 1 else ''} of its zoo agents "
                f"meet{'s' if len(rows) == 1 else ''} the rung" + (f" ({'; '.join(met)})" if met else "") + ".")
        if missing:
            text += f" Missed by {said}" + (f" (the runs that ended: {ended})." if ended else ".")
        rates = sorted((ends, n, name) for name, (t, ends, n) in rough.items()
                       if t == track and str(name).startswith("zoo:") and n)
        if rates:
            span = f"{rates[0][0]}" if rates[0][0] == rates[-1][0] else f"{rates[0][0]}–{rates[-1][0]}"
            text += (f" On the rough grid its zoo agents ended {span} of {rates[0][1]} runs early"
                     + (f" (damping {rough['damping'][1]})" if "damping" in rough else ""))
            if per_grid:  # how likely a grid's few runs of that sea all finish at those rates
                chances = sorted((1.0 - ends / n) ** per_grid for ends, n, _ in rates)
                text += (f": at such a rate the standard grid's {per_grid} runs of that sea all finish with "
                         f"probability {_range(chances, '{:.2f}')}")
            text += "."
        lines.append(text)
    planners = sorted((ends, name) for name, (_, ends, n) in rough.items() if _is_planner(name) and n)
    if planners:
        lines.append("- The planner, on the rough grid: " + ", ".join(f"`{name}` ended {ends}" for ends, name in
                                                                    planners) + ".")
    return lines if verdicts else []


def _is_planner(controller: str) -> bool:
    """``mpc-oracle`` with any settings (``mpc-oracle:horizon_s=4.5``): a ceiling, not an agent."""
    from planing_env.agents.evaluate import ORACLE_NAME

    return str(controller).partition(":")[0] == ORACLE_NAME


def _pooled_goal_rows(files: list, bars: dict) -> list[str]:
    """Per agent with files on several seed offsets of one grid: every run pooled, paired by sea with
    damping's and damping@speed's runs on the same seeds (a steadier estimate than one grid's 24 runs; the
    goal itself is judged per grid)."""
    from planing_env.agents.evaluate import paired_comparison
    from planing_env.units import KNOT

    groups: dict = {}
    for results in files:
        agent, matched = results[0], _damping_at_speed(results)
        base = bars.get(_grid_key(agent, seeds=True))
        if matched is None or base is None or _is_planner(agent["controller"]):
            continue
        groups.setdefault((agent["controller"], _grid_key(agent)), []).append((agent, matched, base))
    rows = []
    for (controller, _), members in groups.items():
        if len(members) < 2:
            continue
        agent_runs = [r for a, _, _ in members for r in a["runs"]]
        against_bar = paired_comparison({"runs": agent_runs}, {"runs": [r for _, _, b in members for r in b["runs"]]})
        against_matched = paired_comparison({"runs": agent_runs},
                                            {"runs": [r for _, m, _ in members for r in m["runs"]]})
        if against_bar is None or against_matched is None:
            continue
        speed = sum(a["overall"]["mean_speed_mps"] for a, _, _ in members) / len(members)
        bar_speed = sum(b["overall"]["mean_speed_mps"] for _, _, b in members) / len(members)
        ends = sum(a["overall"]["terminations"] for a, _, _ in members)
        bar_ends = sum(b["overall"]["terminations"] for _, _, b in members)
        offsets = ", ".join(f"+{a['seed_offset']}" if a.get("seed_offset") else "0" for a, _, _ in members)
        r, bow, vdv = against_bar["return"], against_matched["bow"], against_matched["vdv"]
        pct = lambda v: f"{100 * v:+.0f}"  # noqa: E731  (as the per-grid rows' cells)
        rows.append(f"| {_display_name(controller)}, {len(members)} grids pooled (seeds {offsets}) | "
                    f"{members[0][0].get('track', 'standard')} | {r['estimate']:.3f}{_interval(r, '{:.3f}'.format)} | "
                    f"— | {(speed - bar_speed) / KNOT:+.1f} | {pct(bow['estimate'])}%{_interval(bow, pct)} | "
                    f"{pct(vdv['estimate'])}%{_interval(vdv, pct)} | {ends} (damping {bar_ends}) | "
                    "pooled: not the goal's test |")
    return rows


LADDER = (("standard", "zoo:distil_standard"), ("standard", "zoo:distil_standard_eased"),
          ("standard", "zoo:distil_standard_cautious"),
          ("standard", "zoo:finetuned_standard"),
          ("instrumented", "zoo:distil_instrumented"), ("instrumented", "zoo:finetuned_instrumented"),
          ("privileged", "zoo:distil_privileged"))
"""The ladder's rungs: per track, the distilled student (the standard one also on a base easing its speed on
bow slams) and the student fine-tuned on the reward."""


def render_ladder(docs: dict) -> str:
    """What each sensor is worth: per track the shipped agents against damping (the bar), damping holding
    each agent's speed, and the planner (the ceiling), all on the standard grid and the same seas."""
    from planing_env.agents.evaluate import ORACLE_NAME
    from planing_env.units import KNOT

    def row(label, track, r, bar, matched=None):
        o = r["overall"]
        causes = o.get("termination_causes") or {}
        said = ", ".join(_counted(n, c) for c, n in causes.items())
        ends = str(o["terminations"]) + (f" ({said})" if causes else "")
        vs = "" if matched is None else " ({:+.0f}%)"
        bow = f"{o['a1_10_bow_g']:.2f}" + (vs.format(100 * (o['a1_10_bow_g'] / matched['a1_10_bow_g'] - 1))
                                          if matched else "")
        vdv = f"{o['vdv_crew']:.1f}" + (vs.format(100 * (o['vdv_crew'] / matched['vdv_crew'] - 1))
                                        if matched else "")
        return (f"| {track} | {label} | {o['mean_return']:.0f} | {o['mean_return'] / bar['mean_return']:.3f} | "
                f"{o['mean_speed_mps'] / KNOT:.1f} | {bow} | {vdv} | {ends} |")

    base = docs.get("evaluate_damping")
    if base is None:
        return "(No damping evaluation file.)"
    bar = base["data"]["overall"]
    stems = {f"evaluate_{c.replace(':', '_')}": (t, c) for t, c in LADDER}
    present = [(stems[k], docs[k]) for k in stems if k in docs]
    if not present:
        return "(No distilled agent's result file yet: `planing-env distil`, then `python -m tools.zoo`.)"
    model = base["data"].get("env_id", UNRECORDED_ENV_ID)
    planners = [(name, docs[stem]) for name in (ORACLE_NAME, LONG_HORIZON_PLANNER)
                if (stem := _evaluate(name).name) in docs]
    lines = [f"The ladder of information on the `standard` grid, model `{model}` "
             f"({_dates([d for _, d in present + planners] + [base])}; from the result files of the results table "
             "above). "
             "Return / damping's: against `damping` at its own 30 kn target; bow A1/10 and crew VDV in brackets: "
             "against `damping` holding the agent's mean speed (same seas):", "",
             "| track | controller | return | / damping's | speed (kn) | bow A1/10 (g) | crew VDV (m/s^1.75) | "
             "terminations |", "|---|---|---|---|---|---|---|---|",
             row("damping (the bar)", "standard", base["data"], bar)]
    for (track, controller), doc in present:
        results = doc["data"]["results"]
        matched = _damping_at_speed(results)
        matched = matched and matched["overall"]
        lines.append(row(_display_name(controller), track, results[0], bar, matched))
    for planner, oracle in planners:
        lines.append(row(f"{planner} (the ceiling)", "perfect information", _reports(oracle)[0], bar))
    return "\n".join(lines)


ZOO = ROOT / "planing_env" / "agents" / "zoo"


def render_zoo(docs: dict) -> str:
    """The shipped models, from their training records in the zoo (what the records say, not typed)."""
    import json

    from planing_env.agents.evaluate import track_of
    from planing_env.envs.config import config_for_id

    lines = ["| zoo name | track | model | method | labels or steps | residual | how it was made |",
             "|---|---|---|---|---|---|---|"]
    records = sorted(ZOO.glob("*/*_train_info.json"), key=lambda p: (not p.parent.name.startswith("distil"),
                                                                      p.parent.name))
    for path in records:
        info = json.loads(path.read_text())
        name = path.parent.name
        changes = {k: tuple(v) if isinstance(v, list) else v for k, v in (info.get("config_changes") or {}).items()}
        track = track_of(None, config_for_id(info["env_id"], **changes))
        method = info.get("method", "reinforcement learning")
        if method == "distil":
            d = info["distillation"]
            rounds = len([r for r in d["rounds"] if r["round"] != "fit"])
            rounds = max([rounds] + [r.get("source_rounds_done", 0) for r in d["rounds"] if r["round"] == "fit"])
            amount = f"{d['labels']:,} planner labels, {rounds} DAgger rounds"
            method = "DAgger on `mpc-oracle`"
        else:
            amount = f"{info['timesteps_done']:,} steps"
            method = f"{info['algo'].upper()} on the reward"
        how = (info.get("shipped") or {}).get("command") or (
            f"{info['wall_s'] / 60:.0f} min on a loaded 2-core machine" if "wall_s" in info else "")
        base = info.get("residual") or "—"
        ease = (info.get("residual_gains") or {}).get("ease_threshold_g")
        if ease is not None:  # a base that eases its speed on bow slams
            base += f" easing above {ease:g} g"
        lines.append(f"| `zoo:{name}` | {track} | `{info['env_id']}` | {method} | {amount} | "
                     f"{base} × {info.get('residual_scale', 1):g} | {how} |")
    return "\n".join(lines)


def _damping_at_speed(results: list[dict]) -> dict | None:
    """The `damping@<speed>` report of a `--speed-matched` file (damping holding the agent's speed)."""
    return next((r for r in results[1:] if r["controller"].startswith("damping@")), None)


def _grid_key(report: dict, seeds: bool = False) -> tuple:
    """The grid a report ran (name, version, model; with ``seeds`` its seed offset too): reports compare
    only on the same key (files without a model are -v1's)."""
    g = report.get("grid", {})
    key = g.get("name"), g.get("version"), report.get("env_id", UNRECORDED_ENV_ID)
    return (*key, report.get("seed_offset", 0)) if seeds else key


def render_reward_sweep(docs: dict) -> str:
    from planing_env.agents.reward_design import sweep_text
    from planing_env.envs.config import RewardWeights

    doc = docs.get("reward_sweep")
    if doc is None:
        return "(No reward sweep result file: `planing-env reward-sweep --results docs/results/reward_sweep.json`.)"
    weights = RewardWeights(**doc["data"]["weights"])
    return f"{_source(doc)}: " + sweep_text(doc["data"]["rows"], weights)


def render_learning_curves(docs: dict) -> str:
    from planing_env.agents.evaluate import learning_curves_text

    doc = docs.get("learning_curves")
    if doc is None:
        return ("(No learning-curve result file: `planing-env curve RUN_DIR... --results "
                "docs/results/learning_curves.json` writes it from training run folders.)")
    return f"{_source(doc)}: " + learning_curves_text(doc["data"])


def render_regenerate(docs: dict) -> str:
    lines = ["| result file | command | time (s) | date |", "|---|---|---|---|"]
    total = 0.0
    for job in JOBS:
        doc = docs.get(job.name)
        if doc is None:
            lines.append(f"| `{job.path}` | (missing) | | |")
            continue
        wall = doc.get("wall_s")
        total += wall or 0.0
        lines.append(f"| `{job.path}` | `{doc['command']}` | {'?' if wall is None else f'{wall:.0f}'} | "
                     f"{doc['date']} |")
    lines.append(f"| all | `python -m tools.readme --regenerate` | {total:.0f} | |")
    return "\n".join(lines)


def render_speed_loss(docs: dict) -> str:
    from planing_env.speed_loss import speed_loss_text

    doc = docs["speed_loss"]
    d = doc["data"]
    return (f"Speed (kn) at fixed throttle against Hs, {_source(doc)}: the registered `PlaningHull-vN` boat at a "
            "fixed action (tabs up) from the calm-water speed of its throttle, JONSWAP γ 3.3, "
            f"T_p {d['tp_s']:g} s; mean [min–max] over sea seeds {', '.join(map(str, d['seeds']))} of the speed "
            f"averaged over {d['average_from_s']:g}–{d['episode_s']:g} s. Savitsky & Brown's estimate: the "
            "calm-water speed at which the thrust meets the calm resistance plus their R_AW (extrapolated above "
            "Hs 1.4 m = 0.7 b); \"off the plane\": not even at C_V 1.5.\n\n" + speed_loss_text(d["rows"]))


TABLES = {
    "speed": render_speed,
    "speed-loss": render_speed_loss,
    "reward-sweep": render_reward_sweep,
    "learning-curves": render_learning_curves,
    "fidelity-waves": render_fidelity_waves,
    "fidelity-calm": render_fidelity_calm,
    "fidelity-seaway": render_fidelity_seaway,
    "severe": render_severe,
    "fidelity-checks": render_fidelity_checks,
    "fidelity-deviations": render_fidelity_deviations,
    "reward-audit": render_reward_audit,
    "drop-gauge": render_drop_gauge,
    "performance": render_performance,
    "results": render_results,
    "goal": render_goal,
    "main-command": render_main_command,
    "ladder": render_ladder,
    "safety": render_safety,
    "zoo": render_zoo,
    "regenerate": render_regenerate,
}
"""Marker name → renderer of the block between ``<!-- table:NAME -->`` and ``<!-- /table:NAME -->``."""


# --------------------------------------------------------------------------------------------------
def load_results(root: Path = ROOT) -> dict:
    """Every result file of ``docs/results/``, by stem."""
    folder = Path(root) / RESULTS_DIR
    return {p.stem: read_results(p) for p in sorted(folder.glob("*.json"))}


def render(text: str, docs: dict) -> str:
    """``text`` (the README) with every marked table rendered from ``docs``; every table must be marked."""
    for name, fn in TABLES.items():
        pattern = re.compile(rf"(<!-- table:{re.escape(name)} -->\n)(.*?)(<!-- /table:{re.escape(name)} -->)", re.S)
        found = pattern.findall(text)
        if len(found) != 1:
            raise ValueError(f"README: expected one <!-- table:{name} --> … <!-- /table:{name} --> block, "
                             f"found {len(found)}")
        body = fn(docs)
        text = pattern.sub(lambda m, body=body: m.group(1) + body + "\n" + m.group(3), text)
    return text


def regenerate(jobs, root: Path = ROOT, log=print) -> list[tuple[str, float]]:
    """Run each job's command (a fresh ``python -m planing_env.cli`` process, in ``root``); stop at a failure."""
    times = []
    for job in jobs:
        missing = [p for p in job.inputs if not (Path(root) / p).exists()]
        if missing:
            log(f"skipping {job.name}: it needs {', '.join(missing)} (training runs; see the README)")
            continue
        for folder in job.clean:
            shutil.rmtree(Path(root) / folder, ignore_errors=True)
        argv = job.full_argv()
        log(f"[{time.strftime('%H:%M:%S')}] planing-env {' '.join(argv)}")
        t0 = time.perf_counter()
        done = subprocess.run([sys.executable, "-m", "planing_env.cli", *argv], cwd=root,
                              stdout=subprocess.DEVNULL)
        wall = time.perf_counter() - t0
        if done.returncode != 0:
            raise RuntimeError(f"`planing-env {' '.join(argv)}` failed (exit {done.returncode})")
        log(f"    {wall:.0f} s")
        times.append((job.name, wall))
    return times


def main(argv=None) -> int:
    p = argparse.ArgumentParser(prog="python -m tools.readme", description=__doc__.splitlines()[0])
    p.add_argument("--check", action="store_true", help="exit 1 if README.md differs from what the files give")
    p.add_argument("--regenerate", action="store_true", help="rerun the commands that write the result files first")
    p.add_argument("--quick", action="store_true", help="with --regenerate: only the fast result files")
    p.add_argument("--only", default=None, help="with --regenerate: comma-separated result files (e.g. bench)")
    p.add_argument("--list", action="store_true", help="print the commands --regenerate runs and exit")
    args = p.parse_args(argv)
    jobs = list(JOBS)
    if args.only:
        wanted = [w.strip() for w in args.only.split(",") if w.strip()]
        unknown = sorted(set(wanted) - {j.name for j in JOBS})
        if unknown:
            p.error(f"--only: unknown result file(s) {', '.join(unknown)}; known: {', '.join(j.name for j in JOBS)}")
        jobs = [j for j in jobs if j.name in wanted]
    if args.quick:
        jobs = [j for j in jobs if not j.slow]
    if args.list:
        for j in jobs:
            print(f"planing-env {' '.join(j.full_argv())}")
        return 0
    if args.regenerate:
        regenerate(jobs)
    text = README.read_text()
    try:
        new = render(text, load_results())
    except (ValueError, KeyError) as exc:
        print(f"python -m tools.readme: error: {exc!r}", file=sys.stderr)
        return 2
    if args.check:
        if new != text:
            import difflib

            sys.stdout.writelines(difflib.unified_diff(text.splitlines(True), new.splitlines(True), "README.md",
                                                       "README.md (rendered from docs/results)"))
            print("README.md differs from what docs/results/ gives: run `python -m tools.readme`",
                  file=sys.stderr)
            return 1
        return 0
    if new != text:
        README.write_text(new)
        print("README.md: tables rendered from docs/results/")
    return 0


if __name__ == "__main__":  # pragma: no cover
    sys.exit(main())
