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

Every form is built once, array-first: ``lon_aero_stack``, ``lat_aero_stack``,
``lon_dimensional_stack``, ``lat_dimensional_stack`` and ``state_space_stack`` give a
:class:`StackedModel` (``A[N, n, n]``, ``B[N, n, m]``) from per-point [N] arrays (or
scalars). :func:`longitudinal` and :func:`lateral` of one condition are N = 1 of them
(with the source, assumptions and thrust input a :class:`LinearModel` carries); a sweep
(``sweep_models``) calls the same builders over its points.
"""

from __future__ import annotations

import dataclasses
import math
from collections.abc import Sequence
from dataclasses import dataclass, field
from typing import Any

import control
import numpy as np

from workbench.aircraft.loader import Aircraft, FlightCondition, Inertia
from workbench.aircraft.state_space import KINEMATIC, LAT_CANONICAL, LON_CANONICAL, axis_model_parts, internal_matrices
from workbench.dynamics.flexible import ELASTIC_NOTE, aero_of, is_elastic
from workbench.errors import InputError
from workbench.units import G0

__all__ = [
    "LinearModel",
    "StackedModel",
    "lon_aero_stack",
    "lat_aero_stack",
    "lon_dimensional_stack",
    "lat_dimensional_stack",
    "state_space_stack",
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
    # the condition's speed of sound a = V / M, ft/s (what a ``mach`` loop's sensor divides u by)
    speed_of_sound: float | None = None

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


def _require(fc: FlightCondition, ac: Aircraft, what: str) -> Inertia:
    if fc.inertia is None:
        raise InputError(f"missing required value (needed for {what})", file=ac.path, condition=fc.id, key="inertia")
    return fc.inertia


class ModelError(ValueError):
    """The derivatives do not give a usable model (e.g. singular mass matrix)."""


def _per_point(x: Any, n: int | None = None) -> np.ndarray:
    """``x`` as a per-point array [N] (a scalar of one condition is the stack of one)."""
    a = np.atleast_1d(np.asarray(x, dtype=float))
    return a if n is None or a.size == n else np.broadcast_to(a, (n,)).copy()


def _eye(n: int, size: int = 4) -> np.ndarray:
    E = np.zeros((n, size, size))
    E[:] = np.eye(size)
    return E


def _solve(E: np.ndarray, A: np.ndarray, B: np.ndarray) -> tuple[np.ndarray, np.ndarray]:
    """x' = E^-1 A x + E^-1 B u for every point of the stack (LAPACK per matrix, so a point
    gives the same numbers in a stack of one as in a stack of many)."""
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
    points alike (the builders below pass arrays [N])."""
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


def lon_aero_stack(
    d: dict, S: float, cbar: float, V: Any, qbar: Any, mass: Any, weight: Any, mach: Any, alpha0: Any, gamma0: Any,
    Iyy: Any,
) -> tuple[StackedModel, np.ndarray]:
    """(the longitudinal models, their mass matrices E[N, 4, 4]) of the non-dimensional
    stability-axis set ``d`` at N points: every argument a scalar or an array [N]."""
    U = _per_point(V)
    n = U.size
    k = lon_derivatives(d, mass, U, qbar * S, cbar, Iyy, mach, weight, gamma0)
    zero = np.zeros(n)
    Xu, Xa, Xq, Zu, Za, Zad, Zq = (k[name] + zero for name in ("Xu", "Xa", "Xq", "Zu", "Za", "Zad", "Zq"))
    Mu, Ma, Mad, Mq, Xde, Zde, Mde = (k[name] + zero for name in ("Mu", "Ma", "Mad", "Mq", "Xde", "Zde", "Mde"))
    th1 = _per_point(gamma0, n)  # stability axes: the x axis is along the trim velocity
    A = np.zeros((n, 4, 4))
    A[:, 0] = np.stack([Xu, Xa, Xq, -G0 * np.cos(th1)], axis=1)
    A[:, 1] = np.stack([Zu, Za, U + Zq, -G0 * np.sin(th1)], axis=1)
    A[:, 2] = np.stack([Mu, Ma, Mq, zero], axis=1)
    A[:, 3, 2] = 1.0
    B = np.stack([Xde, Zde, Mde, zero], axis=1)[:, :, None]
    E = _eye(n)
    E[:, 1, 1] = U - Zad
    E[:, 2, 1] = -Mad
    A, B = _solve(E, A, B)
    derivs = {"Za": Za, "Zq": Zq, "Zde": Zde, "Ma": Ma, "Mq": Mq, "Mde": Mde}
    return StackedModel("longitudinal", A, B, U, _per_point(alpha0, n), derivs, gamma0=th1), E


