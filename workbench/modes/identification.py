"""Mode identification: which eigenvalues are the short period, phugoid, Dutch roll …

Eigenvalues are grouped into *units* (a complex-conjugate pair, or one real root) and
the units are assigned to the classical modes by **participation factors**
``p_ki = |v_ki w_ik|`` (right and left eigenvectors), which, unlike eigenvector
magnitudes, do not depend on the units of the states. The short period lives in
``alpha, q``, the phugoid in ``u, theta``, the Dutch roll in ``beta, r`` (or, degenerated
into the "lateral phugoid", ``beta, phi``), the roll subsidence in ``p``, the spiral in
``phi, r`` and a coupled roll-spiral oscillation in ``p, phi``. Every admissible assignment is scored
(mean participation of each mode in its own states) and the best one wins; frequency
order is not used except as a cross-check. This is what makes the hard cases come out
right:

- a short period (or phugoid) split into two real roots is reported as a ``real_pair``;
- a coupled roll-spiral oscillation is reported as ``roll_spiral`` and no ``roll`` or
  ``spiral`` is invented;
- a short period coupled with the phugoid (relaxed static stability) is reported as a
  ``third_oscillatory`` mode beside a ``pitch_subsidence`` and a ``speed_subsidence`` root,
  and no short period or phugoid is invented;
- an unstable Dutch roll keeps its name (negative damping), a degenerate one (two real
  roots, the "lateral phugoid") is a ``real_pair``;
- roots that live in states other than the canonical ones (actuators, washouts, extra
  JSBSim states) and surplus oscillatory modes are reported as ``other_*`` modes.

Ambiguity is decided with an explicit margin, :data:`AMBIGUITY_MARGIN` (0.05 of the
participation score), so that a near-degenerate case gives the same answer on every machine:
the identification is *ambiguous* when another assignment, each of whose modes scores at
least ``ADMISSIBLE - AMBIGUITY_MARGIN``, has a total score within ``AMBIGUITY_MARGIN`` of
the best one (or above it). In words: a change of the participation factors smaller than
the margin could change the answer. Scores are rounded to :data:`SCORE_DECIMALS` decimals
before any comparison (admissibility, ranking, ambiguity), so that scores that are equal
in exact arithmetic (symmetric cases) compare equal whatever the rounding of the
eigensolver.

Identification is written once, over stacks of systems (:func:`identify_stack`): the usual
root patterns of four-state airframes are decided with array operations, scoring the same
assignments with the same scorers, rounding and admissibility rule as the general search,
and a system they cannot decide beyond doubt (an unusual pattern, loop or foreign states, a
mode left out, a rival within the margin) goes to the general assignment search, one by one.
:func:`identify` of one model is the stack of one.
"""

from __future__ import annotations

import itertools
import math
from dataclasses import dataclass, field
from typing import Any

import numpy as np

from workbench.dynamics.linear_model import LinearModel, StackedModel

__all__ = [
    "Mode",
    "ModeSet",
    "identify",
    "identify_stack",
    "BatchModes",
    "ModeArrays",
    "participation",
    "stack_participation",
    "mode_from_roots",
    "modes_from_polynomial",
    "AMBIGUITY_MARGIN",
    "ADMISSIBLE",
    "SCORE_DECIMALS",
    "quantised_score",
]

#: participation-score margin within which two identifications are reported as ambiguous
AMBIGUITY_MARGIN = 0.05
#: a root is only given a classical name if the mode's participation score reaches this
ADMISSIBLE = 0.5
#: scores are compared after rounding to this many decimals: eigensolvers (BLAS builds)
#: differ by ~1e-15, far below it, and every physically meaningful difference is far above
SCORE_DECIMALS = 9


def quantised_score(score: Any) -> Any:
    """A participation score (float or array) rounded for comparison: equal scores compare
    equal on every machine, not just on the one where a test was written."""
    return np.round(score, SCORE_DECIMALS)


def _sum(*states: str):
    return lambda p: sum(p.get(s, 0.0) for s in states)


# How well a unit's participation vector p (state -> share) fits each named mode.
_SCORERS = {
    "short_period": _sum("alpha", "q"),
    "phugoid": _sum("u", "theta"),
    # short period and phugoid coupled (relaxed static stability): evenly mixed
    "third_oscillatory": lambda p: 1.0 - abs(_sum("alpha", "q")(p) - _sum("u", "theta")(p)),
    # ... and the two real roots left beside it
    "pitch_subsidence": _sum("alpha", "q"),
    "speed_subsidence": _sum("u", "theta"),
    # a classical Dutch roll lives in sideslip and yaw rate; degenerated into the
    # "lateral phugoid" it is a sideslip-bank oscillation
    "dutch_roll": lambda p: np.maximum(_sum("beta", "r")(p), _sum("beta", "phi")(p)),
    "roll": _sum("p"),
    "spiral": _sum("phi"),
    "roll_spiral": _sum("p", "phi"),
}
# admissible shapes of each mode: "pair" (complex pair), "two" (two real roots), "one"
_SHAPES = {
    "short_period": ("pair", "two"),
    "phugoid": ("pair", "two"),
    "third_oscillatory": ("pair",),
    "pitch_subsidence": ("one",),
    "speed_subsidence": ("one",),
    "dutch_roll": ("pair", "two"),
    "roll": ("one",),
    "spiral": ("one",),
    "roll_spiral": ("pair",),
}
# the sets of modes an axis may have; a set marked True must leave only real roots over
_TARGETS: dict[str, tuple[tuple[tuple[str, ...], bool], ...]] = {
    "longitudinal": (
        (("short_period", "phugoid"), False),
        (("third_oscillatory", "pitch_subsidence", "speed_subsidence"), True),
    ),
    "lateral": ((("dutch_roll", "roll", "spiral"), False), (("dutch_roll", "roll_spiral"), False)),
}


