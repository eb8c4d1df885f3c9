"""``workbench report``: compliance reports (HTML, PDF), one process per aircraft, or one
task per aircraft on a Dask cluster: the options read, then :func:`workbench.api.report`.

The loaded aircraft and catalogue travel with the work. Local worker processes write their
aircraft's files into the output folder themselves, as a set (``api._report_set``). A Dask
worker reads no input file and writes nothing where the command runs: it renders the
reports (with its installed workbench's templates) into a private temporary folder and
sends the bytes back, and this process puts each aircraft's files in place as a set
(``api._place``)."""

from __future__ import annotations

import click

from workbench import api
from workbench.aircraft.database import embedded_ids
from workbench.errors import WorkbenchError

from .common import (
    ProgressBar,
    catalogue_option,
    history_option,
    scheduler_option,
    where_run,
    workers_option,
)


@click.command("report")
@click.argument("aircraft", nargs=-1)
@click.option("--all", "all_", is_flag=True, help="Every embedded aircraft (and an index.html).")
@click.option("--out", "out_dir", required=True, type=click.Path(file_okay=False), help="Output folder.")
@click.option("--format", "formats", default="html,pdf", show_default=True, help="Comma-separated: html, pdf.")
@click.option("--handout", is_flag=True, help="Also a two-page design-review handout (PDF).")
@click.option("--quiet", "-q", is_flag=True, help="No progress display.")
@click.option(
    "--config",
    "config_path",
    type=click.Path(dir_okay=False),
    help="Report configuration (YAML): number, revision, date, prepared, checked, approved, revisions.",
)
@click.option("--doc-number", help="Document number of the title page ('{aircraft}' is the aircraft id).")
@click.option("--revision", help="Revision of this issue of the report.")
@click.option("--prepared", help="Prepared by.")
@click.option("--checked", help="Checked by.")
@click.option("--approved", help="Approved by.")
@click.option(
    "--baseline",
    help="A results JSON or a history entry (as `audit --baseline`): the revision history lists the "
    "findings that changed against it.",
)
@workers_option(None, "default: one per aircraft, at most min(cores, 4)")
@scheduler_option
@history_option
@catalogue_option
def report_cmd(
    aircraft: tuple[str, ...],
    all_: bool,
    out_dir: str,
    formats: str,
    handout: bool,
    quiet: bool,
    config_path: str | None,
    doc_number: str | None,
    revision: str | None,
    prepared: str | None,
    checked: str | None,
    approved: str | None,
    baseline: str | None,
    workers: int | None,
    scheduler: str | None,
    history_path: str | None,
    catalogue_dir: str | None,
) -> None:
    """Compliance reports (HTML, PDF) of AIRCRAFT (ids or files), or of the whole database."""

    where_run(workers, scheduler)
    fmts = tuple(f.strip() for f in formats.split(",") if f.strip())
    bad = [f for f in fmts if f not in ("html", "pdf")]
    if bad or not fmts:
        raise WorkbenchError(f"--format: choose from html, pdf (got {formats!r})")
    names = list(aircraft) + (embedded_ids() if all_ else [])
    if not names:
        raise WorkbenchError("give one or more aircraft, or --all")
    control = {"number": doc_number, "revision": revision, "prepared": prepared, "checked": checked,
               "approved": approved}
    with ProgressBar(description="reports", quiet=quiet) as bar:
        made = api.report(
            names, out_dir, formats=fmts, handout=handout, catalogue=catalogue_dir, config=config_path,
            control=control, baseline=baseline, index=True if all_ else None, workers=workers,
            scheduler=scheduler, history=history_path, progress=bar.done,
        )
    if made.index is not None and not quiet:
        click.echo(f"wrote {made.index}")
    if not quiet:
        for results, files in zip(made.results, made.files, strict=True):
            written = ", ".join(str(p.name) for p in (files.html, files.pdf, files.handout) if p)
            click.echo(f"{results.aircraft_id}: {written}")
    if made.pdf_errors:  # a PDF was asked for and is missing: say so and fail, keeping the HTML
        raise WorkbenchError("; ".join(made.pdf_errors))
