"""The model versions the faces name: ``planing-env ... --model v1``, ``simulate(model="v1")``,
``planing-env validate --model v1``.

A model version is what an env version changes in the dynamics, applied to the simulation API's own
arguments: the substep integrator and the empirical added resistance in irregular seas (the hull, the
coefficient set and the actuators stay the caller's). ``v1`` is the ``PlaningHull-v1`` model (RK4, the
strip theory alone); ``v2`` the ``PlaningHull-v2`` model (RK3; Savitsky & Brown's added resistance,
extrapolated above H1/3 = 0.7 b, in irregular seas). Every face defaults to the newest,
:data:`LATEST_MODEL`: the simulation API (``simulate``, ``regular_wave_response``,
``irregular_sea_statistics``; ``model=None`` there means their explicit arguments alone, RK4 and no
added resistance), the CLI's ``rao`` and ``irregular``, and ``validate`` (whose payload records it). The
env configurations take theirs from here (:func:`planing_env.envs.config.config_for_version`).
"""

from __future__ import annotations

from dataclasses import dataclass

from .added_resistance import SAVITSKY_BROWN_EXTRAPOLATED


@dataclass(frozen=True)
class ModelVersion:
    """The dynamics of one env version, as the simulation API's arguments."""

    name: str
    integrator: str  # planing_env.layout.INTEGRATORS
    added_resistance: str | None  # a planing_env.added_resistance.MODELS name, irregular seas only; None: none


MODEL_VERSIONS = {
    "v1": ModelVersion("v1", "rk4", None),
    "v2": ModelVersion("v2", "rk3", SAVITSKY_BROWN_EXTRAPOLATED),
}
MODEL_NAMES = tuple(MODEL_VERSIONS)
LATEST_MODEL = "v2"


def model_version(name) -> ModelVersion:
    """The :class:`ModelVersion` of a name of :data:`MODEL_NAMES` (a ModelVersion passes through)."""
    if isinstance(name, ModelVersion):
        return name
    if not isinstance(name, str) or name not in MODEL_VERSIONS:
        raise ValueError(f"model = {name!r} is not valid; choose one of {MODEL_NAMES}")
    return MODEL_VERSIONS[name]


def model_label(name) -> str:
    """What a report says of the model it ran: ``"model v2 (RK3, Savitsky & Brown's added resistance in
    irregular seas)"``."""
    version = model_version(name)
    extra = ("Savitsky & Brown's added resistance in irregular seas" if version.added_resistance
             else "the strip theory alone")
    return f"model {version.name} ({version.integrator.upper()}, {extra})"


def add_model_argument(parser) -> None:
    """The faces' ``--model`` option on an argparse parser (default the newest model)."""
    parser.add_argument("--model", choices=MODEL_NAMES, default=LATEST_MODEL,
                        help=f"the dynamics of an env version (default {LATEST_MODEL}, the newest: RK3 and, in "
                             "irregular seas, Savitsky & Brown's added resistance; v1: RK4, the strip theory alone)")
