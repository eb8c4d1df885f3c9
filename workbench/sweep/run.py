"""Running a sweep: blocks of grid points through the stacked models, the vectorised
metrics and the vectorised catalogue evaluation, in one process or several.

The grid is cut into blocks of :data:`BLOCK` points whatever the number of workers, and
the blocks are put back in grid order, so the results do not depend on ``--workers``.
"""

from __future__ import annotations

import dataclasses
import math
import os
from collections.abc import Callable
from dataclasses import dataclass
from typing import Any

import numpy as np

from workbench.aircraft.loader import Aircraft, FlightCondition
from workbench.catalogue.context import points_context
from workbench.catalogue.grading import RecordArrays, applicable_records, evaluate_record_arrays
from workbench.catalogue.records import Catalogue, Record
from workbench.distributed import map_blocks
from workbench.dynamics.linear_model import lateral as lateral_of
from workbench.dynamics.linear_model import longitudinal as longitudinal_of
from workbench.metrics.engine_out import SWEPT_ENGINE_OUT, engine_out_metrics
from workbench.metrics.frequency_domain import EQUIVALENT_FEEDS, equivalent_feeds
from workbench.metrics.performance import RHO0
from workbench.metrics.registry import (
    DECLARED,
    PENDING,
    STEADY,
    acting_loops,
    steady_not_computed,
    steady_through_command,
)
from workbench.metrics.roll import SWEPT_ROLL, roll_metrics
from workbench.metrics.values import Metric, MetricArray
from workbench.modes.analysis import (
    ConditionAnalysis,
    close_command,
    close_loops,
    command_axes,
    identify_augmented,
    identify_command,
)
from workbench.modes.identification import ModeArrays, identify_stack
from workbench.sweep.grid import Grid, Points, points
from workbench.sweep.metrics import SWEPT_MODAL, modal_metrics
from workbench.sweep.models import StackedModel, lateral, longitudinal

__all__ = ["SweepJob", "SweepResult", "run_sweep", "evaluate_points", "BLOCK", "SWEPT", "swept_records"]

BLOCK = 8192
SWEPT = frozenset((*SWEPT_MODAL, *SWEPT_ROLL, *SWEPT_ENGINE_OUT))
#: what the sweep can evaluate: its own metrics, and those no version computes yet (not evaluated, as in check)
EVALUABLE = SWEPT | frozenset(PENDING)


@dataclass(frozen=True)
class SweepJob:
    aircraft: Aircraft
    condition: FlightCondition
    grid: Grid
    cg_ref: float | None
    records: tuple[tuple[Record, str, str], ...]  # (record, document, grading) swept


@dataclass
class SweepResult:
    """Per point (grid order): the flight condition, the metrics and each record's findings."""

    flight: dict[str, np.ndarray]
    metrics: dict[str, MetricArray]
    findings: dict[str, RecordArrays]


def swept_records(catalogue: Catalogue, basis: tuple[str, ...]) -> tuple[list, list[dict[str, str]]]:
    """(records the sweep evaluates, [{requirement, reason}] of the others)."""
    swept, skipped = [], []
    for rec, doc, grading in applicable_records(catalogue, basis):
        if rec.kind == "qualitative":
            skipped.append({"requirement": rec.id, "reason": "qualitative requirement (no number to sweep)"})
            continue
        if rec.kind == "definition":
            skipped.append({"requirement": rec.id, "reason": "definition (a quantity reported by check, never graded)"})
            continue
        other = [m for m in rec.metrics if m not in EVALUABLE]
        if other:
            reason = f"needs {', '.join(other)}, not computed by the sweep (use workbench check)"
            skipped.append({"requirement": rec.id, "reason": reason})
            continue
        swept.append((rec, doc, grading))
    return swept, skipped


def _flight(P: Points) -> dict[str, np.ndarray]:
    return {
        "speed": P.V,
        "altitude": P.altitude,
        "weight": P.weight,
        "cg_shift": P.cg,
        "mach": P.mach,
        "qbar": P.qbar,
        "equivalent_airspeed": P.V * np.sqrt(P.rho / RHO0),
        "CL": P.CL,
        "alpha": np.degrees(P.alpha0),
    }


FLIGHT_UNITS = {
    "speed": "ft/s",
    "altitude": "ft",
    "weight": "lbf",
    "cg_shift": "dimensionless",
    "mach": "dimensionless",
    "qbar": "lbf/ft^2",
    "equivalent_airspeed": "ft/s",
    "CL": "dimensionless",
    "alpha": "deg",
}


