"""The fidelity report: the model against Fridsma's (1969) measurements, Zarnick's (1978) computation and
Savitsky's (1964) method (through the ``openplaning`` package).

``planing-env validate`` (or :func:`run_validation`) computes every comparison and writes a folder with
``report.md``, ``report.json`` and PNG plots. The tests assert the same numbers with stated tolerances.
Every comparison runs the model version under validation (``--model``, default the newest,
:data:`planing_env.models.LATEST_MODEL`), which the report records.
"""

from __future__ import annotations

import json
import math
import warnings
from dataclasses import dataclass, field
from datetime import date
from importlib import resources
from pathlib import Path

import numpy as np

from ._version import __version__
from .equilibrium import calm_water_equilibrium
from .hull import Hull, fridsma
from .hydrodynamics import ZARNICK
from .models import LATEST_MODEL, add_model_argument, model_label, model_version
from .simulation import regular_wave_response

FRIDSMA_FILE = "fridsma1969_20deg_vl4.json"
CALM_WATER_SPEED_LENGTH_RATIOS = (3.0, 3.5, 4.0, 4.5, 5.0, 5.5, 6.0)


def fridsma_data() -> dict:
    """The shipped copy of ``fridsma1969_20deg_vl4.json`` (Fridsma's measurements, Zarnick's computation)."""
    text = resources.files("planing_env.data").joinpath(FRIDSMA_FILE).read_text()
    return json.loads(text)


def fridsma_case() -> tuple[Hull, float, float, dict]:
    """The hull (prismatic bow, as Zarnick computed it), speed (m/s), wave height (m) and data of the case."""
    data = fridsma_data()
    model = data["model"]
    hull = fridsma(
        model["deadrise_deg"],
        model["lcg_from_stem_over_length"],
        bow="prismatic",
        gyradius_over_length=model["pitch_radius_of_gyration_over_length"],
    )
    speed = hull.speed_from_speed_length_ratio(data["condition"]["speed_length_ratio_kn_per_sqrt_ft"])
    height = data["condition"]["wave_height_over_beam"] * hull.beam_m
    return hull, speed, height, data


def response_comparison(n_strips: int = 40, substep_s: float | None = None, hull: Hull | None = None,
                        coefficients=ZARNICK, model: str = LATEST_MODEL) -> list[dict]:
    """Our regular-wave responses beside Fridsma's measurements and Zarnick's computation, on the model
    version ``model`` (in a regular wave its integrator)."""
    base, speed, height, data = fridsma_case()
    hull = hull or base
    measured = {row[0]: row for row in data["fridsma_measured"]}
    zarnick = {row[0]: row for row in data["zarnick_computed"]}
    ratios = sorted(set(measured) | set(zarnick))
    points = regular_wave_response(hull, speed, height, ratios, coefficients=coefficients, n_strips=n_strips,
                                   substep_s=substep_s, model=model)
    rows = []
    for p in points:
        r = p.wavelength_over_length
        m = measured.get(r)
        z = zarnick.get(r)
        rows.append({
            "wavelength_over_length": r,
            "heave_ratio": p.heave_ratio,
            "pitch_ratio": p.pitch_ratio,
            "cg_acc_g": p.cg_acc_g,
            "bow_acc_g": p.bow_acc_g,
            "mean_trim_deg": p.mean_trim_deg,
            "zarnick_heave_ratio": z[1] if z else None,
            "zarnick_pitch_ratio": z[2] if z else None,
            "fridsma_heave_ratio": m[1] if m else None,
            "fridsma_pitch_ratio": m[2] if m else None,
            "fridsma_cg_acc_g": m[3] if m else None,
            "fridsma_bow_acc_g": m[4] if m else None,
        })
    return rows


