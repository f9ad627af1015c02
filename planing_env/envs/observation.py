"""The observation table: every channel of the env's observation, declared once.

One row per channel, or per group of channels that the configuration sizes (the wave preview, the
sea-state descriptors, the history): its name(s), bounds, unit, docstring label, the configuration
fields that enable or shape it, its sensor noise, and the compiled writer that fills it. From the table
come the observation's names (:func:`observation_names`), bounds (:func:`observation_bounds`), the
compiled writer's offsets (:func:`observation_layout`, read by :func:`write_channels`), the env
docstring's table (:func:`observation_doc`), the fixed channels' indices (``OBS_*``) and the fields a
trained policy brings to the evaluation (:data:`CONFIG_FIELDS`).

A new channel is one row here and its writer (a compiled function of the fixed signature
``writer(i, k, f, p, base, size, g)``: hull i, the kernel's and the fleet's arrays, the step parameters,
its first index in the observation, its size and its row's index ``g`` in the table, whose parameters are
``p.obs_params[g]``); if it is optional, the configuration field that enables it
(:class:`~planing_env.envs.config.PlaningEnvConfig`). An extension module named in
``$PLANING_ENV_EXTENSIONS`` may add one without editing this file (``register_channels(register)``).
"""

from __future__ import annotations

import math
from collections.abc import Callable
from dataclasses import dataclass

import numpy as np

from .._compile import check_registration, jit, run_extension_hooks
from ..actuators import ACTUATOR_TABLE, AF_HIGH, AF_LOW, N_ACTUATORS, actuator_rows
from ..forces import ramp_factor
from ..layout import CH_ACC_BOW, CH_ACC_CG, S_ACT, S_PITCH, S_Q, S_U, S_W, S_X, S_Z
from ..units import GRAVITY
from .signals import O_PEAK_BOW, O_PEAK_CG

IMU_RANGE_G = 20.0  # accelerometer range: readings saturate here
NOISE_SOURCES = {"rate": "rate_noise_rad_s", "imu": "imu_noise_g"}  # noise kind → its configuration field


@dataclass(frozen=True)
class Channel:
    """One row of the observation table.

    Attributes:
        name: the channel's name (a group: the stem of its names, see ``names``).
        low, high: its bounds: numbers, or ``bound(config)`` → a number (the hull's length, an actuator's
            range); a group gives ``bounds(config)`` instead.
        unit, label: its unit and its description in the env docstring (``low_text``, ``high_text``:
            the bounds there, default the numbers).
        writer: the compiled writer (``None``: the fleet writes it in Python, the history).
        fields: the configuration fields that enable or shape it (a trained policy's observation options).
        size: ``size(config)`` → its number of channels (default 1: always on); ``size_text`` says it in
            the docstring.
        names: ``names(config)`` → its channel names (default ``(name,)``).
        bounds: ``bounds(config)`` → (lows, highs) of a group.
        params: ``params(config)`` → the writer's parameters (``p.obs_params[g]``), e.g. distances.
        noise: the sensor noise of the channel: "" none, "rate" or "imu" (:data:`NOISE_SOURCES`).
    """

    name: str
    low: float | Callable = 0.0
    high: float | Callable = 0.0
    unit: str = "–"
    label: str = ""
    writer: Callable | None = None
    fields: tuple = ()
    size: Callable | None = None
    size_text: str = "1"
    names: Callable | None = None
    bounds: Callable | None = None
    params: Callable | None = None
    noise: str = ""
    low_text: str = ""
    high_text: str = ""

    def n(self, config) -> int:
        return 1 if self.size is None else int(self.size(config))

    def channel_names(self, config) -> tuple[str, ...]:
        return (self.name,) if self.names is None else tuple(self.names(config))

    def channel_bounds(self, config) -> tuple[list, list]:
        if self.bounds is not None:
            low, high = self.bounds(config)
            return list(low), list(high)
        value = [b(config) if callable(b) else b for b in (self.low, self.high)]
        return [value[0]], [value[1]]


# --- the writers ----------------------------------------------------------------------------------
# writer(i, k, f, p, base, size, g): k KernelArrays, f FleetArrays, p StepParams (envs.fleet_arrays).
@jit(inline="always")
def _speed(i, k, f, p, base, size, g):
    f.obs[i, base] = k.states[i, S_U]


@jit(inline="always")
def _cg_height(i, k, f, p, base, size, g):
    f.obs[i, base] = -k.states[i, S_Z]


