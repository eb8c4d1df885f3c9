"""Regression audits: today's results documents against a baseline, finding by finding.

Every finding is keyed by (aircraft, condition id, requirement id) and put in one class:

- ``regressed``: the Level got worse, or the status went pass -> fail, or a finding that
  was not evaluated now fails;
- ``became-not-evaluated``: it was evaluated (pass or fail) and now is not (data went
  missing);
- ``removed``: its condition or requirement is gone, or it no longer applies;
- ``margin-reduced``: same status and Level, margin down by more than the tolerance;
- ``new``: a new condition or requirement, or one that now applies;
- ``improved``: a better Level, fail -> pass, newly evaluated and passing, or the margin up
  by more than the tolerance;
- ``unchanged``: anything else (values may still have moved; they are reported).

A not-applicable finding counts as absent: not-applicable -> applicable is ``new``,
applicable -> not-applicable is ``removed``. The audit fails (exit 1) on every
``regressed``, ``became-not-evaluated`` and ``margin-reduced`` finding and on a
``removed`` one that applied in the baseline (pass, fail or not evaluated); ``new``,
``improved`` and ``unchanged`` never fail it. The margin is the results document's (signed
distance to the required Level's boundary, normalised by the limit), so the tolerance is a
fraction of the limit; an infinite value (a convergent mode's time to double) that passes is
infinitely inside its limit, so a spiral turning divergent within Level 1 is margin-reduced.

Outputs (all deterministic: the same inputs and baseline give byte-identical files): the
audit document (JSON), JUnit XML (one test case per condition x requirement) and an HTML
report styled like the compliance report.
"""

from __future__ import annotations

import json
import math
import xml.etree.ElementTree as ET
from collections.abc import Iterable, Sequence
from dataclasses import dataclass, field
from pathlib import Path
from typing import Any

from workbench import __version__
from workbench.catalogue.grading import STATUSES
from workbench.errors import InputError, WorkbenchError
from workbench.results.document import decode_infinities

__all__ = [
    "CLASSES",
    "DEFAULT_TOLERANCE",
    "FAILING",
    "Baseline",
    "audit_document",
    "baseline_from_documents",
    "change_text",
    "classify",
    "console_summary",
    "counts_as_regression",
    "exit_code",
    "junit_xml",
    "load_baseline_file",
    "margin_of",
    "render_audit_html",
    "severity_key",
    "validate_results",
    "verdict",
]

CLASSES = ("regressed", "became-not-evaluated", "removed", "margin-reduced", "new", "improved", "unchanged")
FAILING = frozenset({"regressed", "became-not-evaluated", "removed", "margin-reduced"})
DEFAULT_TOLERANCE = 0.05
EVALUATED = ("pass", "fail")
# relative change of a metric below which it is the same number (the documents keep 7
# significant digits; the last one may differ between machines)
_SAME = 5e-7


# ------------------------------------------------------------------ baseline


@dataclass(frozen=True)
class Baseline:
    """The results documents to compare against, by aircraft id, and where they came from."""

    given: str
    description: str
    documents: dict[str, dict[str, Any]]
    runs: dict[str, dict[str, Any]] = field(default_factory=dict)  # aircraft -> run id, time, version


def _where(trail: str) -> str:
    return f"{trail}: " if trail else ""


def _require(obj: Any, key: str, kind: type | tuple[type, ...], path: str, trail: str) -> Any:
    if not isinstance(obj, dict):
        raise InputError(f"not a results document: {trail or 'the top level'} is not an object", file=path)
    if key not in obj:
        raise InputError(f"not a results document: {_where(trail)}missing key {key!r}", file=path)
    value = obj[key]
    if not isinstance(value, kind) or isinstance(value, bool) and bool not in _kinds(kind):
        names = "/".join(t.__name__ for t in _kinds(kind))
        raise InputError(
            f"not a results document: {_where(trail)}{key!r} should be {names}, not {_json_type(value)}",
            file=path,
        )
    return value


def _kinds(kind: type | tuple[type, ...]) -> tuple[type, ...]:
    return kind if isinstance(kind, tuple) else (kind,)


def _json_type(v: Any) -> str:
    return {dict: "an object", list: "a list", str: "a string", bool: "a boolean", type(None): "null"}.get(
        type(v), "a number"
    )


