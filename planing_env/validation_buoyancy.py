"""The buoyancy's direction (``Coefficients.buoyancy_direction``) measured: each variant against Savitsky and
Fridsma in calm water, against Fridsma's regular-wave responses, by its added resistance in a severe sea and
by an energy audit, and judged by the criteria a variant must meet to replace Zarnick's vertical buoyancy
(``planing-env validate --buoyancy``; docs/physics.md §4).
"""

from __future__ import annotations

import math

import numpy as np

from . import energy
from .equilibrium import calm_water_equilibrium
from .hull import fridsma
from .hydrodynamics import ZARNICK, Coefficients
from .layout import STATUS_OK
from .models import LATEST_MODEL
from .seaway import IrregularSea
from .simulation import simulate
from .units import GRAVITY
from .validation import _cell, calm_water_comparison, response_comparison
from .validation_seas import SEVERE_CONDITIONS, _severe_condition

BUOYANCY_VARIANTS = (
    ("vertical", ZARNICK),
    ("keel-normal", Coefficients(buoyancy_direction="keel-normal")),
    # The bottom pressure alone: a prismatic bottom takes no force along ξ, and the surge Froude–Krylov
    # force is the transom face's share of the closed-surface (Gauss) integral, absent when it is dry.
    ("keel-normal, no surge FK", Coefficients(buoyancy_direction="keel-normal", surge_froude_krylov=False)),
)
# The criteria a buoyancy variant must meet to replace Zarnick's vertical one (the PlaningHull-v2 issue):
# calm resistance within 15% of Savitsky over V/√L 2–6 and within 10% of Fridsma's measured 0.158 W at
# V/√L 4, trim within 1.5° of Savitsky, and regular-wave mean errors against Fridsma no worse than vertical's.
BUOYANCY_CRITERIA = {"savitsky_resistance_rel": 0.15, "fridsma_resistance_rel": 0.10, "savitsky_trim_deg": 1.5}
BUOYANCY_RATIOS = (2.0, 3.0, 4.0, 5.0, 6.0)
BUOYANCY_RAO_KEYS = ("heave_ratio", "pitch_ratio", "cg_acc_g", "bow_acc_g")


def fridsma_mean_errors(responses: list[dict]) -> dict:
    """Mean absolute error of :func:`response_comparison` rows against Fridsma's measurements, per response
    (heave ratio, pitch ratio, CG and bow accelerations in g), over the wavelengths he measured."""
    out = {}
    for key in BUOYANCY_RAO_KEYS:
        errors = [abs(r[key] - r["fridsma_" + key]) for r in responses if r.get("fridsma_" + key) is not None]
        out[key] = float(np.mean(errors)) if errors else None
    return out