@jit(inline="always")
def _pitch(i, k, f, p, base, size, g):
    f.obs[i, base] = k.states[i, S_PITCH]


@jit(inline="always")
def _heave_rate(i, k, f, p, base, size, g):
    f.obs[i, base] = -k.states[i, S_W] + f.noise[i, p.obs_noise[g]]


@jit(inline="always")
def _pitch_rate(i, k, f, p, base, size, g):
    f.obs[i, base] = k.states[i, S_Q] + f.noise[i, p.obs_noise[g]]


@jit(inline="always")
def _acc_cg(i, k, f, p, base, size, g):
    f.obs[i, base] = k.samples[i, k.samples.shape[1] - 1, CH_ACC_CG] + f.noise[i, p.obs_noise[g]]


@jit(inline="always")
def _acc_bow(i, k, f, p, base, size, g):
    f.obs[i, base] = k.samples[i, k.samples.shape[1] - 1, CH_ACC_BOW] + f.noise[i, p.obs_noise[g]]


@jit(inline="always")
def _peak_cg(i, k, f, p, base, size, g):
    f.obs[i, base] = f.sig_out[i, O_PEAK_CG] + f.noise[i, p.obs_noise[g]]


@jit(inline="always")
def _peak_bow(i, k, f, p, base, size, g):
    f.obs[i, base] = f.sig_out[i, O_PEAK_BOW] + f.noise[i, p.obs_noise[g]]


@jit(inline="always")
def _actuator_positions(i, k, f, p, base, size, g):
    for a in range(N_ACTUATORS):
        f.obs[i, base + a] = k.states[i, S_ACT + a]


@jit(inline="always")
def _wave_preview(i, k, f, p, base, size, g):
    """The wave elevation p.obs_params[g, q] ahead of the stem, at the hull's time."""
    if size > 0:
        th = k.states[i, S_PITCH]
        x_stem = k.states[i, S_X] + p.stem_xi * math.cos(th)
        t = k.times[i]
        for q in range(size):
            eta = 0.0
            xp = x_stem + p.obs_params[g, q]
            for c in range(k.n_waves[i]):
                eta += k.waves[i, c, 0] * math.cos(k.waves[i, c, 2] * xp + k.waves[i, c, 1] * t + k.waves[i, c, 3])
            f.obs[i, base + q] = eta


@jit(inline="always")
def _sea_along_path(i, k, f, p, base, size, g):
    """The sea on the CG's path: η then w_z at X + U τ and time t + τ for each τ = p.obs_params[g, 1 + q]
    (the exact component sum, scaled by the ramp p.obs_params[g, 0] at t + τ as the kernel scales it)."""
    if size > 0:
        n = size // 2
        ramp = p.obs_params[g, 0]
        x = k.states[i, S_X]
        u = k.states[i, S_U]
        for q in range(n):
            tau = p.obs_params[g, 1 + q]
            xp = x + u * tau
            tf = k.times[i] + tau
            eta = 0.0
            wz = 0.0
            for c in range(k.n_waves[i]):
                a = k.waves[i, c, 0]
                om = k.waves[i, c, 1]
                th = k.waves[i, c, 2] * xp + om * tf + k.waves[i, c, 3]
                eta += a * math.cos(th)
                wz -= a * om * math.sin(th)
            if tf < ramp:
                factor = ramp_factor(ramp, tf)
                eta *= factor
                wz *= factor
            f.obs[i, base + q] = eta
            f.obs[i, base + n + q] = wz


@jit(inline="always")
def _sea_state(i, k, f, p, base, size, g):
    for s in range(size):
        f.obs[i, base + s] = f.sea_obs[i, s]


def _actuator_bounds(config):
    rows = actuator_rows(config.actuators, config.hull)
    # A device not fitted: a range of 1e-6.
    return list(rows[:, AF_LOW]), [max(r[AF_HIGH], r[AF_LOW] + 1e-6) for r in rows]


def _preview_names(config):
    return [f"wave_elevation_{d:g}m_ahead_m" for d in config.wave_preview_m]


def _path_names(config):
    taus = config.privileged_lookahead_s
    return ([f"path_wave_elevation_{t:g}s_ahead_m" for t in taus]
            + [f"path_wave_vertical_velocity_{t:g}s_ahead_mps" for t in taus])


def _path_height_m(config) -> float:
    """The largest wave height the configuration can draw: Hs (irregular) or H (regular), m."""
    return max(config.hs_range_m[1], config.wave_height_range_m[1])


