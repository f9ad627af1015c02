"""The 10 m patrol boat at 30 kn in a JONSWAP head sea: impact statistics, and the sea it met.

Two runs in the same realisation of the sea (the same seed): towed at a constant 30 kn, as in a towing
tank, and free running with the tabs at 2° and the throttle that holds 30 kn in calm water (thrust from
the stern drives), which the waves slow down (the simulation API's default model, v2, adds Savitsky &
Brown's added resistance; ``model="v1"``, the strip theory alone, would not). A run the kernel stops
(the boat blows over or nose-dives: try --hs 1.0) is reported as such.
`simulation.irregular_sea_statistics` discards a transient, then counts one impact peak per positive
excursion of the low-passed vertical acceleration and reports A1/3 and A1/10, the mean of the highest
third and tenth of the peaks, at the CG and the bow.

The second half checks the sea itself: the elevation of the same components at a fixed point, its
spectrum estimated by Welch's method, against the target S(f) = 2π S(ω = 2πf); and the spectrum the
boat encounters, S_e(ω_e) = S(ω) / (1 + 2ωU/g) with ω_e = ω + ω²U/g, against the elevation at a
point moving with the boat.

    python examples/irregular_sea_statistics.py          # 300 s of record per run, 1 h of sea
    python examples/irregular_sea_statistics.py --fast   # 60 s per run, 10 min of sea

Writes irregular_sea_statistics.png and irregular_sea_statistics.json to --out (default examples/output/).
"""

import argparse
import json
from pathlib import Path

import numpy as np
from matplotlib.figure import Figure
from scipy.signal import welch

from planing_env.actuators import patrol_10m_actuators
from planing_env.equilibrium import equilibrium_at_speed
from planing_env.hull import patrol_10m
from planing_env.seaway import IrregularSea, elevation
from planing_env.simulation import irregular_sea_statistics
from planing_env.units import GRAVITY, KNOT

ROWS = [  # (key, label, unit)
    ("a1_10_cg_g", "A1/10 CG", "g"),
    ("a1_10_bow_g", "A1/10 bow", "g"),
    ("a1_3_cg_g", "A1/3 CG", "g"),
    ("a1_3_bow_g", "A1/3 bow", "g"),
    ("n_impacts_bow", "impacts at the bow", "-"),
    ("significant_heave_m", "significant heave", "m"),
    ("significant_pitch_deg", "significant pitch", "°"),
    ("mean_trim_deg", "mean trim", "°"),
    ("mean_speed_mps", "mean speed", "m/s"),
]


