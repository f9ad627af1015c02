"""The evaluation protocol: a fixed, versioned grid of sea states × seeds × duration, the same for every
controller (a classical controller, an SB3 model, or any callable ``obs -> action``).

Evaluation seeds start at :data:`EVAL_SEED_BASE` (10 000); training and tuning use seeds below it.
Every run starts at 30 kn in calm-water equilibrium, in a JONSWAP sea of the condition's Hs and Tp
drawn from the seed, in the env id's model (:data:`BENCHMARK_ENV_ID`, the newest ``PlaningHull-vN`` by default;
``env_id="PlaningHull-v1"`` evaluates on an older model). Every report records the env id it ran on.

``planing-env evaluate --controller damping --grid smoke --json`` (or ``python -m planing_env.cli evaluate ...``;
the command line sits above the agents, which never import it).
"""

from __future__ import annotations

import csv
import json
import math
from dataclasses import dataclass, field, fields
from pathlib import Path

import numpy as np

from .. import LATEST_ENV_ID, UNRECORDED_ENV_ID
from ..controllers import CONTROLLERS, Policy, make_controller
from ..envs import KNOT, PlaningEnvConfig, PlaningHullEnv
from ..envs.config import config_for_id
from ..envs.observation import CONFIG_FIELDS
from .stats import interquartile_mean, paired_bootstrap, paired_runs

EVAL_SEED_BASE = 10_000
ROUGH_SEED_BASE = 3_000  # the rough selection grid's seeds (training side, apart from distil's and curve's)
BENCHMARK_ENV_ID = LATEST_ENV_ID
"""The env id (its model, reward and observation defaults) the benchmark runs on unless told otherwise."""
ORACLE_NAME = "mpc-oracle"  # the perfect-information reference (agents.oracle): plans on the env's own state


@dataclass(frozen=True)
class Grid:
    name: str
    version: int
    hs_m: tuple[float, ...]
    tp_s: tuple[float, ...]
    seeds: tuple[int, ...]
    duration_s: float
    initial_speed_mps: float = 30.0 * KNOT

    def conditions(self):
        return [(hs, tp) for hs in self.hs_m for tp in self.tp_s]

    def as_dict(self) -> dict:
        return {"name": self.name, "version": self.version, "hs_m": list(self.hs_m), "tp_s": list(self.tp_s),
                "seeds": list(self.seeds), "duration_s": self.duration_s,
                "initial_speed_mps": self.initial_speed_mps}


GRIDS = {
    "smoke": Grid("smoke", 1, (0.6,), (5.5,), (EVAL_SEED_BASE,), 30.0),
    # v2 (planing-env 0.2, the -v1 model): Hs 1.5 m added, which the v0 model could not survive.
    "standard": Grid("standard", 2, (0.4, 0.7, 1.0, 1.5), (5.0, 6.5), tuple(EVAL_SEED_BASE + i for i in range(3)),
                     120.0),
    # The selection grid for safety (training-side seeds: models may be chosen on it, the goal is not judged
    # on it). The standard grid's nose-dives on -v2 fell in Hs 1.5 m, nearly all in its steepest sea (Tp 5 s),
    # where the grid has 3 runs: 60 runs of that sea resolve a rate of ~10% to about ±8% (Wilson 95% interval).
    "rough": Grid("rough", 1, (1.5,), (5.0,), tuple(ROUGH_SEED_BASE + i for i in range(60)), 120.0),
}

METRICS = ("mean_speed_mps", "distance_m", "a1_10_cg_g", "a1_10_bow_g", "wk_rms_crew_m_s2", "vdv_crew_m_s175",
           "msdv_crew_m_s15", "slam_count_crew", "slam_count_bow", "p_max_kpa", "p_a1_10_kpa")
OVERALL_KEYS = {"mean_speed_mps": "mean_speed_mps", "a1_10_cg_g": "a1_10_cg_g", "a1_10_bow_g": "a1_10_bow_g",
                "vdv_crew": "vdv_crew_m_s175", "slam_count": "slam_count_crew"}


