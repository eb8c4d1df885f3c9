"""Step responses of the augmented aircraft's loops (computation only; the report draws them).

For loop k the reference enters at the loop's summing point after the loop's filter:
``surface command = gain · (H(s)·y − y_ref)`` — the positive-feedback form of the textbook's
``δ = K (y_ref − H y)`` (gain = −K). With a pure-gain sensor (H = 1, e.g. Roskam's
pitch-attitude hold) this is ``gain · H · (y − y_ref)``. The response is that of the loop's
input signal y itself (θ, u, q, h …; for ``h`` the integral of V γ; a path signal from its
kinematic state, a beam's angle at the beam's slant range), every other loop closed
at its gain, to a unit step of y_ref (1 unit of the input: 1 rad, 1 ft/s, 1 ft, 1 g).

Metrics from python-control: ``control.step_response`` and ``control.step_info`` (rise time
10-90 %, settling time to 2 %, overshoot %, peak) on one deterministic time grid; the
steady-state value by the final-value theorem (the closed loop's DC gain, valid when every
root is stable), the steady-state error 1 − y_ss; and, where the loop's filter passes DC
unchanged (H(0) = 1, unity feedback), the system type and error constants of the loop
transfer function L = −gain·H·actuator·G (sas.error_constants), whose e_ss = 1/(1 + K_P)
(type 0) or 0 (type ≥ 1) must equal 1 − y_ss.
"""

from __future__ import annotations

import math
from typing import TYPE_CHECKING, Any

import control
import numpy as np

from workbench.dynamics.sas import Loop, broken_loop, element_tf, error_constants, open_loop, path_scale

if TYPE_CHECKING:
    from workbench.dynamics.linear_model import LinearModel

__all__ = ["reference_system", "step_summary", "time_grid", "SIGNAL_UNITS"]

N_SIM = 4001  # simulation samples (step_info resolution: t_final / 4000)
N_KEEP = 401  # samples kept in the results for the chart
T_MIN, T_MAX = 5.0, 3000.0  # s
#: the unit of each loop input signal (and of its reference)
SIGNAL_UNITS = {"u": "ft/s", "alpha": "rad", "theta": "rad", "beta": "rad", "phi": "rad",
                "q": "rad/s", "p": "rad/s", "r": "rad/s", "nz": "g", "h": "ft"}
# path signals (sas.path_model): heading, deviations from a beam and the beam's angles
SIGNAL_UNITS.update({"psi": "rad", "glideslope_deviation": "ft", "glideslope_error": "rad",
                     "localizer_deviation": "ft", "localizer_error": "rad"})


def _arrays(sys: control.StateSpace) -> tuple[np.ndarray, ...]:
    return tuple(np.asarray(x, dtype=float) for x in (sys.A, sys.B, sys.C, sys.D))


def reference_system(model: LinearModel, loops: list[Loop], index: int) -> control.StateSpace:
    """SISO closed loop from loop ``index``'s reference to its input signal, all loops closed."""
    lp = loops[index]
    A, B, C, D = _arrays(open_loop(model, loops, (lp.input,)))
    m, k = len(model.inputs), len(loops)
    G = np.diag([x.gain for x in loops])
    M = np.linalg.solve(np.eye(k) - G @ D[:k, m:], G)  # u_loops = M (C_k x - e_index r)
    e = np.eye(k)[index]
    Acl = A + B[:, m:] @ M @ C[:k]
    b = -B[:, m:] @ M @ e
    scale = path_scale(lp)  # a beam's angle d/R from the deviation state
    c = scale * (C[k] + D[k, m:] @ M @ C[:k])
    d = float(-scale * D[k, m:] @ M @ e)
    if lp.input != "h":
        return control.ss(Acl, b[:, None], c[None, :], [[d]])
    # the altitude h = w x when the closed loop already integrates h_dot = c x + d r (the
    # loop's altimeter): w Acl = c, w b = d. A second integrator would add an uncontrollable
    # root at s = 0, which no steady state survives
    lhs = np.vstack([Acl.T, b[None, :]])
    rhs = np.append(c, d)
    w = np.linalg.lstsq(lhs, rhs, rcond=None)[0]
    if np.linalg.norm(lhs @ w - rhs) <= 1e-9 * max(1.0, float(np.linalg.norm(rhs))):
        return control.ss(Acl, b[:, None], w[None, :], [[0.0]])
    n = Acl.shape[0]  # the altitude: integrate h_dot = V gamma
    Aa = np.block([[Acl, np.zeros((n, 1))], [c[None, :], np.zeros((1, 1))]])
    return control.ss(Aa, np.append(b, d)[:, None], np.eye(n + 1)[[n]], [[0.0]])


def time_grid(poles: np.ndarray) -> np.ndarray:
    """0 to 8 / (slowest decay rate) s, clipped to [5, 3000] s, N_SIM samples."""
    rates = [-p.real for p in poles if -p.real > 1e-12]
    t_final = min(max(8.0 / min(rates), T_MIN), T_MAX) if rates else T_MAX
    return np.linspace(0.0, t_final, N_SIM)


