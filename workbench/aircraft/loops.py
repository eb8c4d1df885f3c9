"""The ``sas`` block of a condition: the schema of one feedback loop (what it senses, the
surface it drives, gain, filters, actuator, delay, sample period), checked at load.
Closing the loops on a linear model is :mod:`workbench.dynamics.sas`'s."""

from __future__ import annotations

from typing import Any, Literal

from pydantic import BaseModel, ConfigDict, field_validator, model_validator

from workbench.aircraft.blocks import PosTime, _q
from workbench.units import UnitParseError, to_internal

__all__ = ["Loop", "INPUT_AXIS", "SURFACE_AXIS", "GAIN_UNITS", "DEFAULT_MODE", "MODES", "MAX_GAIN", "MAX_TIME_CONSTANT"]

INPUT_AXIS = {
    **dict.fromkeys(("u", "alpha", "q", "theta", "nz", "h"), "longitudinal"),
    **dict.fromkeys(("beta", "p", "r", "phi"), "lateral"),
}
SURFACE_AXIS = {"elevator": "longitudinal", "aileron": "lateral", "rudder": "lateral", "throttle": "longitudinal"}
#: the unit of ``gain`` (surface rad per unit of the input), pint-readable
GAIN_UNITS = {
    "u": "rad/(ft/s)",
    "alpha": "rad/rad",
    "theta": "rad/rad",
    "beta": "rad/rad",
    "phi": "rad/rad",
    "q": "rad/(rad/s)",
    "p": "rad/(rad/s)",
    "r": "rad/(rad/s)",
    "nz": "rad/g_load",
    "h": "rad/ft",
}
#: the mode a loop is meant to change, by its input (``mode:`` overrides)
DEFAULT_MODE = {
    "r": "dutch_roll",
    "beta": "dutch_roll",
    "p": "roll",
    "phi": "spiral",
    "q": "short_period",
    "alpha": "short_period",
    "nz": "short_period",
    "theta": "short_period",
    "u": "phugoid",
    "h": "phugoid",
}
MODES = ("short_period", "phugoid", "dutch_roll", "roll", "spiral", "roll_spiral")
#: |gain| above this (rad of surface per unit of the input: rad, rad/s, ft/s, ft, g) moves a
#: surface thousands of degrees per unit: no loop does, and following the roots out to such a
#: gain costs the mode identification its whole step budget at every gain of a study
MAX_GAIN = 100.0
#: loop time constants (washout, sensor, lead, lag, delay, sample period and the actuator's
#: 1/a) longer than this, s: slower than any step window (step.T_MAX = 3000 s) can show
MAX_TIME_CONSTANT = 1000.0


class Loop(BaseModel):
    """One feedback loop of the ``sas`` block (internal units: s, 1/s, rad per input unit)."""

    model_config = ConfigDict(extra="forbid", frozen=True)

    name: str
    input: Literal["u", "alpha", "q", "theta", "nz", "h", "beta", "p", "r", "phi"]
    surface: Literal["elevator", "aileron", "rudder", "throttle"]
    gain: Any
    washout: PosTime | None = None
    actuator: Any = None
    sensor: PosTime | None = None
    lead: PosTime | None = None
    lag: PosTime | None = None
    delay: PosTime | None = None
    pade_order: Literal[1, 2] = 1
    sample_period: PosTime | None = None
    mode: Literal["short_period", "phugoid", "dutch_roll", "roll", "spiral", "roll_spiral"] | None = None

    @field_validator("name")
    @classmethod
    def _name(cls, v: str) -> str:
        if not v.strip():
            raise ValueError("the loop needs a name")
        return v

    @field_validator("actuator", mode="before")
    @classmethod
    def _actuator(cls, v: Any) -> float | None:
        if v is None:
            return None
        return _q("1/s", positive=True).func(v)

    @model_validator(mode="after")
    def _consistent(self) -> Loop:
        if INPUT_AXIS[self.input] != SURFACE_AXIS[self.surface]:
            raise ValueError(
                f"input {self.input!r} is {INPUT_AXIS[self.input]} but surface {self.surface!r} is "
                f"{SURFACE_AXIS[self.surface]}: a loop must stay in one axis"
            )
        if self.lead is not None and self.lag is None and self.sensor is None:
            raise ValueError(
                "a lead (T s + 1) needs a lag or a sensor lag beside it (H(s) must be proper; "
                "for a pilot, the neuromuscular lag T_N)"
            )
        unit = GAIN_UNITS[self.input]
        try:
            object.__setattr__(self, "gain", to_internal(self.gain, unit, fixed=True))  # the unit is the contract's
        except UnitParseError as exc:
            raise ValueError(f"gain: {exc}") from None
        if abs(self.gain) > MAX_GAIN:
            raise ValueError(f"gain: {self.gain:.4g} {unit} is beyond ±{MAX_GAIN:g} {unit}: no surface moves that far")
        for key in ("washout", "sensor", "lead", "lag", "delay", "sample_period"):
            value = getattr(self, key)
            if value is not None and value > MAX_TIME_CONSTANT:
                raise ValueError(f"{key}: {value:.4g} s is longer than {MAX_TIME_CONSTANT:g} s")
        if self.actuator is not None and 1.0 / self.actuator > MAX_TIME_CONSTANT:
            raise ValueError(
                f"actuator: {self.actuator:.4g} 1/s is a time constant of {1.0 / self.actuator:.4g} s, "
                f"longer than {MAX_TIME_CONSTANT:g} s"
            )
        return self

    @property
    def axis(self) -> str:
        return SURFACE_AXIS[self.surface]

    @property
    def gain_unit(self) -> str:
        return GAIN_UNITS[self.input]

    @property
    def affected_mode(self) -> str:
        return self.mode or DEFAULT_MODE[self.input]