def _lon_aero(ac: Aircraft, fc: FlightCondition) -> LinearModel:
    d = aero_of(ac, fc) or {}
    assert ac.cbar is not None
    Iyy = _require(fc, ac, "the longitudinal aero set").Iyy  # Iyy is the same in body and stability axes
    assumptions = [] if "CTx_u" in d else ["thrust independent of speed (no CTx_u given)"]
    if is_elastic(fc):
        assumptions.append(ELASTIC_NOTE)
    stack, E = lon_aero_stack(
        d, ac.S, ac.cbar, fc.V, fc.qbar, fc.mass, fc.weight, fc.mach, fc.alpha0, fc.gamma0, Iyy
    )
    thrust = _thrust_input(ac, fc, E[0], 0.0, 1.0)
    return dataclasses.replace(stack.model(0), source="aero", assumptions=tuple(assumptions), thrust=thrust)


def _trim_velocity(V: np.ndarray, alpha0: np.ndarray, gamma0: np.ndarray, axes: str) -> tuple[Any, Any, Any]:
    """(U0, W0, theta0) of the derivative axes, per point."""
    if axes == "body":
        return V * np.cos(alpha0), V * np.sin(alpha0), alpha0 + gamma0
    return V, np.zeros_like(V), gamma0


def acceleration_derivatives(d: dict, U0: Any, W0: Any) -> tuple[dict[str, Any], list[str]]:
    """X_udot, X_wdot, Z_udot, M_udot of a dimensional set in its axes (trim velocity U0, W0,
    scalars or arrays), with the assumption made when the set leaves them blank."""
    assumptions: list[str] = []
    udot = {k: d.get(k) for k in ("X_udot", "X_wdot", "Z_udot", "M_udot")}
    if d["axes"] == "body" and all(v is None for v in udot.values()) and np.any(np.asarray(W0) != 0.0):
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
    return {k: 0.0 if v is None else v for k, v in udot.items()}, assumptions