_NUM = (int, float, type(None))


def _validate_finding(f: Any, path: str, trail: str) -> None:
    _require(f, "requirement", str, path, trail)
    status = _require(f, "status", str, path, trail)
    if status not in STATUSES:
        raise InputError(
            f"not a results document: {trail}: status {status!r} is not one of {', '.join(STATUSES)}", file=path
        )
    level = _require(f, "level", (int, type(None)), path, trail)
    if level is not None and level not in (1, 2, 3):
        raise InputError(f"not a results document: {trail}: level {level!r} is not 1, 2, 3 or null", file=path)
    _require(f, "margin", _NUM, path, trail)
    _require(f, "value", _NUM, path, trail)


def upgrade_results(doc: dict[str, Any]) -> dict[str, Any]:
    """A results document in today's infinity encoding (in place): the strings "inf" /
    "-inf" as floats, and an older document's infinities, written ``null`` with
    ``infinite: true`` (metrics) or a ``value_note`` "infinite (...)" (findings), as +inf.
    Limits an older document wrote as ``null`` cannot be told from "no limit"; the audit
    does not read limits."""
    for i, cond in enumerate(doc.get("conditions", ())):
        cond = doc["conditions"][i] = decode_infinities(cond)
        for m in (cond.get("metrics") or {}).values():
            if isinstance(m, dict) and m.get("value") is None and m.get("infinite"):
                m["value"] = math.inf
        for f in cond.get("findings") or ():
            note = f.get("value_note") if isinstance(f, dict) else None
            if f.get("value") is None and isinstance(note, str) and note.startswith("infinite"):
                f["value"] = math.inf
    return doc


def validate_results(doc: Any, path: str) -> dict[str, Any]:
    """``doc`` if it is a results document with everything the audit reads, else InputError."""
    if isinstance(doc, dict) and "audit" in doc and "conditions" not in doc:
        raise InputError("an audit document, not a results document (`workbench check --json` writes those)", file=path)
    _require(doc, "aircraft", str, path, "")
    conditions = _require(doc, "conditions", list, path, "")
    upgrade_results(doc)
    seen: set[str] = set()
    for i, cond in enumerate(conditions):
        trail = f"conditions[{i}]"
        cid = _require(cond, "id", str, path, trail)
        trail = f"conditions[{i}] ({cid})"
        if cid in seen:
            raise InputError(f"not a results document: condition {cid!r} appears twice", file=path)
        seen.add(cid)
        metrics = _require(cond, "metrics", dict, path, trail)
        for name, m in metrics.items():
            _require(m, "value", (int, float, type(None), list), path, f"{trail}: metrics[{name!r}]")
        rids: set[str] = set()
        for j, f in enumerate(_require(cond, "findings", list, path, trail)):
            _validate_finding(f, path, f"{trail}: findings[{j}]")
            if f["requirement"] in rids:
                raise InputError(
                    f"not a results document: {trail}: requirement {f['requirement']!r} appears twice", file=path
                )
            rids.add(f["requirement"])
    _check_schema(doc, path)
    return doc


def _check_schema(doc: dict[str, Any], path: str) -> None:
    """The whole document against its schema (:class:`workbench.results.schema.ResultsDocument`,
    what ``workbench schema results`` publishes): an unknown key, a wrong type or value
    anywhere is refused, the first problem named with its place (and how many more)."""
    from pydantic import ValidationError

    from workbench.results.schema import ResultsDocument

    try:
        ResultsDocument.model_validate(doc, strict=True)
    except ValidationError as exc:
        errors = exc.errors()
        err = next((e for e in errors if e["type"] == "extra_forbidden"), errors[0])
        loc = list(err["loc"])
        trail = ""
        if len(loc) >= 2 and loc[0] == "conditions" and isinstance(loc[1], int):
            cid = doc["conditions"][loc[1]].get("id")
            trail, loc = f"conditions[{loc[1]}] ({cid})", loc[2:]
        for part in loc:
            trail += f"[{part}]" if isinstance(part, int) else f"{': ' if trail else ''}{part}"
        what = "unknown key" if err["type"] == "extra_forbidden" else str(err["msg"])
        more = f" (and {len(errors) - 1} more)" if len(errors) > 1 else ""
        raise InputError(
            f"not a results document: {trail or 'the top level'}: {what}{more} (`workbench schema results`)",
            file=path,
        ) from None


