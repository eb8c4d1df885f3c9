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
from typing import TYPE_CHECKING

import control
import numpy as np

from workbench.dynamics.step import reference_system

if TYPE_CHECKING:
    from workbench.dynamics.linear_model import LinearModel
    from workbench.dynamics.sas import Loop

__all__ = ["FlareGeometry", "flare_geometry", "flare_path", "flare_law", "touchdown_sink_rate", "FlareResponse",
           "flare_response"]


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
