"""Stability augmentation and autopilot loops: the ``sas`` block and the augmented aircraft.

The aircraft file may close feedback loops around the airframe, at aircraft level or inside
a condition (a condition's list replaces the aircraft's)::

    sas:
      - name: yaw damper
        input: r               # u, alpha, q, theta, nz, h, gamma, hdot, mach, beta, p, r, phi, or a path signal
        surface: rudder        # elevator, aileron, rudder or throttle (autothrottle: controls.throttle)
        gain: 1.0              # surface command = gain * H(s) * input (rad per input unit)
        washout: 3 s           # optional: H includes tau s/(tau s + 1)
        actuator: 10 1/s       # optional: a/(s + a) between the command and the surface
        sensor: 0.02 s         # optional: first-order lag 1/(tau s + 1)
        lead: 0.1 s            # optional: (T s + 1)          (pilot lead, compensator)
        lag: 0.5 s             # optional: 1/(T s + 1)
        delay: 0.1 s           # optional: pure delay, as a Pade approximation (pade_order 1 or 2)
        compensator: {num: [1, 2], den: [1, 0]}  # optional: num(s)/den(s), or a list of elements
        sample_period: 0.05 s  # optional: digital loop, sampled and held (zero-order hold)
        mode: dutch_roll       # optional: the mode the loop is meant to change (default from input)
        autopilot_mode: yaw_damper  # optional: the autopilot mode it belongs to (autopilot.py)
        step_limits: {settling_time: 20 s, overshoot: 10 %, source: "..."}  # optional: marked in the report
        flare: {glideslope: 2.5 deg, touchdown_distance: 1100 ft}  # optional, hdot loops: a flare coupler
angle: 2.5 deg, distance: 20000 ft}  # glideslope_error / localizer_error only

**Cascades.** A loop may give ``target: <loop name>`` instead of ``surface:``: its output
``gain * H(s) * input`` is then the *reference* of that loop (same axis), whose surface moves
by ``gain_t * H_t(s) * (input_t - reference)`` (several loops on one target add their
outputs). With no loop targeting it a loop is as before (reference 0). An ``h`` loop that is
a target integrates the altitude rate before the reference is subtracted.

**Autopilot modes.** ``autopilot_mode:`` names the mode of Roskam's function catalogue a loop
belongs to (``altitude_hold``, ``glideslope_hold``, ``yaw_damper``, ``autothrottle`` ...: the
catalogue workbench/data/autopilot_modes.yaml); an inner loop of a cascade without one belongs to
its outer loop's mode. All loops of a list are engaged together: the loader refuses a loop
sensing a signal its mode does not use and two modes that conflict
(:func:`workbench.aircraft.autopilot.check_modes`). The closed loops do not depend on the tag.

**Sign convention.** ``gain`` is the factor of a *positive* feedback path: the surface moves by
``gain * H(s) * input``, in the surface sign conventions of the derivatives (elevator and
aileron trailing edge down positive as in ``Cm_de``/``Cl_da``, rudder trailing edge left
positive, so ``Cn_dr < 0``). The textbook (Roskam Part II ch. 9-11) draws negative feedback,
``delta = -K H y``: **gain = -K_textbook**. So a yaw damper is ``gain > 0`` here (r > 0 moves
the rudder trailing edge left, yawing the nose left), the book's pitch-attitude hold
``K_theta = -0.5 deg/deg`` is ``gain: 0.5`` and its pilot ``K_p = -0.1`` is ``gain: 0.1``.

Sensors are body-fixed: ``p`` and ``r`` are the body-axis rates (the model's states are
stability-axis rates; they are rotated by the trim angle of attack), ``nz`` the normal load
factor at the c.g. (g), ``u`` the airspeed perturbation (ft/s), ``h`` the altitude
perturbation (ft; the integral of V gamma, so an altitude-hold loop adds that integrator),
angles in rad. Longitudinal path signals: ``gamma`` the flight-path angle theta - alpha (rad),
``hdot`` the climb rate V gamma (ft/s, the sink rate's negative; no integrator), ``mach`` the
Mach perturbation u / a (dimensionless, gain in surface rad per unit Mach) with a = V / M the
condition's speed of sound (the ISA's at its altitude unless the file gives both speed and
Mach; a sweep point's own V / M). The pilot's
angles in rad. The path signals (``psi``, ``glideslope_deviation``, ``glideslope_error``,
``localizer_deviation``, ``localizer_error``; :mod:`workbench.aircraft.loops`) are read off
kinematic states appended to the airframe (:func:`path_model`: the body heading psi, the
glideslope deviation d and the localizer deviation d, in rad and ft), one set per axis shared
by every loop: a heading loop inside a localizer loop then integrates the yaw rate once (two
integrators of one rate would leave an uncontrollable root at s = 0). A ``*_error`` loop
divides the deviation by its beam's slant range R (a static gain 1/R before its filter, so
that a time-varying R(t) acts on the measured angle d/R itself, :mod:`workbench.dynamics.path`).
The pilot's
commands reach the surface directly; a loop adds its (actuated) command in series, so the
model's inputs stay the pilot's surface commands.

The augmented model is built with python-control interconnections (:func:`open_loop`):
airframe, each loop's filter ``H(s)`` and actuator, and a summing junction per surface. Its
states are the airframe's canonical states first, then the loops' filter and actuator states,
which mode identification reports as ``other_*`` modes (participation in the airframe states
below one half). A digital loop (``sample_period``) is closed on the zero-order-hold
discretisation of the open-loop system (``control.c2d``); its z-plane roots are mapped to
the s plane (``s = ln z / T``) for identification and grading, and the matrix logarithm gives
the equivalent continuous model the other metrics use. Its time responses (at the samples and
between them), error constants of the pulse transfer function, w′-plane form and the sample
period at which its dominant root's damping halves are :mod:`workbench.dynamics.digital`'s.
"""