def _clean(x: float) -> float:
    return 0.0 if x == 0 else x


@dataclass(frozen=True)
class Mode:
    """One mode: its roots and the classical measures derived from them."""

    name: str
    form: str  # "oscillatory" | "real" | "real_pair"
    eigenvalues: tuple[complex, ...]
    participation: dict[str, float] = field(default_factory=dict)
    eigenvector: tuple[complex, ...] | None = None  # right eigenvector (upper root), canonical states
    note: str | None = None

    @property
    def stable(self) -> bool:
        return all(e.real < 0 for e in self.eigenvalues)

    @property
    def wn(self) -> float | None:
        if self.form == "oscillatory":
            return abs(self.eigenvalues[0])
        if self.form == "real_pair":
            prod = self.eigenvalues[0].real * self.eigenvalues[1].real
            return math.sqrt(prod) if prod > 0 else None
        return None

    @property
    def zeta(self) -> float | None:
        wn = self.wn
        if wn is None or wn == 0:
            return None
        return -sum(e.real for e in self.eigenvalues[:2]) / (2 * wn)

    @property
    def sigma(self) -> float:
        """Real part of the least stable root (1/s): growth rate of the envelope."""
        return max(e.real for e in self.eigenvalues)

    @property
    def period(self) -> float | None:
        if self.form != "oscillatory":
            return None
        return 2 * math.pi / abs(self.eigenvalues[0].imag)

    @property
    def tau(self) -> float | None:
        """Time constant -1/lambda of a real root (negative when divergent)."""
        if self.form != "real":
            return None
        lam = self.eigenvalues[0].real
        return -1.0 / lam if lam != 0 else None

    @property
    def time_constant(self) -> float | None:
        """Envelope time constant -1/sigma of the least stable root."""
        s = self.sigma
        return -1.0 / s if s != 0 else None

    @property
    def time_to_half(self) -> float | None:
        s = self.sigma
        return math.log(2) / -s if s < 0 else None

    @property
    def time_to_double(self) -> float | None:
        s = self.sigma
        return math.log(2) / s if s > 0 else None

    def as_dict(self) -> dict[str, Any]:
        d: dict[str, Any] = {
            "form": self.form,
            "wn": self.wn,
            "zeta": self.zeta,
            "period": self.period,
            "tau": self.tau,
            "time_constant": self.time_constant,
            "time_to_half": self.time_to_half,
            "time_to_double": self.time_to_double,
            "stable": self.stable,
            "eigenvalues": [[_clean(e.real), _clean(e.imag)] for e in self.eigenvalues],
            "participation": dict(sorted(self.participation.items())),
        }
        if self.form == "real_pair":
            d["time_constants"] = [(-1.0 / e.real if e.real != 0 else None) for e in self.eigenvalues]
        if self.note:
            d["note"] = self.note
        return d


@dataclass(frozen=True)
class ModeSet:
    """The identified modes of one axis, plus notes on how they were identified."""

    axis: str
    modes: dict[str, Mode]
    notes: tuple[str, ...] = ()
    score: float = 0.0

    def get(self, name: str) -> Mode | None:
        return self.modes.get(name)


def participation(A: np.ndarray) -> tuple[np.ndarray, np.ndarray, np.ndarray]:
    """Eigenvalues, right eigenvectors and participation matrix P[state, mode] (N = 1 of
    :func:`stack_participation`)."""
    lam, V, P = stack_participation(A[None])
    return lam[0], V[0], P[0]


def stack_participation(A: np.ndarray) -> tuple[np.ndarray, np.ndarray, np.ndarray]:
    """Eigenvalues lam[N, n], right eigenvectors V[N, n, n] and participation P[N, state, mode]
    of a stack of matrices A[N, n, n]."""
    lam, V = np.linalg.eig(A)
    W = np.linalg.inv(V)
    P = np.abs(V * np.swapaxes(W, 1, 2))
    P = P / P.sum(axis=1, keepdims=True)
    return lam, V, P


@dataclass(frozen=True)
class _Unit:
    idx: tuple[int, ...]  # eigenvalue indices (upper root first for a pair)
    kind: str  # "pair" | "one"


def _units(lam: np.ndarray) -> list[_Unit]:
    scale = max(1.0, float(np.max(np.abs(lam)))) if lam.size else 1.0
    tol = 1e-9 * scale
    used: set[int] = set()
    units: list[_Unit] = []
    for i in np.argsort(-lam.imag, kind="stable"):
        i = int(i)
        if i in used:
            continue
        if lam[i].imag > tol:
            # the conjugate partner: nearest eigenvalue to conj(lam[i]) not yet used
            cands = [j for j in range(lam.size) if j not in used and j != i]
            j = min(cands, key=lambda k: abs(lam[k] - np.conj(lam[i])))
            used.update((i, j))
            units.append(_Unit((i, j), "pair"))
        elif abs(lam[i].imag) <= tol:
            used.add(i)
            units.append(_Unit((i,), "one"))
    # order: by magnitude, for deterministic enumeration
    units.sort(key=lambda u: (abs(lam[u.idx[0]]), lam[u.idx[0]].real))
    return units


def _own_units(units: list[_Unit], P: np.ndarray, own: list[int], foreign: list[int], axis: str) -> list[_Unit]:
    """The units of a coupled model that belong to this axis: those living more in its
    canonical states than in the other axis's (ties, e.g. an engine root that lives in
    neither, go to the longitudinal axis), so that every root lands in exactly one axis."""

    def share(u: _Unit, rows: list[int]) -> float:
        return float(np.mean([P[rows, i].sum() for i in u.idx]))

    out = []
    for u in units:
        mine, theirs = share(u, own), share(u, foreign)
        if mine > theirs or (mine == theirs and axis == "longitudinal"):
            out.append(u)
    return out


