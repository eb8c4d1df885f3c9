"""Metrics of sweep points as arrays: the modal metrics of ``workbench.metrics.registry`` (written once,
over arrays: a condition is N = 1 of them) under the sweep's labels; roll performance is
``workbench.metrics.roll``'s, engine out ``workbench.metrics.engine_out``'s.

A metric is a float array: a finite number, ``+inf`` for an infinite value (a convergent
mode's time to double, a bank never reached) or NaN where it cannot be computed, with one
reason string for those points.
"""

from __future__ import annotations

import numpy as np

from workbench.metrics.registry import (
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
from workbench.metrics.values import MetricArray
from workbench.modes.identification import ModeArrays, identify_stack
from workbench.sweep.models import StackedModel

__all__ = ["MetricArray", "modal_metrics", "SWEPT_MODAL"]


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
    lon: StackedModel | None,
    lat: StackedModel | None,
    identified: dict[str, ModeArrays] | None = None,
) -> tuple[dict[str, MetricArray], dict[str, ModeArrays]]:
    """The sweep's modal metrics of the stacks; ``identified`` gives an axis's modes found
    otherwise (closed loops, followed from the bare airframe one system at a time)."""
    out: dict[str, MetricArray] = {}
    modes: dict[str, ModeArrays] = {}
    given = identified or {}
    if lon is not None:
        modes["longitudinal"] = given.get("longitudinal") or identify_stack(lon)
        out.update(_lon_metrics(lon, modes["longitudinal"]))
    if lat is not None:
        modes["lateral"] = given.get("lateral") or identify_stack(lat)
        out.update(_lat_metrics(lat, modes["lateral"]))
    return out, modes
