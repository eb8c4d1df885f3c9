"""The aircraft file: schema, loader and the validated, immutable aircraft it yields.

An aircraft file is YAML (the public contract in DESIGN.md and the README). This module
parses it with pyyaml, checks it with pydantic models whose quantity fields are parsed
by pint (:mod:`workbench.units`), and returns an :class:`Aircraft` whose every number is
a float in the internal unit system (ft, slug, s, lbf, rad). Anything wrong raises one
:class:`~workbench.errors.InputError` naming the file, the condition, the key and the
line; nothing else escapes :func:`load_aircraft`.
"""

from __future__ import annotations

import difflib
import hashlib
import math
import os
import re
import stat
import warnings
from dataclasses import dataclass, field, replace
from pathlib import Path
from typing import Annotated, Any, Literal

import yaml
from pydantic import (
    BaseModel,
    BeforeValidator,
    ConfigDict,
    Field,
    ValidationError,
    WithJsonSchema,
    create_model,
    field_validator,
    model_validator,
)

from workbench.aircraft import atmosphere, plausibility
from workbench.aircraft.aeroelastic import Aeroelastic, KeyedValueError, PanelModel
from workbench.aircraft.autopilot import check_modes
from workbench.aircraft.blocks import Controls, Engine, EngineOut, Limits, NonlinearRoll, Speeds, merge
from workbench.aircraft.blocks import _q as _quantity  # the quantity validator every block uses
from workbench.aircraft.command import Command, merge_command
from workbench.aircraft.loops import Loop, check_targets
from workbench.aircraft.pilot import PilotLoop, check_names
from workbench.aircraft.state_space import StateSpace
from workbench.aircraft.uncertainty import Uncertainty, block_validator
from workbench.errors import InputError, InputWarning, one_line, quote
from workbench.json_schema import quantity_json_schema
from workbench.units import BARE_NUMBERS, G0, UnitParseError, to_internal

__all__ = [
    "Aircraft",
    "FlightCondition",
    "Inertia",
    "load_aircraft",
    "parse_aircraft",
    "AERO_KEYS",
    "DIMENSIONAL_KEYS",
    "CLASSES",
    "PHASES",
    "DOCUMENTS",
    "InputWarning",
    "DEFAULT_UNITS",
    "MAX_FILE_BYTES",
    "emit_warnings",
    "validate_text",
    "read_text",
]


# --------------------------------------------------------------------------- vocab

CLASSES = ("I", "II-C", "II-L", "III", "IV")

#: MIL-F-8785C 1.4 flight phase codes and their Category
PHASES: dict[str, str] = {
    **{p: "A" for p in ("CO", "GA", "WD", "AR", "RC", "RR", "TF", "AS", "FF")},
    **{p: "B" for p in ("CL", "CR", "LO", "RT", "D", "ED", "DE", "AD")},
    **{p: "C" for p in ("TO", "CT", "PA", "WO", "L")},
}

#: requirement documents an aircraft's `basis` may name
DOCUMENTS = ("MIL-F-8785C", "MIL-STD-1797A", "MIL-A-8870C", "14 CFR 23", "14 CFR 25", "CS-23", "CS-25")

# --------------------------------------------------------------- derivative specs

# key: (default unit, axis, kind). "stability" derivatives are required for an axis
# that is given at all; "control" derivatives default to zero.
_S, _C = "stability", "control"
AERO_KEYS: dict[str, tuple[str, str, str]] = {
    "CL": ("dimensionless", "lon", _S),
    "CD": ("dimensionless", "lon", _S),
    "CL_alpha": ("1/rad", "lon", _S),
    "CD_alpha": ("1/rad", "lon", _S),
    "Cm_alpha": ("1/rad", "lon", _S),
    "CL_alphadot": ("dimensionless", "lon", _S),
    "Cm_alphadot": ("dimensionless", "lon", _S),
    "CL_q": ("dimensionless", "lon", _S),
    "Cm_q": ("dimensionless", "lon", _S),
    # speed derivatives per (u/V); the Mach form per unit Mach is an alternative
    "CL_u": ("dimensionless", "lon", _S),
    "CD_u": ("dimensionless", "lon", _S),
    "Cm_u": ("dimensionless", "lon", _S),
    "CL_M": ("dimensionless", "lon", "speed-alt"),
    "CD_M": ("dimensionless", "lon", "speed-alt"),
    "Cm_M": ("dimensionless", "lon", "speed-alt"),
    # thrust: Roskam's C_Txu = dC_Tx/d(u/V); omitted means thrust independent of speed
    "CTx_u": ("dimensionless", "lon", "optional"),
    "CmT_u": ("dimensionless", "lon", "optional"),
    # drag per q*cbar/(2V) (Etkin & Reid's C_xq = -CD_q); omitted means zero
    "CD_q": ("dimensionless", "lon", "optional"),
    "CL_de": ("1/rad", "lon", _C),
    "CD_de": ("1/rad", "lon", _C),
    "Cm_de": ("1/rad", "lon", _C),
    "CY_beta": ("1/rad", "lat", _S),
    "Cl_beta": ("1/rad", "lat", _S),
    "Cn_beta": ("1/rad", "lat", _S),
    "CY_p": ("dimensionless", "lat", _S),
    "Cl_p": ("dimensionless", "lat", _S),
    "Cn_p": ("dimensionless", "lat", _S),
    "CY_r": ("dimensionless", "lat", _S),
    "Cl_r": ("dimensionless", "lat", _S),
    "Cn_r": ("dimensionless", "lat", _S),
    "CY_da": ("1/rad", "lat", _C),
    "Cl_da": ("1/rad", "lat", _C),
    "Cn_da": ("1/rad", "lat", _C),
    "CY_dr": ("1/rad", "lat", _C),
    "Cl_dr": ("1/rad", "lat", _C),
    "Cn_dr": ("1/rad", "lat", _C),
}

DIMENSIONAL_KEYS: dict[str, tuple[str, str, str]] = {
    "X_u": ("1/s", "lon", _S),
    "X_w": ("1/s", "lon", _S),
    "X_q": ("ft/s", "lon", _S),
    "X_de": ("ft/s**2", "lon", _C),
    "Z_u": ("1/s", "lon", _S),
    "Z_w": ("1/s", "lon", _S),
    "Z_wdot": ("dimensionless", "lon", _S),
    "Z_q": ("ft/s", "lon", _S),
    "Z_de": ("ft/s**2", "lon", _C),
    "M_u": ("1/(ft*s)", "lon", _S),
    "M_w": ("1/(ft*s)", "lon", _S),
    "M_wdot": ("1/ft", "lon", _S),
    "M_q": ("1/s", "lon", _S),
    "M_de": ("1/s**2", "lon", _C),
    # acceleration derivatives CR-2144 tabulates but usually leaves blank (see linear_model)
    "X_udot": ("dimensionless", "lon", "optional"),
    "X_wdot": ("dimensionless", "lon", "optional"),
    "Z_udot": ("dimensionless", "lon", "optional"),
    "M_udot": ("1/ft", "lon", "optional"),
    "Y_v": ("1/s", "lat", _S),
    "Y_p": ("ft/s", "lat", _S),
    "Y_r": ("ft/s", "lat", _S),
    "Y_da": ("ft/s**2", "lat", _C),
    "Y_dr": ("ft/s**2", "lat", _C),
    "L_beta": ("1/s**2", "lat", _S),
    "L_p": ("1/s", "lat", _S),
    "L_r": ("1/s", "lat", _S),
    "L_da": ("1/s**2", "lat", _C),
    "L_dr": ("1/s**2", "lat", _C),
    "N_beta": ("1/s**2", "lat", _S),
    "N_p": ("1/s", "lat", _S),
    "N_r": ("1/s", "lat", _S),
    "N_da": ("1/s**2", "lat", _C),
    "N_dr": ("1/s**2", "lat", _C),
}

