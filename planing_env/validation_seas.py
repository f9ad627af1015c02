"""The fidelity tables in irregular head seas: the model against Savitsky & Brown's (1976) impact
accelerations and added resistance, and Fridsma's (1971) severe towing-tank seas.

``planing-env validate --seaway`` computes them (:func:`seaway_comparison`, :func:`severe_seas`) on the
model version under validation (``--model``, default the newest); :func:`energy_method_added_resistance`
and :func:`wave_radiation_estimate` are the diagnostics of docs/physics.md §6 (RK4, the strip theory
alone, as there). The regular-wave and calm-water tables are :mod:`planing_env.validation`.
"""

from __future__ import annotations

import math
import time
import warnings

import numpy as np

from . import energy
from .added_resistance import SAVITSKY_BROWN_RANGE, range_parameters, savitsky_brown  # S&B's range: one copy
from .equilibrium import calm_water_equilibrium
from .hull import Hull, fridsma
from .hydrodynamics import KIN_ETA, KIN_WZ, N_KIN, NODE_KEEL_SLOPE, NODE_KEEL_ZETA, NODE_XI, RELEASE_0_1, ZARNICK
from .layout import S_PITCH, S_Q, S_U, S_W, S_X, S_Z, STATUS_OK, pack
from .models import LATEST_MODEL, model_label, model_version
from .seaway import WC_AMPLITUDE, WC_OMEGA, WC_WAVENUMBER, IrregularSea
from .simulation import _components, impact_lowpass_hz, seakeeping_statistics, simulate
from .units import GRAVITY
from .validation import savitsky_condition
from .wavefield import kinematics_direct

SEAWAY_CONDITIONS = tuple((hs_b, vl) for hs_b in (0.2, 0.444, 0.6) for vl in (3.0, 4.0, 6.0))
"""(H1/3 / b, V/√L) pairs inside Savitsky & Brown's range of applicability."""



def savitsky_brown_outside_range(hull: Hull, speed_mps: float, hs_m: float, trim_deg: float) -> list[str]:
    """The parameters of a condition outside Savitsky & Brown's range (empty: inside), as 'name = value'."""
    values = range_parameters(hull, speed_mps, hs_m, trim_deg)
    out = []
    for name, (low, high) in SAVITSKY_BROWN_RANGE.items():
        v = values[name]
        if not (low - 1e-9 <= v <= high + 1e-9):
            out.append(f"{name} = {v:.3g}")
    return out


def savitsky_brown_accelerations(hull: Hull, speed_mps: float, hs_m: float, trim_deg: float | None = None) -> dict:
    """Savitsky & Brown (1976) average 1/10-highest impact accelerations (g) from openplaning.

    ``get_seaway_behavior()`` evaluates S&B's regression at the boat's ``tau``, which
    ``get_steady_trim()`` sets to Savitsky's (1964) calm-water trim; with ``trim_deg`` the same call is
    repeated with ``tau`` set to that trim instead (S&B's n_cg is linear in τ). Returns
    ``savitsky_trim_deg``, ``cg_g`` and ``bow_g`` (at the trim used) and ``trim_deg`` (the trim used).
    Raises ImportError without openplaning.
    """
    boat = savitsky_condition(hull, speed_mps, h_sig_m=hs_m)
    savitsky_trim = float(boat.tau)
    if trim_deg is not None:
        with warnings.catch_warnings():
            warnings.simplefilter("ignore")
            boat.tau = float(trim_deg)
            boat.get_seaway_behavior()
    n_cg, n_bow = (float(v) for v in boat.avg_impact_acc)
    return {"savitsky_trim_deg": savitsky_trim, "trim_deg": float(boat.tau), "cg_g": n_cg, "bow_g": n_bow}


