"""The structure of the audit document (``workbench audit --json``, built by
:func:`workbench.audit.regression.audit_document`) as pydantic models: what ``workbench schema
audit`` publishes. Every key is fixed (``extra: forbid``) except the metric snapshots, which
are the results document's metric entries. Version: :data:`SCHEMA_VERSION` (in the schema's
``$id``; the document carries ``audit.workbench_version``).
"""

from __future__ import annotations

from typing import Literal

from pydantic import Field

from workbench.json_schema import Closed, Number
from workbench.results.schema import STATUS, MetricEntry

__all__ = ["SCHEMA_VERSION", "AuditDocument", "AuditFinding", "CLASS"]

SCHEMA_VERSION = "1.0"

#: the classes of a finding's change (``workbench.audit.regression.CLASSES``; a test keeps them equal)
CLASS = Literal["regressed", "became-not-evaluated", "removed", "margin-reduced", "new", "improved", "unchanged"]


class BaselineEntry(Closed):
    given: str
    description: str


class AuditHeader(Closed):
    workbench_version: str
    baseline: BaselineEntry
    tolerance: Number = Field(description="margin loss tolerated, a fraction of the limit; inf: not compared")
    aircraft: list[str]


class Summary(Closed):
    findings: int
    classes: dict[CLASS, int]
    regressions: int
    metric_changes: int
    exit_code: Literal[0, 1]


class BeforeAfter(Closed):
    before: str | None
    after: str | None


class CatalogueChange(Closed):
    document: str
    before: str | None
    after: str | None


class BaselineRun(Closed):
    run: int | str
    recorded_at: str
    workbench_version: str | None


class Inputs(Closed):
    aircraft: str
    in_baseline: bool
    baseline_run: BaselineRun | None = None
    input_sha256: BeforeAfter | None = None
    input_changed: bool | None = None
    workbench_version: BeforeAfter | None = None
    catalogue_changes: list[CatalogueChange] | None = None


class Snapshot(Closed):
    """One side of a finding, every key present (null when unknown)."""

    status: STATUS
    grading: Literal["levels", "pass-fail"]
    level: Literal[1, 2, 3] | None
    required_level: Literal[1, 2, 3] | None
    metric: str | None
    value: Number | None
    unit: str | None
    value_note: str | None
    margin: Number | None
    reason: str | None


class AuditFinding(Closed):
    aircraft: str
    condition: str
    requirement: str
    title: str | None
    document: str | None
    class_: CLASS = Field(alias="class")
    counts: bool = Field(description="whether it fails the audit")
    why: str
    margin_change: Number | None
    before: Snapshot | None
    after: Snapshot | None


class MetricChange(Closed):
    aircraft: str
    condition: str
    metric: str
    before: MetricEntry | None
    after: MetricEntry | None
    unit: str | None
    relative_change: Number | None


class AuditDocument(Closed):
    """Every finding of today's results compared with the baseline's."""

    audit: AuditHeader
    summary: Summary
    inputs: list[Inputs]
    findings: list[AuditFinding]
    metrics: list[MetricChange]


