"""What the commands share: the console, the ``--catalogue``, ``--history``, ``--workers`` and
``--scheduler`` options, the exit code of unusable inputs, checking an output path before
anything is computed, and reading a baseline."""

from __future__ import annotations

import sys
from typing import Any

import click

from workbench.files import check_output

__all__ = [
    "EXIT_INPUT",
    "console",
    "catalogue_option",
    "load_catalogue_option",
    "history_option",
    "history_path_of",
    "history_usable",
    "record_docs",
    "read_baseline",
    "scheduler_option",
    "workers_option",
    "where_run",
    "check_output",
    "check_stack_outputs",
    "ProgressBar",
    "count_progress",
    "echo_written",
]

EXIT_INPUT = 2


def console(stderr: bool = False) -> Any:
    from rich.console import Console

    width = None if sys.stdout.isatty() else 200
    return Console(stderr=stderr, width=width, highlight=False, soft_wrap=False)


catalogue_option = click.option(
    "--catalogue",
    "catalogue_dir",
    type=click.Path(file_okay=False, exists=True),
    help="Requirement folder to use instead of the shipped requirements/.",
)


def load_catalogue_option(folder: str | None):
    from workbench.api import load_catalogue

    return load_catalogue(folder)


history_option = click.option(
    "--history",
    "history_path",
    type=click.Path(dir_okay=False),
    help="Results history (SQLite). Default: $WORKBENCH_HISTORY, else .workbench/history.sqlite.",
)


def history_path_of(path: str | None):
    from pathlib import Path

    from workbench.audit.history import default_path

    return Path(path) if path else default_path()


def history_usable(history_path: str | None) -> None:
    from workbench.audit.history import check_usable

    check_usable(history_path_of(history_path))


def record_docs(docs: list[dict], command: str, history_path: str | None) -> str:
    from workbench.audit.history import record_run

    path = history_path_of(history_path)
    run_id = record_run(path, docs, command)
    return f"recorded run {run_id} in {path}"


def read_baseline(given: str, aircraft: list[str], history_path: str | None):
    """The audit baseline ``given``: a results JSON file, or an entry of the history (the
    API's reading, :func:`workbench.api.audit`)."""
    from workbench.api import _read_baseline

    return _read_baseline(given, aircraft, history_path)


scheduler_option = click.option(
    "--scheduler",
    "scheduler",
    metavar="ADDRESS",
    help="Run on the Dask cluster whose scheduler is at ADDRESS (tcp://HOST:8786) instead of local "
    "processes; the results are the same bytes.",
)


def workers_option(default: int | None, what: str) -> Any:
    """``--workers N``: local processes (``default`` None: the verb decides)."""
    shown = default is not None
    return click.option(
        "--workers", type=click.IntRange(1, 64), default=default, show_default=shown,
        help=f"Local processes ({what}); not with --scheduler.",
    )


def where_run(workers: int | None, scheduler: str | None) -> str:
    """Refuse ``--workers`` given with ``--scheduler`` (the cluster's workers run the blocks: a
    local count would be silently ignored); the words the summary uses for where it ran."""
    from click.core import ParameterSource

    ctx = click.get_current_context(silent=True)
    given = ctx is not None and ctx.get_parameter_source("workers") == ParameterSource.COMMANDLINE
    if scheduler is not None and given:
        raise click.UsageError("--workers counts local processes; with --scheduler the cluster's workers run the work")
    if scheduler is not None:
        return f"on the Dask cluster at {scheduler}"
    return f"{workers or 1} worker(s)"


class ProgressBar:
    """A rich progress bar that appears when the work starts: at the API's first progress call
    (the inputs read, the scheduler answered), so an error before it prints its one line
    alone. ``advance(n, total)`` for :func:`workbench.api.sweep` and ``uncertainty``,
    ``done(name, total)`` for :func:`workbench.api.report`."""

    def __init__(self, *columns: Any, description: str, quiet: bool) -> None:
        self._columns = columns
        self._description = description
        self._quiet = quiet
        self._bar: Any = None
        self._task: Any = None

    def _started(self, total: int) -> Any:
        if self._bar is None:
            from rich.progress import Progress

            self._bar = Progress(*self._columns, disable=self._quiet, transient=True, console=console(stderr=True))
            self._bar.__enter__()
            self._task = self._bar.add_task(self._description, total=total)
        return self._task

    def advance(self, n: int, total: int) -> None:
        task = self._started(total)
        self._bar.advance(task, n)

    def done(self, name: str | None, total: int) -> None:
        task = self._started(total)
        if name is not None:
            self._bar.update(task, advance=1, description=name)

    def __enter__(self) -> ProgressBar:
        return self

    def __exit__(self, *exc: Any) -> None:
        if self._bar is not None:
            self._bar.__exit__(*exc)


def check_stack_outputs(json_out: str | None, table_out: str | None, report_dir: str | None) -> None:
    """The outputs of a command over a stack of points (``sweep``, ``uncertainty``), checked
    before anything is computed: the ``--json`` and ``--table`` files, the ``--report`` folder."""
    for path, option in ((json_out, "--json"), (table_out, "--table")):
        check_output(path, option)
    check_output(report_dir, "--report", folder=True)


def count_progress(label: str, quiet: bool) -> ProgressBar:
    """The bar of a command over a stack of points: ``label``, the bar, done of total, elapsed."""
    from rich.progress import BarColumn, MofNCompleteColumn, TextColumn, TimeElapsedColumn

    columns = (TextColumn(label), BarColumn(), MofNCompleteColumn(), TimeElapsedColumn())
    return ProgressBar(*columns, description=label, quiet=quiet)


def echo_written(paths: list[str]) -> None:
    for path in paths:
        click.echo(f"wrote {path}")