def lon_dimensional_stack(
    d: dict, V: Any, alpha0: Any, gamma0: Any
) -> tuple[StackedModel, np.ndarray, np.ndarray, list[str]]:
    """(the longitudinal models in canonical states, their mass matrices E in the
    derivative axes, the transformations T from [u, w, q, theta] to [V, alpha, q, theta],
    the assumptions) of the dimensional set ``d`` at N points."""
    V = _per_point(V)
    n = V.size
    alpha0, gamma0 = _per_point(alpha0, n), _per_point(gamma0, n)
    axes = d["axes"]
    U0, W0, th0 = _trim_velocity(V, alpha0, gamma0, axes)
    udot, assumptions = acceleration_derivatives(d, U0, W0)
    zero = np.zeros(n)
    Xud, Xwd, Zud, Mud = (udot[k] + zero for k in ("X_udot", "X_wdot", "Z_udot", "M_udot"))
    E = _eye(n)
    E[:, 0, 0], E[:, 0, 1] = 1 - Xud, -Xwd
    E[:, 1, 0], E[:, 1, 1] = -Zud, 1 - d["Z_wdot"]
    E[:, 2, 0], E[:, 2, 1] = -Mud, -d["M_wdot"]
    A = np.zeros((n, 4, 4))
    A[:, 0] = np.stack([zero + d["X_u"], zero + d["X_w"], d["X_q"] - W0, -G0 * np.cos(th0)], axis=1)
    A[:, 1] = np.stack([zero + d["Z_u"], zero + d["Z_w"], d["Z_q"] + U0, -G0 * np.sin(th0)], axis=1)
    A[:, 2, :3] = (d["M_u"], d["M_w"], d["M_q"])
    A[:, 3, 2] = 1.0
    B = np.zeros((n, 4, 1))
    B[:, :3, 0] = (d.get("X_de", 0.0), d.get("Z_de", 0.0), d.get("M_de", 0.0))
    A, B = _solve(E, A, B)
    # [u, w, q, theta] -> [V, alpha, q, theta]: dV = (U0 u + W0 w)/V, dalpha = (U0 w - W0 u)/V^2
    T = _eye(n)
    T[:, 0, 0], T[:, 0, 1] = U0 / V, W0 / V
    T[:, 1, 0], T[:, 1, 1] = -W0 / V**2, U0 / V**2
    # normal force (along the stability z axis, z_s = (-s, 0, c) in body axes) and moment per
    # alpha at constant speed: du = -V s dalpha, dw = V c dalpha
    s, c = W0 / V, U0 / V
    X = lambda k: d.get(f"X_{k}", 0.0)  # noqa: E731
    derivs = {
        "Za": V * (s * s * X("u") - s * c * X("w") - s * c * d["Z_u"] + c * c * d["Z_w"]),
        "Zq": -s * X("q") + c * d["Z_q"],
        "Zde": -s * X("de") + c * d.get("Z_de", 0.0),
        "Ma": V * (-s * d["M_u"] + c * d["M_w"]),
        "Mq": d["M_q"] + zero,
        "Mde": d.get("M_de", 0.0) + zero,
    }
    stack = StackedModel("longitudinal", T @ A @ np.linalg.inv(T), T @ B, V, alpha0, derivs, gamma0=gamma0)
    return stack, E, T, assumptions


def _lon_dimensional(ac: Aircraft, fc: FlightCondition) -> LinearModel:
    d = fc.dimensional or {}
    stack, E, T, assumptions = lon_dimensional_stack(d, fc.V, fc.alpha0, fc.gamma0)
    # the stability x axis (the thrust line) in the derivative axes: (cos, sin) = (U0, W0)/V
    c, s = T[0, 0, 0], T[0, 0, 1]
    thrust = _thrust_input(ac, fc, E[0], float(s), float(c))
    return dataclasses.replace(
        stack.model(0),
        source=f"dimensional/{d['axes']}",
        assumptions=tuple(assumptions),
        thrust=None if thrust is None else dataclasses.replace(thrust, b=T[0] @ thrust.b),
    )


# ---------------------------------------------------------------------- lateral


def _lat_equations(
    V: np.ndarray, U0: Any, W0: Any, th0: Any, Y: tuple, L: tuple, N: tuple, inertia: dict[str, Any] | None
) -> tuple[np.ndarray, np.ndarray]:
    """Lateral models [beta, p, r, phi] in the derivative axes (phi of those axes), N points.

    Y = (Y_v [1/s], Y_p, Y_r [ft/s], Y_da, Y_dr [ft/s^2]); L, N = (beta, p, r, da, dr)
    as angular accelerations. With ``inertia`` (Ixx, Izz, Ixz in the derivative axes) the
    L, N are unprimed and the Ixz coupling is solved here; without it they are primed already.
    """
    n = V.size
    zero = np.zeros(n)
    Yv, Yp, Yr, Yda, Ydr = Y
    E = _eye(n)
    if inertia is not None:
        E[:, 1, 2] = -inertia["Ixz"] / inertia["Ixx"]
        E[:, 2, 1] = -inertia["Ixz"] / inertia["Izz"]
    A = np.zeros((n, 4, 4))
    A[:, 0] = np.stack([zero + Yv, (Yp + W0) / V, (Yr - U0) / V, G0 * np.cos(th0) / V], axis=1)
    A[:, 1, :3] = np.stack([zero + x for x in L[:3]], axis=1)
    A[:, 2, :3] = np.stack([zero + x for x in N[:3]], axis=1)
    A[:, 3, 1] = 1.0
    A[:, 3, 2] = np.tan(th0)
    B = np.zeros((n, 4, 2))
    B[:, 0] = np.stack([Yda / V, Ydr / V], axis=1)
    B[:, 1] = np.stack([zero + L[3], zero + L[4]], axis=1)
    B[:, 2] = np.stack([zero + N[3], zero + N[4]], axis=1)
    return _solve(E, A, B)


