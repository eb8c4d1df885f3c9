"""Vectorised evaluation of catalogue records over sweep points.

The same rules as :mod:`workbench.evaluate` (first matching case, Levels checked in order,
margins normalised by max(|limit|, scale), not-evaluated / not-applicable with reasons), with every
per-point quantity an array. Limits come from the catalogue records; formulas are
evaluated by :class:`VectorFormula`, a small evaluator of the formula grammar the
catalogue validates (arithmetic, comparisons, conditional expressions and the functions
``min max abs sqrt log exp``) over numpy arrays — an AST walk, never ``eval``. A point
where a formula would raise (division by zero, the square root of a negative number) is
not evaluated, as in the scalar path.
"""

from __future__ import annotations

import ast
import math
import operator
from collections.abc import Callable
from dataclasses import dataclass
from typing import Any

import numpy as np

from .catalogue import Case, Condition, Record, formula_names, unit_factor
from .evaluate import _NEEDS, MARGIN_SCALES, _class_match, _needed, allowed_values
from .metric_values import MetricArray
from .metrics import DECLARED

__all__ = ["VectorFormula", "PointContext", "RecordArrays", "evaluate_record_arrays", "STATUS_CODES"]

STATUS_CODES = ("pass", "fail", "not-evaluated", "not-applicable")
PASS, FAIL, NE, NA = 0, 1, 2, 3
WORSE = 4  # level code of "worse than Level 3" (level null)


class _FormulaError(Exception):
    pass


_BIN: dict[type, Callable[[Any, Any], Any]] = {
    ast.Add: operator.add,
    ast.Sub: operator.sub,
    ast.Mult: operator.mul,
    ast.Pow: np.power,
}
_CMP: dict[type, Callable[[Any, Any], Any]] = {
    ast.Lt: operator.lt,
    ast.LtE: operator.le,
    ast.Gt: operator.gt,
    ast.GtE: operator.ge,
    ast.Eq: operator.eq,
    ast.NotEq: operator.ne,
}


