"""``workbench audit``: today's findings against a baseline (each aircraft's results in
local worker processes or as a task on a Dask cluster: the loaded aircraft and catalogue are
sent, nothing is read on the workers)."""

from __future__ import annotations

import click

from workbench import api
from workbench.aircraft.database import embedded_ids
from workbench.errors import WorkbenchError
from workbench.files import write_atomic

from .common import (
    catalogue_option,
    echo_written,
    history_option,
    history_usable,
    record_docs,
    scheduler_option,
    where_run,
    workers_option,
)


@click.command("audit")
@click.argument("aircraft", nargs=-1)
@click.option("--all", "all_", is_flag=True, help="Every embedded aircraft.")
@click.option(
    "--baseline",
    required=True,
    help="A results JSON (`workbench check --json`, or a JSON list of them), or a history entry: "
    "last, a run id, or a date YYYY-MM-DD (the last run on or before that day, UTC).",
)
@click.option("--junit", "junit_out", type=click.Path(dir_okay=False), help="Write JUnit XML here.")
@click.option("--html", "html_out", type=click.Path(dir_okay=False), help="Write the HTML audit report here.")
@click.option("--json", "json_out", type=click.Path(dir_okay=False), help="Write the audit document here.")
@click.option(
    "--tolerance",
    type=float,
    default=None,
    help="Margin loss (a fraction of max(|limit|, the metric's scale), as the findings' margin) beyond which a "
    "same-Level finding is margin-reduced; default 0.05, 'inf' to ignore margins.",
)
@click.option("--record", is_flag=True, help="Also store today's results in the results history.")
@workers_option(1, "one aircraft each")
@scheduler_option
@history_option
@catalogue_option
def audit_cmd(
    aircraft: tuple[str, ...],
    all_: bool,
    baseline: str,
    junit_out: str | None,
    html_out: str | None,
    json_out: str | None,
    tolerance: float | None,
    record: bool,
    workers: int,
    scheduler: str | None,
    history_path: str | None,
    catalogue_dir: str | None,
) -> int:
    """Re-evaluate AIRCRAFT (ids or files) and compare every finding with BASELINE.

    Exit 0: nothing got worse; 1: a finding regressed, became not evaluated, lost margin
    beyond the tolerance, or was removed; 2: unusable inputs (nothing is written)."""
    where_run(workers, scheduler)
    names = list(aircraft) + (embedded_ids() if all_ else [])
    if not names:
        raise WorkbenchError("give one or more aircraft, or --all")
    if record:
        history_usable(history_path)
    result = api.audit(
        names, baseline, tolerance=tolerance, catalogue=catalogue_dir, workers=workers, scheduler=scheduler,
        history=history_path,
    )
    texts = result._outputs(json_out, junit_out, html_out)  # rendered before any file is written
    note = record_docs([r.document for r in result.results], "audit", history_path) if record else None
    for path, text in texts:
        write_atomic(path, text)
    click.echo(result.summary(), nl=False)
    echo_written([path for path, _text in texts])
    if note:
        click.echo(note)
    return result.exit_code