def savitsky_condition(hull: Hull, speed_mps: float, tab_chord_m: float = 0.0, tab_span_ratio: float = 0.0,
                       tab_deg: float = 0.0, h_sig_m: float | None = None, wetted_lengths_type: int = 1,
                       hull_roughness_m: float = 0.0):
    """Savitsky's steady planing condition of a prismatic hull, from the ``openplaning`` package.

    Returns the ``openplaning.PlaningBoat`` after ``get_steady_trim()`` and ``get_forces()`` (and
    ``get_seaway_behavior()`` if ``h_sig_m`` is given), or raises ImportError if the peer is missing.
    ``hull_roughness_m`` is openplaning's average hull roughness (0: smooth, as a towing-tank model;
    openplaning's own default is 150e-6 m).
    """
    with warnings.catch_warnings():
        warnings.simplefilter("ignore")
        from openplaning import PlaningBoat

        boat = PlaningBoat(
            speed_mps,
            hull.displacement_N,
            hull.beam_m,
            hull.lcg_m,
            hull.vcg_m,
            hull.pitch_gyradius_m,
            math.degrees(hull.transom_deadrise_rad),
            math.degrees(hull.thrust_angle_rad),
            hull.thrust_z_m,
            hull.thrust_x_m,
            loa=hull.length_m,
            H_sig=h_sig_m,
            ahr=hull_roughness_m,
            Lf=tab_chord_m,
            sigma=tab_span_ratio,
            delta=tab_deg,
            rho=hull.water_density_kg_m3,
            nu=hull.water_kinematic_viscosity_m2_s,
            wetted_lengths_type=wetted_lengths_type,
        )
        boat.get_steady_trim()
        warnings.simplefilter("ignore")  # get_steady_trim resets the filters it changed
        boat.get_forces()
        if h_sig_m is not None:
            boat.get_seaway_behavior()
    return boat


def calm_water_comparison(lcg_from_stem: float = 0.59, ratios=CALM_WATER_SPEED_LENGTH_RATIOS,
                          n_strips: int = 40, coefficients=ZARNICK) -> list[dict]:
    """Calm-water trim and resistance against Savitsky (openplaning) and, at V/√L = 4, Fridsma. A static
    equilibrium: the same under every model version (they differ in the integrator and the added
    resistance in waves)."""
    hull = fridsma(20.0, lcg_from_stem)
    data = fridsma_data()
    rows = []
    for vl in ratios:
        speed = hull.speed_from_speed_length_ratio(vl)
        eq = calm_water_equilibrium(hull, speed, coefficients, n_strips=n_strips)
        row = {
            "speed_length_ratio": vl,
            "speed_mps": speed,
            "trim_deg": eq.trim_deg,
            "cg_rise_over_beam": eq.cg_rise_m / hull.beam_m,
            "resistance_over_weight": eq.resistance_N / hull.displacement_N,
            "wetted_keel_over_beam": eq.wetted_keel_length_m / hull.beam_m,
            # The share of the weight the buoyancy's vertical part carries (without drag if vertical).
            "buoyancy_share": _buoyancy_share(hull, speed, eq, n_strips, coefficients),
        }
        try:
            boat = savitsky_condition(hull, speed)
            row["savitsky_trim_deg"] = float(boat.tau)
            row["savitsky_resistance_over_weight"] = float(-boat.thrust_force[0] / hull.displacement_N)
            row["savitsky_wetted_keel_over_beam"] = float(boat.L_K / hull.beam_m)
        except ImportError:
            row["savitsky_trim_deg"] = None
            row["savitsky_resistance_over_weight"] = None
        if abs(vl - data["condition"]["speed_length_ratio_kn_per_sqrt_ft"]) < 1e-9 and abs(
            lcg_from_stem - data["model"]["lcg_from_stem_over_length"]
        ) < 1e-9:
            cw = data["calm_water_measured"]
            row["fridsma_trim_deg"] = cw["trim_deg"]
            row["fridsma_cg_rise_over_beam"] = cw["cg_rise_over_beam"]
            row["fridsma_resistance_over_weight"] = cw["resistance_over_displacement"]
        rows.append(row)
    return rows


def _buoyancy_share(hull: Hull, speed: float, eq, n_strips: int, coefficients=ZARNICK) -> float:
    from .forces import evaluate
    from .layout import pack

    packed = pack(hull, coefficients, n_strips=n_strips, towed_speed_mps=speed)
    return float(evaluate(packed, eq.state)["buoyancy_N"] / hull.displacement_N)


