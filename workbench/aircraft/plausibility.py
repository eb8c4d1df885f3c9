"""Ranges an aircraft's data must lie in: what is impossible is refused, what is implausible warned.

A file can be valid YAML with the right dimensions and still describe no airplane: an
aileron travel of 400 deg, an elevator feel of 1e-9 lbf/deg, an inertia of 1e-3 slug ft^2
make failing findings pass. The loader (:mod:`workbench.aircraft.loader`) refuses the physically
impossible (the checks that raise are stated where the key is validated: negative travel,
travel beyond 90 deg, a stall speed at or above the maximum speed, a negative drag
coefficient, a trim angle of attack near 90 deg, a Mach number no aircraft flies) and asks
this module for the *implausible*: values outside the ranges of :data:`RANGES` (and of
:data:`CLASS_WEIGHT` for the MIL-F-8785C class). Each gives a warning that the results and
the report carry beside the findings, so no finding rests silently on such a number.

The ranges are wide on purpose (every airplane from a light single to a 747, and the X-15):
a warning means "check this input", not "this aircraft is wrong". The README tabulates them.
"""

from __future__ import annotations

import math
from dataclasses import dataclass
from typing import Any

__all__ = [
    "ALPHA_MAX_DEG",
    "MACH_MAX",
    "RANGES",
    "CLASS_WEIGHT",
    "Range",
    "condition_warnings",
]

#: |trim alpha| at or above this is refused (the stability axes turn through the body z axis)
ALPHA_MAX_DEG = 80.0
#: a Mach number above this is refused: beyond orbital speed, no aerodynamic flight condition
MACH_MAX = 25.0

_KT = 1.6878098571  # ft/s per knot


@dataclass(frozen=True)
class Range:
    """A plausible interval [lo, hi] in the internal unit, shown in ``unit`` (``factor`` per internal unit)."""

    what: str
    lo: float
    hi: float
    unit: str
    factor: float = 1.0

    def check(self, value: float) -> str | None:
        if self.lo <= value <= self.hi:
            return None
        shown = value * self.factor
        return (
            f"{self.what} {shown:.4g} {self.unit} is outside the plausible range "
            f"{self.lo * self.factor:.4g} to {self.hi * self.factor:.4g} {self.unit}: check the input"
        )


_DEG = math.degrees(1.0)

#: plausible ranges, internal units (ft, slug, s, lbf, rad)
RANGES: dict[str, Range] = {
    "weight": Range("weight", 100.0, 2.0e6, "lbf"),
    "wing_loading": Range("wing loading W/S", 3.0, 250.0, "lbf/ft^2"),
    "S": Range("wing area S", 20.0, 10000.0, "ft^2"),
    "b": Range("span b", 5.0, 400.0, "ft"),
    "cbar": Range("mean chord cbar", 0.5, 100.0, "ft"),
    "speed": Range("true airspeed", 20.0, 10000.0, "ft/s"),
    "mach": Range("Mach number", 0.0, 8.0, ""),
    "qbar": Range("dynamic pressure", 0.5, 3000.0, "lbf/ft^2"),
    # radius of gyration sqrt(I/m) per span (per sqrt(S) without a span)
    "gyration": Range("radius of gyration per span", 0.03, 1.5, ""),
    "alpha": Range("trim angle of attack", -math.radians(20.0), math.radians(35.0), "deg", _DEG),
    "gamma": Range("flight-path angle", -math.radians(30.0), math.radians(30.0), "deg", _DEG),
    "CL": Range("trim lift coefficient CL", -0.5, 3.0, ""),
    "CD": Range("drag coefficient CD", 0.005, 1.0, ""),
    "CL_alpha": Range("lift-curve slope CL_alpha", 0.5, 10.0, "1/rad"),
    "travel": Range("control travel", math.radians(2.0), math.radians(45.0), "deg", _DEG),
    "feel": Range("control feel gradient", 0.05 * _DEG, 200.0 * _DEG, "lbf/deg", 1.0 / _DEG),
    "n_limit": Range("limit load factor n_limit", 1.5, 13.0, "g"),
    "thrust_to_weight": Range("total thrust / weight", 0.0, 5.0, ""),
    "power": Range("engine shaft power", 0.0, 100_000 * 550.0, "hp", 1 / 550.0),
    "stall_speed": Range("stall speed", 20.0, 600.0 * _KT, "kt", 1 / _KT),
}

