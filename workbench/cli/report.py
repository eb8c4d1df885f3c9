"""``workbench report``: compliance reports (HTML, PDF), one process per aircraft."""

from __future__ import annotations

import os
import warnings
from pathlib import Path
from typing import Any

import click

from workbench.aircraft.database import embedded_ids, resolve_aircraft
from workbench.aircraft.loader import InputWarning
from workbench.errors import WorkbenchError
from workbench.files import cannot_write, make_folder
from workbench.results.document import results_document

from .common import catalogue_option, console, history_option, load_catalogue_option, read_baseline
from .main import show_warning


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
    history_path: str | None,
    catalogue_dir: str | None,
) -> None:
    """Compliance reports (HTML, PDF) of AIRCRAFT (ids or files), or of the whole database."""

    from rich.progress import Progress

    from workbench.report.compliance import write_index
    from workbench.report.control import load_control

    control = load_control(
        config_path,
        {"number": doc_number, "revision": revision, "prepared": prepared, "checked": checked, "approved": approved},
    )
    fmts = tuple(f.strip() for f in formats.split(",") if f.strip())
    bad = [f for f in fmts if f not in ("html", "pdf")]
    if bad or not fmts:
        raise WorkbenchError(f"--format: choose from html, pdf (got {formats!r})")
    names = list(aircraft) + (embedded_ids() if all_ else [])
    if not names:
        raise WorkbenchError("give one or more aircraft, or --all")
    load_catalogue_option(catalogue_dir)  # a bad catalogue fails here, before any worker starts
    planes = [resolve_aircraft(n) for n in names]  # every input is read before anything is written
    base = read_baseline(baseline, [ac.id for ac in planes], history_path) if baseline else None
    out = make_folder(out_dir)  # a file in the way fails here, before any worker starts
    jobs = [(ac.path, catalogue_dir, str(out), fmts, handout, control, base) for ac in planes]
    results: dict[str, tuple[dict, Any]] = {}
    workers = min(len(jobs), os.cpu_count() or 1, 4)
    with Progress(disable=quiet, transient=True, console=console(stderr=True)) as bar:
        task = bar.add_task("reports", total=len(jobs))
        if workers > 1:
            from workbench.pool import worker_pool

            # Ctrl-C or a failed job terminates every worker (pool.py); each aircraft's files
            # appear as a set (_report_job), so an interrupted run leaves complete reports or none
            with worker_pool(workers) as pool:
                for path, doc, files in pool.imap_unordered(_report_job_star, jobs):
                    results[path] = (doc, files)
                    bar.update(task, advance=1, description=doc["aircraft"])
        else:
            for job in jobs:
                results[job[0]] = _report_job(*job)
                bar.advance(task)
    entries = [results[ac.path] for ac in planes]
    if len(entries) > 1 or all_:
        index = write_index(entries, out)
        if not quiet:
            click.echo(f"wrote {index}")
    if not quiet:
        for doc, files in entries:
            made = ", ".join(str(p.name) for p in (files.html, files.pdf, files.handout) if p)
            click.echo(f"{doc['aircraft']}: {made}")
    errors = sorted({files.pdf_error for _d, files in entries if files.pdf_error})
    if errors:  # a PDF was asked for and is missing: say so and fail, keeping the HTML
        raise WorkbenchError("; ".join(errors))


def _report_job(
    path: str, catalogue_dir: str | None, out: str, fmts: tuple[str, ...], handout: bool, control: Any, base: Any
):
    """One aircraft's report (a process of its own when several are written)."""
    from pathlib import Path

    from workbench.report.compliance import report_date
    from workbench.report.control import baseline_changes, for_aircraft

    warnings.showwarning = show_warning
    with warnings.catch_warnings():
        warnings.simplefilter("ignore", InputWarning)  # already shown when the inputs were read
        ac = resolve_aircraft(path)  # as the command read it (an embedded id reused: warned)
    cat = load_catalogue_option(catalogue_dir)
    doc = results_document(ac, catalogue=cat)
    changes = None
    if base is not None and ac.id in base.documents:
        from workbench.audit import regression as audit

        changes = baseline_changes(audit.audit_document(base, [doc], audit.DEFAULT_TOLERANCE))
    block = for_aircraft(control, ac.id, report_date(), changes, base.description if base is not None else None)
    return doc, _report_set(doc, cat, Path(out), fmts, handout, _display_path(ac.path), ac, block)


def _report_job_star(job: tuple) -> tuple[str, dict, Any]:
    doc, files = _report_job(*job)
    return job[0], doc, files


def _report_set(
    doc: dict, cat: Any, out: Path, fmts: tuple[str, ...], handout: bool, input_path: str, ac: Any, control: Any
):
    """One aircraft's report files, written into a staging folder inside ``out`` and moved into
    place together with signals held: an interrupt or a failure leaves all of them or none."""
    import dataclasses
    import shutil
    import tempfile

    from workbench.pool import signals_held
    from workbench.report.compliance import write_report

    try:
        stage = Path(tempfile.mkdtemp(dir=out, prefix=f".{doc['aircraft']}.", suffix=".partial"))
    except OSError as exc:
        raise cannot_write(out / doc["aircraft"], exc) from None
    try:
        files = write_report(doc, cat, stage, fmts, handout, input_path=input_path, aircraft=ac, control=control)
        made = {k: getattr(files, k) for k in ("html", "pdf", "handout") if getattr(files, k) is not None}
        with signals_held():
            for staged in made.values():
                try:
                    os.replace(staged, out / staged.name)
                except OSError as exc:
                    raise cannot_write(out / staged.name, exc) from None
        return dataclasses.replace(files, **{k: out / v.name for k, v in made.items()})
    finally:
        shutil.rmtree(stage, ignore_errors=True)


def _display_path(path: str) -> str:
    """The input file as the report shows it: relative to the working folder when inside it,
    so the same clone anywhere gives the same report."""
    from pathlib import Path

    p = Path(path).resolve()
    try:
        return p.relative_to(Path.cwd().resolve()).as_posix()
    except ValueError:
        return str(p)
