"""The results document (public contract, DESIGN.md "Results"): building and writing it.

The document is plain JSON-able data. Floats are rounded to :data:`SIGNIFICANT` digits
and written with a fixed key order, so the same inputs give byte-identical files on any
machine whose floating point agrees to that precision.

Infinity (the lead's shared contract): in memory a +/-infinite number stays a float; in the
JSON text it is the string ``"inf"`` / ``"-inf"`` (JSON has no infinity, and ``null`` means
"no value" or "no limit"). :func:`dumps` writes that encoding (results, sweep, audit and
gain documents all go through it), :func:`loads` / :func:`decode_infinities` read it back.
"""

from __future__ import annotations

import dataclasses
import json
import math
from pathlib import Path
from typing import Any

import numpy as np

from workbench import __version__
from workbench.aircraft.blocks import NonlinearRoll
from workbench.aircraft.loader import Aircraft, FlightCondition
from workbench.catalogue.context import condition_context
from workbench.catalogue.grading import evaluate_condition
from workbench.catalogue.records import Catalogue, load_catalogue
from workbench.files import write_atomic
from workbench.metrics.performance import equivalent_airspeed
from workbench.metrics.registry import Metric, compute_metrics
from workbench.metrics.roll import RollResponse, nonlinear_cross_check
from workbench.modes.analysis import AXES, ConditionAnalysis, analyse, analyse_condition

__all__ = [
    "results_document",
    "condition_results",
    "condition_findings",
    "dumps",
    "loads",
    "decode_infinities",
    "encode_infinities",
    "write_json",
    "SIGNIFICANT",
    "quantity",
    "INF",
    "NEG_INF",
]

SIGNIFICANT = 7

#: the JSON spelling of +infinity and -infinity
INF, NEG_INF = "inf", "-inf"


def _round(x: Any) -> Any:
    """Floats to SIGNIFICANT digits; +/-infinity kept (written as "inf" by :func:`dumps`),
    NaN (no value) as None."""
    if isinstance(x, bool) or x is None or isinstance(x, (str, int)):
        return x
    if isinstance(x, float):
        if math.isnan(x):
            return None
        if math.isinf(x):
            return x
        return float(f"{x:.{SIGNIFICANT}g}") + 0.0  # + 0.0 turns -0.0 into 0.0
    if isinstance(x, dict):
        return {k: _round(v) for k, v in x.items()}
    if isinstance(x, (list, tuple)):
        return [_round(v) for v in x]
    if hasattr(x, "item"):  # numpy scalar
        return _round(x.item())
    raise TypeError(f"not JSON data: {type(x).__name__}")


def quantity(value: float | None, unit: str) -> dict[str, Any]:
    return {"value": value, "unit": unit}


def _flight_condition(fc: FlightCondition) -> dict[str, Any]:
    return {
        "phase": fc.phase,
        "category": fc.category,
        "altitude": quantity(fc.altitude, "ft"),
        "speed": quantity(fc.V, "ft/s"),
        "mach": quantity(fc.mach, "dimensionless"),
        "qbar": quantity(fc.qbar, "lbf/ft^2"),
        "density": quantity(fc.rho, "slug/ft^3"),
        "weight": quantity(fc.weight, "lbf"),
        "mass": quantity(fc.mass, "slug"),
        "alpha": quantity(math.degrees(fc.alpha0), "deg"),
        "gamma": quantity(math.degrees(fc.gamma0), "deg"),
    }


def _derivative_form(fc: FlightCondition) -> str:
    if fc.state_space is not None:
        return f"state_space/{fc.state_space.axes}"
    if fc.aero is not None:
        return "aero"
    return f"dimensional/{(fc.dimensional or {}).get('axes')}"


def _graded(ca: ConditionAnalysis, catalogue: Catalogue | None, cache: dict) -> tuple[dict, Any, list[dict]]:
    """The condition's metrics, its catalogue context and its findings (none without a catalogue)."""
    metrics = compute_metrics(ca, cache)
    ctx = condition_context(ca, metrics)
    findings = evaluate_condition(catalogue, ca.aircraft.basis, ctx) if catalogue is not None else []
    return metrics, ctx, findings