# Y_da, Y_dr may be given per V in 1/s (CR-2144's starred Y*_delta); converted with V.
_STARRED_SIDE_FORCE = ("Y_da", "Y_dr")

# ------------------------------------------------------------ quantity validators


Length = Annotated[float, _quantity("ft")]
PositiveLength = Annotated[float, _quantity("ft", positive=True)]
PositiveArea = Annotated[float, _quantity("ft**2", positive=True)]
PositiveSpeed = Annotated[float, _quantity("ft/s", positive=True)]
PositiveForce = Annotated[float, _quantity("lbf", positive=True)]
PositiveMass = Annotated[float, _quantity("slug", positive=True)]
PositivePressure = Annotated[float, _quantity("lbf/ft**2", positive=True)]
PositiveNumber = Annotated[float, _quantity("dimensionless", positive=True)]
Angle = Annotated[float, _quantity("deg", "rad")]
InertiaValue = Annotated[float, _quantity("slug*ft**2")]
PositiveInertia = Annotated[float, _quantity("slug*ft**2", positive=True)]


def _side_force_control(raw: Any) -> tuple[float, bool]:
    """Y_da/Y_dr: ft/s^2 per rad, or 1/s per rad (starred, per V). Returns (value, starred)."""
    token = BARE_NUMBERS.set(True)  # a derivative: the contract fixes the unit of a plain number
    try:
        return to_internal(raw, "ft/s**2"), False
    except UnitParseError:
        try:
            return to_internal(raw, "1/s"), True
        except UnitParseError:
            raise ValueError(
                f"{quote(raw)} must be ft/s^2 per rad, or 1/s per rad (CR-2144's starred Y*, per V)"
            ) from None
    finally:
        BARE_NUMBERS.reset(token)


def _check_side_force(raw: Any) -> Any:
    _side_force_control(raw)
    return raw


class _Strict(BaseModel):
    model_config = ConfigDict(extra="forbid", frozen=True, populate_by_name=True)


_SIDE_FORCE_SCHEMA = quantity_json_schema("ft/s**2", fixed_unit=True)
_SIDE_FORCE_SCHEMA["description"] += "; or 1/s per rad (CR-2144's starred Y*, per V)"
_SIDE_FORCE_INPUT = Annotated[Any, WithJsonSchema(_SIDE_FORCE_SCHEMA)] | None


def _derivative_model(name: str, spec: dict[str, tuple[str, str, str]], extra: dict[str, Any]):
    fields: dict[str, Any] = dict(extra)
    for key, (unit, _axis, _kind) in spec.items():
        if key in _STARRED_SIDE_FORCE and name == "Dimensional":
            # two accepted units; checked here, converted once V is known
            fields[key] = (
                Annotated[Any, BeforeValidator(_check_side_force, json_schema_input_type=_SIDE_FORCE_INPUT)],
                None,
            )
        else:
            # the contract fixes every derivative's unit: a plain number is always accepted
            fields[key] = (Annotated[float | None, _quantity(unit, fixed_unit=True)], None)
    return create_model(name, __base__=_Strict, **fields)


_AeroBase = _derivative_model("Aero", AERO_KEYS, {})
_DimensionalBase = _derivative_model(
    "Dimensional",
    DIMENSIONAL_KEYS,
    {"axes": (Literal["body", "stability"], ...), "primed": (bool | None, None)},
)


def _axis_keys(spec: dict[str, tuple[str, str, str]], axis: str, kind: str) -> list[str]:
    return [k for k, (_u, a, knd) in spec.items() if a == axis and knd == kind]


def _incomplete(values: dict[str, Any], spec: dict[str, tuple[str, str, str]]) -> tuple[str, str] | None:
    """(key, message) of the first gap in an axis that is given at all, else None."""
    for axis in ("lon", "lat"):
        given = [k for k, (_u, a, _k) in spec.items() if a == axis and values.get(k) is not None]
        if not given:
            continue
        for key in _axis_keys(spec, axis, _S):
            alt = key[:-2] + "_M" if key.endswith("_u") and key[:-2] + "_M" in spec else None
            if values.get(key) is None and not (alt and values.get(alt) is not None):
                hint = f" (or {alt})" if alt else ""
                name = "longitudinal" if axis == "lon" else "lateral-directional"
                return key, (
                    f"missing stability derivative{hint}: the {name} set is incomplete "
                    "(write 0 for a derivative the source leaves blank)"
                )
        for key in spec:
            alt = key[:-2] + "_M"
            if key.endswith("_u") and alt in spec and values.get(key) is not None and values.get(alt) is not None:
                return key, f"give either {key} or {alt}, not both"
    return None


class Aero(_AeroBase):  # type: ignore[misc, valid-type]
    """Non-dimensional derivatives, stability axes, per rad; rates per non-dimensional rate."""

    def has(self, axis: str) -> bool:
        return any(getattr(self, k) is not None for k, s in AERO_KEYS.items() if s[1] == axis)


class Dimensional(_DimensionalBase):  # type: ignore[misc, valid-type]
    """Dimensional derivatives as tabulated in NASA CR-2144 / CR-96008."""

    def has(self, axis: str) -> bool:
        return any(getattr(self, k) is not None for k, s in DIMENSIONAL_KEYS.items() if s[1] == axis)


class Geometry(_Strict):
    S: PositiveArea
    b: PositiveLength | None = None
    cbar: PositiveLength | None = None
    # the pilot station's distance ahead of the c.g. along the body x axis (ft, + forward):
    # the normal load factor the pilot feels is n_z + x_p q_dot / g (command_path.py)
    pilot_x: Length | None = None


class InertiaBlock(_Strict):
    axes: Literal["body", "stability"]
    Ixx: PositiveInertia
    Iyy: PositiveInertia
    Izz: PositiveInertia
    Ixz: InertiaValue = 0.0

    @model_validator(mode="after")
    def _physical(self) -> InertiaBlock:
        if self.Ixx * self.Izz <= self.Ixz * self.Ixz:
            raise ValueError(
                f"Ixx*Izz ({self.Ixx * self.Izz:.4g}) must exceed Ixz^2 ({self.Ixz * self.Ixz:.4g}): "
                "no rigid body has this inertia tensor"
            )
        return self


class Trim(_Strict):
    alpha: Angle
    gamma: Angle = 0.0

    @field_validator("alpha", "gamma")
    @classmethod
    def _range(cls, v: float) -> float:
        if abs(v) >= math.pi / 2:
            raise ValueError(f"{math.degrees(v):.4g} deg is outside (-90, 90) deg")
        return v

    @field_validator("alpha")
    @classmethod
    def _alpha(cls, v: float) -> float:
        # near 90 deg the stability axes turn through the body z axis: no small-perturbation
        # derivative set describes a trim there
        if abs(v) >= math.radians(plausibility.ALPHA_MAX_DEG):
            raise ValueError(
                f"{math.degrees(v):.4g} deg is not a trim angle of attack a linear model can describe "
                f"(|alpha| must be below {plausibility.ALPHA_MAX_DEG:g} deg)"
            )
        return v