def _path_bounds(config):
    """η within ± 2 H (an irregular sea's η has σ = Hs/4: 8 σ; a regular wave's crest is H/2) and w_z within
    ± 2 H ω_hi, ω_hi twice the highest peak frequency the configuration draws (a regular wave's
    w_z = (H/2) ω). Beyond them the observation saturates, like every channel."""
    n = len(config.privileged_lookahead_s)
    eta = 2.0 * _path_height_m(config)
    omega_peak = max(2.0 * math.pi / config.tp_range_s[0],
                     math.sqrt(GRAVITY * 2.0 * math.pi / config.wavelength_range_m[0]))
    w = eta * 2.0 * omega_peak
    return [-eta] * n + [-w] * n, [eta] * n + [w] * n


# The history's channels: every stride-th past control step of these, newest first (PlaningEnvConfig.history_s).
HISTORY_NAMES = ("pitch_rad", "heave_rate_mps", "peak_acc_bow_g")


def _history_names(config):
    return [f"{name}_{(k + 1) / config.history_hz:g}s_ago" for name in HISTORY_NAMES
            for k in range(config.history_samples)]


def _history_bounds(config):
    lows, highs = [], []
    for name in HISTORY_NAMES:
        row = _row_of_name(name)
        low, high = row.channel_bounds(config)
        lows += low * config.history_samples
        highs += high * config.history_samples
    return lows, highs


# --- the table ------------------------------------------------------------------------------------
OBSERVATION_TABLE: tuple[Channel, ...] = (
    Channel("speed_mps", 0.0, 60.0, "m/s", "surge speed", _speed),
    Channel("cg_height_m", lambda c: -c.hull.length_m, lambda c: c.hull.length_m, "m",
            "CG height above the calm surface", _cg_height, low_text="−L", high_text="L"),
    Channel("pitch_rad", -0.5 * math.pi, 0.5 * math.pi, "rad", "pitch (trim), bow-up positive", _pitch,
            low_text="−π/2", high_text="π/2"),
    Channel("heave_rate_mps", -50.0, 50.0, "m/s", "heave rate, upward", _heave_rate, fields=("rate_noise_rad_s",),
            noise="rate"),
    Channel("pitch_rate_rad_s", -20.0, 20.0, "rad/s", "pitch rate", _pitch_rate, fields=("rate_noise_rad_s",),
            noise="rate"),
    Channel("acc_cg_g", -IMU_RANGE_G, IMU_RANGE_G, "g", "vertical acceleration at the CG, latest sample, above "
            "static", _acc_cg, fields=("imu_noise_g",), noise="imu"),
    Channel("acc_bow_g", -IMU_RANGE_G, IMU_RANGE_G, "g", "vertical acceleration at the bow sensor, latest sample",
            _acc_bow, fields=("imu_noise_g",), noise="imu"),
    Channel("peak_acc_cg_g", -IMU_RANGE_G, IMU_RANGE_G, "g", "largest CG acceleration sample of the last control "
            "step", _peak_cg, fields=("imu_noise_g",), noise="imu"),
    Channel("peak_acc_bow_g", -IMU_RANGE_G, IMU_RANGE_G, "g", "largest bow acceleration sample of the last "
            "control step", _peak_bow, fields=("imu_noise_g",), noise="imu"),
    # One position per actuator of the table (its docstring rows come from the actuator table).
    Channel("actuators", unit="", label="actuator positions", writer=_actuator_positions,
            size=lambda c: N_ACTUATORS, size_text=str(N_ACTUATORS),
            names=lambda c: [r.state_name for r in ACTUATOR_TABLE], bounds=_actuator_bounds),
    Channel("wave_preview", unit="m", label="wave elevation ``wave_preview_m`` ahead of the stem (optional)",
            writer=_wave_preview, fields=("wave_preview_m",), size=lambda c: len(c.wave_preview_m), size_text="P",
            names=_preview_names, bounds=lambda c: ([-20.0] * len(c.wave_preview_m), [20.0] * len(c.wave_preview_m)),
            params=lambda c: c.wave_preview_m, low_text="−20", high_text="20"),
    Channel("sea_state", unit="m, s or m", label="sea-state descriptors (Hs, Tp) or (H, λ) (optional)",
            writer=_sea_state, fields=("observe_sea_state",), size=lambda c: 2 if c.observe_sea_state else 0,
            size_text="2", names=lambda c: ["sea_height_m", "sea_period_or_length"] if c.observe_sea_state else [],
            bounds=lambda c: ([0.0, 0.0], [50.0, 5000.0]) if c.observe_sea_state else ([], []),
            low_text="0", high_text="50, 5000"),
    Channel("sea_along_path", unit="m, m/s",
            label="privileged sea on the CG's path (optional, from the simulator): elevation, then upward orbital "
            "velocity, at X + U τ and time t + τ for τ in ``privileged_lookahead_s`` (H: the largest wave height "
            "drawn; ω_p: the highest peak frequency)",
            writer=_sea_along_path, fields=("privileged_lookahead_s",),
            size=lambda c: 2 * len(c.privileged_lookahead_s), size_text="2 × T", names=_path_names,
            bounds=_path_bounds,
            params=lambda c: (c.wave_ramp_s, *c.privileged_lookahead_s) if c.privileged_lookahead_s else (),
            low_text="−2 H, −4 H ω_p", high_text="2 H, 4 H ω_p"),
    Channel("history", unit="–", label="history (optional): pitch, heave rate, bow peak; newest first",
            writer=None, fields=("history_s", "history_hz"), size=lambda c: len(HISTORY_NAMES) * c.history_samples,
            size_text=f"{len(HISTORY_NAMES)} × n", names=_history_names, bounds=_history_bounds),
)


