"""Linear small-perturbation models of one flight condition, in canonical states.

Either derivative form of the aircraft file (non-dimensional stability-axis ``aero``, or
CR-2144/CR-96008 ``dimensional`` in body or stability axes) is turned into the same
canonical state space, so that everything downstream (modes, transfer functions,
metrics) is written once:

- longitudinal ``x = [u, alpha, q, theta]``: airspeed perturbation (ft/s), angle of
  attack (rad), pitch rate (rad/s), pitch attitude (rad); input ``[elevator]`` (rad);
- lateral-directional ``x = [beta, p, r, phi]``: sideslip (rad), roll and yaw rate
  about the *stability* axes (rad/s), and the bank angle ``phi`` of the *body* axes
  (rad, what an attitude indicator shows); inputs ``[aileron, rudder]`` (rad).

Body-axis models are transformed into these states by a similarity transformation
(eigenvalues are unchanged); inertias given in body axes are rotated into the axes of
the derivatives before use — forgetting this makes the 747's Dutch-roll damping 35 %
low (aircraft-data.md, section 2).
"""

from __future__ import annotations

import dataclasses
import math
from dataclasses import dataclass, field
from typing import Any

import control
import numpy as np

from .aircraft import Aircraft, FlightCondition, Inertia
from .errors import InputError
from .state_space import KINEMATIC, LAT_CANONICAL, LON_CANONICAL, axis_model_parts, internal_matrices
from .units import G0

__all__ = [
    "LinearModel",
    "ThrustInput",
    "acceleration_derivatives",
    "lon_derivatives",
    "lat_derivatives",
    "ModelError",
    "longitudinal",
    "lateral",
    "LON_STATES",
    "LAT_STATES",
    "LON_OUTPUTS",
    "LAT_OUTPUTS",
]

LON_STATES = LON_CANONICAL  # (u, alpha, q, theta): ft/s, rad, rad/s, rad
LAT_STATES = LAT_CANONICAL  # (beta, p, r, phi): rad, rad/s (stability axes), rad
LON_OUTPUTS = ("u", "alpha", "theta", "q", "gamma", "nz")
LAT_OUTPUTS = ("beta", "phi", "psi", "p", "r")

OUTPUT_UNITS = {
    "u": "ft/s",
    "alpha": "rad",
    "theta": "rad",
    "q": "rad/s",
    "gamma": "rad",
    "nz": "g",
    "beta": "rad",
    "phi": "rad",
    "psi": "rad",
    "p": "rad/s",
    "r": "rad/s",
}


@dataclass(frozen=True)
class ThrustInput:
    """Thrust as an input of the longitudinal model: ``b`` is the column of x' per lbf of
    thrust change (X_T = 1/m along the stability x axis, Z_T = 0, M_T = z_T/I_yy, through
    the model's mass matrix); the engine is K_T c/(s + c) from throttle rad to lbf."""

    b: np.ndarray  # per lbf, in the model's states
    thrust_per_rad: float  # K_T, lbf/rad
    spool_up: float  # s (c = 1/spool_up)
    note: str

    def engine_tf(self) -> control.TransferFunction:
        c = 1.0 / self.spool_up
        return control.tf([self.thrust_per_rad * c], [1.0, c])


