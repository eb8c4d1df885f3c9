"""The ``autopilot_modes`` section of a condition's results: one entry per engaged mode.

For each autopilot mode the condition's ``sas`` list engages (``autopilot_mode:``, an
untagged inner loop of a cascade counting for its outer loop's mode; workbench.aircraft.autopilot):
the mode's catalogue entry (name, annunciator, source), its loops in the list's order with
their role, and for each outer loop (a loop of the mode that no other loop of the mode commands)
a study:

* the root locus of the outer loop's gain, 0 to 4x the nominal gain in its sign, with every
  other loop of the axis closed at its gain (the inner loop closed): sas.broken_loop at the
  outer loop, the locus and open-loop roots of gain_study.py, and the roots at the nominal gain;
* the gain and phase margins of the outer loop and of each loop below it, each broken at that
  loop with the others closed (the ``sas`` section's numbers, read by name);
* the outer loop's unit-step response (the ``sas`` section's ``step``), and, when the loop
  gives ``step_limits:``, each limit against the response's value (pass, fail, or not evaluated
  with the reason);
* where the catalogue grades the loop's mode (the ``sas`` section's gain study), its Level-1
  gain ranges, for the chart to mark on the locus.

Computation only; the report draws these numbers.
"""

from __future__ import annotations

from typing import Any

import numpy as np

from workbench.aircraft.autopilot import engaged_modes, load_modes, memberships
from workbench.aircraft.loops import StepLimits
from workbench.dynamics.sas import Loop, broken_loop
from workbench.modes.analysis import ConditionAnalysis
from workbench.results.gain_study import NO_DEFAULT_RANGE, _locus, default_range

__all__ = ["autopilot_section", "step_checks", "LOCUS_SAMPLES"]

LOCUS_SAMPLES = 81
#: the step metrics a ``step_limits`` entry bounds (key of the limit -> key of the response)
_LIMITED = (("rise_time", "s"), ("settling_time", "s"), ("overshoot", "%"))


def _sorted_roots(r: np.ndarray) -> list[list[float]]:
    return [[float(z.real), float(z.imag)] for z in sorted((complex(x) for x in r), key=lambda z: (z.real, z.imag))]


def step_checks(limits: StepLimits | None, step: dict[str, Any]) -> dict[str, Any]:
    """Each given limit against the step response's value: pass when the value is at most the
    limit, fail above it, not evaluated (with the reason) when the response has no value."""
    if limits is None:
        return {"given": False, "note": "the loop gives no step_limits: no requirement or book value to mark"}
    rows = []
    for key, unit in _LIMITED:
        limit = getattr(limits, key)
        if limit is None:
            continue
        value = (step.get(key) or {}).get("value") if step.get("evaluated") else None
        if value is None:
            reason = step.get("note") if not step.get("evaluated") else f"the response has no {key.replace('_', ' ')}"
            rows.append({"metric": key, "limit": {"value": limit, "unit": unit}, "value": {"value": None, "unit": unit},
                         "status": "not-evaluated", "reason": reason})
            continue
        rows.append({"metric": key, "limit": {"value": limit, "unit": unit}, "value": {"value": value, "unit": unit},
                     "status": "pass" if value <= limit else "fail", "reason": None})
    return {"given": True, "source": limits.source, "verified": limits.verified, "checks": rows}


def _drives(lp: Loop) -> str:
    return lp.surface if lp.surface is not None else f"reference of {lp.target}"


def _root_locus(ca: ConditionAnalysis, loop: Loop) -> dict[str, Any]:
    """The outer loop's gain swept with every other loop of its axis closed at its gain."""
    if loop.gain == 0:
        return {"evaluated": False, "note": NO_DEFAULT_RANGE}
    axis_loops = [lp for lp in ca.condition.sas or () if lp.axis == loop.axis]
    bl = broken_loop(ca.bare_models[loop.axis], axis_loops, axis_loops.index(loop))
    lo, hi = default_range(loop)
    locus = _locus(bl, loop, np.linspace(lo, hi, LOCUS_SAMPLES))
    return {
        "evaluated": True,
        "range": {"value": [lo, hi], "unit": loop.gain_unit},
        "nominal_gain": {"value": loop.gain, "unit": loop.gain_unit},
        "nominal_poles": {"value": _sorted_roots(bl.eigenvalues(loop.gain)), "unit": "1/s"},
        "gain": locus["gain"],
        "poles": locus["poles"],
        "open_loop": locus["open_loop"],
        "sampled": bl.T is not None,
        "note": "closed-loop roots as the outer gain goes from 0 to 4x its value, the other loops of the axis "
        "closed at their gains" + ("; z-plane roots mapped by s = ln z / T" if bl.T is not None else ""),
    }


def _study(ca: ConditionAnalysis, outer: str, chain: tuple[str, ...], sas: dict[str, dict[str, Any]]) -> dict[str, Any]:
    by_name = {lp.name: lp for lp in ca.condition.sas or ()}
    loop = by_name[outer]
    summary = sas[outer]
    margins = [
        {"loop": n, "role": "outer" if n == outer else "inner", "input": by_name[n].input,
         "drives": _drives(by_name[n]), "gain": sas[n]["gain"], **sas[n]["margins"]}
        for n in chain
    ]
    study = summary.get("study")
    level1 = None
    if study:
        level1 = {"requirement": study["requirement"], "metric": study["metric"],
                  "ranges": {"value": study["ranges"].get("1", []), "unit": loop.gain_unit}}
    return {
        "outer": outer,
        "chain": list(chain),
        "root_locus": _root_locus(ca, loop),
        "level1_gains": level1,
        "margins": margins,
        "step": summary["step"],
        "step_limits": step_checks(loop.step_limits, summary["step"]),
    }


def autopilot_section(ca: ConditionAnalysis, sas_summaries: list[dict[str, Any]]) -> list[dict[str, Any]]:
    """The engaged modes of the condition with their studies (``sas_summaries``: the
    condition's ``sas`` section, whose margins and step responses are read by loop name)."""
    loops = ca.condition.sas or ()
    cat = load_modes()
    member = memberships(loops)
    sas = {d["name"]: d for d in sas_summaries}
    by_name = {lp.name: lp for lp in loops}
    out = []
    for em in engaged_modes(loops, cat):
        spec = em.spec
        below = {n for chain in em.chains.values() for n in chain[1:]}
        shown = [*em.loops, *(n for n in below if n not in em.loops)]
        shown.sort(key=[lp.name for lp in loops].index)
        out.append(
            {
                "mode": em.mode,
                "name": spec.name,
                "annunciator": spec.annunciator,
                "annunciator_basis": spec.annunciator_basis,
                "axis": spec.axis,
                "function": spec.function,
                "source": spec.source,
                "loops": [
                    {"name": n, "role": "outer" if n in em.outer else "inner", "input": by_name[n].input,
                     "drives": _drives(by_name[n]), "autopilot_mode": by_name[n].autopilot_mode,
                     "modes": list(member[n])}
                    for n in shown
                ],
                "studies": [_study(ca, n, em.chains[n], sas) for n in em.outer],
            }
        )
    return out