def condition_findings(ca: ConditionAnalysis, catalogue: Catalogue) -> tuple[list[dict[str, Any]], dict[str, Any]]:
    """The findings of an analysed condition and its metrics (``{name: {value, unit, ...}}``):
    the ``findings`` and ``metrics`` of :func:`condition_results`, without the sections that
    study the condition further (loops' gain studies, pilot loops, aeroelastic curves)."""
    metrics, _ctx, findings = _graded(ca, catalogue, {})
    return findings, {name: m.as_dict() for name, m in metrics.items()}


def condition_results(ca: ConditionAnalysis, catalogue: Catalogue | None = None) -> dict[str, Any]:
    fc = ca.condition
    cache: dict = {}
    metrics, ctx, findings = _graded(ca, catalogue, cache)
    modes, notes = _modes(ca.modes)
    out = {
        "id": fc.id,
        "description": fc.description,
        "flight_condition": _flight_condition(fc),
        "derivatives": _derivative_form(fc),
        "estimated_inputs": list(fc.estimated),
        "modes": modes,
        "mode_notes": notes,
        "not_evaluated": dict(ca.not_evaluated),
        "assumptions": list(ca.assumptions),
        "warnings": list(fc.warnings),
        "required_level": fc.required_level,
        "context": {
            "controller": ctx.controller,
            "engines": ctx.engines,
            "propulsion": ctx.propulsion,
            "n_L": ctx.n_L,
            "speed_range": ctx.speed_range,
            "equivalent_airspeed": quantity(equivalent_airspeed(ca), "ft/s"),
            "part23_category": ctx.part23_category,
        },
        "metrics": {name: m.as_dict() for name, m in metrics.items()},
        "roll_response": _roll_history(cache.get("roll"), fc.nonlinear_roll),
        "engine_out": _engine_out_summary(cache.get("eo"), metrics, fc),
        "findings": findings,
    }
    if "frequency_domain" in cache:
        from workbench.results.frequency_summary import pilot_responses

        out["pilot_responses"] = pilot_responses(cache["frequency_domain"])
    if ca.is_augmented:
        out.update(_augmented(ca, findings, catalogue))
    if fc.aeroelastic is not None:
        out.update(_flexible(ca, cache))
    if fc.pilot:  # the pilot in the loop: an analysis beside the airplane's modes (pilot_summary.py)
        from workbench.results.pilot_summary import pilot_section

        out["pilot"] = pilot_section(ca)
    return out


def _flexible(ca: ConditionAnalysis, cache: dict) -> dict[str, Any]:
    """The rigid/elastic derivatives, critical q̄ and ratio curves (aeroelastic_summary.py)
    and, when the models are the elastic airplane's, the rigid airplane's modes beside them."""
    from workbench.dynamics.flexible import is_elastic
    from workbench.results.aeroelastic_summary import aeroelastic_section

    fc = ca.condition
    out: dict[str, Any] = {"aeroelastic": aeroelastic_section(ca, cache)}
    if is_elastic(fc):
        assert fc.aeroelastic is not None
        rigid_fc = dataclasses.replace(fc, aeroelastic=dataclasses.replace(fc.aeroelastic, use="rigid"))
        rigid_modes, rigid_notes = _modes(analyse_condition(ca.aircraft, rigid_fc).modes)
        out["rigid_modes"], out["rigid_mode_notes"] = rigid_modes, rigid_notes
    return out


def _modes(modesets: dict) -> tuple[dict[str, Any], list[str]]:
    modes: dict[str, Any] = {}
    notes: list[str] = []
    for axis in AXES:
        if axis in modesets:
            ms = modesets[axis]
            modes.update({name: m.as_dict() for name, m in ms.modes.items()})
            notes.extend(f"{axis}: {n}" for n in ms.notes)
    return modes, notes


_BARE_KEYS = (
    "requirement", "grading", "metric", "value", "unit", "level", "required_level", "status", "margin", "reason",
)


