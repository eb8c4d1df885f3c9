"""``workbench history``: the runs in the results history."""

from __future__ import annotations

import click
from rich.table import Table

from .common import console, history_option, history_path_of


@click.command("history")
@history_option
def history_cmd(history_path: str | None) -> None:
    """List the runs in the results history."""
    from workbench.audit.history import list_runs

    path = history_path_of(history_path)
    if not path.exists():
        click.echo(f"no results history at {path}: record runs with `workbench check AIRCRAFT --record`")
        return
    runs = list_runs(path)
    table = Table(
        "run",
        "recorded (UTC)",
        "workbench",
        "command",
        "aircraft",
        "pass",
        "fail",
        "n/e",
        "n/a",
        "inputs sha256",
        "catalogue sha256",
        box=None,
        pad_edge=False,
    )
    for run in runs:
        totals: dict[str, int] = {}
        for e in run.entries:
            for k, n in e.counts.items():
                totals[k] = totals.get(k, 0) + n
        names = [e.aircraft for e in run.entries]
        shown = ", ".join(names) if len(names) <= 3 else f"{len(names)} aircraft ({', '.join(names[:2])}, …)"
        inputs = run.entries[0].input_sha256[:12] if len(run.entries) == 1 else f"{len(run.entries)} files"
        cats = sorted({f"{d} {h[:8]}" for e in run.entries for d, h in e.catalogue.items()})
        shown_cats = "; ".join(cats) if len(run.entries) == 1 else f"{len(cats)} documents"
        table.add_row(
            str(run.id),
            run.recorded_at,
            run.workbench_version,
            run.command,
            shown,
            *(str(totals.get(k, 0)) for k in ("pass", "fail", "not-evaluated", "not-applicable")),
            inputs,
            shown_cats,
        )
    console().print(table)
    click.echo(f"{len(runs)} runs in {path}")
