"""The ``uncertainty:`` block of the aircraft file: which numbers of a condition are uncertain,
and how (the schema; ``workbench.uncertainty.inputs`` places the entries on a condition's
nominal values, samples them and applies them).

The block stands at aircraft level (for every condition) or in a condition, whose entries
override the aircraft's by name (an entry written ``null`` in a condition removes the
aircraft's entry of that name; a condition's ``correlation`` replaces the aircraft's whole)::

    uncertainty:
      aero.Cn_r: uniform(-20%, +20%)        # deviations of 20 % of |nominal| either side
      aero.Cl_beta: normal(0, 0.0005 1/deg)  # mean the nominal, sigma 0.0005 per deg
      weight: triangular(-2000 lbf, 0 lbf, +5000 lbf)
      inertia.Izz: =uniform(4.4e7 slug*ft^2, 4.8e7 slug*ft^2)   # '=': the values themselves
      correlation:
        names: [aero.Cn_r, aero.Cl_beta]
        matrix: [[1, 0.5], [0.5, 1]]

NAME is a key path of the condition: ``aero.<key>``, ``dimensional.<key>``,
``inertia.Ixx|Iyy|Izz|Ixz`` (the file's inertia axes), ``weight``, ``cg`` (shift of the
centre of gravity, fraction of cbar, aft positive, from the condition's), ``speed`` (true
airspeed), ``controls.<aileron|rudder|elevator>.<max|max_up|max_down>``,
``engines.<id or index>.thrust``.

DIST is ``uniform(LOW, HIGH)``, ``normal(MEAN, SIGMA)`` or ``triangular(LOW, MODE, HIGH)``.
The one rule for the arguments:

- without a prefix, every argument is a **deviation from the nominal**: LOW, MODE, HIGH and
  MEAN are added to the nominal value, SIGMA is the spread. ``uniform(-0.05, 0.05)`` is the
  nominal ± 0.05; ``normal(0, 0.0005 1/deg)`` is centred on the nominal;
- with an ``=`` prefix the location arguments are the **values themselves**:
  ``=uniform(4.4e7 slug*ft^2, 4.8e7 slug*ft^2)``, ``=normal(-0.30, 0.02)``;
- an argument written ``P%`` is P/100 × |nominal| (a deviation, or SIGMA): so the order of the
  arguments is the order of the values whatever the nominal's sign (``aero.Cn_r`` = -0.3:
  ``uniform(-20%, +10%)`` is -0.36 to -0.27). Percentages are deviations only: with ``=`` a
  location argument may not be one (SIGMA may);
- an argument without ``%`` is a quantity (pint): ``0.0005 1/deg`` converts to per rad; a plain
  number is in the quantity's unit (a derivative's contract unit always; a weight, speed,
  inertia, control travel or thrust as the file's ``default_units`` allow, like every other
  key: travel in deg, thrust in lbf).

This module checks the text (family, argument count, units, a spread not negative) and the
correlation matrix (square, symmetric, unit diagonal, positive definite: its Cholesky factor
exists); what needs the condition (the nominal, the order of the placed bounds, positivity)
is checked by ``workbench.uncertainty.inputs``. Problems raise
:class:`~workbench.aircraft.aeroelastic.KeyedValueError` naming the key below the block.
"""

from __future__ import annotations

import difflib
import math
import re
from collections.abc import Mapping
from dataclasses import dataclass
from typing import Annotated, Any, Literal

from pydantic import BaseModel, BeforeValidator, ConfigDict, WithJsonSchema

from workbench.aircraft.aeroelastic import KeyedValueError
from workbench.errors import quote
from workbench.units import UnitParseError, to_internal

__all__ = [
    "Entry", "Correlation", "Uncertainty", "QuantityUnit", "FAMILIES", "SPREAD", "quantity_unit", "read_distribution",
    "parse_entry",
    "parse_block", "block_validator", "cholesky", "MAX_DIST_TEXT", "MAX_CORRELATED",
]

