"""The ``workbench uncertainty`` command: Monte Carlo over a condition's uncertain inputs
(the file's ``uncertainty`` block and ``--vary``), through the stack engine the sweep runs;
the probability of each Level per requirement, the drivers, the JSON document, the Parquet
table and the report."""

from __future__ import annotations

import click

from workbench import api

from .common import (
    catalogue_option,
    check_stack_outputs,
    count_progress,
    echo_written,
    scheduler_option,
    where_run,
    workers_option,
)

__all__ = ["uncertainty_cmd"]


def _summary(doc: dict) -> list[str]:
    lines = [
        f"{doc['aircraft']} {doc['condition']}: {doc['samples']:,} samples (seed {doc['seed']}), "
        f"{len(doc['inputs'])} uncertain inputs, {len(doc['findings'])} requirements"
    ]
    for f in doc["findings"]:
        if f["p_not_evaluated"] + f.get("p_not_applicable", 0.0) >= 1.0:
            continue  # nothing graded in any sample: the document says why
        if f["p_level"] is not None:
            shares = [(f"L{k}" if k != "worse" else "worse", v) for k, v in f["p_level"].items()]
        else:
            shares = [("pass", f["p_pass"]), ("fail", f["p_fail"])]
        shares += [("not evaluated", f["p_not_evaluated"]), ("not applicable", f.get("p_not_applicable", 0.0))]
        odds = ", ".join(f"{k} {v:.1%}" for k, v in shares if v)
        drivers = [s["input"] for s in f["sensitivity"] if s["elasticity"]]
        lines.append(f"  {f['requirement']}: {odds}" + (f"; strongest driver {drivers[0]}" if drivers else ""))
    return lines


@click.command("uncertainty")
@click.argument("aircraft")
@click.option("--condition", "condition", required=True, help="The condition whose inputs are uncertain.")
@click.option(
    "--vary",
    "varies",
    multiple=True,
    help="NAME=DIST, added to or replacing the file's uncertainty block (e.g. aero.Cn_r=uniform(-20%,+20%)).",
)
@click.option("--samples", type=int, default=10_000, show_default=True, help="Monte Carlo samples.")
@click.option("--seed", type=int, default=0, show_default=True, help="Seed of the random streams.")
@click.option("--json", "json_out", type=click.Path(dir_okay=False), help="Write the uncertainty document here.")
@click.option("--table", "table_out", type=click.Path(dir_okay=False), help="Write one row per sample (Parquet).")
@click.option("--report", "report_dir", help="Write the HTML uncertainty report into this folder.")
@workers_option(1, "sample blocks")
@scheduler_option
@click.option("--quiet", "-q", is_flag=True, help="No progress bar.")
@catalogue_option
def uncertainty_cmd(
    aircraft: str,
    condition: str,
    varies: tuple[str, ...],
    samples: int,
    seed: int,
    json_out: str | None,
    table_out: str | None,
    report_dir: str | None,
    workers: int,
    scheduler: str | None,
    quiet: bool,
    catalogue_dir: str | None,
) -> None:
    """Monte Carlo of AIRCRAFT's CONDITION over its uncertain inputs: P(Level) per requirement and its drivers."""
    where = where_run(workers, scheduler)
    check_stack_outputs(json_out, table_out, report_dir)
    with count_progress("samples", quiet) as bar:
        result = api.uncertainty(
            aircraft, condition, varies, samples=samples, seed=seed, catalogue=catalogue_dir, workers=workers,
            scheduler=scheduler, progress=bar.advance,
        )
    written = result.write(json=json_out, table=table_out, report=report_dir)
    for line in _summary(result.document):
        click.echo(line)
    elapsed = result.elapsed
    click.echo(f"evaluated in {elapsed:.2f} s ({samples / max(elapsed, 1e-9):,.0f} samples/s, {where})", err=True)
    echo_written(written)
