"""The one error type users see: bad input, named by file, condition and key."""

from __future__ import annotations

__all__ = ["WorkbenchError", "InputError"]


class WorkbenchError(Exception):
    """An error the command line reports as a one-line message, without a traceback."""


class InputError(WorkbenchError):
    """An input file is unusable. The message names the file, condition, key and line."""

    def __init__(
        self,
        message: str,
        *,
        file: str | None = None,
        condition: str | None = None,
        key: str | None = None,
        line: int | None = None,
    ) -> None:
        self.message = message
        self.file = file
        self.condition = condition
        self.key = key
        self.line = line
        super().__init__(self.describe())

    def describe(self) -> str:
        where = []
        if self.file:
            where.append(self.file + (f" (line {self.line})" if self.line else ""))
        if self.condition:
            where.append(f"condition {self.condition!r}")
        if self.key:
            where.append(f"key {self.key!r}")
        return (": ".join(where) + ": " if where else "") + self.message