class _SharedBlocks(_Strict):
    """Optional blocks given per condition or, for every condition, at aircraft level
    (a condition's own keys win, key by key: :func:`workbench.aircraft.blocks.merge`; but a
    condition's ``aeroelastic`` block replaces the aircraft's whole, a ``command`` axis
    entry the aircraft's path of that axis, and an ``uncertainty`` block's ``correlation`` the
    aircraft's correlation; its entries override the aircraft's by name)."""

    controls: Controls | None = None
    engines: list[Engine] | None = None
    engine_out: EngineOut | None = None
    speeds: Speeds | None = None
    limits: Limits | None = None
    sas: list[Loop] | None = None
    pilot: list[PilotLoop] | None = None  # pilot-in-the-loop analyses (aircraft/pilot.py), never augmentation
    command: Command | None = None
    aeroelastic: Aeroelastic | None = None  # the panel model (workbench.aircraft.aeroelastic)
    # uncertain inputs of `workbench uncertainty` (workbench.aircraft.uncertainty)
    uncertainty: Annotated[Uncertainty | None, block_validator(AERO_KEYS, DIMENSIONAL_KEYS)] = None


    @field_validator("sas")
    @classmethod
    def _cascades(cls, v: list[Loop] | None) -> list[Loop] | None:
        if v:
            check_targets(v)
            check_modes(v)  # the engage logic: every loop of the list is engaged at once
        return v

    @field_validator("pilot")
    @classmethod
    def _pilot_names(cls, v: list[PilotLoop] | None) -> list[PilotLoop] | None:
        check_names(v)
        return v


SHARED_BLOCKS = tuple(_SharedBlocks.model_fields)


class ConditionModel(_SharedBlocks):
    id: str
    # the words in the schema for an editor's completion; the validator below says "did you mean"
    phase: str = Field(json_schema_extra={"enum": list(PHASES)})
    description: str | None = None
    source: str | None = None
    altitude: Length
    speed: PositiveSpeed | None = None
    mach: PositiveNumber | None = None
    qbar: PositivePressure | None = None
    weight: PositiveForce | None = None
    mass: PositiveMass | None = None
    inertia: InertiaBlock | None = None
    trim: Trim
    required_level: Literal[1, 2, 3] = 1
    aero: Aero | None = None
    dimensional: Dimensional | None = None
    state_space: StateSpace | None = None
    nonlinear_roll: NonlinearRoll | None = None

    @field_validator("id")
    @classmethod
    def _id(cls, v: str) -> str:
        if not v.strip():
            raise ValueError("condition id must not be empty")
        return v

    @field_validator("phase")
    @classmethod
    def _phase(cls, v: str) -> str:
        if v not in PHASES:
            near = difflib.get_close_matches(v.upper(), PHASES, n=1, cutoff=0.5)
            hint = f" (did you mean {near[0]!r}?)" if near else ""
            raise ValueError(f"unknown MIL-F-8785C flight phase {v!r}{hint}; valid codes: {', '.join(PHASES)}")
        return v

    @field_validator("altitude")
    @classmethod
    def _altitude(cls, v: float) -> float:
        if not -5000.0 <= v <= 300000.0:
            raise ValueError(f"{v:.6g} ft is outside the atmosphere model (-5000 to 300000 ft)")
        return v

    @model_validator(mode="after")
    def _consistent(self) -> ConditionModel:
        if self.speed is None and self.mach is None:
            raise ValueError("missing required value: give 'speed' (true airspeed) or 'mach'")
        if (self.weight is None) == (self.mass is None):
            raise ValueError("give exactly one of 'weight' and 'mass'")
        given = [k for k in ("aero", "dimensional", "state_space") if getattr(self, k) is not None]
        if not given:
            raise ValueError(
                "the condition has no dynamics: give an 'aero', a 'dimensional' or a 'state_space' block"
            )
        if len(given) > 1:
            raise ValueError(f"give one of 'aero', 'dimensional' and 'state_space', not {' and '.join(given)}")
        if self.state_space is not None:
            return self
        block = self.aero if self.aero is not None else self.dimensional
        assert block is not None
        if not (block.has("lon") or block.has("lat")):
            raise ValueError("the derivative block is empty")
        needs_inertia = self.aero is not None or (
            self.dimensional is not None and self.dimensional.has("lat") and not self.dimensional.primed
        )
        if needs_inertia and self.inertia is None:
            raise ValueError("missing required value 'inertia' (needed to dimensionalise the derivatives)")
        return self

    @model_validator(mode="after")
    def _elastic_needs_aero(self) -> ConditionModel:
        # the elastic increments are added to non-dimensional derivatives (issue 17): a
        # dimensional set or a state space has nothing to add them to
        if self.aeroelastic is not None and self.aeroelastic.use == "elastic" and self.aero is None:
            given = "dimensional" if self.dimensional is not None else "state_space"
            raise KeyedValueError(
                "aeroelastic.use",
                f"'elastic' needs the condition's non-dimensional `aero` derivatives (the elastic increments are "
                f"added to them); this condition gives `{given}`: use 'rigid', or give the condition an `aero` set",
            )
        return self


#: the declaration that lets plain numbers of dimensional keys stand in their default units
DEFAULT_UNITS = ("us-customary",)


class AircraftModel(_SharedBlocks):
    default_units: Literal["us-customary"] | None = None
    id: str
    name: str
    class_: str = Field(alias="class", json_schema_extra={"enum": list(CLASSES)})
    basis: list[str] = Field(json_schema_extra={"items": {"enum": list(DOCUMENTS)}})
    source: str
    notes: str | None = None
    part23_category: Literal["normal", "utility", "acrobatic", "commuter"] | None = None
    geometry: Geometry
    conditions: list[ConditionModel] = Field(min_length=1)

    @field_validator("class_")
    @classmethod
    def _class(cls, v: str) -> str:
        if v not in CLASSES:
            near = difflib.get_close_matches(v.upper(), CLASSES, n=1)
            hint = f" (did you mean {near[0]!r}?)" if near else ""
            raise ValueError(f"unknown MIL-F-8785C class {v!r}{hint}; valid: {', '.join(CLASSES)}")
        return v

    @field_validator("basis")
    @classmethod
    def _basis(cls, v: list[str]) -> list[str]:
        for doc in v:
            if doc not in DOCUMENTS:
                near = difflib.get_close_matches(doc, DOCUMENTS, n=1)
                hint = f" (did you mean {near[0]!r}?)" if near else ""
                raise ValueError(f"unknown requirement document {doc!r}{hint}; known: {', '.join(DOCUMENTS)}")
        return v

    @model_validator(mode="after")
    def _unique(self) -> AircraftModel:
        seen: set[str] = set()
        for cond in self.conditions:
            if cond.id in seen:
                raise ValueError(f"duplicate condition id {cond.id!r}")
            seen.add(cond.id)
        for block in (self.engines, *(c.engines for c in self.conditions)):
            ids = [e.id for e in block or []]
            if len(ids) != len(set(ids)):
                raise ValueError("duplicate engine id")
        for loops in (self.sas, *(c.sas for c in self.conditions)):
            names = [lp.name for lp in loops or []]
            if len(names) != len(set(names)):
                raise ValueError("duplicate sas loop name")
        return self


# ------------------------------------------------------------- resolved objects


