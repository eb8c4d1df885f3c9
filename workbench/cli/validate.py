"""``workbench validate FILE...``: every problem of every aircraft file, not only the first.

The other commands stop at an aircraft file's first problem (saying how many more there
are); this one lists all of them, file by file, with the warnings of the files that load,
and exits 2 when any file has a problem (0 otherwise). Nothing is analysed or written.
"""

from __future__ import annotations

from pathlib import Path

import click

from workbench.aircraft.database import embedded_ids, embedded_path, reused_id_warning
from workbench.aircraft.loader import read_text, validate_text
from workbench.errors import InputError

from .common import EXIT_INPUT

__all__ = ["validate_cmd"]


def _path(name: str) -> Path:
    p = Path(name)
    if not p.exists() and "/" not in name and p.suffix not in (".yaml", ".yml") and name in embedded_ids():
        return embedded_path(name)
    return p


@click.command("validate")
@click.argument("files", nargs=-1, required=True)
def validate_cmd(files: tuple[str, ...]) -> int:
    """List every problem of each aircraft FILE (or embedded id); exit 2 if any file has one."""
    failed = 0
    for name in files:
        p = _path(name)
        try:
            problems, ac = validate_text(read_text(p), str(p), p.stem)
        except InputError as exc:  # unreadable: no such file, not a regular file, not UTF-8
            problems, ac = [exc], None
        for problem in problems:
            click.echo(f"error: {problem}")
        notes: list[str] = []
        if ac is not None:
            reused = reused_id_warning(ac)
            notes = [f"{ac.path}: condition {c.id!r}: {n}" for c in ac.conditions for n in c.warnings]
            if reused:
                notes.append(f"{ac.path}: {reused}")
        for note in notes:
            click.echo(f"warning: {note}")
        if problems:
            failed += 1
            click.echo(f"{p}: {len(problems)} problem{'s' if len(problems) != 1 else ''}")
        else:
            assert ac is not None
            click.echo(
                f"{p}: valid ({len(ac.conditions)} condition{'s' if len(ac.conditions) != 1 else ''}, "
                f"{len(notes)} warning{'s' if len(notes) != 1 else ''})"
            )
    return EXIT_INPUT if failed else 0