def _q(value: float | None, unit: str) -> dict[str, Any]:
    """A quantity; +/-inf kept (written "inf" / "-inf", results.dumps), NaN is no value."""
    return {"value": None if value is None or math.isnan(value) else float(value), "unit": unit}


def _error_constants(model: LinearModel, loops: list[Loop], index: int) -> dict[str, Any]:
    """Type and K_P, K_V, K_A of L = -gain·(u_k -> y_k) when H(0) = 1 (unity feedback at DC)."""
    lp = loops[index]
    h0 = control.dcgain(element_tf(lp)) if lp.input != "h" else math.inf
    if not (math.isfinite(h0) and abs(h0 - 1.0) < 1e-12):
        return {"applies": False, "note": "the loop's filter H(s) does not pass DC unchanged (washout or altimeter)"}
    tf = control.ss2tf(-lp.gain * broken_loop(model, loops, index).sys)
    num, den = (np.asarray(x[0][0], dtype=float) for x in (tf.num, tf.den))
    num = np.where(np.abs(num) < 1e-10 * np.max(np.abs(num)), 0.0, num)
    den = np.where(np.abs(den) < 1e-10 * np.max(np.abs(den)), 0.0, den)
    ec = error_constants(list(num), list(den))
    kind = int(ec["type"])
    e_ss = 1.0 / (1.0 + ec["K_P"]) if kind == 0 else 0.0
    u = SIGNAL_UNITS[lp.input]
    return {
        "applies": True,
        "type": kind,
        "K_P": _q(ec["K_P"], "dimensionless"),
        "K_V": _q(ec["K_V"], "1/s"),
        "K_A": _q(ec["K_A"], "1/s^2"),
        "step_error": _q(e_ss, u),
        "note": "of L = -gain*H*actuator*G (negative-feedback form); \"inf\" where infinite",
    }


def _unmeasurable(y: np.ndarray, y_ss: float, t_final: float, poles: np.ndarray) -> str | None:
    """Why the rise time cannot be measured on this response, or None when it can.

    A closed loop whose reference does not reach the signal (steady state 0, e.g. gain 0) has
    nothing to rise to; one whose slowest root is too slow for the longest window (T_MAX)
    does not reach 90 % of its steady state within it."""
    if not math.isfinite(y_ss) or abs(y_ss) < 1e-12:
        return "the steady-state response to the reference is zero: no rise or settling to measure"
    if not np.all(np.isfinite(y)):
        return "the simulated response is not finite"
    reached = np.sign(y_ss) * (y - 0.9 * y_ss) >= 0
    if not reached.any():
        slowest = 1.0 / min(-p.real for p in poles)
        return (
            f"the response does not reach 90 % of its steady state within {t_final:g} s "
            f"(slowest closed-loop time constant {slowest:.3g} s): rise and settling not measured"
        )
    return None


def step_summary(model: LinearModel, loops: list[Loop], index: int) -> dict[str, Any]:
    """The loop's closed-loop unit-step response and its metrics (units in every value)."""
    lp = loops[index]
    unit = SIGNAL_UNITS[lp.input]
    head = {"reference": {"value": 1.0, "unit": unit}, "output": lp.input,
            "injection": "surface = gain * (H(s) * y - y_ref); other loops closed"}
    if lp.target is not None:  # a cascade's outer loop: its output is the target loop's reference
        head["injection"] = f"reference of {lp.target} = gain * (H(s) * y - y_ref); other loops closed"
    if any(x.sample_period is not None for x in loops):
        return {**head, "evaluated": False, "note": "digital loop: the step response is not computed"}
    sys = reference_system(model, loops, index)
    poles = np.linalg.eigvals(np.asarray(sys.A))
    if max(poles.real) >= 0.0:
        return {**head, "evaluated": False, "note": "the closed loop is not stable: no steady state"}
    t = time_grid(poles)
    y_ss = float(np.real(control.dcgain(sys)))  # final-value theorem: lim s->0 of s * G(s)/s
    resp = control.step_response(sys, timepts=t)
    y = np.asarray(resp.outputs, dtype=float).reshape(-1)
    unmet = _unmeasurable(y, y_ss, float(t[-1]), poles)
    if unmet:  # step_info would index past the end of the response (no 10-90 % crossing)
        return {**head, "evaluated": False, "note": unmet}
    info = control.step_info(sys, timepts=t, final_output=y_ss)
    keep = slice(None, None, (N_SIM - 1) // (N_KEEP - 1))
    return {
        **head,
        "evaluated": True,
        "rise_time": _q(info["RiseTime"], "s"),
        "settling_time": _q(info["SettlingTime"], "s"),
        "settling_threshold": {"value": 2.0, "unit": "%"},
        "overshoot": _q(info["Overshoot"], "%"),
        "peak": {**_q(info["Peak"], unit), "note": "absolute peak value, max |y| (control.step_info)"},
        "peak_time": _q(info["PeakTime"], "s"),
        "steady_state_value": _q(y_ss, unit),
        "steady_state_error": _q(1.0 - y_ss, unit),
        "error_constants": _error_constants(model, loops, index),
        "time": {"value": [float(x) for x in t[keep]], "unit": "s"},
        "response": {"value": [float(x) for x in y[keep]], "unit": unit},
    }