def load_baseline_file(path: str) -> Baseline:
    """A results JSON written by ``workbench check --json``, or a JSON list of them."""
    try:
        text = Path(path).read_text(encoding="utf-8")
    except FileNotFoundError:
        raise InputError(
            "no such file, and not a history entry (last, a run id, or a date YYYY-MM-DD)", file=path
        ) from None
    except (OSError, UnicodeDecodeError) as exc:
        raise InputError(f"cannot read the baseline: {getattr(exc, 'strerror', None) or exc}", file=path) from None
    try:
        data = json.loads(text)
    except json.JSONDecodeError as exc:
        raise InputError(f"not JSON (line {exc.lineno}, column {exc.colno}: {exc.msg})", file=path) from None
    docs = data if isinstance(data, list) else [data]
    if not docs:
        raise InputError("an empty list: no results documents to compare against", file=path)
    out: dict[str, dict[str, Any]] = {}
    for i, doc in enumerate(docs):
        where = path if not isinstance(data, list) else f"{path} [{i}]"
        validate_results(doc, where)
        if doc["aircraft"] in out:
            raise InputError(f"aircraft {doc['aircraft']!r} appears twice", file=path)
        out[doc["aircraft"]] = doc
    return Baseline(given=path, description=path, documents=out)


def baseline_from_documents(
    given: str, description: str, picked: dict[str, tuple[Any, dict[str, Any]]], history: str
) -> Baseline:
    """A baseline from history entries (``history.select``), each document validated."""
    docs: dict[str, dict[str, Any]] = {}
    runs: dict[str, dict[str, Any]] = {}
    for aircraft, (run, doc) in picked.items():
        validate_results(doc, f"{history} (run {run.id}, {aircraft})")
        docs[aircraft] = doc
        runs[aircraft] = {"run": run.id, "recorded_at": run.recorded_at, "workbench_version": run.workbench_version}
    return Baseline(given=given, description=f"{history}: {description}", documents=docs, runs=runs)


# ------------------------------------------------------------ classification


def _level_rank(f: dict[str, Any]) -> int:
    return 4 if f.get("level") is None else int(f["level"])  # null: worse than Level 3


def _graded_by_levels(old: dict[str, Any], new: dict[str, Any]) -> bool:
    return old.get("grading", "levels") == "levels" and new.get("grading", "levels") == "levels"


def _level_text(level: Any) -> str:
    return "worse than 3" if level is None else str(level)


def verdict(f: dict[str, Any] | None) -> str:
    """A finding's outcome in a few words: 'pass, Level 1 (required 1)'."""
    if f is None:
        return "absent"
    s = f["status"]
    if s not in EVALUATED:
        return s
    if f.get("grading", "levels") == "levels":
        return f"{s}, Level {_level_text(f.get('level'))} (required {f.get('required_level', 1)})"
    return s


def classify(old: dict[str, Any] | None, new: dict[str, Any] | None, tolerance: float) -> tuple[str, str]:
    """The class of one finding's change and why, in words."""
    if old is None or new is None:
        return ("new", "new finding") if old is None else ("removed", "no longer in the results")
    o, n = old["status"], new["status"]
    if o == "not-applicable" or n == "not-applicable":
        if o == n:
            return "unchanged", "not applicable"
        if o == "not-applicable":
            return "new", "now applicable"
        return "removed", f"no longer applicable: {new.get('reason') or 'no reason given'}"
    if n == "not-evaluated":
        if o == "not-evaluated":
            return "unchanged", "not evaluated"
        return "became-not-evaluated", f"now not evaluated: {new.get('reason') or 'no reason given'}"
    if o == "not-evaluated":
        return ("improved", "now evaluated, passes") if n == "pass" else ("regressed", "now evaluated, fails")
    levels = _graded_by_levels(old, new)
    worse = (o, n) == ("pass", "fail") or levels and _level_rank(new) > _level_rank(old)
    better = (o, n) == ("fail", "pass") or levels and _level_rank(new) < _level_rank(old)
    if worse:
        return "regressed", "Level worse" if levels and _level_rank(new) > _level_rank(old) else "pass -> fail"
    if better:
        return "improved", "Level better" if levels and _level_rank(new) < _level_rank(old) else "fail -> pass"
    delta = _margin_delta(old, new)
    if delta is not None and delta < -tolerance:
        return "margin-reduced", f"margin down {_by(delta)} (tolerance {tolerance:g})"
    if delta is not None and delta > tolerance:
        return "improved", f"margin up {_by(delta)} (tolerance {tolerance:g})"
    return "unchanged", "same verdict" + ("" if delta is None else f", margin within {tolerance:g}")