@dataclass(frozen=True)
class LinearModel:
    """x' = A x + B u in canonical states; ``extra_states`` follow the canonical ones."""

    axis: str  # "longitudinal" | "lateral"
    A: np.ndarray
    B: np.ndarray
    states: tuple[str, ...]
    inputs: tuple[str, ...]
    V: float
    alpha0: float
    gamma0: float
    source: str  # "aero" | "dimensional/body" | "dimensional/stability" | "state_space"
    assumptions: tuple[str, ...] = field(default=())
    # stability-axis aerodynamic derivatives for steady manoeuvres (longitudinal only):
    # Za, Zq, Zde (ft/s^2 per rad, per rad/s, per rad: normal force per unit mass, +down),
    # Ma, Mq, Mde (rad/s^2 per rad, per rad/s, per rad); no kinematic terms
    derivatives: dict[str, float] = field(default_factory=dict)
    # the other axis's canonical states, present in a coupled (state-space) model: their
    # roots belong to the other axis and mode identification leaves them to it
    foreign_states: tuple[str, ...] = ()
    # states of closed feedback loops (filters, actuators: sas.py); mode identification
    # gives the airframe as many roots as it has canonical states and the rest to these
    loop_states: tuple[str, ...] = ()
    # the thrust input of a derivative-form model with a ``controls.throttle`` block: not a
    # pilot input (``inputs``), only autothrottle loops (sas.py) drive it
    thrust: ThrustInput | None = None

    @property
    def theta0(self) -> float:
        return self.alpha0 + self.gamma0

    def ss(self) -> control.StateSpace:
        n = self.A.shape[0]
        return control.ss(self.A, self.B, np.eye(n), np.zeros((n, self.B.shape[1])))

    def output(self, name: str) -> tuple[np.ndarray, np.ndarray, np.ndarray, np.ndarray]:
        """(A, B, C, D) of a model whose single output is ``name`` (see ``*_OUTPUTS``)."""
        A, B = self.A, self.B
        n = A.shape[0]
        C = np.zeros((1, n))
        D = np.zeros((1, B.shape[1]))
        if name in self.states:
            C[0, self.states.index(name)] = 1.0
            return A, B, C, D
        if self.axis == "longitudinal" and name == "gamma":
            C[0, 3], C[0, 1] = 1.0, -1.0
            return A, B, C, D
        if self.axis == "longitudinal" and name == "nz":
            # load factor normal to the flight path: n = V*gamma_dot/g = V(q - alpha_dot)/g
            k = self.V / G0
            C[0] = k * (np.eye(n)[2] - A[1])
            D[0] = -k * B[1]
            return A, B, C, D
        if self.axis == "lateral" and name == "psi":
            # heading of the body axes: psi_dot = r_body/cos(theta0), r_body = s p + c r
            s, c = math.sin(self.alpha0), math.cos(self.alpha0)
            row = np.zeros(n + 1)
            row[1], row[2] = s / math.cos(self.theta0), c / math.cos(self.theta0)
            Aa = np.zeros((n + 1, n + 1))
            Aa[:n, :n] = A
            Aa[n] = row
            Ba = np.vstack([B, np.zeros((1, B.shape[1]))])
            Ca = np.zeros((1, n + 1))
            Ca[0, n] = 1.0
            return Aa, Ba, Ca, np.zeros((1, B.shape[1]))
        raise KeyError(name)


def _require(fc: FlightCondition, ac: Aircraft, what: str) -> Inertia:
    if fc.inertia is None:
        raise InputError(f"missing required value (needed for {what})", file=ac.path, condition=fc.id, key="inertia")
    return fc.inertia


class ModelError(ValueError):
    """The derivatives do not give a usable model (e.g. singular mass matrix)."""


def _solve(E: np.ndarray, A: np.ndarray, B: np.ndarray) -> tuple[np.ndarray, np.ndarray]:
    try:
        return np.linalg.solve(E, A), np.linalg.solve(E, B)
    except np.linalg.LinAlgError:
        raise ModelError(
            "the equations of motion are singular (e.g. U - Z_alphadot = 0 or 1 - Z_wdot = 0); check the derivatives"
        ) from None


# ------------------------------------------------------------------ longitudinal


def lon_derivatives(
    d: dict, m: Any, U: Any, qS: Any, c: float, Iyy: Any, mach: Any, weight: Any, gamma0: Any
) -> dict[str, Any]:
    """Stability-axis dimensional longitudinal derivatives (X_u ... M_de, per rad) from the
    non-dimensional ones (Roskam Part I ch. 5; Etkin & Reid ch. 4). Scalars or arrays of
    conditions alike: the sweep (``sweep_models``) stacks them."""
    CL1, CD1 = d["CL"], d["CD"]
    CLu = d.get("CL_u", mach * d.get("CL_M", 0.0))
    CDu = d.get("CD_u", mach * d.get("CD_M", 0.0))
    Cmu = d.get("Cm_u", mach * d.get("Cm_M", 0.0))
    Xu = -qS * (CDu + 2 * CD1) / (m * U)
    if "CTx_u" in d:
        CTx1 = CD1 + weight * np.sin(gamma0) / qS  # X-force balance at trim
        Xu = Xu + qS * (d["CTx_u"] + 2 * CTx1) / (m * U)
    Mu = qS * c * Cmu / (Iyy * U)  # trimmed: Cm1 = 0
    if "CmT_u" in d:
        Mu = Mu + qS * c * d["CmT_u"] / (Iyy * U)
    return {
        "Xu": Xu,
        "Xa": -qS * (d["CD_alpha"] - CL1) / m,
        "Xq": -qS * c * d.get("CD_q", 0.0) / (2 * m * U),  # Etkin & Reid's C_xq = -CD_q (usually negligible)
        "Zu": -qS * (CLu + 2 * CL1) / (m * U),
        "Za": -qS * (d["CL_alpha"] + CD1) / m,
        "Zad": -qS * c * d["CL_alphadot"] / (2 * m * U),
        "Zq": -qS * c * d["CL_q"] / (2 * m * U),
        "Mu": Mu,
        "Ma": qS * c * d["Cm_alpha"] / Iyy,
        "Mad": qS * c * c * d["Cm_alphadot"] / (2 * Iyy * U),
        "Mq": qS * c * c * d["Cm_q"] / (2 * Iyy * U),
        "Xde": -qS * d.get("CD_de", 0.0) / m,
        "Zde": -qS * d.get("CL_de", 0.0) / m,
        "Mde": qS * c * d.get("Cm_de", 0.0) / Iyy,
    }


