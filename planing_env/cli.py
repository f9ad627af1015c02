"""The ``planing-env`` command line: equilibrium, responses, irregular seas, validation, benchmark.

Every subcommand prints a human-readable table, or with ``--json`` one JSON object (scripts and checks
read its keys). A bad argument prints one line to stderr and exits with status 2, never a traceback: every
numeric option is checked against the model's valid ranges (:mod:`planing_env.validity`) before any work.
"""

from __future__ import annotations

import argparse
import json
import math
import sys
import time

from . import ENV_IDS, LATEST_ENV_ID, speed_loss, validation, validity
from ._version import __version__
from .added_resistance import MODELS
from .models import add_model_argument, model_version
from .spectra import SPECTRUM_NAMES
from .units import HOUR_S, NAUTICAL_MILE_M

IRREGULAR_ENV_IDS = tuple(e for e in ENV_IDS if e.startswith("PlaningHull-"))
BENCHMARK_ENV_ID = LATEST_ENV_ID  # the same as agents.evaluate.BENCHMARK_ENV_ID, without importing the agents


class CliError(Exception):
    """A user error: reported in one line, exit status 2."""


def _preset_options():
    """Every option some preset takes, with the presets that take it (in registry order)."""
    from .presets import PRESETS

    options = {}
    for name, preset in PRESETS.items():
        for option in preset.options:
            options.setdefault(option.name, (option, []))[1].append(name)
    return options


def _add_hull_arguments(p: argparse.ArgumentParser, default_hull: str = "fridsma-20"):
    from .presets import PRESETS

    listing = "; ".join(f"{name}: {preset.description}" for name, preset in PRESETS.items())
    g = p.add_argument_group("hull", description=f"presets (planing_env.presets.PRESETS) — {listing}")
    g.add_argument("--hull", default=None, metavar="PRESET",
                   help=f"preset: {'|'.join(PRESETS)} (default {default_hull})")
    g.add_argument("--hull-file", default=None, help="a TOML or JSON file describing your own hull")
    for option, names in _preset_options().values():
        g.add_argument(f"--{option.name}", type=option.type, choices=option.choices, default=None,
                       help=f"{option.help} (presets {', '.join(names)})")
    p.set_defaults(_default_hull=default_hull)


def _add_speed_arguments(p: argparse.ArgumentParser):
    g = p.add_mutually_exclusive_group(required=True)
    g.add_argument("--speed-length-ratio", type=float, help="V/√L in knots/√ft, as Fridsma reports it")
    g.add_argument("--speed", type=float, help="speed in m/s")


def _hull(args):
    """The hull of --hull (a preset, with its options) or --hull-file; remembers the preset for its hardware."""
    from .hull import Hull
    from .presets import PRESETS

    options = {name: getattr(args, name) for name in _preset_options()}
    given = [f"--{name}" for name, value in options.items() if value is not None]
    if args.hull_file and args.hull:
        raise CliError("give either --hull or --hull-file, not both")
    if args.hull_file:
        if given:
            raise CliError(f"{' and '.join(given)} apply to presets; put them in the hull file instead")
        args._preset = None
        return Hull.from_file(args.hull_file)
    name = args.hull or args._default_hull
    if name not in PRESETS:
        raise CliError(f"unknown hull {name!r}; valid hulls: {sorted(PRESETS)}")
    args._preset = PRESETS[name]
    return args._preset.build(name, **options)


def _speed(args, hull) -> float:
    """The speed of --speed or --speed-length-ratio (both range-checked by validity.check_cli_options)."""
    if args.speed is not None:
        return validity.check_speed(hull, args.speed, "--speed")
    return validity.check_speed(hull, hull.speed_from_speed_length_ratio(args.speed_length_ratio),
                                "--speed-length-ratio", as_speed_length_ratio=True)


def _emit(args, payload: dict, table: str, results_table: str | None = None):
    if results_table and getattr(args, "results", None):
        from .results import write_results

        write_results(args.results, results_table, payload, args._argv, time.perf_counter() - args._start)
    if args.json:
        print(json.dumps(payload, indent=2, sort_keys=False, default=float))
    else:
        print(table)


