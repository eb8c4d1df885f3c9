"""Flying-qualities certification workbench.

Aircraft database -> linear models -> modes and metrics -> findings against the
requirement catalogue -> reports. See README.md for the tour and ARCHITECTURE.md for the
packages.

The Python API is the names of ``__all__`` (defined in :mod:`workbench.api`, imported on
first use, so that ``import workbench`` and ``workbench --help`` stay light). Only they are
stable; every other module and name is internal and may change between versions.

>>> import workbench
>>> results = workbench.check("navion")
>>> results.findings_frame()

Four API functions share their names with internal packages (``workbench.sweep``,
``workbench.uncertainty``, ``workbench.report``, ``workbench.audit``). The attribute of the
package is the function (type checkers see the function: ``__init__.pyi`` declares the
API); at run time it is an :class:`_Entry` that calls the function and hands every other
attribute to the package, so ``import workbench.sweep.run as run`` keeps working.
"""

from __future__ import annotations

import functools
import importlib
import types
from typing import Any

__version__ = "0.1.0"

#: the stable API (defined in workbench/api.py)
__all__ = [
    "embedded_aircraft",
    "load_aircraft",
    "load_catalogue",
    "check",
    "write_results",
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

#: API functions that are also the names of internal packages
_PACKAGES = ("sweep", "uncertainty", "report", "audit")


class _Entry:
    """The API function ``workbench.<name>`` where an internal package has the same name:
    calling it calls the function (name, docstring and signature are the function's); any
    other attribute is the package's (``workbench.sweep.run`` is the module)."""

    def __init__(self, name: str, function: Any) -> None:
        functools.update_wrapper(self, function)  # __name__, __doc__, __wrapped__ (signature)
        object.__setattr__(self, "_package", f"workbench.{name}")

    def __call__(self, *args: Any, **kwargs: Any) -> Any:
        return self.__wrapped__(*args, **kwargs)

    def __getattr__(self, attr: str) -> Any:
        if attr.startswith("__") and attr.endswith("__"):
            raise AttributeError(attr)
        return getattr(importlib.import_module(object.__getattribute__(self, "_package")), attr)

    def __setattr__(self, attr: str, value: Any) -> None:
        if attr.startswith("__") and attr.endswith("__"):  # update_wrapper's
            object.__setattr__(self, attr, value)
        else:  # e.g. a test's stand-in module for workbench.uncertainty.inputs
            setattr(importlib.import_module(object.__getattribute__(self, "_package")), attr, value)

    def __repr__(self) -> str:
        return f"<function workbench.api.{self.__name__}>"


class _Workbench(types.ModuleType):
    """The package module: importing an internal package named like an API function (which
    binds the package as an attribute of its parent) leaves the API's entry in place."""

    def __setattr__(self, name: str, value: Any) -> None:
        if name in _PACKAGES and isinstance(value, types.ModuleType):
            return  # the package stays reachable as sys.modules["workbench.<name>"] and via the entry
        super().__setattr__(name, value)


def __getattr__(name: str) -> Any:
    if name not in __all__:
        raise AttributeError(f"module 'workbench' has no attribute {name!r}")
    # imported on first use (by name: the package does not import its own API at start,
    # which every module's `from workbench import __version__` would make a circle)
    value = getattr(importlib.import_module("workbench.api"), name)
    if name in _PACKAGES:
        value = _Entry(name, value)
        globals()[name] = value  # one entry per name
    return value


def __dir__() -> list[str]:
    return sorted([*globals(), *__all__])


import sys as _sys  # noqa: E402 - the module's class is set once everything above is defined

_sys.modules[__name__].__class__ = _Workbench
