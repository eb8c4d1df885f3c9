"""The ``state_space`` block of a flight condition: a linear model given as matrices.

An aircraft file may give a condition's dynamics as ``x' = A x + B u`` instead of
derivatives, e.g. a JSBSim linearization (``workbench import-jsbsim`` writes one). The
block names every state and input with its unit::

    state_space:
      source: JSBSim 1.3.3 FGLinearization of c172p
      axes: body                       # the axes of p and r (body | stability)
      states: [u, alpha, theta, q, rpm_0, beta, phi, p, psi, r, latitude, longitude, altitude]
      state_units: [ft/s, rad, rad, rad/s, rpm, rad, rad, rad/s, rad, rad/s, rad, rad, ft]
      inputs: [throttle, aileron, elevator, rudder]
      input_units: [dimensionless, rad, rad, rad]
      A: [[...], ...]                  # n x n
      B: [[...], ...]                  # n x m

The canonical states are ``u`` (speed perturbation), ``alpha``, ``q``, ``theta`` for the
longitudinal axis and ``beta``, ``p``, ``r``, ``phi`` for the lateral one (either set may
be absent); the inputs ``elevator``, ``aileron`` and ``rudder`` are surface deflections in
the sign conventions of the derivatives (positive trailing edge down; right aileron
trailing edge up; rudder trailing edge left) and ``throttle`` is dimensionless. Other
states (engine speed, altitude) and inputs are kept as extra states and inputs.

Heading and position (``psi``, ``x``, ``y``, ``latitude``, ``longitude``) are
*kinematic*: in flat-earth dynamics nothing depends on them, so they are separated out
(each adds one root at zero). A round-earth model (JSBSim's) couples them back very
weakly; :func:`split_kinematic` measures how much the other roots move when they are
removed and the model carries that number as an assumption.

Both axis models returned by :func:`axis_model` are the *whole* remaining matrix, the
axis's own canonical states first, so their modes are exactly the eigenvalues of the
given system; the other axis's canonical states are marked ``foreign`` and mode
identification leaves their roots to the other axis.
"""

from __future__ import annotations

import math
from typing import Literal

import numpy as np
from pydantic import BaseModel, ConfigDict, field_validator, model_validator

from workbench.units import Q_, ureg

__all__ = [
    "StateSpace",
    "LON_CANONICAL",
    "LAT_CANONICAL",
    "KINEMATIC",
    "internal_matrices",
    "split_kinematic",
    "axis_model_parts",
]

LON_CANONICAL = ("u", "alpha", "q", "theta")
LAT_CANONICAL = ("beta", "p", "r", "phi")
KINEMATIC = ("psi", "x", "y", "latitude", "longitude")
_STATE_UNITS = {"u": "ft/s", "alpha": "rad", "q": "rad/s", "theta": "rad", "beta": "rad", "p": "rad/s"}
_STATE_UNITS |= {"r": "rad/s", "phi": "rad", "psi": "rad", "latitude": "rad", "longitude": "rad"}
_STATE_UNITS |= {"x": "ft", "y": "ft"}
_INPUT_UNITS = {"elevator": "rad", "aileron": "rad", "rudder": "rad", "throttle": "dimensionless"}
#: internal unit of an extra state or input, by dimension
_BY_DIMENSION = {"[length]": "ft", "[length] / [time]": "ft/s", "": "dimensionless", "1 / [time]": "1/s"}
MAX_ENTRY = 1e12


class StateSpace(BaseModel):
    model_config = ConfigDict(extra="forbid", frozen=True)

    source: str | None = None
    axes: Literal["body", "stability"]
    states: list[str]
    state_units: list[str]
    inputs: list[str]
    input_units: list[str]
    A: list[list[float]]
    B: list[list[float]]

    @field_validator("states", "inputs")
    @classmethod
    def _unique(cls, v: list[str]) -> list[str]:
        dup = sorted({s for s in v if v.count(s) > 1})
        if dup:
            raise ValueError(f"duplicate name(s): {', '.join(dup)}")
        return v

    @model_validator(mode="after")
    def _shapes(self) -> StateSpace:
        n, m = len(self.states), len(self.inputs)
        if len(self.state_units) != n:
            raise ValueError(f"state_units has {len(self.state_units)} entries for {n} states")
        if len(self.input_units) != m:
            raise ValueError(f"input_units has {len(self.input_units)} entries for {m} inputs")
        if len(self.A) != n or any(len(row) != n for row in self.A):
            raise ValueError(f"A must be {n} x {n} (one row and column per state)")
        if len(self.B) != n or any(len(row) != m for row in self.B):
            raise ValueError(f"B must be {n} x {m} (one row per state, one column per input)")
        for name, mat in (("A", self.A), ("B", self.B)):
            for i, row in enumerate(mat):
                for j, x in enumerate(row):
                    if not math.isfinite(x) or abs(x) > MAX_ENTRY:
                        raise ValueError(f"{name}[{i}][{j}] = {x!r} is not a finite number of sensible size")
        lon = [s for s in LON_CANONICAL if s in self.states]
        lat = [s for s in LAT_CANONICAL if s in self.states]
        for axis, have, full in (("longitudinal", lon, LON_CANONICAL), ("lateral", lat, LAT_CANONICAL)):
            if have and len(have) < 4:
                missing = ", ".join(s for s in full if s not in have)
                raise ValueError(f"the {axis} states are incomplete: missing {missing}")
        if not lon and not lat:
            raise ValueError(
                "no canonical states: name them u, alpha, q, theta (longitudinal) and/or beta, p, r, phi (lateral)"
            )
        for names, units, table, what in (
            (self.states, self.state_units, _STATE_UNITS, "state"),
            (self.inputs, self.input_units, _INPUT_UNITS, "input"),
        ):
            for name, unit in zip(names, units, strict=True):
                _factor(unit, table.get(name), f"{what} {name!r}")
        return self

    def has(self, axis: str) -> bool:
        canon = LON_CANONICAL if axis == "lon" else LAT_CANONICAL
        return all(s in self.states for s in canon)


