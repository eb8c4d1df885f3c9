"""``workbench schema NAME``: the JSON Schema of a file or document, generated from its model.

NAME is one of :data:`SCHEMAS`: ``aircraft`` (an aircraft file, the loader's
``AircraftModel``), ``catalogue`` (a requirements file, ``workbench.catalogue.records.Document``),
``results``, ``sweep``, ``audit``, ``uncertainty`` (the documents of those commands, their
``schema`` modules). The text is deterministic (keys sorted); ``--write DIR`` writes every
schema as ``DIR/NAME.schema.json`` (the repository's ``schemas/`` folder is written so, and a
test keeps it equal to the generated text).
"""

from __future__ import annotations

import importlib
from pathlib import Path
from typing import Any

import click

from workbench.errors import WorkbenchError

__all__ = ["schema_cmd", "SCHEMAS", "schema_of", "schema_text", "file_name"]

#: NAME -> (module, model, schema version attribute or a version, title, description, provenance wrappers)
SCHEMAS: dict[str, tuple[str, str, str, str, str, bool]] = {
    "aircraft": (
        "workbench.aircraft.loader",
        "AircraftModel",
        "1.0",
        "fq-workbench aircraft file",
        "An aircraft file (YAML): aircraft, geometry, optional blocks and flight conditions. Quantities are "
        "numbers or pint strings ('12 ft', '-3 deg/s'); any value may be wrapped as {value, published|estimated}. "
        "The rules between keys (one of weight or mass, complete derivative axes, ids) are the loader's: "
        "`workbench validate FILE` lists every problem.",
        True,
    ),
    "catalogue": (
        "workbench.catalogue.records",
        "Document",
        "1.0",
        "fq-workbench requirements catalogue file",
        "One requirement document as data (requirements/*.yaml): its records, cases and limits per Level. "
        "Formulas are checked by the catalogue's safe evaluator when it loads.",
        False,
    ),
    "results": (
        "workbench.results.schema",
        "ResultsDocument",
        "SCHEMA_VERSION",
        "fq-workbench results document",
        "The results of `workbench check --json`: per flight condition its modes, metrics and findings. "
        "Infinities are the strings 'inf' / '-inf'; null is no value.",
        False,
    ),
    "sweep": (
        "workbench.sweep.schema",
        "SweepDocument",
        "SCHEMA_VERSION",
        "fq-workbench sweep document",
        "The results of `workbench sweep --json`: per requirement the counts, worst point and Level boundaries.",
        False,
    ),
    "audit": (
        "workbench.audit.schema",
        "AuditDocument",
        "SCHEMA_VERSION",
        "fq-workbench audit document",
        "The results of `workbench audit --json`: every finding's change against the baseline, classified.",
        False,
    ),
    "uncertainty": (
        "workbench.uncertainty.schema",
        "UncertaintyDocument",
        "SCHEMA_VERSION",
        "fq-workbench uncertainty document",
        "The results of `workbench uncertainty --json`: per requirement P(Level) with 95 % intervals and drivers.",
        False,
    ),
}


def file_name(name: str) -> str:
    return f"{name}.schema.json"


def schema_of(name: str) -> dict[str, Any]:
    """The JSON Schema ``name`` (a key of :data:`SCHEMAS`), generated from its model."""
    from workbench.json_schema import document_schema

    if name not in SCHEMAS:
        raise WorkbenchError(f"no schema {name!r}; the schemas are {', '.join(SCHEMAS)}")
    module_name, model_name, version, title, description, provenance = SCHEMAS[name]
    module = importlib.import_module(module_name)
    if version == "SCHEMA_VERSION":
        version = module.SCHEMA_VERSION
    return document_schema(getattr(module, model_name), name, version, title, description, provenance=provenance)


def schema_text(name: str) -> str:
    from workbench.json_schema import dumps_schema

    return dumps_schema(schema_of(name))


@click.command("schema")
@click.argument("name", required=False, type=click.Choice(sorted(SCHEMAS)))
@click.option(
    "--write",
    "folder",
    type=click.Path(file_okay=False),
    metavar="FOLDER",
    help="Write every schema as FOLDER/NAME.schema.json instead of printing one.",
)
def schema_cmd(name: str | None, folder: str | None) -> None:
    """Print the JSON Schema NAME (aircraft, catalogue, results, sweep, audit, uncertainty).

    Generated from the models the workbench validates with; deterministic text (keys sorted).
    """
    if folder is not None:
        if name is not None:
            raise click.UsageError("give NAME or --write FOLDER, not both")
        from workbench.files import write_all

        out = Path(folder)
        out.mkdir(parents=True, exist_ok=True)
        write_all([(out / file_name(n), schema_text(n)) for n in SCHEMAS])
        click.echo(f"wrote {len(SCHEMAS)} schemas to {out}")
        return
    if name is None:
        raise click.UsageError(f"give NAME ({', '.join(SCHEMAS)}) or --write FOLDER")
    click.echo(schema_text(name), nl=False)