from __future__ import annotations

import collections
import functools
import hashlib
import math
import pickle
from dataclasses import dataclass
from typing import Any

import control
import numpy as np
import scipy.linalg

from workbench.aircraft.loops import (
    DEFAULT_MODE,
    GAIN_UNITS,
    INPUT_AXIS,
    MAX_GAIN,
    MAX_TIME_CONSTANT,
    PATH_SIGNALS,
    SURFACE_AXIS,
    Loop,
    series,
)
from workbench.dynamics.linear_model import LinearModel

__all__ = [
    "Loop",
    "INPUT_AXIS",
    "SURFACE_AXIS",
    "GAIN_UNITS",
    "DEFAULT_MODE",
    "element_tf",
    "sensor_rows",
    "open_loop",
    "close",
    "broken_loop",
    "closed_poles",
    "loop_margins",
    "asymptotes",
    "departure_angle",
    "gain_at",
    "tf_margins",
    "closed_loop_roots",
    "error_constants",
    "pade_tf",
    "jury_stable",
    "critical_sample_period",
    "MAX_GAIN",
    "MAX_TIME_CONSTANT",
    "path_model",
    "path_scale",
    "PATH_STATES",
]

# ------------------------------------------------------------------ loop elements


def pade_tf(tau: float, order: int = 1) -> control.TransferFunction:
    """Pade approximation of exp(-tau s); order 1 is (1 - tau s/2)/(1 + tau s/2)."""
    num, den = control.pade(tau, order)
    return control.tf(num, den)


def element_tf(loop: Loop, altimeter: bool = True) -> control.TransferFunction:
    """H(s) of the loop: sensor lag, washout, lead, lag, compensator and delay (gain and
    actuator apart); ``altimeter=False`` leaves out an ``h`` loop's integrator (a cascade's
    target integrates the rate before the reference is subtracted). A path signal's
    kinematics are airframe states (:func:`path_model`), not part of H, and a beam's 1/R is
    :func:`path_scale`."""
    h = control.tf([1.0], [1.0])
    if loop.input == "h" and altimeter:  # the altimeter: h = integral of V gamma (the sensor row gives V gamma)
        h = control.tf([1.0], [1.0, 0.0])
    if loop.sensor is not None:
        h = h * control.tf([1.0], [loop.sensor, 1.0])
    if loop.washout is not None:
        h = h * control.tf([loop.washout, 0.0], [loop.washout, 1.0])
    if loop.lead is not None:
        h = h * control.tf([loop.lead, 1.0], [1.0])
    if loop.lag is not None:
        h = h * control.tf([1.0], [loop.lag, 1.0])
    if loop.compensator is not None:
        num, den = series(loop.compensator)
        h = h * control.tf(num, den)
    if loop.delay is not None:
        h = h * pade_tf(loop.delay, loop.pade_order)
    return h


def _named_ss(tf: control.TransferFunction, inp: str, out: str, states: str, name: str) -> control.StateSpace:
    sys = control.tf2ss(tf) if tf.num[0][0].size > 1 or tf.den[0][0].size > 1 else None
    if sys is None or sys.nstates == 0:
        gain = float(tf.num[0][0][0] / tf.den[0][0][0])
        return control.ss([], [], [], [[gain]], inputs=[inp], outputs=[out], name=name)
    labels = [f"{states}[{i}]" for i in range(sys.nstates)]
    return control.ss(sys.A, sys.B, sys.C, sys.D, inputs=[inp], outputs=[out], states=labels, name=name)