def _split_loop_roots(
    units: list[_Unit], P: np.ndarray, canon_rows: list[int], loop_rows: list[int]
) -> tuple[list[_Unit], list[_Unit], np.ndarray]:
    """Closed loops add roots (washout, actuator, sensor, filter) that mix with the airframe's:
    the airframe keeps as many roots as it has canonical states, those living most in them,
    and the participation used to name them is renormalised over the airframe states."""
    def share(u: _Unit) -> float:
        return float(np.mean([P[canon_rows, i].sum() for i in u.idx]))

    airframe: list[_Unit] = []
    count = 0
    for u in sorted(units, key=lambda u: -share(u)):
        if count + len(u.idx) <= len(canon_rows):
            airframe.append(u)
            count += len(u.idx)
    extra = [u for u in units if u not in airframe]
    airframe = [u for u in units if u in airframe]  # keep the deterministic unit order
    Pc = P.copy()
    Pc[loop_rows] = 0.0
    Pc = Pc / np.maximum(Pc.sum(axis=0, keepdims=True), 1e-300)
    return airframe, extra, Pc


def _unit_participation(P: np.ndarray, idx: tuple[int, ...], names: tuple[str, ...]) -> dict[str, float]:
    return {s: float(np.mean([P[r, i] for i in idx])) for r, s in enumerate(names)}


def _candidates(units: list[_Unit], shape: str) -> list[tuple[int, ...]]:
    """Unit-index tuples that can form a mode of ``shape``."""
    if shape == "pair":
        return [(k,) for k, u in enumerate(units) if u.kind == "pair"]
    if shape == "one":
        return [(k,) for k, u in enumerate(units) if u.kind == "one"]
    ones = [k for k, u in enumerate(units) if u.kind == "one"]
    return list(itertools.combinations(ones, 2))


def _assignments(units: list[_Unit], target: tuple[str, ...]):
    """Every way of giving each mode in ``target`` disjoint units of an admissible shape,
    or none (a mode no root fits is left out rather than forced)."""

    def rec(i: int, used: frozenset[int], acc: list[tuple[str, tuple[int, ...]]]):
        if i == len(target):
            yield list(acc)
            return
        name = target[i]
        for shape in _SHAPES[name]:
            for cand in _candidates(units, shape):
                if used.isdisjoint(cand):
                    acc.append((name, cand))
                    yield from rec(i + 1, used | frozenset(cand), acc)
                    acc.pop()
        yield from rec(i + 1, used, acc)

    yield from rec(0, frozenset(), [])


def mode_from_roots(name: str, roots: list[complex], **kw: Any) -> Mode:
    """A Mode from its roots: a complex pair, one real root or two real roots."""
    roots = sorted(roots, key=lambda e: (-e.imag, e.real))
    if abs(roots[0].imag) > 0:  # one root of a pair, or both
        return Mode(name, "oscillatory", (roots[0], roots[0].conjugate()), **kw)
    if len(roots) == 2:
        pair = tuple(sorted((complex(r.real, 0.0) for r in roots), key=lambda e: e.real))
        return Mode(name, "real_pair", pair, **kw)
    return Mode(name, "real", (complex(roots[0].real, 0.0),), **kw)


# ------------------------------------------------------------- identification over stacks

#: mode forms as array codes: 0 absent, then the forms of :class:`Mode`
_FORM_CODE = {"oscillatory": 1, "real_pair": 2, "real": 3}
_FORM_NAME = {v: k for k, v in _FORM_CODE.items()}
_CANONICAL = {"longitudinal": ("u", "alpha", "q", "theta"), "lateral": ("beta", "p", "r", "phi")}

# The usual root patterns of a four-state airframe, identified with array operations. Slots:
# ("pair", c) = the complex pair whose upper root is column c (its conjugate is column n-1-c);
# ("one", c) = the real root in column c; ("two", c1, c2) = two real roots. Columns are those
# of the eigenvalues sorted by decreasing imaginary part. Each option is one complete
# assignment of a target of _TARGETS (same mode order), with that target's index.
_OPTIONS: dict[tuple[str, int], list[tuple[int, list[tuple[str, tuple]]]]] = {
    ("longitudinal", 2): [  # two complex pairs: columns 0, 1 are their upper roots
        (0, [("short_period", ("pair", 0)), ("phugoid", ("pair", 1))]),
        (0, [("short_period", ("pair", 1)), ("phugoid", ("pair", 0))]),
    ],
    ("longitudinal", 1): [  # one pair (column 0) and two real roots (columns 1, 2)
        (0, [("short_period", ("pair", 0)), ("phugoid", ("two", 1, 2))]),
        (0, [("short_period", ("two", 1, 2)), ("phugoid", ("pair", 0))]),
        (1, [("third_oscillatory", ("pair", 0)), ("pitch_subsidence", ("one", 1)), ("speed_subsidence", ("one", 2))]),
        (1, [("third_oscillatory", ("pair", 0)), ("pitch_subsidence", ("one", 2)), ("speed_subsidence", ("one", 1))]),
    ],
    ("lateral", 1): [
        (0, [("dutch_roll", ("pair", 0)), ("roll", ("one", 1)), ("spiral", ("one", 2))]),
        (0, [("dutch_roll", ("pair", 0)), ("roll", ("one", 2)), ("spiral", ("one", 1))]),
        (1, [("dutch_roll", ("two", 1, 2)), ("roll_spiral", ("pair", 0))]),
    ],
    ("lateral", 2): [
        (1, [("dutch_roll", ("pair", 0)), ("roll_spiral", ("pair", 1))]),
        (1, [("dutch_roll", ("pair", 1)), ("roll_spiral", ("pair", 0))]),
    ],
}
#: a vectorised answer needs every rival below the best by the margin and this much more, so
#: that a rounding difference between the two ways of summing a score cannot matter
_CLEAR = 1e-9


