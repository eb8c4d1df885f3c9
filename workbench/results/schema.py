"""The structure of the results document (``workbench check --json``) as pydantic models: what
the audit's baseline reader validates a document with, and what ``workbench schema results``
publishes (:func:`workbench.json_schema.document_schema`).

Fixed by the contract, so an unknown key is an error (``extra: forbid``): the top level, a
condition, its flight condition and context, a mode, a metric, a finding and its limit
checks, the roll response and the engine-out summary. Left open (keys named by the data, or
sections whose detail belongs to their own modules and is not fixed here): the per-loop
``sas`` studies, the ``pilot`` loops' studies, ``pilot_responses`` and ``aeroelastic``; they are
objects of any keys.

Numbers: a :data:`~workbench.json_schema.Number` (finite, or "inf" / "-inf" in the JSON
text); null is "no value" (the reason stands beside it). Quantities are
``{"value", "unit"}``; a finding's ``value`` and ``margin`` are plain numbers with the
``unit`` beside them (the contract since the first version).

Older documents the audit still reads (written before ``margin_in_unit``, or with
infinities as null) validate too: keys added since are optional here.

Version: :data:`SCHEMA_VERSION` (in the schema's ``$id``; the document itself carries only
``workbench_version``).
"""

from __future__ import annotations

from typing import Any, Literal

from pydantic import Field

from workbench.json_schema import Closed, Number, Open, Quantity, QuantitySeries

__all__ = [
    "SCHEMA_VERSION",
    "ResultsDocument",
    "ConditionResults",
    "Finding",
    "BareFinding",
    "MetricEntry",
    "Mode",
    "STATUS",
]

SCHEMA_VERSION = "1.0"

#: the statuses of a finding (``workbench.catalogue.grading.STATUSES``; a test keeps them equal)
STATUS = Literal["pass", "fail", "not-evaluated", "not-applicable"]


class FlightConditionEntry(Closed):
    phase: str
    category: str
    altitude: Quantity
    speed: Quantity
    mach: Quantity
    qbar: Quantity
    density: Quantity
    weight: Quantity
    mass: Quantity
    alpha: Quantity
    gamma: Quantity


class ContextEntry(Closed):
    """What the requirements' applicability read of the condition."""

    controller: str | None
    engines: int | None
    propulsion: str | None
    n_L: Number | None
    speed_range: str | None
    equivalent_airspeed: Quantity
    part23_category: str | None


class Mode(Closed):
    """One identified mode (``workbench.modes.identification.Mode.as_dict``)."""

    form: str
    wn: Number | None
    zeta: Number | None
    period: Number | None
    tau: Number | None
    time_constant: Number | None
    time_to_half: Number | None
    time_to_double: Number | None
    stable: bool
    eigenvalues: list[list[Number]] = Field(description="[real, imaginary] per eigenvalue, 1/s")
    participation: dict[str, Number]
    time_constants: list[Number | None] | None = None
    note: str | None = None


class MetricEntry(Closed):
    """One metric (``workbench.metrics.values.Metric.as_dict``): null value with a ``reason``
    when it cannot be computed; ``note`` when it is computed with a caveat."""

    value: Number | list[Number | None] | None
    unit: str | None
    infinite: bool | None = None
    lower_bound: Number | None = None
    note: str | None = None
    reason: str | None = None


class LimitCheck(Closed):
    """One condition of a Level (or of the pass-fail rule): min and/or max on a metric; on the
    required Level's conditions (a finding's ``conditions``) with their outcome."""

    metric: str
    unit: str | None
    min: Number | None = None
    max: Number | None = None
    formula: dict[Literal["min", "max"], str] | None = None
    label: str | None = None
    strict: bool | None = None
    satisfied: bool | None = None
    margin: Number | None = None
    margin_in_unit: Number | None = None


class CaseSource(Closed):
    document: str | None = None
    paragraph: str | None = None
    table: str | None = None
    figure: str | None = None
    page: str | int | None = None


