"""Flying-qualities certification workbench.

Aircraft database -> linear models -> modes and metrics -> findings against the
requirement catalogue -> reports. See README.md for the tour and ARCHITECTURE.md for the
packages.

The Python API is the names of ``__all__`` (:mod:`workbench.api`, imported on first use, so
that ``import workbench`` and ``workbench --help`` stay light): only they are stable; every
other module and name is internal and may change between versions.

>>> import workbench
>>> results = workbench.check("navion")
>>> results.findings_frame()
"""

from __future__ import annotations

import importlib
from typing import Any

__version__ = "0.1.0"

#: the stable API (defined in workbench/api.py)
__all__ = [
    "load_aircraft",
    "load_catalogue",
    "check",
    "sweep",
    "uncertainty",
    "report",
    "audit",
    "Results",
    "ConditionResults",
    "Sweep",
    "Uncertainty",
    "Reports",
    "Audit",
    "InputError",
    "WorkbenchError",
]


def __getattr__(name: str) -> Any:
    if name in __all__:
        # imported on first use (by name: the package does not import its own API at start,
        # which every module's `from workbench import __version__` would make a circle)
        return getattr(importlib.import_module("workbench.api"), name)
    raise AttributeError(f"module 'workbench' has no attribute {name!r}")


def __dir__() -> list[str]:
    return sorted([*globals(), *__all__])
