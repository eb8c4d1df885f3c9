"""The input-data appendix of a compliance report: what was graded, as the file gives it.

Per condition: flight condition, mass and inertias (with their axes, and rotated to the
stability axes the analysis uses), geometry and c.g., configuration, every derivative as
given (with its unit), the state and control matrices the analysis uses (stability
axes), control travels, feel and hinge data, engines and feedback loops; each row with
its source and ◆ for a value whose provenance is ``estimated``. It reads the validated
:class:`~workbench.aircraft.loader.Aircraft` and the linear models of
:mod:`workbench.dynamics.linear_model`; nothing is recomputed beyond those models.
"""

from __future__ import annotations

import math
from typing import Any

from workbench.aircraft.loader import AERO_KEYS, DIMENSIONAL_KEYS, Aircraft, FlightCondition
from workbench.dynamics.linear_model import lateral, longitudinal
from workbench.report.typeset import num_text, unit_text

__all__ = ["input_tables"]

EST = "◆"

# units of the canonical states (linear_model.LON_STATES / LAT_STATES)
_STATE_UNITS = {
    "u": "ft/s",
    "alpha": "rad",
    "q": "rad/s",
    "theta": "rad",
    "beta": "rad",
    "p": "rad/s",
    "r": "rad/s",
    "phi": "rad",
}


def _col(name: str, num: bool = False) -> dict[str, Any]:
    return {"name": name, "num": num}


def _est(ac: Aircraft, index: int, key: str) -> str | None:
    """The ``estimated:`` reason of an input (condition level first, then aircraft level)."""
    return ac.provenance.get(f"conditions.{index}.{key}") or ac.provenance.get(key)


def _block_rows(ac: Aircraft, index: int, fc: FlightCondition, block: Any, path: str, label: str) -> list:
    """One row per given key of a block whose values are written as they stand (hinge, throttle)."""
    return [
        _row(ac, index, fc, f"{path}.{key}", f"{label} {key}", val if isinstance(val, float) else str(val), None)
        for key, val in block.model_dump(exclude_none=True).items()
    ]


def _row(
    ac: Aircraft,
    index: int,
    fc: FlightCondition,
    key: str,
    name: str,
    value: Any,
    unit: str | None,
    source: str | None = None,
) -> list[str]:
    """[name, value, unit, source]: the source column says only what differs from the
    table's caption (an estimate and its reason, a derived value)."""
    est = _est(ac, index, key) or (f"estimated ({key})" if key in fc.estimated else None)
    shown = num_text(value, 5) if not isinstance(value, str) else value
    return [name + (f" {EST}" if est else ""), shown, unit_text(unit), est or source or ""]


def _grid(rows: list[list[str]], per_row: int = 3) -> tuple[list[dict[str, Any]], list[list[str]], list[str]]:
    """Name-value-unit triples laid out ``per_row`` to a line; sources become numbered notes."""
    notes: list[str] = []
    cells = []
    for name, value, unit, src in rows:
        if src:
            notes.append(src)
            name = f"{name} [{len(notes)}]"
        cells.append([name, value, unit])
    lines = []
    for k in range(0, len(cells), per_row):
        chunk = cells[k : k + per_row]
        chunk += [["", "", ""]] * (per_row - len(chunk))
        lines.append([x for triple in chunk for x in triple])
    cols = [c for _ in range(per_row) for c in (_col("Input"), _col("Value", True), _col("Unit"))]
    return cols, lines, [f"[{i + 1}] {n}" for i, n in enumerate(notes)]


def _deg(x: float | None) -> float | None:
    return None if x is None else math.degrees(x)


def _flight(ac: Aircraft, i: int, fc: FlightCondition) -> dict[str, Any]:
    src = fc.source or ac.source
    rows = [
        _row(ac, i, fc, "phase", "flight phase (Category)", f"{fc.phase} ({fc.category})", None),
        _row(ac, i, fc, "required_level", "required Level", str(fc.required_level), None),
        _row(ac, i, fc, "altitude", "altitude", fc.altitude, "ft"),
        _row(ac, i, fc, "speed", "true airspeed V", fc.V, "ft/s"),
        _row(ac, i, fc, "mach", "Mach number", fc.mach, None),
        _row(ac, i, fc, "qbar", "dynamic pressure q̄", fc.qbar, "lbf/ft^2"),
        _row(ac, i, fc, "density", "air density ρ", fc.rho, "slug/ft^3", "derived: 2q̄/V²"),
        _row(ac, i, fc, "weight", "weight W", fc.weight, "lbf"),
        _row(ac, i, fc, "mass", "mass m", fc.mass, "slug"),
        _row(ac, i, fc, "trim.alpha", "trim α₀ (body x)", _deg(fc.alpha0), "deg"),
        _row(ac, i, fc, "trim.gamma", "flight path γ₀", _deg(fc.gamma0), "deg"),
        _row(ac, i, fc, "geometry.S", "wing area S", ac.S, "ft^2"),
        _row(ac, i, fc, "geometry.b", "span b", ac.b, "ft"),
        _row(ac, i, fc, "geometry.cbar", "chord c̄", ac.cbar, "ft"),
        [
            "c.g.",
            "not given",
            "–",
            "the file states no c.g. position: the derivatives are about the c.g. of their "
            "source data"
            + (
                f" (the condition's description: {fc.description})"
                if fc.description and "c.g" in fc.description
                else ""
            ),
        ],
    ]
    cols, lines, notes = _grid(rows)
    return {
        "title": f"Flight condition, mass, geometry. Source: {src}; configuration: {fc.description or 'not stated'}",
        "columns": cols,
        "rows": lines,
        "notes": notes,
    }


