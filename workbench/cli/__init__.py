"""The command line: one module per verb (``check``, ``report``, ``audit``, ``sweep``, ...),
the group and entry point in :mod:`workbench.cli.main`, what the verbs share in
:mod:`workbench.cli.common`."""

from .main import cli, entry, main

__all__ = ["cli", "main", "entry"]