def register_channel(channel: Channel, *, before: str = "history") -> None:
    """Insert a channel (or group) into the table, before the row named ``before`` (default: before the
    history). Only while the table is open: from an extension module's ``register_channels(register)``
    (``$PLANING_ENV_EXTENSIONS``, read when this module is imported; see
    :func:`planing_env.actuators.register_actuator`)."""
    global OBSERVATION_TABLE
    names = [c.name for c in OBSERVATION_TABLE]
    check_registration(channel, Channel, names, frozen=_frozen, param="channel", noun="channel",
                       table="observation", hook_name="register_channels")
    if before not in names:
        raise ValueError(f"before = {before!r} is not a row of the observation table: one of {names}")
    k = names.index(before)
    OBSERVATION_TABLE = (*OBSERVATION_TABLE[:k], channel, *OBSERVATION_TABLE[k:])


_frozen = False
run_extension_hooks("register_channels", register_channel)
_frozen = True

N_GROUPS = len(OBSERVATION_TABLE)
GROUP_NAMES = tuple(c.name for c in OBSERVATION_TABLE)
G_HISTORY = GROUP_NAMES.index("history")
# The fixed channels: the rows of one channel each before the first group the configuration sizes; their
# indices do not depend on the configuration.
_N_FIXED_ROWS = next(g for g, c in enumerate(OBSERVATION_TABLE) if c.size is not None)
OBS_INDEX = {c.name: g for g, c in enumerate(OBSERVATION_TABLE[:_N_FIXED_ROWS])}
OBS_SPEED, OBS_CG_HEIGHT, OBS_PITCH, OBS_HEAVE_RATE, OBS_PITCH_RATE = (
    OBS_INDEX[n] for n in ("speed_mps", "cg_height_m", "pitch_rad", "heave_rate_mps", "pitch_rate_rad_s"))
OBS_ACC_CG, OBS_ACC_BOW, OBS_PEAK_CG, OBS_PEAK_BOW = (
    OBS_INDEX[n] for n in ("acc_cg_g", "acc_bow_g", "peak_acc_cg_g", "peak_acc_bow_g"))
OBS_ACT = _N_FIXED_ROWS if GROUP_NAMES[_N_FIXED_ROWS] == "actuators" else None  # one position per actuator
assert OBS_ACT is not None, "the actuator positions follow the fixed channels"
OBS_THROTTLE, OBS_TAB, OBS_DRIVE = (OBS_ACT + [r.name for r in ACTUATOR_TABLE].index(n)
                                    for n in ("throttle", "tab", "drive"))
N_OBS_BASE = OBS_ACT + N_ACTUATORS  # the channels every configuration has
OBS_NAMES_BASE = tuple(c.name for c in OBSERVATION_TABLE[:_N_FIXED_ROWS]) + tuple(r.state_name for r in ACTUATOR_TABLE)
HISTORY_CHANNELS = tuple(OBS_NAMES_BASE.index(n) for n in HISTORY_NAMES)
# The noisy channels, each one noise slot (in table order): noise[i, slot] ~ N(0, σ of its source).
NOISE_ROWS = tuple(g for g, c in enumerate(OBSERVATION_TABLE) if c.noise)
N_NOISE = len(NOISE_ROWS)
# What a trained policy brings of its own configuration to the evaluation: how it observes.
CONFIG_FIELDS = tuple(dict.fromkeys(f for c in OBSERVATION_TABLE for f in c.fields))