#: the kinematic state each path signal reads (:func:`path_model`)
PATH_STATES = {
    "psi": "psi",
    "localizer_deviation": "localizer_deviation",
    "localizer_error": "localizer_deviation",
    "glideslope_deviation": "glideslope_deviation",
    "glideslope_error": "glideslope_deviation",
}


def path_model(model: LinearModel, signals: list[str] | tuple[str, ...]) -> LinearModel:
    """The airframe with the kinematic states the path ``signals`` read appended (none: the
    model itself). Lateral: ``psi`` (body heading, psi' = r_body/cos(theta0), r_body =
    sin(alpha0) p + cos(alpha0) r of the stability-axis rates) for a heading or localizer
    signal, and ``localizer_deviation`` (y' = V (cos(gamma0) psi + beta - sin(alpha0) phi),
    the linearised cross-track velocity of the c.g. with the body Euler angles psi, phi).
    Longitudinal: ``glideslope_deviation`` (d' = V (theta - alpha), the flight-path
    perturbation about the trim path, which is the beam's)."""
    need = {PATH_STATES[s] for s in signals if s in PATH_STATES}
    if not need:
        return model
    import dataclasses

    n, m = model.A.shape[0], model.B.shape[1]
    rows: list[tuple[str, np.ndarray]] = []  # each new state's derivative over [x, new states]
    if model.axis == "lateral":
        ib, ip, ir, iphi = (model.states.index(x) for x in ("beta", "p", "r", "phi"))
        size = n + (1 if need else 0) + (1 if "localizer_deviation" in need else 0)
        sa, ca, ct = math.sin(model.alpha0), math.cos(model.alpha0), math.cos(model.theta0)
        psi_row = np.zeros(size)
        psi_row[ip], psi_row[ir] = sa / ct, ca / ct
        rows.append(("psi", psi_row))
        if "localizer_deviation" in need:
            y_row = np.zeros(size)
            y_row[ib], y_row[iphi], y_row[n] = model.V, -model.V * sa, model.V * math.cos(model.gamma0)
            rows.append(("localizer_deviation", y_row))
    else:
        ia, it = model.states.index("alpha"), model.states.index("theta")
        d_row = np.zeros(n + 1)
        d_row[it], d_row[ia] = model.V, -model.V
        rows.append(("glideslope_deviation", d_row))
    k = len(rows)
    A = np.zeros((n + k, n + k))
    A[:n, :n] = model.A
    for i, (_name, row) in enumerate(rows):
        A[n + i] = row
    B = np.vstack([model.B, np.zeros((k, m))])
    return dataclasses.replace(model, A=A, B=B, states=(*model.states, *(r[0] for r in rows)))


def path_scale(loop: Loop, distance: float | None = None) -> float:
    """The factor from the kinematic state to the loop's signal: 1/R for a beam's angle
    (R the beam's slant range, or ``distance``), 1 otherwise."""
    if loop.beam is None:
        return 1.0
    return 1.0 / (loop.beam.distance if distance is None else distance)


def sensor_rows(model: LinearModel, signal: str) -> tuple[np.ndarray, np.ndarray]:
    """(C, D) rows of a measured signal: body-axis p and r, nz, a path signal's kinematic
    state (``model`` from :func:`path_model`; a beam's 1/R is the loop's, :func:`path_scale`),
    or a state."""
    n, m = model.A.shape[0], model.B.shape[1]
    if signal in PATH_SIGNALS:
        name = PATH_STATES[signal]
        if name not in model.states:
            raise ValueError(f"signal {signal!r}: the model has no {name!r} state (sas.path_model adds it)")
        return np.eye(n)[model.states.index(name)], np.zeros(m)
    if signal in ("p", "r"):
        s, c = math.sin(model.alpha0), math.cos(model.alpha0)
        ip, ir = model.states.index("p"), model.states.index("r")
        C = np.zeros(n)
        # p_body = c p_s - s r_s; r_body = s p_s + c r_s
        C[ip], C[ir] = (c, -s) if signal == "p" else (s, c)
        return C, np.zeros(m)
    if signal == "h":  # h_dot = V gamma; element_tf integrates it
        _A, _B, C1, D1 = model.output("gamma")
        return model.V * C1[0], model.V * D1[0]
    if signal == "hdot":  # the sink rate's negative, h_dot = V gamma (ft/s), no integrator
        _A, _B, C1, D1 = model.output("gamma")
        return model.V * C1[0], model.V * D1[0]
    if signal == "mach":  # M = u / a: the perturbation's Mach at the condition's speed of sound
        if model.speed_of_sound is None:
            raise ValueError("a mach loop needs the condition's speed of sound, which this model does not carry")
        _A, _B, C1, D1 = model.output("u")
        return C1[0] / model.speed_of_sound, D1[0] / model.speed_of_sound
    _A, _B, C1, D1 = model.output(signal)
    return C1[0], D1[0]


