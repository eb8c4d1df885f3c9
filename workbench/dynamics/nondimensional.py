"""Dimensional derivatives (CR-2144 style) to the equivalent non-dimensional ``aero`` set.

A ``dimensional`` block (body or stability axes, starred ``X_u*``, ``Z_u*``, ``M_u*``
with thrust and Mach effects inside, primed ``L'``, ``N'`` or not) holds the dynamic
pressure, mass and inertias of its condition inside every number. This module finds the
stability-axis non-dimensional derivatives that give, at that same condition (its V,
q̄, mass, S, c̄, b, inertias and trim α), exactly the linear model the dimensional set
gives (``workbench.dynamics.linear_model``), so that they can be held while a sweep re-scales
the condition:

1. body -> stability axes, a rotation by the trim angle of attack: forces and moments
   ``F_s = R F_b`` and perturbations ``x_b = R^T x_s`` with ``R = [[c, s], [-s, c]]``,
   so velocity and acceleration derivatives transform as ``R J R^T``, the q and control
   derivatives of the forces as ``R F``, the moment rows as ``M R^T`` (the small-
   disturbance equations in general body axes, Etkin & Reid, *Dynamics of Flight*, 3rd
   ed., ch. 4); the CR-2144 blanks X_udot ... are filled by
   ``linear_model.acceleration_derivatives``, whose alpha_dot reading leaves no u_dot or
   X_wdot term in stability axes;
2. primed ``L'``, ``N'`` are un-primed with the inertias of their axes,
   ``[L, N] = [[1, -Ixz/Ixx], [-Ixz/Izz, 1]] [L', N']`` (the definition of the primed
   derivatives in CR-2144, inverted), and the physical moments ``Ixx L``, ``Izz N`` rotated;
3. the workbench's own non-dimensional -> dimensional formulas (``linear_model.lon_aero_stack``
   and ``lat_aero_stack``: the dimensional stability derivatives of Roskam, *Airplane Flight
   Dynamics* Part I, ch. 5, and Etkin & Reid ch. 4) are inverted term by term.

What the dimensional set does not determine, and is therefore assumed (stated in every
result that uses the conversion):

- trim lift ``CL = W cos(gamma0) / (q̄ S)``;
- the speed derivatives: the starred ``X_u*`` (thrust and Mach effects included) is
  carried by the trim drag, ``CD = -m V X_u / (2 q̄ S)`` with ``CD_u = 0`` and no thrust
  derivative (``CTx_u`` omitted: the aero form then reads thrust as independent of
  speed), so at the condition X_u is exact; at another speed the speed damping becomes
  ``-q̄ S 2 CD / (m V)``, i.e. the starred thrust and Mach effects of the condition are
  held as an equivalent drag coefficient. ``Z_u*`` and ``M_u*`` give ``CL_u`` and
  ``Cm_u`` (per u/V, not per Mach), held likewise. The split of ``-m Z_alpha/(q̄ S)``
  into ``CL_alpha + CD`` follows from that CD;
- a body-axis ``X_q`` (CR-2144 leaves it blank: zero) has, with the normal force's
  ``Z_q``, a component along the stability x axis: it becomes ``CD_q`` (Etkin & Reid's
  ``C_xq = -CD_q``).

A set that the aero form cannot represent is refused with the term named (an explicit
stability-axis ``X_udot``, ``X_wdot``, ``Z_udot`` or ``M_udot``; the aero form has none),
as is a set without the inertias or geometry the conversion needs. Nothing is
approximated silently.
"""

from __future__ import annotations

import math
from dataclasses import dataclass, replace

import numpy as np

from workbench.aircraft.loader import Aircraft, FlightCondition, Inertia
from workbench.dynamics.linear_model import acceleration_derivatives
from workbench.errors import InputError

__all__ = ["Conversion", "to_nondimensional", "converted_condition", "CONVERSION_ASSUMPTIONS"]

#: what a converted set assumes beyond the condition's own data (see the module docstring)
CONVERSION_ASSUMPTIONS = (
    "trim CL = W cos(gamma0)/(qbar S) at the condition",
    "starred X_u* (thrust and Mach effects) carried by an equivalent trim drag CD = -m V X_u/(2 qbar S), "
    "CD_u = 0, thrust independent of speed (no CTx_u): X_u exact at the condition, elsewhere -qbar S 2 CD/(m V)",
    "Z_u*, M_u* held as CL_u, Cm_u (per u/V, not re-scaled with Mach); the stability-axis X_q "
    "(body-axis X_q and Z_q rotated) held as CD_q",
)


@dataclass(frozen=True)
class Conversion:
    """The equivalent stability-axis ``aero`` set of a dimensional condition."""

    aero: dict[str, float]
    notes: tuple[str, ...]


