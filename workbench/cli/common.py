"""What the commands share: the console, the ``--catalogue`` and ``--history`` options,
the exit code of unusable inputs, and reading a baseline."""

from __future__ import annotations

import sys
from typing import Any

import click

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
    from pathlib import Path

    from workbench.catalogue.records import load_catalogue

    return load_catalogue(Path(folder) if folder else None)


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
    """The audit baseline ``given``: a results JSON file, or an entry of the history."""
    from pathlib import Path

    from workbench.audit import history
    from workbench.audit import regression as audit

    if Path(given).is_file() or not history.is_history_key(given):
        return audit.load_baseline_file(given)
    path = history_path_of(history_path)
    picked, how = history.select(path, given, aircraft)
    return audit.baseline_from_documents(given, how, picked, str(path))