def _airframe(model: LinearModel, signals: list[str]) -> control.StateSpace:
    rows = [sensor_rows(model, s) for s in signals]
    C = np.array([r[0] for r in rows]) if rows else np.zeros((0, model.A.shape[0]))
    D = np.array([r[1] for r in rows]) if rows else np.zeros((0, model.B.shape[1]))
    return control.ss(
        model.A,
        model.B,
        C,
        D,
        inputs=list(model.inputs),
        outputs=[f"y_{s}" for s in signals],
        states=list(model.states),
        name="airframe",
    )


def _with_engine(model: LinearModel, loops: list[Loop]) -> tuple[LinearModel, list[Any]]:
    """A derivative-form model driven by a throttle loop gets its thrust input (lbf) and the
    engine K_T c/(s + c) from the throttle (rad) to it; a state space with a ``throttle``
    input column is driven there directly (its own engine model, no engine element added)."""
    if not any(lp.surface == "throttle" for lp in loops) or "throttle" in model.inputs:
        return model, []
    if model.thrust is None:
        raise ValueError(
            "a loop drives the throttle but the model has no thrust input: give controls.throttle "
            "(thrust_per_rad, spool_up, thrust_line_z), or a state space with a throttle input"
        )
    import dataclasses

    plant = dataclasses.replace(model, B=np.column_stack([model.B, model.thrust.b]), inputs=(*model.inputs, "thrust"))
    engine = _named_ss(model.thrust.engine_tf(), "throttle", "thrust", "engine: spool-up", "engine")
    terms = [f"a{k}" for k, lp in enumerate(loops) if lp.surface == "throttle"]
    return plant, [engine, control.summing_junction(inputs=terms, output="throttle", name="sum_throttle")]


#: open-loop interconnections already built, by (model, loops without their gains, signals):
#: a gain study or a root following closes the same open loop at many gains, and building it
#: (control.interconnect) costs far more than closing it
_OPEN_LOOPS: collections.OrderedDict[bytes, control.StateSpace] = collections.OrderedDict()
_OPEN_LOOPS_MAX = 128


def _open_loop_key(model: LinearModel, loops: list[Loop], signals_out: tuple[str, ...]) -> bytes:
    """What the interconnection depends on: the model's content and the loops but their gains."""
    shape = [lp.model_dump_json(exclude={"gain"}) for lp in loops]
    return hashlib.sha256(pickle.dumps((model, shape, signals_out), protocol=4)).digest()


def open_loop(model: LinearModel, loops: list[Loop], signals_out: tuple[str, ...] = ()) -> control.StateSpace:
    """The airframe with every loop's filter and actuator, the feedback paths open (built once
    per model and loop structure: :func:`_build_open_loop`; the gains do not enter it)."""
    key = _open_loop_key(model, loops, signals_out)
    sys = _OPEN_LOOPS.get(key)
    if sys is None:
        sys = _build_open_loop(model, loops, signals_out)
        _OPEN_LOOPS[key] = sys
        if len(_OPEN_LOOPS) > _OPEN_LOOPS_MAX:
            _OPEN_LOOPS.popitem(last=False)
    else:
        _OPEN_LOOPS.move_to_end(key)
    return sys