def _augmented(ca: ConditionAnalysis, findings: list[dict[str, Any]], catalogue: Catalogue | None) -> dict[str, Any]:
    """The bare airframe beside the augmented one, and each loop's study (sas_summary.py)."""
    from workbench.results.sas_summary import loop_summaries

    bare = ca.bare()
    bare_modes, bare_notes = _modes(bare.modes)
    bare_findings: list[dict[str, Any]] = []
    if catalogue is not None:
        bm = compute_metrics(bare, {})
        graded = evaluate_condition(catalogue, ca.aircraft.basis, condition_context(bare, bm))
        bare_findings = [{k: f.get(k) for k in _BARE_KEYS} for f in graded]
    out: dict[str, Any] = {
        "bare_modes": bare_modes,
        "bare_mode_notes": bare_notes,
        "bare_findings": bare_findings,
        "sas": loop_summaries(ca, findings, catalogue),
    }
    if any(lp.autopilot_mode is not None for lp in ca.condition.sas or ()):  # autopilot_summary.py
        from workbench.results.autopilot_summary import autopilot_section

        out["autopilot_modes"] = autopilot_section(ca, out["sas"])
    return out


def _roll_history(r: RollResponse | Exception | None, nonlinear: NonlinearRoll | None) -> dict[str, Any] | None:
    """The full-aileron response, sampled every 0.05 s for 8 s (and a simulator's, when given)."""
    if r is None or isinstance(r, Exception):
        return None
    out = _linear_history(r)
    if nonlinear is not None:
        out["nonlinear"] = _nonlinear_history(r, nonlinear)
    return out


def _nonlinear_history(r: RollResponse, nl: NonlinearRoll) -> dict[str, Any]:
    rows = []
    for bank, linear, simulated in nonlinear_cross_check(r, nl.t, nl.phi):
        diff = None if linear is None or simulated is None or linear == 0 else simulated / linear - 1.0
        rows.append(
            {
                "bank": quantity(bank, "deg"),
                "linear": quantity(linear, "s"),
                "nonlinear": quantity(simulated, "s"),
                "difference": quantity(None if diff is None else 100.0 * diff, "percent"),
            }
        )
    return {
        "source": nl.source,
        "aileron": quantity(math.degrees(nl.aileron), "deg"),
        "t": {"value": [float(x) for x in nl.t], "unit": "s"},
        "phi": {"value": [math.degrees(float(x)) for x in np.unwrap(nl.phi)], "unit": "deg"},
        "time_to_bank": rows,
    }


def _linear_history(r: RollResponse) -> dict[str, Any]:
    t_end = 8.0
    step = max(1, round(0.05 / (r.t[1] - r.t[0])))
    n = int(np.searchsorted(r.t, t_end)) + 1
    idx = slice(0, n, step)
    return {
        "input": "full aileron step, rudder fixed, from wings level",
        "aileron": quantity(math.degrees(r.command), "deg"),
        "t": {"value": [float(x) for x in r.t[idx]], "unit": "s"},
        "phi": {"value": [math.degrees(float(x)) for x in r.phi[idx]], "unit": "deg"},
        "p": {"value": [math.degrees(float(x)) for x in r.p[idx]], "unit": "deg/s"},
        "beta": {"value": [math.degrees(float(x)) for x in r.beta[idx]], "unit": "deg"},
    }


#: the engine-out table's speed rows: (label, metric)
_EO_SPEEDS = (
    ("VMC, rudder travel, bank toward the live engine allowed", "engine_out.vmc_rudder"),
    ("VMC, rudder travel, wings level", "engine_out.vmc_wings_level"),
    ("VMC, aileron travel", "engine_out.vmc_aileron"),
    ("VMC, 150 lbf pedal force", "engine_out.vmc_pedal_force"),
    ("VMC (governing)", "engine_out.vmc"),
    ("VMCL (approach and landing configuration)", "engine_out.vmcl"),
    ("VMCL-2 (second critical engine out)", "engine_out.vmcl_2"),
    ("pedal force at VMC", "engine_out.pedal_force_at_vmc"),
    ("pedal force at VMCL", "engine_out.pedal_force_at_vmcl"),
    ("pedal force at VMCL-2", "engine_out.pedal_force_at_vmcl_2"),
)


def _metric_entry(metrics: dict[str, Metric], name: str) -> dict[str, Any]:
    m = metrics.get(name)
    if m is None:
        return {"metric": name, "value": None, "unit": None, "reason": "not computed"}
    return {"metric": name, "value": m.value, "unit": m.unit, "reason": None if m.value is not None else m.reason}


def _fraction(value_deg: float | None, travel: float | None) -> dict[str, Any]:
    if value_deg is None or travel is None:
        return quantity(None, "dimensionless")
    return quantity(abs(math.radians(value_deg)) / travel, "dimensionless")