def model_checks(n_strips: int = 40, model: str = LATEST_MODEL) -> dict:
    """The checks the README quotes beside the fidelity tables, computed on the model version ``model``:
    the resonant pitch ratio that pins the 2Uθ̇ terms (Fridsma 20°, LCG 0.62 L from the stem, V/√L = 6,
    λ/L = 4, H/b = 0.111; 2.2 expected, 4.1 with one term dropped) and the convergence of the V/√L = 4
    responses (λ/L = 2 and 4) in strips (2× the strips) and in the substep (a quarter of it, Courant
    0.125). The convergence criterion of the env's discretisation (within 1%) joins them under
    ``"convergence"`` through :func:`run_validation`."""
    from .equilibrium import default_substep

    integrator = model_version(model).integrator
    hull, speed, height, _ = fridsma_case()
    aft = fridsma(20.0, 0.62)
    resonant = regular_wave_response(aft, aft.speed_from_speed_length_ratio(6.0), 0.111 * aft.beam_m, [4.0],
                                     coefficients=ZARNICK, n_strips=n_strips, model=model)[0]
    ratios = [2.0, 4.0]
    base = regular_wave_response(hull, speed, height, ratios, coefficients=ZARNICK, n_strips=n_strips, model=model)
    fine = regular_wave_response(hull, speed, height, ratios, coefficients=ZARNICK, n_strips=2 * n_strips,
                                 model=model)
    short = regular_wave_response(hull, speed, height, ratios, coefficients=ZARNICK, n_strips=n_strips,
                                  substep_s=0.25 * default_substep(hull, n_strips, speed), model=model)

    def change(other):
        return max(max(abs(a.heave_ratio - b.heave_ratio), abs(a.pitch_ratio - b.pitch_ratio))
                   for a, b in zip(base, other))

    return {"model": model, "integrator": integrator, "resonant_pitch_ratio": resonant.pitch_ratio,
            "strips": n_strips, "max_change_doubling_strips": change(fine), "max_change_quarter_substep": change(short)}


def add_arguments(p, add_results_argument) -> None:
    """The ``validate`` subcommand's options on its argparse parser (the CLI passes its --results option)."""
    add_model_argument(p)  # the model version every table runs, recorded in the payload ("model")
    p.add_argument("--out", default="validation_report", help="folder for the report and plots")
    p.add_argument("--no-plots", action="store_true")
    p.add_argument("--quick", action="store_true", help="fewer points (for tests)")
    p.add_argument("--seaway", action="store_true",
                   help="add the irregular-sea comparison with Savitsky & Brown (1976) (a few minutes)")
    p.add_argument("--seaway-duration", type=float, default=200.0, help="record per condition (s, model scale)")
    p.add_argument("--severe-duration", type=float, default=300.0,
                   help="record per seed of the severe-seas table (s, model scale; default 300)")
    p.add_argument("--buoyancy", action="store_true",
                   help="add the buoyancy-direction study: vertical (Zarnick) against keel-normal buoyancy on "
                        "calm resistance, trim, the regular-wave errors, R_AW and the energy audit (~10 min)")
    p.add_argument("--json", action="store_true")
    add_results_argument(p, "validation.json")


def _openplaning_version() -> str | None:
    from importlib.metadata import PackageNotFoundError, version

    try:
        return version("openplaning")
    except PackageNotFoundError:
        return None


def _cell(v, fmt="{:.3f}"):
    return "—" if v is None else fmt.format(v)