@dataclass(frozen=True)
class ModeArrays:
    """The identified modes of N systems of one axis, as arrays over the systems (what the
    metrics read): per mode name ``form`` (0 absent, 1 oscillatory, 2 real pair, 3 real),
    ``wn`` and ``zeta`` (NaN where :class:`Mode` has None), ``sigma`` (largest real part, NaN
    where absent), ``vector`` (right eigenvector of an oscillatory mode's upper root, phase
    normalised as :attr:`Mode.eigenvector`, NaN elsewhere), and ``roots`` [N, k]: every root of
    the axis's modes (real roots with an imaginary part of exactly 0; NaN pads)."""

    axis: str
    states: tuple[str, ...]
    form: dict[str, np.ndarray]
    wn: dict[str, np.ndarray]
    zeta: dict[str, np.ndarray]
    sigma: dict[str, np.ndarray]
    vector: dict[str, np.ndarray]
    roots: np.ndarray

    @property
    def size(self) -> int:
        return int(self.roots.shape[0])

    def present(self, mode: str) -> np.ndarray:
        return self.form[mode] > 0

    @classmethod
    def of(cls, modesets: list[ModeSet], states: tuple[str, ...]) -> ModeArrays:
        """The arrays of modes identified otherwise (closed loops: :func:`identify_closed_loop`)."""
        N, n = len(modesets), len(states)
        names = list(_SCORERS)
        for ms in modesets:
            names += [m for m in ms.modes if m not in names]
        form = {m: np.zeros(N, dtype=np.int8) for m in names}
        wn, zeta, sigma = ({m: np.full(N, np.nan) for m in names} for _ in range(3))
        vector = {m: np.full((N, n), np.nan, dtype=complex) for m in names}
        roots_of = [[e for m in ms.modes.values() for e in _roots_of(m)] for ms in modesets]
        roots = np.full((N, max((len(r) for r in roots_of), default=0)), np.nan, dtype=complex)
        for k, ms in enumerate(modesets):
            roots[k, : len(roots_of[k])] = roots_of[k]
            for name, m in ms.modes.items():
                form[name][k] = _FORM_CODE[m.form]
                wn[name][k] = np.nan if m.wn is None else m.wn
                zeta[name][k] = np.nan if m.zeta is None else m.zeta
                sigma[name][k] = m.sigma
                if m.form == "oscillatory" and m.eigenvector is not None:
                    vector[name][k] = m.eigenvector
        return cls(modesets[0].axis if modesets else "", states, form, wn, zeta, sigma, vector, roots)


@dataclass(frozen=True)
class BatchModes(ModeArrays):
    """:func:`identify_stack`'s answer: the arrays, and what :meth:`modeset` needs to give
    any system's :class:`ModeSet` (eigen-decomposition, each named mode's eigenvalue columns
    and the target it completes, the score and the assignment search's notes)."""

    eigenvalues: np.ndarray = field(default_factory=lambda: np.zeros((0, 0), dtype=complex))  # [N, n], sorted
    eigenvectors: np.ndarray = field(default_factory=lambda: np.zeros((0, 0, 0), dtype=complex))  # [N, n, n]
    P: np.ndarray = field(default_factory=lambda: np.zeros((0, 0, 0)))  # [N, state, root]
    cols: dict[str, np.ndarray] = field(default_factory=dict)  # int [N, 2]: a mode's columns (-1: none)
    target: np.ndarray = field(default_factory=lambda: np.zeros(0, dtype=int))  # index in _TARGETS, -1 none
    score: np.ndarray = field(default_factory=lambda: np.zeros(0))
    fallback: np.ndarray = field(default_factory=lambda: np.zeros(0, dtype=bool))  # bool [N]: searched one by one
    notes: dict[int, tuple[str, ...]] = field(default_factory=dict)  # the search's notes, by system
    foreign_states: tuple[str, ...] = ()
    loop_states: tuple[str, ...] = ()

    def modeset(self, i: int) -> ModeSet:
        """System ``i``'s :class:`ModeSet`: modes with eigenvalues, participation, eigenvector
        and notes, exactly as the assignment search of that system alone gives them."""
        lam, V = self.eigenvalues[i], self.eigenvectors[i]
        airframe, extra, P = _airframe_units(lam, self.P[i], self.states, self.axis, self.foreign_states,
                                             self.loop_states)
        t = int(self.target[i])
        target = _TARGETS[self.axis][t][0] if t >= 0 else None
        best = [
            (name, tuple(int(c) for c in self.cols[name][i] if c >= 0))
            for name in target or ()
            if self.form[name][i] > 0
        ]
        return _assemble(self.axis, best, target, float(self.score[i]), self.notes.get(i, ()), airframe, extra,
                         lam, V, P, self.states)


def _phase_normalised(v: np.ndarray) -> np.ndarray:
    """Eigenvectors v[..., n] scaled to unit norm with the largest entry real positive (a
    deterministic phase); NaN for a zero vector."""
    k = np.argmax(np.abs(v), axis=-1)[..., None]
    vk = np.take_along_axis(v, k, axis=-1)
    with np.errstate(invalid="ignore", divide="ignore"):
        out = v / vk * np.abs(vk) / np.linalg.norm(v, axis=-1, keepdims=True)
    return np.where(np.abs(vk) > 0, out, np.nan)


def _airframe_units(
    lam: np.ndarray, P: np.ndarray, names: tuple[str, ...], axis: str, foreign: tuple[str, ...], loop: tuple[str, ...]
) -> tuple[list[_Unit], list[_Unit], np.ndarray]:
    """(airframe units, extra units, the participation naming them) of one system."""
    units = _units(lam)
    canon_rows = [names.index(s) for s in _CANONICAL[axis]]
    if foreign:
        units = _own_units(units, P, canon_rows, [names.index(s) for s in foreign], axis)
    if loop:
        return _split_loop_roots(units, P, canon_rows, [names.index(s) for s in loop])
    # roots living mostly in non-canonical states (actuators, washouts, engine...) are not airframe modes
    airframe = [u for u in units if float(np.mean([P[canon_rows, i].sum() for i in u.idx])) >= 0.5]
    return airframe, [u for u in units if u not in airframe], P