def _engine_out_summary(
    eo: dict | Exception | None, metrics: dict[str, Metric] | None = None, fc: FlightCondition | None = None
) -> dict[str, Any] | None:
    if eo is None or isinstance(eo, Exception):
        return None
    out: dict[str, Any] = {
        "critical_engine": eo["engine"].id,
        "second_critical_engine": eo["second"].id if eo.get("second") is not None else None,
        "bank_toward_live_engine": quantity(math.degrees(eo["bank"]), "deg"),
        "drag_yaw_factor": eo["factor"],
        "assumption": "non-dimensional derivatives held while dynamic pressure varies with speed; thrust held"
        " (or eta*P/V for propeller engines)",
    }
    if metrics is None or fc is None:
        return out
    c = fc.controls
    r_travel = c.rudder.travel(1.0) if c is not None and c.rudder is not None else None
    a_travel = c.aileron.travel(1.0) if c is not None and c.aileron is not None else None
    trims = []
    for case, bank in (("phi0", 0.0), ("phi5", math.degrees(eo["bank"]))):
        row = {k: _metric_entry(metrics, f"engine_out.{case}.{k}") for k in ("beta", "delta_a", "delta_r")}
        trims.append({
            "bank": quantity(bank, "deg"),
            **row,
            "rudder_fraction": _fraction(row["delta_r"]["value"], r_travel),
            "aileron_fraction": _fraction(row["delta_a"]["value"], a_travel),
        })
    trims[0]["pedal_force"] = _metric_entry(metrics, "engine_out.pedal_force")
    out["trims"] = trims  # at the analysed speed
    out["rudder_travel"] = quantity(None if r_travel is None else math.degrees(r_travel), "deg")
    out["aileron_travel"] = quantity(None if a_travel is None else math.degrees(a_travel), "deg")
    out["speeds"] = [{"label": label, **_metric_entry(metrics, name)} for label, name in _EO_SPEEDS]
    return out


def results_document(
    ac: Aircraft, analyses: list[ConditionAnalysis] | None = None, catalogue: Catalogue | None = None
) -> dict[str, Any]:
    analyses = analyses if analyses is not None else analyse(ac)
    catalogue = catalogue if catalogue is not None else load_catalogue()
    doc = {
        "aircraft": ac.id,
        "name": ac.name,
        "class": ac.klass,
        "basis": list(ac.basis),
        "source": ac.source,
        "input_sha256": ac.sha256,
        "workbench_version": __version__,
        "catalogue": {d: catalogue.hashes[d] for d in catalogue.documents if d in ac.basis},
        "conditions": [condition_results(ca, catalogue) for ca in analyses],
    }
    return _round(doc)


def encode_infinities(x: Any) -> Any:
    """``x`` with every +/-infinite float replaced by "inf" / "-inf" (the JSON encoding)."""
    if isinstance(x, float) and math.isinf(x):
        return INF if x > 0 else NEG_INF
    if isinstance(x, dict):
        return {k: encode_infinities(v) for k, v in x.items()}
    if isinstance(x, (list, tuple)):
        return [encode_infinities(v) for v in x]
    return x


def decode_infinities(x: Any) -> Any:
    """The inverse of :func:`encode_infinities`: the strings "inf" / "-inf" become floats."""
    if isinstance(x, str):
        return math.inf if x == INF else -math.inf if x == NEG_INF else x
    if isinstance(x, dict):
        return {k: decode_infinities(v) for k, v in x.items()}
    if isinstance(x, list):
        return [decode_infinities(v) for v in x]
    return x


def dumps(doc: Any) -> str:
    """The JSON text of a document (or a list of them): infinities as "inf" / "-inf"; a NaN is
    a bug and raises ValueError."""
    return json.dumps(encode_infinities(doc), indent=1, ensure_ascii=False, allow_nan=False) + "\n"


def loads(text: str) -> Any:
    """A document written by :func:`dumps`, infinities back as floats."""
    return decode_infinities(json.loads(text))


def write_json(doc: dict[str, Any], path: str | Path) -> None:
    """Write atomically: a reader never sees a half-written file, a failure leaves none."""
    write_atomic(path, dumps(doc))
