"""Units at the boundary: one pint registry, and the parsing of user quantities.

Everything inside the workbench is computed in one consistent system, US customary:
ft, slug, s, lbf, rad. A quantity in an input file is either a plain number in the
documented default unit of its key, or a string with a unit (``"16.7 m^2"``); this
module turns both into a float in the internal unit and says exactly what was wrong
when it cannot.
"""

from __future__ import annotations

import math
from typing import Any

import pint

__all__ = ["ureg", "Q_", "UnitParseError", "to_internal", "G0", "INTERNAL_UNITS"]

ureg: pint.UnitRegistry = pint.UnitRegistry()
# `g` in pint is the gram; a per-g gradient in this field is per unit load factor.
ureg.define("g_load = [load_factor] = g_n_load")
Q_ = ureg.Quantity

#: standard gravity in ft/s^2 (exact: 9.80665 m/s^2)
G0 = 9.80665 / 0.3048

#: the internal unit of every physical dimension the workbench uses, by key kind
INTERNAL_UNITS: dict[str, str] = {
    "length": "ft",
    "area": "ft**2",
    "speed": "ft/s",
    "force": "lbf",
    "mass": "slug",
    "inertia": "slug*ft**2",
    "angle": "rad",
    "pressure": "lbf/ft**2",
    "dimensionless": "dimensionless",
}


class UnitParseError(ValueError):
    """A value could not be read as a quantity of the expected dimension."""


#: no quantity of an aircraft file is this large in internal units (ft, slug, lbf, s)
MAX_MAGNITUDE = 1e15


def _finite(x: float, raw: Any) -> float:
    if not math.isfinite(x):
        raise UnitParseError(f"{raw!r} is not a finite number")
    if abs(x) > MAX_MAGNITUDE:
        raise UnitParseError(f"{raw!r} is out of range (magnitude above {MAX_MAGNITUDE:g})")
    return x


def to_internal(raw: Any, default_unit: str, internal_unit: str | None = None) -> float:
    """Return ``raw`` as a float in ``internal_unit`` (default: ``default_unit``).

    ``raw`` is a number (taken in ``default_unit``) or a string with a unit. A string
    without a unit is read in ``default_unit`` too. The dimension must match the
    default unit's; booleans and other types are refused.
    """
    target = internal_unit or default_unit
    if isinstance(raw, bool) or raw is None:
        raise UnitParseError(f"expected a number or a quantity string, got {raw!r}")
    if isinstance(raw, (int, float)):
        try:
            value = _finite(float(raw), raw)
        except OverflowError:
            raise UnitParseError(f"{raw!r} is out of range") from None
        return _finite(float(Q_(value, default_unit).to(target).magnitude), raw)
    if not isinstance(raw, str):
        raise UnitParseError(f"expected a number or a quantity string, got {type(raw).__name__}")
    text = raw.strip()
    if not text:
        raise UnitParseError("empty value")
    try:
        q: Any = ureg.Quantity(text)
    except Exception as exc:  # pint raises several unrelated types here
        raise UnitParseError(f"cannot parse {raw!r} as a quantity ({exc.__class__.__name__})") from None
    if not isinstance(q, pint.Quantity):  # a bare number parsed from a string
        q = Q_(float(q), default_unit)
    elif q.dimensionless and not Q_(1, default_unit).dimensionless and q.units == ureg.dimensionless:
        q = Q_(q.magnitude, default_unit)
    try:
        magnitude = q.to(target).magnitude
    except pint.DimensionalityError:
        expected = Q_(1, default_unit).dimensionality
        raise UnitParseError(
            f"{raw!r} has dimension {q.dimensionality}, expected {expected} (e.g. {default_unit})"
        ) from None
    if isinstance(magnitude, complex) or not isinstance(magnitude, (int, float)):
        raise UnitParseError(f"{raw!r} is not a real number")
    return _finite(float(magnitude), raw)