def _towed_irregular_run(hull: Hull, speed_mps: float, sea, duration_s: float, seed: int, n_strips: int,
                         model: str = LATEST_MODEL) -> dict:
    """:func:`planing_env.simulation.irregular_sea_statistics` (towed, Zarnick's coefficients, the model
    version ``model``), plus the record's minimum trim and the fraction of control steps with the deck
    under water.

    The same calls in the same order as irregular_sea_statistics, so the statistics are identical (a
    test checks it); a run the kernel stopped returns ``{"status": message}``.
    """
    transient = 20.0 * math.sqrt(hull.length_m / GRAVITY)
    hist = simulate(hull, sea, duration_s=duration_s + transient, speed_mps=speed_mps, towed=True,
                    coefficients=ZARNICK, n_strips=n_strips, rng=seed, model=model)
    if hist.status != STATUS_OK:
        return {"status": f"stopped at t = {hist.time_s[-1]:.1f} s: {hist.message}"}
    stats = seakeeping_statistics(hist, transient_s=transient, hull=hull)
    record = hist.after(transient)
    stats["status"] = "ok"
    stats["min_trim_deg"] = float(np.degrees(record.pitch_rad.min()))
    stats["max_trim_deg"] = float(np.degrees(record.pitch_rad.max()))
    stats["deck_immersed_fraction"] = float(np.mean(record.diagnostic("deck_immersion_m") > 0.0))
    stats["hs_m"] = sea.hs_m
    stats["tp_s"] = sea.peak_period_s
    stats["speed_mps"] = speed_mps
    return stats


def seaway_comparison(conditions=SEAWAY_CONDITIONS, duration_s: float = 200.0, seed: int = 0, *,
                      lcg_from_stem: float = 0.59, bows=("prismatic", "faired"), n_strips: int = 40,
                      model: str = LATEST_MODEL) -> list[dict]:
    """Our A1/10 impact accelerations in irregular head seas beside Savitsky & Brown (1976).

    The Fridsma 20° model (``fridsma(20, lcg_from_stem, bow=...)``) is towed at V/√L in a
    Pierson–Moskowitz sea of H1/3 = (H1/3/b)·b (``IrregularSea("pm", hs)``, fully developed peak
    period) drawn from ``seed``, for ``duration_s`` s of record after the default transient. Ours: the
    average of the 1/10 highest impact peaks at the CG and the bow sensor (0.1 L aft of the stem), one
    peak per impact, low-passed at :func:`planing_env.simulation.impact_lowpass_hz`. Theirs:
    openplaning's ``get_seaway_behavior()`` (S&B's "average of the 1/10 highest" regression) at
    Savitsky's calm-water trim, and again at our mean trim in the waves.

    ``conditions`` is a sequence of (H1/3/b, V/√L). Each row (a dict) also carries our calm-water trim,
    the minimum trim, the fraction of time with the deck under water, the parameters outside S&B's range
    (``outside_range_savitsky_trim``, ``outside_range_our_trim``) and the run's wall time. A run the
    kernel stopped has ``status`` ≠ "ok" and no statistics. This is a report, not a check: S&B's own
    scatter is about ±25 %. The default (9 conditions × 2 bows × 200 s) takes about 2.5 min on one
    core; the small-H1/3 seas cost most (their short waves set the substep). ``model``: the model
    version (its integrator; a towed hull's motions are the same with and without v2's empirical added
    resistance, which changes the tow force alone), recorded in each row.
    """
    if not (math.isfinite(duration_s) and duration_s > 0):
        raise ValueError(f"duration_s = {duration_s!r} must be a positive time in s")
    rows = []
    for bow in bows:
        hull = fridsma(20.0, lcg_from_stem, bow=bow)
        calm = {}
        for hs_b, vl in conditions:
            speed = hull.speed_from_speed_length_ratio(vl)
            hs = hs_b * hull.beam_m
            if vl not in calm:
                try:
                    calm[vl] = calm_water_equilibrium(hull, speed, ZARNICK, n_strips=n_strips).trim_deg
                except RuntimeError:
                    calm[vl] = None
            start = time.perf_counter()
            stats = _towed_irregular_run(hull, speed, IrregularSea("pm", hs), duration_s, seed, n_strips, model)
            row = {
                "model": model,
                "bow": bow,
                "hull": hull.name,
                "lcg_from_stem": lcg_from_stem,
                "wave_height_over_beam": hs_b,
                "speed_length_ratio": vl,
                "speed_mps": speed,
                "hs_m": hs,
                "tp_s": IrregularSea("pm", hs).peak_period_s,
                "duration_s": duration_s,
                "seed": seed,
                "lowpass_hz": None,
                "calm_trim_deg": calm[vl],
                **stats,
                "wall_s": time.perf_counter() - start,
            }
            if row["status"] == "ok":
                row["lowpass_hz"] = impact_lowpass_hz(hull)
            for key in ("savitsky_trim_deg", "sb_cg_g_at_savitsky_trim", "sb_bow_g_at_savitsky_trim",
                        "sb_cg_g_at_our_trim", "sb_bow_g_at_our_trim"):
                row[key] = None
            row["outside_range_savitsky_trim"] = []
            row["outside_range_our_trim"] = []
            try:
                at_savitsky = savitsky_brown_accelerations(hull, speed, hs)
                row["savitsky_trim_deg"] = at_savitsky["savitsky_trim_deg"]
                row["sb_cg_g_at_savitsky_trim"] = at_savitsky["cg_g"]
                row["sb_bow_g_at_savitsky_trim"] = at_savitsky["bow_g"]
                row["outside_range_savitsky_trim"] = savitsky_brown_outside_range(
                    hull, speed, hs, at_savitsky["savitsky_trim_deg"])
                if row["status"] == "ok":
                    ours = savitsky_brown_accelerations(hull, speed, hs, trim_deg=row["mean_trim_deg"])
                    row["sb_cg_g_at_our_trim"] = ours["cg_g"]
                    row["sb_bow_g_at_our_trim"] = ours["bow_g"]
                    row["outside_range_our_trim"] = savitsky_brown_outside_range(
                        hull, speed, hs, row["mean_trim_deg"])
            except ImportError:
                pass
            rows.append(row)
    return rows


