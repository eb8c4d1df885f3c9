"""``workbench list``: the embedded aircraft, one line each."""

from __future__ import annotations

import click

from workbench.aircraft.database import embedded_headers

LIST_WIDTH = 100  # columns of `workbench list`: a terminal or a pasted log line


def _cut(text: str, width: int) -> str:
    return text if len(text) <= width else text[: width - 1] + "…"


@click.command("list")
def list_cmd() -> None:
    """List the embedded aircraft (100 columns: long condition lists counted, sources cut)."""
    rows = [("id", "name", "class", "conditions", "source")]
    for ac in embedded_headers():  # the files' headers only: the embedded files are validated by the tests
        ids = list(ac.conditions)
        shown = ", ".join(ids) if len(", ".join(ids)) <= 16 else f"{len(ids)} ({ids[0]}, …)"
        rows.append((ac.id, _cut(ac.name, 20), ac.klass, _cut(shown, 16), ac.source))
    widths = [max(len(r[k]) for r in rows) for k in range(4)]
    rest = LIST_WIDTH - sum(widths) - 2 * 4
    for r in rows:
        head = "  ".join(x.ljust(w) for x, w in zip(r[:4], widths))
        click.echo(f"{head}  {_cut(r[4], max(rest, 10))}".rstrip())
