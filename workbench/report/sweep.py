"""The HTML envelope report of a sweep (``workbench sweep --report DIR``): the sweep
document's summary per requirement and the Level maps, styled by the compliance report's
CSS. Rendering only: the document and the per-point grades are the inputs."""

from __future__ import annotations

import hashlib
import itertools
from dataclasses import dataclass
from typing import Any

import numpy as np

from workbench import __version__
from workbench.aircraft.database import data_dir
from workbench.report.charts import to_svg
from workbench.report.compliance import _env, report_date
from workbench.report.sweep_charts import level_map
from workbench.sweep.document import grade_grid
from workbench.sweep.run import SweepJob, SweepResult

__all__ = ["render_sweep_report"]


@dataclass(frozen=True)
class MapGroup:
    requirements: list[str]
    titles: list[str]
    charts: list[tuple[str, str]]  # (caption, svg)


def _badge(r: dict[str, Any]) -> tuple[str, str]:
    w = r["worst"]
    if w is None:
        return "ne", "n/e" if r["counts"]["not-evaluated"] else "n/a"
    if r["grading"] == "pass-fail":
        return ("pass", "pass") if w["status"] == "pass" else ("fail", "FAIL")
    lv = w["level"]
    return (f"l{lv}", f"Level {lv}") if lv is not None else ("l4", "worse than 3")


def _where(r: dict[str, Any]) -> str:
    w = r["worst"]
    if w is None:
        return ""
    return ", ".join(f"{k} {q['value']:.6g} {q['unit']}".replace(" dimensionless", " c̄") for k, q in w["at"].items())


def _value(r: dict[str, Any]) -> str:
    w = r["worst"]
    if w is None:
        return ""
    v = w["value"]
    if v.get("infinite"):
        return f"{w['metric']} ∞"
    return f"{w['metric']} {v['value']:.4g} {v['unit']}".replace(" dimensionless", "") if v["value"] is not None else ""


def _groups(job: SweepJob, res: SweepResult, doc: dict[str, Any]) -> list[MapGroup]:
    """One set of Level maps per distinct grade field (twin paragraphs share their maps)."""
    pairs = [p for p in itertools.combinations(range(len(job.grid.varies)), 2)
             if all(job.grid.varies[i].n > 1 for i in p)]
    by_hash: dict[str, tuple[list[str], list[str], Any, str]] = {}
    for r, (rec, _doc, grading) in zip(doc["requirements"], job.records):
        if r["worst"] is None or not pairs:
            continue
        g = grade_grid(res.findings[rec.id], grading)
        key = hashlib.sha256(g.tobytes() + grading.encode()).hexdigest()
        entry = by_hash.setdefault(key, ([], [], g, grading))
        entry[0].append(rec.id)
        entry[1].append(rec.title)
    out = []
    for ids, titles, g, grading in by_hash.values():
        if np.unique(g).size == 1:  # one grade at every point: said in the summary, no map needed
            continue
        charts = []
        for x, y in pairs:
            others = [v for i, v in enumerate(job.grid.varies) if i not in (x, y) and v.n > 1]
            title = ids[0] if len(ids) == 1 else f"{ids[0]} (+{len(ids) - 1})"
            worst = "; worst over " + ", ".join(f"{v.name} {v.start:g}–{v.stop:g} {v.unit}" for v in others)
            caption = f"{job.grid.varies[x].name} × {job.grid.varies[y].name}{worst if others else ''}"
            svg = to_svg(level_map(g, job.grid, (x, y), grading, title))
            charts.append((caption.replace(" dimensionless", " c̄"), svg))
        out.append(MapGroup(ids, titles, charts))
    return out


def render_sweep_report(doc: dict[str, Any], res: SweepResult, job: SweepJob) -> str:
    css = (data_dir("templates") / "report.css").read_text()
    rows = [{"r": r, "badge": _badge(r), "where": _where(r), "value": _value(r),
             "crossings": sum(b["points"] for b in r["boundaries"])} for r in doc["requirements"]]
    graded = sorted((x for x in rows if x["r"]["worst"] is not None), key=_severity)
    idle = [x for x in rows if x["r"]["worst"] is None]
    return _env().get_template("sweep.html.j2").render(
        d=doc, rows=graded, idle=idle, groups=_groups(job, res, doc), css=css, version=__version__,
        date=report_date()
    )


def _severity(row: dict[str, Any]) -> tuple:
    """Failures first, then by worst Level (worse first), then requirement id."""
    w = row["r"]["worst"]
    level = 4 if w["level"] is None else w["level"]
    return (w["status"] != "fail", -level if row["r"]["grading"] == "levels" else 0, row["r"]["requirement"])