def seaway_comparison_text(rows: list[dict]) -> str:
    """A Markdown table of :func:`seaway_comparison` rows (ours beside Savitsky & Brown) with notes."""

    def f(v, fmt="{:.2f}"):
        return "—" if v is None else fmt.format(v)

    if not rows:
        return "Irregular head seas: no conditions."
    r0 = rows[0]
    lines = [
        f"Irregular head seas: Fridsma 20°, L/b = 5, C_Δ = 0.608, LCG {r0['lcg_from_stem']:g} L from the stem, "
        f"towed; Pierson–Moskowitz, fully developed T_p; {r0['duration_s']:.0f} s of record per condition "
        f"(model scale), seed {r0['seed']}; Zarnick's coefficients, {model_label(r0.get('model', 'v1'))}. "
        "A1/10 = average of the 1/10 highest "
        "impact peaks (g above the static 1 g), ours against Savitsky & Brown (1976) through openplaning "
        "0.4.9, once at Savitsky's calm-water trim τ_S (as get_seaway_behavior() applies it) and once at "
        "our mean trim in the waves τ_w.",
        "",
        "| bow | H1/3/b | V/√L | trim calm / waves (°) | τ_S (°) | CG A1/10 ours | S&B @τ_S | S&B @τ_w |"
        " bow A1/10 ours | S&B @τ_S | S&B @τ_w | impacts (bow) | deck under | note |",
        "|---|---|---|---|---|---|---|---|---|---|---|---|---|---|",
    ]
    for r in rows:
        ok = r["status"] == "ok"
        notes = []
        if not ok:
            notes.append(r["status"])
        elif r.get("outside_range_our_trim"):
            notes.append("τ_w outside S&B: " + ", ".join(r["outside_range_our_trim"]))
        if r.get("outside_range_savitsky_trim"):
            notes.append("τ_S outside S&B: " + ", ".join(r["outside_range_savitsky_trim"]))
        if ok and r["mean_trim_deg"] < 0.0:
            notes.append(f"nose-down, min trim {r['min_trim_deg']:.0f}°")
        trim = f"{f(r['calm_trim_deg'])} / {f(r.get('mean_trim_deg') if ok else None)}"
        # S&B is linear in τ: at a negative mean trim it gives negative accelerations; not shown.
        sb_w = ok and r["mean_trim_deg"] > 0.0
        deck = f"{100.0 * r['deck_immersed_fraction']:.1f} %" if ok else "—"
        lines.append(
            f"| {r['bow']} | {r['wave_height_over_beam']:g} | {r['speed_length_ratio']:g} | {trim} | "
            f"{f(r['savitsky_trim_deg'])} | {f(r.get('a1_10_cg_g') if ok else None)} | "
            f"{f(r['sb_cg_g_at_savitsky_trim'])} | {f(r['sb_cg_g_at_our_trim'] if sb_w else None)} | "
            f"{f(r.get('a1_10_bow_g') if ok else None)} | {f(r['sb_bow_g_at_savitsky_trim'])} | "
            f"{f(r['sb_bow_g_at_our_trim'] if sb_w else None)} | {r.get('n_impacts_bow', '—') if ok else '—'} | "
            f"{deck} | "
            f"{'; '.join(notes)} |"
        )
    lowpass = next((r["lowpass_hz"] for r in rows if r.get("lowpass_hz")), None)
    wall = sum(r["wall_s"] for r in rows)
    lines += [
        "",
        f"Impact peaks low-passed at {f(lowpass, '{:.1f}')} Hz (10 Hz at 10 m, Froude-scaled); the bow sensor "
        "stands 0.1 L aft of the stem. S&B's regression scatters by about ±25 % about its own data; it is "
        "linear in τ, so the two S&B columns differ by τ_w/τ_S (not shown where τ_w ≤ 0). 'deck under' is "
        "the fraction of control steps with the kernel's deck-immersion diagnostic above zero (deck below the "
        f"local water surface, outside the strip theory's validity). Wall time of the runs: {wall:.0f} s.",
    ]
    return "\n".join(lines)