#: MIL-F-8785C 1.3 classes by size: a weight far outside the class is a unit mistake or a
#: wrong class (lbf; Class I "small, light" is up to about 12,000 lb, Class III "large, heavy")
CLASS_WEIGHT: dict[str, tuple[float, float]] = {
    "I": (300.0, 45_000.0),
    "II-C": (3_000.0, 300_000.0),
    "II-L": (3_000.0, 300_000.0),
    "III": (20_000.0, 2.0e6),
    "IV": (2_000.0, 150_000.0),
}


def _travels(controls: Any) -> list[tuple[str, float]]:
    out = []
    for name in ("elevator", "aileron", "rudder"):
        surface = getattr(controls, name, None) if controls is not None else None
        if surface is None:
            continue
        for key in ("max", "max_up", "max_down"):
            v = getattr(surface, key)
            if v is not None:
                out.append((f"controls.{name}.{key}", v))
    return out


def condition_warnings(klass: str, S: float, b: float | None, cbar: float | None, fc: Any) -> list[str]:
    """Warnings for the implausible inputs of one resolved condition (``fc`` a FlightCondition)."""
    notes: list[str] = []

    def add(key: str, value: float | None, label: str | None = None) -> None:
        if value is None or not math.isfinite(value):
            return
        msg = RANGES[key].check(value)
        if msg:
            notes.append(f"{label}: {msg}" if label else msg)

    add("weight", fc.weight)
    lo, hi = CLASS_WEIGHT.get(klass, (0.0, math.inf))
    if not lo <= fc.weight <= hi:
        notes.append(
            f"weight {fc.weight:.4g} lbf is implausible for a Class {klass} airplane "
            f"({lo:.4g} to {hi:.4g} lbf): check the weight's unit and the class"
        )
    add("wing_loading", fc.weight / S)
    add("S", S)
    add("b", b)
    add("cbar", cbar)
    add("speed", fc.V)
    add("mach", fc.mach)
    add("qbar", fc.qbar)
    add("alpha", fc.alpha0)
    add("gamma", fc.gamma0)
    if fc.inertia is not None and fc.mass > 0:
        ref = b if b else math.sqrt(S)
        for axis in ("Ixx", "Iyy", "Izz"):
            k = math.sqrt(max(getattr(fc.inertia, axis), 0.0) / fc.mass)
            msg = RANGES["gyration"].check(k / ref)
            if msg:
                notes.append(f"inertia.{axis}: {msg} ({k:.4g} ft)")
    if fc.aero is not None:
        for key in ("CL", "CD", "CL_alpha"):
            add(key, fc.aero.get(key), f"aero.{key}")
    for key, v in _travels(fc.controls):
        add("travel", v, key)
    controls = fc.controls
    for name in ("elevator", "aileron", "rudder"):
        surface = getattr(controls, name, None) if controls is not None else None
        if surface is not None and surface.feel is not None:
            add("feel", surface.feel.force_per_deflection, f"controls.{name}.feel.force_per_deflection")
    if fc.limits is not None:
        add("n_limit", fc.limits.n_limit, "limits.n_limit")
    if fc.engines:
        total = sum(e.thrust_at(fc.V) for e in fc.engines)
        add("thrust_to_weight", total / fc.weight, "engines")
        for e in fc.engines:
            if e.power is not None:
                add("power", e.power, f"engines[{e.id}].power")
    if fc.speeds is not None:
        for key in ("Vs", "Vs1", "VSR"):
            add("stall_speed", getattr(fc.speeds, key), f"speeds.{key}")
    return notes
