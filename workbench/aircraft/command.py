"""The ``command`` block: the pilot's command path of an augmented aircraft, per axis.

An aircraft file may give, at aircraft level or inside a condition (a condition's axis entry
replaces the aircraft's, axis by axis), the path from the pilot's inceptor to a surface::

    command:
      pitch:
        inceptor: force            # force (lbf, default) or deflection (in of stick travel)
        feel: 5 lbf/in             # optional, with a deflection inceptor: the stick's force gradient
        gain: 0.0122 rad/lbf       # command gain: surface rad (at the summing point) per inceptor unit
        prefilter: {lag: 1.12 s}   # optional elements (loops.Element), one mapping or a list in series
        feedback:                  # summed at the summing point, subtracted from the command
          - {signal: q, gain: 0.461 rad/(rad/s)}
          - {signal: nz, gain: 0.0572 rad/g_load, elements: {lag: 0.02 s}}
        forward: {proportional_integral: 0.89 1/s}   # optional forward-path compensation
        actuator: {wn: 60 rad/s, zeta: 0.7}         # or `20 1/s` (first order), or elements
        delay: 0.08 s              # optional pure transport delay (exact in frequency responses)
        surface: elevator          # default: elevator (pitch), aileron (roll), rudder (yaw)

The summing point is in surface radians, **in the pilot's sense**::

    delta_pilot = actuator(s) e^(-tau s) forward(s) [gain prefilter(s) F - sum_k gain_k H_k(s) y_k]

and the surface moves by ``delta = sigma delta_pilot``, ``sigma = +-1`` the sign that makes a
positive ``delta_pilot`` a positive pilot-sense response (:func:`pilot_sign`). **Sign
convention of the pilot input:** positive = nose-up pitch (stick pulled aft), right roll
(stick or wheel right), nose-right yaw (right pedal). Feedback is *negative* as the textbook
draws it: a positive ``q`` feedback gain damps the pitch (unlike ``sas`` gains, whose positive
feedback paths are in the derivatives' surface conventions). Feedback signals are the
sensor set of the ``sas`` block (:data:`workbench.aircraft.loops.INPUT_AXIS`: body-axis
``p``, ``r``; ``nz`` at the c.g. in g; angles in rad), gains in the units of
:data:`workbench.aircraft.loops.GAIN_UNITS`; the pitch path takes longitudinal signals, roll
and yaw lateral ones. Frequency responses are :mod:`workbench.dynamics.command_path`'s.
"""

from __future__ import annotations

from typing import Annotated, Any, ClassVar, Literal

from pydantic import BaseModel, BeforeValidator, ConfigDict, WithJsonSchema, model_validator

from workbench.aircraft.blocks import _q
from workbench.aircraft.loops import (
    GAIN_UNITS,
    INPUT_AXIS,
    MAX_GAIN,
    MAX_TIME_CONSTANT,
    Element,
    Elements,
    SecondOrder,
    relative_degree,
)
from workbench.errors import quote
from workbench.json_schema import quantity_json_schema
from workbench.units import UnitParseError, to_internal

__all__ = [
    "Command",
    "CommandAxis",
    "PitchPath",
    "RollPath",
    "YawPath",
    "Feedback",
    "AXES",
    "AXIS_MODEL",
    "SURFACES",
    "INCEPTOR_UNITS",
    "COMMAND_GAIN_UNITS",
    "FEEL_UNITS",
    "merge_command",
]

AXES = ("pitch", "roll", "yaw")
#: the linear model (workbench.dynamics.linear_model) an axis's path drives
AXIS_MODEL = {"pitch": "longitudinal", "roll": "lateral", "yaw": "lateral"}
#: the surface each axis may drive (the first is the default)
SURFACES = {"pitch": ("elevator",), "roll": ("aileron",), "yaw": ("rudder",)}
#: the internal unit of the inceptor's quantity
INCEPTOR_UNITS = {"force": "lbf", "deflection": "in"}
#: the unit of the command gain: surface rad (at the summing point) per inceptor unit
COMMAND_GAIN_UNITS = {"force": "rad/lbf", "deflection": "rad/in"}
#: the force gradient of a deflection inceptor
FEEL_UNITS = "lbf/in"


def _gain(raw: Any, unit: str, key: str) -> float:
    try:
        value = to_internal(raw, unit, fixed=True)  # the unit is the contract's: a plain number is in it
    except UnitParseError as exc:
        if "expected" in str(exc) and isinstance(raw, str):  # a wrong dimension: name the unit plainly
            raise ValueError(f"{key}: {quote(raw)} is not a gain in {unit} (or a unit convertible to it)") from None
        raise ValueError(f"{key}: {exc}") from None
    if abs(value) > MAX_GAIN:
        raise ValueError(f"{key}: {value:.4g} {unit} is beyond ±{MAX_GAIN:g} {unit}: no surface moves that far")
    return value


def _proper(elements: tuple[Element, ...] | None, key: str) -> None:
    if relative_degree(elements) < 0:
        raise ValueError(f"{key}: the elements in series are improper (more zeros than poles)")


class _Strict(BaseModel):
    model_config = ConfigDict(extra="forbid", frozen=True)