# The towing-tank conditions of Fridsma (1971) where the first release failed: (V/√L, H1/3/b, LCG from the stem).
SEVERE_CONDITIONS = ((6.0, 0.444, 0.64), (4.0, 0.667, 0.592))


def _severe_condition(vl: float, hs_b: float, lcg: float):
    """Fridsma's 20° model at V/√L ``vl`` and LCG ``lcg`` (fraction of L from the stem) in his irregular
    sea of H1/3 = ``hs_b`` beams, T_p = 15.63 √(H1/3/g): (hull, speed m/s, H1/3 m, T_p s, weight N)."""
    hull = fridsma(20.0, lcg)
    hs = hs_b * hull.beam_m
    return (hull, hull.speed_from_speed_length_ratio(vl), hs, 15.63 * math.sqrt(hs / GRAVITY),
            hull.mass_kg * GRAVITY)


def severe_seas(conditions=SEVERE_CONDITIONS, *, duration_s: float = 300.0, seeds=(0, 1, 2),
                audit_s: float = 10.0, n_strips: int = 40, model: str = LATEST_MODEL) -> list[dict]:
    """Survival, launches and energy balance of the towed Fridsma 20° model in the severe towing-tank seas.

    Each condition runs under Zarnick's exit rule (the default) and the first release's clipped-flux rule
    (non-physical, the ``-v0`` model): ``duration_s`` of record per seed in a Pierson–Moskowitz sea of
    T_p = 15.63 √(H1/3/g) (Fridsma's), and one energy audit (:func:`planing_env.energy.audit`,
    ``audit_s`` of record, 30 components, seed 0). Per rule and condition: runs that finished, the
    largest CG rise above its median (m) and pitch (°), the worst low-passed bow peak, the mean and A1/10
    of the bow and CG impact peaks, the share of time airborne and the number of launches (the whole keel
    leaving the water), the mean tow force over the weight and, from the audit, the exit flux's work and
    the smallest dissipation rate (negative: the water created energy).

    The runs take the integrator of the model version ``model`` but never its empirical added resistance:
    the table compares the strip theory's OWN R_AW with Savitsky & Brown's, which v2's term would put into
    the tow force (a circular comparison). The audits are RK4 (:func:`planing_env.energy.audit`).
    """
    rows = []
    for vl, hs_b, lcg in conditions:
        hull, speed, hs, tp, weight = _severe_condition(vl, hs_b, lcg)
        calm = calm_water_equilibrium(hull, speed, ZARNICK, n_strips=n_strips)
        # Savitsky & Brown's (1976) R_AW: the yardstick, and what the opt-in empirical term adds to a towed
        # hull's tow force (exactly, at every step, with the motions unchanged: a test checks it).
        sb_over_weight = savitsky_brown(hull, speed, hs) / weight
        for rule, coefficients in (("zarnick", ZARNICK), ("clipped-flux (v0)", RELEASE_0_1)):
            runs = []
            for seed in seeds:
                # the model's integrator, without its empirical term: this R_AW is the strip theory's own
                hist = simulate(hull, IrregularSea("pm", hs, tp), duration_s=duration_s, speed_mps=speed,
                                towed=True, coefficients=coefficients, n_strips=n_strips, rng=seed, model=model,
                                added_resistance="none")
                rise = -(hist.cg_depth_m - np.median(hist.cg_depth_m))
                stats = seakeeping_statistics(hist, transient_s=min(5.0, 0.5 * hist.time_s[-1]), hull=hull)
                dry = hist.diagnostic("wetted_keel_length_m") <= 0.0
                runs.append({
                    "ok": hist.status == STATUS_OK, "end_s": float(hist.time_s[-1]), "message": hist.message,
                    "rise": float(rise.max()), "pitch": float(np.degrees(np.abs(hist.pitch_rad).max())),
                    "launches": int(np.sum(dry[1:] & ~dry[:-1])), **stats,
                    "tow": float(hist.diagnostic("tow_force_N").mean() / weight),
                })
            sea = IrregularSea("pm", hs, tp, n_components=30)
            audit = energy.audit(hull, sea, duration_s=audit_s, speed_mps=speed, coefficients=coefficients,
                                 n_strips=n_strips, rng=0)
            rows.append({
                "model": model,
                "speed_length_ratio": vl, "wave_height_over_beam": hs_b, "lcg_from_stem": lcg, "exit_rule": rule,
                "runs": len(runs), "finished": sum(r["ok"] for r in runs),
                "failures": [f"seed {s}: {r['message']} at {r['end_s']:.0f} s" for s, r in zip(seeds, runs)
                             if not r["ok"]],
                "max_cg_rise_m": max(r["rise"] for r in runs), "max_pitch_deg": max(r["pitch"] for r in runs),
                "max_bow_g": max(r["max_bow_g"] for r in runs),
                "mean_peak_bow_g": float(np.mean([r["mean_peak_bow_g"] for r in runs])),
                "a1_10_bow_g": float(np.mean([r["a1_10_bow_g"] for r in runs])),
                "mean_peak_cg_g": float(np.mean([r["mean_peak_cg_g"] for r in runs])),
                "a1_10_cg_g": float(np.mean([r["a1_10_cg_g"] for r in runs])),
                "airborne_share": float(np.mean([r["airborne_share"] for r in runs])),
                "launches": int(sum(r["launches"] for r in runs)),
                "added_resistance_over_weight": float(np.mean([r["tow"] for r in runs]) - calm.resistance_N / weight),
                "savitsky_brown_added_resistance_over_weight": sb_over_weight,
                "exit_flux_work_J": audit.work_J["flux_exit"],
                "min_dissipation_W": float(audit.dissipation_W.min()),
                "audit_closure": audit.closure_error,
                "duration_s": duration_s,
            })
    return rows