def _to_canonical_lat(
    A: np.ndarray, B: np.ndarray, alpha0: np.ndarray, gamma0: np.ndarray, axes: str
) -> tuple[np.ndarray, np.ndarray]:
    """Similarity transformation from the derivative axes to [beta, p_s, r_s, phi_body]."""
    if axes == "body":
        c, s = np.cos(alpha0), np.sin(alpha0)
        T = _eye(alpha0.size)
        T[:, 1, 1], T[:, 1, 2], T[:, 2, 1], T[:, 2, 2] = c, s, -s, c
        return T @ A @ np.linalg.inv(T), T @ B
    # the stability-axis model's bank angle is that of the stability axes:
    # phi_body = phi_stab * cos(gamma0) / cos(theta0), T = diag(1, 1, 1, k) (applied as
    # scalings: T A T^-1 multiplies row 3 by k, then column 3 by 1/k)
    k = np.cos(gamma0) / np.cos(alpha0 + gamma0)
    A = A.copy()
    A[:, 3, :] *= k[:, None]
    A[:, :, 3] *= (1.0 / k)[:, None]
    B = B.copy()
    B[:, 3, :] *= k[:, None]
    return A, B


def lat_aero_stack(
    d: dict, S: float, b: float, V: Any, qbar: Any, mass: Any, alpha0: Any, gamma0: Any, inertia: dict[str, Any]
) -> StackedModel:
    """The lateral models of the non-dimensional stability-axis set ``d`` at N points;
    ``inertia`` holds the stability-axis Ixx, Izz, Ixz (scalars or arrays [N])."""
    U = _per_point(V)
    n = U.size
    alpha0, gamma0 = _per_point(alpha0, n), _per_point(gamma0, n)
    Y, L, N = lat_derivatives(d, mass, U, qbar * S, b, inertia["Ixx"], inertia["Izz"])
    A, B = _lat_equations(U, U, 0.0, gamma0, Y, L, N, inertia)
    A, B = _to_canonical_lat(A, B, alpha0, gamma0, "stability")
    return StackedModel("lateral", A, B, U, alpha0, {}, gamma0=gamma0)


def _inertia_dict(i: Inertia) -> dict[str, float]:
    return {"Ixx": i.Ixx, "Iyy": i.Iyy, "Izz": i.Izz, "Ixz": i.Ixz}


def _lat_aero(ac: Aircraft, fc: FlightCondition) -> LinearModel:
    d = aero_of(ac, fc) or {}
    assert ac.b is not None
    inertia = _require(fc, ac, "the lateral aero set").rotated(fc.alpha0, "stability")
    stack = lat_aero_stack(d, ac.S, ac.b, fc.V, fc.qbar, fc.mass, fc.alpha0, fc.gamma0, _inertia_dict(inertia))
    notes: tuple[str, ...] = ()
    if fc.inertia is not None and fc.inertia.axes == "body":
        notes = ("body-axis inertias rotated into stability axes by the trim angle of attack",)
    if is_elastic(fc):
        notes = (*notes, ELASTIC_NOTE)
    return dataclasses.replace(stack.model(0), source="aero", assumptions=notes)