class VectorFormula:
    """Evaluate a catalogue formula over arrays of points; ``bad`` marks points where the
    scalar evaluation would raise."""

    def __init__(self, names: dict[str, Any], n: int) -> None:
        self.names = names
        self.n = n
        self.bad = np.zeros(n, dtype=bool)

    def __call__(self, expr: str) -> Any:
        formula_names(expr)  # the catalogue's own grammar check
        with np.errstate(all="ignore"):
            return self._eval(ast.parse(expr, mode="eval").body)

    def _flag(self, mask: Any) -> None:
        self.bad |= np.broadcast_to(np.asarray(mask, dtype=bool), (self.n,))

    def _eval(self, node: ast.AST) -> Any:
        method = getattr(self, "_" + type(node).__name__, None)
        if method is None:
            raise _FormulaError(f"unsupported syntax {type(node).__name__}")
        return method(node)

    def _Constant(self, node: ast.Constant) -> Any:
        return node.value

    def _Name(self, node: ast.Name) -> Any:
        if node.id not in self.names:
            raise _FormulaError(f"unknown name {node.id!r}")
        return self.names[node.id]

    def _Attribute(self, node: ast.Attribute) -> Any:
        assert isinstance(node.value, ast.Name)
        key = f"{node.value.id}.{node.attr}"
        if key not in self.names:
            raise _FormulaError(f"unknown name {key!r}")
        return self.names[key]

    def _BinOp(self, node: ast.BinOp) -> Any:
        a, b = self._eval(node.left), self._eval(node.right)
        if isinstance(node.op, ast.Div):
            self._flag(np.equal(b, 0))
            return np.divide(a, np.where(np.equal(b, 0), 1.0, b))
        op = _BIN.get(type(node.op))
        if op is None:
            raise _FormulaError(f"unsupported operator {type(node.op).__name__}")
        out = op(a, b)
        if isinstance(node.op, ast.Pow):
            self._flag(~np.isfinite(out) & np.isfinite(a) & np.isfinite(b))  # OverflowError
        return out

    def _UnaryOp(self, node: ast.UnaryOp) -> Any:
        v = self._eval(node.operand)
        if isinstance(node.op, ast.USub):
            return -v
        if isinstance(node.op, ast.UAdd):
            return v
        if isinstance(node.op, ast.Not):
            return np.logical_not(v)
        raise _FormulaError("unsupported unary operator")

    def _Compare(self, node: ast.Compare) -> Any:
        left = self._eval(node.left)
        result: Any = True
        for op, comp in zip(node.ops, node.comparators):
            right = self._eval(comp)
            fn = _CMP.get(type(op))
            if fn is None:
                raise _FormulaError("unsupported comparison")
            result = np.logical_and(result, fn(left, right))
            left = right
        return result

    def _BoolOp(self, node: ast.BoolOp) -> Any:
        values = [self._eval(v) for v in node.values]
        fn = np.logical_and if isinstance(node.op, ast.And) else np.logical_or
        out = values[0]
        for v in values[1:]:
            out = fn(out, v)
        return out

    def _IfExp(self, node: ast.IfExp) -> Any:
        test = self._eval(node.test)
        if np.ndim(test) == 0:
            return self._eval(node.body if bool(test) else node.orelse)
        saved = self.bad.copy()
        self.bad[:] = False
        a = self._eval(node.body)
        bad_a = self.bad.copy()
        self.bad[:] = False
        b = self._eval(node.orelse)
        self.bad = saved | np.where(test, bad_a, self.bad)
        return np.where(test, a, b)

    def _Call(self, node: ast.Call) -> Any:
        assert isinstance(node.func, ast.Name)
        args = [self._eval(a) for a in node.args]
        name = node.func.id
        if name in ("min", "max"):
            if len(args) < 2:
                raise _FormulaError(f"{name}() of one argument")
            fn = np.minimum if name == "min" else np.maximum
            out = args[0]
            for a in args[1:]:
                out = fn(out, a)
            return out
        (x,) = args
        if name == "abs":
            return np.abs(x)
        if name == "sqrt":
            self._flag(np.less(x, 0))
            return np.sqrt(np.maximum(x, 0))
        if name == "log":
            self._flag(np.less_equal(x, 0))
            return np.log(np.where(np.less_equal(x, 0), 1.0, x))
        if name == "exp":
            out = np.exp(x)
            self._flag(np.isinf(out) & np.isfinite(x))
            return out
        raise _FormulaError(f"unknown function {name!r}")


@dataclass(frozen=True)
class PointContext:
    """What a record may depend on, for a block of sweep points (``Context`` over arrays)."""

    aircraft_class: str
    category: str
    phase: str
    metrics: dict[str, MetricArray]
    altitude: np.ndarray
    weight: np.ndarray
    speed_range: np.ndarray  # "VL" | "L" | "M" | "H", or "" where the speeds needed are missing
    modes: dict[str, np.ndarray]  # mode name -> present (bool)
    axes: frozenset[str]
    required_level: int = 1
    controller: str | None = None
    engines: int | None = None
    n_L: float | None = None
    part23_category: str | None = None
    propulsion: str | None = None

    @property
    def n(self) -> int:
        return int(self.altitude.size)


@dataclass
class RecordArrays:
    """Per point: status code, level code (1-3, WORSE, 0 = none), margin, value, case, reason."""

    status: np.ndarray
    level: np.ndarray
    margin: np.ndarray
    value: np.ndarray
    case: np.ndarray  # index of the case used (-1 none)
    reason: np.ndarray  # index into ``reasons`` (-1 none)
    reasons: list[str]

    @classmethod
    def empty(cls, n: int) -> RecordArrays:
        return cls(
            np.full(n, -1, dtype=np.int8),
            np.zeros(n, dtype=np.int8),
            np.full(n, np.nan),
            np.full(n, np.nan),
            np.full(n, -1, dtype=np.int16),
            np.full(n, -1, dtype=np.int32),
            [],
        )

    def set(self, mask: np.ndarray, status: int, reason: str | None = None) -> None:
        mask = mask & (self.status < 0)
        if not mask.any():
            return
        self.status[mask] = status
        if reason is not None:
            if reason not in self.reasons:
                self.reasons.append(reason)
            self.reason[mask] = self.reasons.index(reason)