def severe_seas_text(rows: list[dict]) -> str:
    """A Markdown table of :func:`severe_seas`."""
    model = rows[0].get("model", "v1")  # (rows written before the field: v1)
    lines = [
        "Severe seas: Fridsma 20°, towed, Pierson–Moskowitz T_p = 15.63 √(H1/3/g), "
        f"{rows[0]['duration_s']:.0f} s per seed at model scale; model {model}'s integrator "
        f"({model_version(model).integrator.upper()}) without the empirical added resistance. Peaks "
        "low-passed (one per impact); energy from a 10 s audit (30 components, RK4).",
        "",
        "| V/√L | H1/3/b | exit rule | finished | max CG rise (m) | max pitch (°) | max bow (g) | bow mean / A1/10 (g) "
        "| CG mean / A1/10 (g) | airborne | launches | R_AW/W: strip theory / with the empirical term / S&B "
        "| exit-flux work (J) | min dissipation (W) |",
        "|---|---|---|---|---|---|---|---|---|---|---|---|---|---|",
    ]
    for r in rows:
        strip = r["added_resistance_over_weight"]
        sb = r.get("savitsky_brown_added_resistance_over_weight")
        with_term = f"{strip + sb:+.3f}" if sb is not None and r["exit_rule"] == "zarnick" else "—"
        sb = f"{sb:+.3f}" if sb is not None else "—"
        lines.append(
            f"| {r['speed_length_ratio']:g} | {r['wave_height_over_beam']:g} | {r['exit_rule']} | "
            f"{r['finished']}/{r['runs']} | {r['max_cg_rise_m']:.3f} | {r['max_pitch_deg']:.1f} | "
            f"{r['max_bow_g']:.1f} | {r['mean_peak_bow_g']:.2f} / {r['a1_10_bow_g']:.2f} | "
            f"{r['mean_peak_cg_g']:.2f} / {r['a1_10_cg_g']:.2f} | {100 * r['airborne_share']:.1f} % | "
            f"{r['launches']} | {strip:+.3f} / {with_term} / {sb} | {r['exit_flux_work_J']:.2f} | "
            f"{r['min_dissipation_W']:.3g} |"
        )
    fails = [f"{r['exit_rule']} at V/√L {r['speed_length_ratio']:g}: " + "; ".join(r["failures"])
             for r in rows if r["failures"]]
    if fails:
        lines += ["", "Failures: " + " | ".join(fails)]
    lines += ["", "R_AW: mean tow force in the sea less the calm-water resistance, over the weight, with the "
              "empirical term off (the strip theory's own, near zero or negative; docs/physics.md §6); the "
              "empirical term (`added_resistance=\"savitsky-brown\"`, on in the v2 model as its extrapolated "
              "form) adds Savitsky & Brown's (1976) regression, the last figure, to the tow force."]
    return "\n".join(lines)


