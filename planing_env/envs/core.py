"""The fleet: N hulls under one configuration, the one body of logic behind every environment face.

The single env is a fleet of one, the native vector env a fleet of N, the SB3 adapter the same fleet
with same-step autoreset. Per step, Python validates the actions and calls three compiled functions —
the physics kernel (:func:`planing_env.kernel.advance`), the comfort signals
(:func:`planing_env.envs.signals.process_step`) and :func:`_post_step` (observation, reward terms,
termination) — so the faces cannot drift apart and a step costs little beyond the physics. A serial
fleet makes the three in one compiled call (:func:`_serial_step`).
"""

from __future__ import annotations

import copy
import math
from collections import namedtuple
from dataclasses import replace

import numpy as np

from .. import validity
from .._compile import entry_point, jit, jit_noalloc, jit_ordered
from ..added_resistance import model_table
from ..equilibrium import Equilibrium, equilibrium_at_speed
from ..impacts import impact_lowpass_sos
from ..kernel import Batch, advance
from ..layout import (
    CH_PRESSURE,
    D_DECK_IMMERSION,
    S_PITCH,
    S_Q,
    S_U,
    S_W,
    S_X,
    S_Z,
    STATUS_OK,
    PackedHull,
    pack,
    write_added_resistance,
)
from ..seaway import IrregularSea, RegularWave
from ..units import GRAVITY
from ..weighting import weighting_sos
from . import outcome
from . import signals as sig
from .actions import N_ACTION, action_of_commands, commands_from_action, make_action_map
from .config import REWARD_TERM_TABLE, PlaningEnvConfig, episode_overrides
from .fleet_arrays import (
    BATCH_ROW_ARRAYS,
    FLEET_ROW_ARRAYS,
    allocate,
    batch_arrays,
    copy_row_arrays,
    fleet_arrays,
    kernel_arrays,
    reset_row,
    signal_arrays,
)
from .observation import (
    G_HISTORY,
    HISTORY_CHANNELS,
    N_NOISE,
    noise_sigmas,
    observation_bounds,
    observation_layout,
    write_channels,
)
from .outcome import END_NONE, N_INFO, N_TERMS, end_row, info_row, raw_terms_row, reward_row

StepParams = namedtuple(
    "StepParams",
    "weights clips signs max_pitch min_speed nose_dive_depth stem_xi obs_low obs_high obs_base obs_size obs_noise "
    "obs_params max_steps worst_reward fixed_penalty use_fixed_penalty count_step",
)

STATUS_HOLD = -1  # a row the kernel must not advance this call

# Per-episode overrides must keep the fleet's array shapes.
EPISODE_FIELDS = {
    "hull",
    "sea",
    "spectrum",
    "hs_range_m",
    "tp_range_s",
    "gamma",
    "wave_height_range_m",
    "wavelength_range_m",
    "initial_speed_range_mps",
    "target_speed_mps",
    "perturbation_scale",
}


@jit_noalloc
def _store_actions(new, actions, prev_actions):
    """prev ← actions, actions ← clip(new, −1, 1); False (and nothing stored) if ``new`` holds NaN or inf."""
    for i in range(new.shape[0]):
        for j in range(N_ACTION):
            if not math.isfinite(new[i, j]):
                return False
    for i in range(new.shape[0]):
        for j in range(N_ACTION):
            prev_actions[i, j] = actions[i, j]
            actions[i, j] = min(max(new[i, j], -1.0), 1.0)
    return True


@jit_noalloc
def _pre_step(actions, rows, act_action, act_low, act_span, commands):
    """The kernel's commands of the hulls in ``rows`` from their normalised actions
    (:func:`planing_env.envs.actions.commands_from_action`, one command per actuator of the table)."""
    for r in range(rows.shape[0]):
        commands_from_action(actions, rows[r], act_action, act_low, act_span, commands)


@jit(inline="always")
def _observe_row(i, k, f, p):
    """Observation of hull i: every channel of the observation table through its writer (the sensors'
    noise included), then saturated at its bounds."""
    write_channels(i, k, f, p)
    obs = f.obs
    for j in range(obs.shape[1]):  # sensors saturate at their range; a failed state reads 0
        v = obs[i, j]
        obs[i, j] = min(max(v, p.obs_low[j]), p.obs_high[j]) if math.isfinite(v) else 0.0