def lat_derivatives(d: dict, m: Any, U: Any, qS: Any, b: float, Ixx: Any, Izz: Any) -> tuple[tuple, tuple, tuple]:
    """(Y, L, N) stability-axis dimensional lateral derivatives, each (beta, p, r, da, dr),
    from the non-dimensional ones; scalars or arrays alike (see :func:`lon_derivatives`)."""
    Y = (
        qS * d["CY_beta"] / (m * U),
        qS * b * d["CY_p"] / (2 * m * U),
        qS * b * d["CY_r"] / (2 * m * U),
        qS * d.get("CY_da", 0.0) / m,
        qS * d.get("CY_dr", 0.0) / m,
    )

    def moment(prefix: str, I: Any) -> tuple:
        return (
            qS * b * d[f"{prefix}_beta"] / I,
            qS * b * b * d[f"{prefix}_p"] / (2 * I * U),
            qS * b * b * d[f"{prefix}_r"] / (2 * I * U),
            qS * b * d.get(f"{prefix}_da", 0.0) / I,
            qS * b * d.get(f"{prefix}_dr", 0.0) / I,
        )

    return Y, moment("Cl", Ixx), moment("Cn", Izz)


def _thrust_input(ac: Aircraft, fc: FlightCondition, E: np.ndarray, s: float, c: float) -> ThrustInput | None:
    """The thrust column (per lbf) of a derivative-form model whose condition has a
    ``controls.throttle`` block; ``E`` is the model's mass matrix, (c, s) = (cos, sin) of the
    angle from the derivative x axis to the stability x axis (the thrust line)."""
    th = fc.controls.throttle if fc.controls is not None else None
    if th is None:
        return None
    Iyy = _require(fc, ac, "the throttle's pitching moment M_T = z_T/I_yy").Iyy
    raw = np.array([c / fc.mass, s / fc.mass, th.thrust_line_z / Iyy, 0.0])
    note = (
        f"throttle: thrust along the stability x axis (X_T = 1/m, Z_T = 0), M_T = z_T/I_yy with "
        f"z_T = {th.thrust_line_z:.4g} ft (+ below the c.g.); engine K_T c/(s + c), K_T = "
        f"{th.thrust_per_rad:.6g} lbf/rad, spool-up {th.spool_up:.4g} s"
    )
    try:
        b = np.linalg.solve(E, raw)
    except np.linalg.LinAlgError:
        raise ModelError("the equations of motion are singular; check the derivatives") from None
    return ThrustInput(b, th.thrust_per_rad, th.spool_up, note)


def _lon_aero(ac: Aircraft, fc: FlightCondition) -> LinearModel:
    d = fc.aero or {}
    assert ac.cbar is not None
    U = fc.V
    Iyy = _require(fc, ac, "the longitudinal aero set").Iyy  # Iyy is the same in body and stability axes
    th1 = fc.gamma0  # stability axes: the x axis is along the trim velocity
    assumptions = [] if "CTx_u" in d else ["thrust independent of speed (no CTx_u given)"]
    k = lon_derivatives(d, fc.mass, U, fc.qbar * ac.S, ac.cbar, Iyy, fc.mach, fc.weight, fc.gamma0)
    Xu, Xa, Xq, Zu, Za, Zad, Zq = (float(k[n]) for n in ("Xu", "Xa", "Xq", "Zu", "Za", "Zad", "Zq"))
    Mu, Ma, Mad, Mq, Xde, Zde, Mde = (float(k[n]) for n in ("Mu", "Ma", "Mad", "Mq", "Xde", "Zde", "Mde"))
    E = np.array([[1, 0, 0, 0], [0, U - Zad, 0, 0], [0, -Mad, 1, 0], [0, 0, 0, 1.0]])
    A = np.array(
        [
            [Xu, Xa, Xq, -G0 * math.cos(th1)],
            [Zu, Za, U + Zq, -G0 * math.sin(th1)],
            [Mu, Ma, Mq, 0.0],
            [0.0, 0.0, 1.0, 0.0],
        ]
    )
    B = np.array([[Xde], [Zde], [Mde], [0.0]])
    A, B = _solve(E, A, B)
    thrust = _thrust_input(ac, fc, E, 0.0, 1.0)
    derivs = {"Za": Za, "Zq": Zq, "Zde": Zde, "Ma": Ma, "Mq": Mq, "Mde": Mde}
    return LinearModel(
        "longitudinal", A, B, LON_STATES, ("elevator",), U, fc.alpha0, fc.gamma0, "aero", tuple(assumptions), derivs,
        thrust=thrust,
    )


