"""The results document as tables: pandas DataFrames of its findings, metrics and modes, and
the compact HTML tables a notebook shows (the compliance matrix of the findings, a
condition's modes).

Everything here reads a results document (``results_document``) and the catalogue it was
graded against (for where each requirement is printed: document, paragraph, table or
figure, page); nothing is computed again. Every number keeps its unit: the findings and
metrics frames have a ``unit`` column, the modes frame carries the unit in the column name
(``wn [rad/s]``), and the HTML tables print it beside the number.
"""

from __future__ import annotations

import html
import math
from typing import TYPE_CHECKING, Any

from workbench.errors import WorkbenchError

if TYPE_CHECKING:  # pandas is imported when a frame is asked for
    import pandas as pd

    from workbench.catalogue.records import Catalogue

__all__ = [
    "FINDING_COLUMNS",
    "METRIC_COLUMNS",
    "MODE_UNITS",
    "where_printed",
    "findings_frame",
    "metrics_frame",
    "modes_frame",
    "compliance_html",
    "modes_html",
]

#: the findings frame's columns, in order. ``value`` and ``margin_in_unit`` are in ``unit``;
#: ``margin`` is the normalised margin of the findings (a fraction of max(|limit|, scale))
FINDING_COLUMNS = (
    "aircraft", "condition", "requirement", "document", "paragraph", "table", "figure", "page", "title",
    "grading", "case", "metric", "value", "unit", "status", "level", "required_level", "margin",
    "margin_in_unit", "verified", "reason",
)

#: the metrics frame's columns, in order (``value`` in ``unit``; ``reason`` why there is none)
METRIC_COLUMNS = ("aircraft", "condition", "metric", "value", "unit", "reason", "note")

#: the unit of each number of a mode in the results document (modes carry no unit there)
MODE_UNITS = {
    "wn": "rad/s", "zeta": "dimensionless", "period": "s", "tau": "s", "time_constant": "s",
    "time_to_half": "s", "time_to_double": "s",
}


def where_printed(catalogue: Catalogue | None, requirement: str) -> dict[str, Any]:
    """Where a requirement's limits are printed: document, paragraph, table, figure, page
    (None where the record says nothing, or is not in ``catalogue``)."""
    out: dict[str, Any] = {"document": None, "paragraph": None, "table": None, "figure": None, "page": None}
    if catalogue is None:
        return out
    try:
        rec = catalogue.record(requirement)
    except WorkbenchError:
        return out
    src = rec.source
    doc = src.document or requirement.split(" ")[0]
    out.update(document=doc, paragraph=_paragraph(requirement, doc), table=src.table, figure=src.figure,
               page=src.page)
    return out


def _paragraph(requirement: str, document: str) -> str | None:
    """The paragraph of a record id: the id without its document ("MIL-F-8785C 3.2.1.1" ->
    "3.2.1.1"); a section numbered from the document's part keeps the part ("14 CFR
    23.143(c)" -> "23.143(c)", "CS 23.181(b)" of the document CS-23 likewise)."""
    for prefix in (document, document.replace("-", " ")):
        if requirement.startswith(prefix):
            rest = requirement[len(prefix):]
            if rest.startswith("."):  # the part number belongs to the section number
                return prefix.split()[-1].split("-")[-1] + rest
            return rest.strip() or None
    return requirement


def _finding_rows(doc: dict[str, Any], catalogue: Catalogue | None) -> list[dict[str, Any]]:
    rows = []
    for c in doc["conditions"]:
        for f in c["findings"]:
            printed = where_printed(catalogue, f["requirement"])
            row = {k: f.get(k) for k in FINDING_COLUMNS}
            row.update(aircraft=doc["aircraft"], condition=c["id"], **printed)
            row["document"] = f.get("document") or printed["document"]
            rows.append(row)
    return rows


def findings_frame(doc: dict[str, Any], catalogue: Catalogue | None = None) -> pd.DataFrame:
    """One row per finding of every condition (columns :data:`FINDING_COLUMNS`)."""
    import pandas as pd

    return pd.DataFrame(_finding_rows(doc, catalogue), columns=list(FINDING_COLUMNS))


def metrics_frame(doc: dict[str, Any]) -> pd.DataFrame:
    """One row per metric of every condition (columns :data:`METRIC_COLUMNS`); a metric that
    could not be computed has no value and its reason."""
    import pandas as pd

    rows = []
    for c in doc["conditions"]:
        for name, m in c["metrics"].items():
            rows.append({
                "aircraft": doc["aircraft"], "condition": c["id"], "metric": name, "value": m.get("value"),
                "unit": m.get("unit"), "reason": m.get("reason"), "note": m.get("note"),
            })
    return pd.DataFrame(rows, columns=list(METRIC_COLUMNS))