def _factor(unit: str, internal: str | None, what: str) -> float:
    """Multiplier from ``unit`` to the internal unit (``internal``, or by dimension)."""
    try:
        q = Q_(1.0, ureg.Unit("dimensionless" if unit in ("norm", "") else unit))
    except Exception:  # pint raises several unrelated types for a bad unit
        raise ValueError(f"{what}: unknown unit {unit!r}") from None
    target = internal or _BY_DIMENSION.get(str(q.dimensionality))
    if target is None:
        return 1.0  # an extra state of another dimension (e.g. rpm) stays in its own unit
    try:
        return float(q.to(target).magnitude)
    except Exception:
        raise ValueError(f"{what}: {unit!r} is not a unit of {target}") from None


def internal_matrices(ss: StateSpace) -> tuple[np.ndarray, np.ndarray]:
    """A and B with states and inputs in internal units (ft/s, rad, rad/s, ft)."""
    sx = np.array([_factor(u, _STATE_UNITS.get(s), s) for s, u in zip(ss.states, ss.state_units, strict=True)])
    su = np.array([_factor(u, _INPUT_UNITS.get(s), s) for s, u in zip(ss.inputs, ss.input_units, strict=True)])
    A = np.asarray(ss.A, dtype=float)
    B = np.asarray(ss.B, dtype=float).reshape(len(ss.states), len(ss.inputs))
    # x_int = Sx x, u_int = Su u  ->  A_int = Sx A Sx^-1, B_int = Sx B Su^-1
    return (sx[:, None] * A) / sx[None, :], (sx[:, None] * B) / su[None, :]


def split_kinematic(states: list[str], A: np.ndarray) -> tuple[list[int], float]:
    """Indices of the dynamic (non-kinematic) states, and the largest change of their
    eigenvalues caused by dropping the kinematic ones (1/s)."""
    keep = [i for i, s in enumerate(states) if s not in KINEMATIC]
    if len(keep) == len(states):
        return keep, 0.0
    full = np.linalg.eigvals(A)
    reduced = np.linalg.eigvals(A[np.ix_(keep, keep)])
    # every reduced root against the nearest full root (the kinematic ones sit near zero)
    shift = max((float(np.min(np.abs(full - lam))) for lam in reduced), default=0.0)
    return keep, shift


def axis_model_parts(
    ss: StateSpace, A: np.ndarray, B: np.ndarray, axis: str, alpha0: float
) -> tuple[np.ndarray, np.ndarray, tuple[str, ...], tuple[str, ...], tuple[str, ...], float]:
    """(A, B, states, inputs, foreign states, kinematic shift) of one axis's model.

    States: the axis's canonical states, the other axis's canonical states, then the
    extra dynamic states; p and r in stability axes. Inputs: the axis's surfaces first
    (elevator, throttle; or aileron, rudder), then the rest.
    """
    keep, shift = split_kinematic(ss.states, A)
    names = [ss.states[i] for i in keep]
    A = A[np.ix_(keep, keep)]
    B = B[keep]
    if ss.axes == "body" and "p" in names:
        A, B = _body_to_stability_rates(A, B, names.index("p"), names.index("r"), alpha0)
    own, theirs = (LON_CANONICAL, LAT_CANONICAL) if axis == "longitudinal" else (LAT_CANONICAL, LON_CANONICAL)
    other = tuple(s for s in theirs if s in names)
    order = [*own, *other, *(s for s in names if s not in own and s not in other)]
    idx = [names.index(s) for s in order]
    first = ("elevator", "throttle") if axis == "longitudinal" else ("aileron", "rudder")
    u_order = [*(u for u in first if u in ss.inputs), *(u for u in ss.inputs if u not in first)]
    jdx = [ss.inputs.index(u) for u in u_order]
    return A[np.ix_(idx, idx)], B[np.ix_(idx, jdx)], tuple(order), tuple(u_order), other, shift


def _body_to_stability_rates(
    A: np.ndarray, B: np.ndarray, ip: int, ir: int, alpha0: float
) -> tuple[np.ndarray, np.ndarray]:
    c, s = math.cos(alpha0), math.sin(alpha0)
    T = np.eye(A.shape[0])
    T[ip, ip], T[ip, ir], T[ir, ip], T[ir, ir] = c, s, -s, c  # p_s = c p + s r, r_s = -s p + c r
    return T @ A @ T.T, T @ B  # T is a rotation: T^-1 = T^T
