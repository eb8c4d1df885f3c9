"""The one error type users see: bad input, named by file, condition and key.

Messages are one line: control characters (a NUL, a newline in a quoted value) are
escaped, and a bad value is quoted by a short prefix only (:func:`quote`), so a 100 kB
string in a file gives a readable error, not a 100 kB one.
"""

from __future__ import annotations

import re
from typing import Any

__all__ = ["WorkbenchError", "InputError", "quote", "one_line", "MAX_QUOTE", "MAX_MESSAGE"]

#: characters of a bad value quoted in a message
MAX_QUOTE = 40
#: characters of a whole message (file, condition, key and text)
MAX_MESSAGE = 600

_CONTROL = re.compile(r"[\x00-\x1f\x7f\u2028\u2029\ud800-\udfff]")


def one_line(text: str) -> str:
    """``text`` with control characters and lone surrogates escaped: printable on one line."""
    return _CONTROL.sub(_escaped, text)


def _escaped(match: re.Match[str]) -> str:
    code = ord(match.group())
    return f"\\x{code:02x}" if code < 0x100 else f"\\u{code:04x}"


def quote(value: Any, limit: int = MAX_QUOTE) -> str:
    """``repr(value)``, cut to a short prefix with the full length said (for messages)."""
    if isinstance(value, str) and len(value) > limit:
        return f"{one_line(repr(value[:limit]))[:-1]}…' ({len(value)} characters)"
    text = one_line(repr(value))
    if len(text) > limit + 2:
        return text[:limit] + f"… ({len(text)} characters)"
    return text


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
            where.append(one_line(self.file) + (f" (line {self.line})" if self.line else ""))
        if self.condition:
            where.append(f"condition {quote(self.condition)}")
        if self.key:
            where.append(f"key {quote(self.key)}")
        text = one_line((": ".join(where) + ": " if where else "") + self.message)
        if len(text) > MAX_MESSAGE:
            text = text[: MAX_MESSAGE - 1] + "…"
        return text


class InputWarning(UserWarning):
    """A suspicious but usable input (e.g. a given q-bar far from the ISA value)."""