# Without reassociation: the reward is the terms' sum in table order, the same to the last bit in every build.
@jit_ordered(refcounts=False)
def _post_step(rows, k, f, p):
    """After a kernel step, for each hull in ``rows``: the step count and speed sum (with
    ``p.count_step``), the step's largest bottom pressure, the observation, the reward terms and the end
    reason, and the values of its info dict. ``k``, ``f``, ``p``: :data:`KernelArrays`, :data:`FleetArrays`,
    :data:`StepParams`."""
    for r in range(rows.shape[0]):
        i = rows[r]
        if p.count_step:
            f.steps[i] += 1
            f.speed_sum[i] += k.states[i, S_U]
        p_step = 0.0
        for j in range(k.samples.shape[1]):
            p_step = max(p_step, k.samples[i, j, CH_PRESSURE])
        f.pressure[i] = p_step
        if p.count_step and p_step > 0.0:  # the episode's per-step pressure peaks, for its A1/10
            slot = min(f.n_pressure[i], f.pressure_peaks.shape[1] - 1)
            f.pressure_peaks[i, slot] = p_step
            f.n_pressure[i] = slot + 1
        _observe_row(i, k, f, p)
        raw_terms_row(i, k, f)
        reward_row(i, f, p)
        end_row(i, k, f, p)
        info_row(i, k, f)


# (with reference counts: numba compiles a callee that does not choose with its caller's, and the kernel's
# entry point allocates a thread's private copies)
@jit
def _serial_step(rows, am, k, kb, dt, n_sub, isolate, sg, gravity, dt_sample, running_alpha, threshold_g, f, p):
    """One control step of the hulls in ``rows`` in one call: the commands, the serial kernel, the signals
    and :func:`_post_step`, each the function the separate calls run (the same numbers to the last bit);
    what a step of few hulls saves is the crossings from Python and their argument unboxing. ``isolate`` is
    False, passed in: a literal False would make numba compile a second build of the kernel for it."""
    _pre_step(f.actions, rows, am.action, am.low, am.span, kb.commands)
    advance(k.states, kb.commands, k.times, kb.params, kb.nodes, k.waves, k.n_waves, dt, n_sub, k.samples,
                k.diag, k.status, kb.wave_state, kb.work, isolate)
    sig.process_step(k.samples, rows, gravity, dt_sample, running_alpha, sg.sos_wk, sg.state_wk, sg.sos_wf,
                     sg.state_wf, sg.sos_lp, sg.state_lp, sg.excursion, threshold_g, sg.peaks, sg.n_peaks, sg.acc,
                     f.sig_out)
    _post_step(rows, k, f, p)


