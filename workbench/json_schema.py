"""JSON Schemas generated from the pydantic models that validate the files and documents.

Every published schema (``workbench schema NAME``, the ``schemas/`` folder) is produced here
from a model the code itself validates with, never written by hand: the aircraft file
(:class:`workbench.aircraft.loader.AircraftModel`), the catalogue file
(:class:`workbench.catalogue.records.Document`) and the output documents
(:mod:`workbench.results.schema`, :mod:`workbench.sweep.schema`, :mod:`workbench.audit.schema`,
:mod:`workbench.uncertainty.schema`). This module holds what they share: the number and
quantity types of the output documents, and the generator that turns a model into a
versioned schema (draft 2020-12, ``$id`` carrying the version, keys sorted so the text is
deterministic).

Infinity: the documents write +/-infinity as the strings ``"inf"`` / ``"-inf"``
(:mod:`workbench.results.document`); in memory, after ``loads``, they are floats. A
:data:`Number` accepts both in the schema and a float (infinite included) in the model.

Provenance: an aircraft file may wrap any value as ``{value: X, published: "..."}`` or
``{value: X, estimated: "..."}`` (the loader unwraps it and records the note);
``provenance=True`` lets every property and list item of the schema take that form.
"""

from __future__ import annotations

import json
from typing import Annotated, Any

from pydantic import BaseModel, ConfigDict, WithJsonSchema

from workbench.units import MAX_QUANTITY_TEXT

__all__ = [
    "DIALECT",
    "ID_BASE",
    "Number",
    "Quantity",
    "QuantitySeries",
    "Closed",
    "Open",
    "document_schema",
    "dumps_schema",
    "QUANTITY_PATTERN",
    "quantity_json_schema",
]

DIALECT = "https://json-schema.org/draft/2020-12/schema"

#: the ``$id`` of schema NAME version V is ``ID_BASE + NAME/V``
ID_BASE = "urn:fq-workbench:schema:"

#: a number of an output document: finite, or "inf" / "-inf" in the JSON text
Number = Annotated[
    float,
    WithJsonSchema({"anyOf": [{"type": "number"}, {"enum": ["inf", "-inf"]}]}, mode="validation"),
]


class Closed(BaseModel):
    """A part of a document whose keys are fixed by the contract: an unknown key is an error."""

    model_config = ConfigDict(extra="forbid", frozen=True, populate_by_name=True)


class Open(BaseModel):
    """A part whose keys are named by the data (metrics, requirements) or not yet fixed."""

    model_config = ConfigDict(extra="allow", frozen=True, populate_by_name=True)


class Quantity(Closed):
    """``{"value": number or null, "unit": text}``: every number of a document with its unit
    (null: no value; the reason stands beside it)."""

    value: Number | None
    unit: str | None


class QuantitySeries(Closed):
    """A series with one unit: ``{"value": [number or null, ...], "unit": text}``."""

    value: list[Number | None]
    unit: str | None


#: a quantity as written: a number, then optionally a pint unit ("12.5 ft", "-3 deg/s",
#: "0.63 rad/(rad/s)", "-0.00582 1/s"); pint parses it, this only describes its shape
QUANTITY_PATTERN = r"^\s*[-+]?(\d+\.?\d*|\.\d+)([eE][-+]?\d+)?(\s+\S.*|[^\s\d.+-].*)?$"

#: the shared definition a quantity key refers to (added to the schemas that use it)
_QUANTITY_DEF = "quantity"
_QUANTITY: dict[str, Any] = {
    "anyOf": [
        {"type": "number"},
        {"type": "string", "pattern": QUANTITY_PATTERN, "maxLength": MAX_QUANTITY_TEXT},
    ],
    "description": "a number, or a number with a pint unit ('12 ft', '-3 deg/s')",
}


_MARK = "x-quantity"