class Feedback(_Strict):
    """One feedback signal of the summing point: ``gain_k H_k(s) y_k`` is subtracted."""

    signal: Literal["u", "alpha", "q", "theta", "nz", "h", "beta", "p", "r", "phi"]
    gain: Any
    elements: Elements | None = None

    @model_validator(mode="after")
    def _units(self) -> Feedback:
        object.__setattr__(self, "gain", _gain(self.gain, GAIN_UNITS[self.signal], "gain"))
        _proper(self.elements, "elements")
        return self

    @property
    def gain_unit(self) -> str:
        return GAIN_UNITS[self.signal]


def _actuator_form(raw: Any) -> Any:
    """``20 1/s`` (first order), ``{wn, zeta}`` (second order) or element(s)."""
    if raw is None:
        return None
    if isinstance(raw, (int, float, str)) and not isinstance(raw, bool):
        return [{"first_order": raw}]
    if isinstance(raw, dict) and set(raw) & {"wn", "zeta"}:
        return [{"second_order": raw}]
    return raw


# the schema of the input: a first-order bandwidth (number or quantity), {wn, zeta}, or elements
_ACTUATOR_INPUT = Annotated[Any, WithJsonSchema(quantity_json_schema("1/s", positive=True))] | SecondOrder | Elements
Actuator = Annotated[Elements, BeforeValidator(_actuator_form, json_schema_input_type=_ACTUATOR_INPUT)]


class CommandAxis(_Strict):
    """The command path of one axis, internal units (rad, lbf, in, s)."""

    AXIS: ClassVar[str] = ""

    inceptor: Literal["force", "deflection"] = "force"
    feel: Annotated[float, _q(FEEL_UNITS, positive=True)] | None = None
    gain: Any
    prefilter: Elements | None = None
    feedback: tuple[Feedback, ...] = ()
    forward: Elements | None = None
    actuator: Actuator | None = None
    delay: Annotated[float, _q("s", nonnegative=True)] | None = None
    surface: Literal["elevator", "aileron", "rudder"] | None = None

    @model_validator(mode="after")
    def _consistent(self) -> CommandAxis:
        unit = COMMAND_GAIN_UNITS[self.inceptor]
        gain = _gain(self.gain, unit, "gain")
        if not gain > 0:
            raise ValueError(
                f"gain: {gain:.4g} {unit}: the command gain must be positive (a positive pilot input "
                "commands a positive response; the surface sign is the workbench's)"
            )
        object.__setattr__(self, "gain", gain)
        if self.feel is not None and self.inceptor != "deflection":
            raise ValueError("feel: a force gradient belongs to a deflection inceptor (inceptor: deflection)")
        if self.delay is not None and self.delay > MAX_TIME_CONSTANT:
            raise ValueError(f"delay: {self.delay:.4g} s is longer than {MAX_TIME_CONSTANT:g} s")
        for key in ("prefilter", "forward", "actuator"):
            _proper(getattr(self, key), key)
        axis = self.AXIS
        if self.surface is None:
            object.__setattr__(self, "surface", SURFACES[axis][0])
        elif self.surface not in SURFACES[axis]:
            raise ValueError(
                f"surface: {self.surface!r} is not a {axis} surface (the {axis} path drives "
                f"{' or '.join(SURFACES[axis])})"
            )
        model = AXIS_MODEL[axis]
        for k, fb in enumerate(self.feedback):
            if INPUT_AXIS[fb.signal] != model:
                raise ValueError(
                    f"feedback.{k}.signal: {fb.signal!r} is a {INPUT_AXIS[fb.signal]} signal; the {axis} "
                    f"path feeds back {model} signals"
                )
        return self

    @property
    def gain_unit(self) -> str:
        return COMMAND_GAIN_UNITS[self.inceptor]

    @property
    def input_unit(self) -> str:
        """The unit of the pilot's input the responses are per: lbf for a force inceptor or a
        deflection inceptor with a feel gradient, in for a bare deflection."""
        return "lbf" if self.inceptor == "force" or self.feel is not None else INCEPTOR_UNITS["deflection"]


class PitchPath(CommandAxis):
    AXIS: ClassVar[str] = "pitch"


class RollPath(CommandAxis):
    AXIS: ClassVar[str] = "roll"


class YawPath(CommandAxis):
    AXIS: ClassVar[str] = "yaw"


class Command(_Strict):
    """The ``command`` block: one optional path per axis."""

    pitch: PitchPath | None = None
    roll: RollPath | None = None
    yaw: YawPath | None = None

    @model_validator(mode="after")
    def _axes(self) -> Command:
        if all(getattr(self, a) is None for a in AXES):
            raise ValueError("the command block names no axis: give pitch, roll or yaw")
        return self

    def axis(self, name: str) -> CommandAxis | None:
        return getattr(self, name)


def merge_command(aircraft: Any, condition: Any) -> Any:
    """The ``command`` block a condition gets: the aircraft's axes, a condition's own axis
    entry replacing the aircraft's whole (paths are not merged key by key)."""
    if isinstance(aircraft, dict) and isinstance(condition, dict):
        return {**aircraft, **condition}
    return condition
