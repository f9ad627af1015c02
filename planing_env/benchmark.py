"""The performance report (``planing-env bench`` or ``python -m planing_env.benchmark``).

Prints figures measured side by side in one run; nothing here is asserted by the test suite. Timings
take the best of several repeats (this kind of machine is noisy) and say so.
"""

from __future__ import annotations

import functools
import math
import platform
import time
from dataclasses import dataclass, field
from datetime import date

import numpy as np

from ._version import __version__
from .equilibrium import calm_water_equilibrium
from .kernel import Batch
from .layout import pack


@dataclass
class BenchmarkResult:
    rows: dict = field(default_factory=dict)
    notes: list[str] = field(default_factory=list)

    def as_dict(self) -> dict:
        return {"planing_env_version": __version__, "date": date.today().isoformat(),
                "machine": platform.processor() or platform.machine(), "results": self.rows, "notes": self.notes}

    def text(self) -> str:
        width = max(len(k) for k in self.rows) if self.rows else 10
        lines = [f"planing-env {__version__} benchmark, {date.today().isoformat()}, {platform.machine()}"]
        for k, v in self.rows.items():
            if isinstance(v, (list, dict)):
                continue  # structured rows (the convergence table) appear in the goal table below
            lines.append(f"  {k:{width}s}  {v:.4g}" if isinstance(v, float) else f"  {k:{width}s}  {v}")
        lines += [f"  note: {n}" for n in self.notes]
        lines += ["", "figure | value | goal"]
        lines += [" | ".join(row).replace("**", "") for row in goal_table(self.rows)]
        return "\n".join(lines)


# The goals of the performance issue, as ratios measured in one run (absolute timings move ~3× between
# machines). Each row of :func:`goal_table` says its goal and whether it is met.
GOAL_STEP_OVER_HALFCHEETAH = 0.33
GOAL_STEP_OVER_PENDULUM = 1.0
GOAL_NATIVE_OVER_SYNC = 5.0
GOAL_PPO_ENV_SHARE = 0.10
GOAL_FIRST_USE_S = 15.0
GOAL_NS_PER_STRIP_STAGE = 15.0
GOAL_CONVERGENCE_PERCENT = 1.0  # irregular-sea statistics against the 80-strip, Courant-0.125 reference


def thousands(v: float, step: int = 100) -> str:
    """21 912 → '21 900' (rounded to ``step``, thin groups as the README writes them)."""
    return f"{round(v / step) * step:,.0f}".replace(",", " ")


def verdict(ok: bool, detail: str = "") -> str:
    word = "met" if ok else "**not met**"
    if detail:
        return f"{word} ({detail})" if ok else f"**not met ({detail})**"
    return word


# Result files written before the keys named no env id measured the -v1 ids, under keys that named them.
LEGACY_ENV_IDS = {"env_id": "PlaningHull-v1", "regular_env_id": "PlaningHullRegular-v1"}
LEGACY_KEYS = {"env_steps_per_s": "PlaningHull-v1_steps_per_s",
               "regular_env_steps_per_s": "PlaningHullRegular-v1_steps_per_s",
               "kernel_only_steps_per_s": "PlaningHull-v1_kernel_only_steps_per_s"}


def current_results(r: dict) -> dict:
    """A benchmark's results with the current keys: a file written before the results recorded the ids
    they measured (keys such as ``PlaningHull-v1_steps_per_s``, no ``env_id``) measured the -v1 ids with
    RK4. A copy; ``r`` is left as it is."""
    if "env_id" in r:
        return r
    r = {**LEGACY_ENV_IDS, "env_integrator": "rk4", **r}
    for key, old in LEGACY_KEYS.items():
        if old in r:
            r[key] = r.pop(old)
    return r


