"""Gain studies: one loop's gain swept (root locus), one requirement graded along it.

The gain of loop ``name`` is swept over a range with the other loops closed at their gains.
At every gain the augmented condition is analysed (sas.py, modes.py) and the requirement is
graded by the catalogue's own machinery (:func:`workbench.catalogue.grading.evaluate_record`), so the
Level boundaries are the catalogue's, never re-implemented here. The range is first sampled
uniformly; every pair of neighbouring samples whose Levels differ is then refined by
bisection until the bracket is below :data:`REL_TOL` of the gain, so each Level boundary (in
particular the smallest gain that reaches Level 1) is known to 0.1 % whatever the sampling.

Computation only: the result is a plain dict in internal units with unit strings, rendered
by the CLI (``workbench gain``) and the report.
"""

from __future__ import annotations

from dataclasses import dataclass, field
from typing import Any

import numpy as np

from workbench.aircraft.loader import Aircraft, FlightCondition
from workbench.catalogue.context import condition_context
from workbench.catalogue.grading import evaluate_record, record_metrics
from workbench.catalogue.records import Catalogue, Record
from workbench.dynamics.sas import MAX_GAIN, Loop, broken_loop, loop_margins
from workbench.errors import InputError
from workbench.metrics.registry import compute_metrics
from workbench.modes.analysis import analyse_condition

__all__ = [
    "gain_study",
    "level_at",
    "default_range",
    "find_loop",
    "NO_DEFAULT_RANGE",
    "MAX_REFINEMENTS",
    "REL_TOL",
    "SAMPLES",
    "UNSTABLE",
]

REL_TOL = 1e-3
SAMPLES = 61
#: bisection evaluations allowed in one study beyond the samples: each evaluation analyses the
#: augmented condition anew, so a locus whose Levels flicker (extreme loops) is not bisected
#: without end; a study that stops early says so (``refinement.complete`` false)
MAX_REFINEMENTS = 240
WORSE = 4  # worse than Level 3
UNSTABLE = 5  # the loop adds a divergent closed-loop root, whatever the graded mode does
NOT_EVALUATED = 0
GROWTH_TOL = 1e-9  # 1/s: real parts above this count as divergent


def _divergent(bl: Any, K: float) -> int:
    return int(np.sum(bl.eigenvalues(K).real > GROWTH_TOL))


@dataclass(frozen=True)
class _Grader:
    """Grades one gain. A gain at which the closed loop has more divergent roots than the
    open loop (gain 0) is ``UNSTABLE`` before anything else: a requirement on one mode
    (say phugoid damping) can be met while the loop drives another root unstable, and
    such a gain is no Level-1 gain."""

    ac: Aircraft
    fc: FlightCondition
    loop: Loop
    rec: Record
    grading: str
    catalogue: Catalogue
    bl: Any = None
    open_divergent: int = 0
    # the condition's bare analysis and its other axis, analysed once for every gain
    # (modes.analysis.analyse_condition's memo)
    memo: dict[Any, Any] = field(default_factory=dict)

    def finding(self, gain: float) -> dict[str, Any]:

        try:
            ca = analyse_condition(self.ac, self.fc, {self.loop.name: gain}, self.memo)
        except InputError as exc:  # e.g. a sampled loop with a root on the negative real z axis
            return {"status": "not-evaluated", "level": None, "metric": None, "unit": None, "value": None,
                    "margin": None, "reason": exc.message}
        metrics = compute_metrics(ca, {}, record_metrics(self.rec))
        document = self.catalogue.document_of(self.rec).document
        return evaluate_record(self.rec, self.grading, condition_context(ca, metrics), document)

    def level(self, gain: float) -> int:
        if self.bl is not None and _divergent(self.bl, gain) > self.open_divergent:
            return UNSTABLE
        return level_at(self.finding(gain))


def level_at(finding: dict[str, Any]) -> int:
    """1, 2, 3; 4 when worse than Level 3; 0 when not evaluated or not applicable."""
    if finding["status"] in ("not-evaluated", "not-applicable"):
        return NOT_EVALUATED
    return WORSE if finding["level"] is None else int(finding["level"])


def find_loop(fc: FlightCondition, name: str, path: str) -> Loop:
    loops = list(fc.sas or ())
    for lp in loops:
        if lp.name == name:
            return lp
    have = ", ".join(repr(lp.name) for lp in loops) or "none"
    raise InputError(f"no sas loop {name!r} (the condition's loops: {have})", file=path, condition=fc.id, key="sas")


