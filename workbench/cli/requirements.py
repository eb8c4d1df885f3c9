"""``workbench requirements`` and ``workbench explain``: the catalogue's records."""

from __future__ import annotations

from typing import Any

import click
from rich.table import Table

from workbench.catalogue.records import Record
from workbench.errors import WorkbenchError

from .common import catalogue_option, console, load_catalogue_option


@click.command("requirements")
@click.option("--document", "-d", help="Only this document (e.g. MIL-F-8785C, '14 CFR 25').")
@catalogue_option
def requirements_cmd(document: str | None, catalogue_dir: str | None) -> None:
    """List the requirement records of the catalogue."""
    cat = load_catalogue_option(catalogue_dir)
    if document and document not in cat.documents:
        raise WorkbenchError(f"no document {document!r}; the catalogue has {', '.join(cat.documents)}")
    table = Table("id", "title", "kind", "metrics", "verified", box=None, pad_edge=False)
    for rec in cat.records(document):
        table.add_row(rec.id, rec.title, rec.kind, ", ".join(rec.metrics), "yes" if rec.verified else "NO")
    console().print(table)


def _limit_text(cond: Any) -> str:
    unit = f" {cond.unit}" if cond.unit else ""
    parts = []
    ge, le = (">", "<") if cond.strict else (">=", "<=")  # "shall exceed" is strict
    if cond.min is not None:
        parts.append(f"{ge} {cond.min:g}{unit}" if isinstance(cond.min, float) else f"{ge} {cond.min}{unit}")
    if cond.max is not None:
        parts.append(f"{le} {cond.max:g}{unit}" if isinstance(cond.max, float) else f"{le} {cond.max}{unit}")
    label = f"  ({cond.label})" if cond.label else ""
    return f"{cond.metric} " + " and ".join(parts) + label


def explain_text(rec: Record, grading: str) -> str:
    src = rec.source.model_dump(exclude_none=True)
    lines = [
        rec.id,
        f"  {rec.title}",
        f"  kind: {rec.kind}; grading: {grading}; verified: "
        + ("yes" if rec.verified else "NO (not verified against the source)"),
        "  source: " + ", ".join(f"{k} {v}" for k, v in src.items()),
    ]
    if rec.verification:
        lines.append(f"  verification: {rec.verification}")
    if rec.metrics:
        lines.append("  metrics: " + ", ".join(rec.metrics))
    if rec.applies.describe() != "all":
        lines.append(f"  applies: {rec.applies.describe()}")
    for key, expr in rec.let.items():
        lines.append(f"  let {key} = {expr}")
    for case in rec.all_cases():
        lines.append(f"  case: {case.applies.describe()}")
        if case.prohibited:
            lines.append(f"    not permitted: {case.prohibited}")
        if case.not_evaluated:
            lines.append(f"    not evaluated: {case.not_evaluated}")
        for level, conds in case.levels.items():
            name = "pass" if level == "pass" else f"Level {level}"
            lines.append(f"    {name}: " + "; ".join(_limit_text(c) for c in conds))
        if case.note:
            lines.append(f"    note: {case.note}")
    for label, text in (
        ("interpretation", rec.interpretation),
        ("twin", rec.twin),
        ("differences", rec.differences),
        ("notes", rec.notes),
    ):
        if text:
            lines.append(f"  {label}: {text}")
    return "\n".join(lines)


@click.command("explain")
@click.argument("requirement")
@catalogue_option
def explain_cmd(requirement: str, catalogue_dir: str | None) -> None:
    """Print a requirement record: limits per Level, source and verification status."""
    cat = load_catalogue_option(catalogue_dir)
    rec = cat.record(requirement)
    click.echo(explain_text(rec, cat.grading(rec)))
