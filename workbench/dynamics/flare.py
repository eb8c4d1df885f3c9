"""The automatic flare: the exponential flare law, its geometry, and the flare loop's response.

Roskam Part II §11.7.3 (eqns 11.33–11.42, after Blakelock): below the flare height the
autopilot flies the exponential path ``h = h_flare·exp(−t/τ)`` (11.33), i.e. the sink-rate
law ``ḣ = −h/τ`` (11.35), tangent to the glideslope where it starts. The geometry fixes τ:

- on a glideslope of angle γ the airplane sinks at ``ḣ₀ = −U₁ sin γ`` (11.34/11.39);
- tangency at the flare's start: ``h_flare = −ḣ₀·τ``, reached ``x₂ = h_flare/tan γ`` before
  the glideslope transmitter (11.38, 11.40: ``x₂ = U₁ cos γ·τ``, the book's 221τ);
- touchdown ``x₁`` past the transmitter at ``t = n·τ`` (the book: 1,100 ft, n = 4), so
  ``x₁ + x₂ = n·τ·U₁`` (11.36, 11.37) and ``τ = x₁/(U₁(n − cos γ))`` (11.41).

Without a flare the airplane meets the runway at the glideslope's sink rate, ``V tan γ`` at a
forward speed V (Table 11.5).

The flare loop (:func:`flare_response`) is an ``hdot`` loop whose filter carries the law's
``h/τ`` term, ``(s + 1/τ)/s`` (a ``proportional_integral: 1/τ`` element: its integrator is the
altimeter), commanding the attitude loop's reference (``target:``). Linearised about the
condition's trim on the glideslope (``trim.gamma = −γ``), the flare error
``ḣ + h/τ = ḣ_p + ∫ḣ_p/τ + ḣ₀ t/τ`` (h = h_flare + ḣ₀ t + ∫ḣ_p, ḣ₀ + h_flare/τ = 0): the law is
the loop's response to the ramp reference ``r(t) = −ḣ₀ t/τ`` (step.py's convention, reference
subtracted after the filter), from the trim state.
"""

from __future__ import annotations

import math
from dataclasses import dataclass
from typing import TYPE_CHECKING, Any

import control
import numpy as np

from workbench.dynamics.sas import element_tf
from workbench.dynamics.step import reference_system

if TYPE_CHECKING:
    from workbench.dynamics.linear_model import LinearModel
    from workbench.dynamics.sas import Loop

__all__ = ["FlareGeometry", "flare_geometry", "flare_path", "flare_law", "touchdown_sink_rate", "FlareResponse",
           "flare_response", "flare_summary"]


@dataclass(frozen=True)
class FlareGeometry:
    """The exponential flare of a speed and a glideslope (internal units: ft, ft/s, s, rad)."""

    speed: float  # U1, ft/s
    glideslope: float  # gamma, rad (positive: the beam's angle above the horizon)
    touchdown_distance: float  # x1, ft past the glideslope transmitter
    n_tau: float  # touchdown at t = n_tau * tau
    tau: float  # s (11.41)
    h_flare: float  # ft, flare height
    hdot_flare: float  # ft/s, sink rate at the flare's start (negative: descending)
    x_flare: float  # ft, x2: distance of the flare's start before the transmitter

    @property
    def hdot_per_h(self) -> float:
        """The law's ḣ/h = −1/τ (1/s): the book's −0.6 (11.42)."""
        return -1.0 / self.tau


def flare_geometry(
    speed: float, glideslope: float = math.radians(2.5), touchdown_distance: float = 1100.0, n_tau: float = 4.0
) -> FlareGeometry:
    """τ, h_flare, ḣ at the flare's start and x₂ of eqns 11.34–11.41."""
    if not (speed > 0 and 0 < glideslope < math.pi / 2 and touchdown_distance > 0 and n_tau > 1):
        raise ValueError("flare geometry: speed, glideslope angle (0..90 deg), touchdown distance > 0, n_tau > 1")
    hdot = -speed * math.sin(glideslope)
    tau = touchdown_distance / (speed * (n_tau - math.cos(glideslope)))
    h_flare = -hdot * tau
    x_flare = h_flare / math.tan(glideslope)
    return FlareGeometry(speed, glideslope, touchdown_distance, n_tau, tau, h_flare, hdot, x_flare)