def _by(delta: float) -> str:
    return f"by {abs(delta):.3g}" if math.isfinite(delta) else ("from ∞" if delta < 0 else "to ∞")


def margin_of(f: dict[str, Any] | None) -> float | None:
    """The finding's margin; an infinite value (a convergent mode's time to double) that
    passes is infinitely inside its limit, one that fails infinitely outside."""
    if f is None or f["status"] not in EVALUATED:
        return None
    if f.get("margin") is not None:
        return float(f["margin"])
    value = f.get("value")
    if isinstance(value, float) and math.isinf(value) or value is None and f.get("value_note"):
        return math.inf if f["status"] == "pass" else -math.inf
    return None


def _margin_delta(old: dict[str, Any] | None, new: dict[str, Any] | None) -> float | None:
    a, b = margin_of(old), margin_of(new)
    if a is None or b is None:
        return None
    return 0.0 if a == b else b - a  # inf - inf is no change, not nan


def counts_as_regression(cls: str, old: dict[str, Any] | None) -> bool:
    if cls == "removed":  # only a finding that applied in the baseline was coverage
        return old is not None and old["status"] != "not-applicable"
    return cls in FAILING


# ------------------------------------------------------------- the document


def _snapshot(f: dict[str, Any] | None) -> dict[str, Any] | None:
    """What the audit shows of one side of a finding (every key present, null when unknown)."""
    if f is None:
        return None
    keys = ("status", "grading", "level", "required_level", "metric", "value", "unit", "value_note", "margin")
    snap = {k: f.get(k) for k in keys}
    snap["grading"] = snap["grading"] or "levels"
    snap["reason"] = f.get("reason") if f["status"] in ("not-evaluated", "not-applicable") else None
    return snap


def _by_id(items: Iterable[dict[str, Any]], key: str) -> dict[str, dict[str, Any]]:
    return {x[key]: x for x in items}


def _merged(new_ids: Sequence[str], old_ids: Sequence[str]) -> list[str]:
    """Today's order, with what only the baseline has after it (in the baseline's order)."""
    have = set(new_ids)
    return list(new_ids) + [i for i in old_ids if i not in have]


def _metric_text(m: dict[str, Any] | None) -> str:
    if m is None:
        return "absent"
    if m.get("value") is None:
        return "∞" if m.get("infinite") else "not computed"
    return _fmt(m["value"])


def _fmt(x: Any) -> str:
    if isinstance(x, bool) or x is None:
        return "–" if x is None else str(x)
    if isinstance(x, float) and math.isinf(x):
        return "∞" if x > 0 else "−∞"
    if isinstance(x, (int, float)):
        return f"{x:.4g}"
    if isinstance(x, list):
        return "[" + ", ".join(_fmt(v) for v in x) + "]"
    return str(x)


def _metric_changed(a: dict[str, Any] | None, b: dict[str, Any] | None) -> bool:
    if a is None or b is None:
        return a is not b
    if a.get("unit") != b.get("unit") or bool(a.get("infinite")) != bool(b.get("infinite")):
        return True
    x, y = a.get("value"), b.get("value")
    if isinstance(x, (int, float)) and isinstance(y, (int, float)) and math.isfinite(x) and math.isfinite(y):
        return abs(y - x) > _SAME * max(abs(x), abs(y))
    return bool(x != y)  # to or from infinity (or a list)