_Assignment = list[tuple[str, tuple[int, ...]]]


def _search(
    airframe: list[_Unit], lam: np.ndarray, P: np.ndarray, names: tuple[str, ...], axis: str
) -> tuple[float, _Assignment, int, list[str]]:
    """The general assignment search of one system: every admissible assignment of every
    target is scored and the best wins. Returns (score, best assignment as eigenvalue
    indices, index of its target or -1, notes on the search)."""
    scored: list[tuple[float, list[tuple[str, tuple[int, ...]]]]] = []
    near: list[tuple[float, list[tuple[str, tuple[int, ...]]]]] = []
    n_roots = sum(len(u.idx) for u in airframe) or 1
    target_of: dict[int, int] = {}
    for t, (target, only_reals_left) in enumerate(_TARGETS[axis]):
        for assignment in _assignments(airframe, target):
            taken = {k for _n, ks in assignment for k in ks}
            if only_reals_left and any(u.kind == "pair" for k, u in enumerate(airframe) if k not in taken):
                continue
            total, lowest = 0.0, math.inf
            for name, ks in assignment:
                idx = tuple(i for k in ks for i in airframe[k].idx)
                score = float(quantised_score(_SCORERS[name](_unit_participation(P, idx, names))))
                if score < ADMISSIBLE - AMBIGUITY_MARGIN:
                    break
                lowest = min(lowest, score)
                total += score * len(idx)
            else:
                # share of the airframe roots explained, weighted by fit
                if not assignment:
                    continue
                entry = (float(quantised_score(total / n_roots)), assignment)
                if lowest >= ADMISSIBLE:
                    scored.append(entry)
                    target_of[id(assignment)] = t
                else:
                    near.append(entry)  # admissible within the margin: a rival, never chosen
    notes: list[str] = []
    if not scored:
        notes.append(f"the {axis} roots do not form the classical modes; all are reported as other modes")
        best_score, best = 0.0, list[tuple[str, tuple[int, ...]]]()
        rivals = sorted(near, key=lambda t: -t[0])
    else:
        scored.sort(key=lambda t: -t[0])  # stable: equal (quantised) scores keep enumeration order
        best_score, best = scored[0]
        rivals = sorted(scored[1:] + near, key=lambda t: -t[0])
    if rivals and best_score - rivals[0][0] < AMBIGUITY_MARGIN:
        alt = ", ".join(f"{n}={_describe_units(airframe, ks, lam)}" for n, ks in rivals[0][1])
        notes.append(
            f"identification ambiguous: another assignment ({alt}) scores "
            f"{rivals[0][0]:.3f} against {best_score:.3f}, within the margin {AMBIGUITY_MARGIN}; "
            "participation factors are too similar"
        )
    as_roots = [(name, tuple(i for k in ks for i in airframe[k].idx)) for name, ks in best]
    return best_score, as_roots, target_of.get(id(best), -1), notes


def _assemble(
    axis: str,
    best: _Assignment,
    target: tuple[str, ...] | None,
    best_score: float,
    search_notes: tuple[str, ...] | list[str],
    airframe: list[_Unit],
    extra: list[_Unit],
    lam: np.ndarray,
    V: np.ndarray,
    P: np.ndarray,
    names: tuple[str, ...],
) -> ModeSet:
    """The :class:`ModeSet` of one system from its chosen assignment (eigenvalue indices)."""
    notes = list(search_notes)
    if best and target is not None:
        present = {name for name, _idx in best}
        for name in target:
            if name not in present:
                notes.append(
                    f"no root fits the {name.replace('_', ' ')} (participation below {ADMISSIBLE}); "
                    "the unassigned roots are reported as other modes"
                )
    modes: dict[str, Mode] = {}
    used: set[int] = set()
    for name, idx in best:
        used.update(idx)
        modes[name] = _make_mode(name, idx, lam, V, P, names)
    if "roll_spiral" in modes:
        notes.append("roll and spiral roots have coalesced into a coupled roll-spiral oscillation")
    if "third_oscillatory" in modes:
        notes.append(
            "short period and phugoid have coupled into a third oscillatory mode; "
            "no classical short period or phugoid exists"
        )
    dr = modes.get("dutch_roll")
    if dr is not None:
        p = dr.participation
        if p.get("beta", 0) + p.get("phi", 0) > p.get("beta", 0) + p.get("r", 0):
            notes.append("the Dutch roll has degenerated into a lateral phugoid (a sideslip-bank oscillation)")
        if dr.form == "real_pair":
            notes.append("the Dutch roll is split into two real roots")
    for name in ("short_period", "phugoid"):
        if name in modes and modes[name].form == "real_pair":
            notes.append(f"the {name.replace('_', ' ')} is split into two real roots")
    if "short_period" in modes and "phugoid" in modes:
        sp, ph = modes["short_period"], modes["phugoid"]
        if _speed(sp) < _speed(ph):
            notes.append("the short period is slower than the phugoid (assigned by participation, not frequency)")
    if "roll" in modes and "spiral" in modes and _speed(modes["roll"]) < _speed(modes["spiral"]):
        notes.append("the roll root is slower than the spiral root (assigned by participation)")
    leftovers = [u for u in airframe if used.isdisjoint(u.idx)] + extra
    for n, u in enumerate(leftovers, start=1):
        kind = "oscillatory" if u.kind == "pair" else "real"
        m = modes[f"other_{kind}_{n}"] = _make_mode(f"other_{kind}_{n}", u.idx, lam, V, P, names)
        if m.participation:
            state, share = max(m.participation.items(), key=lambda kv: (kv[1], kv[0]))
            notes.append(f"{m.name.replace('_', ' ')}: mostly {state} (participation {share:.2f})")
    return ModeSet(axis, modes, tuple(notes), best_score)