def _trim_velocity(fc: FlightCondition, axes: str) -> tuple[float, float, float]:
    """(U0, W0, theta0) of the derivative axes."""
    if axes == "body":
        return fc.V * math.cos(fc.alpha0), fc.V * math.sin(fc.alpha0), fc.theta0
    return fc.V, 0.0, fc.gamma0


def acceleration_derivatives(d: dict, U0: float, W0: float) -> tuple[dict[str, float], list[str]]:
    """X_udot, X_wdot, Z_udot, M_udot of a dimensional set in its axes (trim velocity U0, W0),
    with the assumption made when the set leaves them blank."""
    assumptions: list[str] = []
    udot = {k: d.get(k) for k in ("X_udot", "X_wdot", "Z_udot", "M_udot")}
    if d["axes"] == "body" and all(v is None for v in udot.values()) and W0 != 0.0:
        # The unsteady (downwash-lag) terms are a normal force and a moment that depend
        # on alpha_dot = (U0 w_dot - W0 u_dot)/V^2, not on w_dot alone. Read the tabulated
        # body-axis Z_wdot, M_wdot that way and the other body-axis acceleration
        # derivatives follow (t = W0/U0 = tan alpha0): Z_udot = -t Z_wdot,
        # M_udot = -t M_wdot, and, the normal force having a body-x component,
        # X_wdot = -t Z_wdot, X_udot = t^2 Z_wdot. CR-2144 leaves these columns blank;
        # without them the NT-33A FC1 phugoid damping is 2 % low (0.0929 against the
        # published 0.0948).
        t = W0 / U0
        udot = {
            "X_udot": t * t * d["Z_wdot"],
            "X_wdot": -t * d["Z_wdot"],
            "Z_udot": -t * d["Z_wdot"],
            "M_udot": -t * d["M_wdot"],
        }
        assumptions.append("w_dot derivatives act through alpha_dot (the u_dot and X terms follow from tan(alpha0))")
    return {k: v or 0.0 for k, v in udot.items()}, assumptions