def _refine(grade: _Grader, a: float, la: int, b: float, lb: int, out: dict[float, int], budget: list[int]) -> None:
    """Bisect [a, b] (levels la != lb) until every level change is bracketed to REL_TOL, or
    until ``budget[0]`` evaluations are spent."""
    stack = [(a, la, b, lb)]
    while stack:
        a, la, b, lb = stack.pop()
        if abs(b - a) <= REL_TOL * max(abs(a), abs(b), 1e-12):
            continue
        if budget[0] <= 0:
            return
        budget[0] -= 1
        mid = 0.5 * (a + b)
        lm = grade.level(mid)
        out[mid] = lm
        if lm != la:
            stack.append((a, la, mid, lm))
        if lm != lb:
            stack.append((mid, lm, b, lb))


def _bracketed(points: list[tuple[float, int]]) -> bool:
    """Every Level change bracketed to REL_TOL (the bisection finished)."""
    return all(
        abs(b - a) <= REL_TOL * max(abs(a), abs(b), 1e-12)
        for (a, la), (b, lb) in zip(points[:-1], points[1:])
        if la != lb
    )


def _intervals(points: list[tuple[float, int]]) -> dict[str, list[list[float]]]:
    """Maximal runs of equal Level, as [first, last] gains whose Level is that one."""
    runs: dict[str, list[list[float]]] = {"1": [], "2": [], "3": [], "worse": [], "unstable": [], "not_evaluated": []}
    key = {1: "1", 2: "2", 3: "3", WORSE: "worse", UNSTABLE: "unstable", NOT_EVALUATED: "not_evaluated"}
    start = 0
    for i in range(1, len(points) + 1):
        if i == len(points) or points[i][1] != points[start][1]:
            runs[key[points[start][1]]].append([points[start][0], points[i - 1][0]])
            start = i
    return runs


def _broken(ac: Aircraft, fc: FlightCondition, loop: Loop) -> Any:
    """The loop broken at its surface command, the axis's other loops closed."""
    model = analyse_condition(ac, fc).bare_models[loop.axis]
    axis_loops = [lp for lp in fc.sas or () if lp.axis == loop.axis]
    return broken_loop(model, axis_loops, axis_loops.index(loop))


def _locus(bl: Any, loop: Loop, gains: np.ndarray) -> dict[str, Any]:
    poles = []
    for K in gains:
        lam = sorted(bl.eigenvalues(float(K)), key=lambda z: (round(z.real, 9), round(z.imag, 9)))
        poles.append([[float(z.real), float(z.imag)] for z in lam])
    return {
        "gain": {"value": [float(g) for g in gains], "unit": loop.gain_unit},
        "poles": {"value": poles, "unit": "1/s"},
        "margins": _margins(loop, loop_margins(bl, loop.gain)),
        "open_loop": {"zeros": _roots(bl, "zeros"), "poles": _roots(bl, "poles")},
    }


def _roots(bl: Any, which: str) -> dict[str, Any]:
    import control

    sys = bl.sys
    r = control.zeros(sys) if which == "zeros" else control.poles(sys)
    if bl.T is not None:
        r = np.log(np.asarray(r, dtype=complex)) / bl.T
    vals = sorted((complex(z) for z in r if np.isfinite(z)), key=lambda z: (round(z.real, 9), round(z.imag, 9)))
    return {"value": [[z.real, z.imag] for z in vals], "unit": "1/s"}


def _margins(loop: Loop, m: dict[str, float | None]) -> dict[str, Any]:
    return {
        "gain_margin": {"value": m["gain_margin_db"], "unit": "dB"},
        "phase_crossover": {"value": m["phase_crossover"], "unit": "rad/s"},
        "critical_gain": {"value": m["critical_gain"], "unit": loop.gain_unit},
        "phase_margin": {"value": m["phase_margin_deg"], "unit": "deg"},
        "gain_crossover": {"value": m["gain_crossover"], "unit": "rad/s"},
        "infinite_gain_margin": m["gain_margin_db"] is None,
    }


#: why a loop at gain 0 has no default study range (the results say so instead of failing)
NO_DEFAULT_RANGE = "the loop's gain is 0, so there is no default sweep range (0 to 4x the nominal gain)"


def default_range(loop: Loop, path: str | None = None, condition: str | None = None) -> tuple[float, float]:
    """0 to 4x the nominal gain (in its sign); a loop at gain 0 has none."""
    if loop.gain == 0:
        raise InputError(
            f"loop {loop.name!r}: {NO_DEFAULT_RANGE}; give `workbench gain ... --range LO:HI`",
            file=path, condition=condition, key="sas",
        )
    return (0.0, 4.0 * loop.gain) if loop.gain > 0 else (4.0 * loop.gain, 0.0)


