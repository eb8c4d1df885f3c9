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

**Digital loops** (``sample_period: T``, zero-order hold): the step response is that of the
sampled closed loop (:func:`workbench.dynamics.digital.sampled_reference_system`) at the sample
instants t = nT, with the continuous output between the samples (``intersample``) when the
window holds few enough samples to draw it; the metrics read the samples (``control.step_info``
on the sampled sequence: times are multiples of T), the steady state is the sampled loop's DC
gain (z = 1), the error constants those of the pulse transfer function L(z)
(:func:`workbench.dynamics.digital.pulse_error_constants`). :func:`time_responses` gives a
digital loop's ``step`` beside ``step_continuous``, the same loops analog (the effect of
sampling), and the same for the ramps.

**Ramp responses** (:func:`ramp_summary`): a unit ramp of the reference, r(t) = t (one unit
of the input per second), the tracking error e = r − y. With T_cl the closed loop from the
reference: when T_cl(0) ≠ 1 (type 0, or a filter that does not pass DC) the error grows without
bound, at (1 − T_cl(0)) per second; otherwise it tends to the velocity lag
e_ss = lim (1 − T_cl(s))/s = c A⁻² b (analog; digital: T c (I − A)⁻² b). Where the loop is
unity feedback (H(s) ≡ 1: no sensor, washout, lead, lag, compensator or delay, not ``h``) that is
the error-constant value 1/K_V (type 1; type 0: grows, type ≥ 2: 0).
"""

from __future__ import annotations

import math
from typing import TYPE_CHECKING, Any

import control
import numpy as np

from workbench.dynamics.digital import intersample_response, pulse_error_constants, sampled_reference_system
from workbench.dynamics.sas import Loop, broken_loop, element_tf, error_constants, open_loop, path_scale

if TYPE_CHECKING:
    from workbench.dynamics.linear_model import LinearModel

__all__ = ["reference_system", "step_summary", "ramp_summary", "time_responses", "time_grid", "SIGNAL_UNITS"]

N_SIM = 4001  # simulation samples (step_info resolution: t_final / 4000)
N_KEEP = 401  # samples kept in the results for the chart
T_MIN, T_MAX = 5.0, 3000.0  # s
MAX_SAMPLES = 20000  # a digital loop's window, in samples (longer windows are cut: the note says so)
KEEP_SAMPLES = 1001  # samples kept in the results (every k-th beyond)
INTERSAMPLE_SAMPLES, INTERSAMPLE_SUB = 200, 10  # the output between the samples: over the first 200, 10 sub-steps each
#: the unit of each loop input signal (and of its reference)
SIGNAL_UNITS = {"u": "ft/s", "alpha": "rad", "theta": "rad", "beta": "rad", "phi": "rad",
                "q": "rad/s", "p": "rad/s", "r": "rad/s", "nz": "g", "h": "ft"}
SIGNAL_UNITS.update({"gamma": "rad", "hdot": "ft/s", "mach": "dimensionless"})  # longitudinal path signals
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


def _unity_feedback(lp: Loop) -> bool:
    """H(s) ≡ 1: the loop's error is r − y itself (the textbook's unity feedback)."""
    h = element_tf(lp)
    return lp.input != "h" and h.num[0][0].size == 1 and h.den[0][0].size == 1 and h.num[0][0][0] == h.den[0][0][0]


def _step_metrics(info: dict[str, Any], y_ss: float, unit: str, peak_note: str) -> dict[str, Any]:
    """The step metrics of ``control.step_info`` with their units, in the results' order."""
    return {
        "rise_time": _q(info["RiseTime"], "s"),
        "settling_time": _q(info["SettlingTime"], "s"),
        "settling_threshold": {"value": 2.0, "unit": "%"},
        "overshoot": _q(info["Overshoot"], "%"),
        "peak": {**_q(info["Peak"], unit), "note": peak_note},
        "peak_time": _q(info["PeakTime"], "s"),
        "steady_state_value": _q(y_ss, unit),
        "steady_state_error": _q(1.0 - y_ss, unit),
    }