class Finding(Closed):
    """One requirement graded at one condition (``workbench.catalogue.grading``)."""

    requirement: str
    title: str
    document: str
    grading: Literal["levels", "pass-fail"]
    metric: str | None
    value: Number | None
    unit: str | None
    level: Literal[1, 2, 3] | None = Field(description="the Level achieved; null: worse than Level 3, or not graded")
    required_level: Literal[1, 2, 3] | None
    status: STATUS
    margin: Number | None
    margin_in_unit: Number | None = None  # optional: older documents lack it
    limits: dict[str, list[LimitCheck]] = Field(description="per Level ('1', '2', '3') or 'pass': its conditions")
    reason: str | None
    verified: bool
    value_note: str | None = None
    interpretation: str | None = None
    estimated_inputs: list[str] | None = None
    case: str | None = None
    source: CaseSource | None = None
    definition: bool | None = None
    margin_metric: str | None = None
    conditions: list[LimitCheck] | None = None
    amendment: str | None = None


class BareFinding(Closed):
    """A finding of the bare airframe beside an augmented one (the headline keys only)."""

    requirement: str
    grading: str
    metric: str | None
    value: Number | None
    unit: str | None
    level: Literal[1, 2, 3] | None
    required_level: Literal[1, 2, 3] | None
    status: STATUS
    margin: Number | None
    reason: str | None


class NonlinearRow(Closed):
    bank: Quantity
    linear: Quantity
    nonlinear: Quantity
    difference: Quantity


class NonlinearRoll(Closed):
    source: str | None
    aileron: Quantity
    t: QuantitySeries
    phi: QuantitySeries
    time_to_bank: list[NonlinearRow]


class RollResponse(Closed):
    """The full-aileron roll response, sampled every 0.05 s for 8 s."""

    input: str
    aileron: Quantity
    t: QuantitySeries
    phi: QuantitySeries
    p: QuantitySeries
    beta: QuantitySeries
    nonlinear: NonlinearRoll | None = None


class MetricRow(Closed):
    metric: str
    value: Number | None
    unit: str | None
    reason: str | None


class SpeedRow(MetricRow):
    label: str


class EngineOutTrim(Closed):
    bank: Quantity
    beta: MetricRow
    delta_a: MetricRow
    delta_r: MetricRow
    rudder_fraction: Quantity
    aileron_fraction: Quantity
    pedal_force: MetricRow | None = None


class EngineOut(Closed):
    critical_engine: str
    second_critical_engine: str | None
    bank_toward_live_engine: Quantity
    drag_yaw_factor: Number
    assumption: str
    trims: list[EngineOutTrim] | None = None
    rudder_travel: Quantity | None = None
    aileron_travel: Quantity | None = None
    speeds: list[SpeedRow] | None = None


class LoopStudy(Open):
    """One feedback loop's study (``workbench.results.sas_summary``): its keys are that
    module's; only the name is fixed here."""

    name: str


class PilotLoopStudy(Open):
    """One pilot loop's study (``workbench.results.pilot_summary``): its keys are that module's;
    the name and whether it was evaluated are fixed here."""

    name: str
    evaluated: bool


class ConditionResults(Closed):
    """One flight condition's results."""

    id: str
    description: str | None
    flight_condition: FlightConditionEntry
    derivatives: str = Field(description="aero, dimensional/<axes> or state_space/<axes>")
    estimated_inputs: list[str]
    modes: dict[str, Mode]
    mode_notes: list[str]
    not_evaluated: dict[str, str]
    assumptions: list[str]
    warnings: list[str]
    required_level: Literal[1, 2, 3]
    context: ContextEntry
    metrics: dict[str, MetricEntry]
    roll_response: RollResponse | None
    engine_out: EngineOut | None
    findings: list[Finding]
    pilot_responses: dict[str, Any] | None = None
    bare_modes: dict[str, Mode] | None = None
    bare_mode_notes: list[str] | None = None
    bare_findings: list[BareFinding] | None = None
    sas: list[LoopStudy] | None = None
    pilot: list[PilotLoopStudy] | None = None
    aeroelastic: dict[str, Any] | None = None
    autopilot_modes: list[dict[str, Any]] | None = None  # workbench.results.autopilot_summary
    rigid_modes: dict[str, Mode] | None = None
    rigid_mode_notes: list[str] | None = None


class ResultsDocument(Closed):
    """The results document of one aircraft file."""

    aircraft: str
    name: str
    class_: str = Field(alias="class")
    basis: list[str]
    source: str
    input_sha256: str = Field(pattern="^[0-9a-f]{64}$")
    workbench_version: str
    catalogue: dict[str, str] = Field(description="sha256 of each catalogue document of the basis")
    conditions: list[ConditionResults]
