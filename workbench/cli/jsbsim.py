"""The ``workbench import-jsbsim`` command ."""

from __future__ import annotations

import shlex
from pathlib import Path

import click

from workbench.aircraft.loader import CLASSES, PHASES, parse_aircraft
from workbench.errors import WorkbenchError
from workbench.files import write_atomic
from workbench.units import UnitParseError, to_internal

__all__ = ["import_jsbsim_cmd"]


def _quantity(text: str, default: str, option: str) -> float:
    try:
        return to_internal(text, default)
    except UnitParseError as exc:
        raise WorkbenchError(f"{option} {text!r}: {exc}") from None


@click.command("import-jsbsim")
@click.argument("model")
@click.option("--altitude", required=True, help="Pressure altitude, e.g. 5000ft or 1500m (default unit ft).")
@click.option("--speed", "speeds", required=True, multiple=True, help="Airspeed (default unit kt); repeat for more.")
@click.option("--calibrated", is_flag=True, help="The speeds are calibrated, not true, airspeeds.")
@click.option("--weight", help="Gross weight (default unit lbf), reached by scaling the fuel.")
@click.option("--flaps", type=click.FloatRange(0.0, 1.0), help="Flap command, 0 (up) to 1 (full).")
@click.option("--gear", type=click.Choice(["up", "down"]), help="Landing gear (default: the model's).")
@click.option("--class", "klass", type=click.Choice(list(CLASSES)), help="MIL-F-8785C class (default: by weight).")
@click.option("--phase", type=click.Choice(list(PHASES)), help="Flight phase (default: CR, or PA with flaps or gear).")
@click.option("--basis", default="MIL-F-8785C,MIL-STD-1797A", show_default=True, help="Certification basis.")
@click.option("--root", type=click.Path(file_okay=False, exists=True), help="JSBSim root folder (aircraft/...).")
@click.option("--nonlinear-roll", is_flag=True, help="Also run JSBSim through a full-aileron step (cross-check).")
@click.option("--out", "out", required=True, type=click.Path(dir_okay=False), help="The aircraft file to write.")
def import_jsbsim_cmd(
    model: str,
    altitude: str,
    speeds: tuple[str, ...],
    calibrated: bool,
    weight: str | None,
    flaps: float | None,
    gear: str | None,
    klass: str | None,
    phase: str | None,
    basis: str,
    root: str | None,
    nonlinear_roll: bool,
    out: str,
) -> None:
    """Trim and linearize a JSBSim MODEL and write an aircraft file (one condition per speed)."""
    from workbench.importers.jsbsim import Point, aircraft_yaml, guess_class, import_conditions

    h = _quantity(altitude, "ft", "--altitude")
    points = [
        Point(
            altitude_ft=h,
            speed_kt=_quantity(v, "kt", "--speed"),
            calibrated=calibrated,
            flaps=flaps,
            gear_down=None if gear is None else gear == "down",
            weight_lbf=_quantity(weight, "lbf", "--weight") if weight else None,
        )
        for v in speeds
    ]
    ids = [p.id for p in points]
    if len(set(ids)) != len(ids):
        raise WorkbenchError("--speed: the same speed is given twice")
    try:
        facts, conditions = import_conditions(model, points, root, roll=nonlinear_roll)
    except WorkbenchError:
        raise
    except Exception as exc:  # JSBSim's own exceptions: a message, not a traceback
        raise WorkbenchError(f"JSBSim failed on {model}: {exc.__class__.__name__}: {exc}") from None
    if klass is None:
        klass = guess_class(conditions[0].trim["weight"])
        click.echo(f"warning: no --class given; Class {klass} assumed from the weight (MIL-F-8785C 1.3)", err=True)
    if phase is None:
        phase = "PA" if flaps or gear == "down" else "CR"
        click.echo(f"warning: no --phase given; flight phase {phase} assumed", err=True)
    path = Path(out)
    command = _command(click.get_current_context().params)
    text = aircraft_yaml(path.stem, model, facts, conditions, klass, phase, _basis(basis), command)
    parse_aircraft(text, path=str(path), stem=path.stem)  # what we write must load
    write_atomic(path, text)
    click.echo(f"wrote {path}: {len(conditions)} condition(s) of {model} ({facts['name']}), Class {klass}, {phase}")


def _command(params: dict) -> str:
    """The command line that reproduces the file (written into it; no paths or times)."""
    parts = ["workbench import-jsbsim", shlex.quote(params["model"]), "--altitude", shlex.quote(params["altitude"])]
    for v in params["speeds"]:
        parts += ["--speed", shlex.quote(v)]
    for name in ("weight", "flaps", "gear", "klass", "phase"):
        if params.get(name) is not None:
            parts += [f"--{'class' if name == 'klass' else name}", shlex.quote(str(params[name]))]
    for flag in ("calibrated", "nonlinear_roll"):
        if params.get(flag):
            parts.append("--" + flag.replace("_", "-"))
    if params.get("root"):
        parts += ["--root", "DIR"]
    return " ".join(parts)


def _basis(text: str) -> list[str]:
    return [b.strip() for b in text.split(",") if b.strip()]