def evaluate_block(job: SweepJob, index: np.ndarray) -> SweepResult:
    """Everything about the grid points ``index``."""
    P = points(job.aircraft, job.condition, job.grid, index, job.cg_ref)
    return evaluate_points(job.aircraft, job.condition, P, job.records)


def evaluate_points(
    ac: Aircraft, fc: FlightCondition, P: Points, records: tuple[tuple[Record, str, str], ...]
) -> SweepResult:
    """Everything about the points ``P`` of the condition ``fc`` (held as
    :func:`~workbench.sweep.grid.sweep_condition` holds it): the stack engine from the models
    to the findings of ``records``. The sweep's grid points and the Monte Carlo samples
    (``workbench.uncertainty``) both come here."""
    with np.errstate(all="ignore"):
        lon: StackedModel | None = longitudinal(ac, P) if fc.has_longitudinal else None
        lat: StackedModel | None = lateral(ac, P) if fc.has_lateral else None
        analyses: list[dict[str, dict]] = [{} for _ in range(P.size)]
        closed = _closed_loops(ac, fc, P, {"longitudinal": lon, "lateral": lat}, analyses)
        c_lon, c_lat = (closed[a][0] if a in closed else m for a, m in (("longitudinal", lon), ("lateral", lat)))
        metrics, modes = modal_metrics(c_lon, c_lat, {a: ms for a, (_m, ms) in closed.items()})
        if closed:
            _equivalent_systems(ac, fc, analyses, metrics)
        metrics.update(roll_metrics(fc, c_lat, P))  # P: per-point aileron travel (uncertainty samples)
        metrics.update(engine_out_metrics(fc, P, lat))  # a steady state: the bare airframe's (below)
        _steady_states(fc, frozenset(closed), metrics)
    axes = frozenset(a for a, m in (("longitudinal", lon), ("lateral", lat)) if m is not None)
    for name in SWEPT:  # an axis without data: its metrics are not available
        if name not in metrics:
            metrics[name] = MetricArray(np.full(P.size, np.nan), DECLARED[name], "no model of this axis")
    for name, (unit, needs) in PENDING.items():
        metrics[name] = MetricArray(np.full(P.size, np.nan), unit, f"needs {needs}")
    ctx = points_context(ac, fc, P, metrics, modes, axes)
    findings = {rec.id: evaluate_record_arrays(rec, grading, ctx) for rec, _doc, grading in records}
    return SweepResult(_flight(P), metrics, findings)


def _closed_loops(
    ac: Aircraft, fc: FlightCondition, P: Points, bare: dict[str, StackedModel | None],
    analyses: list[dict[str, dict]] | None = None,
) -> dict[str, tuple[StackedModel, ModeArrays]]:
    """Per axis with ``sas`` loops: the stack of closed-loop models and their modes. Closing
    loops and following the closed-loop roots from the bare airframe's modes are per system
    (``workbench.modes.analysis``, exactly what `check` does), so they run point by point; the
    closed systems of one axis have equal size and are stacked for the metrics."""
    out: dict[str, tuple[StackedModel, ModeArrays]] = {}
    for axis, stack in bare.items():
        loops = any(lp.axis == axis for lp in fc.sas or ())
        if stack is None or not (loops or command_axes(fc, axis)):
            continue
        template = (longitudinal_of if axis == "longitudinal" else lateral_of)(ac, P.given)
        assert template is not None
        bare_modes = identify_stack(stack)
        models, modesets = [], []
        for i in range(stack.size):
            model, modes = stack.model(i, template), bare_modes.modeset(i)
            # the point's own speed of sound (a mach loop's sensor), not the template condition's
            model = dataclasses.replace(model, speed_of_sound=float(P.V[i] / P.mach[i]))
            parts: dict[str, dict] = {"bare_models": {axis: model}, "bare_modes": {axis: modes}}
            if loops:
                aug = close_loops(ac, fc, axis, model, {})
                model, modes = aug.model, identify_augmented(ac, fc, axis, aug, modes)
                parts["augmented"] = {axis: aug}
            pr = close_command(ac, fc, axis, model)
            if pr is not None:  # the command path closed around the point's (sas-closed) airframe
                model, modes = identify_command(ac, fc, axis, pr, modes)
                parts["command"] = {axis: pr}
            models.append(model)
            modesets.append(modes)
            if analyses is not None:  # the point's closed axis, for its equivalent systems
                mine = analyses[i]
                for key, value in (*parts.items(), ("models", {axis: model}), ("modes", {axis: modes})):
                    mine.setdefault(key, {}).update(value)
        closed = StackedModel.of(models)
        out[axis] = (closed, ModeArrays.of(modesets, closed.states))
    return out


