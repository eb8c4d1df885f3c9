"""Stacked linear models of sweep points: ``A[N, 4, 4]`` and ``B[N, 4, m]`` in the canonical
states, from the dimensional derivatives of ``linear_model.lon_derivatives`` and
``lat_derivatives`` evaluated over arrays (the same formulas as a single condition's model;
tested against the per-condition models)."""

from __future__ import annotations

from dataclasses import dataclass

import numpy as np

from .aircraft import Aircraft
from .linear_model import lat_derivatives, lon_derivatives
from .sweep import Points
from .units import G0

__all__ = ["StackedModel", "longitudinal", "lateral"]


@dataclass(frozen=True)
class StackedModel:
    axis: str
    A: np.ndarray  # [N, 4, 4]
    B: np.ndarray  # [N, 4, m]
    V: np.ndarray  # [N]
    alpha0: np.ndarray  # [N]
    derivatives: dict[str, np.ndarray]  # longitudinal: Za, Zq, Zde, Ma, Mq, Mde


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