def goal_table(r: dict) -> list[tuple[str, str, str]]:
    """(figure, value, goal and verdict) rows of a benchmark's results, the rows the README shows."""
    r = current_results(r)
    env, regular = f"`{r['env_id']}`", f"`{r.get('regular_env_id', '?')}`"
    rows = [
        (f"kernel control step, 10 m boat, 20 Hz, regular waves ({r['kernel_strips']:.0f} strips, "
         f"{r['substeps_per_control_step']:.0f} RK4 substeps)", f"{r['kernel_step_us_regular']:.1f} µs",
         "well under 40 µs"),
        (f"ns per strip per RK4 stage (regular / calm / irregular, {r['irregular_components']:.0f} components)",
         f"{r['ns_per_strip_stage_regular']:.1f} / {r['ns_per_strip_stage_calm']:.1f} / "
         f"{r['ns_per_strip_stage_irregular']:.1f}",
         f"≤ {GOAL_NS_PER_STRIP_STAGE:g} (regular): "
         f"{verdict(r['ns_per_strip_stage_regular'] <= GOAL_NS_PER_STRIP_STAGE)}"),
        ("irregular-sea step / regular-wave step", f"{r['irregular_over_regular']:.2f}",
         f"≤ 2: {verdict(r['irregular_over_regular'] <= 2)}"),
        ("real-time factor at model scale (Fridsma model, V/√L = 4)", f"{r['real_time_factor_model_scale']:.0f}", ""),
    ]
    conv = sorted(r.get("convergence", []), key=lambda c: c["hs_m"])
    if conv:
        seas = sorted({c["hs_m"] for c in conv})
        env_strips = conv[0]["env_strips"]
        # (rows written before the RK3 rows existed have no "integrator" nor "env_integrator": RK4's)
        env_integrator = conv[0].get("env_integrator", "rk4")
        cases = sorted({(c.get("integrator", "rk4"), c["strips"]) for c in conv}, key=lambda k: (k[0] != "rk4", -k[1]))
        for integrator, strips in cases:
            values = [c["max_abs_percent"] for c in conv
                      if c["strips"] == strips and c.get("integrator", "rk4") == integrator]
            label = f"{strips} strips, {integrator.upper()}"
            label += f" (the env, {env})" if (strips, integrator) == (env_strips, env_integrator) else ""
            # The criterion is the env's discretisation's, with either integrator (RK4: -v1's, RK3: -v2's).
            goal = (f"≤ {GOAL_CONVERGENCE_PERCENT:g}%: {verdict(max(values) <= GOAL_CONVERGENCE_PERCENT)}"
                    if strips == env_strips else "")
            rows.append((f"irregular-sea statistics, {label}, substep {1e3 * conv[0]['substep_s']:g} ms, against "
                         "80 strips, RK4 at Courant 0.125: largest difference of bow/CG A1/10 and "
                         f"significant heave/pitch at Hs " + " / ".join(f"{hs:g}" for hs in seas) + " m",
                         " / ".join(f"{v:.2f}%" for v in values), goal))
    if "rk3_over_rk4_irregular" in r:
        rows.append(("kernel control step, irregular sea, RK3 / RK4 (interleaved)",
                     f"{r['rk3_over_rk4_irregular']:.2f}", "< 1 (RK3 the cheaper at its accuracy)"))
    if "bottom_pressure_cost_percent" in r:
        cost = r["bottom_pressure_cost_percent"]
        rows.append(("bottom-pressure bookkeeping, irregular step with / without it", f"{cost:+.1f}%",
                     f"≤ 10%: {verdict(cost <= 10)}"))
    if "env_steps_per_s" not in r:
        return rows
    ratio = r["step_cost_over_pendulum"]
    rows += [
        (f"{env} steps/s through `gym.make` ({r['env_strips']:.0f} strips, {r['env_substeps']:.0f} "
         f"{r['env_integrator'].upper()} substeps)", thousands(r["env_steps_per_s"]), ""),
        (f"{regular} steps/s", thousands(r["regular_env_steps_per_s"]), ""),
        ("`Pendulum-v1` steps/s, interleaved with the env rows", thousands(r["pendulum_v1_steps_per_s"]),
         f"a {env} step ≤ {GOAL_STEP_OVER_PENDULUM:g} × Pendulum: "
         f"{verdict(ratio <= GOAL_STEP_OVER_PENDULUM, f'{ratio:.1f} ×')}"),
    ]
    goal = f"a {env} step ≤ {GOAL_STEP_OVER_HALFCHEETAH:g} × HalfCheetah"
    if "halfcheetah_v5_steps_per_s" in r:
        cheetah = r["step_cost_over_halfcheetah"]
        rows.append(("MuJoCo `HalfCheetah-v5` steps/s, interleaved with the env rows",
                     thousands(r["halfcheetah_v5_steps_per_s"]),
                     f"{goal}: {verdict(cheetah <= GOAL_STEP_OVER_HALFCHEETAH, f'{cheetah:.2f} ×')}"))
    else:
        rows.append(("MuJoCo `HalfCheetah-v5` steps/s", "not measured (`pip install planing-env[bench]`)", goal))
    if "kernel_only_steps_per_s" in r:
        floors = f"{r['kernel_only_over_pendulum']:.1f} × Pendulum"
        if "kernel_only_over_halfcheetah" in r:
            floors += f", {r['kernel_only_over_halfcheetah']:.2f} × HalfCheetah"
        rows.append((f"{env}'s kernel alone (`Batch.step` of its one hull: no env Python, signals or "
                     "bookkeeping), steps/s", thousands(r["kernel_only_steps_per_s"]),
                     f"the step ratios if the rest of the step cost nothing: {floors}"))
    sizes = {k: k.removeprefix("vector_N").removesuffix("_hull_steps_per_s") for k in r if k.startswith("vector_N")}
    vector = sorted((int(n), r[k]) for k, n in sizes.items() if n.isdigit())
    native = r["native_over_sync_N64"]
    rows += [
        ("native vector env, hull-steps/s at N = " + " / ".join(str(n) for n, _ in vector),
         " / ".join(thousands(v) for _, v in vector), ""),
    ]
    if "vector_N64_serial_hull_steps_per_s" in r:
        rows.append(("native N = 64, kernel serial / threaded / measured choice (the default), interleaved with "
                     "the sync row", " / ".join(thousands(r[f"vector_N64_{m}_hull_steps_per_s"])
                                                for m in ("serial", "threaded", "measured")),
                     f"the choice ran threaded {100 * r['vector_N64_measured_threaded_share']:.0f}% of its steps"))
    rows.append(("`SyncVectorEnv` over the same env at N = 64", thousands(r["sync_vector_N64_hull_steps_per_s"]),
                 f"native (default) ≥ {GOAL_NATIVE_OVER_SYNC:g} × sync: "
                 f"{verdict(native >= GOAL_NATIVE_OVER_SYNC, f'{native:.1f} ×')}"))
    if "native_over_sync_N64_kernel_only" in r:
        rows.append(("the native N = 64 env's kernel alone (`Batch.step`, threads as the default chooses), "
                     "interleaved with the sync row", thousands(r["vector_N64_kernel_only_hull_steps_per_s"]),
                     f"native / sync if the native env's Python cost nothing: "
                     f"{r['native_over_sync_N64_kernel_only']:.1f} ×"))
    if "ppo_env_share" in r:
        share = r["ppo_env_share"]
        ppo_env = f"`{r['ppo_env_id']}`" if "ppo_env_id" in r else env
        label = (f"env share of wall time in SB3 PPO on {ppo_env} with its shipped hyperparameters "
                 f"({r['ppo_n_envs']:.0f} envs)" if "ppo_n_envs" in r
                 else "env share of wall time in a short SB3 PPO run (8 envs)")
        rows.append((label, f"{100 * share:.0f}%",
                     f"< {100 * GOAL_PPO_ENV_SHARE:.0f}%: {verdict(share < GOAL_PPO_ENV_SHARE)}"))
        if "ppo_env_share_kernel_only" in r:
            rows.append(("the kernel's part of that env time (`Batch.step`)",
                         f"{100 * r['ppo_kernel_s'] / r['ppo_env_s']:.0f}%",
                         f"the env share if the rest of the env cost nothing: "
                         f"{100 * r['ppo_env_share_kernel_only']:.0f}%"))
    if "first_use_cold_s" in r:
        cold = r["first_use_cold_s"]
        message = "a message printed" if r.get("first_use_message_printed") else "**no message**"
        rows.append((f"first use, `import` to the first {env} step, empty / warm numba cache",
                     f"{cold:.0f} s / {r['first_use_warm_s']:.1f} s",
                     f"≤ {GOAL_FIRST_USE_S:g} s with a message: {verdict(cold <= GOAL_FIRST_USE_S)} ({message})"))
    rss_keys = [k for k in r if k.startswith("rss_mb_after_")]
    if len(rss_keys) == 2:
        small, large = (r[k] for k in rss_keys)
        label = " / ".join(k[len("rss_mb_after_"):-len("_steps")].replace("1e", "10^") for k in rss_keys)
        label = label.replace("10^4", "10⁴").replace("10^5", "10⁵").replace("10^6", "10⁶")
        rows.append((f"peak RSS after {label} env steps", f"{small:.1f} / {large:.1f} MB",
                     f"no growth (≤ 1%): {verdict(large <= 1.01 * small)}"))
    return rows


