"""Stacked linear models of sweep points: ``A[N, 4, 4]`` and ``B[N, 4, m]`` in the canonical
states, from the dimensional derivatives of ``linear_model.lon_derivatives`` and
``lat_derivatives`` evaluated over arrays (the same formulas as a single condition's model;
tested against the per-condition models)."""

from __future__ import annotations

import dataclasses
from collections.abc import Sequence
from dataclasses import dataclass

import numpy as np

from .aircraft import Aircraft
from .linear_model import LAT_STATES, LON_STATES, LinearModel, lat_derivatives, lon_derivatives
from .sweep import Points
from .units import G0

__all__ = ["StackedModel", "longitudinal", "lateral"]


@dataclass(frozen=True)
class StackedModel:
    """N linear models of one axis with the same states and inputs: ``A[N, n, n]``,
    ``B[N, n, m]``; every per-point quantity is an array of shape [N]. A single condition
    is the stack of one (:meth:`of`); :meth:`model` gives point ``i`` back as a
    :class:`LinearModel`."""

    axis: str
    A: np.ndarray  # [N, n, n]
    B: np.ndarray  # [N, n, m]
    V: np.ndarray  # [N]
    alpha0: np.ndarray  # [N]
    derivatives: dict[str, np.ndarray]  # longitudinal: Za, Zq, Zde, Ma, Mq, Mde, each [N]
    states: tuple[str, ...] = ()  # () means the canonical states of the axis
    inputs: tuple[str, ...] = ()  # () means the canonical inputs of the axis
    gamma0: np.ndarray | float = 0.0
    foreign_states: tuple[str, ...] = ()
    loop_states: tuple[str, ...] = ()

    def __post_init__(self) -> None:
        if not self.states:
            object.__setattr__(self, "states", LON_STATES if self.axis == "longitudinal" else LAT_STATES)
        if not self.inputs:
            object.__setattr__(self, "inputs", ("elevator",) if self.axis == "longitudinal" else ("aileron", "rudder"))

    @property
    def size(self) -> int:
        return int(self.A.shape[0])

    @classmethod
    def of(cls, models: Sequence[LinearModel]) -> StackedModel:
        """The stack of equal-size ``models`` (same axis, states and inputs)."""
        first = models[0]
        for m in models[1:]:
            if (m.axis, m.states, m.inputs, m.loop_states, m.foreign_states) != (
                first.axis, first.states, first.inputs, first.loop_states, first.foreign_states
            ):
                raise ValueError("a stack holds models of the same axis, states and inputs")
        arr = lambda f: np.array([f(m) for m in models], dtype=float)  # noqa: E731
        return cls(
            first.axis,
            np.stack([m.A for m in models]),
            np.stack([m.B for m in models]),
            arr(lambda m: m.V),
            arr(lambda m: m.alpha0),
            {k: arr(lambda m, k=k: m.derivatives[k]) for k in first.derivatives},
            first.states,
            first.inputs,
            arr(lambda m: m.gamma0),
            first.foreign_states,
            first.loop_states,
        )

    def model(self, i: int, template: LinearModel | None = None) -> LinearModel:
        """Point ``i`` as a :class:`LinearModel`; ``template`` supplies what a stack does
        not carry (source, assumptions, thrust input)."""
        gamma0 = float(np.broadcast_to(self.gamma0, (self.size,))[i])
        derivs = {k: float(v[i]) for k, v in self.derivatives.items()}
        base = dict(
            axis=self.axis, A=self.A[i], B=self.B[i], states=self.states, inputs=self.inputs, V=float(self.V[i]),
            alpha0=float(self.alpha0[i]), gamma0=gamma0, derivatives=derivs, foreign_states=self.foreign_states,
            loop_states=self.loop_states,
        )
        if template is not None:
            return dataclasses.replace(template, **base)
        return LinearModel(source="stack", **base)


