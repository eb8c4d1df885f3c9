"""The ``workbench sweep`` command ."""

from __future__ import annotations

import re

import click

from workbench import api
from workbench.report.typeset import quantity_text

from .common import (
    catalogue_option,
    check_stack_outputs,
    count_progress,
    echo_written,
    scheduler_option,
    where_run,
    workers_option,
)

__all__ = ["sweep_cmd", "given_units"]


def given_units(varies: tuple[str, ...]) -> dict[str, str]:
    """The unit each --vary quantity was given in (``speed=250kt:350kt:5`` -> kt), so the
    summary speaks the user's units; a plain number means the quantity's internal unit."""
    from workbench.sweep.grid import VARY_UNITS
    from workbench.units import Q_

    out = {}
    for spec in varies:
        name, _eq, rest = spec.partition("=")
        name = name.strip()
        if name not in VARY_UNITS:
            continue
        start = rest.split(":")[0].strip()
        m = re.match(r"^[-+]?(\d+\.?\d*|\.\d+)([eE][-+]?\d+)?\s*(.*)$", start)
        unit = m.group(3).strip() if m else ""
        try:  # the user's own spelling ("kt", not pint's "kn"), if pint reads it
            Q_(1.0, unit).to(VARY_UNITS[name]) if unit else None
        except Exception:  # noqa: BLE001 - parse_vary has already accepted or refused the text
            unit = ""
        out[name] = unit or VARY_UNITS[name]
    return out


def _at_text(name: str, q: dict, units: dict[str, str]) -> str:
    from workbench.units import Q_

    unit = units.get(name)
    value = q["value"]
    if unit and unit != q["unit"] and isinstance(value, (int, float)):
        value = Q_(value, q["unit"]).to(unit).magnitude
        return f"{name} {quantity_text(float(value), unit, 5)}"
    return f"{name} {quantity_text(value, q['unit'], 6)}"


def _summary(doc: dict, units: dict[str, str] | None = None) -> list[str]:
    lines = [
        f"{doc['aircraft']} {doc['condition']['id']}: {doc['points']:,} points, "
        f"{len(doc['requirements'])} requirements swept, {len(doc['not_swept'])} not swept"
    ]
    for r in doc["requirements"]:
        w = r["worst"]
        if w is None:
            continue
        grade = (
            w["status"]
            if r["grading"] == "pass-fail"
            else (f"Level {w['level']}" if w["level"] is not None else "worse than Level 3")
        )
        at = ", ".join(_at_text(k, q, units or {}) for k, q in w["at"].items())
        val = w["value"]["value"]
        if w["value"].get("infinite") or val in ("inf", "-inf"):
            shown = "∞" if val != "-inf" else "-∞"
        else:
            shown = "n/a" if val is None else quantity_text(val, w["value"]["unit"])
        lines.append(
            f"  {r['requirement']}: worst {grade} ({w['metric']} {shown}) at {at}; "
            f"{sum(b['points'] for b in r['boundaries'])} boundary crossings"
        )
    return lines


@click.command("sweep")
@click.argument("aircraft")
@click.option("--condition", "condition", required=True, help="The condition whose derivatives are held.")
@click.option(
    "--vary",
    "varies",
    multiple=True,
    required=True,
    help="NAME=START:STOP:N, NAME in speed, altitude, weight, cg (e.g. speed=200ft/s:400ft/s:100).",
)
@click.option("--cg-ref", help="Centre of gravity of the condition's data, fraction of cbar (with --vary cg).")
@click.option("--json", "json_out", type=click.Path(dir_okay=False), help="Write the sweep document here.")
@click.option("--table", "table_out", type=click.Path(dir_okay=False), help="Write one row per point (Parquet).")
@click.option("--report", "report_dir", help="Write the HTML envelope report into this folder.")
@workers_option(1, "the grid's blocks of points")
@scheduler_option
@click.option("--quiet", "-q", is_flag=True, help="No progress bar.")
@click.option("--bare", is_flag=True, help="Sweep the bare airframe of a condition that closes sas loops.")
@catalogue_option
def sweep_cmd(
    aircraft: str,
    condition: str,
    varies: tuple[str, ...],
    cg_ref: str | None,
    json_out: str | None,
    table_out: str | None,
    report_dir: str | None,
    workers: int,
    scheduler: str | None,
    quiet: bool,
    bare: bool,
    catalogue_dir: str | None,
) -> None:
    """Evaluate the requirements of AIRCRAFT's CONDITION over a grid of speed, altitude, weight and cg."""
    where = where_run(workers, scheduler)
    check_stack_outputs(json_out, table_out, report_dir)
    with count_progress("sweep", quiet) as bar:
        result = api.sweep(
            aircraft, condition, varies, cg_ref=cg_ref, bare=bare, catalogue=catalogue_dir, workers=workers,
            scheduler=scheduler, progress=bar.advance,
        )
    written = result.write(json=json_out, table=table_out, report=report_dir)
    for line in _summary(result.document, given_units(varies)):
        click.echo(line)
    size = result.job.grid.size
    click.echo(
        f"evaluated in {result.elapsed:.2f} s ({size / max(result.elapsed, 1e-9):,.0f} points/s, {where})", err=True
    )
    echo_written(written)