#: the distributions and their arguments; the spread arguments (``sigma``) are never placed on the nominal
FAMILIES: dict[str, tuple[str, ...]] = {
    "uniform": ("low", "high"),
    "normal": ("mean", "sigma"),
    "triangular": ("low", "mode", "high"),
}
SPREAD = ("sigma",)

#: longest distribution text read (three quantities with units fit in far less)
MAX_DIST_TEXT = 300
#: most inputs one correlation matrix relates (its Cholesky factor is plain Python, k^3/6)
MAX_CORRELATED = 64

_INERTIA = ("Ixx", "Iyy", "Izz", "Ixz")
_SURFACES = ("aileron", "rudder", "elevator")
_TRAVEL = ("max", "max_up", "max_down")
_PERCENT = re.compile(r"^([+-]?(?:\d+\.?\d*|\.\d+)(?:[eE][+-]?\d+)?)\s*%$")
_DIST = re.compile(r"^(=)?\s*([A-Za-z_]+)\s*\((.*)\)$", re.DOTALL)


@dataclass(frozen=True)
class QuantityUnit:
    """How the arguments of an input are read: a plain number in ``default``, the result in
    ``internal``; ``fixed``: the contract fixes the unit of a plain number (a derivative);
    ``positive``: the quantity cannot be zero or negative (no support there)."""

    default: str
    internal: str
    fixed: bool
    positive: bool

    @property
    def display(self) -> str:
        return self.internal.replace("**", "^")


def _unknown(what: str, got: str, known: list[str]) -> ValueError:
    near = difflib.get_close_matches(got, known, n=1, cutoff=0.6)
    hint = f" (did you mean {near[0]!r}?)" if near else ""
    return ValueError(f"unknown {what} {quote(got)}{hint}")


_NAMES = (
    "aero.<key>, dimensional.<key>, inertia.Ixx|Iyy|Izz|Ixz, weight, cg, speed, "
    "controls.<surface>.max|max_up|max_down, engines.<id or index>.thrust"
)


def quantity_unit(
    name: str, aero_keys: Mapping[str, tuple[str, str, str]], dimensional_keys: Mapping[str, tuple[str, str, str]]
) -> QuantityUnit:
    """The unit of the uncertain input ``name`` (a key path, see the module docstring);
    ValueError for a name that is none of them."""
    simple = {
        "weight": QuantityUnit("lbf", "lbf", False, True),
        "speed": QuantityUnit("ft/s", "ft/s", False, True),
        "cg": QuantityUnit("dimensionless", "dimensionless", True, False),
    }
    if name in simple:
        return simple[name]
    head, _, rest = name.partition(".")
    if head == "aero" or head == "dimensional":
        keys = aero_keys if head == "aero" else dimensional_keys
        if rest not in keys:
            raise _unknown(f"{head} derivative", rest, list(keys))
        unit = keys[rest][0]
        return QuantityUnit(unit, unit, True, False)
    if head == "inertia":
        if rest not in _INERTIA:
            raise _unknown("inertia key", rest, list(_INERTIA))
        return QuantityUnit("slug*ft**2", "slug*ft**2", False, rest != "Ixz")
    if head == "controls":
        surface, _, field = rest.partition(".")
        if surface not in _SURFACES:
            raise _unknown("control surface", surface, list(_SURFACES))
        if field not in _TRAVEL:
            raise _unknown(f"travel key of controls.{surface}", field, list(_TRAVEL))
        return QuantityUnit("deg", "rad", False, True)
    if head == "engines":
        engine, _, field = rest.rpartition(".")
        if not engine or field != "thrust":
            raise ValueError(f"expected engines.<id or index>.thrust, got {quote(name)}")
        return QuantityUnit("lbf", "lbf", False, True)
    near = difflib.get_close_matches(name, ["weight", "speed", "cg"], n=1, cutoff=0.6)
    hint = f" (did you mean {near[0]!r}?)" if near else ""
    raise ValueError(f"unknown uncertain input {quote(name)}{hint}; inputs are {_NAMES}")