def lat_dimensional_stack(
    d: dict, V: Any, alpha0: Any, gamma0: Any, inertia: dict[str, Any] | None
) -> StackedModel:
    """The lateral models of the dimensional set ``d`` at N points; ``inertia`` (Ixx, Izz,
    Ixz in the axes of the derivatives) when L, N are unprimed, None when primed."""
    V = _per_point(V)
    n = V.size
    alpha0, gamma0 = _per_point(alpha0, n), _per_point(gamma0, n)
    axes = d["axes"]
    U0, W0, th0 = _trim_velocity(V, alpha0, gamma0, axes)
    Y = (d["Y_v"], d["Y_p"], d["Y_r"], d.get("Y_da", 0.0), d.get("Y_dr", 0.0))
    L = (d["L_beta"], d["L_p"], d["L_r"], d.get("L_da", 0.0), d.get("L_dr", 0.0))
    N = (d["N_beta"], d["N_p"], d["N_r"], d.get("N_da", 0.0), d.get("N_dr", 0.0))
    A, B = _lat_equations(V, U0, W0, th0, Y, L, N, inertia)
    A, B = _to_canonical_lat(A, B, alpha0, gamma0, axes)
    return StackedModel("lateral", A, B, V, alpha0, {}, gamma0=gamma0)


def _lat_dimensional(ac: Aircraft, fc: FlightCondition) -> LinearModel:
    d = fc.dimensional or {}
    axes = d["axes"]
    inertia = None
    notes: tuple[str, ...] = ()
    if not d.get("primed"):
        inertia = _inertia_dict(_require(fc, ac, "unprimed L, N").rotated(fc.alpha0, axes))
        if fc.inertia is not None and fc.inertia.axes != axes:
            notes = (f"{fc.inertia.axes}-axis inertias rotated into {axes} axes by the trim angle of attack",)
    stack = lat_dimensional_stack(d, fc.V, fc.alpha0, fc.gamma0, inertia)
    return dataclasses.replace(stack.model(0), source=f"dimensional/{axes}", assumptions=notes)


# ------------------------------------------------------------------ state space


def state_space_stack(fc: FlightCondition, axis: str) -> tuple[StackedModel, list[str]]:
    """One axis of a ``state_space`` block as a stack of one (the matrices hold the
    condition's dynamic pressure, mass and inertias: they are the model of that condition
    only), with its notes: the whole coupled matrix, this axis's states first."""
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
    A, B, V = A[None], B[None], _per_point(fc.V)
    derivs: dict[str, np.ndarray] = {}
    if axis == "longitudinal":
        # steady manoeuvres need the alpha and q rows only: with alpha_dot = q_dot = 0 the
        # rows give the normal-force and moment balances exactly (alpha_dot terms drop out)
        a, q, de = states.index("alpha"), states.index("q"), 0
        derivs = {
            "Za": V * A[:, a, a],
            "Zq": V * (A[:, a, q] - 1.0),
            "Zde": V * B[:, a, de],
            "Ma": A[:, q, a],
            "Mq": A[:, q, q],
            "Mde": B[:, q, de],
        }
    stack = StackedModel(
        axis, A, B, V, _per_point(fc.alpha0), derivs, states, inputs, _per_point(fc.gamma0), foreign
    )
    return stack, notes


def _state_space(fc: FlightCondition, axis: str) -> LinearModel:
    stack, notes = state_space_stack(fc, axis)
    return dataclasses.replace(stack.model(0), source="state_space", assumptions=tuple(notes))


def longitudinal(ac: Aircraft, fc: FlightCondition) -> LinearModel | None:
    """The longitudinal model, or None when the condition has no longitudinal data."""
    if not fc.has_longitudinal:
        return None
    if fc.state_space is not None:
        model = _state_space(fc, "longitudinal")
    else:
        model = _lon_aero(ac, fc) if fc.aero is not None else _lon_dimensional(ac, fc)
    return dataclasses.replace(model, speed_of_sound=fc.V / fc.mach)


def lateral(ac: Aircraft, fc: FlightCondition) -> LinearModel | None:
    """The lateral-directional model, or None when the condition has no lateral data."""
    if not fc.has_lateral:
        return None
    if fc.state_space is not None:
        model = _state_space(fc, "lateral")
    else:
        model = _lat_aero(ac, fc) if fc.aero is not None else _lat_dimensional(ac, fc)
    return dataclasses.replace(model, speed_of_sound=fc.V / fc.mach)