def gain_study(
    ac: Aircraft,
    fc: FlightCondition,
    loop_name: str,
    rec: Record,
    catalogue: Catalogue,
    gain_range: tuple[float, float] | None = None,
) -> dict[str, Any]:
    """Sweep loop ``loop_name`` over ``gain_range`` and grade ``rec`` along it."""
    loop = find_loop(fc, loop_name, ac.path)
    lo, hi = gain_range or default_range(loop, ac.path, fc.id)
    bl = _broken(ac, fc, loop)
    grade = _Grader(ac, fc, loop, rec, catalogue.grading(rec), catalogue, bl, _divergent(bl, 0.0))
    limit = 4.0 * MAX_GAIN
    if max(abs(lo), abs(hi)) > limit:
        raise InputError(
            f"gain range {lo:.4g} to {hi:.4g} {loop.gain_unit} of loop {loop.name!r} reaches beyond "
            f"±{limit:g} {loop.gain_unit} (4x the largest loop gain accepted)",
            file=ac.path, condition=fc.id, key="sas",
        )
    grid = np.linspace(lo, hi, SAMPLES)
    levels = {float(g): grade.level(float(g)) for g in grid}
    budget = [MAX_REFINEMENTS]
    for a, b in zip(grid[:-1], grid[1:]):
        if levels[float(a)] != levels[float(b)]:
            _refine(grade, float(a), levels[float(a)], float(b), levels[float(b)], levels, budget)
    points = sorted(levels.items())
    ranges = _intervals(points)
    nominal = grade.finding(loop.gain)
    return {
        "aircraft": ac.id,
        "condition": fc.id,
        "loop": _loop_dict(loop),
        "requirement": rec.id,
        "metric": nominal["metric"],
        "metric_unit": nominal["unit"],
        "range": {"value": [lo, hi], "unit": loop.gain_unit},
        "refinement": {"samples": SAMPLES, "relative_tolerance": REL_TOL, "evaluations": len(points),
                       "complete": _bracketed(points)},
        "nominal": {
            "gain": {"value": loop.gain, "unit": loop.gain_unit},
            "level": nominal["level"],
            "status": nominal["status"],
            "value": {"value": nominal["value"], "unit": nominal["unit"]},
            "margin": nominal["margin"],
        },
        "ranges": {k: v for k, v in ranges.items() if k in ("1", "2", "3")},
        "worse_than_level_3": ranges["worse"],
        "unstable": ranges["unstable"],  # gains at which the loop adds a divergent root (graded as no Level)
        "not_evaluated": ranges["not_evaluated"],
        "level1_min_gain": _level1_min(ranges["1"], loop),
        "boundaries": _boundaries(points, loop),
        "samples": [
            {"gain": g, "level": (None if lv in (WORSE, UNSTABLE, NOT_EVALUATED) else lv),
             "graded": lv != NOT_EVALUATED, "unstable": lv == UNSTABLE}
            for g, lv in points
        ],
        **_locus(bl, loop, grid),
    }


def _level1_min(runs: list[list[float]], loop: Loop) -> dict[str, Any]:
    """The Level-1 gain of least magnitude (None: Level 1 is not reached in the range)."""
    ends = [x for run in runs for x in run]
    if not ends:
        return {"value": None, "unit": loop.gain_unit, "note": "Level 1 is not reached in the range"}
    best = min(ends, key=abs)
    return {"value": best, "unit": loop.gain_unit, "relative_tolerance": REL_TOL}


def _boundaries(points: list[tuple[float, int]], loop: Loop) -> list[dict[str, Any]]:
    out = []
    for (g0, l0), (g1, l1) in zip(points[:-1], points[1:]):
        if l0 != l1:
            out.append(
                {
                    "gain": {"value": 0.5 * (g0 + g1), "unit": loop.gain_unit},
                    "bracket": [g0, g1],
                    "from_level": _lv(l0),
                    "to_level": _lv(l1),
                }
            )
    return out


def _lv(level: int) -> int | str:
    return {WORSE: "worse than 3", UNSTABLE: "unstable", NOT_EVALUATED: "not evaluated"}.get(level, level)


def _loop_dict(loop: Loop) -> dict[str, Any]:
    d: dict[str, Any] = {
        "name": loop.name,
        "input": loop.input,
        "surface": loop.surface,
        "axis": loop.axis,
        "mode": loop.affected_mode,
        "gain": {"value": loop.gain, "unit": loop.gain_unit},
    }
    if loop.target is not None:  # a cascade: the loop commands this loop's reference, no surface
        d["target"] = loop.target
    for key, unit in (("washout", "s"), ("actuator", "1/s"), ("sensor", "s"), ("lead", "s"), ("lag", "s")):
        v = getattr(loop, key)
        if v is not None:
            d[key] = {"value": v, "unit": unit}
    if loop.delay is not None:
        d["delay"] = {"value": loop.delay, "unit": "s", "pade_order": loop.pade_order}
    if loop.sample_period is not None:
        d["sample_period"] = {"value": loop.sample_period, "unit": "s"}
    return d
