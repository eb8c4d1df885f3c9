"""The sweep results: the JSON document (worst case and Level boundaries per requirement)
and the per-point table. Plain data built from a :class:`~workbench.sweep.run.SweepResult`;
no computation of metrics here.

Document (``workbench sweep --json``), floats rounded as the results document's:

- ``points``: the number of grid points evaluated; ``vary``: the grid axes (name, unit,
  start, stop, n, values); the aircraft, condition, input sha256, catalogue sha256 and
  the assumptions of the re-scaling;
- ``requirements``: per catalogue record swept, ``counts`` by status, ``levels`` (points
  per achieved Level, military documents), ``worst`` (status, Level, margin, the metric
  value with its unit and ``at``: the varied quantities of the worst point, ties broken
  by the smallest margin, then grid order), ``reasons`` (not evaluated / not applicable,
  with point counts), and ``boundaries``: per grid axis and pair of grades, the points
  between two neighbours whose grade differs (the boundary lies between them; ``at``
  gives the midpoint along that axis and the other quantities);
- ``not_swept``: records the sweep does not evaluate, with the reason.
"""

from __future__ import annotations

import io
import math
from typing import Any

import numpy as np

from workbench import __version__
from workbench.catalogue.grading import FAIL, NA, NE, PASS, STATUS_CODES, WORSE, RecordArrays
from workbench.catalogue.records import Catalogue
from workbench.metrics.registry import DECLARED
from workbench.results.document import _round, quantity
from workbench.sweep.grid import Grid, assumptions
from workbench.sweep.run import FLIGHT_UNITS, SWEPT, SweepJob, SweepResult

__all__ = ["sweep_document", "sweep_table", "table_bytes", "grade_grid", "grade_label"]


def grade_grid(ra: RecordArrays, grading: str) -> np.ndarray:
    """Per point: 0 not graded (not evaluated / not applicable); Levels 1-3, 4 = worse than
    Level 3; pass-fail documents: 1 pass, 2 fail."""
    evaluated = (ra.status == PASS) | (ra.status == FAIL)
    if grading == "pass-fail":
        return np.where(evaluated, np.where(ra.status == PASS, 1, 2), 0).astype(np.int8)
    return np.where(evaluated, ra.level, 0).astype(np.int8)


def grade_label(g: int, grading: str) -> Any:
    if grading == "pass-fail":
        return "pass" if g == 1 else "fail"
    return None if g == WORSE else int(g)


def _at(grid: Grid, k: int) -> dict[str, Any]:
    coords = grid.coordinates(np.array([k]))
    return {v.name: quantity(float(coords[v.name][0]), v.unit) for v in grid.varies}


def _value(x: float, unit: str | None) -> dict[str, Any]:
    if math.isinf(x):  # written "inf" (results.dumps), flagged as the results' metrics are
        return {"value": float(x), "unit": unit, "infinite": True}
    return {"value": None if math.isnan(x) else float(x), "unit": unit}


def _worst(rec: Any, grading: str, ra: RecordArrays, grid: Grid) -> dict[str, Any] | None:
    g = grade_grid(ra, grading)
    graded = np.nonzero(g > 0)[0]
    if graded.size == 0:
        return None
    top = g[graded].max()
    at_top = graded[g[graded] == top]
    margin = np.where(np.isnan(ra.margin[at_top]), np.inf, ra.margin[at_top])
    k = int(at_top[np.lexsort((at_top, margin))[0]])
    case = rec.all_cases()[ra.case[k]]
    used = [c.metric for conds in case.levels.values() for c in conds]
    metric = next((n for n in rec.metrics if n in used), rec.metrics[0])
    return {
        "status": STATUS_CODES[ra.status[k]],
        "level": grade_label(int(top), "levels") if grading == "levels" else None,
        "margin": None if np.isnan(ra.margin[k]) else float(ra.margin[k]),
        "metric": metric,
        "value": _value(float(ra.value[k]), DECLARED.get(metric)),
        "at": _at(grid, k),
        "points": int(at_top.size),
    }


def _reasons(ra: RecordArrays) -> dict[str, list[dict[str, Any]]]:
    out: dict[str, list[dict[str, Any]]] = {}
    for code in (NE, NA):
        sel = ra.status == code
        if not sel.any():
            continue
        ids, counts = np.unique(ra.reason[sel], return_counts=True)
        out[STATUS_CODES[code]] = [
            {"reason": ra.reasons[i] if i >= 0 else None, "points": int(c)} for i, c in zip(ids, counts)
        ]
    return out