def _lon_dimensional(ac: Aircraft, fc: FlightCondition) -> LinearModel:
    d = fc.dimensional or {}
    axes = d["axes"]
    U0, W0, th0 = _trim_velocity(fc, axes)
    V = fc.V
    udot, assumptions = acceleration_derivatives(d, U0, W0)
    Xud, Xwd, Zud, Mud = (udot[k] or 0.0 for k in ("X_udot", "X_wdot", "Z_udot", "M_udot"))
    E = np.array(
        [
            [1 - Xud, -Xwd, 0, 0],
            [-Zud, 1 - d["Z_wdot"], 0, 0],
            [-Mud, -d["M_wdot"], 1, 0],
            [0, 0, 0, 1.0],
        ]
    )
    A = np.array(
        [
            [d["X_u"], d["X_w"], d["X_q"] - W0, -G0 * math.cos(th0)],
            [d["Z_u"], d["Z_w"], d["Z_q"] + U0, -G0 * math.sin(th0)],
            [d["M_u"], d["M_w"], d["M_q"], 0.0],
            [0.0, 0.0, 1.0, 0.0],
        ]
    )
    B = np.array([[d.get("X_de", 0.0)], [d.get("Z_de", 0.0)], [d.get("M_de", 0.0)], [0.0]])
    A, B = _solve(E, A, B)
    thrust = _thrust_input(ac, fc, E, W0 / V, U0 / V)  # the stability x axis in the derivative axes
    # [u, w, q, theta] -> [V, alpha, q, theta]: dV = (U0 u + W0 w)/V, dalpha = (U0 w - W0 u)/V^2
    T = np.array([[U0 / V, W0 / V, 0, 0], [-W0 / V**2, U0 / V**2, 0, 0], [0, 0, 1.0, 0], [0, 0, 0, 1.0]])
    # normal force (along the stability z axis, z_s = (-s, 0, c) in body axes) and moment per
    # alpha at constant speed: du = -V s dalpha, dw = V c dalpha
    s, c = W0 / V, U0 / V
    X = lambda k: d.get(f"X_{k}", 0.0)  # noqa: E731
    derivs = {
        "Za": V * (s * s * X("u") - s * c * X("w") - s * c * d["Z_u"] + c * c * d["Z_w"]),
        "Zq": -s * X("q") + c * d["Z_q"],
        "Zde": -s * X("de") + c * d.get("Z_de", 0.0),
        "Ma": V * (-s * d["M_u"] + c * d["M_w"]),
        "Mq": d["M_q"],
        "Mde": d.get("M_de", 0.0),
    }
    return LinearModel(
        "longitudinal",
        T @ A @ np.linalg.inv(T),
        T @ B,
        LON_STATES,
        ("elevator",),
        V,
        fc.alpha0,
        fc.gamma0,
        f"dimensional/{axes}",
        tuple(assumptions),
        derivs,
        thrust=None if thrust is None else dataclasses.replace(thrust, b=T @ thrust.b),
    )


# ---------------------------------------------------------------------- lateral


def _lat_equations(
    fc: FlightCondition,
    U0: float,
    W0: float,
    th0: float,
    Y: tuple[float, float, float, float, float],
    L: tuple[float, ...],
    N: tuple[float, ...],
    inertia: Inertia | None,
) -> tuple[np.ndarray, np.ndarray]:
    """Lateral model [beta, p, r, phi] in the derivative axes (phi of those axes).

    Y = (Y_v [1/s], Y_p, Y_r [ft/s], Y_da, Y_dr [ft/s^2]); L, N = (beta, p, r, da, dr)
    as angular accelerations. With ``inertia`` the L, N are unprimed and the Ixz
    coupling is solved here; without it they are primed already.
    """
    V = fc.V
    Yv, Yp, Yr, Yda, Ydr = Y
    E = np.eye(4)
    if inertia is not None:
        E[1, 2] = -inertia.Ixz / inertia.Ixx
        E[2, 1] = -inertia.Ixz / inertia.Izz
    A = np.array(
        [
            [Yv, (Yp + W0) / V, (Yr - U0) / V, G0 * math.cos(th0) / V],
            [L[0], L[1], L[2], 0.0],
            [N[0], N[1], N[2], 0.0],
            [0.0, 1.0, math.tan(th0), 0.0],
        ]
    )
    B = np.array([[Yda / V, Ydr / V], [L[3], L[4]], [N[3], N[4]], [0.0, 0.0]])
    return _solve(E, A, B)


def _to_canonical_lat(fc: FlightCondition, A: np.ndarray, B: np.ndarray, axes: str) -> tuple[np.ndarray, np.ndarray]:
    """Similarity transformation from the derivative axes to [beta, p_s, r_s, phi_body]."""
    a, th, ga = fc.alpha0, fc.theta0, fc.gamma0
    if axes == "body":
        c, s = math.cos(a), math.sin(a)
        T = np.array([[1, 0, 0, 0], [0, c, s, 0], [0, -s, c, 0], [0, 0, 0, 1.0]])
    else:
        # the stability-axis model's bank angle is that of the stability axes:
        # phi_body = phi_stab * cos(gamma0) / cos(theta0)
        T = np.diag([1.0, 1.0, 1.0, math.cos(ga) / math.cos(th)])
    return T @ A @ np.linalg.inv(T), T @ B


def _lat_aero(ac: Aircraft, fc: FlightCondition) -> LinearModel:
    d = fc.aero or {}
    assert ac.b is not None
    m, U, qS, b = fc.mass, fc.V, fc.qbar * ac.S, ac.b
    inertia = _require(fc, ac, "the lateral aero set").rotated(fc.alpha0, "stability")
    Y, L, N = lat_derivatives(d, m, U, qS, b, inertia.Ixx, inertia.Izz)
    A, B = _lat_equations(fc, U, 0.0, fc.gamma0, Y, L, N, inertia)
    A, B = _to_canonical_lat(fc, A, B, "stability")
    notes: tuple[str, ...] = ()
    if fc.inertia is not None and fc.inertia.axes == "body":
        notes = ("body-axis inertias rotated into stability axes by the trim angle of attack",)
    return LinearModel("lateral", A, B, LAT_STATES, ("aileron", "rudder"), U, fc.alpha0, fc.gamma0, "aero", notes)