def responses_table(responses: list[dict]) -> str:
    """The Markdown table of :func:`response_comparison` rows (the README's fidelity table)."""
    f = _cell
    lines = [
        "| λ/L | heave ours | Zarnick | Fridsma | pitch ours | Zarnick | Fridsma | CG g ours | Fridsma |"
        " bow g ours | Fridsma |",
        "|---|---|---|---|---|---|---|---|---|---|---|",
    ]
    for r in responses:
        lines.append(
            f"| {r['wavelength_over_length']:g} | {f(r['heave_ratio'])} | "
            f"{f(r['zarnick_heave_ratio'], '{:.2f}')} | {f(r['fridsma_heave_ratio'], '{:.2f}')} | "
            f"{f(r['pitch_ratio'])} | "
            f"{f(r['zarnick_pitch_ratio'], '{:.2f}')} | {f(r['fridsma_pitch_ratio'], '{:.2f}')} | "
            f"{f(r['cg_acc_g'], '{:.2f}')} | {f(r['fridsma_cg_acc_g'], '{:.2f}')} | "
            f"{f(r['bow_acc_g'], '{:.2f}')} | {f(r['fridsma_bow_acc_g'], '{:.2f}')} |"
        )
    return "\n".join(lines)


@dataclass
class ValidationReport:
    responses: list[dict]
    calm_water: list[dict]
    checks: dict = field(default_factory=dict)
    files: list[str] = field(default_factory=list)
    notes: list[str] = field(default_factory=list)
    model: str = LATEST_MODEL  # the model version every comparison ran (planing_env.models)

    def as_dict(self) -> dict:
        return {
            "planing_env_version": __version__,
            "date": date.today().isoformat(),
            "openplaning_version": _openplaning_version(),
            "model": self.model,
            "responses": self.responses,
            "calm_water": self.calm_water,
            "checks": self.checks,
            "files": self.files,
            "notes": self.notes,
        }

    def text(self) -> str:
        f = _cell
        lines = [
            f"Fidelity report, {model_label(self.model)}.",
            "",
            "Regular head waves: Fridsma 20°, L/b = 5, C_Δ = 0.608, LCG 0.59 L from the stem, V/√L = 4, "
            "H/b = 0.111; prismatic bow, Zarnick's coefficients",
            "",
            responses_table(self.responses),
        ]
        lines += [
            "",
            "Calm water: Fridsma 20°, against Savitsky (1964) through openplaning 0.4.9, and Fridsma at V/√L = 4",
            "",
            "| V/√L | trim ours (°) | Savitsky | Δ (°) | R/W ours | Savitsky | Δ | Fridsma trim | Fridsma R/W |",
            "|---|---|---|---|---|---|---|---|---|",
        ]
        for r in self.calm_water:
            st = r.get("savitsky_trim_deg")
            sr = r.get("savitsky_resistance_over_weight")
            dt = None if st is None else r["trim_deg"] - st
            dr = None if sr is None else r["resistance_over_weight"] / sr - 1.0
            lines.append(
                f"| {r['speed_length_ratio']:g} | {r['trim_deg']:.2f} | {f(st, '{:.2f}')} | {f(dt, '{:+.2f}')} | "
                f"{r['resistance_over_weight']:.3f} | {f(sr)} | {f(dr, '{:+.0%}')} | "
                f"{f(r.get('fridsma_trim_deg'), '{:.1f}')} | {f(r.get('fridsma_resistance_over_weight'))} |"
            )
        if self.notes:
            lines += ["", *self.notes]
        if self.files:
            lines += ["", "Files: " + ", ".join(self.files)]
        return "\n".join(lines)


def run_validation(
    out_dir: str | Path = "validation_report", *, plots: bool = True, quick: bool = False,
    model: str = LATEST_MODEL, convergence: list[dict] | None = None,
) -> ValidationReport:
    """Compute the fidelity report of the model version ``model`` (default the newest) and write it
    (Markdown, JSON, PNG plots) to ``out_dir``. ``convergence``: the env discretisation's convergence
    rows with the model's integrator (:func:`planing_env.benchmark.model_convergence`, which the command
    line computes: the env's strips and substep live above this layer), recorded with the model checks."""
    model_version(model)  # a bad name fails before any work
    out = Path(out_dir)
    out.mkdir(parents=True, exist_ok=True)
    responses = response_comparison(model=model)
    ratios = (3.0, 4.0, 6.0) if quick else CALM_WATER_SPEED_LENGTH_RATIOS
    calm = calm_water_comparison(ratios=ratios)
    report = ValidationReport(responses, calm, checks={} if quick else model_checks(model=model), model=model)
    if report.checks and convergence:
        report.checks["convergence"] = convergence
    if calm and calm[0].get("savitsky_trim_deg") is None:
        report.notes.append("openplaning is not installed: no Savitsky comparison (pip install openplaning==0.4.9)")
    if plots:
        try:
            report.files += _plots(out, responses, model)
        except ImportError:
            report.notes.append("matplotlib is not installed: no plots (pip install planing-env[plot])")
    (out / "report.md").write_text(report.text() + "\n")
    (out / "report.json").write_text(json.dumps(report.as_dict(), indent=2))
    report.files += ["report.md", "report.json"]
    return report