@dataclass(frozen=True)
class Inertia:
    """Moments and product of inertia (slug*ft^2) about a named set of axes."""

    axes: str
    Ixx: float
    Iyy: float
    Izz: float
    Ixz: float

    def rotated(self, alpha: float, to_axes: str) -> Inertia:
        """Rotate about y by ``alpha`` (body -> stability for positive alpha), or back."""
        if to_axes == self.axes:
            return self
        a = alpha if (self.axes, to_axes) == ("body", "stability") else -alpha
        c, s = math.cos(a), math.sin(a)
        ixx = self.Ixx * c * c + self.Izz * s * s - self.Ixz * 2 * s * c
        izz = self.Ixx * s * s + self.Izz * c * c + self.Ixz * 2 * s * c
        ixz = 0.5 * (self.Ixx - self.Izz) * 2 * s * c + self.Ixz * (c * c - s * s)
        return Inertia(to_axes, ixx, self.Iyy, izz, ixz)


@dataclass(frozen=True)
class FlightCondition:
    """One validated flight condition, every number in internal units."""

    id: str
    phase: str
    category: str
    altitude: float  # ft
    V: float  # true airspeed, ft/s
    mach: float
    qbar: float  # lbf/ft^2 (given, or ISA)
    rho: float  # slug/ft^3, consistent with qbar: 2*qbar/V^2
    mass: float  # slug
    weight: float  # lbf
    alpha0: float  # rad, trim angle of attack of the body x axis
    gamma0: float  # rad
    inertia: Inertia | None
    aero: dict[str, float] | None
    dimensional: dict[str, Any] | None
    description: str | None = None
    state_space: StateSpace | None = None
    nonlinear_roll: NonlinearRoll | None = None
    source: str | None = None
    required_level: int = 1  # MIL-F-8785C 3.1.10: 1 normally, 2 or 3 for failure states
    controls: Controls | None = None
    engines: tuple[Engine, ...] | None = None
    engine_out: EngineOut | None = None
    speeds: Speeds | None = None
    limits: Limits | None = None
    sas: tuple[Loop, ...] | None = None  # feedback loops closed around the airframe (sas.py)
    pilot: tuple[PilotLoop, ...] | None = None  # pilot loops, analysed only (dynamics/pilot.py)
    command: Command | None = None  # the pilot's command paths (command.py, dynamics/command_path.py)
    aeroelastic: PanelModel | None = None  # the panel model, internal units (aircraft/aeroelastic.py)
    uncertainty: Uncertainty | None = None  # the validated uncertainty block (aircraft/uncertainty.py)
    estimated: tuple[str, ...] = ()  # keys whose values carry `estimated:` provenance
    warnings: tuple[str, ...] = ()
    derivation: tuple[str, ...] = ()  # how derived derivatives were obtained (workbench.dynamics.nondimensional)

    @property
    def theta0(self) -> float:
        """Trim pitch attitude of the body x axis, rad."""
        return self.alpha0 + self.gamma0

    @property
    def has_longitudinal(self) -> bool:
        if self.state_space is not None:
            return self.state_space.has("lon")
        block = self.aero or self.dimensional or {}
        spec = AERO_KEYS if self.aero is not None else DIMENSIONAL_KEYS
        return any(block.get(k) is not None for k, s in spec.items() if s[1] == "lon")

    @property
    def has_lateral(self) -> bool:
        if self.state_space is not None:
            return self.state_space.has("lat")
        block = self.aero or self.dimensional or {}
        spec = AERO_KEYS if self.aero is not None else DIMENSIONAL_KEYS
        return any(block.get(k) is not None for k, s in spec.items() if s[1] == "lat")


@dataclass(frozen=True)
class Aircraft:
    id: str
    name: str
    klass: str
    basis: tuple[str, ...]
    source: str
    S: float
    b: float | None
    cbar: float | None
    conditions: tuple[FlightCondition, ...]
    path: str = ""
    sha256: str = ""
    notes: str | None = None
    provenance: dict[str, str] = field(default_factory=dict)
    part23_category: str | None = None
    pilot_x: float | None = None  # ft ahead of the c.g. (geometry.pilot_x)

    def condition(self, cid: str) -> FlightCondition:
        for c in self.conditions:
            if c.id == cid:
                return c
        raise InputError(
            f"no condition {cid!r}; this aircraft has {', '.join(c.id for c in self.conditions)}",
            file=self.path or self.id,
        )


# -------------------------------------------------------------------- the loader

#: largest aircraft file read (the embedded ones are below 20 kB, a JSBSim import below 200 kB)
MAX_FILE_BYTES = 2_000_000
#: deepest nesting of mappings and lists (the contract needs 7; pyyaml's composer recurses)
MAX_DEPTH = 64
#: most nodes the document may have with every alias expanded (the 747 file has about 1,500):
#: a "billion laughs" alias bomb is refused before anything walks it
MAX_EXPANDED_NODES = 100_000
#: longest scalar (a notes text); quantity strings are capped shorter by workbench.units
MAX_SCALAR = 20_000

_BAD_TEXT = re.compile("[\x00\ud800-\udfff]")


class _RefusedError(Exception):
    """The YAML text is unsafe or ambiguous to read (raised while composing or inspecting it)."""

    def __init__(self, message: str, mark: Any, path: tuple[Any, ...]) -> None:
        self.message, self.path = message, path
        self.line = mark.line + 1 if mark is not None else None


class _Loader(yaml.SafeLoader):
    """pyyaml's safe loader, refusing what makes a file dangerous or ambiguous to read: nesting
    deeper than :data:`MAX_DEPTH` (the composer recurses: 1,000 levels were a RecursionError),
    scalars longer than :data:`MAX_SCALAR`, NUL characters and lone surrogates (not text any
    output can encode). Aliases and duplicate keys are checked on the composed tree."""

    def __init__(self, stream: str) -> None:
        super().__init__(stream)
        self._path: list[Any] = []

    def compose_node(self, parent: Any, index: Any) -> Any:
        if len(self._path) >= MAX_DEPTH:
            mark = self.peek_event().start_mark
            raise _RefusedError(f"nested more than {MAX_DEPTH} levels deep", mark, tuple(self._path[1:]))
        if parent is None or index is None:
            part: Any = "…"  # the root, or a mapping key being composed
        else:
            part = index.value if isinstance(index, yaml.ScalarNode) else index
        self._path.append(part)
        try:
            return super().compose_node(parent, index)
        finally:
            self._path.pop()

    def compose_scalar_node(self, anchor: Any) -> Any:
        node = super().compose_scalar_node(anchor)
        where = tuple(self._path[1:])
        if len(node.value) > MAX_SCALAR:
            msg = f"a text of {len(node.value)} characters (at most {MAX_SCALAR})"
            raise _RefusedError(msg, node.start_mark, where)
        bad = _BAD_TEXT.search(node.value)
        if bad:
            what = "a NUL character" if bad.group() == "\x00" else f"a lone surrogate ({one_line(bad.group())})"
            raise _RefusedError(f"the text contains {what}, which is not valid Unicode text", node.start_mark, where)
        return node


