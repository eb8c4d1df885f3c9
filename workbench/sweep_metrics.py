"""Metrics of sweep points as arrays: the modal metrics of ``workbench.metrics`` (written once,
over arrays: a condition is N = 1 of them) and the roll performance of ``workbench.performance``.

A metric is a float array: a finite number, ``+inf`` for an infinite value (a convergent
mode's time to double, a bank never reached) or NaN where it cannot be computed, with one
reason string for those points. The roll response is the same recurrence as
``scipy.signal.lsim`` (zero-order hold of the full-aileron step, the matrix exponential of
each point's model), stepped for all points at once (:mod:`workbench.sweep_roll`);
crossing times are interpolated between samples exactly as ``RollResponse.time_to`` does.
"""

from __future__ import annotations

from dataclasses import dataclass

import numpy as np

from .aircraft import FlightCondition
from .metrics import (
    cap_of,
    cycles_to_tenth_of,
    mode_time_to_double,
    mode_wn,
    mode_zeta,
    mode_zeta_wn,
    n_alpha_of,
    phi_beta_of,
    roll_tau_of,
    speed_divergence_of,
    wsp_ttheta2_of,
)
from .modes import BatchModes, ModeArrays, identify_stack
from .roll import HORIZON, T_MAX, beyond_run
from .sweep_models import StackedModel
from .sweep_roll import roll_step_metrics

__all__ = ["MetricArray", "modal_metrics", "roll_metrics", "SWEPT_MODAL", "SWEPT_ROLL", "ROLL_ANGLES"]


@dataclass(frozen=True)
class MetricArray:
    value: np.ndarray  # finite, +inf (infinite) or NaN (not available)
    unit: str
    reason: str = ""  # why NaN points are not available

    @property
    def available(self) -> np.ndarray:
        return ~np.isnan(self.value)


def _m(value: np.ndarray, unit: str, reason: str) -> MetricArray:
    return MetricArray(np.asarray(value, dtype=float), unit, reason)


def _lon_metrics(lon: StackedModel, b: ModeArrays) -> dict[str, MetricArray]:
    na = n_alpha_of(lon)
    return {
        "short_period.wn": _m(mode_wn(b, "short_period").value, "rad/s",
                              "no short period with a natural frequency at these points"),
        "short_period.zeta": _m(mode_zeta(b, "short_period").value, "dimensionless",
                                "no short period with a damping ratio"),
        "n_alpha": _m(na.value, "1/rad", "the constant-speed short-period equations have no steady state"),
        "cap": _m(cap_of(lon, b, na).value, "1/s^2", "no short-period frequency, or n/alpha not positive"),
        "phugoid.wn": _m(mode_wn(b, "phugoid").value, "rad/s", "no phugoid with a natural frequency"),
        "phugoid.zeta": _m(mode_zeta(b, "phugoid").value, "dimensionless", "no phugoid with a damping ratio"),
        "phugoid.time_to_double": _m(mode_time_to_double(b, "phugoid").value, "s", "no phugoid mode"),
        "speed_divergence.time_to_double": _m(speed_divergence_of(b).value, "s", ""),
        "sp_numerator.wsp_ttheta2": _m(
            wsp_ttheta2_of(lon, b).value, "dimensionless",
            "no oscillatory short period, or no stable real theta/delta_e zero",
        ),
    }


def _lat_metrics(lat: StackedModel, b: ModeArrays) -> dict[str, MetricArray]:
    not_osc = "the Dutch roll is not oscillatory"
    return {
        "dutch_roll.wn": _m(mode_wn(b, "dutch_roll").value, "rad/s", "no Dutch roll with a natural frequency"),
        "dutch_roll.zeta": _m(mode_zeta(b, "dutch_roll").value, "dimensionless", "no Dutch roll with a damping ratio"),
        "dutch_roll.zeta_wn": _m(mode_zeta_wn(b, "dutch_roll").value, "rad/s", not_osc),
        "dutch_roll.phi_beta": _m(phi_beta_of(lat, b).value, "dimensionless", not_osc),
        "dutch_roll.cycles_to_tenth": _m(cycles_to_tenth_of(b).value, "dimensionless", not_osc),
        "roll.tau": _m(roll_tau_of(b).value, "s", "no roll mode, or the roll mode is divergent"),
        "spiral.time_to_double": _m(mode_time_to_double(b, "spiral").value, "s", "no spiral mode"),
        "roll_spiral.zeta_wn": _m(mode_zeta_wn(b, "roll_spiral").value, "rad/s", "no roll-spiral oscillation"),
    }


