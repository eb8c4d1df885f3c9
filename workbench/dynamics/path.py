"""Beam geometry and beam tracking over a shrinking range (Roskam Part II 11.7-11.8).

A glideslope or localizer receiver measures an *angle*, the deviation d from the beam over
the slant range R to the transmitter: Gamma = d/R (glideslope) and lambda = d/R (localizer;
the book's eqn 11.46 in degrees, lambda = 57.3 d/R). The loop that closes on that angle has
a gain proportional to 1/R, which grows as the airplane flies down the beam: the reason the
textbook schedules the coupler gain with range (DME, or a clock started at the outer
marker) or compensates the coupler. This module holds

- the geometry (:func:`beam_angle`, :func:`localizer_error_deg`, :func:`beam_edge`);
- the frozen-range closed loop ``A(R) = A0 + A1/R`` of a condition's loops
  (:func:`range_split`: the beam's 1/R is a static gain on the measured deviation state,
  so the closed loop is affine in 1/R; checked at a third range);
- the range at which the frozen-R closed loop loses stability (:func:`critical_range`,
  a scan down from the loop's R and bisection on R);
- the time-varying capture from an initial offset with R(t) = R0 - V_ground t
  (:func:`capture`: dx/dt = (A0 + A1/R(t)) x integrated by scipy's DOP853 at fixed
  tolerances on a fixed output grid, deterministic), stopped at a minimum range.

The ground speed is V cos(beam angle) on a glideslope (the trim path is the beam's) and
V cos(gamma0) on a localizer (the beam angle is the beam's half-width there). Sampled
(digital) loops are not simulated here (``ValueError``).
"""

from __future__ import annotations

import math
from dataclasses import dataclass
from typing import TYPE_CHECKING, Any

import numpy as np
import scipy.integrate

from workbench.aircraft.loops import BEAM_SIGNALS, Loop
from workbench.dynamics.sas import PATH_STATES, close

if TYPE_CHECKING:
    from workbench.dynamics.linear_model import LinearModel

__all__ = [
    "NM",
    "DEG_PER_RAD_BOOK",
    "beam_angle",
    "localizer_error_deg",
    "beam_edge",
    "ground_speed",
    "range_split",
    "frozen_roots",
    "critical_range",
    "Capture",
    "capture",
    "beam_summary",
    "CAPTURE_ANGLE",
    "R_MIN",
]

NM = 6076.115  # ft per international nautical mile
DEG_PER_RAD_BOOK = 57.3  # the book's rounding of 180/pi in eqn 11.46
#: the scan of frozen ranges below the loop's own R: this many geometric steps down to r_min
N_SCAN = 200
N_CAPTURE = 1001  # output samples of a capture


def beam_angle(d: float, R: float) -> float:
    """The receiver's angle (rad), linearised: d/R (d the deviation, R the slant range, ft)."""
    return d / R


def localizer_error_deg(d: float, R: float) -> float:
    """Localizer error angle in degrees, eqn 11.46 with 180/pi exact (the book's 57.3 d/R)."""
    return math.degrees(d / R)


def beam_edge(R: float, half_width: float) -> float:
    """The deviation (ft) at which the linear angle d/R reaches the beam's half-width (rad):
    full-scale deflection, R * half_width (the exact asin(d/R) is above it by half_width^2/6,
    3.2e-4 relative at 2.5 deg)."""
    return R * half_width


def ground_speed(model: LinearModel, loop: Loop) -> float:
    """ft/s along the beam: V cos(glide path angle) on a glideslope, V cos(gamma0) on a localizer."""
    assert loop.beam is not None
    if loop.input == "glideslope_error":
        return model.V * math.cos(loop.beam.angle)
    return model.V * math.cos(model.gamma0)


def _at(loops: list[Loop], index: int, R: float) -> list[Loop]:
    lp = loops[index]
    assert lp.beam is not None
    moved = lp.model_copy(update={"beam": lp.beam.model_copy(update={"distance": R})})
    return [*loops[:index], moved, *loops[index + 1:]]


def _beam_loop(loops: list[Loop], index: int) -> Loop:
    lp = loops[index]
    if lp.input not in BEAM_SIGNALS or lp.beam is None:
        raise ValueError(f"loop {lp.name!r}: not a beam loop ({' or '.join(BEAM_SIGNALS)} with beam:)")
    if any(x.sample_period is not None for x in loops):
        raise ValueError(f"loop {lp.name!r}: a sampled loop on the axis: the range study is continuous only")
    return lp