def _metric_changes(aircraft: str, cid: str, old: dict[str, Any], new: dict[str, Any]) -> list[dict[str, Any]]:
    out = []
    for name in _merged(list(new), list(old)):
        a, b = old.get(name), new.get(name)
        if not _metric_changed(a, b):
            continue
        x, y = (a or {}).get("value"), (b or {}).get("value")
        rel = (y - x) / abs(x) if isinstance(x, (int, float)) and isinstance(y, (int, float)) and x else None
        if rel is not None and not math.isfinite(rel):  # to or from infinity: no relative change
            rel = None
        out.append(
            {
                "aircraft": aircraft,
                "condition": cid,
                "metric": name,
                "before": a,
                "after": b,
                "unit": (b or a or {}).get("unit"),
                "relative_change": None if rel is None else float(f"{rel:.4g}"),
            }
        )
    return out


def _finding_row(
    aircraft: str,
    cid: str,
    rid: str,
    old: dict[str, Any] | None,
    new: dict[str, Any] | None,
    tolerance: float,
    why_gone: str,
) -> dict[str, Any]:
    cls, why = classify(old, new, tolerance)
    if cls == "removed" and new is None:
        why = why_gone
    ref = new or old or {}
    return {
        "aircraft": aircraft,
        "condition": cid,
        "requirement": rid,
        "title": ref.get("title"),
        "document": ref.get("document"),
        "class": cls,
        "counts": counts_as_regression(cls, old),
        "why": why,
        "margin_change": None if (d := _margin_delta(old, new)) is None or not math.isfinite(d) else float(f"{d:.4g}"),
        "before": _snapshot(old),
        "after": _snapshot(new),
    }


def _compare_aircraft(
    aircraft: str, old_doc: dict[str, Any] | None, new_doc: dict[str, Any], tolerance: float
) -> tuple[list[dict[str, Any]], list[dict[str, Any]]]:
    old_conds = _by_id(old_doc["conditions"], "id") if old_doc else {}
    new_conds = _by_id(new_doc["conditions"], "id")
    rows: list[dict[str, Any]] = []
    metrics: list[dict[str, Any]] = []
    for cid in _merged(list(new_conds), list(old_conds)):
        oc, nc = old_conds.get(cid), new_conds.get(cid)
        of = _by_id(oc["findings"], "requirement") if oc else {}
        nf = _by_id(nc["findings"], "requirement") if nc else {}
        gone = f"condition {cid} is no longer in the aircraft file" if nc is None else "requirement no longer checked"
        for rid in _merged(list(nf), list(of)):
            rows.append(_finding_row(aircraft, cid, rid, of.get(rid), nf.get(rid), tolerance, gone))
        if oc is not None and nc is not None:
            metrics.extend(_metric_changes(aircraft, cid, oc.get("metrics", {}), nc.get("metrics", {})))
    return rows, metrics


def _inputs(aircraft: str, old: dict[str, Any] | None, new: dict[str, Any], run: dict[str, Any] | None):
    if old is None:
        return {"aircraft": aircraft, "in_baseline": False}
    before, after = old.get("catalogue", {}), new.get("catalogue", {})
    return {
        "aircraft": aircraft,
        "in_baseline": True,
        "baseline_run": run,
        "input_sha256": {"before": old.get("input_sha256"), "after": new.get("input_sha256")},
        "input_changed": old.get("input_sha256") != new.get("input_sha256"),
        "workbench_version": {"before": old.get("workbench_version"), "after": new.get("workbench_version")},
        "catalogue_changes": [
            {"document": d, "before": before.get(d), "after": after.get(d)}
            for d in _merged(list(after), list(before))
            if before.get(d) != after.get(d)
        ],
    }


def audit_document(baseline: Baseline, current: Sequence[dict[str, Any]], tolerance: float) -> dict[str, Any]:
    """Compare every finding of ``current`` (results documents) with the baseline."""
    if math.isnan(tolerance) or tolerance < 0:
        raise WorkbenchError(f"--tolerance {tolerance:g}: give a margin loss >= 0 (a fraction of the limit, e.g. 0.05)")
    names = [d["aircraft"] for d in current]
    if not any(n in baseline.documents for n in names):
        held = ", ".join(sorted(baseline.documents)) or "nothing"
        raise InputError(
            f"the baseline holds {held}; none of the audited aircraft ({', '.join(names)}) is in it",
            file=baseline.description,
        )
    rows: list[dict[str, Any]] = []
    metrics: list[dict[str, Any]] = []
    inputs = []
    for doc in current:
        old = baseline.documents.get(doc["aircraft"])
        r, m = _compare_aircraft(doc["aircraft"], old, doc, tolerance)
        rows.extend(r)
        metrics.extend(m)
        inputs.append(_inputs(doc["aircraft"], old, doc, baseline.runs.get(doc["aircraft"])))
    classes = {c: sum(1 for r in rows if r["class"] == c) for c in CLASSES}
    failing = sum(1 for r in rows if r["counts"])
    return {
        "audit": {
            "workbench_version": __version__,
            "baseline": {"given": baseline.given, "description": baseline.description},
            "tolerance": tolerance,  # inf: margins not compared ("inf" in the JSON)
            "aircraft": names,
        },
        "summary": {
            "findings": len(rows),
            "classes": classes,
            "regressions": failing,
            "metric_changes": len(metrics),
            "exit_code": 1 if failing else 0,
        },
        "inputs": inputs,
        "findings": rows,
        "metrics": metrics,
    }