def _rotation(fc: FlightCondition, axes: str) -> np.ndarray:
    """Body -> stability rotation of (x, z) vectors (identity for stability-axis data)."""
    if axes != "body":
        return np.eye(2)
    c, s = math.cos(fc.alpha0), math.sin(fc.alpha0)
    return np.array([[c, s], [-s, c]])


def _inertia(ac: Aircraft, fc: FlightCondition, why: str) -> Inertia:
    if fc.inertia is None:
        raise InputError(
            f"missing required value (needed to convert the dimensional derivatives to non-dimensional ones: {why})",
            file=ac.path or ac.id,
            condition=fc.id,
            key="inertia",
        )
    return fc.inertia


def _geometry(ac: Aircraft, fc: FlightCondition, name: str) -> float:
    value = getattr(ac, name)
    if value is None:
        raise InputError(
            "missing required value (needed to convert the dimensional derivatives to non-dimensional ones)",
            file=ac.path or ac.id,
            condition=fc.id,
            key=f"geometry.{name}",
        )
    return float(value)


# ------------------------------------------------------------------ longitudinal


def _stability_lon(d: dict, fc: FlightCondition) -> dict[str, float]:
    """Stability-axis dimensional longitudinal derivatives (per unit mass, per Iyy)."""
    R = _rotation(fc, d["axes"])
    c, s = R[0, 0], R[0, 1]
    U0, W0 = fc.V * c, fc.V * s
    acc, _notes = acceleration_derivatives(d, U0, W0)
    J = R @ np.array([[d["X_u"], d["X_w"]], [d["Z_u"], d["Z_w"]]]) @ R.T
    D = R @ np.array([[acc["X_udot"], acc["X_wdot"]], [acc["Z_udot"], d["Z_wdot"]]]) @ R.T
    Fq = R @ np.array([d["X_q"], d["Z_q"]])
    Fde = R @ np.array([d.get("X_de", 0.0), d.get("Z_de", 0.0)])
    Mv = np.array([d["M_u"], d["M_w"]]) @ R.T
    Md = np.array([acc["M_udot"], d["M_wdot"]]) @ R.T
    return {
        "X_u": J[0, 0], "X_w": J[0, 1], "Z_u": J[1, 0], "Z_w": J[1, 1],
        "X_udot": D[0, 0], "X_wdot": D[0, 1], "Z_udot": D[1, 0], "Z_wdot": D[1, 1],
        "X_q": Fq[0], "Z_q": Fq[1], "X_de": Fde[0], "Z_de": Fde[1],
        "M_u": Mv[0], "M_w": Mv[1], "M_udot": Md[0], "M_wdot": Md[1], "M_q": d["M_q"], "M_de": d.get("M_de", 0.0),
    }  # fmt: skip


def _unrepresentable(ac: Aircraft, fc: FlightCondition, s: dict[str, float]) -> None:
    """Refuse stability-axis acceleration terms the aero form does not have."""
    ref = {"X_udot": s["Z_wdot"], "X_wdot": s["Z_wdot"], "Z_udot": s["Z_wdot"], "M_udot": s["M_wdot"]}
    for key, r in ref.items():
        if abs(s[key]) > 1e-9 * abs(r) + 1e-15:  # zero but for rounding when representable
            raise InputError(
                f"the stability-axis {key} = {s[key]:.6g} of this set has no non-dimensional counterpart "
                "(the aero form has no u_dot or X w_dot term), so the set cannot be converted exactly",
                file=ac.path or ac.id,
                condition=fc.id,
                key=f"dimensional.{key}",
            )


def _lon_aero(ac: Aircraft, fc: FlightCondition) -> dict[str, float]:
    """Invert ``linear_model.lon_aero_stack`` at the condition."""
    d = fc.dimensional or {}
    s = _stability_lon(d, fc)
    _unrepresentable(ac, fc, s)
    m, U, qS = fc.mass, fc.V, fc.qbar * ac.S
    c = _geometry(ac, fc, "cbar")
    Iyy = _inertia(ac, fc, "Iyy").Iyy
    CL1 = fc.weight * math.cos(fc.gamma0) / qS
    CD1 = -m * U * s["X_u"] / (2 * qS)
    lift, pitch = -2 * m * U / (qS * c), 2 * Iyy * U / (qS * c * c)
    return {
        "CL": CL1,
        "CD": CD1,
        "CD_u": 0.0,
        "CL_u": -m * U * s["Z_u"] / qS - 2 * CL1,
        "Cm_u": Iyy * U * s["M_u"] / (qS * c),
        "CL_alpha": -m * U * s["Z_w"] / qS - CD1,
        "CD_alpha": CL1 - m * U * s["X_w"] / qS,
        "Cm_alpha": Iyy * U * s["M_w"] / (qS * c),
        "CL_alphadot": lift * U * s["Z_wdot"],
        "Cm_alphadot": pitch * U * s["M_wdot"],
        "CL_q": lift * s["Z_q"],
        "CD_q": lift * s["X_q"],
        "Cm_q": pitch * s["M_q"],
        "CL_de": -m * s["Z_de"] / qS,
        "CD_de": -m * s["X_de"] / qS,
        "Cm_de": Iyy * s["M_de"] / (qS * c),
    }


