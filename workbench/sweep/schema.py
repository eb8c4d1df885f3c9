"""The structure of the sweep document (``workbench sweep --json``, built by
:mod:`workbench.sweep.document`) as pydantic models: what ``workbench schema sweep`` publishes
and what a sweep document read back is validated with. Every key is fixed (``extra: forbid``)
except the maps keyed by data (catalogue documents, grid axes). Version: :data:`SCHEMA_VERSION`
(in the schema's ``$id``; the document carries ``workbench_version``).
"""

from __future__ import annotations

from typing import Literal

from pydantic import Field

from workbench.json_schema import Closed, Number, Quantity, QuantitySeries
from workbench.results.schema import STATUS

__all__ = ["SCHEMA_VERSION", "SweepDocument", "SweptRequirement"]

SCHEMA_VERSION = "1.0"

#: a grade: a Level (1-3; null: worse than Level 3) or, for a pass-fail document, pass / fail
Grade = Literal[1, 2, 3, "pass", "fail"] | None


class SweptCondition(Closed):
    id: str
    phase: str
    category: str
    speed: Quantity
    altitude: Quantity
    weight: Quantity


class Axis(Closed):
    """One grid axis: ``n`` values from ``start`` to ``stop``, in ``unit``."""

    name: str
    unit: str
    start: Number
    stop: Number
    n: int = Field(ge=1)
    values: list[Number]


class WorstValue(Closed):
    value: Number | None
    unit: str | None
    infinite: bool | None = None


class Worst(Closed):
    """The worst grid point: ties by the smallest margin, then grid order."""

    status: STATUS
    level: Literal[1, 2, 3] | None
    margin: Number | None
    metric: str | None
    value: WorstValue
    at: dict[str, Quantity]
    points: int = Field(ge=1, description="grid points sharing the worst grade")


class ReasonCount(Closed):
    reason: str | None
    points: int


class Boundary(Closed):
    """Neighbouring points along ``along`` whose grades differ; ``at``: the midpoints."""

    along: str
    from_: Grade = Field(alias="from")
    to: Grade
    points: int
    at: dict[str, QuantitySeries]


class SweptRequirement(Closed):
    requirement: str
    title: str
    document: str
    grading: Literal["levels", "pass-fail"]
    metric: str | None
    unit: str | None
    verified: bool
    counts: dict[STATUS, int]
    levels: dict[Literal["1", "2", "3", "worse than 3"], int] | None = None
    worst: Worst | None
    reasons: dict[Literal["not-evaluated", "not-applicable"], list[ReasonCount]]
    boundaries: list[Boundary]


class NotSwept(Closed):
    requirement: str
    reason: str


class SweepDocument(Closed):
    """A sweep of one condition of one aircraft over a grid."""

    aircraft: str
    name: str
    class_: str = Field(alias="class")
    input_sha256: str = Field(pattern="^[0-9a-f]{64}$")
    workbench_version: str
    catalogue: dict[str, str]
    condition: SweptCondition
    cg_reference: Quantity | None
    vary: list[Axis]
    points: int = Field(ge=1)
    assumptions: list[str]
    requirements: list[SweptRequirement]
    not_swept: list[NotSwept]