def _row_of_name(name: str) -> Channel:
    return OBSERVATION_TABLE[GROUP_NAMES.index(name)]


def observation_names(config) -> tuple[str, ...]:
    """The names of the observation's channels under ``config``, in order."""
    return tuple(name for c in OBSERVATION_TABLE for name in c.channel_names(config))


def observation_bounds(config) -> tuple[np.ndarray, np.ndarray]:
    """Finite lower and upper bounds of the observation (float32)."""
    low, high = [], []
    for c in OBSERVATION_TABLE:
        lo, hi = c.channel_bounds(config)
        low += lo
        high += hi
    return np.array(low, dtype=np.float32), np.array(high, dtype=np.float32)


def observation_layout(config) -> dict:
    """The compiled writer's offsets and parameters under ``config`` (the ``obs_*`` fields of the step
    parameters): each row's first index and size, its noise slot (−1: none) and its writer's parameters."""
    sizes = np.array([c.n(config) for c in OBSERVATION_TABLE], dtype=np.int64)
    bases = np.concatenate([[0], np.cumsum(sizes)[:-1]]).astype(np.int64)
    noise = np.full(N_GROUPS, -1, dtype=np.int64)
    for slot, g in enumerate(NOISE_ROWS):
        noise[g] = slot
    rows = [np.asarray(c.params(config) if c.params else (), dtype=np.float64) for c in OBSERVATION_TABLE]
    params = np.zeros((N_GROUPS, max([len(r) for r in rows] + [1])))
    for g, r in enumerate(rows):
        params[g, : len(r)] = r
    return {"obs_base": bases, "obs_size": sizes, "obs_noise": noise, "obs_params": params}


def noise_sigmas(config) -> np.ndarray:
    """The standard deviation of each noise slot under ``config``."""
    return np.array([getattr(config, NOISE_SOURCES[OBSERVATION_TABLE[g].noise]) for g in NOISE_ROWS])


def observation_doc() -> str:
    """The env docstring's observation table (markdown), from the table."""
    lines = ["| Num | Observation | Min | Max | Unit |", "|-----|-------------|-----|-----|------|"]
    index = 0
    grouped = False
    sizes = []
    for c in OBSERVATION_TABLE:
        if c.name == "actuators":
            for r in ACTUATOR_TABLE:
                lines.append(f"| {index} | {r.label or r.state_name} | {r.low_text} | {r.high_text} | {r.unit} |")
                index += 1
            continue
        low = c.low_text or _number(c.low)
        high = c.high_text or _number(c.high)
        if c.name == "history":
            low = high = "as " + ", ".join(str(j) for j in HISTORY_CHANNELS)
        if c.size is None:
            lines.append(f"| {index} | {c.label} | {low} | {high} | {c.unit} |")
            index += 1
            continue
        num = f"{index}…{index}+{c.size_text}−1" if not grouped else f"then {c.size_text}"
        grouped = True
        sizes.append(c.size_text)
        lines.append(f"| {num} | {c.label} | {low} | {high} | {c.unit} |")
    shape = " ".join([str(index)] + [f"[+ {s}]" for s in sizes])
    head = (f"``Box(low, high, ({shape},), float32)``, finite bounds below. Sensors saturate at their\n"
            f"    bounds (the accelerometers at ±{IMU_RANGE_G:g} g).")
    return head + "\n\n" + "\n".join("    " + line for line in lines)


def _number(value) -> str:
    return "–" if callable(value) else f"{value:g}".replace("-", "−")


# --- the compiled writer --------------------------------------------------------------------------
def _write_level(g, writer, rest):
    @jit(inline="always")
    def write(i, k, f, p):
        writer(i, k, f, p, p.obs_base[g], p.obs_size[g], g)
        rest(i, k, f, p)

    return write


@jit(inline="always")
def _write_nothing(i, k, f, p):
    pass


def _writer_chain():
    """``write_channels(i, k, f, p)``: every row's writer in table order, inlined."""
    write = _write_nothing
    for g in range(N_GROUPS - 1, -1, -1):
        if OBSERVATION_TABLE[g].writer is not None:
            write = _write_level(g, OBSERVATION_TABLE[g].writer, write)
    return write


write_channels = _writer_chain()
write_channels.__doc__ = "Write hull i's observation channels (every writer of the table, in order)."
