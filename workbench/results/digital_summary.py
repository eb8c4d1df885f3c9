"""The digital-loop entries of a loop's study in the ``sas`` section: where sampling stops
behaving like the analog loop and the w′-plane Bode plot of a sampled loop.

* ``damping_halving_period`` (every loop): the zero-order-hold sample period, all loops of the
  axis sampled, at which the damping ratio of the analog closed loop's dominant root (the
  oscillatory root nearest the imaginary axis) has halved (s = ln z / T;
  :func:`workbench.dynamics.digital.damping_halving_period`), beside ``critical_sample_period``
  (instability).
* ``w_plane_bode`` (sampled loops): the open-loop pulse transfer function L(z) = −gain·(u_k →
  y_k), the other loops closed, mapped to w′ by z = (1 + T w′/2)/(1 − T w′/2) (Roskam eqn
  12.155) and evaluated at w′ = jν, with its gain and phase margins (equal to the z-plane
  ones: the map only warps the frequency, ν = (2/T) tan(ωT/2)).

Computation only; the report draws these numbers.
"""

from __future__ import annotations

import math
from typing import Any

import control
import numpy as np

from workbench.dynamics.digital import damping_halving_period, w_plane
from workbench.dynamics.linear_model import LinearModel
from workbench.dynamics.sas import BrokenLoop, Loop, loop_margins

__all__ = ["damping_halving_entry", "w_plane_bode", "N_NU"]

N_NU = 200


def _root(s: complex | None) -> dict[str, Any] | None:
    if s is None:
        return None
    return {"value": [float(s.real), float(s.imag)], "unit": "1/s",
            "wn": {"value": abs(s), "unit": "rad/s"}, "zeta": {"value": -s.real / abs(s), "unit": "dimensionless"}}


def damping_halving_entry(model: LinearModel, axis_loops: list[Loop]) -> dict[str, Any]:
    """The results entry of :func:`damping_halving_period` (units on every number)."""
    r = damping_halving_period(model, axis_loops)
    period = r["period"]
    assert period is None or isinstance(period, float)
    out: dict[str, Any] = {
        "value": period,
        "unit": "s",
        "analog_root": _root(r["root"]),  # type: ignore[arg-type]
        "root_at_period": _root(r["root_at_period"]),  # type: ignore[arg-type]
        "note": "zero-order-hold sample period (all loops of the axis sampled) at which the damping ratio of "
        "the analog closed loop's dominant root (the oscillatory root nearest the imaginary axis) has halved, "
        "the sampled root s = ln z / T followed from T -> 0",
    }
    if "note" in r:
        out["note"] += f": {r['note']}"
    return out


def w_plane_bode(bl: BrokenLoop, K: float) -> dict[str, Any]:
    """Bode data of L(w′) = −K·w′(u_k → y_k) at w′ = jν, ν from 1e-3 rad/s to 20/T, and its margins."""
    assert bl.T is not None
    T = bl.T
    try:
        sys_w = w_plane(bl.sys)
    except ValueError as exc:
        return {"evaluated": False, "note": str(exc)}
    nu = np.geomspace(1e-3, max(100.0, 20.0 / T), N_NU)
    h = np.asarray(control.frequency_response(-K * sys_w, nu).complex).reshape(-1)
    mag = 20.0 * np.log10(np.maximum(np.abs(h), 1e-300))
    phase = np.degrees(np.unwrap(np.angle(h)))
    A, B, C, D = (np.asarray(x, dtype=float) for x in (sys_w.A, sys_w.B, sys_w.C, sys_w.D))
    m = loop_margins(BrokenLoop(sys_w, A, B[:, 0], C[0], float(D[0, 0]), None), K)

    def omega(v: float | None) -> float | None:  # the real frequency of a w′ frequency
        return None if v is None else (2.0 / T) * math.atan(v * T / 2.0)

    return {
        "evaluated": True,
        "sample_period": {"value": T, "unit": "s"},
        "frequency": {"value": [float(x) for x in nu], "unit": "rad/s", "note": "w' frequency nu (w' = j nu)"},
        "omega": {"value": [float(omega(float(x))) for x in nu], "unit": "rad/s",  # type: ignore[arg-type]
                  "note": "the real frequency: omega = (2/T) atan(nu T/2)"},
        "magnitude": {"value": [float(x) for x in mag], "unit": "dB"},
        "phase": {"value": [float(x) for x in phase], "unit": "deg"},
        "margins": {
            "gain_margin": {"value": m["gain_margin_db"], "unit": "dB"},
            "phase_crossover": {"value": m["phase_crossover"], "unit": "rad/s", "note": "nu"},
            "phase_crossover_omega": {"value": omega(m["phase_crossover"]), "unit": "rad/s"},
            "phase_margin": {"value": m["phase_margin_deg"], "unit": "deg"},
            "gain_crossover": {"value": m["gain_crossover"], "unit": "rad/s", "note": "nu"},
            "gain_crossover_omega": {"value": omega(m["gain_crossover"]), "unit": "rad/s"},
        },
        "loop": "L(w') = L(z) at z = (1 + T w'/2)/(1 - T w'/2) (Roskam eqn 12.155), L(z) = -gain * (u_k -> y_k) "
        "sampled (ZOH), the other loops closed",
    }