def savitsky_brown_added_resistance(hull: Hull, speed_mps: float, hs_m: float) -> float:
    """Savitsky & Brown's (1976) added resistance in irregular head seas (N), from openplaning's
    ``get_seaway_behavior()`` at Savitsky's calm-water trim (their regressions at V/√L 2, 4 and 6,
    interpolated). Raises ImportError without openplaning. The package's own implementation, which the
    kernel can apply (opt-in), is :func:`planing_env.added_resistance.savitsky_brown`."""
    return float(savitsky_condition(hull, speed_mps, h_sig_m=hs_m).R_AW)


def energy_method_added_resistance(conditions=SEVERE_CONDITIONS, *, duration_s: float = 100.0, seeds=(0, 1, 2),
                                   n_strips: int = 40) -> list[dict]:
    """The added resistance of the towed Fridsma 20° model in the severe seas, from the strip theory's tow
    force and from the energy the hull leaves in the water (docs/physics.md §6).

    Per condition (V/√L, H1/3/b, LCG from the stem; Pierson–Moskowitz, T_p = 15.63 √(H1/3/g)), an energy
    audit (:func:`planing_env.energy.audit`) of ``duration_s`` per seed, after a transient of
    20 √(L/g), and one of calm water. Reports, over the weight W: the strip theory's R_AW (mean tow
    force − calm resistance); the extra wake power ΔD = ⟨∫ d dξ + U e(transom)⟩_waves − D_calm (W); the
    radiated-energy estimate of Gerritsma & Beukelman (1972), R_AW = (k/ω_e) ΔD, at the spectral peak
    and with k/ω_e weighted by the component variances; the bound ΔD/U (all of the extra energy paid
    by the tow); and Savitsky & Brown's (1976) R_AW when openplaning is installed. The G&B estimate is
    a diagnostic, not a force of the model.
    """
    rows = []
    for vl, hs_b, lcg in conditions:
        hull, speed, hs, tp, weight = _severe_condition(vl, hs_b, lcg)
        transient = 20.0 * math.sqrt(hull.length_m / GRAVITY)
        calm = energy.audit(hull, None, duration_s=0.2, speed_mps=speed, n_strips=n_strips)
        calm_wake = float(calm.wake_power_W.mean())
        calm_tow = float(calm.tow_N.mean())
        sea = IrregularSea("pm", hs, tp)
        per_seed = []
        for seed in seeds:
            a = energy.audit(hull, sea, duration_s=duration_s + transient, speed_mps=speed, n_strips=n_strips,
                             rng=seed)
            m = a.time_s >= transient
            comps = sea.components(np.random.default_rng(seed))
            amp2, k = comps[:, WC_AMPLITUDE] ** 2, comps[:, WC_WAVENUMBER]
            per_seed.append({
                "ok": a.status == STATUS_OK,
                "tow": float(a.tow_N[m].mean()),
                "wake": float(a.wake_power_W[m].mean()),
                "wave_power": float(a.wave_power_W[m].mean()),
                "k_over_we": float(np.sum(amp2 * k / (comps[:, WC_OMEGA] + k * speed)) / np.sum(amp2)),
            })
        omega_p = 2.0 * math.pi / tp
        k_p = omega_p**2 / GRAVITY
        k_over_we_peak = k_p / (omega_p + k_p * speed)
        k_over_we = float(np.mean([r["k_over_we"] for r in per_seed]))
        delta_wake = float(np.mean([r["wake"] for r in per_seed])) - calm_wake
        try:
            sb = savitsky_brown_added_resistance(hull, speed, hs) / weight
        except ImportError:
            sb = None
        rows.append({
            "speed_length_ratio": vl, "wave_height_over_beam": hs_b, "lcg_from_stem": lcg,
            "finished": sum(r["ok"] for r in per_seed), "runs": len(per_seed), "duration_s": duration_s,
            "calm_resistance_over_weight": calm_tow / weight,
            "strip_theory_over_weight": float(np.mean([r["tow"] for r in per_seed])) / weight - calm_tow / weight,
            "calm_wake_power_W": calm_wake,
            "extra_wake_power_W": delta_wake,
            "wave_power_W": float(np.mean([r["wave_power"] for r in per_seed])),
            "k_over_omega_e_peak": k_over_we_peak,
            "k_over_omega_e_weighted": k_over_we,
            "gerritsma_beukelman_peak_over_weight": k_over_we_peak * delta_wake / weight,
            "gerritsma_beukelman_weighted_over_weight": k_over_we * delta_wake / weight,
            "wake_over_speed_over_weight": delta_wake / speed / weight,
            "savitsky_brown_over_weight": sb,
        })
    return rows