def _coefficients(args):
    from .hydrodynamics import Coefficients

    kwargs = {}
    if getattr(args, "pile_up", None):
        kwargs["pile_up"] = args.pile_up
    return Coefficients(**kwargs)


# --------------------------------------------------------------------------------------------------
def _equilibrium_row(hull, eq) -> dict:
    d = eq.as_dict()
    d["hull"] = hull.name
    d["speed_kn"] = eq.speed_mps * HOUR_S / NAUTICAL_MILE_M
    d["speed_length_ratio"] = hull.speed_length_ratio(eq.speed_mps)
    d["beam_froude_number"] = hull.beam_froude_number(eq.speed_mps)
    d["cg_rise_over_beam"] = eq.cg_rise_m / hull.beam_m
    d["resistance_over_weight"] = eq.resistance_N / hull.displacement_N
    return d


def cmd_equilibrium(args):
    from .actuators import NO_ACTUATORS
    from .equilibrium import calm_water_equilibrium, free_running_equilibrium

    hull = _hull(args)
    throttles = args.throttle
    tabs = args.tab_deg
    free = throttles is not None
    actuators = _actuators(args, hull) if (free or any(tabs)) else NO_ACTUATORS
    if free:
        rows = []
        for tab in tabs:
            for throttle in throttles:
                eq = free_running_equilibrium(hull, actuators, throttle=throttle, tab_rad=math.radians(tab),
                                              coefficients=_coefficients(args), n_strips=args.strips)
                rows.append(_equilibrium_row(hull, eq))
    else:
        if args.speed is None and args.speed_length_ratio is None:
            raise CliError("give --speed or --speed-length-ratio (towed), or --throttle (free running)")
        if len(tabs) != 1:
            raise CliError("a towed equilibrium takes one --tab-deg")
        speed = _speed(args, hull)
        eq = calm_water_equilibrium(hull, speed, _coefficients(args), actuators, n_strips=args.strips,
                                    tab_rad=math.radians(tabs[0]))
        rows = [_equilibrium_row(hull, eq)]
    if len(rows) == 1:
        if args.results:
            raise CliError("--results writes a speed-against-throttle table: give several --throttle values")
        d = rows[0]
        lines = [f"{k:28s} {v:.6g}" if isinstance(v, float) else f"{k:28s} {v}" for k, v in d.items()]
        _emit(args, d, "calm-water equilibrium\n" + "\n".join(lines))
        return
    lines = [f"{'throttle':>8} {'tab °':>6} {'speed kn':>9} {'trim °':>7} {'R (N)':>9} {'CG rise m':>10}"]
    for r in rows:
        lines.append(f"{r['throttle']:8.2f} {r['tab_deg']:6.1f} {r['speed_kn']:9.2f} {r['trim_deg']:7.2f} "
                     f"{r['resistance_N']:9.0f} {r['cg_rise_m']:10.3f}")
    title = f"{hull.name}: calm-water speed against throttle\n"
    _emit(args, {"hull": hull.name, "table": rows}, title + "\n".join(lines), "speed_table")


def _actuators(args, hull):
    """The preset's own hardware; for a hull file, the 10 m boat's Froude-scaled to it."""
    from .presets import geosim_actuators

    preset = getattr(args, "_preset", None)
    return preset.actuators(hull) if preset is not None else geosim_actuators(hull)


def cmd_rao(args):
    from .simulation import regular_wave_response

    hull = _hull(args)
    speed = _speed(args, hull)
    validity.preflight(args, hull, speed)
    points = regular_wave_response(hull, speed, args.wave_height_over_beam * hull.beam_m,
                                   args.wavelength_over_length, coefficients=_coefficients(args),
                                   n_strips=args.strips, model=args.model)
    payload = {
        "hull": hull.name, "model": args.model,
        "speed_mps": speed,
        "speed_length_ratio": hull.speed_length_ratio(speed),
        "wave_height_m": args.wave_height_over_beam * hull.beam_m,
        "points": [
            {k: p.as_dict()[k] for k in ("wavelength_over_length", "heave_ratio", "pitch_ratio", "cg_acc_g",
                                         "bow_acc_g", "mean_trim_deg", "encounter_period_s")}
            for p in points
        ],
    }
    lines = [f"{'λ/L':>6} {'heave':>7} {'pitch':>7} {'CG g':>7} {'bow g':>7} {'trim°':>7}"]
    for p in points:
        lines.append(f"{p.wavelength_over_length:6.2f} {p.heave_ratio:7.3f} {p.pitch_ratio:7.3f} "
                     f"{p.cg_acc_g:7.3f} {p.bow_acc_g:7.3f} {p.mean_trim_deg:7.2f}")
    _emit(args, payload, f"{hull.name} at {speed:.3f} m/s, regular head waves\n" + "\n".join(lines))