def _best_time(fn, repeats: int, number: int) -> float:
    """Best (minimum) seconds per call over ``repeats`` runs of ``number`` calls."""
    fn()
    best = math.inf
    for _ in range(repeats):
        t0 = time.perf_counter()
        for _ in range(number):
            fn()
        best = min(best, (time.perf_counter() - t0) / number)
    return best


def kernel_batch(components: np.ndarray, *, n_hulls: int = 1, control_hz: float = 20.0,
                 bottom_pressure: bool = True, integrator: str = "rk4") -> tuple:
    """The benchmark's kernel batch: the 10 m boat at 30 kn, 40 strips, in a sea of ``components``;
    returns (batch, strip-stages per step)."""
    from .actuators import patrol_10m_actuators
    from .equilibrium import default_substep
    from .hull import patrol_10m
    from .layout import INTEGRATORS

    hull = patrol_10m()
    act = patrol_10m_actuators()
    n_strips = 40
    speed = 15.4
    eq = calm_water_equilibrium(hull, speed, actuators=act, throttle=0.75, n_strips=n_strips)
    dt = 1.0 / control_hz
    n_sub = max(1, math.ceil(dt / default_substep(hull, n_strips, speed)))
    packed = pack(hull, actuators=act, n_strips=n_strips, bottom_pressure=bottom_pressure, integrator=integrator)
    batch = Batch([packed] * n_hulls, dt=dt, n_substeps=n_sub, max_components=max(len(components), 1))
    for i in range(n_hulls):
        batch.states[i] = eq.state
        batch.commands[i] = (0.75, 0.0, 0.0)
        batch.set_waves(i, components)
    stages = 4 if integrator == INTEGRATORS[0] else 3
    return batch, n_sub * stages * (n_strips + 1) * n_hulls


