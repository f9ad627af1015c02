"""The agents issue's goal per track: the figures a controller has to reach on the standard grid against
``damping`` (return, speed) and against ``damping`` holding the controller's speed (bow A1/10, crew VDV),
or, for the privileged track, against the perfect-information planner (``mpc-oracle``).

The README's goal block (``tools/readme.py``) checks every evaluation file against these.
"""

from __future__ import annotations

from dataclasses import dataclass


@dataclass(frozen=True)
class TrackGoal:
    """What a controller of one track must reach (None: no such criterion).

    Attributes:
        return_ratio: the least return / damping's return.
        planner_ratio: the least return / the planner's return.
        max_terminations: the most terminated runs.
        speed_kn: the largest |mean speed − damping's| (kn).
        reduction: the least reduction of bow A1/10 and of crew VDV each against damping@speed (0.2: 20%
            below).
        interval_below_zero: each of those two paired differences' bootstrap 95% interval lies below
            zero (checked where the files hold per-run records).
    """

    return_ratio: float | None = None
    planner_ratio: float | None = None
    max_terminations: int = 0
    speed_kn: float | None = None
    reduction: float | None = None
    interval_below_zero: bool = False

    def text(self) -> str:
        parts = []
        if self.return_ratio is not None:
            parts.append(f"return ≥ {self.return_ratio:.2f} × damping's")
        if self.planner_ratio is not None:
            parts.append(f"return ≥ {self.planner_ratio:.2f} × the planner's")
        parts.append("no termination" if self.max_terminations == 0 else f"≤ {self.max_terminations} terminations")
        if self.speed_kn is not None:
            parts.append(f"mean speed within {self.speed_kn:g} kn of damping's")
        if self.reduction is not None:
            parts.append(f"bow A1/10 and crew VDV each ≥ {100 * self.reduction:.0f}% below damping@speed"
                         + (" with each difference's 95% interval below zero" if self.interval_below_zero else ""))
        return ", ".join(parts)

    def shortfalls(self, *, return_ratio: float, terminations: int, speed_kn: float | None = None,
                   bow: float | None = None, vdv: float | None = None, bow_high: float | None = None,
                   vdv_high: float | None = None, planner_ratio: float | None = None) -> list[tuple[str, str]] | None:
        """The criteria the figures miss, as (criterion, words) pairs: the criterion one of :data:`CRITERIA`, the
        words its figure and its bar ([]: the goal is met; bow, vdv: relative differences against damping@speed,
        −0.2 = 20% below; *_high: the upper ends of their intervals, None where the files have no per-run
        records). None when a figure the goal needs is missing (no planner evaluation on the grid)."""
        eps = 1e-9  # a figure at the threshold meets it (−0.2 is 0.8 − 1 = −0.19999… in floating point)
        out = []
        if terminations > self.max_terminations:
            out.append(("terminations", f"{terminations} termination{'s' if terminations != 1 else ''}"))
        if self.return_ratio is not None and return_ratio < self.return_ratio - eps:
            out.append(("return", f"return {return_ratio:.3f} × damping's (bar {self.return_ratio:.2f})"))
        if self.planner_ratio is not None:
            if planner_ratio is None:
                return None
            if planner_ratio < self.planner_ratio - eps:
                out.append(("return", f"return {planner_ratio:.3f} × the planner's (bar {self.planner_ratio:.2f})"))
        if self.speed_kn is not None and (speed_kn is None or abs(speed_kn) > self.speed_kn + eps):
            out.append(("speed", "speed unknown" if speed_kn is None else
                        f"speed {speed_kn:+.1f} kn (bar ±{self.speed_kn:g} kn)"))
        if self.reduction is not None:
            for key, name, value, high in (("bow", "bow A1/10", bow, bow_high), ("vdv", "crew VDV", vdv, vdv_high)):
                if value is None or value > eps - self.reduction:
                    out.append((key, f"{name} unknown" if value is None else
                                f"{name} {100 * value:+.1f}% (bar -{100 * self.reduction:.0f}%)"))
                elif self.interval_below_zero and high is not None and not high < 0.0:
                    out.append((key, f"{name}'s 95% interval reaches {100 * high:+.0f}%"))
        return out

    def met(self, **figures) -> bool | None:
        """Whether the figures (those of :meth:`shortfalls`) meet the goal; None when one it needs is missing."""
        missed = self.shortfalls(**figures)
        return None if missed is None else not missed


CRITERIA = {"terminations": "a termination", "return": "the return", "speed": "the speed", "bow": "the bow A1/10",
            "vdv": "the crew VDV"}
"""The criteria :meth:`TrackGoal.shortfalls` names, and how a summary of them calls each."""

GOALS: dict[str, TrackGoal | None] = {
    "standard": TrackGoal(return_ratio=1.10, speed_kn=1.0, reduction=0.20, interval_below_zero=True),
    "instrumented": TrackGoal(return_ratio=1.15, speed_kn=1.0, reduction=0.30),
    "privileged": TrackGoal(planner_ratio=0.90),
    "perfect information": None,  # the planner: the ceiling, not a controller
}
"""The goal of each track (:data:`planing_env.agents.evaluate.TRACKS`); None: the track has none."""
