"""What a flight condition offers the catalogue's records: its class, category, phase,
speed range, altitude, weight, the modes and axes that were found, the metrics, and the
blocks applicability reads (controller, engines, limit load factor, Part 23 category).
One condition (:func:`condition_context`, for `check`) or a stack of points
(:func:`points_context`, for the sweep); the fields the condition fixes are gathered once
(:func:`_condition_fields`) for both."""

from __future__ import annotations

from typing import Any

import numpy as np

from workbench.aircraft.loader import Aircraft, FlightCondition
from workbench.catalogue.grading import Context, PointContext
from workbench.dynamics.points import Points
from workbench.metrics.performance import RHO0, equivalent_airspeed
from workbench.metrics.registry import Metric
from workbench.metrics.roll import speed_range, speed_ranges
from workbench.metrics.values import MetricArray
from workbench.modes.analysis import ConditionAnalysis

__all__ = ["condition_context", "points_context"]


def _condition_fields(ac: Aircraft, fc: FlightCondition) -> dict[str, Any]:
    engines = fc.engines or ()
    return {
        "aircraft_class": ac.klass,
        "category": fc.category,
        "phase": fc.phase,
        "required_level": fc.required_level,
        "controller": fc.controls.controller if fc.controls is not None else None,
        "engines": len(engines) if engines else None,
        "n_L": fc.limits.n_limit if fc.limits is not None else None,
        "part23_category": ac.part23_category,
        "propulsion": ("propeller" if any(e.propeller for e in engines) else "jet") if engines else None,
    }


def condition_context(ca: ConditionAnalysis, metrics: dict[str, Metric]) -> Context:
    """What the catalogue's applicability and formulas may use, for one condition."""
    ac, fc = ca.aircraft, ca.condition
    return Context(
        **_condition_fields(ac, fc),
        speed_range=speed_range(ac.klass, equivalent_airspeed(ca), fc.speeds),
        metrics=metrics,
        altitude=fc.altitude,
        weight=fc.weight,
        modes=frozenset(name for ms in ca.modes.values() for name in ms.modes),
        axes=frozenset(ca.models),
        estimated_inputs=fc.estimated,
    )


def points_context(
    ac: Aircraft, fc: FlightCondition, P: Points, metrics: dict[str, MetricArray], modes: dict, axes: frozenset[str]
) -> PointContext:
    """The same for the points ``P`` of ``fc`` (a sweep's block of grid points)."""
    present = {name: b.present(name) for b in modes.values() for name in b.sigma}
    return PointContext(
        **_condition_fields(ac, fc),
        metrics=metrics,
        altitude=P.altitude,
        weight=P.weight,
        speed_range=speed_ranges(ac.klass, fc.speeds, P.V * np.sqrt(P.rho / RHO0)),
        modes=present,
        axes=axes,
        not_computed="not computed by the sweep",
    )