def model_scale_real_time_factor(seconds: float = 20.0) -> float:
    """Simulated seconds per wall-clock second: Fridsma 20° model, V/√L = 4, regular waves λ/L = 2."""
    from .equilibrium import default_substep
    from .seaway import RegularWave
    from .validation import fridsma_case

    hull, speed, height, _ = fridsma_case()
    wave = RegularWave(height, 2.0 * hull.length_m)
    eq = calm_water_equilibrium(hull, speed)
    h = default_substep(hull, 40, speed, 0.389)
    n_sub = 50
    batch = Batch([pack(hull, towed_speed_mps=speed)], dt=h * n_sub, n_substeps=n_sub)
    batch.states[0] = eq.state
    batch.set_waves(0, wave.components())
    batch.step()
    n = int(seconds / batch.dt)
    t0 = time.perf_counter()
    for _ in range(n):
        batch.step()
    return n * batch.dt / (time.perf_counter() - t0)


CONVERGENCE_METRICS = ("a1_10_bow_g", "a1_10_cg_g", "significant_heave_m", "significant_pitch_deg")
CONVERGENCE_SEAS = ((1.0, 5.0), (2.0, 7.0))  # JONSWAP (Hs m, T_p s): a middle sea of the env's range and its top


CONVERGENCE_SPEED_MPS = 15.4  # the 10 m boat towed at 30 kn
CONVERGENCE_REFERENCE_STRIPS = 80