def _build_open_loop(model: LinearModel, loops: list[Loop], signals_out: tuple[str, ...] = ()) -> control.StateSpace:
    """The airframe with every loop's filter and actuator, the feedback paths open.

    Inputs: the pilot's surface commands ``pilot_<surface>`` (one per model input), then
    ``u<k>``, the command of loop k before its actuator. Outputs: ``y<k>``, the filtered
    measurement H_k(s)·input_k. Closing loop k is ``u<k> = gain_k · y<k>``. A throttle loop
    of a derivative-form model drives the engine and the thrust input (:func:`_with_engine`);
    the pilot has no throttle input there (the throttle is fixed but for the loops).
    ``signals_out`` appends the raw airframe signals ``y_<signal>`` of those loop inputs as
    outputs after the ``y<k>`` (for step responses; ``h`` gives its rate, V gamma).
    """
    signals: list[str] = sorted({str(lp.input) for lp in loops} | set(signals_out))
    plant, engine = _with_engine(model, loops)
    plant = path_model(plant, signals)
    systems: list[Any] = [_airframe(plant, signals)]
    names = [lp.name for lp in loops]
    for k, lp in enumerate(loops):
        if lp.target is not None and lp.target not in names:
            raise ValueError(f"loop {lp.name!r}: target: {lp.target!r} is not among the loops closed on this axis")
        feeders = [j for j, o in enumerate(loops) if o.target == lp.name]
        measured, altimeter = f"y_{lp.input}", True
        if lp.beam is not None:  # the beam's angle d/R, before the filter (R(t) acts here, path.py)
            scale = control.tf([path_scale(lp)], [1.0])
            systems.append(_named_ss(scale, measured, f"b{k}", f"{lp.name}: beam", f"beam{k}"))
            measured = f"b{k}"
        if feeders:  # a cascade's inner loop filters (input - reference), the reference the feeders' sum
            if lp.input == "h":  # integrate the rate to h first: the reference is an altitude
                alt = control.tf([1.0], [1.0, 0.0])
                systems.append(_named_ss(alt, measured, f"hm{k}", f"{lp.name}: altimeter", f"alt{k}"))
                measured, altimeter = f"hm{k}", False
            ins = [measured, *(f"a{j}" for j in feeders)]
            systems.append(
                control.ss([], [], [], [[1.0] + [-1.0] * len(feeders)], inputs=ins, outputs=[f"e{k}"], name=f"err{k}")
            )
            measured = f"e{k}"
        systems.append(_named_ss(element_tf(lp, altimeter), measured, f"y{k}", f"{lp.name}: filter", f"H{k}"))
        act = control.tf([lp.actuator], [1.0, lp.actuator]) if lp.actuator else control.tf([1.0], [1.0])
        systems.append(_named_ss(act, f"u{k}", f"a{k}", f"{lp.name}: actuator", f"act{k}"))
    for surface in model.inputs:
        terms = [f"pilot_{surface}", *(f"a{k}" for k, lp in enumerate(loops) if lp.surface == surface)]
        systems.append(control.summing_junction(inputs=terms, output=surface, name=f"sum_{surface}"))
    systems.extend(engine)
    inputs = [f"pilot_{s}" for s in model.inputs] + [f"u{k}" for k in range(len(loops))]
    outputs = [f"y{k}" for k in range(len(loops))] + [f"y_{sig}" for sig in signals_out]
    return control.interconnect(systems, inplist=inputs, outlist=outputs)


def _state_names(model: LinearModel, sys: control.StateSpace) -> tuple[str, ...]:
    labels = list(sys.state_labels)
    n = len(model.states)
    extra = [lab.split("_", 1)[1] if "_" in lab else lab for lab in labels[n:]]
    return (*model.states, *extra)


def _close_matrices(
    A: np.ndarray, B: np.ndarray, C: np.ndarray, D: np.ndarray, m: int, gains: np.ndarray
) -> tuple[np.ndarray, np.ndarray]:
    """Close u_loop = G y: (A_cl, B_cl) for the first m (pilot) inputs."""
    Bp, Bu = B[:, :m], B[:, m:]
    Dp, Du = D[:, :m], D[:, m:]
    G = np.diag(gains)
    k = len(gains)
    M = np.linalg.solve(np.eye(k) - G @ Du, G)  # (I - G Du)^-1 G
    return A + Bu @ M @ C, Bp + Bu @ M @ Dp


def _period(loops: list[Loop]) -> float | None:
    periods = {lp.sample_period for lp in loops if lp.sample_period is not None}
    if not periods:
        return None
    if len(periods) > 1 or any(lp.sample_period is None for lp in loops):
        raise ValueError("the loops of one axis must all be digital with one sample period, or all analog")
    return periods.pop()


def _equivalent_continuous(Ad: np.ndarray, Bd: np.ndarray, T: float) -> tuple[np.ndarray, np.ndarray]:
    """(A, B) of the continuous model whose ZOH discretisation is (Ad, Bd): logm of the
    augmented matrix [[Ad, Bd], [0, I]] divided by T."""
    n, m = Bd.shape
    M = np.block([[Ad, Bd], [np.zeros((m, n)), np.eye(m)]])
    L = scipy.linalg.logm(M) / T
    if np.max(np.abs(np.imag(L))) > 1e-6 * max(1.0, float(np.max(np.abs(L)))):
        raise ValueError("the sampled loop has a root on the negative real z axis (no real equivalent s-plane model)")
    L = np.real(L)
    return L[:n, :n], L[:n, n:]