_LON_MODES = ("short_period", "phugoid", "third_oscillatory", "pitch_subsidence", "speed_subsidence")


def _bounds_outcome(a: Any, ctx: PointContext, todo: np.ndarray, out: list) -> np.ndarray:
    """Altitude and weight bounds of ``a`` (the scalar path's order): returns the points still open."""
    for name, unit in (("altitude", "ft"), ("weight", "lbf")):
        bounds = [(getattr(a, f"{name}_{k}"), k) for k in ("min", "max", "above", "below")]
        v = getattr(ctx, name)
        for lim, kind in ((float(x), k) for x, k in bounds if x is not None):
            inside = {"min": v >= lim, "max": v <= lim, "above": v > lim, "below": v < lim}[kind]
            word = {"min": "from", "max": "up to", "above": "above", "below": "below"}[kind]
            miss = todo & ~inside
            if miss.any():
                out.append((miss, NA, f"applies {word} {name} {lim:g} {unit}; this condition is outside"))
            todo = todo & inside
    return todo


def _applies(a: Any, ctx: PointContext, todo: np.ndarray) -> list[tuple[np.ndarray, int, str]]:
    """(mask, NA or NE, reason) of the points of ``todo`` that ``a`` does not admit, in the
    order of ``evaluate._applies``; the rest are admitted."""
    out: list[tuple[np.ndarray, int, str]] = []
    scalar = [
        (a.classes is not None and not any(_class_match(t, ctx.aircraft_class) for t in a.classes), "classes"),
        (a.categories is not None and ctx.category not in a.categories, "categories"),
        (a.phases is not None and ctx.phase not in a.phases, "phases"),
        (a.not_phases is not None and ctx.phase in a.not_phases, "not_phases"),
    ]
    for failed, key in scalar:
        if failed:
            return [(todo, NA, f"applies to other {key.replace('_', ' ')}")]
    todo = _bounds_outcome(a, ctx, todo, out)
    for name, allowed in allowed_values(a):
        if allowed is None:
            continue
        v = getattr(ctx, name)
        if name == "speed_range":
            none = todo & (v == "")
            out.append((none, NE, f"needs {_NEEDS[name]}"))
            bad = todo & ~none & ~np.isin(v, allowed)
            out.append((bad, NA, f"applies to speed range {', '.join(allowed)}"))
            todo = todo & ~none & ~bad
        elif v is None:
            return [*out, (todo, NE, f"needs {_NEEDS[name]}")]
        elif v not in allowed:
            return [*out, (todo, NA, f"applies to {name.replace('_', ' ')} {', '.join(allowed)}; this is {v}")]
    if a.engines_min is not None:
        if ctx.engines is None:
            return [*out, (todo, NE, f"needs {_NEEDS['engines']}")]
        if ctx.engines < a.engines_min:
            return [*out, (todo, NA, f"applies to airplanes with {a.engines_min} or more engines")]
    if a.requires_mode is not None:
        present = ctx.modes.get(a.requires_mode, np.zeros(ctx.n, dtype=bool))
        axis = "longitudinal" if a.requires_mode in _LON_MODES else "lateral"
        absent = todo & ~present
        if axis not in ctx.axes:
            out.append((absent, NE, f"needs the {axis} model (the condition gives no {axis} derivatives)"))
        else:
            out.append((absent, NA, f"no {a.requires_mode.replace('_', ' ')} mode at this condition"))
    return out