def _refer_quantities(node: Any) -> Any:
    if isinstance(node, list):
        return [_refer_quantities(x) for x in node]
    if not isinstance(node, dict):
        return node
    if node.get(_MARK):
        return {"$ref": f"#/$defs/{_QUANTITY_DEF}", **{k: v for k, v in node.items() if k != _MARK}}
    return {k: _refer_quantities(v) for k, v in node.items()}


def quantity_json_schema(default: str, *, positive: bool = False, nonnegative: bool = False,
                         fixed_unit: bool = False) -> dict[str, Any]:
    """The JSON Schema of a quantity key's *input* in an aircraft file (a number or a
    number-with-unit string): what an editor validates and completes; the unit itself is
    pint's to judge (the loader's ``_q`` validators)."""
    sign = " (positive)" if positive else " (not negative)" if nonnegative else ""
    plain = (
        f"a plain number is in {default}" if fixed_unit
        else f"a plain number is in {default} only under `default_units: us-customary`"
    )
    # a marker, replaced by a reference to the shared definition once pydantic is done (it
    # refuses references to definitions it did not make)
    what = (
        f"a dimensionless number{sign} (or with a unit such as 'percent')" if default == "dimensionless"
        else f"a quantity{sign} of the dimension of {default}: a number with a pint unit, e.g. '1.5 {default}'"
    )
    return {
        _MARK: True,
        "description": f"{what}; {plain}",
        "x-default-unit": default,
    }


def _wrapped(schema: dict[str, Any]) -> dict[str, Any]:
    """``schema`` or the provenance wrapper around a value of ``schema``."""
    bare = {k: v for k, v in schema.items() if k not in ("default", "title", "description")}
    wrapper = {
        "type": "object",
        "properties": {
            "value": bare,
            "published": {"type": "string", "description": "where the value is printed"},
            "estimated": {"type": "string", "description": "how the value was estimated"},
        },
        "required": ["value"],
        "minProperties": 2,
        "additionalProperties": False,
    }
    out = {k: v for k, v in schema.items() if k in ("default", "title", "description")}
    out["anyOf"] = [bare, wrapper]
    return out


def _with_provenance(node: Any) -> Any:
    """Every property and list item of ``node`` (a schema) also as a provenance wrapper."""
    if isinstance(node, list):
        return [_with_provenance(x) for x in node]
    if not isinstance(node, dict):
        return node
    out = {k: _with_provenance(v) for k, v in node.items()}
    if isinstance(out.get("properties"), dict):
        out["properties"] = {k: _wrapped(v) for k, v in out["properties"].items()}
    if isinstance(out.get("items"), dict):
        out["items"] = _wrapped(out["items"])
    if isinstance(out.get("additionalProperties"), dict):
        out["additionalProperties"] = _wrapped(out["additionalProperties"])
    return out


def document_schema(
    model: type[BaseModel], name: str, version: str, title: str, description: str, *, provenance: bool = False
) -> dict[str, Any]:
    """The JSON Schema of what ``model`` validates (its input form), versioned."""
    body = model.model_json_schema(by_alias=True, mode="validation")
    body.pop("title", None)
    body.pop("description", None)
    if f'"{_MARK}": true' in json.dumps(body):
        body = _refer_quantities(body)
        body.setdefault("$defs", {})[_QUANTITY_DEF] = _QUANTITY
    if provenance:
        defs = body.pop("$defs", {})
        body = _with_provenance(body)
        body["$defs"] = {k: _with_provenance(v) for k, v in defs.items()}
    return {
        "$schema": DIALECT,
        "$id": f"{ID_BASE}{name}/{version}",
        "title": title,
        "description": description,
        "x-schema-version": version,
        **body,
    }


def dumps_schema(schema: dict[str, Any]) -> str:
    """The schema's text: keys sorted, two-space indent, one final newline (deterministic)."""
    return json.dumps(schema, indent=2, sort_keys=True, ensure_ascii=False) + "\n"
