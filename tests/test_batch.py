"""Identification over stacks: the vectorised path answers exactly as the general assignment
search does (the same modes, eigenvalues, participation, eigenvector, notes and score), and
identify() of one model is the stack of one."""

from __future__ import annotations

import dataclasses
import sys
from pathlib import Path

import numpy as np
import pytest

from workbench.dynamics.linear_model import StackedModel
from workbench.modes.identification import identify, identify_stack

sys.path.insert(0, str(Path(__file__).resolve().parents[1] / "benchmarks"))
from common import perturbed_models  # noqa: E402

LON, LAT = perturbed_models(600, seed=7)


def _wide(models, seed):
    """Stretch the perturbations (x0.2..x3 on random entries) to reach unusual patterns."""
    rng = np.random.default_rng(seed)
    out = []
    for m in models:
        A = m.A * np.where(rng.random(m.A.shape) < 0.3, rng.uniform(-1.0, 3.0, m.A.shape), 1.0)
        out.append(dataclasses.replace(m, A=A))
    return out


def _same(a, b, where, rel=0.0):
    """Two ModeSets agree: exactly (rel=0), or to ``rel`` in the numbers (a system decomposed
    alone and inside a stack can differ in the last bits: LAPACK's kernels depend on the layout)."""
    assert list(a.modes) == list(b.modes), where
    assert a.notes == b.notes and a.score == pytest.approx(b.score, rel=rel, abs=0), where
    for name, ma in a.modes.items():
        mb = b.modes[name]
        assert ma.form == mb.form, (where, name)
        for x, y in ((ma.eigenvalues, mb.eigenvalues), (ma.eigenvector, mb.eigenvector),
                     (ma.participation, mb.participation)):
            if rel == 0.0:
                assert x == y, (where, name)
            else:
                x, y = (np.array(list(v.values()) if isinstance(v, dict) else v) for v in (x, y))
                assert np.allclose(x, y, rtol=rel, atol=rel), (where, name)


@pytest.mark.parametrize(
    "axis,models",
    [
        ("longitudinal", LON),
        ("lateral", LAT),
        ("longitudinal", _wide(LON, 1)),
        ("lateral", _wide(LAT, 2)),
    ],
)
def test_vectorised_path_equals_the_search(axis, models):
    stack = StackedModel.of(models)
    fast, slow = identify_stack(stack), identify_stack(stack, vectorised=False)
    assert (~fast.fallback).sum() > 0.5 * len(models), "the usual patterns go the vectorised way"
    assert slow.fallback.all()
    for k, m in enumerate(models):
        ms = fast.modeset(k)
        _same(ms, slow.modeset(k), k)
        _same(ms, identify(m), k, rel=1e-9)
        for name in fast.sigma:  # the arrays say what the ModeSet says
            mode = ms.modes.get(name)
            if mode is None:
                assert fast.form[name][k] == 0 and np.isnan(fast.sigma[name][k]), (k, name)
                continue
            assert fast.sigma[name][k] == mode.sigma, (k, name)
            for attr in ("wn", "zeta"):
                want, got = getattr(mode, attr), getattr(fast, attr)[name][k]
                assert (want is None and np.isnan(got)) or got == want, (k, name, attr)
            if mode.form == "oscillatory":
                assert tuple(fast.vector[name][k]) == mode.eigenvector, (k, name)
    if models is not LON and models is not LAT:
        assert fast.fallback.any(), "the stretched set should exercise the one-by-one path"


def test_stack_with_loop_and_foreign_states_is_searched_per_system():
    """A stack of augmented or coupled models (more than the canonical states) goes to the search."""
    from workbench.aircraft.database import embedded_path
    from workbench.aircraft.loader import load_aircraft
    from workbench.modes.analysis import analyse_condition

    ac = load_aircraft(embedded_path("boeing-747-yaw-damper"))
    ca = analyse_condition(ac, ac.conditions[0])
    aug = ca.models["lateral"]
    assert aug.loop_states
    models = [aug, dataclasses.replace(aug, A=aug.A * 1.01)]
    b = identify_stack(StackedModel.of(models))
    assert b.fallback.all()
    for k, m in enumerate(models):
        _same(b.modeset(k), identify(m), k)