def _convergence_run(hs: float, tp: float, n_strips: int, substep_s: float, integrator: str, duration_s: float,
                     seed: int) -> dict:
    from .hull import patrol_10m
    from .seaway import IrregularSea
    from .simulation import irregular_sea_statistics

    # towed: the empirical added resistance would change the tow force alone; off, as in the records
    return irregular_sea_statistics(patrol_10m(), CONVERGENCE_SPEED_MPS, IrregularSea("jonswap", hs, tp),
                                    duration_s=duration_s, seed=seed, n_strips=n_strips, substep_s=substep_s,
                                    integrator=integrator, added_resistance="none")


@functools.lru_cache(maxsize=8)
def _convergence_reference(hs: float, tp: float, duration_s: float, seed: int) -> dict:
    """The 80-strip RK4 run at Courant 0.125 (deterministic: computed once per process for every
    integrator's rows, the bench's RK4 and RK3 rows alike)."""
    from .hull import patrol_10m

    substep = 0.125 * patrol_10m().length_m / CONVERGENCE_REFERENCE_STRIPS / CONVERGENCE_SPEED_MPS
    return _convergence_run(hs, tp, CONVERGENCE_REFERENCE_STRIPS, substep, "rk4", duration_s, seed)


def discretisation_convergence(cases=(30, 20, 15), *, seas=CONVERGENCE_SEAS, duration_s: float = 200.0,
                               seed: int = 0, integrator: str = "rk4") -> list[dict]:
    """Irregular-sea statistics of the 10 m boat towed at 30 kn in JONSWAP seas against an 80-strip RK4
    reference at Courant 0.125, for strip counts at the env's substep (its control step over its
    substeps: the newest id's defaults, ``config_for_version(LATEST_VERSION)``). Per sea and strip
    count: the Courant number, the relative differences (%) of the bow and CG A1/10 and the significant
    heave and pitch, and the largest of them. What fewer strips would cost in accuracy, measured (the
    issue's criterion: within 1%). ``integrator`` is the method of the rows under test (the reference is
    RK4's); each row also records the env's own (``env_integrator``)."""
    from .envs.config import LATEST_VERSION, config_for_version
    from .hull import patrol_10m

    length = patrol_10m().length_m
    speed = CONVERGENCE_SPEED_MPS
    config = config_for_version(LATEST_VERSION)
    substep = config.dt / config.n_substeps
    rows = []
    for hs, tp in seas:
        reference = _convergence_reference(hs, tp, duration_s, seed)
        for n_strips in cases:
            stats = _convergence_run(hs, tp, n_strips, substep, integrator, duration_s, seed)
            diffs = {k: 100.0 * (stats[k] / reference[k] - 1.0) for k in CONVERGENCE_METRICS}
            rows.append({"hs_m": hs, "tp_s": tp, "strips": n_strips, "substep_s": substep, "integrator": integrator,
                         "courant": substep * speed / (length / n_strips), "env_strips": config.n_strips,
                         "env_integrator": config.integrator,
                         **{f"{k}_percent": v for k, v in diffs.items()},
                         "max_abs_percent": max(abs(v) for v in diffs.values()),
                         **{f"reference_{k}": reference[k] for k in CONVERGENCE_METRICS}})
    return rows