def _vectorised(
    axis: str, lam: np.ndarray, P: np.ndarray, states: tuple[str, ...]
) -> tuple[np.ndarray, dict[str, np.ndarray], dict[str, np.ndarray], np.ndarray, np.ndarray]:
    """The usual root patterns of four-state airframes, with array operations: the same
    participation scores (:data:`_SCORERS` over the mean participation of a mode's roots,
    rounded by :func:`quantised_score`) and the same admissibility rule as :func:`_search`.
    A system is answered here only when one complete assignment is admissible and every
    other assignment the search would enumerate (each one drawn from an option's slots)
    scores below it by more than :data:`AMBIGUITY_MARGIN`: then the search would choose
    the same assignment, with no ambiguity and no mode left out. Returns (answered,
    columns, form, target, score); the other systems go to the search."""
    N, n = lam.shape
    done = np.zeros(N, dtype=bool)
    cols = {m: np.full((N, 2), -1) for m in _SCORERS}
    form = {m: np.zeros(N, dtype=np.int8) for m in _SCORERS}
    target = np.full(N, -1)
    score = np.zeros(N)
    scale = np.maximum(1.0, np.abs(lam).max(axis=1, keepdims=True))
    n_upper = (lam.imag > 1e-9 * scale).sum(axis=1)
    n_real = (np.abs(lam.imag) <= 1e-9 * scale).sum(axis=1)
    for (ax, pairs), options in _OPTIONS.items():
        if ax != axis:
            continue
        rows = np.nonzero((n_upper == pairs) & (n_real == n - 2 * pairs))[0]
        if rows.size == 0:
            continue
        Pr = P[rows]
        full, high, complete = [], [], []
        for _t, opt in options:
            total: Any = 0.0
            high_total: Any = 0.0
            ok = np.ones(rows.size, dtype=bool)
            for name, slot in opt:
                c = _slot_columns(slot, n)
                part = np.mean([Pr[:, :, i] for i in c], axis=0)  # [rows, state]
                s = quantised_score(np.asarray(_SCORERS[name]({st: part[:, r] for r, st in enumerate(states)}),
                                               dtype=float))
                total = total + s * len(c)
                high_total = high_total + np.where(s >= ADMISSIBLE - AMBIGUITY_MARGIN, s * len(c), 0.0)
                ok &= s >= ADMISSIBLE
            full.append(quantised_score(total / n))
            high.append(quantised_score(high_total / n))
            complete.append(ok)
        f, h, ok_all = np.array(full), np.array(high), np.array(complete)
        best = np.argmax(np.where(ok_all, f, -np.inf), axis=0)
        r = np.arange(rows.size)
        top = f[best, r]
        rival = np.where(np.arange(len(options))[:, None] == best[None, :], -np.inf, h).max(axis=0)
        clear = ok_all[best, r] & (top - rival >= AMBIGUITY_MARGIN + _CLEAR)
        for j, (t, opt) in enumerate(options):
            sel = rows[clear & (best == j)]
            if sel.size == 0:
                continue
            target[sel], score[sel], done[sel] = t, top[clear & (best == j)], True
            for name, slot in opt:
                c = _slot_columns(slot, n)
                cols[name][sel, : len(c)] = c
                form[name][sel] = {"pair": 1, "two": 2, "one": 3}[slot[0]]
                if slot[0] == "two":  # the search's order of two real roots: by magnitude, then real part
                    a, b = lam[sel, c[0]], lam[sel, c[1]]
                    swap = (np.abs(a) > np.abs(b)) | ((np.abs(a) == np.abs(b)) & (a.real > b.real))
                    cols[name][sel[swap]] = c[::-1]
    return done, cols, form, target, score


def _slot_columns(slot: tuple, n: int) -> tuple[int, ...]:
    """The eigenvalue columns of a slot: a pair's upper root and its conjugate (sorted by
    decreasing imaginary part, the conjugate of column c is column n-1-c)."""
    return (slot[1], n - 1 - slot[1]) if slot[0] == "pair" else tuple(slot[1:])


