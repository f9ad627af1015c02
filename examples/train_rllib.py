"""Train PPO (Ray RLlib, new API stack) on PlaningHull-v2 with several env runners, each stepping the native vector env.

Needs the optional extra: ``pip install "planing-env[rllib]"`` (ray[rllib] 2.61 pins gymnasium 1.2.2; install a CPU
torch wheel first, or pip pulls a CUDA build). The config is planing_env.rllib.ppo_config: every env runner builds
one PlaningHullVectorEnv of --envs-per-runner hulls through RLlib's ``vector_entry_point`` mode, and the hulls'
seeds are folded with the runner's seed (num_envs · (seed + runner index) + hull index), so no two hulls of the
run start on the same sea; observations are normalised by RLlib's MeanStdFilter.

    python examples/train_rllib.py                 # 100 iterations of 2 runners × 4 hulls, 120 s episodes
    python examples/train_rllib.py --fast          # 1 iteration of 2 runners × 2 hulls, 10 s episodes: a smoke test

Writes train_rllib.json (per-iteration statistics, the runners' seeds) and the checkpoint rllib_checkpoint/ to
--out (default examples/output/).
"""

import argparse
import json
import math
import sys
import time
from pathlib import Path


def _number(value):
    """A finite float, or None (JSON has no NaN)."""
    return float(value) if value is not None and math.isfinite(float(value)) else None


def main(argv=None):
    parser = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    parser.add_argument("--fast", action="store_true", help="1 iteration, 2 runners × 2 hulls, 10 s episodes")
    parser.add_argument("--out", type=Path, default=Path(__file__).parent / "output")
    parser.add_argument("--iterations", type=int, default=None, help="training iterations (default 100; 1 fast)")
    parser.add_argument("--num-env-runners", type=int, default=2)
    parser.add_argument("--envs-per-runner", type=int, default=None, help="hulls per runner (default 4; 2 fast)")
    parser.add_argument("--seed", type=int, default=0)
    args = parser.parse_args(argv)
    try:
        import ray
        import torch

        from planing_env.rllib import ppo_config
    except ImportError as exc:
        sys.exit(f"train_rllib.py needs the rllib extra, which is not installed ({exc}): "
                 'pip install "planing-env[rllib]"')
    args.out.mkdir(parents=True, exist_ok=True)
    iterations = args.iterations or (1 if args.fast else 100)
    envs_per_runner = args.envs_per_runner or (2 if args.fast else 4)
    episode_s = 10.0 if args.fast else 120.0
    torch.set_num_threads(1)  # the learner's 64×64 MLP gains nothing from threads

    ray.init(num_cpus=max(2, args.num_env_runners), include_dashboard=False, log_to_driver=False)
    config = ppo_config(num_env_runners=args.num_env_runners, num_envs_per_env_runner=envs_per_runner,
                        seed=args.seed, episode_s=episode_s, num_cpus_per_env_runner=1.0)
    start = time.perf_counter()
    algo = config.build_algo()
    build_s = time.perf_counter() - start
    print(f"built PPO with {args.num_env_runners} env runners × {envs_per_runner} hulls in {build_s:.0f} s "
          f"({config.train_batch_size_per_learner} env steps per iteration, {episode_s:g} s episodes)")
    history = []
    try:
        for it in range(1, iterations + 1):
            t0 = time.perf_counter()
            result = algo.train()
            runners = result["env_runners"]
            row = {
                "iteration": it,
                "train_s": time.perf_counter() - t0,
                "env_steps": int(runners["num_env_steps_sampled"]),
                "env_steps_lifetime": int(runners["num_env_steps_sampled_lifetime"]),
                "episodes": int(runners.get("num_episodes", 0)),
                # None until a first episode has ended (RLlib reports no return before that)
                "episode_return_mean": _number(runners.get("episode_return_mean")),
                "episode_len_mean": _number(runners.get("episode_len_mean")),
                "total_loss": float(result["learners"]["default_policy"]["total_loss"]),
            }
            history.append(row)
            mean_return = "-" if row["episode_return_mean"] is None else f"{row['episode_return_mean']:.1f}"
            print(f"iteration {it:>4}: {row['env_steps']} env steps in {row['train_s']:.1f} s, "
                  f"{row['episodes']} episodes, mean return {mean_return}, loss {row['total_loss']:.3g}")
        seeds = algo.env_runner_group.foreach_env_runner(
            lambda r: {"worker_index": r.worker_index, "seeds": r.env.unwrapped.seeds}, local_env_runner=False)
        checkpoint = args.out / "rllib_checkpoint"
        algo.save_to_path(str(checkpoint.resolve()))
    finally:
        algo.stop()
        ray.shutdown()

    summary = {"ray": ray.__version__, "iterations": iterations, "num_env_runners": args.num_env_runners,
               "envs_per_runner": envs_per_runner, "episode_s": episode_s, "seed": args.seed, "build_s": build_s,
               "runner_seeds": sorted(seeds, key=lambda s: s["worker_index"]), "history": history}
    (args.out / "train_rllib.json").write_text(json.dumps(summary, indent=2))
    print(f"\nwrote {args.out / 'train_rllib.json'} and {checkpoint}")


if __name__ == "__main__":
    main()