def _solve_lower(E_diag: np.ndarray, E_off: np.ndarray, A: np.ndarray, B: np.ndarray) -> tuple[np.ndarray, np.ndarray]:
    E = np.zeros_like(A)
    E[:] = np.eye(4)
    E[:, 1, 1] = E_diag
    E[:, 2, 1] = E_off
    return np.linalg.solve(E, A), np.linalg.solve(E, B)


def longitudinal(ac: Aircraft, P: Points) -> StackedModel:
    d, n = P.aero, P.size
    assert ac.cbar is not None
    U = P.V
    k = lon_derivatives(d, P.mass, U, P.qbar * ac.S, ac.cbar, P.inertia["Iyy"], P.mach, P.weight, P.gamma0)
    zero = np.zeros(n)
    Xu, Xa, Xq, Zu, Za, Zad, Zq = (k[name] + zero for name in ("Xu", "Xa", "Xq", "Zu", "Za", "Zad", "Zq"))
    Mu, Ma, Mad, Mq, Xde, Zde, Mde = (k[name] + zero for name in ("Mu", "Ma", "Mad", "Mq", "Xde", "Zde", "Mde"))
    th1 = P.gamma0
    A = np.zeros((n, 4, 4))
    A[:, 0] = np.stack([Xu, Xa, Xq, np.full(n, -G0 * np.cos(th1))], axis=1)
    A[:, 1] = np.stack([Zu, Za, U + Zq, np.full(n, -G0 * np.sin(th1))], axis=1)
    A[:, 2] = np.stack([Mu, Ma, Mq, zero], axis=1)
    A[:, 3, 2] = 1.0
    B = np.stack([Xde, Zde, Mde, zero], axis=1)[:, :, None]
    A, B = _solve_lower(U - Zad, -Mad, A, B)
    derivs = {"Za": Za, "Zq": Zq, "Zde": Zde, "Ma": Ma, "Mq": Mq, "Mde": Mde}
    return StackedModel("longitudinal", A, B, U, P.alpha0, derivs)


def lateral(ac: Aircraft, P: Points) -> StackedModel:
    d, n = P.aero, P.size
    assert ac.b is not None
    m, U, qS, b = P.mass, P.V, P.qbar * ac.S, ac.b
    zero = np.zeros(n)
    i = P.inertia
    Y, L, N = (tuple(x + zero for x in row) for row in lat_derivatives(d, m, U, qS, b, i["Ixx"], i["Izz"]))
    Yv, Yp, Yr, Yda, Ydr = Y
    th0 = P.gamma0
    A: np.ndarray = np.zeros((n, 4, 4))
    A[:, 0] = np.stack([Yv, Yp / U, (Yr - U) / U, G0 * np.cos(th0) / U], axis=1)
    A[:, 1, :3] = np.stack(L[:3], axis=1)
    A[:, 2, :3] = np.stack(N[:3], axis=1)
    A[:, 3, 1] = 1.0
    A[:, 3, 2] = np.tan(th0)
    B: np.ndarray = np.zeros((n, 4, 2))
    B[:, 0] = np.stack([Yda / U, Ydr / U], axis=1)
    B[:, 1] = np.stack(L[3:], axis=1)
    B[:, 2] = np.stack(N[3:], axis=1)
    E = np.zeros((n, 4, 4))
    E[:] = np.eye(4)
    E[:, 1, 2] = -i["Ixz"] / i["Ixx"]
    E[:, 2, 1] = -i["Ixz"] / i["Izz"]
    A, B = np.linalg.solve(E, A), np.linalg.solve(E, B)
    # stability-axis bank angle -> body-axis bank angle: phi_b = phi_s cos(gamma0)/cos(theta0)
    k = np.cos(P.gamma0) / np.cos(P.alpha0 + P.gamma0)
    A[:, 3, :] *= k[:, None]
    A[:, :, 3] /= k[:, None]
    B[:, 3, :] *= k[:, None]
    return StackedModel("lateral", A, B, U, P.alpha0, {})