def _error_constants(model: LinearModel, loops: list[Loop], index: int) -> dict[str, Any]:
    """Type and K_P, K_V, K_A of L = -gain·(u_k -> y_k) when H(0) = 1 (unity feedback at DC);
    of the pulse transfer function L(z) when the loops are sampled."""
    lp = loops[index]
    h0 = control.dcgain(element_tf(lp)) if lp.input != "h" else math.inf
    if not (math.isfinite(h0) and abs(h0 - 1.0) < 1e-12):
        return {"applies": False, "note": "the loop's filter H(s) does not pass DC unchanged (washout or altimeter)"}
    bl = broken_loop(model, loops, index)
    tf = control.ss2tf(-lp.gain * bl.sys)
    num, den = (np.asarray(x[0][0], dtype=float) for x in (tf.num, tf.den))
    if bl.T is not None:  # z plane: poles at z = 1 are the free integrators
        ec = pulse_error_constants(num, den, bl.T)
    else:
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
        "note": ("of the pulse transfer function L(z) = -gain*H*actuator*G sampled (ZOH): K_P = L(1), "
                 "K_V = lim (z-1) L(z)/T, K_A = lim (z-1)^2 L(z)/T^2" if bl.T is not None else
                 "of L = -gain*H*actuator*G (negative-feedback form)") + "; \"inf\" where infinite",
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
    if _sample_period(loops) is not None:
        return _digital_step(model, loops, index, head)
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
        **_step_metrics(info, y_ss, unit, "absolute peak value, max |y| (control.step_info)"),
        "error_constants": _error_constants(model, loops, index),
        "time": {"value": [float(x) for x in t[keep]], "unit": "s"},
        "response": {"value": [float(x) for x in y[keep]], "unit": unit},
    }


# ------------------------------------------------------------------ digital loops


def _samples(T: float, poles_z: np.ndarray) -> tuple[np.ndarray, str | None]:
    """The sample instants of a digital loop's window: the analog rule (time_grid) on the
    s-plane roots ln z / T, a whole number of samples, at most MAX_SAMPLES."""
    s = np.log(np.maximum(np.abs(poles_z), 1e-300)) / T + 1j * np.angle(poles_z) / T
    t_final = float(time_grid(s)[-1])
    n = max(int(math.ceil(t_final / T - 1e-9)), 10)
    note = None
    if n > MAX_SAMPLES:
        note = f"window cut to {MAX_SAMPLES} samples ({MAX_SAMPLES * T:g} s) of the {t_final:g} s the slowest root asks"
        n = MAX_SAMPLES
    return np.arange(n + 1) * T, note


def _keep(t: np.ndarray, *ys: np.ndarray) -> tuple[list[float], ...]:
    step = max(1, int(math.ceil((len(t) - 1) / (KEEP_SAMPLES - 1))))
    return tuple([float(v) for v in x[::step]] for x in (t, *ys))


def _sample_period(loops: list[Loop]) -> float | None:
    """The axis's sample period (None: analog); the loops of one axis share one (sas.close)."""
    periods = {x.sample_period for x in loops}
    if len(periods) > 1:
        raise ValueError("the loops of one axis must all be digital with one sample period, or all analog")
    return periods.pop()


def _digital_step(model: LinearModel, loops: list[Loop], index: int, head: dict[str, Any]) -> dict[str, Any]:
    lp = loops[index]
    T = _sample_period(loops)
    assert T is not None
    unit = SIGNAL_UNITS[lp.input]
    head = {**head, "sampled": True, "sample_period": {"value": T, "unit": "s"},
            "injection": head["injection"] + f"; sampled every {T:g} s, commands held (ZOH)"}
    sysd = sampled_reference_system(model, loops, index, T)
    z = np.linalg.eigvals(np.asarray(sysd.A))
    if z.size and max(abs(z)) >= 1.0:
        return {**head, "evaluated": False, "note": "the sampled closed loop is not stable (|z| >= 1): no steady state"}
    t, cut = _samples(T, z)
    A, b, c, d = _arrays(sysd)
    y_ss = float((c @ np.linalg.solve(np.eye(A.shape[0]) - A, b) + d)[0, 0]) if A.size else float(d[0, 0])
    y = np.asarray(control.step_response(sysd, timepts=t).outputs, dtype=float).reshape(-1)
    s_roots = np.log(np.maximum(np.abs(z), 1e-300)) / T
    unmet = _unmeasurable(y, y_ss, float(t[-1]), s_roots.astype(complex))
    if unmet:
        return {**head, "evaluated": False, "note": unmet}
    info = control.step_info(y, timepts=t, final_output=y_ss)
    ts, ys = _keep(t, y)
    out = {
        **head,
        "evaluated": True,
        **_step_metrics(info, y_ss, unit, "absolute peak value at the samples, max |y(nT)|"),
        "error_constants": _error_constants(model, loops, index),
        "time": {"value": ts, "unit": "s", "note": "the sample instants nT" + (
            "" if len(ts) == len(t) else f" (every {int(round((ts[1] - ts[0]) / T))}-th sample kept)")},
        "response": {"value": ys, "unit": unit},
        "metrics_note": "read on the samples: times are multiples of the sample period",
    }
    if cut:
        out["window_note"] = cut
    n = min(len(t) - 1, INTERSAMPLE_SAMPLES)
    ti, yi = intersample_response(model, loops, index, T, np.ones(n), INTERSAMPLE_SUB)
    out["intersample"] = {
        "time": {"value": [float(x) for x in ti], "unit": "s"},
        "response": {"value": [float(x) for x in yi], "unit": unit},
        "note": f"the continuous output between the samples over the first {n} samples ({n * T:g} s; "
        f"{INTERSAMPLE_SUB} sub-steps per sample, the command held)",
    }
    return out