class _Strict(BaseModel):
    model_config = ConfigDict(extra="forbid", frozen=True)


class Entry(_Strict):
    """One uncertain input as written: its name, its text, and the text read (units resolved)."""

    name: str
    text: str
    family: Literal["uniform", "normal", "triangular"]
    values: bool  # '=' prefix: the location arguments are values, not deviations from the nominal
    args: tuple[tuple[float, bool], ...]  # (number, percent): internal units, or P of P % of |nominal|


def _argument(raw: str, role: str, unit: QuantityUnit, values: bool) -> tuple[float, bool]:
    text = raw.strip()
    if not text:
        raise ValueError(f"the {role} argument is empty")
    if _ZERO.match(text):  # zero is zero in every unit: `normal(0, 50 lbf)` needs no unit on the 0
        return 0.0, False
    m = _PERCENT.match(text)
    if m:
        if values and role not in SPREAD:
            raise ValueError(
                f"{role} {quote(text)}: with '=' the location arguments are values, not percentages "
                "(a percentage is a deviation from the nominal: drop the '=')"
            )
        p = float(m.group(1))
        if not math.isfinite(p) or abs(p) > 1e6:
            raise ValueError(f"{role} {quote(text)} is not a usable percentage")
        return p, True
    try:
        # a plain number goes in as a number: pint reads the string "2" as dimensionless, which
        # workbench.units would take in rad for an angle (deg by default here)
        raw_value: Any = float(text) if _NUMBER.match(text) else text
        return to_internal(raw_value, unit.default, unit.internal, fixed=unit.fixed), False
    except UnitParseError as exc:
        raise ValueError(f"{role}: {exc}") from None


_NUMBER = re.compile(r"^[+-]?(?:\d+\.?\d*|\.\d+)(?:[eE][+-]?\d+)?$")
_ZERO = re.compile(r"^[+-]?(?:0+\.?0*|\.0+)(?:[eE][+-]?\d+)?$")


def read_distribution(text: Any, unit: QuantityUnit) -> tuple[str, bool, tuple[tuple[float, bool], ...]]:
    """(family, values, args) of a distribution text (ValueError with the reason): ``values``
    for the ``=`` prefix, each argument (number, percent) in ``unit.internal`` or as a
    percentage. A plain number is in ``unit.default`` (following :data:`workbench.units.BARE_NUMBERS`
    unless ``unit.fixed``); a plain zero is zero in any unit."""
    example = "e.g. 'uniform(-20%, +20%)', 'normal(0, 5%)' or 'triangular(-1, 0, 2)'"
    if not isinstance(text, str):
        raise ValueError(f"expected a distribution ({example}), got {quote(text)}")
    if len(text) > MAX_DIST_TEXT:
        raise ValueError(f"a distribution of {len(text)} characters (at most {MAX_DIST_TEXT})")
    m = _DIST.match(text.strip())
    if not m:
        raise ValueError(f"cannot read {quote(text)} as a distribution ({example})")
    values, family, inside = m.group(1) is not None, m.group(2), m.group(3)
    if family not in FAMILIES:
        raise _unknown("distribution", family, list(FAMILIES))
    roles = FAMILIES[family]
    parts = inside.split(",")
    if len(parts) != len(roles):
        raise ValueError(
            f"{family} takes {len(roles)} arguments ({', '.join(r.upper() for r in roles)}), "
            f"got {len(parts)} in {quote(text)}"
        )
    args = tuple(_argument(p, role, unit, values) for p, role in zip(parts, roles))
    for (v, _pct), role, part in zip(args, roles, parts):
        if role in SPREAD and v < 0:
            raise ValueError(f"{role.upper()} must not be negative, got {quote(part.strip())}")
    return family, values, args


