"""The ``workbench gain`` command : a gain study."""

from __future__ import annotations

import click

from workbench.aircraft.database import resolve_aircraft
from workbench.catalogue.records import load_catalogue
from workbench.errors import WorkbenchError
from workbench.results.document import _round, write_json
from workbench.results.gain_study import find_loop, gain_study
from workbench.units import UnitParseError, to_internal

__all__ = ["gain_cmd", "parse_range", "summary_lines"]


def parse_range(text: str, unit: str) -> tuple[float, float]:
    """``LO:HI`` in the loop's gain unit (plain numbers, or quantities with units)."""
    parts = text.split(":")
    if len(parts) != 2:
        raise WorkbenchError(f"--range {text!r}: write LO:HI, e.g. 0:4")
    try:
        lo, hi = (to_internal(p.strip(), unit) for p in parts)
    except UnitParseError as exc:
        raise WorkbenchError(f"--range {text!r}: {exc}") from None
    if not lo < hi:
        raise WorkbenchError(f"--range {text!r}: LO must be below HI")
    return lo, hi


def _fmt(x: float | None, unit: str = "") -> str:
    if x is None:
        return "∞" if not unit else f"∞ {unit}"
    return f"{x:.4g} {unit}".strip()


def _runs(runs: list[list[float]]) -> str:
    return ", ".join(f"[{a:.4g}, {b:.4g}]" for a, b in runs) or "none"


def summary_lines(doc: dict) -> list[str]:
    lp, nom, m = doc["loop"], doc["nominal"], doc["margins"]
    unit = lp["gain"]["unit"]
    l1 = doc["level1_min_gain"]["value"]
    lines = [
        f"{doc['aircraft']} {doc['condition']}: loop {lp['name']!r} ({lp['input']} -> {lp['surface']}), "
        f"{doc['requirement']} on {doc['metric']}",
        f"  swept {doc['range']['value'][0]:.4g} to {doc['range']['value'][1]:.4g} {unit}: "
        f"{doc['refinement']['evaluations']} evaluations, "
        + (
            f"boundaries bisected to {doc['refinement']['relative_tolerance']:.1%}"
            if doc["refinement"].get("complete", True)
            else f"bisection stopped at its budget: not every boundary is bracketed to "
            f"{doc['refinement']['relative_tolerance']:.1%}"
        ),
        f"  nominal gain {nom['gain']['value']:.4g} {unit}: Level {nom['level']}, {nom['status']}, "
        f"{doc['metric']} = {_fmt(nom['value']['value'], nom['value']['unit'] or '')}",
    ]
    for level in ("1", "2", "3"):
        lines.append(f"  Level {level}: {_runs(doc['ranges'][level])} {unit}")
    if doc["worse_than_level_3"]:
        lines.append(f"  worse than Level 3: {_runs(doc['worse_than_level_3'])} {unit}")
    if doc["unstable"]:
        runs = _runs(doc["unstable"])
        lines.append(f"  closed loop unstable (a divergent root the open loop does not have): {runs} {unit}")
    lines.append(f"  smallest gain reaching Level 1: {_fmt(l1, unit) if l1 is not None else 'not reached'}")
    gm = m["gain_margin"]["value"]
    pm = m["phase_margin"]["value"]
    lines.append(
        f"  margins at the nominal gain: GM {_fmt(gm, 'dB')}"
        + (
            f" at {m['phase_crossover']['value']:.4g} rad/s (critical gain {m['critical_gain']['value']:.4g} {unit})"
            if gm is not None
            else ""
        )
        + f", PM {_fmt(pm, 'deg')}"
        + (f" at {m['gain_crossover']['value']:.4g} rad/s" if pm is not None else "")
    )
    return lines


@click.command("gain")
@click.argument("aircraft")
@click.option("--condition", "-c", required=True, help="Condition id.")
@click.option("--loop", "loop_name", required=True, help="Name of the sas loop whose gain is swept.")
@click.option("--requirement", "-r", required=True, help="Requirement id, e.g. 'MIL-F-8785C 3.3.1.1'.")
@click.option("--range", "gain_range", help="LO:HI in the loop's gain unit (default 0 to 4x the nominal gain).")
@click.option("--json", "json_out", type=click.Path(dir_okay=False), help="Write the gain study here.")
def gain_cmd(
    aircraft: str, condition: str, loop_name: str, requirement: str, gain_range: str | None, json_out: str | None
) -> None:
    """Sweep one loop's gain and grade a requirement along it (Level ranges, root locus, margins)."""
    ac = resolve_aircraft(aircraft)
    fc = ac.condition(condition)
    loop = find_loop(fc, loop_name, ac.path)
    cat = load_catalogue()
    rec = cat.record(requirement)
    rng = parse_range(gain_range, loop.gain_unit) if gain_range else None
    doc = _round(gain_study(ac, fc, loop_name, rec, cat, rng))
    for line in summary_lines(doc):
        click.echo(line)
    if json_out:
        write_json(doc, json_out)
        click.echo(f"wrote {json_out}")