def _inertia(ac: Aircraft, i: int, fc: FlightCondition) -> dict[str, Any] | None:
    if fc.inertia is None:
        return None
    given = fc.inertia
    stab = given.rotated(fc.alpha0, "stability")
    rows = []
    for k in ("Ixx", "Iyy", "Izz", "Ixz"):
        est = _est(ac, i, f"inertia.{k}")
        rows.append(
            [
                k + (f" {EST}" if est else ""),
                num_text(getattr(given, k), 5),
                num_text(getattr(stab, k), 5),
                unit_text("slug*ft^2"),
                est or "",
            ]
        )
    return {
        "title": f"Inertias, given in {given.axes} axes (source: {fc.source or ac.source}) and rotated by α₀ "
        "to the stability axes the analysis uses",
        "columns": [
            _col("Moment"),
            _col(f"{given.axes} axes", True),
            _col("stability axes", True),
            _col("Unit"),
            _col("Estimate"),
        ],
        "rows": rows,
        "notes": [],
    }


def _derivatives(ac: Aircraft, i: int, fc: FlightCondition) -> dict[str, Any] | None:
    if fc.aero is not None:
        block, spec, prefix, how = fc.aero, AERO_KEYS, "aero", "non-dimensional, stability axes"
    elif fc.dimensional is not None:
        block, spec, prefix = fc.dimensional, DIMENSIONAL_KEYS, "dimensional"
        how = f"dimensional, {fc.dimensional.get('axes', 'body')} axes" + (
            ", primed L′ N′" if fc.dimensional.get("primed") else ""
        )
    else:
        return None
    rows = []
    for k, (unit, _axis, _kind) in spec.items():
        if block.get(k) is None:
            continue
        est = _est(ac, i, f"{prefix}.{k}")
        rows.append([k + (f" {EST}" if est else ""), num_text(block[k], 5), unit_text(unit), est or ""])
    cols, lines, notes = _grid(rows)
    return {
        "title": f"Derivatives as given ({how}; controls per rad). Source: {fc.source or ac.source}",
        "columns": cols,
        "rows": lines,
        "notes": notes + list(fc.derivation),
    }


#: unit of d(row state)/dt per unit of a column state or control (rad is the angle unit)
_ENTRY_UNIT = {
    ("ft/s", "ft/s"): "1/s",
    ("ft/s", "rad"): "ft/s^2",
    ("ft/s", "rad/s"): "ft/s",
    ("rad", "ft/s"): "1/ft",
    ("rad", "rad"): "1/s",
    ("rad", "rad/s"): "dimensionless",
    ("rad/s", "ft/s"): "1/(ft*s)",
    ("rad/s", "rad"): "1/s^2",
    ("rad/s", "rad/s"): "1/s",
}


def _matrix(model, title: str) -> dict[str, Any]:
    """[A B] of a model as a matrix, each entry with its unit; round-off zeros shown as 0."""
    states = list(model.states)
    cols = states + list(model.inputs)
    scale = max(float(abs(model.A).max()), float(abs(model.B).max()) if model.B.size else 0.0, 1.0)
    rows = []
    for r, s in enumerate(states):
        su = _STATE_UNITS.get(s)
        line = [f"d{s}/dt"]
        for cidx, x in enumerate(cols):
            val = float(model.A[r, cidx] if cidx < len(states) else model.B[r, cidx - len(states)])
            if abs(val) < 1e-12 * scale:
                val = 0.0
            unit = _ENTRY_UNIT.get((su, _STATE_UNITS.get(x, "rad"))) if su else None
            line.append(
                num_text(val, 5)
                + ("" if val == 0.0 or unit is None or unit == "dimensionless" else f" {unit_text(unit)}")
            )
        rows.append(line)
    return {"title": title, "columns": [_col("")] + [_col(c, True) for c in cols], "rows": rows, "notes": []}


def _used(ac: Aircraft, fc: FlightCondition) -> list[dict[str, Any]]:
    out = []
    for fn, name in ((longitudinal, "longitudinal"), (lateral, "lateral-directional")):
        try:
            model = fn(ac, fc)
        except Exception:  # noqa: BLE001 - the analysis reports why; the appendix then shows no matrix
            model = None
        if model is not None:
            out.append(
                _matrix(
                    model,
                    f"As used: {name} model ẋ = Ax + Bu, stability axes (states "
                    f"{', '.join(model.states)}; controls per rad)",
                )
            )
    return out