SWEPT_MODAL = (
    "short_period.wn short_period.zeta n_alpha cap phugoid.wn phugoid.zeta phugoid.time_to_double "
    "speed_divergence.time_to_double sp_numerator.wsp_ttheta2 "
    "dutch_roll.wn dutch_roll.zeta dutch_roll.zeta_wn dutch_roll.phi_beta dutch_roll.cycles_to_tenth "
    "roll.tau spiral.time_to_double roll_spiral.zeta_wn"
).split()


def modal_metrics(
    lon: StackedModel | None, lat: StackedModel | None
) -> tuple[dict[str, MetricArray], dict[str, BatchModes]]:
    out: dict[str, MetricArray] = {}
    modes: dict[str, BatchModes] = {}
    if lon is not None:
        modes["longitudinal"] = identify_stack(lon)
        out.update(_lon_metrics(lon, modes["longitudinal"]))
    if lat is not None:
        modes["lateral"] = identify_stack(lat)
        out.update(_lat_metrics(lat, modes["lateral"]))
    return out, modes


# ------------------------------------------------------------------ roll performance

#: metric -> bank-angle change (deg), as workbench.performance defines them
ROLL_ANGLES = {
    **{f"roll_performance.time_to_bank_{a}": float(a) for a in (25, 30, 45, 50, 60, 90, 180, 360)},
    "roll_performance.time_reverse_30": 60.0,
    "roll_performance.time_reverse_20": 40.0,
    "engine_out.time_to_bank_20": 20.0,
}
SWEPT_ROLL = (*ROLL_ANGLES, "roll_rate_oscillation.ratio")


def _aileron_problem(fc: FlightCondition, lat: StackedModel | None) -> str | None:
    c = fc.controls
    a = c.aileron if c is not None else None
    if lat is None:
        return "the lateral model (the condition gives no lateral derivatives)"
    if a is None or (a.max is None and a.max_up is None and a.max_down is None):
        return "needs controls.aileron.max (the full roll-control deflection)"
    if a.rate_limit is not None or a.actuator is not None:
        return "a rate-limited or lagged aileron (the sweep batches abrupt steps only; use workbench check)"
    return None


def roll_metrics(fc: FlightCondition, lat: StackedModel | None) -> dict[str, MetricArray]:
    n = lat.A.shape[0] if lat is not None else 0
    why = _aileron_problem(fc, lat)
    if why is not None or lat is None:
        nan = np.full(n, np.nan)
        out = {k: _m(nan, "s", why or "") for k in ROLL_ANGLES}
        out["roll_rate_oscillation.ratio"] = _m(nan, "percent", why or "")
        return out
    assert fc.controls is not None and fc.controls.aileron is not None
    amp = fc.controls.aileron.travel(1.0)
    assert amp is not None
    times, ratio, x_end = roll_step_metrics(lat, amp, list(ROLL_ANGLES.values()))
    out = {}
    for j, (k, angle) in enumerate(ROLL_ANGLES.items()):
        # not reached in the run: continued point by point as performance._time_to does
        # (roll.beyond_run; inf only where proven never reached, NaN past the horizon)
        t_j = times[j].copy()
        for i in np.nonzero(np.isinf(t_j))[0]:
            b = beyond_run(lat.A[i], lat.B[i, :, 0] * amp, x_end[i], T_MAX, abs(float(x_end[i, 3])), angle)
            t_j[i] = {"reached": b.time, "never": np.inf}.get(b.kind, np.nan)
        out[k] = _m(t_j, "s", f"not reached in {HORIZON:g} s of full aileron held (a lower bound)")
    out["roll_rate_oscillation.ratio"] = _m(ratio, "percent", "")
    return out