def _inspect(root: yaml.Node) -> dict[tuple[Any, ...], int]:
    """Check the composed tree (alias expansion budget, cycles, duplicate keys) and map every
    key path to its 1-based line, for error messages."""
    lines: dict[tuple[Any, ...], int] = {}
    visited = 0
    on_path: set[int] = set()

    def walk(node: yaml.Node, path: tuple[Any, ...]) -> None:
        nonlocal visited
        visited += 1
        if visited > MAX_EXPANDED_NODES:
            raise _RefusedError(
                f"the aliases expand to more than {MAX_EXPANDED_NODES} values (an alias bomb?)", node.start_mark, path
            )
        if len(path) > 2 * MAX_DEPTH:
            raise _RefusedError(f"nested more than {2 * MAX_DEPTH} levels deep through aliases", node.start_mark, path)
        if id(node) in on_path:
            msg = "an alias refers to a value that contains it (a recursive structure)"
            raise _RefusedError(msg, node.start_mark, path)
        lines.setdefault(path, node.start_mark.line + 1)
        if isinstance(node, yaml.ScalarNode):
            return
        on_path.add(id(node))
        if isinstance(node, yaml.MappingNode):
            seen: dict[tuple[str, str], int] = {}
            for k, v in node.value:
                key = k.value if isinstance(k, yaml.ScalarNode) else str(k)
                if isinstance(k, yaml.ScalarNode) and k.tag != "tag:yaml.org,2002:merge":
                    first = seen.get((k.tag, k.value))
                    seen.setdefault((k.tag, k.value), k.start_mark.line + 1)
                    if first is not None:
                        raise _RefusedError(
                            f"duplicate key {quote(k.value)} (first on line {first}); a key may be given once",
                            k.start_mark,
                            path + (key,),
                        )
                lines[path + (key,)] = k.start_mark.line + 1
                walk(v, path + (key,))
        elif isinstance(node, yaml.SequenceNode):
            for i, v in enumerate(node.value):
                walk(v, path + (i,))
        on_path.discard(id(node))

    walk(root, ())
    return lines


def _where(path: tuple[Any, ...]) -> tuple[str | None, str | None]:
    """(condition, dotted key) of a key path, for messages."""
    condition = None
    if len(path) >= 2 and path[0] == "conditions" and isinstance(path[1], int):
        condition, path = f"#{path[1] + 1}", path[2:]
    key = ".".join(str(p) for p in path if p != "…")
    return condition, key or None


def _condition_id(root: yaml.Node, index: int) -> str | None:
    """The id written in condition ``index`` of a composed document, if it can be read."""
    if not isinstance(root, yaml.MappingNode):
        return None
    conds = next((v for k, v in root.value if isinstance(k, yaml.ScalarNode) and k.value == "conditions"), None)
    if isinstance(conds, yaml.MappingNode):  # wrapped with provenance: {value: [...], ...}
        conds = next((v for k, v in conds.value if isinstance(k, yaml.ScalarNode) and k.value == "value"), None)
    if not isinstance(conds, yaml.SequenceNode) or index >= len(conds.value):
        return None
    item = conds.value[index]
    if not isinstance(item, yaml.MappingNode):
        return None
    cid = next((v for k, v in item.value if isinstance(k, yaml.ScalarNode) and k.value == "id"), None)
    return cid.value if isinstance(cid, yaml.ScalarNode) else None


def _read_yaml(text: str, path: str) -> tuple[Any, dict[tuple[Any, ...], int]]:
    """The document and its key lines; :class:`InputError` for anything unreadable."""
    loader: _Loader | None = None
    root: yaml.Node | None = None
    try:
        loader = _Loader(text)  # the reader checks the characters here
        root = loader.get_single_node()
        if root is None:
            return None, {}
        lines = _inspect(root)
        return loader.construct_document(root), lines
    except _RefusedError as exc:
        condition, key = _where(exc.path)
        if condition is not None and root is not None:
            condition = _condition_id(root, exc.path[1]) or condition
        raise InputError(exc.message, file=path, condition=condition, key=key, line=exc.line) from None
    except yaml.reader.ReaderError as exc:
        at = text.count("\n", 0, exc.position) + 1
        char = one_line(chr(exc.character)) if isinstance(exc.character, int) else one_line(str(exc.character))
        raise InputError(f"YAML error: unacceptable character {char}", file=path, line=at) from None
    except yaml.MarkedYAMLError as exc:
        mark = exc.problem_mark or exc.context_mark
        line = mark.line + 1 if mark else None
        problem = exc.problem or exc.context or "invalid YAML"
        raise InputError(f"YAML syntax error: {problem}", file=path, line=line) from None
    except yaml.YAMLError as exc:
        raise InputError(f"YAML error: {exc}", file=path) from None
    except RecursionError:  # a guard behind MAX_DEPTH: the constructor recurses too
        raise InputError("the document is nested too deeply", file=path) from None
    finally:
        if loader is not None:
            loader.dispose()


_PROVENANCE_KEYS = {"published", "estimated"}


def _merged(data: dict[str, Any], blocks: list[str], cond: dict[str, Any]) -> dict[str, Any]:
    """A condition with the aircraft-level ``blocks`` merged in (its own keys win): key by
    key (:func:`blocks.merge`), but a ``command`` axis entry replaces the aircraft's whole, and
    a condition's ``aeroelastic`` block the aircraft's block whole (panels and matrices belong
    together: a merge key by key would pair one block's panels with the other's matrices), and
    an ``uncertainty`` block's ``correlation`` the aircraft's whole (its names and matrix belong
    together too); uncertainty entries merge by name."""
    out = merge({b: data[b] for b in blocks}, cond)
    if "command" in blocks and "command" in cond:
        out["command"] = merge_command(data["command"], cond["command"])
    if "aeroelastic" in cond:
        out["aeroelastic"] = cond["aeroelastic"]
    own, both = cond.get("uncertainty"), out.get("uncertainty")
    if "uncertainty" in blocks and isinstance(own, dict) and "correlation" in own and isinstance(both, dict):
        out["uncertainty"] = {**both, "correlation": own["correlation"]}  # names and matrix: one value
    return out


def _inherited(cond: dict[str, Any], path: tuple[Any, ...]) -> bool:
    """Whether the aircraft-level value at ``path`` survives :func:`blocks.merge` into a
    condition whose own data are ``cond`` (dicts merge key by key; anything else, a list
    such as ``engines`` included, replaces the aircraft's; a ``command`` axis entry replaces
    the aircraft's whole)."""
    if path[:1] == ("command",) and len(path) >= 2:
        own = cond.get("command")
        return not (isinstance(own, dict) and path[1] in own)
    if path[:1] == ("aeroelastic",):
        return "aeroelastic" not in cond
    node: Any = cond
    for key in path:
        if not isinstance(node, dict) or key not in node:
            return True
        node = node[key]
        if not isinstance(node, dict):
            return False
    return False


def _strip_provenance(data: Any, path: tuple[Any, ...], found: dict[tuple[Any, ...], str]) -> Any:
    """Replace ``{value: x, published|estimated: note}`` by ``x``, recording the note."""
    if isinstance(data, dict):
        keys = set(data)
        if "value" in keys and keys - {"value"} and keys - {"value"} <= _PROVENANCE_KEYS:
            kind = "estimated" if "estimated" in keys else "published"
            found[path] = f"{kind}: {data[kind]}"
            return data["value"]
        return {k: _strip_provenance(v, path + (k,), found) for k, v in data.items()}
    if isinstance(data, list):
        return [_strip_provenance(v, path + (i,), found) for i, v in enumerate(data)]
    return data


def _field_names(model: type[BaseModel]) -> list[str]:
    names = []
    for name, info in model.model_fields.items():
        names.append(info.alias or name)
    return names


