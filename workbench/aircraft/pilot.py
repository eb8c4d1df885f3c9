"""The ``pilot`` block of a condition: the human pilot closing a loop (Roskam Part II ch. 10).

A pilot loop is an *analysis*, not augmentation: it never enters the airplane's graded
modes. Each entry is the compensatory-tracking pilot model

    Y_p(s) = K_p e^(-tau s) (T_lead s + 1) / ((T_lag s + 1)(T_N s + 1))

closing ``input`` (theta or phi; q or p) on ``surface`` (elevator, aileron), with the
condition's ``sas`` loops of that axis closed inside it::

    pilot:
      - name: pitch tracking
        input: theta              # theta, phi, q or p
        surface: elevator         # elevator (theta, q) or aileron (phi, p)
        gain: 0.1 rad/rad         # gain = -K_p of the book (the sas block's positive-feedback sign)
        lead: 0.1 s               # optional: T_lead
        lag: 0.5 s                # optional: T_lag
        neuromuscular: 0.1 s      # optional: T_N
        delay: 0.1 s              # optional: the reaction time tau
        delay_model: pade1        # pade1 | pade2 | exact (the roots' delay; margins are given both ways)
        damping: 0.35             # the closed-loop damping ratio the gain range is computed for

A condition's list replaces the aircraft's (like ``sas``). ``gain`` follows the ``sas``
block's convention (workbench/dynamics/sas.py): the surface moves by ``gain * Y_p/K_p * input``,
so the book's ``K_p = -0.1`` on a negative theta/delta_e is ``gain: 0.1``. ``delay_model:
exact`` solves the dominant closed-loop root on the exact characteristic equation
1 - gain G(s) e^(-tau s) = 0 (from the second-order Pade root); the other roots and the locus
then use the second-order Pade model. Computation: :mod:`workbench.dynamics.pilot`.
"""

from __future__ import annotations

from typing import Annotated, Any, Literal

from pydantic import BaseModel, ConfigDict, field_validator, model_validator

from workbench.aircraft.blocks import PosTime, _q
from workbench.aircraft.loops import GAIN_UNITS, INPUT_AXIS, MAX_GAIN, MAX_TIME_CONSTANT, SURFACE_AXIS
from workbench.units import UnitParseError, to_internal

__all__ = ["PilotLoop", "PILOT_INPUTS", "PILOT_SURFACES", "DELAY_MODELS", "MIN_TIME_CONSTANT", "check_names"]

PILOT_INPUTS = ("theta", "phi", "q", "p")
PILOT_SURFACES = ("elevator", "aileron")
#: the delay model of the closed-loop roots: Pade order, or None for the exact delay
DELAY_MODELS = {"pade1": 1, "pade2": 2, "exact": None}

#: pilot time constants (lead, lag, T_N, delay) shorter than this, s: no pilot acts that fast, and a
#: Pade delay of a nanosecond has poles at 1e9 1/s that no eigenvalue solver places
MIN_TIME_CONSTANT = 1e-3

Damping = Annotated[float, _q("dimensionless", fixed_unit=True)]  # a ratio: a plain number in any file


class PilotLoop(BaseModel):
    """One pilot loop (internal units: s, rad per input unit)."""

    model_config = ConfigDict(extra="forbid", frozen=True)

    name: str
    input: Literal["theta", "phi", "q", "p"]
    surface: Literal["elevator", "aileron"]
    gain: Any
    lead: PosTime | None = None
    lag: PosTime | None = None
    neuromuscular: PosTime | None = None
    delay: PosTime | None = None
    delay_model: Literal["exact", "pade1", "pade2"] = "pade1"
    damping: Damping

    @field_validator("name")
    @classmethod
    def _name(cls, v: str) -> str:
        if not v.strip():
            raise ValueError("the pilot loop needs a name")
        return v

    @field_validator("damping")
    @classmethod
    def _damping(cls, v: float) -> float:
        if not 0.0 < v < 1.0:
            raise ValueError(f"damping: {v:.4g} is not a damping ratio between 0 and 1 (exclusive)")
        return v

    @model_validator(mode="after")
    def _consistent(self) -> PilotLoop:
        if INPUT_AXIS[self.input] != SURFACE_AXIS[self.surface]:
            raise ValueError(
                f"input {self.input!r} is {INPUT_AXIS[self.input]} but surface {self.surface!r} is "
                f"{SURFACE_AXIS[self.surface]}: a pilot loop stays in one axis"
            )
        unit = GAIN_UNITS[self.input]
        try:
            object.__setattr__(self, "gain", to_internal(self.gain, unit, fixed=True))
        except UnitParseError as exc:
            raise ValueError(f"gain: {exc}") from None
        if self.gain == 0.0:
            raise ValueError("gain: a pilot of zero gain closes no loop (give the gain whose loop is studied)")
        if abs(self.gain) > MAX_GAIN:
            raise ValueError(f"gain: {self.gain:.4g} {unit} is beyond ±{MAX_GAIN:g} {unit}")
        for key in ("lead", "lag", "neuromuscular", "delay"):
            value = getattr(self, key)
            if value is not None and value > MAX_TIME_CONSTANT:
                raise ValueError(f"{key}: {value:.4g} s is longer than {MAX_TIME_CONSTANT:g} s")
            if value is not None and value < MIN_TIME_CONSTANT:
                raise ValueError(f"{key}: {value:.4g} s is shorter than {MIN_TIME_CONSTANT:g} s: no pilot is that fast")
        if self.delay_model != "pade1" and self.delay is None:
            raise ValueError(f"delay_model: {self.delay_model!r} needs a `delay:` (the pilot's reaction time)")
        return self

    @property
    def axis(self) -> str:
        return SURFACE_AXIS[self.surface]

    @property
    def gain_unit(self) -> str:
        return GAIN_UNITS[self.input]

    @property
    def pade_order(self) -> int | None:
        """The Pade order of the roots' delay model (None: exact)."""
        return DELAY_MODELS[self.delay_model]


def check_names(loops: list[PilotLoop] | None) -> None:
    """Pilot loop names are unique within one list."""
    names = [lp.name for lp in loops or ()]
    for n in names:
        if names.count(n) > 1:
            raise ValueError(f"pilot loop {n!r} is named twice")
