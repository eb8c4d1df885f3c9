"""The optional blocks of the aircraft file: controls, engines, engine_out, speeds, limits.

They may stand at aircraft level (applying to every condition) or inside a condition,
where they override key by key (a condition's ``controls.aileron.max`` replaces the
aircraft's, the rest is kept; an ``engines`` list replaces the aircraft's list). Values
are parsed by pint into the internal units (rad, ft, lbf, ft/s, ...).

Conventions (documented in the README):

- ``aileron.max`` is the deflection at full roll control in the definition the aileron
  derivatives use; ``rudder.max`` likewise; elevator travel is ``max_up`` / ``max_down``.
- ``feel.force_per_deflection`` is the control force per unit *surface* deflection of an
  irreversible control with a feel spring (gearing included), e.g. ``2 lbf/deg``.
- ``hinge`` gives a reversible control's hinge-moment data:
  ``Ch_alpha``, ``Ch_delta`` (per rad), ``area`` and ``chord`` of the surface (ft^2, ft),
  ``gearing`` (surface rad per ft of stick or pedal travel), ``eta`` (dynamic-pressure
  ratio at the surface, default 1), ``deps_dalpha`` (downwash gradient at the tail,
  default 0) and ``arm`` (distance from the c.g. to the surface, ft; for the pitch-rate
  term). Force = gearing * eta * qbar * area * chord * Ch.
- Speeds in ``speeds`` are equivalent airspeeds (EAS; equal to CAS at low Mach). ``VD`` and
  ``MD`` are the design dive speed and Mach number (14 CFR / CS 25.335(b)): the VD/MD
  envelope the aeroelastic margins of 25.629 are measured against (for a military airplane,
  its limit speed VL and Mach ML).
"""

from __future__ import annotations

import math
from typing import Annotated, Any, Literal

from pydantic import BaseModel, BeforeValidator, ConfigDict, WithJsonSchema, field_validator, model_validator

from workbench.aircraft.plausibility import MACH_MAX
from workbench.errors import quote
from workbench.json_schema import quantity_json_schema
from workbench.units import BARE_NUMBERS, UnitParseError, to_internal

__all__ = [
    "NonlinearRoll", "Controls", "Throttle", "Surface", "Feel", "Hinge", "Engine", "EngineOut", "Speeds", "Limits",
    "merge",
]


def _q(
    default: str,
    internal: str | None = None,
    *,
    positive: bool = False,
    nonnegative: bool = False,
    fixed_unit: bool = False,
):
    """The validator of a quantity key. ``fixed_unit``: the contract fixes the unit of a plain
    number (derivatives, gains), so it is accepted whatever the file declares. Its JSON
    Schema is the input's (:func:`quantity_json_schema`), not the float it becomes."""

    def parse(raw: Any) -> float:
        token = BARE_NUMBERS.set(True) if fixed_unit else None
        try:
            v = to_internal(raw, default, internal)
        except UnitParseError as exc:
            raise ValueError(str(exc)) from None
        finally:
            if token is not None:
                BARE_NUMBERS.reset(token)
        if positive and not v > 0:
            raise ValueError(f"must be positive, got {quote(raw)}")
        if nonnegative and v < 0:
            raise ValueError(f"must not be negative, got {quote(raw)}")
        return v

    schema = quantity_json_schema(default, positive=positive, nonnegative=nonnegative, fixed_unit=fixed_unit)
    return BeforeValidator(parse, json_schema_input_type=Annotated[Any, WithJsonSchema(schema)])


PosAngle = Annotated[float, _q("deg", "rad", positive=True)]
PosRate = Annotated[float, _q("deg/s", "rad/s", positive=True)]
PosTime = Annotated[float, _q("s", positive=True)]
PosForcePerRad = Annotated[float, _q("lbf/deg", "lbf/rad", positive=True)]
PosThrustPerRad = Annotated[float, _q("lbf/rad", positive=True, fixed_unit=True)]  # a plain number is lbf/rad
PerRad = Annotated[float, _q("1/rad", fixed_unit=True)]
PosArea = Annotated[float, _q("ft**2", positive=True)]
PosLength = Annotated[float, _q("ft", positive=True)]
Length = Annotated[float, _q("ft")]
PosGearing = Annotated[float, _q("rad/ft", positive=True, fixed_unit=True)]  # a plain number is rad/ft
Ratio = Annotated[float, _q("dimensionless", nonnegative=True)]
PosRatio = Annotated[float, _q("dimensionless", positive=True)]
PosForce = Annotated[float, _q("lbf", positive=True)]
PosPower = Annotated[float, _q("hp", "ft*lbf/s", positive=True)]
PosSpeed = Annotated[float, _q("ft/s", positive=True)]