def _model_at(loc: tuple[Any, ...]) -> type[BaseModel] | None:
    model: type[BaseModel] | None = AircraftModel
    for part in loc[:-1]:
        if isinstance(part, int) or model is None:
            continue
        info = model.model_fields.get(part) or next((f for f in model.model_fields.values() if f.alias == part), None)
        if info is None:
            return None
        ann = info.annotation
        candidates = [ann, *getattr(ann, "__args__", ())]
        model = next(
            (c for c in candidates if isinstance(c, type) and issubclass(c, BaseModel)),
            None,
        )
        if model is None:
            args = [a for c in candidates for a in getattr(c, "__args__", ())]
            model = next((a for a in args if isinstance(a, type) and issubclass(a, BaseModel)), None)
    return model


def _keyed(err: Any) -> KeyedValueError | None:
    """The :class:`KeyedValueError` behind a pydantic error, if a block raised one."""
    exc = (err.get("ctx") or {}).get("error")
    return exc if isinstance(exc, KeyedValueError) else None


def _describe(err: Any, data: dict[str, Any]) -> tuple[str | None, str, str]:
    """Return (condition id, dotted key, message) for one pydantic error (``data``: the
    document as validated, provenance wrappers removed)."""
    loc = tuple(p for p in err["loc"] if not (isinstance(p, str) and p.startswith("function-")))
    condition = None
    rest = loc
    if len(loc) >= 2 and loc[0] == "conditions" and isinstance(loc[1], int):
        conds = data.get("conditions")
        conds = conds if isinstance(conds, list) else []
        item = conds[loc[1]] if loc[1] < len(conds) else None
        cid = item.get("id") if isinstance(item, dict) else None
        condition = str(cid) if cid is not None else f"#{loc[1] + 1}"
        rest = loc[2:]
    key = ".".join(str(p) for p in rest)
    kind = err["type"]
    msg = str(err["msg"])
    if msg.startswith("Value error, "):
        msg = msg[len("Value error, ") :]
    keyed = _keyed(err)
    if keyed is not None:  # a block's own check names a key below the block
        key = f"{key}.{keyed.key}" if key else keyed.key
        msg = keyed.message
    if kind == "extra_forbidden":
        model = _model_at(loc)
        names = _field_names(model) if model else []
        near = difflib.get_close_matches(str(loc[-1]), names, n=1, cutoff=0.5)
        msg = "unknown key" + (f" (did you mean {near[0]!r}?)" if near else "")
    elif kind == "missing":
        msg = "missing required value"
    elif kind == "literal_error":
        msg = f"{msg}, got {quote(err.get('input'))}"
    elif kind in ("model_type", "dict_type"):
        msg = f"expected a mapping, got {type(err.get('input')).__name__}"
    elif kind == "list_type":
        msg = f"expected a list, got {type(err.get('input')).__name__}"
    elif kind in ("string_type", "bool_type", "float_type"):
        msg = f"{msg}, got {quote(err.get('input'))}"
    if rest and rest[-1] == "weight" and "expected a force" in msg:
        msg += "; weight is a force (lbf, N, kgf): for a mass in kg or slug write `mass:` instead"
    return condition, key, msg


class _ConditionError(Exception):
    """A condition's values contradict each other (raised while resolving it)."""

    def __init__(self, key: str, message: str) -> None:
        self.key, self.message = key, message


# Ratios a unit mistake produces between what a file says and what its other numbers imply,
# with the mistake named (for the consistency errors' advice)
_FT_PER_M = 1 / 0.3048
_UNIT_MISTAKES = (
    (_FT_PER_M**2, "a speed in m/s or an area in m^2 written as a plain number (read as ft/s, ft^2)"),
    (_FT_PER_M, "a speed in m/s written as a plain number (read as ft/s)"),
    (1.6878098571**2, "a speed in kt read as ft/s"),
    (4.4482216153, "a weight in N read as lbf"),
    (2.2046226218, "a mass in kg given as a weight in lbf"),
    (G0, "a mass in slug given as a weight in lbf, or the reverse"),
    (math.radians(1.0) ** -1, "an angle in rad read as deg, or the reverse"),
)


def _likely_mistake(ratio: float) -> str:
    for factor, what in _UNIT_MISTAKES:
        for r, sense in ((factor, ""), (1 / factor, "")):
            if abs(math.log(ratio / r)) < math.log(1.15):
                return f"likely {what}{sense}"
    return "check the weight, speed, altitude, S and their units"


def _compare(given: float, expected: float, what: str, against: str, unit: str, key: str, notes: list[str],
             warn_above: float) -> None:
    """Warn above ``warn_above``, refuse above 50 %, naming both numbers."""
    if not (math.isfinite(given) and math.isfinite(expected)) or expected == 0:
        return
    dev = abs(given - expected) / abs(expected)
    u = f" {unit}" if unit else ""
    if dev > 0.5:
        ratio = abs(expected / given) if given else math.inf
        advice = _likely_mistake(ratio) if math.isfinite(ratio) and ratio > 0 else "check the inputs"
        factor = max(abs(given / expected), abs(expected / given)) if given else math.inf
        apart = f"a factor {factor:.3g} apart" if factor >= 2 else f"{dev * 100:.0f} % apart"
        raise _ConditionError(
            key,
            f"given {what} {given:.4g}{u} contradicts {against} {expected:.4g}{u} "
            f"({apart}, more than 50 %): {advice}",
        )
    if dev > warn_above:
        notes.append(
            f"given {what} {given:.4g}{u} differs from {against} {expected:.4g} "
            f"by more than {warn_above * 100:g} %; the given value is used"
        )


def _atmosphere_and_speeds(c: ConditionModel, path: str) -> tuple[float, float, float, float, list[str]]:
    """Return (V, mach, qbar, rho) with the consistency warnings the condition deserves."""
    notes: list[str] = []
    atm = atmosphere.isa(c.altitude)
    if c.mach is not None and c.mach > plausibility.MACH_MAX:
        raise _ConditionError(
            "mach", f"Mach {c.mach:.4g} is beyond any aerodynamic flight (at most {plausibility.MACH_MAX:g})"
        )
    if c.speed is not None:
        V = c.speed
        mach = c.mach if c.mach is not None else V / atm.a
        if c.mach is not None:
            if abs(V / atm.a - c.mach) > 0.5 * c.mach:
                _compare(c.mach, V / atm.a, "mach", "speed/ISA speed of sound", "", "mach", notes, 0.02)
            elif abs(V / atm.a - c.mach) > 0.02 * c.mach:
                notes.append(
                    f"given mach {c.mach:.4g} differs from speed/ISA speed of sound {V / atm.a:.4g} "
                    "by more than 2 %; the speed is used for dynamics, the given Mach for Mach derivatives"
                )
    else:
        assert c.mach is not None
        mach = c.mach
        V = mach * atm.a
    if mach > plausibility.MACH_MAX:
        raise _ConditionError("speed", f"{V:.4g} ft/s is Mach {mach:.4g}, beyond any aerodynamic flight")
    qbar_isa = 0.5 * atm.rho * V * V
    if not qbar_isa > 1e-6:  # 1e-300 ft/s: nothing to fly on (and V*V underflows)
        raise _ConditionError(
            "speed", f"{V:.4g} ft/s gives a dynamic pressure of {qbar_isa:.3g} lbf/ft^2: no flight condition"
        )
    if c.qbar is not None:
        qbar = c.qbar
        _compare(qbar, qbar_isa, "qbar", "the ISA value", "lbf/ft^2", "qbar", notes, 0.02)
    else:
        qbar = qbar_isa
    rho = 2.0 * qbar / (V * V)
    return V, mach, qbar, rho, notes