def _model_arguments(args) -> dict:  # --model and --added-resistance ('none': the model without it)
    return {"added_resistance": args.added_resistance, "model": args.model}


def cmd_irregular(args):
    from . import gauge, peaks
    from .seaway import IrregularSea
    from .simulation import irregular_sea_statistics

    hull = _hull(args)
    speed = _speed(args, hull)
    if args.hs is not None and args.hs_over_beam is not None:
        raise CliError("give either --hs or --hs-over-beam")
    hs = args.hs if args.hs is not None else (args.hs_over_beam or 0.444) * hull.beam_m
    panel_width_m = gauge.panel_width_argument_m(args.panel_width_mm)
    peak_options = peaks.check_arguments(args)  # peak_definition (and peak_rejection_g), checked before the run
    sea = IrregularSea(args.spectrum, hs, args.tp, gamma=args.gamma, n_components=args.components)
    validity.preflight(args, hull, speed, sea)
    stats = irregular_sea_statistics(hull, speed, sea, duration_s=args.duration, seed=args.seed,
                                     n_strips=args.strips, coefficients=_coefficients(args),
                                     panel_width_m=panel_width_m, peak_definition=args.peak_definition,
                                     rejection_g=peak_options.get("peak_rejection_g"), **_model_arguments(args))
    keys = ("mean_peak_cg_g", "mean_peak_bow_g", "a1_10_cg_g", "a1_10_bow_g", "max_cg_g", "max_bow_g",
            "rms_cg_g", "rms_bow_g", "significant_heave_m", "significant_pitch_deg", "mean_trim_deg", "n_impacts",
            "airborne_share", "p_max_kpa", "p_a1_10_kpa", "p_max_station_m")
    payload = {k: stats[k] for k in keys}
    payload.update({k: v for k, v in stats.items() if k not in payload})
    payload["hull"] = hull.name
    payload["spectrum"] = args.spectrum
    payload["seed"], payload["model"] = args.seed, args.model
    if stats.get("added_resistance_N") is not None and args.added_resistance != "none":
        payload["added_resistance"] = args.added_resistance or model_version(args.model).added_resistance
    payload.update(peak_options)
    rows = [f"{k:24s} {v:.5g}" if isinstance(v, float) else f"{k:24s} {v}" for k, v in payload.items()]
    _emit(args, payload, "irregular head sea\n" + "\n".join(rows))


def cmd_speed_loss(args):  # its options and work: planing_env.speed_loss
    speed_loss.run(args, _emit)