class CallablePolicy:
    """A plain ``obs -> action`` function as a :class:`~planing_env.controllers.Policy` (no episode state)."""

    def __init__(self, fn, name="callable"):
        self.fn = fn
        self.name = name

    def reset(self, obs) -> None:
        pass

    def __call__(self, obs) -> np.ndarray:
        return np.asarray(self.fn(obs), dtype=np.float32)


# What a trained policy may bring of its own training configuration to the protocol: how it observes.
# (the configuration fields of the observation table's channels: envs.observation.CONFIG_FIELDS)
OBSERVATION_FIELDS = CONFIG_FIELDS


class SB3Policy:
    """An SB3 model (PPO, SAC, TD3, TQC) with the ``VecNormalize`` statistics saved beside it, as a
    :class:`~planing_env.controllers.Policy`.

    If the model's training record (``<stem>_train_info.json``) lists observation options (a wave
    preview, sea-state descriptors, sensor noise), the protocol observes with them; the physics, the
    seas and the seeds stay the protocol's.
    """

    def __init__(self, path: str | Path, config: PlaningEnvConfig | None = None):
        path = Path(path)
        if not path.is_file():
            raise ValueError(f"model file {str(path)!r} does not exist")
        self.model = load_model(path)
        self.name = path.stem
        self.observation_changes = {}
        self.residual = None  # (base controller, scale) for a residual policy
        record = path.with_name(path.stem + "_train_info.json")
        if record.is_file():
            info = json.loads(record.read_text())
            changes = info.get("config_changes", {})
            self.observation_changes = {k: tuple(v) if isinstance(v, list) else v for k, v in changes.items()
                                        if k in OBSERVATION_FIELDS}
            if info.get("residual"):
                # The base controller with the gains it was trained on (recorded since 2026-12-17).
                gains = info.get("residual_gains") or {}
                self.residual = (make_controller(info["residual"], config or PlaningEnvConfig(), **gains),
                                 float(info["residual_scale"]))
        self.obs_rms = None
        stats = vecnormalize_path(path)
        if stats.is_file():
            import pickle

            with open(stats, "rb") as f:
                vn = pickle.load(f)
            self.obs_rms = vn.obs_rms
            self.clip_obs = vn.clip_obs
            self.epsilon = vn.epsilon
            self.norm_obs = vn.norm_obs

    def reset(self, obs) -> None:
        if self.residual is not None:
            self.residual[0].reset(obs)

    def __call__(self, obs) -> np.ndarray:
        x = np.asarray(obs, dtype=np.float64)
        if self.obs_rms is not None and self.norm_obs:
            x = np.clip((x - self.obs_rms.mean) / np.sqrt(self.obs_rms.var + self.epsilon), -self.clip_obs,
                        self.clip_obs)
        action, _ = self.model.predict(x.astype(np.float32), deterministic=True)
        if self.residual is not None:
            from .residual import residual_action

            base, scale = self.residual
            action = residual_action(base(obs), action, scale)
        return np.asarray(action, dtype=np.float32)


def vecnormalize_path(model_path: str | Path) -> Path:
    model_path = Path(model_path)
    return model_path.with_name(model_path.stem + "_vecnormalize.pkl")


def load_model(path: str | Path):
    """Load an SB3 model whichever algorithm saved it (its zip records the class)."""
    import zipfile

    from stable_baselines3 import PPO, SAC, TD3

    algos = {"PPO": PPO, "SAC": SAC, "TD3": TD3}
    try:
        from sb3_contrib import TQC

        algos["TQC"] = TQC
    except ImportError:  # pragma: no cover
        pass
    with zipfile.ZipFile(path) as z:
        data = z.read("data").decode()
    for name, cls in algos.items():
        if f"stable_baselines3.{name.lower()}" in data or f"sb3_contrib.{name.lower()}" in data:
            return cls.load(path, device="cpu")
    for cls in algos.values():  # fall back to trying each
        try:
            return cls.load(path, device="cpu")
        except Exception:
            continue
    raise ValueError(f"{str(path)!r} is not a model of {sorted(algos)}")