def _resolve_condition(
    c: ConditionModel, estimated_paths: list[str], path: str, model: AircraftModel
) -> FlightCondition:
    V, mach, qbar, rho, notes = _atmosphere_and_speeds(c, path)
    if c.weight is not None:
        weight, mass = c.weight, c.weight / G0
    else:
        assert c.mass is not None
        mass, weight = c.mass, c.mass * G0
    inertia = None
    if c.inertia is not None:
        i = c.inertia
        inertia = Inertia(i.axes, i.Ixx, i.Iyy, i.Izz, i.Ixz)
    aero = None
    if c.aero is not None:
        aero = {k: v for k, v in c.aero.model_dump().items() if v is not None}
        if aero.get("CD") is not None and aero["CD"] < 0:
            # stability-axis drag opposes the velocity: a negative CD is a thrust, not a drag
            raise _ConditionError("aero.CD", f"{aero['CD']:.4g} is negative: stability-axis drag cannot be")
        if aero.get("CL") is not None:
            S = model.geometry.S
            cl_w = weight * math.cos(c.trim.gamma) / (qbar * S)
            _compare(aero["CL"], cl_w, "trim CL", "W cos(gamma)/(qbar S) =", "", "aero.CL", notes, 0.05)
    dim = None
    if c.dimensional is not None:
        dim = {k: v for k, v in c.dimensional.model_dump().items() if v is not None}
        for key in _STARRED_SIDE_FORCE:
            if key in dim:
                value, starred = _side_force_control(dim[key])
                dim[key] = value * V if starred else value
    unknown = c.uncertainty.unknown_names() if c.uncertainty is not None else []
    if unknown:
        raise _ConditionError(
            "uncertainty.correlation.names",
            f"{quote(unknown[0])} is not an input of the uncertainty block (the correlation names its entries)",
        )
    fc = FlightCondition(
        id=c.id,
        phase=c.phase,
        category=PHASES[c.phase],
        altitude=c.altitude,
        V=V,
        mach=mach,
        qbar=qbar,
        rho=rho,
        mass=mass,
        weight=weight,
        alpha0=c.trim.alpha,
        gamma0=c.trim.gamma,
        inertia=inertia,
        aero=aero,
        dimensional=dim,
        state_space=c.state_space,
        nonlinear_roll=c.nonlinear_roll,
        description=c.description,
        source=c.source,
        required_level=c.required_level,
        controls=c.controls,
        engines=tuple(c.engines) if c.engines is not None else None,
        engine_out=c.engine_out,
        speeds=c.speeds,
        limits=c.limits,
        sas=tuple(c.sas) if c.sas else None,
        pilot=tuple(c.pilot) if c.pilot else None,
        command=c.command,
        aeroelastic=c.aeroelastic.panel_model() if c.aeroelastic is not None else None,
        uncertainty=c.uncertainty,
        estimated=tuple(sorted(estimated_paths)),
    )
    g = model.geometry
    notes.extend(plausibility.condition_warnings(model.class_, g.S, g.b, g.cbar, fc))
    return replace(fc, warnings=tuple(notes))


def emit_warnings(ac: Aircraft, fc: FlightCondition) -> None:
    """Show a condition's input warnings (as :class:`InputWarning`) when it is analysed; the
    results and the report carry them too. Loading alone stays silent, so `workbench list`
    does not warn about conditions nobody analyses."""
    for note in fc.warnings:
        warnings.warn(f"{ac.path or ac.id}: condition {fc.id!r}: {note}", InputWarning, stacklevel=3)


def _post_validate(model: AircraftModel) -> list[_InvalidError]:
    """Checks that need more than one block: complete axes, geometry the aero sets need."""
    problems: list[_InvalidError] = []
    for i, c in enumerate(model.conditions):
        problems.extend(_block_checks(i, c.aero, c.dimensional, model.geometry))
    return problems


def _block_checks(i: int, aero: Aero | None, dimensional: Dimensional | None,
                  geometry: Geometry | None) -> list[_InvalidError]:
    """:func:`_post_validate`'s checks of condition ``i``'s derivative blocks (``geometry``
    None: not known to be valid, its check left out)."""
    problems: list[_InvalidError] = []
    for name, block, spec in (("aero", aero, AERO_KEYS), ("dimensional", dimensional, DIMENSIONAL_KEYS)):
        if block is None:
            continue
        gap = _incomplete(block.model_dump(), spec)
        if gap:
            problems.append(_InvalidError(i, ("conditions", i, name, gap[0]), f"{name}.{gap[0]}", gap[1]))
    d = dimensional
    if d is not None and d.has("lat") and d.primed is None:
        problems.append(
            _InvalidError(
                i,
                ("conditions", i, "dimensional"),
                "dimensional.primed",
                "missing required value with lateral derivatives: true when L', N' "
                "(inertia coupling eliminated) are given, false for plain L, N",
            )
        )
    if aero is not None and geometry is not None:
        for axis, key, what in (("lon", "cbar", "longitudinal"), ("lat", "b", "lateral")):
            if aero.has(axis) and getattr(geometry, key) is None:
                problems.append(
                    _InvalidError(
                        i,
                        ("geometry",),
                        f"geometry.{key}",
                        f"missing required value (the {what} aero set needs it)",
                    )
                )
    return problems


def _partial_checks(exc: ValidationError, data: dict[str, Any], path: str, lines: dict) -> list[InputError]:
    """When the file as a whole does not validate: :func:`_block_checks` of every derivative
    block (and the geometry) that validates on its own, so that ``workbench validate`` also
    lists the incomplete axes of a file with other problems."""
    bad = {tuple(e["loc"][:3]) for e in exc.errors()} | {tuple(e["loc"][:1]) for e in exc.errors()}
    conds = data.get("conditions")
    if not isinstance(conds, list):
        return []

    def alone(model: Any, raw: Any, where: tuple[Any, ...]) -> Any:
        if raw is None or where in bad or not isinstance(raw, dict):
            return None
        try:
            return model.model_validate(raw)
        except ValidationError:  # reported already, within the whole file's errors
            return None

    geometry = alone(Geometry, data.get("geometry"), ("geometry",))
    out: list[InputError] = []
    seen: set[str] = set()
    for i, c in enumerate(conds):
        if not isinstance(c, dict):
            continue
        aero = alone(Aero, c.get("aero"), ("conditions", i, "aero"))
        dimensional = alone(Dimensional, c.get("dimensional"), ("conditions", i, "dimensional"))
        for err in _block_checks(i, aero, dimensional, geometry):
            cid = c.get("id")
            problem = InputError(err.message, file=path, condition=str(cid) if cid is not None else f"#{i + 1}",
                                 key=err.key, line=_line(lines, err.loc))
            if str(problem) not in seen:  # the geometry's gap once, not once per condition
                seen.add(str(problem))
                out.append(problem)
    return out


class _InvalidError(Exception):
    def __init__(self, index: int, loc: tuple[Any, ...], key: str, message: str) -> None:
        self.index, self.loc, self.key, self.message = index, loc, key, message


def _line(lines: dict[tuple[Any, ...], int], loc: tuple[Any, ...]) -> int | None:
    return next((lines[loc[:n]] for n in range(len(loc), 0, -1) if loc[:n] in lines), None)


_MORE = "`workbench validate FILE` lists every problem"


def _with_more(first: InputError, count: int) -> InputError:
    more = count - 1
    if not more:
        return first
    msg = f"{first.message} (and {more} more problem{'s' if more > 1 else ''}: {_MORE})"
    return InputError(msg, file=first.file, condition=first.condition, key=first.key, line=first.line)