def _names(ctx: PointContext, idx: np.ndarray) -> dict[str, Any]:
    names: dict[str, Any] = {k: m.value[idx] for k, m in ctx.metrics.items()}
    names.update(altitude=ctx.altitude[idx], weight=ctx.weight[idx], inf=math.inf)
    names.update(aircraft_class=ctx.aircraft_class, category=ctx.category, phase=ctx.phase)
    if ctx.n_L is not None:
        names["n_L"] = ctx.n_L
    return names


def _limit(ev: VectorFormula, lim: float | str | None, factor: float, n: int) -> np.ndarray | None:
    if lim is None:
        return None
    value = lim if isinstance(lim, float) else ev(lim)
    out = np.broadcast_to(np.asarray(value, dtype=float) * factor, (n,))
    ev._flag(np.isnan(out))  # a NaN limit grades nothing: not evaluated, as in the scalar path
    return out


def _check(cond: Condition, ev: VectorFormula, value: np.ndarray) -> tuple[np.ndarray, np.ndarray]:
    """(satisfied, margin) of one limit at every point (margin NaN where none)."""
    n = value.size
    factor = unit_factor(cond.unit, cond.metric)
    lo, hi = _limit(ev, cond.min, factor, n), _limit(ev, cond.max, factor, n)
    ok = np.ones(n, dtype=bool)
    if lo is not None:
        ok &= value > lo if cond.strict else value >= lo
    if hi is not None:
        ok &= value < hi if cond.strict else value <= hi
    margin = np.full(n, np.nan)
    for lim, sign in ((lo, 1.0), (hi, -1.0)):
        if lim is None:
            continue
        # evaluate.margin_norm and signed_distance, point by point
        norm = np.maximum(np.abs(lim), max((cond.scale or 0.0) * factor, MARGIN_SCALES.get(cond.metric, 0.0)))
        norm = np.where(norm > 0, norm, factor)
        with np.errstate(all="ignore"):
            dist = sign * (value - lim)  # NaN where both are infinite: no distance
            m = np.where(np.isinf(dist), dist, dist / norm)
        margin = np.fmin(margin, m)
    return ok, margin


def _headline(rec: Record, case: Case) -> str | None:
    used = [c.metric for conds in case.levels.values() for c in conds]
    first = rec.metrics[0] if rec.metrics else None
    return next((n for n in rec.metrics if n in used), used[0] if used else first)


def _grade(rec: Record, grading: str, case: Case, ctx: PointContext, idx: np.ndarray, out: RecordArrays) -> None:
    """Levels (or pass/fail) of the points ``idx``, all in ``case`` with every metric available."""
    ev = VectorFormula(_names(ctx, idx), idx.size)
    try:
        with np.errstate(all="ignore"):
            for key, expr in rec.let.items():
                ev.names[key] = ev(expr)
            results = {
                lv: [_check(c, ev, ctx.metrics[c.metric].value[idx]) for c in conds]
                for lv, conds in case.levels.items()
            }
    except (_FormulaError, TypeError, ValueError) as exc:
        out.set(_mask(ctx.n, idx), NE, f"the limit formula could not be evaluated: {exc}")
        return
    bad = _mask(ctx.n, idx[ev.bad])
    out.set(bad, NE, "the limit formula could not be evaluated at these points (division by zero or domain)")
    good = ~ev.bad
    if grading == "pass-fail":
        if not results.get("pass"):  # never a pass with no condition checked
            out.set(_mask(ctx.n, idx), NE, "no pass/fail condition in the applicable case")
            return
        passed = np.all([ok for ok, _m in results["pass"]], axis=0)
        _store(out, idx[good], np.where(passed, PASS, FAIL)[good], np.zeros(good.sum()), _margin(results["pass"])[good])
        return
    defined = sorted(int(k) for k in results)
    level = np.full(idx.size, WORSE, dtype=np.int8)
    for lv in reversed(defined):
        level = np.where(np.all([ok for ok, _m in results[str(lv)]], axis=0), lv, level)
    if defined[-1] < 3:
        level = np.where(level == WORSE, defined[-1] + 1, level)
    status = np.where(level <= ctx.required_level, PASS, FAIL)
    req = str(ctx.required_level)
    margin = _margin(results[req]) if req in results else np.full(idx.size, np.nan)
    _store(out, idx[good], status[good], level[good], margin[good])