def cmd_validate(args):
    from .benchmark import model_convergence  # the env discretisation's 1% criterion with the model's integrator
    from .validation import run_validation

    report = run_validation(args.out, plots=not args.no_plots, quick=args.quick, model=args.model,
                            convergence=None if args.quick else model_convergence(args.model))
    text = report.text()
    payload = report.as_dict()
    if args.seaway:
        from pathlib import Path

        from .validation_seas import seaway_comparison, seaway_comparison_text

        rows = seaway_comparison(duration_s=args.seaway_duration, model=args.model)
        table = seaway_comparison_text(rows)
        Path(args.out, "seaway_comparison.md").write_text(table + "\n")
        payload["seaway_comparison"] = rows
        text += "\n\nIrregular head seas against Savitsky & Brown (1976), through openplaning:\n\n" + table
        from .validation_seas import severe_seas, severe_seas_text

        severe = severe_seas(duration_s=args.severe_duration, model=args.model)
        severe_table = severe_seas_text(severe)
        Path(args.out, "severe_seas.md").write_text(severe_table + "\n")
        payload["severe_seas"] = severe
        text += "\n\n" + severe_table
    if args.buoyancy:
        from pathlib import Path

        from .validation_buoyancy import buoyancy_direction_comparison, buoyancy_direction_text

        study = buoyancy_direction_comparison(model=args.model)
        table = buoyancy_direction_text(study)
        Path(args.out, "buoyancy_direction.md").write_text(table + "\n")
        payload["buoyancy_direction"] = study
        text += "\n\n" + table
    from .agents.reward_audit import reward_audit, reward_audit_text

    audit = reward_audit(episode_s=30.0 if args.quick else 120.0)
    payload["reward_audit"] = audit
    text += "\n\n" + reward_audit_text(audit)
    # Wedge drop tests: planing_env.drop_test, kept apart from the hull report.
    from .drop_test import drop_test_comparison, drop_test_comparison_text, plot_drop_test_comparison

    drops = drop_test_comparison()
    payload["drop_test_comparison"] = drops
    text += "\n\nWedge drop tests, maximum pressure (planing_env.slamming):\n\n" + drop_test_comparison_text(drops)
    if not args.no_plots:
        plot_drop_test_comparison(drops, f"{args.out}/drop_test_pressure.png")
    _emit(args, payload, text, "validation")


def cmd_drop(args):
    from .drop_test import drop_gauge_sweep, drop_gauge_text, gauge_reading
    from .hydrodynamics import Coefficients
    from .slamming import DEFAULT_MASS_KG_PER_M, DEFAULT_WIDTH_M, drop, plot_drop

    mass = DEFAULT_MASS_KG_PER_M if args.mass_kg_per_m is None else args.mass_kg_per_m
    width = DEFAULT_WIDTH_M if args.width_m is None else args.width_m
    if args.gauge_sweep:
        sweep = drop_gauge_sweep(args.deadrise_deg, args.height_m, width, 1e-3 * args.gauge_diameter_mm)
        return _emit(args, sweep, drop_gauge_text(sweep), "drop_gauge")
    result = drop(args.deadrise_deg, args.height_m, mass, width,
                  coefficients=Coefficients(pile_up=args.pile_up or "wagner"), crossflow=args.crossflow,
                  buoyancy_factor=args.buoyancy)
    payload = result.summary()
    payload.update(gauge_reading(result, args.gauge_diameter_mm, args.gauge_position_mm))
    files = plot_drop(result, args.plot) if args.plot else []
    rows = [f"{k:24s} {'n/a' if v is None else f'{v:.5g}'}" for k, v in payload.items()]
    title = (f"{args.deadrise_deg:g}° wedge, {width:g} m wide, {mass:g} kg/m, dropped from {args.height_m:g} m "
             f"(pile-up C_pu = {result.pile_up_factor:.4f})")
    extra = [*result.notes] + ([f"plots: {', '.join(files)} in {args.plot}"] if files else [])
    _emit(args, payload, "\n".join([title, *rows, *extra]))


def cmd_compile(args):
    """Compile (or load from the cache) every kernel an env uses: the single env, and the vector env's
    serial and threaded kernels, so that a first training run or a container image pays it up front."""
    import gymnasium as gym
    import numpy as np

    import planing_env  # noqa: F401  (registers the ids)

    from . import _compile  # (not `from ._compile import`: that marks a module as compiled, see _compile)

    t0 = time.perf_counter()
    env = gym.make("PlaningHull-v1")
    env.reset(seed=0)
    env.step(np.zeros(2, dtype=np.float32))
    t_single = time.perf_counter() - t0
    for threaded in (False, True):
        venv = gym.make_vec("PlaningHull-v1", num_envs=2, parallel_kernel=threaded)
        venv.reset(seed=0)
        venv.step(np.zeros((2, 2), dtype=np.float32))
    total = time.perf_counter() - t0
    where = _compile.cache_dir()
    payload = {"single_env_s": t_single, "total_s": total, "cache_dir": str(where) if where else None}
    _emit(args, payload, f"compiled in {total:.1f} s (the single env in {t_single:.1f} s); cache: "
                         f"{where if where else 'none (compiled in every process)'}")