def _plots(out: Path, responses: list[dict], model: str = LATEST_MODEL) -> list[str]:
    import matplotlib

    matplotlib.use("Agg")
    import matplotlib.pyplot as plt

    from .seaway import RegularWave
    from .simulation import simulate

    files = []
    x = [r["wavelength_over_length"] for r in responses]
    fig, axes = plt.subplots(1, 3, figsize=(13, 4))
    for ax, key, label in ((axes[0], "heave", "heave ratio  2ζ_a / H"), (axes[1], "pitch", "pitch ratio  θ_a / (k a)")):
        ax.plot(x, [r[f"{key}_ratio"] for r in responses], "o-", label="planing-env")
        ax.plot(x, [r[f"zarnick_{key}_ratio"] for r in responses], "s--", label="Zarnick (1978)")
        ax.plot(x, [r[f"fridsma_{key}_ratio"] for r in responses], "k^", label="Fridsma (1969), measured")
        ax.set_xlabel("λ / L")
        ax.set_ylabel(label)
        ax.grid(alpha=0.3)
        ax.legend(fontsize=8)
    ax = axes[2]
    ax.plot(x, [r["cg_acc_g"] for r in responses], "o-", label="CG, planing-env")
    ax.plot(x, [r["fridsma_cg_acc_g"] for r in responses], "k^", label="CG, Fridsma")
    ax.plot(x, [r["bow_acc_g"] for r in responses], "o-", label="bow, planing-env")
    ax.plot(x, [r["fridsma_bow_acc_g"] for r in responses], "kv", label="bow, Fridsma")
    ax.set_xlabel("λ / L")
    ax.set_ylabel("mean upward acceleration peak (g)")
    ax.grid(alpha=0.3)
    ax.legend(fontsize=8)
    fig.suptitle(f"Fridsma 20°, V/√L = 4, H/b = 0.111 (prismatic bow, Zarnick's coefficients; model {model})")
    fig.tight_layout()
    fig.savefig(out / "response_vs_wavelength.png", dpi=110)
    plt.close(fig)
    files.append("response_vs_wavelength.png")

    hull, speed, height, _ = fridsma_case()
    wave = RegularWave(height, 2.0 * hull.length_m)
    te = 2 * math.pi / (wave.omega_rad_s + wave.wavenumber_rad_m * speed)
    hist = simulate(hull, wave, duration_s=30 * te, speed_mps=speed, towed=True, model=model)
    m = hist.time_s > 27 * te
    t = hist.time_s[m] - hist.time_s[m][0]
    fig, axes = plt.subplots(3, 1, figsize=(8, 7), sharex=True)
    axes[0].plot(t, 1000 * hist.heave_m[m])
    axes[0].set_ylabel("heave (mm, up)")
    axes[1].plot(t, np.degrees(hist.pitch_rad[m]))
    axes[1].set_ylabel("pitch (°)")
    axes[2].plot(t, hist.acc_bow_g[m], label="bow")
    axes[2].plot(t, hist.acc_cg_g[m], label="CG")
    axes[2].set_ylabel("vertical acc. (g)")
    axes[2].set_xlabel("time (s)")
    axes[2].legend()
    for ax in axes:
        ax.grid(alpha=0.3)
    fig.suptitle(f"Fridsma 20°, V/√L = 4, λ/L = 2: three encounters (T_e = {te:.3f} s; model {model})")
    fig.tight_layout()
    fig.savefig(out / "time_history_lambda2.png", dpi=110)
    plt.close(fig)
    files.append("time_history_lambda2.png")
    return files