_KT = 1.6878098571  # ft/s per knot


class _Strict(BaseModel):
    model_config = ConfigDict(extra="forbid", frozen=True)


class Feel(_Strict):
    force_per_deflection: PosForcePerRad  # lbf per rad of surface deflection


class Hinge(_Strict):
    Ch_alpha: PerRad
    Ch_delta: PerRad
    area: PosArea
    chord: PosLength
    gearing: PosGearing
    eta: PosRatio = 1.0
    deps_dalpha: Ratio = 0.0
    arm: PosLength | None = None

    @field_validator("deps_dalpha")
    @classmethod
    def _downwash(cls, v: float) -> float:
        if v >= 1:
            raise ValueError("the downwash gradient must be below 1")
        return v


class Surface(_Strict):
    max: PosAngle | None = None  # symmetric travel
    max_up: PosAngle | None = None  # elevator trailing edge up
    max_down: PosAngle | None = None
    rate_limit: PosRate | None = None  # rad/s
    actuator: PosTime | None = None  # first-order lag time constant, s
    feel: Feel | None = None
    hinge: Hinge | None = None

    @field_validator("max", "max_up", "max_down")
    @classmethod
    def _travel(cls, v: float | None) -> float | None:
        # a control surface deflected beyond 90 deg no longer acts in the sense of its derivatives
        if v is not None and v > math.pi / 2:
            raise ValueError(f"{math.degrees(v):.4g} deg is beyond the physical limit of 90 deg of travel")
        return v

    @model_validator(mode="after")
    def _one_force_model(self) -> Surface:
        if self.feel is not None and self.hinge is not None:
            raise ValueError("give either `feel` (irreversible) or `hinge` (reversible), not both")
        return self

    def travel(self, sign: float) -> float | None:
        """Available deflection in the direction of ``sign`` (+: trailing edge down / max)."""
        if sign < 0 and self.max_up is not None:
            return self.max_up
        if sign > 0 and self.max_down is not None:
            return self.max_down
        return self.max


class Throttle(_Strict):
    """The throttle of a derivative-form model, for autothrottle loops (``surface: throttle``).

    ``thrust_per_rad`` is K_T, the thrust change per rad of throttle from the condition's
    setting (lbf/rad); ``spool_up`` the engine's first-order time constant (the engine is
    K_T c/(s + c), c = 1/spool_up); ``thrust_line_z`` the distance of the thrust line from the
    c.g. along the body z axis, **positive below the c.g.** (a thrust increase pitches the nose
    up: M_T = z_T/I_yy). The thrust line is taken along the stability x axis (the trim
    velocity): X_T = 1/m, Z_T = 0 (Roskam Part II eqn 11.21's substitution)."""

    thrust_per_rad: PosThrustPerRad  # lbf per rad of throttle
    spool_up: PosTime  # s
    thrust_line_z: Length  # ft, + below the c.g.


class Controls(_Strict):
    controller: Literal["wheel", "centerstick", "sidestick"] | None = None
    elevator: Surface | None = None
    aileron: Surface | None = None
    rudder: Surface | None = None
    throttle: Throttle | None = None


class Engine(_Strict):
    id: str
    y: Length  # lateral position of the thrust line, ft (+ starboard)
    x: Length | None = None
    thrust: PosForce | None = None  # lbf at the condition (or maximum, for Vmc)
    power: PosPower | None = None  # shaft power (propeller), ft*lbf/s internally
    propeller_efficiency: PosRatio | None = None

    @model_validator(mode="after")
    def _thrust_or_power(self) -> Engine:
        if (self.thrust is None) == (self.power is None):
            raise ValueError("give exactly one of `thrust` and `power` (with propeller_efficiency)")
        if self.power is not None and self.propeller_efficiency is None:
            raise ValueError("`power` needs `propeller_efficiency`")
        if self.propeller_efficiency is not None and not 0 < self.propeller_efficiency <= 1:
            raise ValueError("propeller_efficiency must be in (0, 1]")
        return self

    def thrust_at(self, V: float) -> float:
        """Thrust at true airspeed V: given, or eta * P / V for a propeller engine."""
        if self.thrust is not None:
            return self.thrust
        assert self.power is not None and self.propeller_efficiency is not None
        return self.propeller_efficiency * self.power / V

    @property
    def propeller(self) -> bool:
        return self.power is not None