def identify_stack(stack: StackedModel, vectorised: bool = True) -> BatchModes:
    """Identify the classical modes of every system of a stack (any states, with loop and
    foreign states). The usual root patterns of four-state airframes are decided with array
    operations (:func:`_vectorised`); every other system, and every system those cannot
    decide beyond doubt, by the general assignment search (:func:`_search`) one by one.
    ``vectorised=False`` sends every system to the search (the tests compare the two)."""
    axis, states = stack.axis, stack.states
    lam, V, P = stack_participation(stack.A)
    order = np.argsort(-lam.imag, axis=1, kind="stable")
    lam = np.take_along_axis(lam, order, axis=1)
    P = np.take_along_axis(P, order[:, None, :], axis=2)
    V = np.take_along_axis(V, order[:, None, :], axis=2)
    N, n = lam.shape
    usual = n == 4 and set(states) == set(_CANONICAL[axis]) and not stack.foreign_states and not stack.loop_states
    if vectorised and usual:
        done, cols, form, target, score = _vectorised(axis, lam, P, states)
    else:
        done = np.zeros(N, dtype=bool)
        cols = {m: np.full((N, 2), -1) for m in _SCORERS}
        form = {m: np.zeros(N, dtype=np.int8) for m in _SCORERS}
        target, score = np.full(N, -1), np.zeros(N)
    own = np.ones((N, n), dtype=bool)  # roots of this axis (not the other axis's, of a coupled model)
    real = np.abs(lam.imag) <= 1e-9 * np.maximum(1.0, np.abs(lam).max(axis=1, keepdims=True))
    notes: dict[int, tuple[str, ...]] = {}
    for k in np.nonzero(~done)[0]:
        airframe, extra, Pk = _airframe_units(lam[k], P[k], states, axis, stack.foreign_states, stack.loop_states)
        score[k], best, target[k], found = _search(airframe, lam[k], Pk, states, axis)
        notes[int(k)] = tuple(found)
        kept = {i for u in airframe + extra for i in u.idx}
        own[k] = [i in kept for i in range(n)]
        real[k] = False
        for u in airframe + extra:
            real[k, list(u.idx)] = u.kind == "one"
        for name, idx in best:
            cols[name][k, : len(idx)] = idx
            form[name][k] = 1 if len(idx) == 2 and not real[k, idx[0]] else (2 if len(idx) == 2 else 3)
    wn, zeta, sigma, vector = {}, {}, {}, {}
    for name in _SCORERS:
        f = form[name]
        wn[name], zeta[name], sigma[name] = np.full(N, np.nan), np.full(N, np.nan), np.full(N, np.nan)
        vector[name] = np.full((N, n), np.nan, dtype=complex)
        at = np.nonzero(f)[0]  # only the systems that have the mode (most names are absent from most stacks)
        if at.size == 0:
            continue
        a, b, f = lam[at, cols[name][at, 0]], lam[at, cols[name][at, 1]], f[at]
        with np.errstate(invalid="ignore", divide="ignore"):
            prod = a.real * b.real
            w2 = np.where(prod > 0, np.sqrt(np.abs(prod)), np.nan)
            mag = np.hypot(a.real, a.imag)  # what abs() of a Python complex gives, to the last bit (np.abs is not)
            wn[name][at] = np.where(f == 1, mag, np.where(f == 2, w2, np.nan))
            zeta[name][at] = np.where(f == 1, -a.real / mag, np.where(f == 2, -(a.real + b.real) / (2 * w2), np.nan))
        sigma[name][at] = np.where(f == 2, np.maximum(a.real, b.real), a.real)
        osc = at[f == 1]
        vector[name][osc] = _phase_normalised(V[osc, :, cols[name][osc, 0]])
    roots = np.where(own, np.where(real, lam.real + 0j, lam), np.nan)
    return BatchModes(
        axis, states, form, wn, zeta, sigma, vector, roots, lam, V, P, cols, target, score, ~done, notes,
        stack.foreign_states, stack.loop_states,
    )


def identify(model: LinearModel) -> ModeSet:
    """Identify the classical modes of a longitudinal or lateral model (a stack of one)."""
    return identify_stack(StackedModel.of([model])).modeset(0)


def _speed(m: Mode) -> float:
    return float(np.exp(np.mean([math.log(max(abs(e), 1e-300)) for e in m.eigenvalues])))


def _describe_units(units: list[_Unit], ks: tuple[int, ...], lam: np.ndarray) -> str:
    roots = [lam[i] for k in ks for i in units[k].idx[:1]]
    return "/".join(f"{r.real:.4g}{r.imag:+.4g}j" if r.imag else f"{r.real:.4g}" for r in roots)


def _make_mode(
    name: str, idx: tuple[int, ...], lam: np.ndarray, V: np.ndarray, P: np.ndarray, names: tuple[str, ...]
) -> Mode:
    part = _unit_participation(P, idx, names)
    roots = [complex(lam[i]) for i in idx]
    upper = max(idx, key=lambda i: lam[i].imag)
    v = _phase_normalised(V[:, upper])  # deterministic phase: largest entry real positive
    vec = None if np.isnan(v).any() else tuple(complex(x) for x in v)
    return mode_from_roots(name, roots, participation=part, eigenvector=vec)


def modes_from_polynomial(den: list[float], axis: str = "longitudinal") -> ModeSet:
    """Modes from a characteristic polynomial alone (no states, so no participation).

    Used for transfer functions printed in textbooks. Identification is by frequency
    order only, and the result says so: the faster pair is the short period (or the
    Dutch roll), the slower the phugoid; for a lateral quartic with one pair and two real
    roots, the faster real root is the roll mode.
    """
    roots = [complex(r) for r in np.roots(den)]
    pairs = sorted((r for r in roots if r.imag > 0), key=abs)
    reals = sorted((r for r in roots if r.imag == 0), key=abs)
    note = "identified by frequency order only (no state information)"
    modes: dict[str, Mode] = {}
    if axis == "longitudinal" and len(pairs) == 2:
        modes["phugoid"] = mode_from_roots("phugoid", [pairs[0]])
        modes["short_period"] = mode_from_roots("short_period", [pairs[1]])
    elif axis == "lateral" and len(pairs) == 1 and len(reals) == 2:
        modes["dutch_roll"] = mode_from_roots("dutch_roll", [pairs[0]])
        modes["spiral"] = mode_from_roots("spiral", [reals[0]])
        modes["roll"] = mode_from_roots("roll", [reals[1]])
    else:
        for n, r in enumerate(pairs + reals, start=1):
            modes[f"other_{n}"] = mode_from_roots(f"other_{n}", [r])
        note += "; the roots do not have the classical pattern"
    return ModeSet(axis, modes, (note,))


# ------------------------------------------------------------- closed loops


def _match(prev: np.ndarray, new: np.ndarray) -> tuple[np.ndarray, float]:
    """Order ``new`` like ``prev`` (least total displacement); the largest displacement."""
    from scipy.optimize import linear_sum_assignment

    cost = np.abs(prev[:, None] - new[None, :])
    rows, cols = linear_sum_assignment(cost)
    out = np.empty_like(new)
    out[rows] = new[cols]
    return out, float(cost[rows, cols].max()) if len(rows) else 0.0