def controller_options(spec: str) -> tuple[str, dict]:
    """``"damping:k_pitch=0.5,tab_base_rad=0"`` → ``("damping", {"k_pitch": 0.5, "tab_base_rad": 0.0})``: a
    controller's (or the planner's) name with its options as finite numbers (integers where written so)."""
    name, sep, rest = spec.partition(":")
    if not sep:
        return spec, {}
    options = {}
    for item in rest.split(","):
        key, eq, value = (part.strip() for part in item.partition("="))
        if not eq or not key:
            raise ValueError(f"controller {spec!r}: give options as key=value pairs separated by commas "
                             "(e.g. damping:k_pitch=0.5 or mpc-oracle:horizon_s=4.5)")
        try:
            number = float(value)
        except ValueError:
            raise ValueError(f"controller {spec!r}: {key} = {value!r} is not a number") from None
        if not math.isfinite(number):
            raise ValueError(f"controller {spec!r}: {key} = {value!r} must be a finite number")
        options[key] = int(value) if value.lstrip("+-").isdigit() else number
    return name, options


def _is_controller(spec) -> bool:
    """A classical controller's or the planner's name, with or without options."""
    return isinstance(spec, (str, Path)) and str(spec).partition(":")[0] in (*CONTROLLERS, ORACLE_NAME)


def resolve_policy(spec, config: PlaningEnvConfig) -> Policy:
    """A policy from a controller name (with options: ``"damping:k_pitch=0"``, ``"mpc-oracle:horizon_s=4.5"``),
    a path to an SB3 ``.zip``, a Policy (e.g. a controller), an object with an SB3-style ``predict`` or a
    callable ``obs -> action``."""
    if isinstance(spec, Policy):
        return spec
    if isinstance(spec, (str, Path)):
        if _is_controller(spec):
            name, options = controller_options(str(spec))
            from .oracle import OracleController

            cls = OracleController if name == ORACLE_NAME else CONTROLLERS[name]
            valid = sorted(f.name for f in fields(cls) if not f.name.startswith("_") and f.name not in
                           ("config", "name", "track", "damping_gains"))
            unknown = sorted(set(options) - set(valid))
            if unknown:
                raise ValueError(f"controller {str(spec)!r}: {name} has no option {', '.join(unknown)}; "
                                 f"its options: {', '.join(valid)}")
            if name == ORACLE_NAME:
                return OracleController(config, **options)
            return make_controller(name, config, **options)
        if str(spec).endswith(".zip"):
            from .shield import shielded  # a model with a nose-dive shield in its record runs behind it

            return shielded(SB3Policy(spec, config), spec)
        raise ValueError(f"controller {str(spec)!r} is not one of {sorted(CONTROLLERS) + [ORACLE_NAME]} nor a path "
                         "to an SB3 .zip")
    if hasattr(spec, "predict"):
        return CallablePolicy(lambda o: spec.predict(o, deterministic=True)[0], getattr(spec, "name", "model"))
    if callable(spec):
        return CallablePolicy(spec)
    raise ValueError(f"cannot evaluate {spec!r}: give a controller name, a .zip model or a callable obs -> action")


TRACKS = {
    "standard": "the boat's own sensors (the default observation, with an optional history)",
    "instrumented": "the boat's sensors plus a wave radar: the wave elevation ahead of the stem (wave_preview_m)",
    "privileged": "the boat's sensors and history plus the sea along its path over the planner's horizon, read "
                  "from the simulator (privileged_lookahead_s): the check that distillation works, never compared "
                  "with the other tracks",
    "perfect information": "the simulator's exact state and future sea (mpc-oracle): the ceiling, not a controller",
}
"""What a controller may observe; results are compared within a track (the results table names it)."""


def track_of(policy, config: PlaningEnvConfig) -> str:
    """The track a policy runs in: its own ``track`` attribute, else by what its observation holds."""
    own = getattr(policy, "track", None)
    if own is not None:
        return own
    if config.privileged_lookahead_s:
        return "privileged"
    return "instrumented" if config.wave_preview_m else "standard"


# What the report keeps of every run (the per-run figures the paired statistics need).
RUN_FIELDS = ("hs_m", "tp_s", "seed", "return", "mean_speed_mps", "distance_m", "a1_10_cg_g", "a1_10_bow_g",
              "vdv_crew_m_s175", "wk_rms_crew_m_s2", "terminated", "termination_reason", "duration_s")