class EngineOut(_Strict):
    drag_yaw_factor: Ratio = 0.0  # yawing moment of the failed engine's drag / its thrust moment
    bank_max: PosAngle = math.radians(5.0)  # bank toward the live engine allowed for Vmc


class Speeds(_Strict):
    Vs: PosSpeed | None = None  # stall speed in the condition's configuration (EAS)
    Vs1: PosSpeed | None = None  # 14 CFR 23.149: stall speed in the takeoff configuration
    VSR: PosSpeed | None = None  # 14 CFR 25.149: reference stall speed
    VREF: PosSpeed | None = None  # 14 CFR 25.125(b)(2): reference landing speed (not below VMCL)
    max_weight: PosForce | None = None  # maximum (takeoff) weight, lbf: the W of 14 CFR 23.157(a)
    Vmin: PosSpeed | None = None  # MIL-F-8785C 3.1.8.2 (service envelope)
    Vmax: PosSpeed | None = None
    Vo_min: PosSpeed | None = None  # operational envelope
    Vo_max: PosSpeed | None = None
    VD: PosSpeed | None = None  # 25.335(b): design dive speed (EAS); a military airplane's limit speed VL
    MD: PosRatio | None = None  # 25.335(b): design dive Mach number; a military airplane's ML

    @field_validator("MD")
    @classmethod
    def _mach(cls, v: float | None) -> float | None:
        if v is not None and v > MACH_MAX:
            raise ValueError(f"Mach {v:.4g} is beyond any aerodynamic flight (at most {MACH_MAX:g})")
        return v

    @model_validator(mode="after")
    def _ordered(self) -> Speeds:
        # the envelope must have an inside: a stall speed at or above the maximum speed is impossible
        pairs = (
            ("Vs", "Vmax"), ("Vs1", "Vmax"), ("VSR", "Vmax"), ("Vmin", "Vmax"), ("Vo_min", "Vo_max"),
            ("Vs", "VD"), ("Vs1", "VD"), ("VSR", "VD"), ("Vmin", "VD"),
        )  # fmt: skip
        for low, high in pairs:
            lo, hi = getattr(self, low), getattr(self, high)
            if lo is not None and hi is not None and lo >= hi:
                raise ValueError(f"{low} ({lo / _KT:.4g} kt) must be below {high} ({hi / _KT:.4g} kt)")
        return self


class Limits(_Strict):
    n_limit: PosRatio  # symmetric limit load factor n_L (g)

    @field_validator("n_limit")
    @classmethod
    def _above_one(cls, v: float) -> float:
        if v <= 1:
            raise ValueError("the limit load factor must exceed 1 g")
        return v


class NonlinearRoll(_Strict):
    """A bank-angle history after a full-aileron step from a nonlinear simulation (JSBSim),
    kept beside the linear prediction for the roll-performance cross-check."""

    source: str
    aileron: PosAngle  # the step, deg in the file
    t: list[float]  # s, increasing from 0
    phi: list[float]  # rad, bank change from the trim

    @model_validator(mode="after")
    def _history(self) -> NonlinearRoll:
        if len(self.t) != len(self.phi) or len(self.t) < 2:
            raise ValueError("t and phi must be lists of the same length (two samples at least)")
        if self.t[0] != 0 or any(b <= a for a, b in zip(self.t, self.t[1:], strict=False)):
            raise ValueError("t must start at 0 and increase")
        if not all(math.isfinite(x) for x in (*self.t, *self.phi)):
            raise ValueError("t and phi must be finite numbers")
        return self


def merge(base: Any, override: Any) -> Any:
    """Key-by-key merge of mappings (the override wins); anything else is replaced."""
    if isinstance(base, dict) and isinstance(override, dict):
        out = dict(base)
        for k, v in override.items():
            out[k] = merge(base[k], v) if k in base else v
        return out
    return override
