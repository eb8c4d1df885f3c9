"""Document control of a compliance report: the title page's number, revision, date,
prepared / checked / approved, and its revision history.

Read from an optional YAML file (``workbench report --config report.yaml``) and
command-line options (which win); validated hard like every input: an unknown key or a
wrong type is one line naming the file and key. A revision can list what changed in
the findings against a baseline (``--baseline``), as the audit classifies it.
"""

from __future__ import annotations

from pathlib import Path
from typing import Any

import yaml
from pydantic import BaseModel, ConfigDict, Field, ValidationError

from workbench.errors import InputError

__all__ = ["Revision", "ReportControl", "load_control", "for_aircraft", "baseline_changes"]


class _Strict(BaseModel):
    model_config = ConfigDict(extra="forbid", frozen=True)


class Revision(_Strict):
    revision: str
    date: str | None = None
    description: str | None = None
    changes: list[str] = Field(default_factory=list)


class ReportControl(_Strict):
    number: str | None = None  # "{aircraft}" is replaced by the aircraft id
    revision: str | None = None
    date: str | None = None
    prepared: str | None = None
    checked: str | None = None
    approved: str | None = None
    revisions: list[Revision] = Field(default_factory=list)


def load_control(path: str | None, options: dict[str, str | None]) -> ReportControl:
    """The document control from ``path`` (YAML; may be None) overridden by ``options``."""
    data: dict[str, Any] = {}
    if path is not None:
        try:
            raw = yaml.safe_load(Path(path).read_text(encoding="utf-8"))
        except OSError as exc:
            raise InputError(f"cannot read the report configuration: {exc.strerror}", file=path) from None
        except yaml.YAMLError as exc:
            raise InputError(f"not YAML: {str(exc).splitlines()[0]}", file=path) from None
        if raw is None:
            raw = {}
        if not isinstance(raw, dict):
            raise InputError("the report configuration must be a mapping (number:, revision:, ...)", file=path)
        data = {str(k): (str(v) if isinstance(v, (int, float)) and k != "revisions" else v) for k, v in raw.items()}
        for rev in data.get("revisions") or []:
            if isinstance(rev, dict):
                for k in ("revision", "date"):
                    if k in rev and not isinstance(rev[k], str):
                        rev[k] = str(rev[k])
    data |= {k: v for k, v in options.items() if v is not None}
    try:
        return ReportControl.model_validate(data)
    except ValidationError as exc:
        err = exc.errors()[0]
        key = ".".join(str(x) for x in err["loc"])
        raise InputError(f"{err['msg']}", file=path or "command line", key=key) from None


def for_aircraft(
    control: ReportControl, aircraft: str, date: str, changes: list[str] | None, baseline: str | None
) -> dict[str, Any]:
    """The title-page block of one report: the number with ``{aircraft}`` filled in, the
    revision history with this revision (and its changes against the baseline) last."""
    history = [r.model_dump() for r in control.revisions]
    if changes is not None:
        rev = control.revision or "–"
        entry = next((h for h in history if h["revision"] == rev), None)
        if entry is None:
            entry = {"revision": rev, "date": control.date or date, "description": None, "changes": []}
            history.append(entry)
        entry["description"] = (entry["description"] + " " if entry["description"] else "") + (
            f"Findings against {baseline}: {len(changes)} changed."
            if changes
            else f"No finding changed against {baseline}."
        )
        entry["changes"] = [*entry["changes"], *changes]
    return {
        "number": control.number.replace("{aircraft}", aircraft) if control.number else None,
        "revision": control.revision,
        "date": control.date or date,
        "prepared": control.prepared,
        "checked": control.checked,
        "approved": control.approved,
        "history": history,
    }


def baseline_changes(audit_doc: dict[str, Any]) -> list[str]:
    """One line per finding the audit found changed (any class but unchanged)."""
    from workbench.audit.regression import change_text

    return [
        f"{r['condition']} {r['requirement']}: {change_text(r)}"
        for r in audit_doc["findings"]
        if r["class"] != "unchanged"
    ]