def exit_code(audit: dict[str, Any]) -> int:
    return int(audit["summary"]["exit_code"])


# ----------------------------------------------------------------- wording


def _value_text(s: dict[str, Any] | None) -> str:
    if s is None:
        return "–"
    if s.get("value") is None:
        return "∞" if s.get("value_note") else "–"  # an older document's infinity
    if isinstance(s["value"], float) and math.isinf(s["value"]):
        return _fmt(s["value"])
    unit = s.get("unit")
    return _fmt(s["value"]) + (f" {unit}" if unit and unit != "dimensionless" else "")


def _margin_text(s: dict[str, Any] | None) -> str:
    m = margin_of(s)
    return "–" if m is None else ("∞" if m == math.inf else "−∞" if m == -math.inf else _fmt(m))


def change_text(row: dict[str, Any]) -> str:
    """One line: what changed in a finding, old -> new (status/Level, value, margin)."""
    b, a = row["before"], row["after"]
    metric = (a or b or {}).get("metric") or "value"
    parts = [f"{verdict(b)} -> {verdict(a)}"]
    if (b and b["status"] in EVALUATED) or (a and a["status"] in EVALUATED):
        parts.append(f"{metric} {_value_text(b)} -> {_value_text(a)}")
        parts.append(f"margin {_margin_text(b)} -> {_margin_text(a)}")
    reason = (a or {}).get("reason") if row["class"] != "removed" else None
    if reason:
        parts.append(reason)
    return f"{row['class']}: {row['why']}; " + "; ".join(parts)


def _case_name(row: dict[str, Any]) -> str:
    return f"{row['aircraft']}/{row['condition']}/{row['requirement']}"


_RANK = {c: i for i, c in enumerate(CLASSES)}


def severity_key(row: dict[str, Any]) -> tuple[Any, ...]:
    """Most severe first: failing before not, by class, then by Levels lost and margin lost."""
    b, a = row["before"] or {}, row["after"] or {}
    steps = 0
    if b.get("status") in EVALUATED and a.get("status") in EVALUATED:
        steps = _level_rank(a) - _level_rank(b)
    margin = row["margin_change"] if row["margin_change"] is not None else 0.0
    return (
        not row["counts"],
        _RANK[row["class"]],
        -steps,
        margin,
        row["aircraft"],
        row["condition"],
        row["requirement"],
    )


def _no_tolerance(tol: Any) -> bool:
    """Margins are not compared (--tolerance inf; older audit documents wrote null)."""
    return tol is None or math.isinf(tol)


def console_summary(audit: dict[str, Any], limit: int = 20) -> str:
    """What the command prints: the counts, every failing finding, the first others."""
    s = audit["summary"]
    head = audit["audit"]
    tol = head["tolerance"]
    tol_text = "inf (margins not compared)" if _no_tolerance(tol) else format(tol, "g")
    lines = [
        f"audit of {len(head['aircraft'])} aircraft against {head['baseline']['description']}: "
        f"{s['findings']} findings compared (margin tolerance {tol_text})"
    ]
    lines.extend("  " + line for line in _inputs_lines(audit["inputs"]))
    lines.append("  " + " · ".join(f"{c} {s['classes'][c]}" for c in CLASSES))
    changed = sorted((r for r in audit["findings"] if r["class"] != "unchanged"), key=severity_key)
    shown = [r for r in changed if r["counts"]] + [r for r in changed if not r["counts"]][:limit]
    for r in shown:
        tag = "FAIL" if r["counts"] else "    "
        lines.append(f"{tag} {_case_name(r)}: {change_text(r)}")
    if len(shown) < len(changed):
        lines.append(f"     … {len(changed) - len(shown)} more changes (--html, --json)")
    lines.append(f"metric values changed: {s['metric_changes']}")
    n = s["regressions"]
    lines.append(
        f"result: {n} finding{'s' if n != 1 else ''} got worse (exit 1)" if n else "result: nothing got worse (exit 0)"
    )
    return "\n".join(lines) + "\n"


