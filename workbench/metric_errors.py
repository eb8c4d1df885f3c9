"""The exceptions a metric function raises to say what its value is not: missing inputs,
an infinite value, only a lower bound. Shared by ``workbench.metrics`` (modal metrics) and
``workbench.performance`` (roll, stick forces, engine out), which catch and raise them; in a
module of their own so neither of those imports the other for them."""

from __future__ import annotations

__all__ = ["_MissingError", "_InfiniteError", "_LowerBoundError"]


class _MissingError(Exception):
    pass


class _InfiniteError(Exception):
    """The metric is +infinity; the message says why."""


class _LowerBoundError(Exception):
    """Only a lower bound of the metric is known (a bank angle not reached in the horizon)."""

    def __init__(self, bound: float, message: str) -> None:
        super().__init__(message)
        self.bound = bound
