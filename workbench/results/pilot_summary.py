"""The ``pilot`` section of a condition's results: one study per pilot loop (Roskam Part II ch. 10).

Per ``pilot`` entry (computation by :mod:`workbench.dynamics.pilot`, here only gathered into
numbers with units): the pilot model as given and its transfer function with the delay as
the roots' Pade model, the closed-loop roots at the pilot gain, the dominant root (followed
from the mode the pilot controls) with its natural frequency and damping, the gain and
phase margins with the Pade delay and with the exact delay, the gain ranges in which the
dominant root's damping is at least the target, the gain at which the loop goes unstable,
and the root locus against the pilot gain for the report. A pilot loop that cannot be
studied is ``evaluated: false`` with the reason. The airplane's modes and findings never
include a pilot loop.
"""

from __future__ import annotations

from typing import Any

import numpy as np

from workbench.aircraft.pilot import PilotLoop
from workbench.dynamics.pilot import DOMINANT_MODE, PilotStudy, pilot_tf, study
from workbench.modes.analysis import ConditionAnalysis

__all__ = ["pilot_section", "START_MODES"]

#: the identified modes whose root the dominant pilot-loop root starts from, first found wins
START_MODES = {"short_period": ("short_period",), "roll": ("roll", "roll_spiral")}


def _q(value: Any, unit: str) -> dict[str, Any]:
    return {"value": value, "unit": unit}


def _roots(r: np.ndarray) -> list[list[float]]:
    return [[float(z.real), float(z.imag)] for z in r]


def _definition(p: PilotLoop) -> dict[str, Any]:
    d: dict[str, Any] = {
        "name": p.name,
        "input": p.input,
        "surface": p.surface,
        "axis": p.axis,
        "gain": _q(p.gain, p.gain_unit),
        "book_gain": _q(-p.gain, p.gain_unit),  # K_p of the book's negative-feedback drawing
        "delay_model": p.delay_model,
        "target_damping": _q(p.damping, "dimensionless"),
    }
    for key in ("lead", "lag", "neuromuscular", "delay"):
        v = getattr(p, key)
        if v is not None:
            d[key] = _q(v, "s")
    return d


def _tf(p: PilotLoop, order: int | None) -> dict[str, Any]:
    h = pilot_tf(p, order if p.delay is not None else None)
    return {
        "num": _q([float(x) for x in h.num[0][0]], f"{p.gain_unit} (coefficients of descending powers of s in 1/s)"),
        "den": _q([float(x) for x in h.den[0][0]], "dimensionless (coefficients of descending powers of s in 1/s)"),
        "note": "Y_p(s) in the book's sign (K_p = -gain)"
        + (f"; the delay as its Padé approximation of order {order}" if p.delay is not None else ""),
    }


def _margins(m: dict[str, float | None] | None, unit: str, how: str) -> dict[str, Any] | None:
    if m is None:
        return None
    return {
        "gain_margin": _q(m["gain_margin_db"], "dB"),
        "phase_crossover": _q(m["phase_crossover"], "rad/s"),
        "critical_gain": _q(m["critical_gain"], unit),
        "phase_margin": _q(m["phase_margin_deg"], "deg"),
        "gain_crossover": _q(m["gain_crossover"], "rad/s"),
        "infinite_gain_margin": m["gain_margin_db"] is None,
        "delay": how,
    }


def _study_dict(st: PilotStudy) -> dict[str, Any]:
    p, unit = st.pilot, st.pilot.gain_unit
    z = st.dominant
    delay_text = f"Padé order {st.order}" if p.delay is not None else "no delay"
    return {
        "evaluated": True,
        "transfer_function": _tf(p, st.order),
        "dominant_mode": st.dominant_mode,
        "dominant_root": _q([float(z.real), float(z.imag)], "1/s"),
        "wn": _q(float(abs(z)), "rad/s"),
        "zeta": _q(float(-z.real / abs(z)) if z != 0 else None, "dimensionless"),
        "stable": st.stable,
        "roots": _q(_roots(st.roots), "1/s"),
        "margins_pade": _margins(st.margins_pade, unit, delay_text),
        "margins_exact": _margins(st.margins_exact, unit, "exact" if p.delay is not None else "no delay"),
        "gain_ranges": _q([[lo, hi] for lo, hi in st.ranges], unit),
        "sweep": _q(list(st.sweep), unit),
        "unstable_gain": _q(st.unstable_gain, unit),
        "unstable_gain_exact": _q(st.unstable_gain_exact, unit),
        "locus": {
            "gain": _q([float(g) for g in st.gains], unit),
            "roots": _q([_roots(r) for r in st.locus], "1/s"),
            "dominant": _q(_roots(st.branch), "1/s"),
        },
        "notes": list(st.notes),
    }


def _not_evaluated(p: PilotLoop, reason: str) -> dict[str, Any]:
    return {**_definition(p), "evaluated": False, "reason": reason}


def _start(ca: ConditionAnalysis, axis: str, mode: str) -> complex | None:
    ms = ca.modes.get(axis)
    if ms is None:
        return None
    for name in START_MODES[mode]:
        m = ms.modes.get(name)
        if m is not None and m.eigenvalues:
            return complex(m.eigenvalues[0])
    return None


def pilot_section(ca: ConditionAnalysis) -> list[dict[str, Any]]:
    """The condition's pilot loops studied (an empty list without a ``pilot`` block)."""
    fc = ca.condition
    out = []
    for p in fc.pilot or ():
        models = ca.bare_models or ca.models
        model = models.get(p.axis)
        if model is None:
            out.append(_not_evaluated(p, ca.not_evaluated.get(p.axis, f"the condition gives no {p.axis} model")))
            continue
        if p.axis in ca.command:
            out.append(_not_evaluated(
                p, f"the {p.axis} axis has a command path: a pilot loop through it is not modelled (the pilot "
                "model closes on the surface)"))
            continue
        mode = DOMINANT_MODE[p.input]
        start = _start(ca, p.axis, mode)
        if start is None:
            reason = f"no {mode.replace('_', ' ')} root identified to follow the dominant root from"
            out.append(_not_evaluated(p, reason))
            continue
        sas = [lp for lp in fc.sas or () if lp.axis == p.axis]
        try:
            with np.errstate(all="ignore"):
                st = study(model, sas, p, start)
        except (ValueError, ZeroDivisionError, OverflowError, np.linalg.LinAlgError) as exc:
            out.append(_not_evaluated(p, f"the pilot loop cannot be closed: {exc}"))
            continue
        out.append({**_definition(p), **_study_dict(st), "sas_inside": [lp.name for lp in sas]})
    return out
