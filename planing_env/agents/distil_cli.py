"""``planing-env distil``'s command line: its arguments, the run, and the student's evaluation beside
``damping`` (the distillation itself: :mod:`planing_env.agents.distil`)."""

from __future__ import annotations

import json
import sys
import time
from pathlib import Path

from . import distil as D  # D.label_rate is looked up when called, so a test can stub the planner's work
from .distil import DATASET, OBSERVATION_SETS, REFITS, DistilSettings, distil, shipped_dataset
from .evaluate import EVAL_SEED_BASE, GRIDS


# --------------------------------------------------------------------------------------------------
# The command line (`planing-env distil`; the arguments live here to keep cli.py short)
# --------------------------------------------------------------------------------------------------
def add_arguments(p) -> None:
    from ..validity import float_list, int_list

    d = DistilSettings()
    p.add_argument("--out", required=True, help="run folder: ppo.zip (the student), dataset.npz, checkpoints/")
    p.add_argument("--observations", choices=sorted(OBSERVATION_SETS), default=d.observations,
                   help="the student's observation set (a track): standard = sensors + 1 s history, "
                        "instrumented = + wave radar at 5, 10, 20, 30 m, privileged = standard + the sea on the "
                        "path every 0.5 s up to the planner's horizon, read from the simulator (never compared "
                        "with the other tracks)")
    p.add_argument("--rounds", type=int, default=d.rounds, help=f"DAgger rounds this run (default {d.rounds})")
    p.add_argument("--episodes", type=int, default=d.episodes_per_round,
                   help=f"episodes per round (default {d.episodes_per_round})")
    p.add_argument("--episode-s", type=float, default=d.episode_s, help=f"episode length (s, default {d.episode_s:g})")
    p.add_argument("--hs", type=float_list, default=list(d.hs_m),
                   help="the rollouts' significant wave heights (m, comma-separated; default %(default)s)")
    p.add_argument("--tp", type=float_list, default=list(d.tp_s),
                   help="the rollouts' peak periods (s, comma-separated; episodes cycle through every Hs × Tp)")
    p.add_argument("--seed", type=int, default=d.seed,
                   help=f"first episode seed (default {d.seed}); all must stay below {EVAL_SEED_BASE}")
    p.add_argument("--beta", default=",".join(f"{b:g}" for b in d.beta),
                   help="the planner's share of the steps per round, comma-separated, the last repeating "
                        "(default %(default)s; round 0 of a fresh run is the planner alone)")
    p.add_argument("--candidates", type=int, default=d.n_candidates, help="planner candidates per label")
    p.add_argument("--horizon-s", type=float, default=d.horizon_s, help="planner horizon (s)")
    p.add_argument("--temperature", type=float, default=None,
                   help="fit the denoised label: candidates weighted by exp(−Δcost/T) (T in return units)")
    p.add_argument("--tab-quantile", type=float, default=None, metavar="TAU",
                   help="fit the τ-quantile of the planner's tab label (pinball loss, τ in [0.01, 0.99]) instead of "
                        "its mean: τ < 0.5 deflects the tabs less where the labels disagree (default: the mean)")
    p.add_argument("--advantage-weight", type=float, default=None, metavar="LAMBDA",
                   help="cost-sensitive fit: weight each state by (1 − λ) + λ·A/mean(A), A the planner's advantage "
                        "over damping there (λ in (0, 1]; a dataset whose labels record it; default: unweighted)")
    p.add_argument("--label-replan-s", type=float, default=None, metavar="S",
                   help="label with the planner's committed plans, a plan every S seconds (0.25: as mpc-oracle acts; "
                        "S/dt times cheaper) instead of a fresh plan from every state (the default)")
    p.add_argument("--label-seeds", type=int, default=d.label_seeds,
                   help="planners with candidate seeds 0…K−1 labelling each state; the label is their average "
                        "(denoised, at K times the cost; default 1)")
    p.add_argument("--residual-scale", type=float, default=d.residual_scale,
                   help="action = damping + scale · π (default 0.5; 1 copies the planner)")
    p.add_argument("--hidden-sizes", type=int_list, default=list(d.hidden_sizes), metavar="N,N",
                   help="the student's hidden layers (comma-separated widths, 1 to 4 layers; default 64,64: SB3's "
                        "MlpPolicy)")
    p.add_argument("--epochs", type=int, default=d.epochs, help="fitting epochs per round")
    p.add_argument("--refit", choices=REFITS, default=d.refit,
                   help="each round's fit: from the last student's weights at --refit-learning-rate (warm, the "
                        "default) or a fresh student on all the labels (scratch)")
    p.add_argument("--refit-learning-rate", type=float, default=d.refit_learning_rate,
                   help=f"Adam's learning rate in warm refits (default {d.refit_learning_rate:g}; the shipped "
                        "students were made with 0.001)")
    p.add_argument("--resume", action="store_true", help="extend the dataset and the student in --out")
    p.add_argument("--dataset", default=None, metavar="PATH|zoo:NAME",
                   help="start from these labels (a dataset.npz of the same observation set, or a shipped one, "
                        "e.g. zoo:distil_standard); with --rounds 0 the student is fitted on them alone")
    p.add_argument("--evaluate", choices=("none", *GRIDS), default="none",
                   help="then evaluate the student on this grid beside damping and damping holding its speed "
                        "(same seas; paired differences with bootstrap 95%% intervals; rough: the training-side "
                        "safety grid, for choosing models)")
    p.add_argument("--results", default=None, metavar="PATH",
                   help="with --evaluate: also write the evaluation and the run's record as a result file, as the "
                        "README's main-command line is rendered from (docs/results/main_command.json)")
    p.add_argument("--label-rate", action="store_true",
                   help="only measure the planner's labels per second at these settings and exit")
    p.add_argument("--json", action="store_true")