def cmd_bench(args):
    from .benchmark import run_benchmark

    result = run_benchmark(quick=args.quick, include_env=not args.kernel_only)
    _emit(args, result.as_dict(), result.text(), "bench")


def _policy_spec(text: str):
    """A controller name, ``zoo:<algo>`` for a shipped model, or a path to an SB3 .zip."""
    if text.startswith("zoo:"):
        from .agents.train import zoo_model

        return str(zoo_model(text[4:]))
    return text


def cmd_evaluate(args):
    from .agents.evaluate import comparison_table, evaluate, plot_comfort_against_speed, speed_matched_baselines

    if args.seed_offset < 0:
        raise CliError(f"--seed-offset = {args.seed_offset} must be a non-negative integer")
    spec = _policy_spec(args.controller)
    # A classical controller or a shipped model is named as given; a model file by its stem.
    name = None if spec.endswith(".zip") and not args.controller.startswith("zoo:") else args.controller
    report = evaluate(spec, args.grid, seed_offset=args.seed_offset, name=name, env_id=args.env)
    reports = [report]
    if args.speed_matched:
        reports += speed_matched_baselines(report, args.grid, seed_offset=args.seed_offset)
    if args.out:
        for r in reports:
            r.write(args.out)
        try:
            plot_comfort_against_speed(reports, f"{args.out}/{report.controller}_{args.grid}_comfort_vs_speed.png")
        except ImportError:
            pass
    if len(reports) == 1:
        _emit(args, report.as_dict(), report.markdown(), "evaluate")
    else:
        text = "\n\n".join(r.markdown() for r in reports) + "\n\n" + comparison_table(reports)
        _emit(args, {"grid": report.grid, "results": [r.as_dict() for r in reports]}, text, "evaluate")


def cmd_train(args):
    from pathlib import Path

    from .agents.evaluate import (
        comparison_table,
        evaluate,
        plot_comfort_against_speed,
        plot_learning_curves,
        speed_matched_baselines,
    )
    from .agents.train import train

    out = Path(args.out or f"runs/{args.algo}_{args.env}_{args.seed}")
    changes = {"wave_preview_m": tuple(args.wave_preview)} if args.wave_preview else {}
    if args.history_s:
        changes["history_s"] = args.history_s
    for key, values in (("hs_range_m", args.hs_range), ("tp_range_s", args.tp_range)):
        if values is not None:
            if len(values) != 2 or values[0] > values[1]:
                raise CliError(f"--{key[:2]}-range = {','.join(f'{v:g}' for v in values)}: give LO,HI with LO ≤ HI")
            changes[key] = tuple(values)
    changes = changes or None
    from .agents.progress import TrainingInterrupted

    try:
        model = train(args.algo, args.env, total_timesteps=args.timesteps, n_envs=args.n_envs, seed=args.seed,
                      out_dir=out, hyperparams=args.hyperparams, progress_bar=not args.no_progress,
                      config_changes=changes, residual=args.residual, residual_scale=args.residual_scale,
                      init_from=args.init_from, init_log_std=args.init_log_std)
    except TrainingInterrupted as stop:
        print(f"{stop} (not evaluated; `planing-env evaluate --controller {stop.model_path}` evaluates it)",
              file=sys.stderr)
        return 130
    print(f"trained {args.algo} → {model}")
    if args.evaluate == "none":
        return
    print(f"evaluating {args.algo} and the classical controllers on grid {args.evaluate!r}…", flush=True)
    # The grid is irregular: a run trained on PlaningHullRegular-vN is evaluated on PlaningHull-vN.
    env_id = args.env.replace("PlaningHullRegular-", "PlaningHull-")
    reports = [evaluate(str(model), args.evaluate, name=args.algo, env_id=env_id)]
    for name in ("fixed", "pi", "damping", "seamanship"):
        reports.append(evaluate(name, args.evaluate, name=name, env_id=env_id))
    reports += speed_matched_baselines(reports[0], args.evaluate)
    for r in reports:
        r.write(out / "evaluation")
    plot_comfort_against_speed(reports, out / "evaluation" / "comfort_vs_speed.png")
    plot_learning_curves([out], out / "evaluation" / "learning_curve.png")
    table = comparison_table(reports)
    (out / "evaluation" / "comparison.md").write_text(table + "\n")
    _emit(args, {"model": str(model), "grid": args.evaluate, "results": [r.as_dict() for r in reports]},
          f"evaluation on grid {args.evaluate!r} (seeds never used in training):\n" + table)


