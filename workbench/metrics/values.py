"""What a metric evaluates to. Over a stack of points: a :class:`MetricArray` (values, unit,
the reason NaN points have none). For one condition, the exceptions a metric function raises
to say what its value is not: missing inputs, an infinite value, only a lower bound. Shared
by the modal metrics (``workbench.metrics.registry``), roll, engine out and ``workbench.metrics.performance``;
in a module of their own so that none of those imports another for them."""

from __future__ import annotations

from dataclasses import dataclass

import numpy as np

__all__ = ["MetricArray", "_MissingError", "_InfiniteError", "_LowerBoundError"]


@dataclass(frozen=True)
class MetricArray:
    value: np.ndarray  # finite, +inf (infinite) or NaN (not available)
    unit: str
    reason: str = ""  # why NaN points are not available

    @property
    def available(self) -> np.ndarray:
        return ~np.isnan(self.value)


class _MissingError(Exception):
    pass


class _InfiniteError(Exception):
    """The metric is +infinity; the message says why."""


class _LowerBoundError(Exception):
    """Only a lower bound of the metric is known (a bank angle not reached in the horizon)."""

    def __init__(self, bound: float, message: str) -> None:
        super().__init__(message)
        self.bound = bound
