"""``workbench check``: the results document of an aircraft."""

from __future__ import annotations

import click

from workbench import api

from .common import catalogue_option, history_option, history_usable, record_docs


@click.command("check")
@click.argument("aircraft")
@click.option(
    "--json", "json_out", type=click.Path(dir_okay=False), help="Write the results document here ('-': stdout)."
)
@click.option("--record", is_flag=True, help="Also store the results in the results history.")
@click.option("--strict", is_flag=True, help="Exit 1 when any finding fails its required Level (for scripts).")
@history_option
@catalogue_option
def check_cmd(
    aircraft: str,
    json_out: str | None,
    record: bool,
    strict: bool,
    history_path: str | None,
    catalogue_dir: str | None,
) -> int:
    """Evaluate AIRCRAFT (an embedded id or a file) and write the results JSON.

    Exit 0 whatever the findings (a failing finding is a result, not an error); with
    --strict, exit 1 when a finding fails its required Level; 2: unusable inputs."""
    if json_out == "-":  # the usual spelling of stdout: the document on stdout, as without --json
        json_out = None
    if record:
        history_usable(history_path)
    results = api.check(aircraft, catalogue_dir)
    doc = results.document
    note = record_docs([doc], "check", history_path) if record else None  # a failed record leaves no JSON behind
    if json_out:
        results.write_json(json_out)
        counts = results.counts()
        summary = ", ".join(
            f"{counts[s]} {s}" for s in ("pass", "fail", "not-evaluated", "not-applicable") if s in counts
        )
        click.echo(f"wrote {json_out}: {len(doc['conditions'])} conditions; findings: {summary or 'none'}")
    else:
        click.echo(results.to_json(), nl=False)
    if note:  # stdout may carry the JSON: the note goes to stderr then
        click.echo(note, err=not json_out)
    failed = sum(1 for c in doc["conditions"] for f in c["findings"] if f["status"] == "fail")
    if strict and failed:
        click.echo(f"--strict: {failed} finding{'s' if failed != 1 else ''} below the required Level", err=True)
        return 1
    return 0