def model_convergence(model: str, duration_s: float = 200.0) -> list[dict]:
    """The convergence rows ``planing-env validate`` records for a model version: the env's strip count at
    its substep with the model's integrator (RK3 in v2) against the 80-strip, Courant-0.125 reference
    (:func:`discretisation_convergence`; the issue's criterion: within 1%)."""
    from .envs.config import LATEST_VERSION, config_for_version
    from .models import model_version

    return discretisation_convergence((config_for_version(LATEST_VERSION).n_strips,), duration_s=duration_s,
                                      integrator=model_version(model).integrator)


class _TimedCalls:
    """Replaces ``owner.name`` by a wrapper that adds up the calls and the seconds spent in them."""

    def __init__(self, owner, name: str):
        self.seconds = 0.0
        self.calls = 0
        inner = getattr(owner, name)

        def timed(*args, **kwargs):
            t0 = time.perf_counter()
            try:
                return inner(*args, **kwargs)
            finally:
                self.seconds += time.perf_counter() - t0
                self.calls += 1

        setattr(owner, name, timed)


def ppo_env_share(rollouts: int = 2) -> dict:
    """Wall time of a short SB3 PPO run on the bench's env id with its shipped hyperparameters
    (``agents/hyperparams/ppo.yml``: its n_envs, n_steps, batch size, epochs, network and VecNormalize;
    PyTorch on one thread, as ``planing-env train`` runs it) on the native batched env, and the env's
    share of it."""
    import torch
    from stable_baselines3 import PPO
    from stable_baselines3.common.vec_env import VecNormalize

    from .agents.train import load_hyperparams, split_hyperparams
    from .envs.bench import ENV_ID
    from .envs.config import config_for_id
    from .envs.sb3 import PlaningHullSB3VecEnv

    setup = split_hyperparams(load_hyperparams("ppo", ENV_ID))
    n_envs, hp = setup.n_envs, setup.model_kwargs
    venv = PlaningHullSB3VecEnv(num_envs=n_envs, config=config_for_id(ENV_ID))
    in_env = _TimedCalls(venv, "step_wait")
    # The kernel's part of it (a fleet of 16 or more hulls calls Batch.step; a smaller one steps in one
    # fused call, which this cannot split): the floor of the env share if the env's Python cost nothing.
    in_kernel = _TimedCalls(venv.fleet.batch, "step")
    normalize = setup.normalize
    wrapped = venv if normalize is False else VecNormalize(venv, gamma=hp.get("gamma", 0.99), **normalize)
    threads = torch.get_num_threads()
    torch.set_num_threads(1)
    try:
        model = PPO(setup.policy, wrapped, seed=0, device="cpu", verbose=0, **hp)
        t0 = time.perf_counter()
        model.learn(total_timesteps=rollouts * n_envs * int(hp["n_steps"]))
        wall = time.perf_counter() - t0
    finally:
        torch.set_num_threads(threads)
    env_s = in_env.seconds
    out = {"ppo_env_id": ENV_ID, "ppo_wall_s": wall, "ppo_env_s": env_s, "ppo_env_share": env_s / wall,
           "ppo_n_envs": n_envs}
    if in_kernel.calls:
        out["ppo_kernel_s"] = in_kernel.seconds
        out["ppo_kernel_share"] = in_kernel.seconds / wall
        # With an env that cost only its kernel, the run would be shorter by the rest of the env's time.
        out["ppo_env_share_kernel_only"] = in_kernel.seconds / (wall - env_s + in_kernel.seconds)
    return out