def main(argv=None):
    parser = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    parser.add_argument("--fast", action="store_true", help="shorter records")
    parser.add_argument("--out", type=Path, default=Path(__file__).parent / "output")
    parser.add_argument("--seed", type=int, default=0)
    parser.add_argument("--hs", type=float, default=0.6, help="significant wave height (m)")
    parser.add_argument("--tp", type=float, default=5.5, help="peak period (s)")
    args = parser.parse_args(argv)
    args.out.mkdir(parents=True, exist_ok=True)
    record_s = 60.0 if args.fast else 300.0

    boat, actuators = patrol_10m(), patrol_10m_actuators()
    speed = 30.0 * KNOT
    # gamma=3.3: the classic North Sea peak (left as None, DNV's rule gives 1, a PM shape, at Tp/√Hs ≥ 5).
    sea = IrregularSea("jonswap", hs_m=args.hs, tp_s=args.tp, gamma=3.3, n_components=100)
    print(f"{boat.name} at {speed / KNOT:.0f} kn; JONSWAP Hs = {sea.hs_m} m, Tp = {sea.peak_period_s} s, "
          f"γ = {sea.gamma_used}, {sea.n_components} components, seed {args.seed}, {record_s:.0f} s of record")

    def run(**kwargs):
        try:
            return irregular_sea_statistics(boat, speed, sea, duration_s=record_s, seed=args.seed, **kwargs)
        except RuntimeError as exc:  # the kernel stopped the run: blow-over, nose-dive, numerical failure
            print(f"  {'towed' if kwargs['towed'] else 'free'} run: {exc}")
            return {key: float("nan") for key, _, _ in ROWS}

    towed = run(towed=True)
    tab = np.radians(2.0)
    calm = equilibrium_at_speed(boat, actuators, speed, tab_rad=tab)  # the throttle that holds 30 kn
    free = run(towed=False, actuators=actuators, command=(calm.throttle, tab, 0.0))
    print(f"free running at throttle {calm.throttle:.3f}, tabs 2° (calm-water trim {calm.trim_deg:.2f}°)\n")
    print(f"{'':<20} {'towed':>8} {'free':>8}  unit")
    for key, label, unit in ROWS:
        print(f"{label:<20} {towed[key]:>8.3g} {free[key]:>8.3g}  {unit}")

    # The sea at a fixed point (x = 0) and at a point moving with the boat (x = U t), sampled at 16 Hz
    # (encounter frequencies reach 6 Hz at 30 kn: a slower rate would alias the spectrum's tail).
    components = sea.components(np.random.default_rng(args.seed))  # the realisation the runs used
    fs = 16.0
    t = np.arange(0.0, 600.0 if args.fast else 3600.0, 1.0 / fs)
    eta_fixed = elevation(components, 0.0, t)
    eta_moving = elevation(components, speed * t, t)
    hs_record = 4.0 * np.std(eta_fixed)
    print(f"\nHs of the synthesised record at a fixed point: {hs_record:.3f} m (target {sea.hs_m} m)")
    f, s_fixed = welch(eta_fixed, fs=fs, nperseg=int(128 * fs))  # one-sided, m²/Hz; 128 s segments
    f_e, s_moving = welch(eta_moving, fs=fs, nperseg=int(32 * fs))

    omega = np.linspace(*sea.omega_band_rad_s, 400)
    s_omega = sea.spectral_density(omega)  # m²·s/rad
    omega_e = omega + omega**2 * speed / GRAVITY
    s_e = s_omega / (1.0 + 2.0 * omega * speed / GRAVITY)  # per rad/s of encounter frequency

    fig = Figure(figsize=(11, 4), layout="constrained")
    ax = fig.subplots(1, 2)
    ax[0].plot(f, s_fixed, label="synthesised record (Welch)")
    ax[0].plot(omega / (2 * np.pi), 2 * np.pi * s_omega, "k--", label="target  2π S(2πf)")
    ax[0].set_xlim(0, 1.0)
    ax[0].set_xlabel("wave frequency f (Hz)")
    ax[0].set_ylabel("S(f) (m²/Hz)")
    ax[0].set_title(f"at a fixed point: Hs {hs_record:.2f} m (target {sea.hs_m:g} m)", fontsize=10)
    ax[1].plot(f_e, s_moving, label="elevation at x = U t (Welch)")
    ax[1].plot(omega_e / (2 * np.pi), 2 * np.pi * s_e, "k--", label="target, encounter spectrum")
    ax[1].set_xlim(0, 2.0)
    ax[1].set_xlabel("encounter frequency f_e (Hz)")
    ax[1].set_ylabel("S_e(f_e) (m²/Hz)")
    ax[1].set_title(f"met at 30 kn: free running A1/10 CG {free['a1_10_cg_g']:.2f} g, "
                    f"bow {free['a1_10_bow_g']:.2f} g", fontsize=10)
    for a in ax:
        a.grid(alpha=0.3)
        a.legend(fontsize=8)
    fig.suptitle(f"JONSWAP Hs {sea.hs_m:g} m, Tp {sea.peak_period_s:g} s, γ {sea.gamma_used:g}, seed {args.seed}")
    fig.savefig(args.out / "irregular_sea_statistics.png", dpi=80)

    summary = {"hull": boat.name, "speed_mps": speed, "hs_m": sea.hs_m, "tp_s": sea.peak_period_s,
               "gamma": sea.gamma_used, "seed": args.seed, "record_s": record_s,
               "free_running_throttle": calm.throttle, "free_running_tab_deg": 2.0,
               "towed": towed, "free_running": free, "hs_of_synthesised_record_m": hs_record}
    (args.out / "irregular_sea_statistics.json").write_text(json.dumps(summary, indent=2))
    print(f"wrote {args.out / 'irregular_sea_statistics.png'} and irregular_sea_statistics.json")


if __name__ == "__main__":
    main()