def boundaries(g: np.ndarray, grid: Grid, grading: str) -> list[dict[str, Any]]:
    """Neighbouring grid points (along each axis) whose grades differ, both graded."""
    G = g.reshape(grid.shape)
    values = [v.values() for v in grid.varies]
    out = []
    for ax, v in enumerate(grid.varies):
        if v.n < 2:
            continue
        a = np.take(G, np.arange(v.n - 1), axis=ax)
        b = np.take(G, np.arange(1, v.n), axis=ax)
        diff = (a > 0) & (b > 0) & (a != b)
        pairs = sorted({(int(x), int(y)) for x, y in zip(a[diff], b[diff])})
        for x, y in pairs:
            where = np.nonzero(diff & (a == x) & (b == y))
            at = {}
            for j, w in enumerate(grid.varies):
                vals = values[j][where[j]]
                if j == ax:
                    vals = 0.5 * (vals + values[j][where[j] + 1])
                at[w.name] = {"value": [float(t) for t in vals], "unit": w.unit}
            out.append(
                {"along": v.name, "from": grade_label(x, grading), "to": grade_label(y, grading),
                 "points": int(where[0].size), "at": at}
            )
    return out


def _requirement(rec: Any, doc: str, grading: str, ra: RecordArrays, grid: Grid) -> dict[str, Any]:
    g = grade_grid(ra, grading)
    counts = {s: int((ra.status == i).sum()) for i, s in enumerate(STATUS_CODES)}
    d: dict[str, Any] = {
        "requirement": rec.id,
        "title": rec.title,
        "document": doc,
        "grading": grading,
        "metric": rec.metrics[0] if rec.metrics else None,
        "unit": DECLARED.get(rec.metrics[0]) if rec.metrics else None,
        "verified": rec.verified,
        "counts": counts,
    }
    if grading == "levels":
        d["levels"] = {str(lv): int((g == lv).sum()) for lv in (1, 2, 3)} | {"worse than 3": int((g == WORSE).sum())}
    d["worst"] = _worst(rec, grading, ra, grid)
    d["reasons"] = _reasons(ra)
    d["boundaries"] = boundaries(g, grid, grading)
    return d


def sweep_document(job: SweepJob, res: SweepResult, catalogue: Catalogue, skipped: list[dict[str, str]]) -> dict:
    ac, fc, grid = job.aircraft, job.condition, job.grid
    reqs = [_requirement(rec, doc, grading, res.findings[rec.id], grid) for rec, doc, grading in job.records]
    doc = {
        "aircraft": ac.id,
        "name": ac.name,
        "class": ac.klass,
        "input_sha256": ac.sha256,
        "workbench_version": __version__,
        "catalogue": {d: catalogue.hashes[d] for d in catalogue.documents if d in ac.basis},
        "condition": {"id": fc.id, "phase": fc.phase, "category": fc.category,
                      "speed": quantity(fc.V, "ft/s"), "altitude": quantity(fc.altitude, "ft"),
                      "weight": quantity(fc.weight, "lbf")},
        "cg_reference": None if job.cg_ref is None else quantity(job.cg_ref, "dimensionless"),
        "vary": [
            {"name": v.name, "unit": v.unit, "start": v.start, "stop": v.stop, "n": v.n,
             "values": [float(x) for x in v.values()]}
            for v in grid.varies
        ],
        "points": grid.size,
        "assumptions": assumptions(grid, job.cg_ref, fc, job.aircraft),
        "requirements": reqs,
        "not_swept": skipped,
    }
    return _round(doc)


def sweep_table(job: SweepJob, res: SweepResult):
    """One row per grid point: the flight condition, the swept metrics and each requirement's
    status and Level. Column names carry the unit: ``speed [ft/s]``."""
    import pandas as pd

    cols: dict[str, Any] = {"point": np.arange(job.grid.size)}
    for k, unit in FLIGHT_UNITS.items():
        cols[f"{k} [{unit}]"] = res.flight[k]
    for k in sorted(SWEPT):
        m = res.metrics[k]
        cols[f"{k} [{m.unit}]"] = m.value
    for rec, _doc, grading in job.records:
        ra = res.findings[rec.id]
        cols[f"{rec.id}: status"] = pd.Categorical.from_codes(ra.status.astype(int), list(STATUS_CODES))
        if grading == "levels":
            lv = pd.array(np.where(ra.level > 0, ra.level, 0), dtype="Int8")
            lv[(ra.level == 0) | (ra.level == WORSE)] = pd.NA
            cols[f"{rec.id}: level"] = lv
        cols[f"{rec.id}: margin [dimensionless]"] = ra.margin
    return pd.DataFrame(cols)


def table_bytes(df) -> bytes:
    buf = io.BytesIO()
    df.to_parquet(buf, index=False, engine="pyarrow", compression="zstd")
    return buf.getvalue()