@dataclass(frozen=True)
class Augmented:
    """An axis with its loops closed: the closed-loop model and what went into it."""

    model: LinearModel
    loops: tuple[Loop, ...]
    sample_period: float | None
    z_eigenvalues: tuple[complex, ...] = ()
    open_matrices: tuple[np.ndarray, np.ndarray, np.ndarray, np.ndarray] | None = None  # z plane when digital
    gains: tuple[float, ...] = ()

    @functools.cached_property
    def _feedback_increment(self) -> np.ndarray | None:
        """Bu G C when no loop feeds its command straight through to a measurement (D_uu = 0,
        the usual case: every loop has an actuator or a filter with a lag): the closed loop is
        then linear in the gains, and a root following needs no solve per step."""
        assert self.open_matrices is not None
        A, B, C, D = self.open_matrices
        m = len(self.model.inputs)
        if np.any(D[:, m:] != 0.0):
            return None
        return B[:, m:] @ np.diag(np.array(self.gains, dtype=float)) @ C

    def eigenvalues_scaled(self, s: float) -> np.ndarray:
        """s-plane roots with every loop gain scaled by ``s`` (0: bare airframe and loop elements)."""
        assert self.open_matrices is not None
        A, B, C, D = self.open_matrices
        m = len(self.model.inputs)
        if self._feedback_increment is not None:  # no loop feeds through: A_cl = A + s Bu G C
            Acl = A + s * self._feedback_increment
        else:
            Acl, _ = _close_matrices(A, B, C, D, m, s * np.array(self.gains))
        lam = np.linalg.eigvals(Acl)
        if self.sample_period is None:
            return lam
        return np.log(lam.astype(complex)) / self.sample_period


def close(model: LinearModel, loops: list[Loop], gains: list[float] | None = None) -> Augmented:
    """Close ``loops`` around ``model`` at their gains (or ``gains``)."""
    sys = open_loop(model, loops)
    g = np.array([lp.gain for lp in loops] if gains is None else gains, dtype=float)
    m = len(model.inputs)
    T = _period(loops)
    A, B, C, D = (np.asarray(x, dtype=float) for x in (sys.A, sys.B, sys.C, sys.D))
    zeig: tuple[complex, ...] = ()
    if T is not None:
        d = control.c2d(control.ss(A, B, C, D), T, method="zoh")
        A, B, C, D = (np.asarray(x, dtype=float) for x in (d.A, d.B, d.C, d.D))
        Ad, Bd = _close_matrices(A, B, C, D, m, g)
        zeig = tuple(complex(z) for z in np.linalg.eigvals(Ad))
        Acl, Bcl = _equivalent_continuous(Ad, Bd, T)
    else:
        Acl, Bcl = _close_matrices(A, B, C, D, m, g)
    from workbench.dynamics.linear_model import LinearModel

    names = _state_names(model, sys)
    note = "; ".join(_describe(lp, gi) for lp, gi in zip(loops, g))
    thrust = (model.thrust.note,) if model.thrust is not None and any(lp.surface == "throttle" for lp in loops) else ()
    closed = LinearModel(
        model.axis,
        Acl,
        Bcl,
        names,
        model.inputs,
        model.V,
        model.alpha0,
        model.gamma0,
        model.source,
        (*model.assumptions, f"augmented: {note}", *thrust),
        model.derivatives,
        model.foreign_states,
        names[len(model.states) :],
        speed_of_sound=model.speed_of_sound,
    )
    return Augmented(closed, tuple(loops), T, zeig, (A, B, C, D), tuple(float(x) for x in g))


def _describe(lp: Loop, gain: float) -> str:
    drives = lp.surface if lp.surface is not None else f"reference of {lp.target}"
    parts = [f"{lp.name} ({lp.input} -> {drives}, gain {gain:.4g} {lp.gain_unit}"]
    for key, unit in (("washout", "s"), ("actuator", "1/s"), ("sensor", "s"), ("lead", "s"), ("lag", "s")):
        v = getattr(lp, key)
        if v is not None:
            parts.append(f"{key} {v:.4g} {unit}")
    if lp.compensator is not None:
        parts.append("compensator " + " · ".join(el.describe() for el in lp.compensator))
    if lp.delay is not None:
        parts.append(f"delay {lp.delay:.4g} s (Pade order {lp.pade_order})")
    if lp.sample_period is not None:
        parts.append(f"sampled every {lp.sample_period:.4g} s (ZOH)")
    return ", ".join(parts) + ")"


# ------------------------------------------------------------------ one loop broken