def _spacing(lam: np.ndarray) -> np.ndarray:
    """Each root's distance to its nearest distinct neighbour. Coincident roots (closer than
    1e-6 of the roots' scale: two identical servos, a repeated compensator pole, two path
    integrators at s = 0) are not told apart: their order among themselves names nothing, and
    a zero spacing would halve every step of :func:`_follow` down to its floor."""
    if lam.size < 2:
        return np.ones(lam.size)
    d = np.abs(lam[:, None] - lam[None, :])
    d[d <= 1e-6 * max(1.0, float(np.max(np.abs(lam))))] = np.inf
    near = d.min(axis=1)
    return np.where(np.isfinite(near), near, 1.0)


def _follow(eigs_at: Any, start: np.ndarray, steps: int = 60, max_evals: int = 4000) -> np.ndarray:
    """The roots at s = 1 in the order of ``start`` (s = 0), followed along the path; a step
    is halved while any root moves more than a quarter of its distance to its nearest
    (distinct) neighbour."""
    lam, s_prev, s, evals = start, 0.0, 1.0 / steps, 0
    tight = 0.25 * np.maximum(_spacing(lam), 1e-9 * max(1.0, float(np.max(np.abs(lam)))))
    while s_prev < 1.0:
        new, _jump = _match(lam, eigs_at(s))
        evals += 1
        # each root may move a quarter of its own nearest neighbour's distance per step
        if np.any(np.abs(new - lam) > tight) and s - s_prev > 1e-6 and evals < max_evals:
            s = 0.5 * (s + s_prev)
            continue
        step = s - s_prev
        lam, s_prev = new, s
        tight = 0.25 * np.maximum(_spacing(lam), 1e-9 * max(1.0, float(np.max(np.abs(lam)))))
        # the next step: twice the one just taken (where the roots crowd, the step stays short
        # instead of halving down from the full step again), at most the full step
        s = min(1.0, s_prev + min(1.0 / steps, 2.0 * step))
    return lam


def identify_closed_loop(model: LinearModel, bare: ModeSet, eigs_at: Any) -> ModeSet:
    """Name the roots of an augmented model by following them from the bare airframe.

    ``eigs_at(s)`` gives the closed-loop roots with every loop gain scaled by s: at s = 0 they
    are the bare airframe's roots (named by :func:`identify`) and the loop elements' roots;
    each root keeps its name as the gains grow to their values. Two roots of one name form
    that mode (a complex pair, or a real pair); a loop root paired with an airframe root gives
    the pair the airframe's name; roll and spiral roots that pair are a ``roll_spiral``.
    """
    start = eigs_at(0.0)
    labels = _start_labels(bare, start)
    end = _follow(eigs_at, start)
    lam, V, P = participation(model.A)
    order, _ = _match(end, lam)  # the final roots as eigenvalues of the model itself
    names = model.states
    groups = _group(order, labels, lam)
    modes: dict[str, Mode] = {}
    n_other = 0
    for name, idx in groups:
        if name is None:
            n_other += 1
            kind = "oscillatory" if len(idx) == 2 else "real"
            name = f"other_{kind}_{n_other}"
        modes[name] = _make_mode(name, tuple(idx), lam, V, P, names)
    notes = ["modes named by following each root from the bare airframe as the loop gains grow"]
    if "roll_spiral" in modes:
        notes.append("roll and spiral roots have coalesced into a coupled roll-spiral oscillation")
    for n in ("short_period", "phugoid", "dutch_roll"):
        if n in modes and modes[n].form == "real_pair":
            notes.append(f"the {n.replace('_', ' ')} is split into two real roots")
    return ModeSet(model.axis, modes, tuple(notes), bare.score)


def _start_labels(bare: ModeSet, start: np.ndarray) -> list[str | None]:
    """Bare-mode names of the s = 0 roots (None: a loop element's root)."""
    named = [(e, name) for name, m in bare.modes.items() if not name.startswith("other_") for e in _roots_of(m)]
    labels: list[str | None] = [None] * start.size
    if not named:
        return labels
    ref = np.array([e for e, _n in named])
    from scipy.optimize import linear_sum_assignment

    cost = np.abs(ref[:, None] - start[None, :])
    rows, cols = linear_sum_assignment(cost)
    for r, c in zip(rows, cols):
        labels[c] = named[r][1]
    return labels


def _roots_of(m: Mode) -> list[complex]:
    if m.form == "oscillatory":
        return [m.eigenvalues[0], m.eigenvalues[1]]
    return list(m.eigenvalues)


def _group(order: np.ndarray, labels: list[str | None], lam: np.ndarray) -> list[tuple[str | None, list[int]]]:
    """(name, eigenvalue indices) of each closed-loop mode, deterministic order."""
    idx_of = {k: int(np.argmin(np.abs(lam - order[k]))) for k in range(order.size)}
    units = _units(lam)
    label_of = {idx_of[k]: labels[k] for k in range(order.size)}
    by_name: dict[str | None, list[list[int]]] = {}
    for u in units:
        names = {label_of.get(i) for i in u.idx}
        if u.kind == "pair":
            airframe = {n for n in names if n is not None}
            if airframe == {"roll", "spiral"}:
                name: str | None = "roll_spiral"
            elif len(airframe) == 1 and "pair" in _SHAPES.get(next(iter(airframe)), ("pair",)):
                name = airframe.pop()
            else:
                name = None
        else:
            name = label_of.get(u.idx[0])
        by_name.setdefault(name, []).append(list(u.idx))
    out: list[tuple[str | None, list[int]]] = []
    for name, members in by_name.items():
        if name is None:
            out.extend((None, m) for m in members)
        elif len(members) == 2 and all(len(m) == 1 for m in members) and name in _SHAPES and "two" in _SHAPES[name]:
            out.append((name, members[0] + members[1]))  # a pair mode split into two real roots
        else:
            out.append((name, members[0]))
            out.extend((None, m) for m in members[1:])
    rank = {name: k for k, name in enumerate(_SCORERS)}
    named = sorted((g for g in out if g[0] is not None), key=lambda g: rank.get(str(g[0]), len(rank)))
    return named + [g for g in out if g[0] is None]