def buoyancy_direction_comparison(variants=BUOYANCY_VARIANTS, *, ratios=BUOYANCY_RATIOS, seeds=(0, 1, 2),
                                  duration_s: float = 100.0, audit_s: float = 12.0, n_strips: int = 40,
                                  model: str = LATEST_MODEL) -> dict:
    """Each buoyancy variant on the Fridsma 20° model, measured against the criteria of ``BUOYANCY_CRITERIA``.

    Per variant (a name and its Coefficients): the calm-water rows of :func:`calm_water_comparison` (LCG
    0.59 L, towed; Savitsky through openplaning, Fridsma at V/√L 4) over ``ratios``, with the hand
    calculation of the keel-normal drag at each equilibrium, B_V tan θ (B_V the buoyancy's vertical part);
    the regular-wave responses of :func:`response_comparison` and their mean errors against Fridsma; the
    strip theory's own mean added resistance in the severe irregular sea (V/√L 4, H1/3 = 0.667 b, LCG
    0.592 L, Pierson–Moskowitz T_p = 15.63 √(H1/3/g), towed): mean tow force over ``duration_s`` per seed
    after a transient of 20 √(L/g), less the calm resistance, over W; and an energy audit of ``audit_s``
    in the rough tank sea (V/√L 6, H1/3 = 0.444 b, LCG 0.64 L, 30 components, seed 0). The responses and
    the irregular runs take the integrator of the model version ``model``, never its empirical added
    resistance (the R_AW judged is the strip theory's own); the audit is RK4.
    Returns {"model", "criteria", "variants": [...], "verdicts": {name: {criterion: (value, passed)}}}.
    """
    out = []
    for name, coefficients in variants:
        calm = calm_water_comparison(ratios=ratios, n_strips=n_strips, coefficients=coefficients)
        for row in calm:
            row["buoyancy_drag_hand_over_weight"] = row["buoyancy_share"] * math.tan(math.radians(row["trim_deg"]))
        responses = response_comparison(n_strips=n_strips, coefficients=coefficients, model=model)
        vl, hs_b, lcg = SEVERE_CONDITIONS[1]
        hull, speed, hs, tp, weight = _severe_condition(vl, hs_b, lcg)
        calm_r = calm_water_equilibrium(hull, speed, coefficients, n_strips=n_strips).resistance_N
        transient = 20.0 * math.sqrt(hull.length_m / GRAVITY)
        added = []
        for seed in seeds:
            hist = simulate(hull, IrregularSea("pm", hs, tp), duration_s=duration_s + transient, speed_mps=speed,
                            towed=True, coefficients=coefficients, n_strips=n_strips, rng=seed, model=model,
                            added_resistance="none")  # the strip theory's own R_AW, not the empirical term
            keep = hist.control_time_s >= transient
            added.append({"seed": seed, "ok": hist.status == STATUS_OK,
                          "added_resistance_over_weight":
                              float(hist.diagnostic("tow_force_N")[keep].mean() - calm_r) / weight})
        tank_hull = fridsma(20.0, 0.64)
        tank_speed = tank_hull.speed_from_speed_length_ratio(6.0)
        tank_hs = 0.444 * tank_hull.beam_m
        audit = energy.audit(tank_hull, IrregularSea("pm", tank_hs, 15.63 * math.sqrt(tank_hs / GRAVITY),
                                                     n_components=30),
                             duration_s=audit_s, speed_mps=tank_speed, coefficients=coefficients,
                             n_strips=n_strips, rng=0)
        out.append({
            "name": name,
            "buoyancy_direction": coefficients.buoyancy_direction,
            "surge_froude_krylov": coefficients.surge_froude_krylov,
            "calm_water": calm,
            "responses": responses,
            "fridsma_mean_errors": fridsma_mean_errors(responses),
            "irregular": {"speed_length_ratio": vl, "wave_height_over_beam": hs_b, "lcg_from_stem": lcg,
                          "duration_s": duration_s, "seeds": added,
                          "mean_added_resistance_over_weight":
                              float(np.mean([a["added_resistance_over_weight"] for a in added]))},
            "energy_audit": {"speed_length_ratio": 6.0, "wave_height_over_beam": 0.444, "duration_s": audit_s,
                             "status": audit.status, "closure_error": audit.closure_error,
                             "min_dissipation_W": float(audit.dissipation_W.min()),
                             "buoyancy_work_J": audit.work_J["buoyancy"]},
        })
    return {"model": model, "criteria": dict(BUOYANCY_CRITERIA), "variants": out, "verdicts": _buoyancy_verdicts(out)}


def _buoyancy_verdicts(variants: list[dict]) -> dict:
    """Each variant against the criteria: {name: {criterion: [value, passed]}}; the RAO criterion compares
    each mean error with the first variant's (the vertical reference)."""
    crit = BUOYANCY_CRITERIA
    reference = variants[0]["fridsma_mean_errors"]
    verdicts = {}
    for v in variants:
        rows = [r for r in v["calm_water"] if r.get("savitsky_resistance_over_weight") is not None]
        rel = max((r["resistance_over_weight"] / r["savitsky_resistance_over_weight"] - 1.0 for r in rows), key=abs,
                  default=None)
        trim = max((r["trim_deg"] - r["savitsky_trim_deg"] for r in rows), key=abs, default=None)
        fr = [r for r in v["calm_water"] if r.get("fridsma_resistance_over_weight") is not None]
        fr_rel = fr[0]["resistance_over_weight"] / fr[0]["fridsma_resistance_over_weight"] - 1.0 if fr else None
        errors = v["fridsma_mean_errors"]
        # V/√L 2 (C_V 1.3) lies below the model's stated range (C_V ≥ 1.5, docs/physics.md §6): also from 3 on.
        rel3 = max((r["resistance_over_weight"] / r["savitsky_resistance_over_weight"] - 1.0 for r in rows
                    if r["speed_length_ratio"] >= 3.0), key=abs, default=None)
        verdict = {
            "savitsky_resistance_worst_rel": [rel, rel is not None and abs(rel) <= crit["savitsky_resistance_rel"]],
            "savitsky_resistance_worst_rel_from_3": [
                rel3, rel3 is not None and abs(rel3) <= crit["savitsky_resistance_rel"]],
            "savitsky_trim_worst_deg": [trim, trim is not None and abs(trim) <= crit["savitsky_trim_deg"]],
            "fridsma_resistance_rel": [fr_rel, fr_rel is not None and abs(fr_rel) <= crit["fridsma_resistance_rel"]],
        }
        for key in BUOYANCY_RAO_KEYS:
            verdict[f"fridsma_{key}_mean_error"] = [errors[key], errors[key] <= reference[key] + 1e-12]
        verdict["meets_all"] = all(ok for k, (_, ok) in verdict.items() if k != "savitsky_resistance_worst_rel_from_3")
        verdicts[v["name"]] = verdict
    return verdicts