TERMINATION_CAUSES = {"nose_dive": "nose-dive", "blow_over": "blow-over", "stopped": "off the plane",
                      "numerical_failure": "numerical"}
"""The env's termination reasons (``info["termination_reason"]``, ``END_*`` in envs.core) as reports name them."""


def termination_text(run: dict) -> str:
    """'nose-dive at 119.45 s (Hs 1.5 m, Tp 5 s, seed 10002)' for a terminated run."""
    cause = TERMINATION_CAUSES.get(run["termination_reason"], run["termination_reason"])
    return (f"{cause} at {run['duration_s']:.2f} s (Hs {run['hs_m']:g} m, Tp {run['tp_s']:g} s, "
            f"seed {run['seed']})")


@dataclass
class EvaluationReport:
    controller: str
    grid: dict
    seed_offset: int
    conditions: list = field(default_factory=list)
    overall: dict = field(default_factory=dict)
    track: str = "standard"
    runs: list = field(default_factory=list)  # one dict of RUN_FIELDS per run (absent from older result files)
    env_id: str = UNRECORDED_ENV_ID  # the model the grid ran on (absent from result files made before -v2)

    def as_dict(self) -> dict:
        return {"controller": self.controller, "grid": self.grid, "env_id": self.env_id,
                "seed_offset": self.seed_offset, "track": self.track, "overall": self.overall,
                "conditions": self.conditions, "runs": self.runs}

    def terminated_runs(self) -> list[dict]:
        return [r for r in self.runs if r["terminated"]]

    def markdown(self) -> str:
        head = ("| Hs (m) | Tp (s) | speed (kn) | A1/10 CG (g) | A1/10 bow (g) | Wk rms crew (m/s²) | VDV crew | "
                "slams crew | p A1/10 (kPa) | p max (kPa) | terminations |")
        lines = [f"{self.controller} on grid {self.grid['name']} v{self.grid['version']} ({self.env_id})", "", head,
                 "|---|---|---|---|---|---|---|---|---|---|---|"]
        for c in self.conditions:
            lines.append(
                f"| {c['hs_m']:g} | {c['tp_s']:g} | {c['mean_speed_mps'] / KNOT:.1f} | {c['a1_10_cg_g']:.2f} | "
                f"{c['a1_10_bow_g']:.2f} | {c['wk_rms_crew_m_s2']:.2f} | {c['vdv_crew_m_s175']:.1f} | "
                f"{c['slam_count_crew']:.1f} | {c['p_a1_10_kpa']:.0f} | {c['p_max_kpa']:.0f} | {c['terminations']} |"
            )
        o = self.overall
        lines.append(
            f"| all | | {o['mean_speed_mps'] / KNOT:.1f} | {o['a1_10_cg_g']:.2f} | {o['a1_10_bow_g']:.2f} | "
            f"{o['wk_rms_crew_m_s2']:.2f} | {o['vdv_crew']:.1f} | {o['slam_count']:.1f} | {o['p_a1_10_kpa']:.0f} | "
            f"{o['p_max_kpa']:.0f} | {o['terminations']} |"
        )
        if "return_iqm" in o:
            lines += ["", f"Return: mean {o['mean_return']:.0f}, interquartile mean {o['return_iqm']:.0f} over "
                          f"{len(self.runs)} runs."]
        ended = self.terminated_runs()
        if ended:
            lines += ["", "Terminated runs:", *(f"- {termination_text(r)}" for r in ended)]
        return "\n".join(lines)

    def write(self, out_dir: str | Path) -> list[str]:
        out = Path(out_dir)
        out.mkdir(parents=True, exist_ok=True)
        stem = f"{self.controller}_{self.grid['name']}"
        (out / f"{stem}.json").write_text(json.dumps(self.as_dict(), indent=2))
        (out / f"{stem}.md").write_text(self.markdown() + "\n")
        with open(out / f"{stem}.csv", "w", newline="") as f:
            w = csv.DictWriter(f, fieldnames=list(self.conditions[0]))
            w.writeheader()
            w.writerows(self.conditions)
        written = [f"{stem}.json", f"{stem}.md", f"{stem}.csv"]
        if self.runs:
            with open(out / f"{stem}_runs.csv", "w", newline="") as f:
                w = csv.DictWriter(f, fieldnames=list(self.runs[0]))
                w.writeheader()
                w.writerows(self.runs)
            written.append(f"{stem}_runs.csv")
        return written