class Fleet:
    """N hulls, their seas, signal filters and episode bookkeeping (see the module docstring)."""

    def __init__(self, config: PlaningEnvConfig, n: int):
        if not isinstance(config, PlaningEnvConfig):
            raise ValueError(f"config must be a PlaningEnvConfig, got {type(config).__name__}")
        if not (isinstance(n, (int, np.integer)) and 1 <= n <= 100_000):
            raise ValueError(f"num_envs = {n!r} is outside the valid range [1, 100000]")
        self.config = config
        self.n = int(n)
        self.dt = config.dt
        self.n_sub = config.n_substeps
        self.fs = self.n_sub / self.dt
        if self.fs < 200.0:
            raise ValueError(
                f"substeps = {self.n_sub} at {config.control_hz:g} Hz gives a physics rate of {self.fs:g} Hz; the "
                "ISO 2631 weighting needs at least 200 Hz (raise substeps)"
            )
        self.actuators = replace(config.actuators, trim_device=config.trim_device)
        self._equilibria: dict = {}
        packed = self._pack(config)
        self._nominal = packed
        k = max(config.n_components, 1)
        self.batch = Batch([packed] * self.n, dt=self.dt, n_substeps=self.n_sub, max_components=k,
                               parallel=config.parallel_kernel)
        self.max_steps = config.max_episode_steps
        self.obs_low, self.obs_high = observation_bounds(config)
        self.obs_dim = self.obs_low.shape[0]
        self.n_sea_obs = 2 if config.observe_sea_state else 0
        self.stem_xi = config.hull.length_m - config.hull.lcg_m
        self.weights = np.array([getattr(config.reward, t.name) for t in REWARD_TERM_TABLE])
        self.clips = np.array([t.clip for t in REWARD_TERM_TABLE])
        self.signs = np.array([t.sign for t in REWARD_TERM_TABLE])
        self.worst_reward = config.termination_step_reward
        self.fixed_penalty = 0.0 if config.termination_penalty is None else float(config.termination_penalty)
        self.use_fixed_penalty = config.termination_penalty is not None
        # Filters at the physics rate: the ISO weightings and the causal impact low-pass.
        # Prewarped: at the 200 Hz physics rate it halves Wk's error at 16 Hz (−1.6% → −0.6%).
        self.sos_wk = weighting_sos("Wk", self.fs, prewarp=True)
        self.sos_wf = weighting_sos("Wf", self.fs, prewarp=True)
        lp = min(config.impact_lowpass_hz, 0.45 * self.fs)
        self.sos_lp = impact_lowpass_sos(lp, self.fs, causal=True)
        self.running_alpha = sig.running_alpha(1.0 / self.fs)
        # Observation history: the last history_s of the channels at the control rate, newest first.
        self.history_stride = int(round(config.control_hz / config.history_hz))
        self.history_n = config.history_samples
        obs_layout = observation_layout(config)
        self.history_start = int(obs_layout["obs_base"][G_HISTORY])
        self.history_stop = self.history_start + int(obs_layout["obs_size"][G_HISTORY])
        self.noise_sigma = noise_sigmas(config)
        self._noisy = bool(self.noise_sigma.any())  # fixed with the config: not asked again each step
        # Every per-hull array (envs.fleet_arrays.FLEET_ARRAYS).
        allocate(self, self.n, {
            "n_sos_wk": self.sos_wk.shape[0], "n_sos_wf": self.sos_wf.shape[0], "n_sos_lp": self.sos_lp.shape[0],
            "n_locations": sig.N_LOCATIONS, "n_accumulators": sig.N_ACCUMULATORS, "n_outputs": sig.N_OUTPUTS,
            "n_action": N_ACTION, "n_noise": N_NOISE, "n_sea_obs": self.n_sea_obs, "obs_dim": self.obs_dim,
            "n_history": len(HISTORY_CHANNELS), "history_len": self.history_n * self.history_stride,
            "n_terms": N_TERMS, "max_steps": self.max_steps, "n_info": N_INFO})
        self.target_speed[:] = config.target_speed_mps
        self.episode_info: list[dict] = [{} for _ in range(self.n)]
        self.rngs: list[np.random.Generator] = [np.random.default_rng() for _ in range(self.n)]
        self.all_rows = np.arange(self.n, dtype=np.int64)
        self._action_map = make_action_map(self.actuators, config.hull, self.actuators.trim_device)
        b = self.batch
        self._kernel_arrays = kernel_arrays(b)
        self._fleet_arrays = fleet_arrays(self)
        common = dict(weights=self.weights, clips=self.clips, signs=self.signs, stem_xi=float(self.stem_xi),
                      obs_low=self.obs_low.astype(np.float64), obs_high=self.obs_high.astype(np.float64),
                      worst_reward=float(self.worst_reward), fixed_penalty=self.fixed_penalty,
                      use_fixed_penalty=self.use_fixed_penalty, **obs_layout)
        self._step_params = StepParams(max_pitch=float(config.max_pitch_rad), min_speed=float(config.min_speed_mps),
                                       nose_dive_depth=float(config.nose_dive_depth_m), max_steps=int(self.max_steps),
                                       count_step=True, **common)
        # A fresh reset: no termination, no counting (the limits out of reach).
        self._reset_params = StepParams(max_pitch=1e9, min_speed=-1e9, nose_dive_depth=1e9,
                                        max_steps=int(self.max_steps) + 1, count_step=False, **common)
        self._batch_arrays = batch_arrays(b)
        self._signal_arrays = signal_arrays(self)
        self._bind_post_step()

    # Every per-hull array of the fleet and of its kernel batch: what copy_rows copies.
    BATCH_ROW_ARRAYS = BATCH_ROW_ARRAYS
    FLEET_ROW_ARRAYS = FLEET_ROW_ARRAYS

    def copy_rows(self, source: Fleet, i: int, rows=None) -> None:
        """Make hulls ``rows`` (all by default) exact copies of hull ``i`` of ``source``: kernel state,
        sea, filters, peaks, episode bookkeeping and noise generator, so that equal actions give
        bit-identical steps (a planner's copies of the real boat). ``source`` needs this fleet's
        configuration (strips, substeps, wave components, observation)."""
        rows = self.all_rows if rows is None else np.asarray(rows, dtype=np.int64)
        copy_row_arrays(self, source, i, rows)
        generator = source.rngs[i]
        state = generator.bit_generator.state if generator is not None else None
        for j in rows:
            self.episode_info[j] = dict(source.episode_info[i])
            # The generator's state copied into the row's own generator of the same kind: the same draws as
            # a deep copy, without one (a deep copy per row was ~12 ms of a planner label's ~70).
            mine = self.rngs[j]
            if state is not None and mine is not None and mine is not generator and (
                    type(mine.bit_generator) is type(generator.bit_generator)):
                mine.bit_generator.state = state
            else:
                self.rngs[j] = copy.deepcopy(generator)

    # ------------------------------------------------------------------------------------------
    def _pack(self, cfg: PlaningEnvConfig) -> PackedHull:
        return pack(cfg.hull, cfg.coefficients, self.actuators, n_strips=cfg.n_strips, wave_ramp_s=cfg.wave_ramp_s,
                    integrator=cfg.integrator)

    def equilibrium(self, cfg: PlaningEnvConfig, speed: float) -> Equilibrium:
        """Calm-water free-running equilibrium at a speed, from a per-hull table of nearby solutions."""
        key = (cfg.hull, cfg.coefficients, self.actuators)
        table = self._equilibria.get(key)
        if table is None:
            lo, hi = cfg.initial_speed_range_mps
            grid = np.linspace(lo, hi, 5)
            table = {}
            prev = None
            for u in grid:
                eq = equilibrium_at_speed(cfg.hull, self.actuators, float(u), coefficients=cfg.coefficients,
                                              n_strips=cfg.n_strips, initial_state=prev)
                table[float(u)] = eq
                prev = eq.state
            self._equilibria[key] = table
        nearest = min(table, key=lambda u: abs(u - speed))
        if abs(nearest - speed) < 1e-12:
            return table[nearest]
        return equilibrium_at_speed(cfg.hull, self.actuators, speed, coefficients=cfg.coefficients,
                                        n_strips=cfg.n_strips, initial_state=table[nearest].state)

    def reset_rows(self, rows, options: dict | None = None) -> None:
        """Start a new episode for each hull index in ``rows`` (each drawing from its own generator)."""
        for i in rows:
            self._reset_one(int(i), options)
        rows = np.asarray(rows, dtype=np.int64)
        self._observe(rows)

    def _reset_one(self, i: int, options: dict | None) -> None:
        base = self.config
        if options:
            bad = sorted(set(options) - EPISODE_FIELDS - {"hs_m", "tp_s", "wave_height_m", "wavelength_m",
                                                          "initial_speed_mps", "sea_seed", "reset_mask"})
            if bad:
                raise ValueError(
                    f"reset option(s) {bad} cannot change per episode; per-episode options: "
                    f"{sorted(EPISODE_FIELDS)} and the exact values hs_m, tp_s, wave_height_m, wavelength_m, "
                    "initial_speed_mps, sea_seed"
                )
            options = {k: v for k, v in options.items() if k != "reset_mask"}
        cfg, exact = episode_overrides(base, options)
        rng = self.rngs[i]
        b = self.batch
        # Hull for this episode (randomised from the stored nominal, never from the last episode).
        changed = cfg.hull is not base.hull or cfg.coefficients is not base.coefficients
        packed = self._pack(cfg) if changed else self._nominal
        b.params[i] = packed.params
        b.nodes[i] = packed.nodes
        # Initial speed and sea.
        lo, hi = cfg.initial_speed_range_mps
        speed = float(exact.get("initial_speed_mps", rng.uniform(lo, hi)))
        if not (cfg.min_speed_mps < speed <= cfg.max_speed_mps):
            raise ValueError(f"initial_speed_mps = {speed:g} is outside ({cfg.min_speed_mps:g}, {cfg.max_speed_mps:g}]")
        sea_info: dict = {"sea": cfg.sea}
        if cfg.sea == "irregular":
            hs = float(exact.get("hs_m", rng.uniform(*cfg.hs_range_m)))
            tp = float(exact.get("tp_s", rng.uniform(*cfg.tp_range_s)))
            sea_seed = int(exact.get("sea_seed", rng.integers(0, 2**63 - 1)))
            sea = IrregularSea(cfg.spectrum, hs, tp, gamma=cfg.gamma if cfg.spectrum == "jonswap" else None,
                               n_components=base.n_components)
            validity.check_irregular_sea(cfg.hull, cfg.n_strips, sea)  # an exact hs_m or tp_s
            comps = sea.components(np.random.default_rng(sea_seed))
            sea_info.update(hs_m=hs, tp_s=tp, spectrum=cfg.spectrum, sea_seed=sea_seed)
            descriptors = (hs, tp)
        elif cfg.sea == "regular":
            height = float(exact.get("wave_height_m", rng.uniform(*cfg.wave_height_range_m)))
            length = float(exact.get("wavelength_m", rng.uniform(*cfg.wavelength_range_m)))
            phase = float(rng.uniform(0.0, 2.0 * math.pi))
            validity.check_regular_wave(cfg.hull, cfg.n_strips, height, length)  # an exact height or length
            comps = RegularWave(height, length, phase).components()
            sea_info.update(wave_height_m=height, wavelength_m=length, phase_rad=phase)
            descriptors = (height, length)
        else:
            comps = np.zeros((0, 4))
            descriptors = (0.0, 0.0)
        if cfg.added_resistance is not None:
            # The empirical added resistance (opt-in): this episode's table, for its hull and Hs.
            table = model_table(cfg.added_resistance, cfg.hull, hs) if cfg.sea == "irregular" else None
            write_added_resistance(b.params[i], table)
            sea_info["added_resistance"] = cfg.added_resistance
        eq = self.equilibrium(cfg, speed)
        state = np.array(eq.state)
        scale = cfg.perturbation_scale
        if scale > 0.0:
            sigma = np.array([0.01, math.radians(0.3), 0.05, math.radians(0.5)]) * scale
            kick = np.clip(rng.standard_normal(4), -3.0, 3.0) * sigma
            state[S_Z] += kick[0]
            state[S_PITCH] += kick[1]
            state[S_W] += kick[2]
            state[S_Q] += kick[3]
        b.states[i] = state
        b.times[i] = 0.0
        b.status[i] = STATUS_OK
        b.set_waves(i, comps)
        b.samples[i] = 0.0
        b.diag[i] = 0.0
        b.diag[i, D_DECK_IMMERSION] = -1.0
        # Every per-hull array at its reset value, then this episode's own: the actions that hold the
        # equilibrium (throttle at eq.throttle, every other actuator at its command) and their commands.
        reset_row(self, i)
        held = action_of_commands(eq.command, self._action_map)
        self.actions[i] = held
        self.prev_actions[i] = held
        _pre_step(self.actions, np.array([i], dtype=np.int64), *self._action_map, b.commands)
        self.target_speed[i] = cfg.target_speed_mps
        if self.n_sea_obs:
            self.sea_obs[i] = descriptors
        self.x_start[i] = state[S_X]
        sea_info.update(initial_speed_mps=speed, equilibrium_throttle=eq.throttle,
                        equilibrium_trim_deg=eq.trim_deg)
        self.episode_info[i] = sea_info

    def _draw_noise(self, rows) -> None:
        if not self._noisy:
            return
        for i in rows:
            self.noise[i] = self.rngs[i].standard_normal(N_NOISE) * self.noise_sigma

    def _observe(self, rows) -> None:
        """Observation of freshly reset rows (no step yet: accelerations 0)."""
        self._draw_noise(rows)
        keep = self.sig_out[rows].copy()
        self.sig_out[rows] = 0.0
        self._finish_rows(rows, self._reset_params)
        self.sig_out[rows] = keep
        self.terms[rows] = 0.0
        self.reward[rows] = 0.0
        self.ended[rows] = END_NONE
        if self.history_n:
            # Before the first step the history holds the starting values.
            self.history[rows] = self.obs[rows][:, HISTORY_CHANNELS][:, :, None]
            self._observe_history(rows)

    def _observe_history(self, rows) -> None:
        """Write the history into the observation: every stride-th past control step, newest first."""
        past = self.history[rows][:, :, self.history_stride - 1::self.history_stride]
        self.obs[rows, self.history_start : self.history_stop] = past.reshape(len(rows), -1)

    def __getstate__(self):
        state = self.__dict__.copy()
        state.pop("_post_step_compiled")  # machine code does not pickle; bound again on load
        state["_serial_step_compiled"] = None
        return state

    def __setstate__(self, state):
        self.__dict__.update(state)
        self._bind_post_step()

    def _bind_post_step(self) -> None:
        # Bound once: a dispatched call would type the ~40 arrays of these tuples at every step.
        self._post_step_compiled = entry_point(_post_step, self.all_rows, self._kernel_arrays, self._fleet_arrays,
                                               self._step_params)
        b = self.batch
        self._serial_step_rest = (self._action_map, self._kernel_arrays, self._batch_arrays, b.dt, b.n_substeps,
                                  False, self._signal_arrays, GRAVITY, 1.0 / self.fs, self.running_alpha,
                                  float(self.config.slam_threshold_g), self._fleet_arrays, self._step_params)
        self._serial_step_compiled = None  # bound on a serial fleet's first step (a threaded one never needs it)

    def _finish_rows(self, rows: np.ndarray, params) -> None:
        """:func:`_post_step` on the fleet's arrays, through the bound entry point when ``rows`` has the
        type it was bound for (a 1-D C-contiguous int64 array)."""
        if rows.dtype == np.int64 and rows.ndim == 1 and rows.flags.c_contiguous:
            self._post_step_compiled(rows, self._kernel_arrays, self._fleet_arrays, params)
        else:
            _post_step(rows, self._kernel_arrays, self._fleet_arrays, params)

    # ------------------------------------------------------------------------------------------
    def set_actions(self, actions) -> None:
        """Validate and store the (N, N_ACTION) normalised actions; NaN or inf raises ValueError."""
        a = np.asarray(actions, dtype=np.float64)
        if a.shape != (self.n, N_ACTION):
            a = a.reshape(self.n, N_ACTION) if a.size == N_ACTION * self.n else a
            if a.shape != (self.n, N_ACTION):
                raise ValueError(f"action must have shape ({self.n}, {N_ACTION}) (or ({N_ACTION},) for one env), "
                                 f"got {np.shape(actions)}")
        if not _store_actions(a, self.actions, self.prev_actions):
            raise ValueError(f"action must be finite, got {actions!r}")

    def step_rows(self, rows: np.ndarray) -> None:
        """Advance the hulls in ``rows`` by one control step with the stored actions.

        A serial kernel makes the step in one compiled call (:func:`_serial_step`), a threaded one in
        three (its thread choice times the kernel alone): the same functions, the same numbers. The noise
        is drawn first: nothing else of the step draws from the hulls' generators."""
        b = self.batch
        self._draw_noise(rows)
        if self.history_n:
            # The observation before this step enters the history (after _post_step, obs is the new one).
            previous = self.obs[rows][:, HISTORY_CHANNELS]
        partial = rows.shape[0] != self.n
        if partial:
            hold = np.ones(self.n, dtype=bool)
            hold[rows] = False
            saved = b.status[hold].copy()
            b.status[hold] = STATUS_HOLD
        if b.thread_choice is None and not b.parallel and rows.dtype == np.int64 and rows.flags.c_contiguous:
            if self._serial_step_compiled is None:
                self._serial_step_compiled = entry_point(_serial_step, self.all_rows, *self._serial_step_rest)
            self._serial_step_compiled(rows, *self._serial_step_rest)
            b.calls += 1
        else:
            _pre_step(self.actions, rows, *self._action_map, b.commands)
            b.step()
            sig.process_step(b.samples, rows, GRAVITY, 1.0 / self.fs, self.running_alpha, self.sos_wk,
                             self.state_wk, self.sos_wf, self.state_wf, self.sos_lp, self.state_lp, self.excursion,
                             self.config.slam_threshold_g, self.peaks, self.n_peaks, self.acc, self.sig_out)
            self._finish_rows(rows, self._step_params)
        if partial:
            b.status[hold] = saved  # (process_step and _post_step read only the stepped rows' status)
        if self.history_n:
            h = self.history
            h[rows, :, 1:] = h[rows, :, :-1]
            h[rows, :, 0] = previous
            self._observe_history(rows)

    # ------------------------------------------------------------------------------------------
    def step_info(self, i: int) -> dict:
        """The info dict of hull i after a step."""
        return self._info(i, self.info_values[i].tolist(), int(self.ended[i]))

    def step_infos(self) -> list[dict]:
        """The info dicts of every hull after a step of them all (:meth:`step_info` of each)."""
        return [self._info(i, values, end)
                for i, (values, end) in enumerate(zip(self.info_values.tolist(), self.ended.tolist()))]

    def _info(self, i: int, values: list, end: int) -> dict:
        return outcome.step_info(self, i, values, end)

    def reset_info(self, i: int) -> dict:
        return outcome.reset_info(self, i)

    def episode_metrics(self, i: int) -> dict:
        """The unshaped score of hull i's episode so far: speed, distance, comfort and slam statistics."""
        return outcome.episode_metrics(self, i)

    def seed_row(self, i: int, seed) -> None:
        from gymnasium.utils import seeding

        self.rngs[i], _ = seeding.np_random(seed)