def flare_path(t: np.ndarray, geometry: FlareGeometry) -> tuple[np.ndarray, np.ndarray]:
    """(h, ḣ) of the ideal law at times t from the flare's start: h_flare e^(−t/τ), −h/τ."""
    h = geometry.h_flare * np.exp(-np.asarray(t, dtype=float) / geometry.tau)
    return h, flare_law(h, geometry.tau)


def flare_law(h: np.ndarray | float, tau: float) -> np.ndarray:
    """The commanded sink rate ḣ = −h/τ (11.35)."""
    return -np.asarray(h, dtype=float) / tau


def touchdown_sink_rate(speed: float | np.ndarray, glideslope: float = math.radians(2.5)) -> np.ndarray:
    """Vertical touchdown speed without a flare at forward (horizontal) speed V: V tan γ (Table 11.5)."""
    return np.asarray(speed, dtype=float) * math.tan(glideslope)


@dataclass(frozen=True)
class FlareResponse:
    """The closed flare loop from the flare height: totals, not perturbations."""

    t: np.ndarray  # s
    h: np.ndarray  # ft above the runway
    hdot: np.ndarray  # ft/s (negative: descending)
    error: np.ndarray  # ḣ + h/τ, ft/s: how far the airplane is off the law

    def touchdown(self) -> tuple[float, float] | None:
        """(time, ḣ) where h first reaches 0 (linear interpolation), or None if it does not
        within the response."""
        below = np.nonzero(self.h <= 0.0)[0]
        if below.size == 0:
            return None
        i = int(below[0])
        if i == 0:
            return float(self.t[0]), float(self.hdot[0])
        f = self.h[i - 1] / (self.h[i - 1] - self.h[i])
        return (float(self.t[i - 1] + f * (self.t[i] - self.t[i - 1])),
                float(self.hdot[i - 1] + f * (self.hdot[i] - self.hdot[i - 1])))

    def at(self, time: float) -> tuple[float, float]:
        """(h, ḣ) interpolated at ``time`` (s)."""
        return float(np.interp(time, self.t, self.h)), float(np.interp(time, self.t, self.hdot))


def flare_response(
    model: LinearModel, loops: list[Loop], index: int, geometry: FlareGeometry, t: np.ndarray
) -> FlareResponse:
    """The flare from h(0) = h_flare on the glideslope trim of ``model``: loop ``index`` is the
    ``hdot`` flare loop (filter (s + 1/τ)/s), every loop closed. ``t`` starts at 0, uniform."""
    lp = loops[index]
    if lp.input != "hdot":
        raise ValueError(f"loop {lp.name!r} senses {lp.input!r}: the flare loop senses hdot")
    t = np.asarray(t, dtype=float)
    sys = reference_system(model, loops, index)  # r -> hdot perturbation
    hdot0 = geometry.hdot_flare
    r = -hdot0 * t / geometry.tau
    # the altitude integrates the perturbation exactly: augment the system with h_p = ∫ hdot_p
    A, B, C, D = (np.asarray(x, dtype=float) for x in (sys.A, sys.B, sys.C, sys.D))
    n = A.shape[0]
    Aa = np.block([[A, np.zeros((n, 1))], [C, np.zeros((1, 1))]])
    Ba = np.vstack([B, D])
    Ca = np.vstack([np.append(C, 0.0), np.eye(n + 1)[n]])
    Da = np.vstack([D, [[0.0]]])
    resp = control.forced_response(control.ss(Aa, Ba, Ca, Da), timepts=t, inputs=r)
    y = np.asarray(resp.outputs, dtype=float)
    hdot = hdot0 + y[0]
    h = geometry.h_flare + hdot0 * t + y[1]
    return FlareResponse(t, h, hdot, hdot + h / geometry.tau)


N_SIM, N_KEEP = 4001, 401  # samples simulated over [0, n tau] and kept for the results


def _q(value: float | None, unit: str) -> dict[str, Any]:
    return {"value": None if value is None else float(value), "unit": unit}