def _validation_problems(exc: ValidationError, data: dict[str, Any], path: str, lines: dict) -> list[InputError]:
    errors = exc.errors()
    # an unknown key usually explains a "missing" one (a typo): report it first
    errors.sort(key=lambda e: e["type"] != "extra_forbidden")
    out = []
    for err in errors:
        condition, key, msg = _describe(err, data)
        loc = tuple(p for p in err["loc"] if not (isinstance(p, str) and p.startswith("function-")))
        keyed = _keyed(err)
        if keyed is not None:  # the offending value inside the block, for its line
            loc = (*loc, *keyed.at)
        out.append(InputError(msg, file=path, condition=condition, key=key or None, line=_line(lines, loc)))
    return out


def _parse(text: str, path: str, stem: str | None, problems: list[InputError]) -> Aircraft | None:
    """Parse and validate; every problem found is appended to ``problems`` (None returned
    when there is any). As many problems as can be found independently are collected."""
    raw, lines = _read_yaml(text, path)
    if raw is None:
        problems.append(InputError("the file is empty", file=path))
        return None
    if not isinstance(raw, dict):
        problems.append(InputError(f"expected a mapping of keys at the top level, got {type(raw).__name__}", file=path))
        return None
    found: dict[tuple[Any, ...], str] = {}
    data = _strip_provenance(raw, (), found)
    raw_conds = data.get("conditions")
    # each condition's own data, before the merge (a malformed list is refused below)
    own = [c if isinstance(c, dict) else {} for c in raw_conds] if isinstance(raw_conds, list) else []
    declared = data.get("default_units")
    token = BARE_NUMBERS.set(declared in DEFAULT_UNITS)
    try:
        try:
            model = AircraftModel.model_validate(data)
        except ValidationError as exc:
            problems.extend(_validation_problems(exc, data, path, lines))
            problems.extend(_partial_checks(exc, data, path, lines))
            return None
        invalid = _post_validate(model)
        for err in invalid:
            cid = model.conditions[err.index].id
            problems.append(InputError(err.message, file=path, condition=cid, key=err.key, line=_line(lines, err.loc)))
        # blocks at aircraft level apply to every condition; a condition's own keys win
        blocks = [b for b in SHARED_BLOCKS if b in data]
        if blocks:
            merged = dict(data)
            merged["conditions"] = [
                _merged(data, blocks, c) if isinstance(c, dict) else c for c in data["conditions"]
            ]
            try:
                model = AircraftModel.model_validate(merged)
            except ValidationError as exc:
                problems.extend(_validation_problems(exc, merged, path, lines))
                return None
    finally:
        BARE_NUMBERS.reset(token)
    _stem_check(model, stem, path, lines, problems)
    if invalid:  # the merged blocks and the name were still checked, for every problem at once
        return None
    conditions = []
    for i, c in enumerate(model.conditions):
        est = [
            ".".join(map(str, p[2:]))
            for p, note in found.items()
            if p[:2] == ("conditions", i) and note.startswith("estimated")
        ]
        # estimates written at aircraft level in a shared block reach every condition that
        # does not give that key itself
        est += [
            ".".join(map(str, p))
            for p, note in found.items()
            if p[0] in SHARED_BLOCKS and note.startswith("estimated") and _inherited(own[i] if i < len(own) else {}, p)
        ]
        try:
            conditions.append(_resolve_condition(c, est, path, model))
        except _ConditionError as exc:
            loc = ("conditions", i, *exc.key.split("."))
            problems.append(InputError(exc.message, file=path, condition=c.id, key=exc.key, line=_line(lines, loc)))
    if problems:
        return None
    g = model.geometry
    return Aircraft(
        id=model.id,
        name=model.name,
        klass=model.class_,
        basis=tuple(model.basis),
        source=model.source,
        S=g.S,
        b=g.b,
        cbar=g.cbar,
        conditions=tuple(conditions),
        path=path,
        sha256=hashlib.sha256(text.encode("utf-8", "surrogatepass")).hexdigest(),
        notes=model.notes,
        part23_category=model.part23_category,
        pilot_x=g.pilot_x,
        provenance={".".join(map(str, p)): note for p, note in sorted(found.items(), key=lambda kv: str(kv[0]))},
    )


def _stem_check(model: AircraftModel, stem: str | None, path: str, lines: dict, problems: list[InputError]) -> None:
    if stem is not None and model.id != stem:
        problems.append(
            InputError(
                f"id {quote(model.id)} must equal the file name stem {quote(stem)}",
                file=path,
                key="id",
                line=lines.get(("id",)),
            )
        )


def parse_aircraft(text: str, path: str = "<string>", stem: str | None = None) -> Aircraft:
    """Parse and validate the YAML text of an aircraft file (the first problem is raised,
    saying how many more there are)."""
    problems: list[InputError] = []
    ac = _parse(text, path, stem, problems)
    if problems:
        raise _with_more(problems[0], len(problems))
    assert ac is not None
    return ac


def validate_text(
    text: str, path: str = "<string>", stem: str | None = None
) -> tuple[list[InputError], Aircraft | None]:
    """Every problem of an aircraft file's text (empty when it loads), and the aircraft when it does."""
    problems: list[InputError] = []
    try:
        ac = _parse(text, path, stem, problems)
    except InputError as exc:  # unreadable YAML: nothing further can be checked
        return [exc], None
    return problems, ac


def read_text(path: str | Path) -> str:
    """The text of an aircraft file: a regular file of at most :data:`MAX_FILE_BYTES`, UTF-8."""
    p = Path(path)
    try:
        # O_NONBLOCK: opening a FIFO must not wait for a writer; it is refused below
        fd = os.open(p, os.O_RDONLY | getattr(os, "O_NONBLOCK", 0))
    except FileNotFoundError:
        raise InputError("no such file", file=str(p)) from None
    except OSError as exc:
        raise InputError(f"cannot read the file ({exc.strerror})", file=str(p)) from None
    try:
        st = os.fstat(fd)
        if not stat.S_ISREG(st.st_mode):
            kind = (
                "a directory" if stat.S_ISDIR(st.st_mode)
                else "a FIFO" if stat.S_ISFIFO(st.st_mode)
                else "a device" if stat.S_ISCHR(st.st_mode) or stat.S_ISBLK(st.st_mode)
                else "a socket" if stat.S_ISSOCK(st.st_mode)
                else "not a regular file"
            )
            raise InputError(f"not a regular file ({kind}): an aircraft file must be a regular file", file=str(p))
        if st.st_size > MAX_FILE_BYTES:
            raise InputError(f"the file has {st.st_size} bytes; at most {MAX_FILE_BYTES} are read", file=str(p))
        with os.fdopen(os.dup(fd), "rb") as fh:
            raw_bytes = fh.read(MAX_FILE_BYTES + 1)
    except OSError as exc:
        raise InputError(f"cannot read the file ({exc.strerror})", file=str(p)) from None
    finally:
        os.close(fd)
    if len(raw_bytes) > MAX_FILE_BYTES:
        raise InputError(f"the file has more than {MAX_FILE_BYTES} bytes", file=str(p))
    try:
        return raw_bytes.decode("utf-8")
    except UnicodeDecodeError as exc:
        raise InputError(f"not UTF-8 text (byte {exc.start})", file=str(p)) from None


def load_aircraft(path: str | Path) -> Aircraft:
    """Load an aircraft file. Raises :class:`InputError` and nothing else."""
    p = Path(path)
    return parse_aircraft(read_text(p), path=str(p), stem=p.stem)