# ---------------------------------------------------------------------- lateral

_LAT_COLUMNS = ("beta", "p", "r", "da", "dr")


def _physical_moments(ac: Aircraft, fc: FlightCondition, d: dict) -> tuple[np.ndarray, np.ndarray]:
    """Rolling and yawing moments (lbf ft per unit of beta, p, r, da, dr) in the data's axes."""
    L = np.array([d.get(f"L_{k}", 0.0) for k in _LAT_COLUMNS])
    N = np.array([d.get(f"N_{k}", 0.0) for k in _LAT_COLUMNS])
    i = _inertia(ac, fc, "Ixx, Izz, Ixz").rotated(fc.alpha0, d["axes"])
    if d.get("primed"):
        L, N = L - i.Ixz / i.Ixx * N, N - i.Ixz / i.Izz * L
    return i.Ixx * L, i.Izz * N


def _to_stability_rates(R: np.ndarray, row: np.ndarray) -> np.ndarray:
    """A row over (beta, p_b, r_b, da, dr) as a row over (beta, p_s, r_s, da, dr)."""
    out = row.copy()
    out[1:3] = row[1:3] @ R.T
    return out


def _lat_aero(ac: Aircraft, fc: FlightCondition) -> dict[str, float]:
    """Invert ``linear_model.lat_aero_stack`` at the condition."""
    d = fc.dimensional or {}
    R = _rotation(fc, d["axes"])
    m, U, qS = fc.mass, fc.V, fc.qbar * ac.S
    b = _geometry(ac, fc, "b")
    Lb, Nb = _physical_moments(ac, fc, d)
    Ls = _to_stability_rates(R, R[0, 0] * Lb + R[0, 1] * Nb)
    Ns = _to_stability_rates(R, R[1, 0] * Lb + R[1, 1] * Nb)
    Y = _to_stability_rates(R, np.array([d["Y_v"] * U, d["Y_p"], d["Y_r"], d.get("Y_da", 0.0), d.get("Y_dr", 0.0)]))
    per = np.array([1.0, 2 * U / b, 2 * U / b, 1.0, 1.0])  # per rad, per p*b/2V, r*b/2V
    out: dict[str, float] = {}
    for prefix, row, scale in (("CY", Y, m / qS), ("Cl", Ls, 1 / (qS * b)), ("Cn", Ns, 1 / (qS * b))):
        for k, v in zip(_LAT_COLUMNS, row * per * scale):
            out[f"{prefix}_{k}"] = float(v)
    return out


# ------------------------------------------------------------------------ public


def to_nondimensional(ac: Aircraft, fc: FlightCondition) -> Conversion:
    """The stability-axis non-dimensional derivatives equivalent to ``fc.dimensional``."""
    if fc.dimensional is None:
        raise ValueError(f"condition {fc.id!r} has no dimensional derivatives")
    aero: dict[str, float] = {}
    if fc.has_longitudinal:
        aero |= {k: float(v) for k, v in _lon_aero(ac, fc).items()}
    if fc.has_lateral:
        aero |= _lat_aero(ac, fc)
    axes = fc.dimensional["axes"]
    primed = ", primed L', N' un-primed" if fc.dimensional.get("primed") else ""
    note = (
        f"dimensional derivatives ({axes} axes{primed}) converted to stability-axis non-dimensional ones at "
        f"condition {fc.id} (V {fc.V:.6g} ft/s, qbar {fc.qbar:.6g} lbf/ft^2, W {fc.weight:.6g} lbf) "
        "and held non-dimensionally"
    )
    notes = [note, *CONVERSION_ASSUMPTIONS]
    if fc.has_longitudinal:  # the reading of blank acceleration columns the dimensional model makes
        R = _rotation(fc, axes)
        notes += acceleration_derivatives(fc.dimensional, fc.V * R[0, 0], fc.V * R[0, 1])[1]
    if aero.get("CD", 1.0) <= 0.0:
        notes.append(
            f"the equivalent trim drag CD = {aero['CD']:.4g} is not positive (stability-axis X_u* >= 0): "
            "exact at the condition, but the speed damping it gives at other points is not physical"
        )
    return Conversion(aero, tuple(notes))


def converted_condition(ac: Aircraft, fc: FlightCondition) -> FlightCondition:
    """``fc`` with its dimensional block replaced by the equivalent ``aero`` set."""
    conv = to_nondimensional(ac, fc)
    return replace(fc, aero=conv.aero, dimensional=None, derivation=(*fc.derivation, *conv.notes))