def evaluate(policy, grid: str | Grid = "smoke", *, seed_offset: int = 0, config: PlaningEnvConfig | None = None,
             name: str | None = None, env_id: str | None = None) -> EvaluationReport:
    """Run a policy over every condition and seed of a grid and report per condition and overall.

    The model is ``env_id``'s (default :data:`BENCHMARK_ENV_ID`); ``config`` replaces the id's configuration
    (tuning and tests), and the report then records ``env_id`` or ``"custom"``.
    """
    if isinstance(grid, str):
        if grid not in GRIDS:
            raise ValueError(f"grid {grid!r} is not one of {sorted(GRIDS)}")
        grid = GRIDS[grid]
    if not isinstance(seed_offset, (int, np.integer)) or seed_offset < 0:
        raise ValueError(f"seed_offset = {seed_offset!r} must be a non-negative integer")
    if max(grid.seeds) < EVAL_SEED_BASE <= max(grid.seeds) + seed_offset:
        # A training-side grid (models are chosen on it) must not be moved onto the evaluation seeds.
        raise ValueError(f"seed_offset = {seed_offset} moves grid {grid.name!r} (training-side seeds "
                         f"{min(grid.seeds)}–{max(grid.seeds)}) onto the evaluation seeds (≥ {EVAL_SEED_BASE}); "
                         f"valid range [0, {EVAL_SEED_BASE - 1 - max(grid.seeds)}]")
    if config is None:
        env_id = env_id or BENCHMARK_ENV_ID
        config = config_for_id(env_id)
    else:
        env_id = env_id or "custom"
    config = config.with_changes(episode_s=grid.duration_s, sea="irregular", spectrum="jonswap")
    pol = resolve_policy(policy, config)
    if getattr(pol, "observation_changes", None):
        config = config.with_changes(**pol.observation_changes)
    env = PlaningHullEnv(config=config)
    if hasattr(pol, "attach"):  # a planner on the simulator's state (mpc-oracle)
        pol.attach(env)
    if name is None and _is_controller(policy) and ":" in str(policy):
        name = policy  # a controller with options is reported as given ("damping:k_pitch=0")
    report = EvaluationReport(name or pol.name, grid.as_dict(), int(seed_offset), track=track_of(pol, config),
                              env_id=env_id)
    for hs, tp in grid.conditions():
        runs = []
        for seed in grid.seeds:
            obs, _ = env.reset(seed=int(seed + seed_offset),
                               options={"hs_m": hs, "tp_s": tp, "initial_speed_mps": grid.initial_speed_mps})
            pol.reset(obs)
            total = 0.0
            while True:
                obs, r, te, tr, info = env.step(np.asarray(pol(obs), dtype=np.float32))
                total += r
                if te or tr:
                    break
            m = dict(info["episode_metrics"])
            m.update(hs_m=hs, tp_s=tp, seed=int(seed + seed_offset), terminated=bool(m["terminated"]))
            m["return"] = total
            m["termination_reason"] = m["termination_reason"] if m["terminated"] else None
            runs.append(m)
            report.runs.append({k: m[k] for k in RUN_FIELDS})
        cond = {"hs_m": hs, "tp_s": tp, "n_runs": len(runs)}
        for key in METRICS:
            cond[key] = float(np.mean([r[key] for r in runs]))
        cond["mean_return"] = float(np.mean([r["return"] for r in runs]))
        cond["terminations"] = int(sum(r["terminated"] for r in runs))
        # A flat text (the CSV's cell): each terminated run's cause and time.
        cond["termination_causes"] = "; ".join(termination_text(r) for r in runs if r["terminated"])
        report.conditions.append(cond)
    conds = report.conditions
    overall = {k: float(np.mean([c[v] for c in conds])) for k, v in OVERALL_KEYS.items()}
    overall["terminations"] = int(sum(c["terminations"] for c in conds))
    overall["distance_m"] = float(np.mean([c["distance_m"] for c in conds]))
    overall["wk_rms_crew_m_s2"] = float(np.mean([c["wk_rms_crew_m_s2"] for c in conds]))
    overall["msdv_crew_m_s15"] = float(np.mean([c["msdv_crew_m_s15"] for c in conds]))
    overall["mean_return"] = float(np.mean([c["mean_return"] for c in conds]))
    # Bottom slamming pressure: the worst of the grid, and the mean of the conditions' A1/10.
    overall["p_max_kpa"] = float(max(c["p_max_kpa"] for c in conds))
    overall["p_a1_10_kpa"] = float(np.mean([c["p_a1_10_kpa"] for c in conds]))
    # The interquartile mean of the runs' returns (robust to a single run's termination penalty) and the
    # count of each termination cause.
    overall["return_iqm"] = interquartile_mean([r["return"] for r in report.runs])
    causes = [TERMINATION_CAUSES.get(r["termination_reason"], r["termination_reason"])
              for r in report.terminated_runs()]
    overall["termination_causes"] = {c: causes.count(c) for c in sorted(set(causes))}
    report.overall = overall
    return report