def _is_law_filter(loop: Loop, tau: float) -> bool:
    """Whether the loop's filter H(s) is the law's (s + 1/tau)/s (to 0.1 %, at 0.1 to 10 rad/s)."""
    h = element_tf(loop)
    w = np.array([0.1, 1.0, 10.0])
    got = np.array([complex(h(1j * x)) for x in w])
    want = (1j * w + 1.0 / tau) / (1j * w)
    return bool(np.all(np.abs(got - want) <= 1e-3 * np.abs(want)))


def flare_summary(model: LinearModel, loops: list[Loop], index: int) -> dict[str, Any]:
    """The flare of loop ``index`` (an ``hdot`` loop with ``flare:``) for the results: the
    law's geometry at the model's speed, the closed loop's response from the flare height over
    [0, n τ] beside the ideal path, and the touchdown (first h = 0) with its sink rate."""
    lp = loops[index]
    assert lp.flare is not None
    f = lp.flare
    geo = flare_geometry(model.V, f.glideslope, f.touchdown_distance, f.touchdown_time)
    t_end = geo.n_tau * geo.tau
    out: dict[str, Any] = {
        "law": "h = h_flare exp(-t/tau), h_dot = -h/tau (Roskam Part II eqns 11.33-11.42)",
        "glideslope": _q(math.degrees(f.glideslope), "deg"),
        "touchdown_distance": _q(f.touchdown_distance, "ft"),
        "touchdown_time": _q(f.touchdown_time, "tau"),
        "tau": _q(geo.tau, "s"),
        "h_flare": _q(geo.h_flare, "ft"),
        "hdot_flare": _q(geo.hdot_flare, "ft/s"),
        "x_flare": {**_q(geo.x_flare, "ft"), "note": "the flare starts this far before the glideslope transmitter"},
        "no_flare_sink_rate": {**_q(float(touchdown_sink_rate(model.V, f.glideslope)), "ft/s"),
                               "note": "V tan(glideslope): the sink rate at the runway without a flare (Table 11.5)"},
        "ideal_at_touchdown_time": {"h": _q(geo.h_flare * math.exp(-geo.n_tau), "ft"),
                                    "hdot": _q(geo.hdot_flare * math.exp(-geo.n_tau), "ft/s")},
    }
    notes = []
    if abs(model.gamma0 + f.glideslope) > 1e-3:
        notes.append(
            f"the condition is trimmed at gamma {math.degrees(model.gamma0):.4g} deg, not on the "
            f"{math.degrees(f.glideslope):.4g} deg glideslope: the linearisation is not the approach's"
        )
    if not _is_law_filter(lp, geo.tau):
        notes.append(
            f"the loop's filter is not the law's (s + 1/tau)/s with 1/tau = {1.0 / geo.tau:.4g} 1/s: "
            "the response is the loop's as written"
        )
    if any(x.sample_period is not None for x in loops):
        return {**out, "evaluated": False, "notes": notes, "note": "digital loop: the flare response is not computed"}
    t = np.linspace(0.0, t_end, N_SIM)
    resp = flare_response(model, loops, index, geo, t)
    poles = np.linalg.eigvals(np.asarray(reference_system(model, loops, index).A))
    td = resp.touchdown()
    keep = slice(None, None, (N_SIM - 1) // (N_KEEP - 1))
    h_end, hdot_end = resp.at(t_end)
    ideal_h, _ideal_hdot = flare_path(t, geo)
    out.update({
        "evaluated": True,
        "closed_loop_stable": bool(max(poles.real) < 0.0),
        "touchdown": (
            {"time": _q(td[0], "s"), "sink_rate": _q(-td[1], "ft/s")} if td is not None
            else {"time": _q(None, "s"), "sink_rate": _q(None, "ft/s"),
                  "note": f"h stays above 0 until t = {t_end:.4g} s (n tau)"}
        ),
        "at_touchdown_time": {"h": _q(h_end, "ft"), "hdot": _q(hdot_end, "ft/s")},
        "time": {"value": [float(x) for x in t[keep]], "unit": "s"},
        "h": {"value": [float(x) for x in resp.h[keep]], "unit": "ft"},
        "hdot": {"value": [float(x) for x in resp.hdot[keep]], "unit": "ft/s"},
        "ideal_h": {"value": [float(x) for x in ideal_h[keep]], "unit": "ft"},
        "notes": notes,
    })
    return out