def cmd_curve(args):
    from pathlib import Path

    from .agents.evaluate import learning_curves, learning_curves_text

    for d in args.runs:
        if not (Path(d) / "train_info.json").is_file():
            raise CliError(f"{d!r} is not a finished training run (no train_info.json)")
    baselines = tuple(b for b in args.baselines.split(",") if b)
    result = learning_curves(args.runs, baselines=baselines, plot=args.plot, env_id=args.env)
    _emit(args, result, learning_curves_text(result), "curve")


def cmd_reward_sweep(args):
    from dataclasses import asdict

    from .agents.reward_design import speed_sweep, sweep_text
    from .envs.config import RewardWeights

    def say(row):
        print(f"{row['target_kn']:g} kn, Hs {row['hs_m']:g} m, Tp {row['tp_s']:g} s, seed {row['seed']}: "
              f"{row['speed_kn']:.1f} kn", file=sys.stderr, flush=True)

    rows = speed_sweep(args.controller, progress=say if args.verbose else None)
    _emit(args, {"controller": args.controller, "weights": asdict(RewardWeights()), "rows": rows},
          sweep_text(rows), "reward-sweep")


def _add_results_argument(p: argparse.ArgumentParser, example: str):
    p.add_argument("--results", default=None, metavar="PATH",
                   help=f"also write a result file (the --json payload with the command, date and version) "
                        f"that the README's tables are rendered from, e.g. docs/results/{example}")