def run_benchmark(*, quick: bool = False, include_env: bool = True) -> BenchmarkResult:
    from .envs.bench import ENV_ID, REGULAR_ENV_ID
    from .envs.config import config_for_id
    from .seaway import IrregularSea, RegularWave

    res = BenchmarkResult()
    # The ids the env rows measure and whose discretisation the convergence rows hold to the criterion.
    env_config = config_for_id(ENV_ID)
    res.rows.update({"env_id": ENV_ID, "regular_env_id": REGULAR_ENV_ID, "env_integrator": env_config.integrator})
    repeats = 3 if quick else 7
    number = 100 if quick else 500
    regular = RegularWave(0.5, 30.0).components()
    irregular = IrregularSea("jonswap", 1.0, 5.0).components(np.random.default_rng(0))
    calm = np.zeros((0, 4))
    # The kernel rows are ratios of each other: the seas, and the irregular step with and without the
    # bottom-pressure bookkeeping (goal: at most 10%), measured round by round, interleaved, so that the
    # machine's load (which moves its speed by 2× within a minute here) falls on all of them alike.
    cases = {"calm": kernel_batch(calm), "regular": kernel_batch(regular), "irregular": kernel_batch(irregular),
             "irregular_without_pressure": kernel_batch(irregular, bottom_pressure=False),
             "irregular_rk3": kernel_batch(irregular, integrator="rk3")}
    best = dict.fromkeys(cases, math.inf)
    for _ in range(repeats):
        for name, (batch, _) in cases.items():
            best[name] = min(best[name], _best_time(batch.step, 1, number))
    for name in ("calm", "regular", "irregular"):
        res.rows[f"kernel_step_us_{name}"] = best[name] * 1e6
        res.rows[f"ns_per_strip_stage_{name}"] = best[name] / cases[name][1] * 1e9
    res.rows["irregular_over_regular"] = best["irregular"] / best["regular"]
    res.rows["bottom_pressure_cost_percent"] = 100.0 * (best["irregular"] / best["irregular_without_pressure"] - 1.0)
    res.rows["kernel_step_us_irregular_rk3"] = best["irregular_rk3"] * 1e6
    res.rows["rk3_over_rk4_irregular"] = best["irregular_rk3"] / best["irregular"]
    failed = [name for name, (b, _) in cases.items() if not np.all(b.status == 0)]
    if failed:  # a stopped hull's steps cost nothing: those rows would flatter the kernel
        res.notes.append(f"kernel rows: the hull stopped (status) during {', '.join(failed)}")
    batch = cases["irregular"][0]
    res.rows["substeps_per_control_step"] = batch.n_substeps
    res.rows["kernel_strips"] = batch.nodes.shape[2] - 1
    res.rows["irregular_components"] = len(irregular)
    res.rows["repeats"] = repeats
    res.rows["real_time_factor_model_scale"] = model_scale_real_time_factor(5.0 if quick else 20.0)
    seas = CONVERGENCE_SEAS[:1] if quick else CONVERGENCE_SEAS
    # RK4 (the -v0/-v1 ids') at the env's strip count and fewer, and RK3 (-v2's) at the env's, against one
    # 80-strip RK4 reference per sea (computed once).
    res.rows["convergence"] = discretisation_convergence(seas=seas, integrator="rk4")
    res.rows["convergence"] += discretisation_convergence((env_config.n_strips,), seas=seas, integrator="rk3")
    res.notes.append(
        "10 m boat (patrol-10m), 30 kn, 40 strips, 20 Hz control; regular: H = 0.5 m, λ = 30 m; irregular: "
        f"JONSWAP Hs = 1 m, Tp = 5 s, {len(irregular)} components. Best of {repeats} × {number} steps."
    )
    if include_env:
        from .envs.bench import env_benchmark

        res.rows.update(env_benchmark(quick=quick))
        try:
            res.rows.update(ppo_env_share(1 if quick else 2))
        except ImportError:
            res.notes.append("PPO env share: stable-baselines3 not installed (the agents extra)")
    return res


def main() -> None:  # pragma: no cover
    print(run_benchmark().text())


if __name__ == "__main__":  # pragma: no cover
    main()