def _inputs_lines(inputs: list[dict[str, Any]]) -> list[str]:
    """The baseline runs used, and only the aircraft whose inputs changed (a nightly audit
    of an unchanged database stays short)."""
    runs = sorted({i["baseline_run"]["run"] for i in inputs if i.get("baseline_run")})
    when = {i["baseline_run"]["run"]: i["baseline_run"]["recorded_at"] for i in inputs if i.get("baseline_run")}
    lines = []
    if len(runs) == 1:
        lines.append(f"baseline run {runs[0]}, recorded {when[runs[0]]}")
    elif runs:
        lines.append(f"baseline runs {_ranges(runs)}, recorded {min(when.values())} to {max(when.values())}")
    quiet = 0
    for inp in inputs:
        text = _inputs_text(inp, with_run=False)
        if inp["in_baseline"] and not inp["input_changed"] and not inp["catalogue_changes"]:
            quiet += 1
        else:
            lines.append(text)
    if quiet:
        lines.append(
            f"{quiet} aircraft with the baseline's input file and catalogue"
            if quiet < len(inputs)
            else "input files and catalogue as in the baseline"
        )
    return lines


def _ranges(ids: list[int]) -> str:
    """1, 2, 3, 5 -> '1-3, 5'."""
    spans: list[list[int]] = []
    for i in ids:
        if spans and i == spans[-1][1] + 1:
            spans[-1][1] = i
        else:
            spans.append([i, i])
    return ", ".join(str(a) if a == b else f"{a}–{b}" for a, b in spans)


def _inputs_text(inp: dict[str, Any], with_run: bool = True) -> str:
    name = inp["aircraft"]
    if not inp["in_baseline"]:
        return f"{name}: not in the baseline (every finding is new)"
    bits = []
    run = inp.get("baseline_run")
    if run and with_run:
        bits.append(f"baseline run {run['run']} of {run['recorded_at']}")
    sha = inp["input_sha256"]
    bits.append(
        f"input file changed (sha256 {str(sha['before'])[:12]} -> {str(sha['after'])[:12]})"
        if inp["input_changed"]
        else "input file unchanged"
    )
    cat = inp["catalogue_changes"]
    bits.append("catalogue changed: " + ", ".join(c["document"] for c in cat) if cat else "catalogue unchanged")
    wv = inp["workbench_version"]
    if wv["before"] != wv["after"]:
        bits.append(f"workbench {wv['before']} -> {wv['after']}")
    return f"{name}: " + "; ".join(bits)


# ------------------------------------------------------------------- JUnit


def junit_xml(audit: dict[str, Any]) -> str:
    """JUnit XML (the schema Jenkins, GitLab and the GitHub test-report actions read): a
    test suite per aircraft, a test case per condition x requirement; a failure for every
    finding that fails the audit, skipped where neither side was evaluated."""
    root = ET.Element("testsuites", name="workbench audit")
    totals = {"tests": 0, "failures": 0, "skipped": 0}
    for name in audit["audit"]["aircraft"]:
        rows = [r for r in audit["findings"] if r["aircraft"] == name]
        suite = ET.SubElement(root, "testsuite", name=name)
        props = ET.SubElement(suite, "properties")
        ET.SubElement(props, "property", name="baseline", value=audit["audit"]["baseline"]["description"])
        tol = audit["audit"]["tolerance"]
        ET.SubElement(props, "property", name="tolerance", value="inf" if _no_tolerance(tol) else format(tol, "g"))
        counts = {"tests": len(rows), "failures": 0, "skipped": 0}
        for r in rows:
            case = ET.SubElement(suite, "testcase", classname=name, name=_case_name(r), time="0")
            text = change_text(r)
            if r["counts"]:
                ET.SubElement(case, "failure", message=text, type=r["class"]).text = _failure_detail(r)
                counts["failures"] += 1
            elif _skipped(r):
                ET.SubElement(case, "skipped", message=_skipped_text(r))
                counts["skipped"] += 1
            elif r["class"] != "unchanged":
                ET.SubElement(case, "system-out").text = text
        for k, v in counts.items():
            totals[k] += v
        suite.set("tests", str(counts["tests"]))
        suite.set("failures", str(counts["failures"]))
        suite.set("errors", "0")
        suite.set("skipped", str(counts["skipped"]))
        suite.set("time", "0")
    for k in ("tests", "failures"):
        root.set(k, str(totals[k]))
    root.set("errors", "0")
    root.set("skipped", str(totals["skipped"]))
    root.set("time", "0")
    ET.indent(root, space=" ")
    return '<?xml version="1.0" encoding="UTF-8"?>\n' + ET.tostring(root, encoding="unicode") + "\n"


