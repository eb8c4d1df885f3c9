"""The ``workbench`` command group and its entry point.

Each verb is a module of this package, imported only when it runs: ``workbench --help``
and ``workbench list`` start without the numerical libraries. Every user-facing failure is
a :class:`~workbench.errors.WorkbenchError`, printed as one line on stderr with exit code 2
and no traceback; nothing is written when a command fails (output files are written
atomically, last).
"""

from __future__ import annotations

import importlib
import os
import sys
import warnings
from typing import Any

import click

from workbench import __version__
from workbench.errors import InputWarning, WorkbenchError

from .common import EXIT_INPUT

__all__ = ["cli", "main", "entry", "show_warning", "COMMANDS"]

#: verb -> (module of this package, command object, the first paragraph of its help: what
#: ``workbench --help`` lists without importing the module; a test keeps them equal)
COMMANDS: dict[str, tuple[str, str, str]] = {
    "aeroelastic": (
        "aeroelastic",
        "aeroelastic_cmd",
        "Build the aeroelastic panel model ([A], [C]) of a planform file.",
    ),
    "audit": ("audit", "audit_cmd", "Re-evaluate AIRCRAFT (ids or files) and compare every finding with BASELINE."),
    "check": ("check", "check_cmd", "Evaluate AIRCRAFT (an embedded id or a file) and write the results JSON."),
    "explain": (
        "requirements",
        "explain_cmd",
        "Print a requirement record: limits per Level, source and verification status.",
    ),
    "gain": (
        "gain",
        "gain_cmd",
        "Sweep one loop's gain and grade a requirement along it (Level ranges, root locus, margins).",
    ),
    "history": ("history", "history_cmd", "List the runs in the results history."),
    "import-jsbsim": (
        "jsbsim",
        "import_jsbsim_cmd",
        "Trim and linearize a JSBSim MODEL and write an aircraft file (one condition per speed).",
    ),
    "list": (
        "listing",
        "list_cmd",
        "List the embedded aircraft (100 columns: long condition lists counted, sources cut).",
    ),
    "modes": ("modes", "modes_cmd", "Table of the modes of AIRCRAFT (ids or files), or of the whole database."),
    "report": (
        "report",
        "report_cmd",
        "Compliance reports (HTML, PDF) of AIRCRAFT (ids or files), or of the whole database.",
    ),
    "requirements": ("requirements", "requirements_cmd", "List the requirement records of the catalogue."),
    "schema": (
        "schema",
        "schema_cmd",
        "Print the JSON Schema NAME (aircraft, catalogue, results, sweep, audit, uncertainty).",
    ),
    "uncertainty": (
        "uncertainty",
        "uncertainty_cmd",
        "Monte Carlo of AIRCRAFT's CONDITION over its uncertain inputs: P(Level) per requirement and its drivers.",
    ),
    "sweep": (
        "sweep",
        "sweep_cmd",
        "Evaluate the requirements of AIRCRAFT's CONDITION over a grid of speed, altitude, weight and cg.",
    ),
    "tf": ("tf", "tf_cmd", "Transfer function OUTPUT/INPUT of one condition (per rad of deflection)."),
    "validate": (
        "validate",
        "validate_cmd",
        "List every problem of each aircraft FILE (or embedded id); exit 2 if any file has one.",
    ),
}


def show_warning(
    message: Any, category: type[Warning], filename: str, lineno: int, file: Any = None, line: Any = None
) -> None:
    if issubclass(category, InputWarning):
        click.echo(f"warning: {message}", err=True)
    else:  # library warnings are not the user's business unless debugging
        if os.environ.get("WORKBENCH_DEBUG"):
            click.echo(f"warning: {category.__name__}: {message}", err=True)


class _Verbs(click.Group):
    """A group whose verbs are imported when they are run (or asked for their help)."""

    def list_commands(self, ctx: click.Context) -> list[str]:
        return sorted(COMMANDS)

    def get_command(self, ctx: click.Context, cmd_name: str) -> click.Command | None:
        if cmd_name not in COMMANDS:
            return None
        module, attr, _summary = COMMANDS[cmd_name]
        return getattr(importlib.import_module(f"{__package__}.{module}"), attr)

    def format_commands(self, ctx: click.Context, formatter: click.HelpFormatter) -> None:
        limit = formatter.width - 6 - max(len(n) for n in COMMANDS)
        # click's own shortening of each verb's summary, without importing the verb
        rows = [
            (name, click.Command(name, help=COMMANDS[name][2]).get_short_help_str(limit)) for name in sorted(COMMANDS)
        ]
        with formatter.section("Commands"):
            formatter.write_dl(rows)


@click.group(cls=_Verbs, context_settings={"help_option_names": ["-h", "--help"]})
@click.version_option(__version__, prog_name="workbench")
def cli() -> None:
    """Flying-qualities certification workbench."""


def main(argv: list[str] | None = None) -> int:
    warnings.showwarning = show_warning
    try:
        rv = cli.main(args=argv, prog_name="workbench", standalone_mode=False)
    except WorkbenchError as exc:
        click.echo(f"error: {exc}", err=True)
        return EXIT_INPUT
    except click.exceptions.Abort:
        click.echo("aborted", err=True)
        return 130
    except click.ClickException as exc:  # one line, like every other error (click adds a usage block)
        ctx = getattr(exc, "ctx", None)
        hint = f" (see `{ctx.command_path} --help`)" if isinstance(exc, click.UsageError) and ctx else ""
        click.echo(f"error: {' '.join(exc.format_message().split())}{hint}", err=True)
        return EXIT_INPUT
    except KeyboardInterrupt:
        click.echo("interrupted", err=True)
        return 130
    except OSError as exc:  # the output stream itself (stdout on a full disk, a closed pipe)
        if os.environ.get("WORKBENCH_DEBUG"):
            raise
        if not isinstance(exc, BrokenPipeError):  # `| head` is no error worth a line
            where = exc.filename or "standard output"
            click.echo(f"error: {where}: cannot write ({exc.strerror or exc})", err=True)
        _drop_stdout()
        return EXIT_INPUT
    return rv if isinstance(rv, int) else 0  # `audit` returns 1 when a finding got worse


def _drop_stdout() -> None:
    """Discard what stdout still buffers, so the interpreter's exit does not fail on it again."""
    try:
        devnull = os.open(os.devnull, os.O_WRONLY)
        os.dup2(devnull, sys.stdout.fileno())
        os.close(devnull)
    except (OSError, ValueError):
        pass


def entry() -> None:
    code = main()
    try:
        sys.stdout.flush()
    except OSError as exc:
        if not isinstance(exc, BrokenPipeError):
            click.echo(f"error: standard output: cannot write ({exc.strerror or exc})", err=True)
        _drop_stdout()
        code = code or EXIT_INPUT
    sys.exit(code)
