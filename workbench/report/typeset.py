"""Numbers and units as a reader sees them in a report: ``s⁻²``, ``slug/ft³``, ``564,032``.

The results document keeps pint's plain spelling (``1/s^2``, ``slug*ft^2``,
``dimensionless``) because it is a machine contract; the reports and the console
summaries typeset it here, in one place, so every table writes a unit the same way.
"""

from __future__ import annotations

import math
import re
from typing import Any

__all__ = ["unit_text", "num_text", "quantity_text", "DIMENSIONLESS"]

#: how a dimensionless quantity's unit column reads
DIMENSIONLESS = "–"

_SUP = str.maketrans("0123456789-.", "⁰¹²³⁴⁵⁶⁷⁸⁹⁻·")
_FACTOR = re.compile(r"^\s*([A-Za-z_°]+)\s*(?:(?:\^|\*\*)\s*(-?\d+))?\s*$")


def _factors(text: str) -> list[tuple[str, int]] | None:
    out = []
    for part in text.split("*"):
        m = _FACTOR.match(part)
        if m is None:
            return None
        out.append((m.group(1), int(m.group(2) or 1)))
    return out


def _power(name: str, exp: int) -> str:
    return name if exp == 1 else name + str(exp).translate(_SUP)


def unit_text(unit: str | None) -> str:
    """A unit typeset for reading: ``1/s^2`` -> ``s⁻²``, ``slug/ft^3`` -> ``slug/ft³``,
    ``slug*ft^2`` -> ``slug·ft²``, ``dimensionless`` (or none) -> ``–``. A spelling it does
    not recognise is returned unchanged rather than guessed at."""
    if unit is None or unit.strip() in ("", "dimensionless", "1"):
        return DIMENSIONLESS
    u = unit.strip().replace("**", "^").replace(" ", "")
    num, slash, den = u.partition("/")
    den = den.strip()
    if den.startswith("(") and den.endswith(")"):
        den = den[1:-1]
    if "/" in den:
        return u
    top = _factors(num) if num.strip() not in ("1", "") else []
    bottom = _factors(den) if slash else []
    if top is None or bottom is None:
        return u
    if not top and bottom:  # 1/s^2 -> s⁻², 1/(ft*s) -> ft⁻¹·s⁻¹
        return "·".join(_power(n, -e) for n, e in bottom)
    text = "·".join(_power(n, e) for n, e in top)
    if bottom:
        below = "·".join(_power(n, e) for n, e in bottom)
        text += "/" + (f"({below})" if len(bottom) > 1 else below)
    return text


def num_text(x: Any, digits: int = 4) -> str:
    """A number for reading: ``digits`` significant figures; thousands grouped
    (``564,032``: whole numbers of 1,000 and above are not rounded away); powers of ten
    written out (``1.17×10⁻⁴``) instead of ``e`` notation; ∞ for an infinite value."""
    if x is None:
        return "–"
    if isinstance(x, bool):
        return "yes" if x else "no"
    if isinstance(x, str):
        if x in ("inf", "-inf"):  # the JSON spelling of an infinite number
            return "∞" if x == "inf" else "-∞"
        return x
    if not isinstance(x, (int, float)):
        return str(x)
    if isinstance(x, float) and math.isnan(x):
        return "–"
    if isinstance(x, float) and math.isinf(x):
        return "∞" if x > 0 else "-∞"
    if x == 0:
        return "0"
    ax = abs(x)
    if 1000 <= ax < 1e12:
        return f"{x:,.0f}"
    text = f"{x:.{digits}g}"
    if "e" in text:
        mant, exp = text.split("e")
        return f"{mant}×10{str(int(exp)).translate(_SUP)}"
    return text


def quantity_text(value: Any, unit: str | None, digits: int = 4) -> str:
    """``564,032 lbf``; a dimensionless value has no unit after it."""
    u = unit_text(unit)
    v = num_text(value, digits)
    return v if u == DIMENSIONLESS or v == "–" else f"{v} {u}"