def parse_entry(
    name: str, text: Any, aero_keys: Mapping[str, tuple[str, str, str]],
    dimensional_keys: Mapping[str, tuple[str, str, str]],
) -> Entry:
    """``NAME: DIST`` read (ValueError with the reason; the caller names the key)."""
    family, values, args = read_distribution(text, quantity_unit(name, aero_keys, dimensional_keys))
    assert isinstance(text, str)
    return Entry(name=name, text=text.strip(), family=family, values=values, args=args)  # type: ignore[arg-type]


def cholesky(matrix: list[list[float]]) -> list[list[float]] | None:
    """The lower Cholesky factor of a symmetric matrix, or None when it is not positive definite
    (a pivot not above zero). Plain Python: the matrices are a few inputs across."""
    n = len(matrix)
    L = [[0.0] * n for _ in range(n)]
    for j in range(n):
        d = matrix[j][j] - sum(L[j][k] ** 2 for k in range(j))
        if not d > 0.0:
            return None
        L[j][j] = math.sqrt(d)
        for i in range(j + 1, n):
            L[i][j] = (matrix[i][j] - sum(L[i][k] * L[j][k] for k in range(j))) / L[j][j]
    return L


class Correlation(_Strict):
    """The correlation matrix of some inputs (a Gaussian copula): rows and columns in ``names`` order."""

    names: tuple[str, ...]
    matrix: tuple[tuple[float, ...], ...]


def _number(v: Any, where: str) -> float:
    if isinstance(v, bool) or not isinstance(v, (int, float)):
        raise KeyedValueError(where, f"expected a number, got {quote(v)}")
    x = float(v)
    if not math.isfinite(x):
        raise KeyedValueError(where, f"{quote(v)} is not a finite number")
    return x


def _correlation(raw: Any, aero_keys: Mapping, dimensional_keys: Mapping) -> Correlation:
    if not isinstance(raw, dict):
        raise KeyedValueError("correlation", f"expected a mapping with names and matrix, got {type(raw).__name__}")
    extra = sorted(str(k) for k in raw if k not in ("names", "matrix"))
    if extra:
        raise KeyedValueError(f"correlation.{extra[0]}", "unknown key (a correlation has names and matrix)")
    for key in ("names", "matrix"):
        if key not in raw:
            raise KeyedValueError(f"correlation.{key}", "missing required value")
    names = raw["names"]
    if not isinstance(names, list) or not all(isinstance(n, str) for n in names):
        raise KeyedValueError("correlation.names", "expected a list of input names")
    if len(names) < 2:
        raise KeyedValueError("correlation.names", "a correlation needs two inputs or more")
    if len(names) > MAX_CORRELATED:
        raise KeyedValueError(
            "correlation.names", f"{len(names)} inputs (a correlation relates at most {MAX_CORRELATED})"
        )
    for i, n in enumerate(names):
        try:
            quantity_unit(n, aero_keys, dimensional_keys)
        except ValueError as exc:
            raise KeyedValueError("correlation.names", str(exc), at=("correlation", "names", i)) from None
        if names.index(n) != i:
            raise KeyedValueError("correlation.names", f"{quote(n)} is named twice", at=("correlation", "names", i))
    k = len(names)
    rows = raw["matrix"]
    if not isinstance(rows, list) or len(rows) != k or not all(isinstance(r, list) and len(r) == k for r in rows):
        raise KeyedValueError("correlation.matrix", f"expected {k} rows of {k} numbers (one per name)")
    m = [[_number(v, "correlation.matrix") for v in r] for r in rows]
    for i in range(k):
        if m[i][i] != 1.0:
            raise KeyedValueError(
                "correlation.matrix", f"the diagonal must be 1 (row {i + 1} has {m[i][i]:g})",
                at=("correlation", "matrix", i),
            )
        for j in range(i):
            if m[i][j] != m[j][i]:
                raise KeyedValueError(
                    "correlation.matrix",
                    f"not symmetric: row {i + 1}, column {j + 1} is {m[i][j]:g} but row {j + 1}, column {i + 1} "
                    f"is {m[j][i]:g}",
                    at=("correlation", "matrix", i),
                )
            if not -1.0 <= m[i][j] <= 1.0:
                raise KeyedValueError(
                    "correlation.matrix",
                    f"a correlation lies in [-1, 1] (row {i + 1}, column {j + 1} is {m[i][j]:g})",
                    at=("correlation", "matrix", i),
                )
    if cholesky(m) is None:
        raise KeyedValueError(
            "correlation.matrix",
            "not positive definite: no set of inputs has these correlations together (a correlation of +-1 "
            "means one input: vary it alone), so the Gaussian copula has no Cholesky factor",
        )
    return Correlation(names=tuple(names), matrix=tuple(tuple(r) for r in m))