def range_split(model: LinearModel, loops: list[Loop], index: int) -> tuple[np.ndarray, np.ndarray, tuple[str, ...]]:
    """(A0, A1, states) with the closed loop at range R equal to A0 + A1/R (1/ft), from the
    closed loops at R0 and 2 R0, checked at R0/2 to 1e-9 of |A| (a ValueError otherwise)."""
    lp = _beam_loop(loops, index)
    assert lp.beam is not None
    R0 = lp.beam.distance
    a, b = close(model, _at(loops, index, R0)).model, close(model, _at(loops, index, 2.0 * R0)).model
    ua, ub = 1.0 / R0, 0.5 / R0
    A1 = (a.A - b.A) / (ua - ub)
    A0 = a.A - A1 * ua
    c = close(model, _at(loops, index, 0.5 * R0)).model.A
    if np.max(np.abs(A0 + A1 * (2.0 / R0) - c)) > 1e-9 * max(1.0, float(np.max(np.abs(c)))):
        raise ValueError(f"loop {lp.name!r}: the closed loop is not affine in 1/R (the beam gain is not static)")
    return A0, A1, a.states


def frozen_roots(split: tuple[np.ndarray, np.ndarray, tuple[str, ...]], R: float) -> np.ndarray:
    """Closed-loop roots (1/s) with the range frozen at R (ft)."""
    A0, A1, _ = split
    return np.linalg.eigvals(A0 + A1 / R)


def _unstable(split: tuple[np.ndarray, np.ndarray, tuple[str, ...]], R: float) -> bool:
    return bool(np.max(frozen_roots(split, R).real) >= 0.0)


def critical_range(
    model: LinearModel, loops: list[Loop], index: int, r_min: float, rtol: float = 1e-6
) -> float | None:
    """The largest range R (ft), from the loop's own R down to ``r_min``, at which the
    frozen-R closed loop loses stability (a root reaches Re s = 0); the loop's own R when it
    is unstable there already, None when it stays stable down to ``r_min``. Scan on a
    geometric grid of :data:`N_SCAN` ranges, then bisection on R to ``rtol``."""
    lp = _beam_loop(loops, index)
    assert lp.beam is not None
    split = range_split(model, loops, index)
    R0 = lp.beam.distance
    if _unstable(split, R0):
        return R0
    grid = np.geomspace(R0, min(r_min, R0), N_SCAN)
    prev = R0
    for R in grid[1:]:
        if _unstable(split, float(R)):
            hi, lo = prev, float(R)  # stable at hi, unstable at lo
            while hi - lo > rtol * hi:
                mid = 0.5 * (hi + lo)
                hi, lo = (hi, mid) if _unstable(split, mid) else (mid, lo)
            return 0.5 * (hi + lo)
        prev = float(R)
    return None


@dataclass(frozen=True)
class Capture:
    """A beam capture from an initial offset with the range shrinking."""

    time: np.ndarray  # s
    range: np.ndarray  # ft
    deviation: np.ndarray  # ft (glideslope: above the beam +; localizer: right of the centreline +)
    angle: np.ndarray  # rad, deviation / range
    ground_speed: float  # ft/s
    offset: float  # ft
    critical_range: float | None  # ft: the frozen-R loop loses stability there
    critical_time: float | None  # s after the start