def buoyancy_direction_text(result: dict) -> str:
    """Markdown tables of :func:`buoyancy_direction_comparison`: every figure side by side per variant."""
    variants = result["variants"]
    names = [v["name"] for v in variants]
    lines = ["Buoyancy direction: Fridsma 20°, towed, LCG 0.59 L; calm water against Savitsky (openplaning) and "
             f"Fridsma's 0.158 W at V/√L 4; model {result.get('model', 'v1')}'s integrator, the strip theory alone",
             "",
             "| V/√L | Savitsky trim (°) | R/W | "
             + " | ".join(f"{n}: trim (°), R/W, vs Savitsky" for n in names) + " |",
             "|---|---|---|" + "---|" * len(names)]
    for k, row in enumerate(variants[0]["calm_water"]):
        cells = []
        for v in variants:
            r = v["calm_water"][k]
            sr = r.get("savitsky_resistance_over_weight")
            cells.append(f"{r['trim_deg']:.2f}, {r['resistance_over_weight']:.4f}, "
                         f"{_cell(None if sr is None else r['resistance_over_weight'] / sr - 1.0, '{:+.1%}')}")
        lines.append(f"| {row['speed_length_ratio']:g} | {_cell(row.get('savitsky_trim_deg'), '{:.2f}')} | "
                     f"{_cell(row.get('savitsky_resistance_over_weight'), '{:.4f}')} | " + " | ".join(cells) + " |")
    lines += ["", "| figure | " + " | ".join(names) + " |", "|---|" + "---|" * len(names)]

    def add(label, values):
        lines.append(f"| {label} | " + " | ".join(values) + " |")

    verdicts = result["verdicts"]
    crit = result["criteria"]
    add(f"worst R vs Savitsky, V/√L 2–6 (≤ {crit['savitsky_resistance_rel']:.0%})",
        [f"{verdicts[n]['savitsky_resistance_worst_rel'][0]:+.1%} "
         f"{'meets' if verdicts[n]['savitsky_resistance_worst_rel'][1] else 'fails'}" for n in names])
    add("the same from V/√L 3 (V/√L 2 is below the model's C_V ≥ 1.5)",
        [f"{verdicts[n]['savitsky_resistance_worst_rel_from_3'][0]:+.1%} "
         f"{'meets' if verdicts[n]['savitsky_resistance_worst_rel_from_3'][1] else 'fails'}" for n in names])
    add(f"worst trim vs Savitsky (≤ {crit['savitsky_trim_deg']:g}°)",
        [f"{verdicts[n]['savitsky_trim_worst_deg'][0]:+.2f}° "
         f"{'meets' if verdicts[n]['savitsky_trim_worst_deg'][1] else 'fails'}" for n in names])
    add(f"R vs Fridsma 0.158 W at V/√L 4 (≤ {crit['fridsma_resistance_rel']:.0%})",
        [f"{verdicts[n]['fridsma_resistance_rel'][0]:+.1%} "
         f"{'meets' if verdicts[n]['fridsma_resistance_rel'][1] else 'fails'}" for n in names])
    for key in BUOYANCY_RAO_KEYS:
        ref = verdicts[names[0]][f"fridsma_{key}_mean_error"][0]
        add(f"mean error vs Fridsma, {key} (≤ {names[0]}'s)",
            [f"{verdicts[n][f'fridsma_{key}_mean_error'][0]:.4f}"
             + ("" if n == names[0] else f" ({verdicts[n][f'fridsma_{key}_mean_error'][0] - ref:+.4f}, "
                f"{'meets' if verdicts[n][f'fridsma_{key}_mean_error'][1] else 'fails'})") for n in names])
    base = {r["speed_length_ratio"]: r["resistance_over_weight"] for r in variants[0]["calm_water"]}
    add("calm ΔR/W against vertical, V/√L 4: measured / hand B_V tan θ",
        [" / ".join(f"{r['resistance_over_weight'] - base[4.0]:+.4f}" if i == 0 else
                    f"{r['buoyancy_drag_hand_over_weight'] if v['buoyancy_direction'] != 'vertical' else 0.0:+.4f}"
                    for i in (0, 1))
         for v in variants for r in v["calm_water"] if r["speed_length_ratio"] == 4.0])
    add("R_AW/W, V/√L 4, H1/3 0.667 b: mean (per seed)",
        [f"{v['irregular']['mean_added_resistance_over_weight']:+.4f} ("
         + ", ".join(f"{a['added_resistance_over_weight']:+.4f}" + ("" if a["ok"] else " stopped")
                     for a in v["irregular"]["seeds"]) + ")" for v in variants])
    add("energy audit, V/√L 6, H1/3 0.444 b: closure error, min dissipation (W)",
        [f"{v['energy_audit']['closure_error']:.1e}, {v['energy_audit']['min_dissipation_W']:.3g}" for v in variants])
    add("meets every criterion", ["yes" if verdicts[n]["meets_all"] else "no" for n in names])
    return "\n".join(lines)