def _controls(ac: Aircraft, i: int, fc: FlightCondition) -> dict[str, Any] | None:
    rows = []
    c = fc.controls
    if c is not None:
        if c.controller:
            rows.append(_row(ac, i, fc, "controls.controller", "controller", c.controller, None))
        for sname in ("elevator", "aileron", "rudder"):
            surf = getattr(c, sname)
            if surf is None:
                continue
            for key, label, unit, conv in (
                ("max", "travel ±", "deg", _deg),
                ("max_up", "travel up", "deg", _deg),
                ("max_down", "travel down", "deg", _deg),
                ("rate_limit", "rate limit", "deg/s", _deg),
                ("actuator", "actuator time constant", "s", None),
            ):
                val = getattr(surf, key)
                if val is not None:
                    rows.append(
                        _row(ac, i, fc, f"controls.{sname}.{key}", f"{sname} {label}", conv(val) if conv else val, unit)
                    )
            if surf.feel is not None:
                rows.append(
                    _row(
                        ac,
                        i,
                        fc,
                        f"controls.{sname}.feel.force_per_deflection",
                        f"{sname} feel",
                        surf.feel.force_per_deflection,
                        "lbf/rad",
                    )
                )
            if surf.hinge is not None:
                rows += _block_rows(ac, i, fc, surf.hinge, f"controls.{sname}.hinge", f"{sname} hinge")
        if c.throttle is not None:
            rows += _block_rows(ac, i, fc, c.throttle, "controls.throttle", "throttle")
    engine_fields: tuple[tuple[str, str, str | None], ...] = (
        ("y", "lateral position y", "ft"),
        ("x", "position x", "ft"),
        ("thrust", "thrust", "lbf"),
        ("power", "shaft power", "ft*lbf/s"),
        ("propeller_efficiency", "propeller efficiency", None),
    )
    for k, e in enumerate(fc.engines or ()):
        for field_name, field_label, field_unit in engine_fields:
            got = getattr(e, field_name)
            if got is not None:
                rows.append(
                    _row(ac, i, fc, f"engines.{k}.{field_name}", f"engine {e.id} {field_label}", got, field_unit)
                )
    if fc.engine_out is not None:
        rows.append(
            _row(
                ac,
                i,
                fc,
                "engine_out.drag_yaw_factor",
                "failed-engine drag / thrust moment",
                fc.engine_out.drag_yaw_factor,
                None,
            )
        )
        rows.append(_row(ac, i, fc, "engine_out.bank_max", "bank allowed for Vmc", _deg(fc.engine_out.bank_max), "deg"))
    for lp in fc.sas or ():
        data = lp.model_dump(exclude_none=True) if hasattr(lp, "model_dump") else vars(lp)
        text = ", ".join(f"{k} {num_text(v) if isinstance(v, float) else v}" for k, v in data.items() if k != "name")
        rows.append([f"loop {getattr(lp, 'name', '')}", "", "–", text])
    for pl in fc.pilot or ():  # the pilot in the loop (an analysis; internal units: s, rad per input unit)
        units = {"gain": pl.gain_unit, "lead": "s", "lag": "s", "neuromuscular": "s", "delay": "s"}
        text = ", ".join(f"{k} {num_text(v) if isinstance(v, float) else v}" + (f" {units[k]}" if k in units else "")
                         for k, v in pl.model_dump(exclude_none=True).items() if k != "name")
        rows.append([f"pilot loop {pl.name}", "", "–", text])
    rows = [r[:3] + [r[3] if r[3] != ac.source else ""] for r in rows]
    if not rows:
        return None
    return {
        "title": f"Controls, feel and hinge data, engines, loops. Source: {ac.source}",
        "columns": [_col("Input"), _col("Value", True), _col("Unit"), _col("Estimate / note")],
        "rows": rows,
        "notes": [],
    }


def input_tables(ac: Aircraft) -> dict[str, list[dict[str, Any]]]:
    """The appendix tables of every condition of ``ac``, by condition id."""
    out: dict[str, list[dict[str, Any]]] = {}
    shown: dict[tuple, str] = {}  # a table already shown (aircraft-level data): named, not repeated
    for i, fc in enumerate(ac.conditions):
        tables = [
            _flight(ac, i, fc),
            _inertia(ac, i, fc),
            _derivatives(ac, i, fc),
            *_used(ac, fc),
            _controls(ac, i, fc),
        ]
        kept = []
        for t in tables:
            if t is None:
                continue
            key = (t["title"], repr(t["rows"]), repr(t["notes"]))
            if key in shown:
                kept.append({**t, "rows": [], "notes": [f"as for {shown[key]}"]})
                continue
            shown[key] = fc.id
            kept.append(t)
        out[fc.id] = kept
    return out