def _equivalent_systems(
    ac: Aircraft, fc: FlightCondition, analyses: list[dict[str, dict]], metrics: dict[str, MetricArray]
) -> None:
    """On the augmented axes, the classical metrics the equivalent systems give, point by point
    (``metrics.frequency_domain.equivalent_feeds``: the fits check makes), over the roots'."""
    for i, parts in enumerate(analyses):
        ca = ConditionAnalysis(ac, fc, parts["models"], parts["modes"], {}, parts["bare_models"],
                               parts["bare_modes"], parts.get("augmented", {}), parts.get("command", {}))
        roots = {k: _metric_at(m, i) for k, m in metrics.items() if k in EQUIVALENT_FEEDS}
        with np.errstate(all="ignore"):
            fed = equivalent_feeds(ca, {}, roots, fits_only=True)
        for name, m in fed.items():
            if name not in metrics:
                continue
            arr = metrics[name]
            value = arr.value.copy()
            value[i] = math.inf if m.infinite else (np.nan if m.value is None else m.value)
            reason = arr.reason if m.value is not None or m.infinite else (m.reason or arr.reason)
            metrics[name] = MetricArray(value, arr.unit, reason)


def _metric_at(m: MetricArray, i: int) -> Metric:
    v = float(m.value[i])
    if math.isinf(v) and v > 0:
        return Metric(None, m.unit, m.reason, infinite=True)
    return Metric(None if math.isnan(v) else v, m.unit, None if not math.isnan(v) else m.reason)


def _steady_states(fc: FlightCondition, closed: frozenset[str], metrics: dict[str, MetricArray]) -> None:
    """A steady-state metric of an axis with loops: the bare airframe's when no loop acts in
    that steady state, else not evaluated with the reason (``metrics.acting_loops``, the rule
    `check` applies)."""
    for name in list(metrics):
        kind = STEADY.get(name)
        if kind is None or kind[0] not in closed:
            continue
        if command_axes(fc, kind[0]):
            m = metrics[name]
            metrics[name] = MetricArray(np.full(m.value.shape, np.nan), m.unit, steady_through_command(kind[0]))
            continue
        acting = acting_loops(fc, kind)
        if acting:
            m = metrics[name]
            metrics[name] = MetricArray(np.full(m.value.shape, np.nan), m.unit, steady_not_computed(kind[0], acting))


_JOB: SweepJob | None = None


def _init(job: SweepJob) -> None:
    global _JOB
    _JOB = job
    os.environ.setdefault("OMP_NUM_THREADS", "1")


def _work(index: np.ndarray) -> SweepResult:
    assert _JOB is not None
    return evaluate_block(_JOB, index)


def _merge_findings(parts: list[RecordArrays]) -> RecordArrays:
    reasons: list[str] = []
    remapped = []
    for p in parts:
        for r in p.reasons:
            if r not in reasons:
                reasons.append(r)
        lut = np.array([reasons.index(r) for r in p.reasons] + [-1], dtype=np.int32)
        remapped.append(lut[p.reason])  # -1 indexes the trailing -1
    cat = lambda k: np.concatenate([getattr(p, k) for p in parts])  # noqa: E731
    return RecordArrays(cat("status"), cat("level"), cat("margin"), cat("value"), cat("case"),
                        np.concatenate(remapped), reasons)


def _merge(parts: list[SweepResult]) -> SweepResult:
    flight = {k: np.concatenate([p.flight[k] for p in parts]) for k in parts[0].flight}
    metrics = {}
    for k, m in parts[0].metrics.items():
        why = next((p.metrics[k].reason for p in parts if p.metrics[k].reason), "")
        metrics[k] = MetricArray(np.concatenate([p.metrics[k].value for p in parts]), m.unit, why)
    findings = {k: _merge_findings([p.findings[k] for p in parts]) for k in parts[0].findings}
    return SweepResult(flight, metrics, findings)


def run_sweep(
    job: SweepJob, workers: int = 1, progress: Callable[[int], Any] | None = None, scheduler: str | None = None
) -> SweepResult:
    """Evaluate every grid point; ``progress(n)`` is called as blocks of n points finish. The
    blocks run here, in ``workers`` processes or on the Dask cluster at ``scheduler``
    (``workbench.distributed``); they come back in grid order whoever computed them."""
    n = job.grid.size
    blocks = [np.arange(i, min(i + BLOCK, n)) for i in range(0, n, BLOCK)]
    # Ctrl-C or a failed block terminates every local worker at once (pool.py), queued blocks included
    parts = map_blocks(
        _work, blocks, workers=workers, scheduler=scheduler, initializer=_init, initargs=(job,),
        progress=(lambda b: progress(b.size)) if progress else None,
    )
    return _merge(parts)
