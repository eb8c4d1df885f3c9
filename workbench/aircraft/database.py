"""Where the shipped data live, and how an aircraft argument is resolved.

The embedded database (``aircraft_db/``), the requirement catalogue (``requirements/``)
and the report templates (``templates/``) are top-level folders of the repository; a
wheel carries them as ``workbench/_data/<folder>``. Both layouts are searched, so the
commands work from a checkout, an editable install or a plain ``pip install .``, from
any working directory.
"""

from __future__ import annotations

import dataclasses
import difflib
import hashlib
from pathlib import Path
from typing import TYPE_CHECKING, NamedTuple

from workbench.errors import InputError, WorkbenchError

if TYPE_CHECKING:  # the loader pulls pint and pydantic: imported where an aircraft is read
    from workbench.aircraft.loader import Aircraft

__all__ = ["data_dir", "embedded_ids", "embedded_path", "embedded_headers", "resolve_aircraft", "reused_id_warning"]

_PKG = Path(__file__).resolve().parent.parent  # the workbench package


def data_dir(name: str) -> Path:
    for cand in (_PKG / "_data" / name, _PKG.parent / name):
        if cand.is_dir():
            return cand
    raise WorkbenchError(f"the data folder {name!r} is missing from this installation")


def embedded_ids() -> list[str]:
    return sorted(p.stem for p in data_dir("aircraft_db").glob("*.yaml"))


def embedded_path(aircraft_id: str) -> Path:
    return data_dir("aircraft_db") / f"{aircraft_id}.yaml"


class Header(NamedTuple):
    """What `workbench list` shows of an embedded file, read without loading its data."""

    id: str
    name: str
    klass: str
    source: str
    conditions: tuple[str, ...]


def embedded_headers() -> list[Header]:
    import yaml

    loader = getattr(yaml, "CSafeLoader", yaml.SafeLoader)
    out = []
    for aid in embedded_ids():
        raw = yaml.load(embedded_path(aid).read_text(encoding="utf-8"), Loader=loader)
        conditions = tuple(str(c["id"]) for c in raw["conditions"])
        out.append(Header(str(raw["id"]), str(raw["name"]), str(raw["class"]), str(raw["source"]), conditions))
    return out


def reused_id_warning(ac: Aircraft) -> str | None:
    """A warning when the aircraft takes an embedded aircraft's id but its content differs:
    a copied file whose data changed keeps a `source:` that no longer describes them."""
    if ac.id not in embedded_ids():
        return None
    embedded = embedded_path(ac.id)
    try:
        if Path(ac.path).resolve() == embedded.resolve():
            return None
        theirs = hashlib.sha256(embedded.read_bytes()).hexdigest()
    except OSError:
        return None
    if theirs == ac.sha256:
        return None
    return (
        f"the id {ac.id!r} is that of an embedded aircraft, but this file differs from the embedded "
        f"one (sha256 {ac.sha256[:12]} against {theirs[:12]}): check that its source "
        f"({ac.source!r}) still describes these data, or give the file an id of its own"
    )


def _reused_id(ac: Aircraft) -> Aircraft:
    """The aircraft, its reused-id warning (if any) in every condition's warnings, so that
    the results and the report carry it."""
    note = reused_id_warning(ac)
    if note is None:
        return ac
    conditions = tuple(dataclasses.replace(c, warnings=(*c.warnings, note)) for c in ac.conditions)
    return dataclasses.replace(ac, conditions=conditions)


def resolve_aircraft(arg: str) -> Aircraft:
    """An aircraft from a file path or an embedded id."""
    from workbench.aircraft.loader import load_aircraft

    p = Path(arg)
    if p.suffix in (".yaml", ".yml") or p.exists() or "/" in arg:
        return _reused_id(load_aircraft(p))
    if arg in embedded_ids():
        return load_aircraft(embedded_path(arg))
    near = difflib.get_close_matches(arg, embedded_ids(), n=1)
    hint = f" (did you mean {near[0]!r}?)" if near else ""
    raise InputError(f"no embedded aircraft {arg!r} and no such file{hint}; `workbench list` shows the ids", file=arg)