# ------------------------------------------------------------------ ramps


def ramp_summary(model: LinearModel, loops: list[Loop], index: int) -> dict[str, Any]:
    """The loop's closed-loop response to a unit ramp of its reference, r(t) = t (units/s),
    the tracking error e = r - y and its steady state against the error constants."""
    lp = loops[index]
    unit = SIGNAL_UNITS[lp.input]
    T = _sample_period(loops)
    head: dict[str, Any] = {"reference": {"value": 1.0, "unit": f"{unit}/s", "note": "r(t) = t · 1 " + unit + "/s"},
                            "output": lp.input, "error": "e = r - y"}
    if T is not None:
        head.update({"sampled": True, "sample_period": {"value": T, "unit": "s"}})
        sys = sampled_reference_system(model, loops, index, T)
        z = np.linalg.eigvals(np.asarray(sys.A))
        if z.size and max(abs(z)) >= 1.0:
            return {**head, "evaluated": False, "note": "the sampled closed loop is not stable (|z| >= 1)"}
        t, _cut = _samples(T, z)
    else:
        sys = reference_system(model, loops, index)
        poles = np.linalg.eigvals(np.asarray(sys.A))
        if poles.size and max(poles.real) >= 0.0:
            return {**head, "evaluated": False, "note": "the closed loop is not stable: no steady state"}
        t = time_grid(poles)
    A, b, c, d = _arrays(sys)
    n = A.shape[0]
    y = np.asarray(control.forced_response(sys, timepts=t, inputs=t).outputs, dtype=float).reshape(-1)
    err = t - y
    if T is None:
        dc = float((d - c @ np.linalg.solve(A, b))[0, 0])
    else:
        dc = float((c @ np.linalg.solve(np.eye(n) - A, b) + d)[0, 0])
    if abs(dc - 1.0) > 1e-9:
        e_ss = math.inf if dc < 1.0 else -math.inf
        growth = _q(1.0 - dc, f"{unit}/s")
        kind_note = f"T_cl(0) = {dc:.6g} (not 1): the error grows without bound at (1 - T_cl(0)) per second"
    else:
        if T is None:
            e_ss = float((c @ np.linalg.solve(A, np.linalg.solve(A, b)))[0, 0])
        else:
            e_ss = T * float((c @ np.linalg.solve(np.eye(n) - A, np.linalg.solve(np.eye(n) - A, b)))[0, 0])
        growth = _q(0.0, f"{unit}/s")
        kind_note = "T_cl(0) = 1: the error tends to the velocity lag lim (1 - T_cl)/s"
    ec = _error_constants(model, loops, index)
    if ec["applies"] and _unity_feedback(lp):
        kind = ec["type"]
        kv = ec["K_V"]["value"]
        by_constant = math.inf if kind == 0 else (1.0 / kv if kind == 1 else 0.0)
        constant = {"applies": True, "type": kind, "K_V": ec["K_V"], "value": _q(by_constant, unit),
                    "note": "1/K_V (type 0: grows; type 2 and above: 0); unity feedback, H(s) = 1"}
    else:
        constant = {"applies": False,
                    "note": "1/K_V is the ramp error of unity feedback only: this loop's H(s) is not 1"}
    if T is not None:
        ts, ys, es = _keep(t, y, err)
    else:
        ts, ys, es = ([float(v) for v in x[:: (N_SIM - 1) // (N_KEEP - 1)]] for x in (t, y, err))
    return {
        **head,
        "evaluated": True,
        "steady_state_error": {**_q(e_ss, unit), "note": kind_note},
        "error_growth_rate": growth,
        "final_error": {**_q(float(err[-1]), unit), "note": f"simulated, at t = {t[-1]:g} s"},
        "error_constant": constant,
        "time": {"value": ts, "unit": "s"},
        "response": {"value": ys, "unit": unit},
        "tracking_error": {"value": es, "unit": unit},
    }


def time_responses(model: LinearModel, loops: list[Loop], index: int) -> dict[str, Any]:
    """The loop's ``step`` and ``ramp``; a digital loop's also as the same loops analog
    (``step_continuous``, ``ramp_continuous``) beside them."""
    out = {"step": step_summary(model, loops, index), "ramp": ramp_summary(model, loops, index)}
    if _sample_period(loops) is not None:
        analog = [x.model_copy(update={"sample_period": None}) for x in loops]
        out["step_continuous"] = step_summary(model, analog, index)
        out["ramp_continuous"] = ramp_summary(model, analog, index)
    return out