def _mode_rows(condition: dict[str, Any]) -> list[dict[str, Any]]:
    rows = []
    for name, m in condition["modes"].items():
        row: dict[str, Any] = {"mode": name, "form": m.get("form"), "stable": m.get("stable")}
        for key, unit in MODE_UNITS.items():
            row[f"{key} [{unit}]"] = m.get(key)
        rows.append(row)
    return rows


def modes_frame(condition: dict[str, Any]) -> pd.DataFrame:
    """One row per mode of a condition of the results document; units in the column names."""
    import pandas as pd

    cols = ["mode", "form", "stable", *(f"{k} [{u}]" for k, u in MODE_UNITS.items())]
    return pd.DataFrame(_mode_rows(condition), columns=cols)


def _num(x: Any, unit: str | None = None, signed: bool = False) -> str:
    """A number as the tables print it: 4 significant digits, its unit (none when
    dimensionless), ∞ for an infinite one, an en dash for none."""
    if x is None:
        return "–"
    if isinstance(x, str) and x in ("inf", "-inf"):
        x = float(x)
    if isinstance(x, bool) or not isinstance(x, (int, float)):
        return html.escape(str(x))
    if math.isinf(x):
        text = "∞" if x > 0 else "−∞"
    else:
        text = f"{x:+.4g}" if signed else f"{x:.4g}"
    shown = "" if unit in (None, "", "dimensionless") else f" {unit}"
    return html.escape(text + shown)


_STATUS_STYLE = {
    "pass": "color:#176117", "fail": "color:#a40000;font-weight:bold", "not-evaluated": "color:#8a5a00",
    "not-applicable": "color:#666",
}
_TABLE = 'style="border-collapse:collapse;font-size:90%"'
_CELL = 'style="padding:1px 6px;text-align:left;border-bottom:1px solid #ddd"'


_NOWRAP = 'style="padding:1px 6px;text-align:left;border-bottom:1px solid #ddd;white-space:nowrap"'


def _table(caption: str, head: list[str], rows: list[list[str]], wrap: tuple[int, ...] = ()) -> str:
    """An HTML table; the columns ``wrap`` may wrap (long texts), the others stay on a line."""
    th = "".join(f"<th {_CELL}>{html.escape(h)}</th>" for h in head)
    body = "".join(
        "<tr>" + "".join(f"<td {_CELL if k in wrap else _NOWRAP}>{c}</td>" for k, c in enumerate(r)) + "</tr>"
        for r in rows
    )
    return f"<table {_TABLE}><caption style=\"text-align:left\">{caption}</caption><tr>{th}</tr>{body}</table>"


def compliance_html(doc: dict[str, Any], catalogue: Catalogue | None = None) -> str:
    """The compliance matrix of a results document as one compact HTML table: requirement,
    document, paragraph / table, page, status, Level (achieved / required) and the margin in
    the metric's unit, one row per finding of every condition (the not-applicable ones counted
    in the caption, not listed)."""
    rows = []
    skipped = 0
    for r in _finding_rows(doc, catalogue):
        if r["status"] == "not-applicable":
            skipped += 1
            continue
        where = ", ".join(
            x for x in (r["paragraph"], r["table"] and f"table {r['table']}", r["figure"] and f"figure {r['figure']}")
            if x
        )
        if r["grading"] == "levels" and r["status"] in ("pass", "fail"):
            level = f"{r['level'] if r['level'] is not None else 'worse than 3'}"
            level += f" (req. {r['required_level']})" if r["required_level"] is not None else ""
        else:
            level = "–"
        status = f"<span style=\"{_STATUS_STYLE.get(r['status'], '')}\">{html.escape(str(r['status']))}</span>"
        rows.append([
            html.escape(str(r["condition"])), html.escape(str(r["requirement"])),
            html.escape(str(r["document"] or "–")),
            html.escape(where or "–"), html.escape("–" if r["page"] is None else str(r["page"])), status,
            html.escape(level), _num(r["margin_in_unit"], r["unit"], signed=True),
        ])
    caption = (
        f"<b>{html.escape(doc['aircraft'])}</b> ({html.escape(str(doc.get('name', '')))}): "
        f"{len(rows)} findings" + (f", {skipped} not applicable (not listed)" if skipped else "")
    )
    head = ["condition", "requirement", "document", "paragraph / table", "page", "status", "Level", "margin"]
    return _table(caption, head, rows, wrap=(1, 3))


def modes_html(condition: dict[str, Any], aircraft: str = "") -> str:
    """A condition's modes as a compact HTML table, units in the header."""
    head = ["mode", "form", "stable", *(f"{k} [{u}]" if u != "dimensionless" else k for k, u in MODE_UNITS.items())]
    rows = [
        [html.escape(r["mode"]), html.escape(str(r["form"])), html.escape(str(r["stable"]))]
        + [_num(r[f"{k} [{u}]"]) for k, u in MODE_UNITS.items()]
        for r in _mode_rows(condition)
    ]
    title = f"{aircraft} {condition['id']}".strip()
    return _table(f"<b>{html.escape(title)}</b>: modes", head, rows)