def speed_matched_baselines(report: EvaluationReport, grid: str | Grid = "standard",
                            names=("pi", "damping"), *, seed_offset: int = 0) -> list[EvaluationReport]:
    """The classical controllers holding the evaluated agent's overall mean speed instead of 30 kn.

    Speed and comfort trade against each other; an agent that slows down should be compared with a
    classical controller at the same speed, too, not only with ones that hold 30 kn.
    """
    speed = report.overall["mean_speed_mps"]
    env_id = report.env_id if report.env_id != "custom" else None
    config = config_for_id(env_id or BENCHMARK_ENV_ID)
    out = []
    for name in names:
        controller = make_controller(name, config, target_speed_mps=speed)
        out.append(evaluate(controller, grid, name=f"{name}@{speed / KNOT:.1f}kn", seed_offset=seed_offset,
                            env_id=env_id))
    return out


PAIRED_STATISTICS = (("return", "return", "ratio"), ("bow", "a1_10_bow_g", "relative"),
                     ("vdv", "vdv_crew_m_s175", "relative"))
"""(name, run field, statistic) of the paired comparisons: the return ratio, bow A1/10 and crew VDV relative
differences (mean over the runs, as the overall figures)."""


def paired_comparison(report, reference, **bootstrap) -> dict | None:
    """``report`` against ``reference`` run by run on the seas both met (the same Hs, Tp, seed): each of
    :data:`PAIRED_STATISTICS` with its percentile bootstrap 95% interval over the runs
    (:func:`~planing_env.agents.stats.paired_bootstrap`). Reports or their dicts; None when either
    predates per-run records or they share fewer than two seas."""
    runs_a = report.runs if isinstance(report, EvaluationReport) else report.get("runs", [])
    runs_b = reference.runs if isinstance(reference, EvaluationReport) else reference.get("runs", [])
    pairs = paired_runs(runs_a, runs_b)
    if len(pairs) < 2:
        return None
    out = {"n_pairs": len(pairs)}
    for name, key, kind in PAIRED_STATISTICS:
        out[name] = paired_bootstrap([a[key] for a, _ in pairs], [b[key] for _, b in pairs], kind, **bootstrap)
    return out


def _iqm_cell(o: dict) -> str:
    return f"{o['return_iqm']:.0f}" if "return_iqm" in o else "—"


def comparison_table(reports: list[EvaluationReport]) -> str:
    """One Markdown row per controller: the overall figures side by side (the return's interquartile mean
    over the runs beside its mean; "—" for reports written before it was recorded)."""
    lines = ["| controller | track | speed (kn) | A1/10 CG (g) | A1/10 bow (g) | Wk rms crew (m/s²) | "
             "VDV crew (m/s^1.75) | slams crew | terminations | return (mean) | return (IQM) |",
             "|---|---|---|---|---|---|---|---|---|---|---|"]
    for r in reports:
        o = r.overall
        lines.append(f"| {r.controller} | {r.track} | {o['mean_speed_mps'] / KNOT:.1f} | {o['a1_10_cg_g']:.2f} | "
                     f"{o['a1_10_bow_g']:.2f} | {o['wk_rms_crew_m_s2']:.2f} | {o['vdv_crew']:.1f} | "
                     f"{o['slam_count']:.1f} | {o['terminations']} | {o['mean_return']:.0f} | {_iqm_cell(o)} |")
    return "\n".join(lines)


