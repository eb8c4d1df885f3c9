"""Where the shipped data live, and how an aircraft argument is resolved.

The embedded database (``aircraft_db/``), the requirement catalogue (``requirements/``)
and the report templates (``templates/``) are top-level folders of the repository; a
wheel carries them as ``workbench/_data/<folder>``. Both layouts are searched, so the
commands work from a checkout, an editable install or a plain ``pip install .``, from
any working directory.
"""

from __future__ import annotations

import difflib
from pathlib import Path

from .aircraft import Aircraft, load_aircraft
from .errors import InputError, WorkbenchError

__all__ = ["data_dir", "embedded_ids", "embedded_path", "resolve_aircraft"]

_PKG = Path(__file__).resolve().parent


def data_dir(name: str) -> Path:
    for cand in (_PKG / "_data" / name, _PKG.parent / name):
        if cand.is_dir():
            return cand
    raise WorkbenchError(f"the data folder {name!r} is missing from this installation")


def embedded_ids() -> list[str]:
    return sorted(p.stem for p in data_dir("aircraft_db").glob("*.yaml"))


def embedded_path(aircraft_id: str) -> Path:
    return data_dir("aircraft_db") / f"{aircraft_id}.yaml"


def resolve_aircraft(arg: str) -> Aircraft:
    """An aircraft from a file path or an embedded id."""
    p = Path(arg)
    if p.suffix in (".yaml", ".yml") or p.exists() or "/" in arg:
        return load_aircraft(p)
    if arg in embedded_ids():
        return load_aircraft(embedded_path(arg))
    near = difflib.get_close_matches(arg, embedded_ids(), n=1)
    hint = f" (did you mean {near[0]!r}?)" if near else ""
    raise InputError(f"no embedded aircraft {arg!r} and no such file{hint}; `workbench list` shows the ids", file=arg)
