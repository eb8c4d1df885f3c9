"""Envelope sweeps: a condition re-scaled over a grid of speed, altitude, weight and cg,
run through the same engine as ``check``, and the sweep document."""
