"""Stacked linear models of sweep points: the formulas of ``linear_model._lon_aero`` and
``_lat_aero`` written over arrays, giving ``A[N, 4, 4]`` and ``B[N, 4, m]`` in the canonical
states (tested against the per-condition models)."""

from __future__ import annotations

from dataclasses import dataclass

import numpy as np

from .aircraft import Aircraft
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
    m, U, qS, c = P.mass, P.V, P.qbar * ac.S, ac.cbar
    Iyy = P.inertia["Iyy"]
    CL1, CD1 = d["CL"], d["CD"]
    CLu = d["CL_u"] if "CL_u" in d else P.mach * d.get("CL_M", 0.0)
    CDu = d["CD_u"] if "CD_u" in d else P.mach * d.get("CD_M", 0.0)
    Cmu = d["Cm_u"] if "Cm_u" in d else P.mach * d.get("Cm_M", 0.0)
    Xu = -qS * (CDu + 2 * CD1) / (m * U)
    if "CTx_u" in d:
        CTx1 = CD1 + P.weight * np.sin(P.gamma0) / qS
        Xu = Xu + qS * (d["CTx_u"] + 2 * CTx1) / (m * U)
    Mu = qS * c * Cmu / (Iyy * U)
    if "CmT_u" in d:
        Mu = Mu + qS * c * d["CmT_u"] / (Iyy * U)
    Xa = -qS * (d["CD_alpha"] - CL1) / m
    Zu = -qS * (CLu + 2 * CL1) / (m * U)
    Za = -qS * (d["CL_alpha"] + CD1) / m
    Zad = -qS * c * d["CL_alphadot"] / (2 * m * U)
    Zq = -qS * c * d["CL_q"] / (2 * m * U)
    Ma = qS * c * d["Cm_alpha"] / Iyy
    Mad = qS * c * c * d["Cm_alphadot"] / (2 * Iyy * U)
    Mq = qS * c * c * d["Cm_q"] / (2 * Iyy * U)
    zero = np.zeros(n)
    Xq = -qS * c * d.get("CD_q", zero) / (2 * m * U)
    Xde = -qS * d.get("CD_de", zero) / m
    Zde = -qS * d.get("CL_de", zero) / m
    Mde = qS * c * d.get("Cm_de", zero) / Iyy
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


def _moments(d: dict[str, np.ndarray], prefix: str, qSb: np.ndarray, b: float, U: np.ndarray, I: np.ndarray):
    z = np.zeros_like(U)
    return (
        qSb * d[f"{prefix}_beta"] / I,
        qSb * b * d[f"{prefix}_p"] / (2 * I * U),
        qSb * b * d[f"{prefix}_r"] / (2 * I * U),
        qSb * d.get(f"{prefix}_da", z) / I,
        qSb * d.get(f"{prefix}_dr", z) / I,
    )


def lateral(ac: Aircraft, P: Points) -> StackedModel:
    d, n = P.aero, P.size
    assert ac.b is not None
    m, U, qS, b = P.mass, P.V, P.qbar * ac.S, ac.b
    zero = np.zeros(n)
    Yv = qS * d["CY_beta"] / (m * U)
    Yp = qS * b * d["CY_p"] / (2 * m * U)
    Yr = qS * b * d["CY_r"] / (2 * m * U)
    Yda = qS * d.get("CY_da", zero) / m
    Ydr = qS * d.get("CY_dr", zero) / m
    i = P.inertia
    L = _moments(d, "Cl", qS * b, b, U, i["Ixx"])
    N = _moments(d, "Cn", qS * b, b, U, i["Izz"])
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