@dataclass(frozen=True)
class BrokenLoop:
    """Loop k open (the others closed at their gains): closing it at gain K gives
    A + K b (1 - K d)^-1 c. ``sys`` is the SISO system from u_k to y_k."""

    sys: control.StateSpace  # continuous or discrete (dt = T)
    A: np.ndarray
    b: np.ndarray
    c: np.ndarray
    d: float
    T: float | None

    def closed_A(self, K: float) -> np.ndarray:
        return self.A + np.outer(self.b, self.c) * (K / (1.0 - K * self.d))

    def eigenvalues(self, K: float) -> np.ndarray:
        """Closed-loop roots in the s plane (z-plane roots mapped by s = ln z / T)."""
        lam = np.linalg.eigvals(self.closed_A(K))
        if self.T is None:
            return lam
        return np.log(lam.astype(complex)) / self.T

    def z_eigenvalues(self, K: float) -> np.ndarray:
        return np.linalg.eigvals(self.closed_A(K))


def broken_loop(model: LinearModel, loops: list[Loop], index: int) -> BrokenLoop:
    """Loop ``index`` open, the other loops closed at their gains (z plane when digital)."""
    sys = open_loop(model, loops)
    m = len(model.inputs)
    A, B, C, D = (np.asarray(x, dtype=float) for x in (sys.A, sys.B, sys.C, sys.D))
    T = _period(loops)
    if T is not None:
        d = control.c2d(control.ss(A, B, C, D), T, method="zoh")
        A, B, C, D = (np.asarray(x, dtype=float) for x in (d.A, d.B, d.C, d.D))
    S = [k for k in range(len(loops)) if k != index]
    cols = [m + k for k in S]
    g = np.diag([loops[k].gain for k in S])
    # u_S = M (C_S x + D_Sk u_k) with M = (I - G D_SS)^-1 G
    M = np.linalg.solve(np.eye(len(S)) - g @ D[np.ix_(S, cols)], g) if S else np.zeros((0, 0))
    Bs, Cs = B[:, cols], C[S]
    Dsk, Dks = D[S, m + index], D[index, cols]
    A2 = A + Bs @ M @ Cs
    b = B[:, m + index] + Bs @ M @ Dsk
    c = C[index] + Dks @ M @ Cs
    dk = float(D[index, m + index] + Dks @ M @ Dsk)
    siso = control.ss(A2, b[:, None], c[None, :], [[dk]], dt=T if T is not None else 0)
    return BrokenLoop(siso, A2, b, c, dk, T)


def closed_poles(bl: BrokenLoop, K: float) -> np.ndarray:
    return bl.eigenvalues(K)


def loop_margins(bl: BrokenLoop, K: float) -> dict[str, float | None]:
    """Gain and phase margins of loop k at gain K (control.stability_margins on -K·y/u).

    The loop closes as u = K y (positive feedback), i.e. negative feedback of L = -K·G_yu.
    ``gain_margin`` in dB; ``critical_gain`` = K times the margin factor (None: infinite).
    """
    L = -K * bl.sys
    gm, pm, _sm, wpc, wgc, _wms = control.stability_margins(L)
    # a washout (L(0) = 0) reports a "phase crossover" at w = 0 with an astronomically large
    # margin: that is an infinite margin. A finite one at w = 0 is real: a root crossing s = 0
    gm_ok = gm is not None and np.isfinite(gm) and 0 < gm < 1e8 and np.isfinite(wpc)
    pm_ok = pm is not None and np.isfinite(pm)
    if pm_ok:  # the distance of the crossover phase from -180 deg, either way round
        pm = 180.0 - abs((pm - 180.0 + 180.0) % 360.0 - 180.0)
    return {
        "gain_margin_db": 20.0 * math.log10(gm) if gm_ok else None,
        "phase_crossover": float(wpc) if gm_ok and np.isfinite(wpc) else None,
        "critical_gain": K * float(gm) if gm_ok else None,
        "phase_margin_deg": float(pm) if pm_ok else None,
        "gain_crossover": float(wgc) if pm_ok and np.isfinite(wgc) else None,
    }


# ------------------------------------------------------------------ root-locus toolkit


def asymptotes(num: list[float], den: list[float]) -> tuple[float | None, list[float]]:
    """Centroid (1/s) and angles (deg) of the root-locus asymptotes of K·num/den (K > 0)."""
    z, p = np.roots(num), np.roots(den)
    k = len(p) - len(z)
    if k <= 0:
        return None, []
    centroid = float(np.real(p.sum() - z.sum()) / k)
    return centroid, [180.0 * (2 * i + 1) / k for i in range(k)]


