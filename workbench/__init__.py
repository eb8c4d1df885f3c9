"""Flying-qualities certification workbench.

Aircraft database -> linear models -> modes and metrics -> findings against the
requirement catalogue -> reports. See README.md for the tour and DESIGN.md for the
contracts.
"""

__version__ = "0.1.0"
