"""The structure of the uncertainty document (``workbench uncertainty --json``, built by
:mod:`workbench.uncertainty.document`) as pydantic models: what ``workbench schema
uncertainty`` publishes. Every key is fixed (``extra: forbid``) except the maps keyed by data
(catalogue documents, the inputs of the worst sample). Version: :data:`SCHEMA_VERSION` (in the
schema's ``$id``; the document carries ``workbench_version``).
"""

from __future__ import annotations

from typing import Literal

from pydantic import Field

from workbench.json_schema import Closed, Number, Quantity
from workbench.results.schema import STATUS

__all__ = ["SCHEMA_VERSION", "UncertaintyDocument", "UncertainFinding"]

SCHEMA_VERSION = "1.0"

#: the keys of ``p_level`` (``workbench.uncertainty.statistics.LEVEL_KEYS``; a test keeps them equal)
LEVEL_KEY = Literal["1", "2", "3", "worse"]

Probability = Number  # in [0, 1]; a fraction of all samples
Interval = list[Number]  # [low, high], the 95 % Wilson interval


class InputEntry(Closed):
    """One uncertain input, its parameters in ``unit`` (the distribution's names)."""

    name: str
    distribution: Literal["uniform", "normal", "triangular"]
    unit: str
    spec: str = Field(description="as written in the file or on the command line")
    nominal: Quantity
    low: Quantity | None = None
    high: Quantity | None = None
    mean: Quantity | None = None
    sigma: Quantity | None = None
    mode: Quantity | None = None


class Nominal(Closed):
    status: STATUS
    level: Literal[1, 2, 3] | None
    margin: Number | None
    value: Number | None


class Intervals(Closed):
    p_level: dict[LEVEL_KEY, Interval] | None
    p_pass: Interval
    p_fail: Interval
    p_not_evaluated: Interval
    p_not_applicable: Interval


class Sensitivity(Closed):
    input: str
    elasticity: Number | None
    first_order_index: Number | None


class WorstSample(Closed):
    sample: int
    status: STATUS
    level: Literal[1, 2, 3] | None
    margin: Number | None
    inputs: dict[str, Quantity]


class Pinned(Closed):
    """The outcome shares with the strongest drivers held at their nominal values."""

    inputs: list[str]
    p_level: dict[LEVEL_KEY, Probability] | None
    p_pass: Probability
    p_fail: Probability
    p_not_evaluated: Probability


class UncertainFinding(Closed):
    requirement: str
    document: str
    grading: Literal["levels", "pass-fail"]
    metric: str | None
    nominal: Nominal
    p_level: dict[LEVEL_KEY, Probability] | None
    p_pass: Probability
    p_fail: Probability
    p_not_evaluated: Probability
    p_not_applicable: Probability
    ci95: Intervals
    sensitivity: list[Sensitivity]
    worst: WorstSample | None
    pinned: Pinned | None = None


class NotSampled(Closed):
    requirement: str
    reason: str


class UncertaintyDocument(Closed):
    """A Monte Carlo run of one condition over its uncertain inputs."""

    aircraft: str
    condition: str
    samples: int = Field(ge=1)
    seed: int
    input_sha256: str = Field(pattern="^[0-9a-f]{64}$")
    workbench_version: str
    catalogue: dict[str, str] | None = None
    inputs: list[InputEntry]
    correlation: list[list[Number]] | None
    findings: list[UncertainFinding]
    not_sampled: list[NotSampled]
    assumptions: list[str]