def _skipped(row: dict[str, Any]) -> bool:
    side = row["after"] or row["before"] or {}
    return side.get("status") in ("not-evaluated", "not-applicable")


def _skipped_text(row: dict[str, Any]) -> str:
    side = row["after"] or row["before"] or {}
    text = f"{side['status'].replace('-', ' ')}: {side.get('reason') or 'no reason given'}"
    return text if row["class"] == "unchanged" else f"{row['class']} ({row['why']}); {text}"


def _failure_detail(row: dict[str, Any]) -> str:
    b, a = row["before"], row["after"]
    lines = [f"{row['requirement']}: {row['title'] or ''}".rstrip(": "), f"class: {row['class']} ({row['why']})"]
    for label, s in (("before", b), ("after", a)):
        if s is None:
            lines.append(f"{label}: absent")
            continue
        lines.append(
            f"{label}: {verdict(s)}; {s.get('metric') or 'value'} = {_value_text(s)}; margin {_margin_text(s)}"
            + (f"; {s['reason']}" if s.get("reason") else "")
        )
    return "\n".join(lines)


# -------------------------------------------------------------------- HTML

_BADGE = {
    "regressed": "fail",
    "became-not-evaluated": "ne",
    "removed": "l3",
    "margin-reduced": "l2",
    "new": "na",
    "improved": "pass",
    "unchanged": "na",
}


def _cell(s: dict[str, Any] | None) -> dict[str, str]:
    """The compliance matrix's cell look (class and text) of one side of a change."""
    from workbench.report.compliance import _cell_look

    return {"cls": "none", "text": "absent"} if s is None else _cell_look(s)


def render_audit_html(audit: dict[str, Any], report_link: str = "") -> str:
    """The audit as HTML (templates/audit.html.j2, the compliance report's CSS). Each change
    links to ``<report_link><aircraft>.html#cond-<condition>``: the compliance report of
    ``workbench report`` written to the same folder."""
    from workbench.aircraft.database import data_dir
    from workbench.report.compliance import _env, report_date

    changed = sorted((r for r in audit["findings"] if r["class"] != "unchanged"), key=severity_key)
    view = {
        "changes": [
            {
                **r,
                "badge": _BADGE[r["class"]],
                "before_text": _value_text(r["before"]),
                "after_text": _value_text(r["after"]),
                "before_margin": _margin_text(r["before"]),
                "after_margin": _margin_text(r["after"]),
                "before_cell": _cell(r["before"]),
                "after_cell": _cell(r["after"]),
            }
            for r in changed
        ],
        "metrics": [
            {**m, "before_text": _metric_text(m["before"]), "after_text": _metric_text(m["after"])}
            for m in audit["metrics"]
        ],
        "inputs": [{**i, "text": _inputs_text(i)} for i in audit["inputs"]],
        "badges": _BADGE,
        "classes": CLASSES,
        "tolerance": "inf (margins not compared)" if _no_tolerance(audit["audit"]["tolerance"])
        else format(audit["audit"]["tolerance"], "g"),
    }
    css = (data_dir("templates") / "report.css").read_text()
    return (
        _env()
        .get_template("audit.html.j2")
        .render(a=audit, v=view, css=css, version=__version__, date=report_date(), link=report_link, verdict=verdict)
    )