def capture(
    model: LinearModel, loops: list[Loop], index: int, offset: float, r_min: float, rtol: float = 1e-9
) -> Capture:
    """The closed loop flown down the beam from a deviation ``offset`` (ft, all other states
    at trim) with R(t) = R0 - V_ground t and the loop's 1/R updated continuously, until the
    range is ``r_min`` (ft). dx/dt = (A0 + A1/R(t)) x, scipy DOP853 (rtol ``rtol``, atol
    rtol * |offset|), sampled on :data:`N_CAPTURE` equal steps."""
    lp = _beam_loop(loops, index)
    assert lp.beam is not None
    R0 = lp.beam.distance
    if not 0.0 < r_min < R0:
        raise ValueError(f"loop {lp.name!r}: the minimum range {r_min:.6g} ft must lie between 0 and R = {R0:.6g} ft")
    A0, A1, states = range_split(model, loops, index)
    vg = ground_speed(model, lp)
    t_end = (R0 - r_min) / vg
    i_d = states.index(PATH_STATES[lp.input])
    x0 = np.zeros(A0.shape[0])
    x0[i_d] = offset

    def rhs(t: float, x: np.ndarray) -> np.ndarray:
        return (A0 + A1 / (R0 - vg * t)) @ x

    t = np.linspace(0.0, t_end, N_CAPTURE)
    sol = scipy.integrate.solve_ivp(
        rhs, (0.0, t_end), x0, method="DOP853", t_eval=t, rtol=rtol, atol=rtol * max(abs(offset), 1.0)
    )
    if not sol.success:
        raise ValueError(f"loop {lp.name!r}: the capture did not integrate ({sol.message})")
    R = R0 - vg * t
    d = np.asarray(sol.y[i_d], dtype=float)
    r_crit = critical_range(model, loops, index, r_min)
    t_crit = None if r_crit is None else (R0 - r_crit) / vg
    return Capture(t, R, d, d / R, vg, offset, r_crit, t_crit)


#: the capture of the results: from this angular offset off the beam (rad), down to R_MIN
CAPTURE_ANGLE = math.radians(0.5)
R_MIN = 1000.0  # ft: below this the flare (or the runway) takes over; 0.1 R for shorter beams
N_KEEP = 201  # capture samples kept in the results


def _q(value: float | None, unit: str) -> dict[str, Any]:
    return {"value": None if value is None else float(value), "unit": unit}


def beam_summary(model: LinearModel, loops: list[Loop], index: int) -> dict[str, Any]:
    """The results entry of a beam loop: geometry, the frozen-R critical range and a capture
    from :data:`CAPTURE_ANGLE` off the beam down to :data:`R_MIN` (units on every number)."""
    lp = loops[index]
    assert lp.beam is not None
    R0, angle = lp.beam.distance, lp.beam.angle
    head: dict[str, Any] = {
        "signal": lp.input,
        "angle": _q(math.degrees(angle), "deg"),
        "distance": _q(R0, "ft"),
        "gain_per_range": _q(lp.gain / R0, f"({lp.gain_unit})/ft"),
    }
    if lp.input == "localizer_error":
        head["beam_edge"] = {**_q(beam_edge(R0, angle), "ft"), "note": "deviation at the half-width, d = R * angle"}
    if any(x.sample_period is not None for x in loops):
        return {**head, "evaluated": False, "note": "digital loop on the axis: the range study is continuous only"}
    r_min = min(R_MIN, 0.1 * R0)
    cap = capture(model, loops, index, R0 * CAPTURE_ANGLE, r_min)
    offset = cap.offset
    small = np.nonzero(np.abs(cap.deviation) <= 0.1 * abs(offset))[0]
    keep = slice(None, None, (N_CAPTURE - 1) // (N_KEEP - 1))
    return {
        **head,
        "evaluated": True,
        "ground_speed": _q(cap.ground_speed, "ft/s"),
        "critical_range": {
            **_q(cap.critical_range, "ft"),
            "note": "largest range below R at which the frozen-R closed loop loses stability (bisection)"
            + ("" if cap.critical_range is not None else f": none down to {r_min:.6g} ft"),
        },
        "critical_time": _q(cap.critical_time, "s"),
        "capture": {
            "offset": _q(offset, "ft"),
            "offset_angle": _q(math.degrees(CAPTURE_ANGLE), "deg"),
            "minimum_range": _q(r_min, "ft"),
            "within_10_percent": _q(float(cap.time[small[0]]) if small.size else None, "s"),
            "final_deviation": _q(float(cap.deviation[-1]), "ft"),
            "peak_deviation_after_capture": _q(
                float(np.max(np.abs(cap.deviation[small[0]:]))) if small.size else None, "ft"
            ),
            "time": {"value": [float(x) for x in cap.time[keep]], "unit": "s"},
            "range": {"value": [float(x) for x in cap.range[keep]], "unit": "ft"},
            "deviation": {"value": [float(x) for x in cap.deviation[keep]], "unit": "ft"},
            "note": "R(t) = R - V_ground t, the loop's 1/R updated continuously (scipy DOP853)",
        },
    }