def _margin(checks: list[tuple[np.ndarray, np.ndarray]]) -> np.ndarray:
    ms = np.array([m for _ok, m in checks])
    with np.errstate(all="ignore"):
        return np.where(np.all(np.isnan(ms), axis=0), np.nan, np.nanmin(np.where(np.isnan(ms), np.inf, ms), axis=0))


def _store(out: RecordArrays, idx: np.ndarray, status: np.ndarray, level: np.ndarray, margin: np.ndarray) -> None:
    out.status[idx] = status
    out.level[idx] = level
    out.margin[idx] = margin


def _mask(n: int, idx: np.ndarray) -> np.ndarray:
    m = np.zeros(n, dtype=bool)
    m[idx] = True
    return m


def _missing(rec: Record, case: Case, ctx: PointContext) -> tuple[np.ndarray, str]:
    """Points lacking a metric or variable the case needs, with the reason."""
    miss = np.zeros(ctx.n, dtype=bool)
    why: list[str] = []
    for name in sorted(_needed(case, rec)):
        if name in ctx.metrics:
            m = ctx.metrics[name]
            absent = ~m.available
            if absent.any():
                miss |= absent
                why.append(f"{name}: {m.reason}")
        elif name in DECLARED:
            miss[:] = True
            why.append(f"{name}: not computed by the sweep")
        elif name == "n_L" and ctx.n_L is None:
            miss[:] = True
            why.append(f"n_L: {_NEEDS['n_L']}")
    return miss, "; ".join(why)


def _select_cases(rec: Record, ctx: PointContext, out: RecordArrays) -> np.ndarray:
    """Per point, the index of the first case that applies (-1: none, status set)."""
    n = ctx.n
    for mask, status, why in _applies(rec.applies, ctx, np.ones(n, dtype=bool)):
        out.set(mask, status, why)
    chosen = np.full(n, -1, dtype=np.int16)
    todo = out.status < 0
    reasons: list[str] = []
    for i, case in enumerate(rec.all_cases()):
        rejected = np.zeros(n, dtype=bool)
        for mask, status, why in _applies(case.applies, ctx, todo):
            if status == NE:
                out.set(mask, NE, why)
            else:
                rejected |= mask
                reasons.append(why)
        take = todo & ~rejected & (out.status < 0)
        chosen[take] = i
        todo = todo & rejected
    out.set(todo, NA, "; ".join(dict.fromkeys(reasons)) or "no case applies")
    return chosen


def evaluate_record_arrays(rec: Record, grading: str, ctx: PointContext) -> RecordArrays:
    """The findings of one record at every point (the arrays of ``evaluate_record``)."""
    out = RecordArrays.empty(ctx.n)
    if rec.kind == "qualitative":
        out.set(np.ones(ctx.n, dtype=bool), NE, f"qualitative requirement: {rec.notes or rec.title}")
        return out
    chosen = _select_cases(rec, ctx, out)
    for i, case in enumerate(rec.all_cases()):
        here = chosen == i
        if not here.any():
            continue
        out.case[here] = i
        head = _headline(rec, case)
        if head in ctx.metrics:
            out.value[here] = ctx.metrics[head].value[here]
        if case.prohibited:
            out.set(here, FAIL, case.prohibited)
            out.level[here] = WORSE
            continue
        if case.not_evaluated:
            out.set(here, NE, case.not_evaluated)
            continue
        if not any(case.levels.values()):  # never a pass with no condition checked
            out.set(here, NE, "no condition to check in the applicable case")
            continue
        miss, why = _missing(rec, case, ctx)
        out.set(here & miss, NE, why)
        idx = np.nonzero(here & (out.status < 0))[0]
        if idx.size:
            _grade(rec, grading, case, ctx, idx, out)
    return out
