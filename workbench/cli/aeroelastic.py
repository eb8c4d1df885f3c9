"""The ``workbench aeroelastic`` commands: ``build`` writes the ``aeroelastic`` block of a
planform file (the panel model's [A] and [C] matrices, issue 17)."""

from __future__ import annotations

from pathlib import Path

import click

from workbench.files import write_atomic

__all__ = ["aeroelastic_cmd"]


@click.group("aeroelastic")
def aeroelastic_cmd() -> None:
    """Build the aeroelastic panel model ([A], [C]) of a planform file.

    `workbench aeroelastic build PLANFORM.yaml --out BLOCK.yaml` writes an `aeroelastic:`
    block to paste into an aircraft file (docs/planform.md describes the planform file)."""


@aeroelastic_cmd.command("build")
@click.argument("planform", type=click.Path(dir_okay=False))
@click.option("--out", "out", required=True, type=click.Path(dir_okay=False), help="The block file to write (YAML).")
def build_cmd(planform: str, out: str) -> None:
    """Write the aeroelastic block (panels, [A] by strip theory or vortex lattice, [C] by beam
    theory) of PLANFORM to --out."""
    from workbench.importers.planform import block_yaml, build_block, read_planform

    model = read_planform(planform)
    block = build_block(model, planform)
    n = len(block["panels"]["x"])
    header = (
        f"aeroelastic block of {Path(planform).name}: {n} panels, method {model.method}\n"
        f"written by: workbench aeroelastic build {Path(planform).name} --out {Path(out).name}\n"
        "x, y: each panel's load point (1/4 of the panel chord), ft, x forward of the c.g.;\n"
        "aic: [A] normal force per rad of incidence per unit qbar; sic: [C] incidence per lbf."
    )
    write_atomic(out, block_yaml(block, header))
    click.echo(f"wrote {out}: {n} panels ({model.method}) from {planform}")