def plot_comfort_against_speed(reports: list[EvaluationReport], path: str | Path) -> str:
    """Comfort (bow A1/10 and crew VDV) against mean speed: one point per controller and sea state."""
    import matplotlib

    matplotlib.use("Agg")
    import matplotlib.pyplot as plt

    fig, axes = plt.subplots(1, 2, figsize=(10, 4))
    for r in reports:
        speeds = [c["mean_speed_mps"] / KNOT for c in r.conditions]
        axes[0].plot(speeds, [c["a1_10_bow_g"] for c in r.conditions], "o", label=r.controller)
        axes[1].plot(speeds, [c["vdv_crew_m_s175"] for c in r.conditions], "o", label=r.controller)
    axes[0].set_ylabel("A1/10 at the bow (g)")
    axes[1].set_ylabel("VDV at the crew station (m/s^1.75)")
    for ax in axes:
        ax.set_xlabel("mean speed (kn)")
        ax.grid(alpha=0.3)
    axes[1].legend(fontsize=8)
    fig.suptitle("Comfort against speed: one point per controller and sea state")
    fig.tight_layout()
    fig.savefig(path, dpi=110)
    plt.close(fig)
    return str(path)


def plot_learning_curves(run_dirs: list[str | Path], path: str | Path) -> str | None:
    """Mean evaluation return against timesteps from EvalCallback's ``evaluations.npz`` of each run."""
    import matplotlib

    matplotlib.use("Agg")
    import matplotlib.pyplot as plt

    fig, ax = plt.subplots(figsize=(6, 4))
    found = False
    for d in run_dirs:
        f = Path(d) / "eval" / "evaluations.npz"
        if not f.is_file():
            continue
        data = np.load(f)
        ax.plot(data["timesteps"], data["results"].mean(axis=1), label=Path(d).name)
        found = True
    if not found:
        plt.close(fig)
        return None
    return _save_return_plot(fig, ax, "mean evaluation return", path)






# A fixed set of seas for learning curves: training-side seeds (below EVAL_SEED_BASE) that neither the
# training envs (seed·1000 + k) nor the training callback's evaluation env (5000 + seed) start from.
CURVE_GRID = Grid("curve", 1, (0.7, 1.0, 1.5), (5.0, 6.5), (7_000,), 120.0)


def run_checkpoints(run_dir: str | Path) -> list[tuple[int, Path]]:
    """(timesteps, model path) of every checkpoint of a training run and of its final model, each staged
    under ``<run>/curve/`` with its VecNormalize statistics and training record beside it (the layout
    :class:`SB3Policy` reads)."""
    import shutil

    run = Path(run_dir)
    record = run / "train_info.json"
    if not record.is_file():
        raise ValueError(f"{str(run)!r} is not a finished training run (no train_info.json)")
    info = json.loads(record.read_text())
    algo = info["algo"]
    staged_dir = run / "curve"
    staged_dir.mkdir(exist_ok=True)
    out = []
    for model in (run / "checkpoints").glob(f"{algo}_*_steps.zip"):
        steps = int(model.stem.split("_")[-2])
        staged = staged_dir / f"{algo}_{steps}.zip"
        shutil.copy(model, staged)
        stats = run / "checkpoints" / f"{algo}_vecnormalize_{steps}_steps.pkl"
        if stats.is_file():
            shutil.copy(stats, vecnormalize_path(staged))
        shutil.copy(record, staged.with_name(staged.stem + "_train_info.json"))
        out.append((steps, staged))
    final = run / f"{algo}.zip"
    if final.is_file():
        done = int(info["timesteps_done"])
        out = [(steps, path) for steps, path in out if steps != done]  # the final model, not its twin checkpoint
        out.append((done, final))
    return sorted(out, key=lambda x: x[0])