def departure_angle(num: list[float], den: list[float], pole: complex) -> float:
    """Departure angle (deg, in (-180, 180]) of the K > 0 locus from a simple complex pole:
    sum of zero angles - sum of the other poles' angles - 180 (Roskam eqn 9.62)."""
    z, p = np.roots(num), np.roots(den)
    near = int(np.argmin(np.abs(p - pole)))
    pole = complex(p[near])
    others = [q for i, q in enumerate(p) if i != near]
    ang = sum(np.angle(pole - q, deg=True) for q in z) - sum(np.angle(pole - q, deg=True) for q in others) - 180.0
    return float((ang + 180.0) % 360.0 - 180.0)


def tf_margins(num: list[float], den: list[float]) -> dict[str, float | None]:
    """Margins of the negative-feedback loop L = num/den (the textbook's form, K = 1)."""
    sys = control.ss(control.tf(num, den))
    bl = BrokenLoop(sys, np.asarray(sys.A), np.asarray(sys.B)[:, 0], np.asarray(sys.C)[0], float(sys.D[0, 0]), None)
    m = loop_margins(bl, -1.0)  # u = -y closes num/den in negative feedback
    if m["critical_gain"] is not None:
        m["critical_gain"] = abs(m["critical_gain"])  # the factor on K = 1
    return m


def closed_loop_roots(num: list[float], den: list[float], K: float) -> np.ndarray:
    """Roots of den + K num (negative feedback of K num/den)."""
    n = np.pad(np.asarray(num, dtype=float), (len(den) - len(num), 0))
    return np.roots(np.asarray(den, dtype=float) + K * n)


def error_constants(num: list[float], den: list[float]) -> dict[str, float]:
    """System type and the position, velocity and acceleration error constants K_P, K_V, K_A
    of an open loop num/den (lim s->0 of s^k G), with inf where the limit is infinite."""
    d = np.trim_zeros(np.asarray(den, dtype=float), "b")
    kind = len(den) - len(d)  # free integrators
    n0 = float(np.asarray(num, dtype=float)[-1])
    base = n0 / float(d[-1])
    out = {"type": float(kind)}
    for k, name in enumerate(("K_P", "K_V", "K_A")):
        out[name] = math.inf if k < kind else (base if k == kind else 0.0)
    return out


def gain_at(num: list[float], den: list[float], s: complex) -> float:
    """Magnitude condition: the K with 1 + K num(s)/den(s) = 0 at a point s of the locus."""
    return float(abs(np.polyval(den, s)) / abs(np.polyval(num, s)))


# ------------------------------------------------------------------ digital


def jury_stable(coeffs: list[float]) -> bool:
    """Jury's test: all roots of the polynomial (highest power first) inside |z| < 1."""
    a = np.asarray(coeffs, dtype=float)
    if a[0] < 0:
        a = -a
    n = len(a) - 1
    if n == 0:
        return True
    if np.polyval(a, 1.0) <= 0 or (-1) ** n * np.polyval(a, -1.0) <= 0 or abs(a[-1]) >= a[0]:
        return False
    row = a[::-1].copy()  # ascending powers: a0 ... an
    while len(row) > 3:
        k = len(row) - 1
        nxt = np.array([row[0] * row[j] - row[k] * row[k - j] for j in range(k)])
        if abs(nxt[0]) <= abs(nxt[-1]):
            return False
        row = nxt
    return True


def critical_sample_period(model: LinearModel, loops: list[Loop], t_max: float = 2.0) -> float | None:
    """Smallest sample period (s) at which the sampled closed loop is unstable (bisection to
    0.1 %); None when it stays stable up to ``t_max``."""

    def unstable(T: float) -> bool:
        digital = [lp.model_copy(update={"sample_period": T}) for lp in loops]
        sys = open_loop(model, digital)
        A, B, C, D = (np.asarray(x, dtype=float) for x in (sys.A, sys.B, sys.C, sys.D))
        d = control.c2d(control.ss(A, B, C, D), T, method="zoh")
        m = len(model.inputs)
        Ad, _ = _close_matrices(
            np.asarray(d.A), np.asarray(d.B), np.asarray(d.C), np.asarray(d.D), m, np.array([lp.gain for lp in loops])
        )
        return bool(np.max(np.abs(np.linalg.eigvals(Ad))) >= 1.0)

    grid = np.geomspace(1e-3, t_max, 60)
    prev = None
    for T in grid:
        if unstable(float(T)):
            if prev is None:
                return float(T)
            lo, hi = prev, float(T)
            while hi - lo > 1e-3 * hi:
                mid = 0.5 * (lo + hi)
                lo, hi = (lo, mid) if unstable(mid) else (mid, hi)
            return hi
        prev = float(T)
    return None