def wave_radiation_estimate(hull: Hull, speed_mps: float, sea, *, duration_s: float, seed: int = 0,
                            amplitude_ratio: float = 1.0, n_strips: int = 40) -> dict:
    """The part of Gerritsma & Beukelman's (1972) added resistance that the 2D+t sections cannot have: the
    free-surface waves a heaving section radiates (the sections' added mass is the infinite-frequency one).

    A towed record (after 20 √(L/g)); at every control step the relative normal velocity V of each wet
    node (docs/physics.md §3) less its mean over the record; the 2D wave damping at the spectral peak's
    encounter frequency from the energy flux of the radiated waves, N' = ρ g² Ā²/ω_e³ (Ā: radiated wave
    amplitude over heave amplitude, both sides), and R_AW = (k/ω_e) ⟨∫ N' V'² dξ⟩. Ā is not computed: it
    is taken as ``amplitude_ratio``, of order one for shallow sections at these frequencies, so the
    result is an order of magnitude, not a prediction. Returns the radiated power (W), R_AW (N) and the
    mean wetted length (m).
    """
    comps, _ = _components(sea, seed, speed_mps)
    transient = 20.0 * math.sqrt(hull.length_m / GRAVITY)
    # v1 (RK4): the model docs/physics.md §6 quotes it on (a component array takes no empirical term)
    hist = simulate(hull, comps, duration_s=duration_s + transient, speed_mps=speed_mps, towed=True,
                    coefficients=ZARNICK, n_strips=n_strips, model="v1")
    nodes = pack(hull, ZARNICK, n_strips=n_strips, towed_speed_mps=speed_mps).nodes
    xi, zeta, slope = nodes[NODE_XI], nodes[NODE_KEEL_ZETA], nodes[NODE_KEEL_SLOPE]
    m = len(xi)
    weight = np.full(m, xi[1] - xi[0])
    weight[[0, -1]] *= 0.5
    keep = hist.control_time_s >= transient
    states, times = hist.states[keep], hist.control_time_s[keep]
    kin = np.zeros((N_KIN, m))
    v = np.zeros((len(times), m))
    wet = np.zeros((len(times), m), bool)
    for i, (y, t) in enumerate(zip(states, times)):
        s, c = math.sin(y[S_PITCH]), math.cos(y[S_PITCH])
        kinematics_direct(comps, len(comps), y[S_X] + xi[0] * c + zeta[0] * s, (xi[1] - xi[0]) * c, t, m, kin)
        wet[i] = (y[S_Z] - xi * s + zeta * c + kin[KIN_ETA]) / c > 0.0
        u_along = y[S_U] * c - y[S_W] * s
        v[i] = y[S_U] * s + y[S_W] * c - xi * y[S_Q] + kin[KIN_WZ] * c + u_along * slope
    mean_v = np.array([v[wet[:, j], j].mean() if wet[:, j].any() else 0.0 for j in range(m)])
    v2 = np.mean(np.sum(wet * (v - mean_v) ** 2 * weight, axis=1))  # ⟨∫ V'² dξ⟩ over the wet nodes, m³/s²
    omega = 2.0 * math.pi / sea.peak_period_s
    k = omega**2 / GRAVITY
    omega_e = omega + k * speed_mps
    power = hull.water_density_kg_m3 * GRAVITY**2 * amplitude_ratio**2 / omega_e**3 * v2
    return {"status": hist.status, "radiated_power_W": float(power), "added_resistance_N": float(k / omega_e * power),
            "mean_wetted_length_m": float(np.mean(np.sum(wet * weight, axis=1)))}
