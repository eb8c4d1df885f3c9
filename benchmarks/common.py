"""Shared set-up for the benchmarks: many plausible conditions built from the database."""

from __future__ import annotations

import dataclasses

import numpy as np

from workbench.aircraft.database import embedded_ids, embedded_path
from workbench.aircraft.loader import load_aircraft
from workbench.modes.analysis import analyse_condition


def perturbed_models(n: int, seed: int = 0):
    """``n`` longitudinal and lateral models: every embedded condition with its
    derivatives scaled by random factors in [0.8, 1.2] (deterministic for a seed)."""
    rng = np.random.default_rng(seed)
    base = []
    for aid in embedded_ids():
        ac = load_aircraft(embedded_path(aid))
        for fc in ac.conditions:
            base.append((ac, fc))
    lon, lat = [], []
    i = 0
    while len(lon) < n:
        ac, fc = base[i % len(base)]
        i += 1
        block = "aero" if fc.aero is not None else "dimensional"
        d = dict(getattr(fc, block))
        for k, v in d.items():
            if isinstance(v, float) and v != 0.0 and k not in ("CL", "CD"):
                d[k] = v * rng.uniform(0.8, 1.2)
        ca = analyse_condition(ac, dataclasses.replace(fc, **{block: d}))
        models = ca.bare_models or ca.models  # the airframes (an augmented condition's loops add states)
        if "longitudinal" in models and "lateral" in models:
            lon.append(models["longitudinal"])
            lat.append(models["lateral"])
    return lon, lat