def _lat_dimensional(ac: Aircraft, fc: FlightCondition) -> LinearModel:
    d = fc.dimensional or {}
    axes = d["axes"]
    U0, W0, th0 = _trim_velocity(fc, axes)
    Y = (d["Y_v"], d["Y_p"], d["Y_r"], d.get("Y_da", 0.0), d.get("Y_dr", 0.0))
    L = (d["L_beta"], d["L_p"], d["L_r"], d.get("L_da", 0.0), d.get("L_dr", 0.0))
    N = (d["N_beta"], d["N_p"], d["N_r"], d.get("N_da", 0.0), d.get("N_dr", 0.0))
    inertia = None
    notes: tuple[str, ...] = ()
    if not d.get("primed"):
        inertia = _require(fc, ac, "unprimed L, N").rotated(fc.alpha0, axes)
        if fc.inertia is not None and fc.inertia.axes != axes:
            notes = (f"{fc.inertia.axes}-axis inertias rotated into {axes} axes by the trim angle of attack",)
    A, B = _lat_equations(fc, U0, W0, th0, Y, L, N, inertia)
    A, B = _to_canonical_lat(fc, A, B, axes)
    return LinearModel(
        "lateral", A, B, LAT_STATES, ("aileron", "rudder"), fc.V, fc.alpha0, fc.gamma0, f"dimensional/{axes}", notes
    )


# ------------------------------------------------------------------ state space


def _state_space(fc: FlightCondition, axis: str) -> LinearModel:
    """One axis of a ``state_space`` block: the whole coupled matrix, this axis's states first."""
    ss = fc.state_space
    assert ss is not None
    A, B = internal_matrices(ss)
    A, B, states, inputs, foreign, shift = axis_model_parts(ss, A, B, axis, fc.alpha0)
    first = ("elevator",) if axis == "longitudinal" else ("aileron", "rudder")
    notes = [f"dynamics given as a state space ({ss.source or 'source not stated'}), coupled axes kept"]
    for k, name in enumerate(first):  # downstream code finds the primary surfaces in the first columns
        if name not in inputs:
            B = np.insert(B, k, 0.0, axis=1)
            inputs = (*inputs[:k], name, *inputs[k:])
            notes.append(f"no {name} input in the state space (taken as zero)")
    kinematic = [s for s in ss.states if s in KINEMATIC]
    if kinematic:
        notes.append(
            f"kinematic states ({', '.join(kinematic)}) separated out: nothing in flat-earth dynamics "
            f"depends on them; without them the other roots move by {shift:.1e} 1/s"
        )
    derivs: dict[str, float] = {}
    if axis == "longitudinal":
        # steady manoeuvres need the alpha and q rows only: with alpha_dot = q_dot = 0 the
        # rows give the normal-force and moment balances exactly (alpha_dot terms drop out)
        V = fc.V
        a, q, de = states.index("alpha"), states.index("q"), 0
        derivs = {
            "Za": V * A[a, a],
            "Zq": V * (A[a, q] - 1.0),
            "Zde": V * B[a, de],
            "Ma": A[q, a],
            "Mq": A[q, q],
            "Mde": B[q, de],
        }
    return LinearModel(
        axis, A, B, states, inputs, fc.V, fc.alpha0, fc.gamma0, "state_space", tuple(notes), derivs, foreign
    )


def longitudinal(ac: Aircraft, fc: FlightCondition) -> LinearModel | None:
    """The longitudinal model, or None when the condition has no longitudinal data."""
    if not fc.has_longitudinal:
        return None
    if fc.state_space is not None:
        return _state_space(fc, "longitudinal")
    return _lon_aero(ac, fc) if fc.aero is not None else _lon_dimensional(ac, fc)


def lateral(ac: Aircraft, fc: FlightCondition) -> LinearModel | None:
    """The lateral-directional model, or None when the condition has no lateral data."""
    if not fc.has_lateral:
        return None
    if fc.state_space is not None:
        return _state_space(fc, "lateral")
    return _lat_aero(ac, fc) if fc.aero is not None else _lat_dimensional(ac, fc)