def learning_curve(run_dir: str | Path, grid: Grid = CURVE_GRID, env_id: str | None = None) -> list[dict]:
    """The overall evaluation of every checkpoint of a run on one fixed grid: return against timesteps."""
    rows = []
    for steps, model in run_checkpoints(run_dir):
        report = evaluate(str(model), grid, name=f"{Path(run_dir).name}@{steps}", env_id=env_id)
        rows.append({"timesteps": steps, **report.overall})
    return rows


def plot_curves(curves: dict, baselines: dict, path: str | Path, grid: Grid = CURVE_GRID) -> str:
    """Return against timesteps, one line per run, with the baselines' returns on the same grid as
    horizontal lines."""
    import matplotlib

    matplotlib.use("Agg")
    import matplotlib.pyplot as plt

    fig, ax = plt.subplots(figsize=(7, 4))
    for name, rows in curves.items():
        ax.plot([r["timesteps"] for r in rows], [r["mean_return"] for r in rows], "o-", label=name)
    styles = iter(("--", ":", "-."))
    for name, overall in baselines.items():
        ax.axhline(overall["mean_return"], ls=next(styles, "--"), color="k", lw=1, label=name)
    runs = len(grid.conditions()) * len(grid.seeds)
    return _save_return_plot(fig, ax, f"mean return, grid {grid.name} ({runs} runs)", path)


def _save_return_plot(fig, ax, ylabel: str, path) -> str:
    import matplotlib.pyplot as plt

    ax.set_xlabel("timesteps")
    ax.set_ylabel(ylabel)
    ax.grid(alpha=0.3)
    ax.legend(fontsize=8)
    fig.tight_layout()
    fig.savefig(path, dpi=110)
    plt.close(fig)
    return str(path)


def learning_curves(run_dirs, baselines=("damping", ORACLE_NAME), grid: Grid = CURVE_GRID, plot: str | None = None,
                    env_id: str | None = None) -> dict:
    """Learning curves of several runs and the baselines' lines, all on ``grid`` in ``env_id``'s model
    (default :data:`BENCHMARK_ENV_ID`, whatever the runs were trained on)."""
    env_id = env_id or BENCHMARK_ENV_ID
    curves = {Path(d).name: learning_curve(d, grid, env_id) for d in run_dirs}
    lines = {name: evaluate(name, grid, env_id=env_id).overall for name in baselines}
    result = {"grid": grid.as_dict(), "env_id": env_id, "curves": curves, "baselines": lines}
    if plot:
        result["plot"] = plot_curves(curves, lines, plot, grid)
    return result


def learning_curves_text(result: dict) -> str:
    g = result["grid"]
    runs = len(g["hs_m"]) * len(g["tp_s"]) * len(g["seeds"])
    model = result.get("env_id", UNRECORDED_ENV_ID)
    lines = [f"Learning curves on grid `{g['name']}`, model `{model}` ({runs} runs of {g['duration_s']:g} s: Hs "
             + ", ".join(f"{h:g}" for h in g["hs_m"]) + " m × Tp " + ", ".join(f"{t:g}" for t in g["tp_s"])
             + f" s, seed {', '.join(str(s) for s in g['seeds'])}: training-side seeds no run trained on).", "",
             "| run or baseline | timesteps | return | speed (kn) | A1/10 bow (g) | VDV crew | terminations |",
             "|---|---|---|---|---|---|---|"]
    for name, rows in result["curves"].items():
        for r in rows:
            lines.append(f"| {name} | {r['timesteps']:,} | {r['mean_return']:.0f} | {r['mean_speed_mps'] / KNOT:.1f} | "
                         f"{r['a1_10_bow_g']:.2f} | {r['vdv_crew']:.1f} | {r['terminations']} |")
    for name, o in result["baselines"].items():
        lines.append(f"| {name} | | {o['mean_return']:.0f} | {o['mean_speed_mps'] / KNOT:.1f} | "
                     f"{o['a1_10_bow_g']:.2f} | {o['vdv_crew']:.1f} | {o['terminations']} |")
    return "\n".join(lines)