# --------------------------------------------------------------------------------------------------
def build_parser() -> argparse.ArgumentParser:
    parser = validity.OneLineParser(prog="planing-env", description=__doc__.splitlines()[0])
    parser.add_argument("--version", action="version", version=f"planing-env {__version__}")
    sub = parser.add_subparsers(dest="command", required=True)
    from . import drop_test, gauge, peaks

    def common(p, default_hull="fridsma-20"):
        _add_hull_arguments(p, default_hull)
        p.add_argument("--strips", type=int, default=40, help="strips along the hull (default 40)")
        p.add_argument("--pile-up", choices=("wagner", "zhao-faltinsen"), default=None,
                       help="pile-up model (default wagner, Zarnick's)")
        p.add_argument("--json", action="store_true", help="print one JSON object")

    p = sub.add_parser("equilibrium", help="calm-water running condition (towed at a speed, or free at a throttle)")
    common(p)
    g = p.add_mutually_exclusive_group()
    g.add_argument("--speed-length-ratio", type=float, help="V/√L in knots/√ft (towed)")
    g.add_argument("--speed", type=float, help="speed in m/s (towed)")
    p.add_argument("--throttle", type=validity.float_list, default=None,
                   help="free running at this throttle in (0, 1]; a comma list gives a speed-against-throttle table")
    p.add_argument("--tab-deg", type=validity.float_list, default=[0.0], help="trim-tab deflection(s) (degrees)")
    _add_results_argument(p, "speed_table.json")
    p.set_defaults(func=cmd_equilibrium)

    p = sub.add_parser("rao", help="towed responses in regular head waves (Fridsma's definitions)")
    common(p)
    _add_speed_arguments(p)
    add_model_argument(p)
    p.add_argument("--wave-height-over-beam", type=float, default=0.111, help="H/b (default 0.111)")
    p.add_argument("--wavelength-over-length", type=validity.float_list, default=[1, 1.5, 2, 3, 4, 6],
                   help="comma-separated λ/L (default 1,1.5,2,3,4,6)")
    p.set_defaults(func=cmd_rao)

    p = sub.add_parser("irregular", help="towed in an irregular head sea: impact and motion statistics")
    common(p)
    _add_speed_arguments(p)
    add_model_argument(p)
    p.add_argument("--hs-over-beam", type=float, default=None, help="Hs/b (default 0.444)")
    p.add_argument("--hs", type=float, default=None, help="Hs in m")
    p.add_argument("--spectrum", choices=SPECTRUM_NAMES, default="pm",
                   help="spectrum (planing_env.spectra.SPECTRA; default pm)")
    p.add_argument("--tp", type=float, default=None,
                   help="peak period in s (default: fully developed Pierson–Moskowitz for the Hs)")
    p.add_argument("--gamma", type=float, default=None, help="JONSWAP γ (default DNV's rule)")
    p.add_argument("--components", type=int, default=100, help="wave components (default 100)")
    p.add_argument("--duration", type=float, default=600.0, help="recorded time after the transient (s)")
    p.add_argument("--seed", type=int, default=0)
    p.add_argument("--added-resistance", choices=(*MODELS, "none"), default=None,
                   help="an empirical mean added resistance −R_AW along −X (default: the --model's, "
                        "savitsky-brown-extrapolated in v2, none in v1 whose strip theory alone has an added "
                        "resistance near zero or negative; 'none' turns it off): savitsky-brown, Savitsky & "
                        "Brown's (1976) regression for the Hs (H1/3/b ≤ 0.7; below 0.2 and below V/√L 2 it "
                        "tapers to 0), or savitsky-brown-extrapolated (its formulas up to H1/3/b 1.0). Towed, the "
                        "motions are unchanged and the output adds added_resistance_N and mean_tow_force_N "
                        "(docs/physics.md §5)")
    gauge.add_panel_argument(p)
    peaks.add_arguments(p)
    p.set_defaults(func=cmd_irregular)

    p = sub.add_parser("speed-loss", help="the env boat's speed at fixed throttle against Hs, per env version")
    speed_loss.add_arguments(p, _add_results_argument)
    p.set_defaults(func=cmd_speed_loss)

    p = sub.add_parser("validate", help="fidelity report: the model against Fridsma, Zarnick and Savitsky")
    validation.add_arguments(p, _add_results_argument)  # its options (--model, --seaway, ...): planing_env.validation
    p.set_defaults(func=cmd_validate)

    p = sub.add_parser("evaluate", help="the seakeeping-controller benchmark on a fixed grid of sea states")
    p.add_argument("--controller", required=True,
                   help="fixed|pi|damping|seamanship, mpc-oracle (the perfect-information reference), each "
                        "optionally with options (damping:k_pitch=0,tab_base_rad=0, mpc-oracle:horizon_s=4.5), "
                        "zoo:NAME (shipped models, e.g. zoo:distil_standard), or PATH.zip (SB3)")
    p.add_argument("--grid", choices=("smoke", "standard", "rough"), default="smoke",
                   help="smoke: one short run; standard: the benchmark (24 runs); rough: the safety selection grid "
                        "(60 runs of Hs 1.5 m, Tp 5 s on training-side seeds)")
    p.add_argument("--seed-offset", type=int, default=0, help="shift every evaluation seed by K")
    p.add_argument("--env", choices=IRREGULAR_ENV_IDS, default=BENCHMARK_ENV_ID,
                   help=f"the model the grid runs on (default {BENCHMARK_ENV_ID}; older ids reproduce older tables)")
    p.add_argument("--speed-matched", action="store_true",
                   help="also evaluate pi and damping holding this controller's mean speed (as `train` does)")
    p.add_argument("--out", default=None, help="folder for JSON, CSV, Markdown and a plot")
    p.add_argument("--json", action="store_true")
    _add_results_argument(p, "evaluate_<controller>.json")
    p.set_defaults(func=cmd_evaluate)

    p = sub.add_parser("train", help="train a baseline agent (SB3) and evaluate it beside the classical controllers")
    from .agents.train import add_arguments as train_arguments

    train_arguments(p)
    p.set_defaults(func=cmd_train)

    from .agents import distil_cli

    p = sub.add_parser("distil", help="distil mpc-oracle into a residual student on damping by DAgger (labels: "
                                      "the planner's action from every visited state)")
    distil_cli.add_arguments(p)
    p.set_defaults(func=distil_cli.run)

    p = sub.add_parser("reward-sweep", help="how the -v1 reward weights were chosen: a controller's return against "
                                            "its target speed in each sea")
    p.add_argument("--controller", default="damping", help="a classical controller with a target speed")
    p.add_argument("--verbose", action="store_true", help="a line per episode on stderr")
    p.add_argument("--json", action="store_true")
    _add_results_argument(p, "reward_sweep.json")
    p.set_defaults(func=cmd_reward_sweep)

    p = sub.add_parser("curve", help="learning curves: every checkpoint of training runs and the baselines on one "
                                     "fixed grid")
    p.add_argument("runs", nargs="+", help="training run folders (planing-env train --out)")
    p.add_argument("--baselines", default="damping,mpc-oracle", help="controllers drawn as lines (comma-separated)")
    p.add_argument("--env", choices=IRREGULAR_ENV_IDS, default=BENCHMARK_ENV_ID,
                   help=f"the model the curve grid runs on (default {BENCHMARK_ENV_ID})")
    p.add_argument("--plot", default=None, metavar="PNG", help="write the plot here")
    p.add_argument("--json", action="store_true")
    _add_results_argument(p, "learning_curves.json")
    p.set_defaults(func=cmd_curve)

    p = sub.add_parser("drop", help="2D wedge dropped onto calm water: slamming force and peak pressures")
    p.add_argument("--deadrise-deg", type=float, default=10.0, help="deadrise (degrees, default 10)")
    p.add_argument("--height-m", type=float, default=0.4, help="keel height above the water (m, default 0.4)")
    p.add_argument("--mass-kg-per-m", type=float, default=None, help="mass per unit length (kg/m, default 100)")
    p.add_argument("--width-m", type=float, default=None, help="chine-to-chine width (m, default 0.5)")
    p.add_argument("--pile-up", choices=("wagner", "zhao-faltinsen"), default=None,
                   help="pile-up model (default wagner, Zarnick's)")
    p.add_argument("--crossflow", action="store_true", help="include the crossflow drag C_DC rho c V|V|")
    p.add_argument("--buoyancy", type=float, default=0.0, help="buoyancy factor a_B in [0, 1] (default 0: off)")
    drop_test.add_arguments(p)
    p.add_argument("--plot", default=None, metavar="DIR", help="write PNG time histories to DIR")
    p.add_argument("--json", action="store_true")
    _add_results_argument(p, "drop_gauge.json")
    p.set_defaults(func=cmd_drop)

    p = sub.add_parser("compile", help="compile the physics kernels now (first use after install), into the cache")
    p.add_argument("--json", action="store_true")
    p.set_defaults(func=cmd_compile)

    p = sub.add_parser("bench", help="performance report")
    p.add_argument("--quick", action="store_true", help="shorter timings")
    p.add_argument("--kernel-only", action="store_true", help="skip the environment timings")
    p.add_argument("--json", action="store_true")
    _add_results_argument(p, "bench.json")
    p.set_defaults(func=cmd_bench)
    return parser


def main(argv=None) -> int:
    parser = build_parser()
    argv = list(sys.argv[1:] if argv is None else argv)
    args = parser.parse_args(argv)
    args._argv, args._start = argv, time.perf_counter()
    try:
        with validity.one_line_warnings(f"planing-env {args.command}"):  # and the run goes on
            validity.check_cli_options(args)
            if args.command in validity.LONG_COMMANDS:
                print(f"planing-env {args.command}: {validity.LONG_COMMANDS[args.command]}…", file=sys.stderr)
            code = args.func(args)
    except (CliError, ValueError) as exc:
        print(f"planing-env {args.command}: error: {validity.one_line(exc)}", file=sys.stderr)
        return 2
    except RuntimeError as exc:  # a physical failure (no equilibrium, a run that blew up)
        print(f"planing-env {args.command}: failed: {validity.one_line(exc)}", file=sys.stderr)
        return 1
    return code if isinstance(code, int) else 0


if __name__ == "__main__":  # pragma: no cover
    sys.exit(main())
