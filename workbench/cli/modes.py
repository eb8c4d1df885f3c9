"""``workbench modes``: the table of the modes of aircraft."""

from __future__ import annotations

import math

import click
from rich.table import Table

from workbench.aircraft.database import embedded_ids, resolve_aircraft
from workbench.modes.analysis import ConditionAnalysis, analyse
from workbench.modes.identification import Mode

from .common import console


def _f(x: float | None, fmt: str = ".4g") -> str:
    return "–" if x is None or not math.isfinite(x) else format(x, fmt)


def _osc(m: Mode | None) -> tuple[str, str]:
    if m is None:
        return "–", "–"
    if m.form == "real_pair":
        taus = "/".join(_f(-1 / e.real if e.real else None, ".3g") for e in m.eigenvalues)
        return f"split τ {taus} s", _f(m.zeta)
    return _f(m.wn), _f(m.zeta)


def _real(m: Mode | None) -> str:
    if m is None:
        return "–"
    if m.time_to_double is not None:
        return f"T2 {_f(m.time_to_double, '.3g')} (div.)"
    return _f(m.tau, ".4g")


def _mode_row(ca: ConditionAnalysis) -> list[str]:
    lon = ca.modes.get("longitudinal")
    lat = ca.modes.get("lateral")
    sp = _osc(lon.get("short_period") if lon else None)
    ph = _osc(lon.get("phugoid") if lon else None)
    dr = _osc(lat.get("dutch_roll") if lat else None)
    if lat and lat.get("roll_spiral"):
        rs = lat.modes["roll_spiral"]
        roll, spiral = f"coupled ωn {_f(rs.wn)} ζ {_f(rs.zeta)}", "(coupled)"
    else:
        roll = _real(lat.get("roll") if lat else None)
        spiral = _real(lat.get("spiral") if lat else None)
    if lon is None:
        sp = ph = ("n/e", "n/e")
    if lat is None:
        dr, roll, spiral = ("n/e", "n/e"), "n/e", "n/e"
    return [ca.aircraft.id, ca.condition.id, ca.condition.phase, *sp, *ph, *dr, roll, spiral]


def modes_table(analyses: list[ConditionAnalysis]) -> Table:
    table = Table(box=None, pad_edge=False, title_justify="left")
    for col in (
        "aircraft",
        "cond",
        "phase",
        "SP ωn rad/s",
        "SP ζ",
        "Ph ωn rad/s",
        "Ph ζ",
        "DR ωn rad/s",
        "DR ζ",
        "roll τ s",
        "spiral τ s",
    ):
        table.add_column(col, justify="left" if col in ("aircraft", "cond", "phase") else "right")
    for ca in analyses:
        table.add_row(*_mode_row(ca))
    return table


@click.command("modes")
@click.argument("aircraft", nargs=-1)
@click.option("--all", "all_", is_flag=True, help="Every embedded aircraft.")
def modes_cmd(aircraft: tuple[str, ...], all_: bool) -> None:
    """Table of the modes of AIRCRAFT (ids or files), or of the whole database."""
    names = list(aircraft) + (embedded_ids() if all_ or not aircraft else [])
    analyses: list[ConditionAnalysis] = []
    for name in names:
        analyses.extend(analyse(resolve_aircraft(name)))
    con = console()
    con.print(modes_table(analyses))
    notes = [
        f"{ca.aircraft.id}/{ca.condition.id}: {n}" for ca in analyses for ms in ca.modes.values() for n in ms.notes
    ]
    missing = [f"{ca.aircraft.id}/{ca.condition.id}: {r}" for ca in analyses for r in ca.not_evaluated.values()]
    for line in notes + missing:
        con.print(f"note: {line}")
    con.print("τ: time constant; spiral T2: time to double amplitude (divergent); n/e: not evaluated")
