"""``workbench tf``: one transfer function of a condition."""

from __future__ import annotations

import click

from workbench.aircraft.database import resolve_aircraft
from workbench.dynamics.linear_model import LAT_OUTPUTS, LON_OUTPUTS
from workbench.dynamics.transfer import INPUT_AXIS, transfer_function
from workbench.errors import InputError, WorkbenchError
from workbench.modes.analysis import analyse_condition
from workbench.results.document import write_json

from .modes import _f


@click.command("tf")
@click.argument("aircraft")
@click.option("--condition", "-c", required=True, help="Condition id.")
@click.option("--input", "input_", required=True, type=click.Choice(sorted(INPUT_AXIS)))
@click.option("--output", "output", required=True, type=click.Choice(sorted(set(LON_OUTPUTS + LAT_OUTPUTS))))
@click.option("--json", "json_out", type=click.Path(dir_okay=False), help="Write the transfer function here.")
def tf_cmd(aircraft: str, condition: str, input_: str, output: str, json_out: str | None) -> None:
    """Transfer function OUTPUT/INPUT of one condition (per rad of deflection)."""
    ac = resolve_aircraft(aircraft)
    fc = ac.condition(condition)
    ca = analyse_condition(ac, fc)
    axis = INPUT_AXIS[input_]
    outputs = LON_OUTPUTS if axis == "longitudinal" else LAT_OUTPUTS
    if output not in outputs:
        raise WorkbenchError(
            f"--output {output} is not a {axis} output of --input {input_}; choose from {', '.join(outputs)}"
        )
    if axis not in ca.models:
        raise InputError(f"cannot form {output}/{input_}: {ca.not_evaluated[axis]}", file=ac.path, condition=fc.id)
    tf = transfer_function(ca.models[axis], input_, output)
    d = {"aircraft": ac.id, "condition": fc.id, **tf.as_dict()}
    from workbench.results.document import _round  # the same rounding as the results document

    d = _round(d)
    if json_out:
        write_json(d, json_out)
    sf = d["standard_format"]
    click.echo(f"{ac.id} {fc.id}: {output}/{input_} [{tf.units}]")
    click.echo(f"  standard format: {sf['text']}")
    click.echo("  num: " + " ".join(f"{c:.6g}" for c in tf.num))
    click.echo("  den: " + " ".join(f"{c:.6g}" for c in tf.den))
    click.echo(f"  gain (leading coefficients) {tf.gain:.6g}; dc gain {_f(tf.dc_gain, '.6g')}")
    if json_out:
        click.echo(f"wrote {json_out}")