class Uncertainty(_Strict):
    """A validated ``uncertainty:`` block: the entries in the file's order, the correlation if given."""

    entries: tuple[Entry, ...]
    correlation: Correlation | None = None

    def unknown_names(self) -> list[str]:
        """Names of the correlation that no entry of the block has (checked once blocks are merged)."""
        have = {e.name for e in self.entries}
        return [n for n in (self.correlation.names if self.correlation else ()) if n not in have]


def parse_block(
    raw: Any, aero_keys: Mapping[str, tuple[str, str, str]], dimensional_keys: Mapping[str, tuple[str, str, str]]
) -> Uncertainty | None:
    """The block ``raw`` (a mapping NAME: DIST, optional ``correlation``) read; KeyedValueError
    naming the key below the block."""
    if raw is None or isinstance(raw, Uncertainty):
        return raw
    if not isinstance(raw, dict):
        raise ValueError(f"expected a mapping of NAME: DIST, got {type(raw).__name__}")
    entries = []
    for name, text in raw.items():
        if name == "correlation" or text is None:  # null: a condition removes the aircraft's entry
            continue
        key = str(name)
        try:
            entries.append(parse_entry(key, text, aero_keys, dimensional_keys))
        except ValueError as exc:
            raise KeyedValueError(key, str(exc), at=(name,)) from None
    corr = raw.get("correlation")
    return Uncertainty(
        entries=tuple(entries),
        correlation=_correlation(corr, aero_keys, dimensional_keys) if corr is not None else None,
    )


def block_validator(
    aero_keys: Mapping[str, tuple[str, str, str]], dimensional_keys: Mapping[str, tuple[str, str, str]]
) -> Any:
    """The pydantic validator of the block (the loader passes its derivative tables: this module
    cannot import the loader, which imports it)."""

    def parse(raw: Any) -> Uncertainty | None:
        return parse_block(raw, aero_keys, dimensional_keys)

    return BeforeValidator(parse, json_schema_input_type=Annotated[Any, WithJsonSchema(BLOCK_JSON_SCHEMA)])


#: the JSON Schema of the block as written (NAME: DIST, ``correlation``); the names and the
#: arguments are this module's to check (the schema gives their shape)
BLOCK_JSON_SCHEMA: dict[str, Any] = {
    "type": "object",
    "description": "uncertain inputs: NAME (aero.<key>, dimensional.<key>, inertia.<I>, weight, cg, speed, "
    "controls.<surface>.<travel>, engines.<id>.thrust): DIST, uniform(LOW, HIGH), normal(MEAN, SIGMA) or "
    "triangular(LOW, MODE, HIGH), '=' prefix for values instead of deviations; null removes an aircraft entry",
    "properties": {
        "correlation": {
            "type": "object",
            "properties": {
                "names": {"type": "array", "items": {"type": "string"}, "minItems": 2},
                "matrix": {"type": "array", "items": {"type": "array", "items": {"type": "number"}}},
            },
            "required": ["names", "matrix"],
            "additionalProperties": False,
        },
    },
    "additionalProperties": {
        "anyOf": [
            {"type": "string", "pattern": r"^\s*=?\s*(uniform|normal|triangular)\s*\(.*\)\s*$"},
            {"type": "null"},
        ],
    },
}