def run(args) -> int:
    """The ``distil`` subcommand."""
    from .progress import TrainingInterrupted

    try:
        beta = tuple(float(b) for b in args.beta.split(",") if b.strip())
    except ValueError:
        raise ValueError(f"--beta = {args.beta!r}: comma-separated numbers in [0, 1]") from None
    settings = DistilSettings(observations=args.observations, rounds=args.rounds, episodes_per_round=args.episodes,
                              episode_s=args.episode_s, hs_m=tuple(args.hs), tp_s=tuple(args.tp),
                              seed=args.seed, beta=beta, n_candidates=args.candidates,
                              horizon_s=args.horizon_s, temperature=args.temperature,
                              label_seeds=args.label_seeds, tab_quantile=args.tab_quantile,
                              advantage_weight=args.advantage_weight, label_replan_s=args.label_replan_s,
                              residual_scale=args.residual_scale, hidden_sizes=tuple(args.hidden_sizes),
                              epochs=args.epochs, refit=args.refit,
                              refit_learning_rate=args.refit_learning_rate)
    if args.label_rate:
        result = D.label_rate(settings.n_candidates, settings.horizon_s, seed=settings.seed,
                              temperature=settings.temperature, observations=settings.observations,
                              label_seeds=settings.label_seeds, label_replan_s=settings.label_replan_s)
        print(json.dumps(result) if args.json else
              f"{result['labels_per_s']:.1f} labels/s ({result['n_candidates']} candidates × {result['label_seeds']} "
              f"seed(s), {result['horizon_s']:g} s horizon; {result['labels']} labels in {result['wall_s']:.1f} s)")
        return 0
    results = args.results
    if results and args.evaluate == "none":
        raise ValueError("--results writes the student's evaluation: give --evaluate GRID")
    try:
        source = args.dataset
        if source is not None and source.startswith("zoo:"):
            source = shipped_dataset(source[4:])
        model = distil(args.out, settings, resume=args.resume, dataset=source)
    except TrainingInterrupted as stop:
        print(f"{stop} (labels kept in {Path(args.out) / DATASET}; `--resume` extends them)", file=sys.stderr)
        return 130
    info = json.loads((Path(args.out) / "train_info.json").read_text())
    if args.json and args.evaluate == "none":
        print(json.dumps(info["distillation"]))
    elif not args.json:
        print(f"student → {model} ({info['distillation']['labels']:,} labels); "
              f"`planing-env evaluate --controller {model}` evaluates it")
    if args.evaluate != "none":
        result = evaluate_student(model, args.evaluate, Path(args.out) / "evaluation")
        print(json.dumps({"distillation": info["distillation"], "evaluation": result["as_dict"]}) if args.json
              else result["text"])
        if results:
            from ..results import write_results

            rounds = [{k: r.get(k) for k in ("round", "refit", "new_labels", "labels", "best_epoch", "held_out_mse",
                                            "wall_s")} for r in info["distillation"]["rounds"]]
            write_results(results, "distil", {"model": str(model), "grid": args.evaluate,
                                              "settings": info["distillation"]["settings"], "rounds": rounds,
                                              "labels": info["distillation"]["labels"],
                                              "comparison": result["comparison"], "results": result["as_dict"]},
                          args._argv, time.perf_counter() - args._start)
    return 0


def evaluate_student(model: Path, grid: str, out_dir: Path) -> dict:
    """The student on ``grid`` beside ``damping`` (the bar) and ``damping`` holding the student's mean speed,
    with the paired differences (return ratio against damping; bow A1/10 and crew VDV against damping at the
    student's speed) and their bootstrap 95% intervals; reports written to ``out_dir``."""
    from .evaluate import comparison_table, evaluate, paired_comparison, speed_matched_baselines

    print(f"evaluating the student, damping and damping at the student's speed on grid {grid!r}…", flush=True)
    student = evaluate(str(model), grid, name="student")
    bar = evaluate("damping", grid, name="damping")
    (matched,) = speed_matched_baselines(student, grid, names=("damping",))
    for r in (student, bar, matched):
        r.write(out_dir)
    lines = [comparison_table([student, bar, matched]), ""]
    against_bar, against_matched = paired_comparison(student, bar), paired_comparison(student, matched)

    def cell(stat, fmt):
        return f"{fmt(stat['estimate'])} [{fmt(stat['low'])}, {fmt(stat['high'])}]"

    if against_bar is not None and against_matched is not None:
        percent = lambda v: f"{100 * v:+.0f}%"  # noqa: E731
        lines += [f"return / damping's: {cell(against_bar['return'], '{:.3f}'.format)}; against "
                  f"{matched.controller}: bow A1/10 {cell(against_matched['bow'], percent)}, crew VDV "
                  f"{cell(against_matched['vdv'], percent)} (paired by sea, bootstrap 95% intervals); "
                  f"terminations {student.overall['terminations']}"]
    return {"text": "\n".join(lines), "as_dict": [r.as_dict() for r in (student, bar, matched)],
            "comparison": {"against_damping": against_bar, "against_matched": against_matched}}
