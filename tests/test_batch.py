"""The batched mode identification agrees with the one-by-one identification."""

from __future__ import annotations

import sys
from pathlib import Path

import numpy as np
import pytest

from workbench.batch import batch_modes
from workbench.modes import identify

sys.path.insert(0, str(Path(__file__).resolve().parents[1] / "benchmarks"))
from common import perturbed_models  # noqa: E402

LON, LAT = perturbed_models(600, seed=7)


def _wide(models, seed):
    """Stretch the perturbations (x0.2..x3 on random entries) to reach unusual patterns."""
    rng = np.random.default_rng(seed)
    out = []
    for m in models:
        A = m.A * np.where(rng.random(m.A.shape) < 0.3, rng.uniform(-1.0, 3.0, m.A.shape), 1.0)
        out.append(type(m)(m.axis, A, m.B, m.states, m.inputs, m.V, m.alpha0, m.gamma0, m.source))
    return out


@pytest.mark.parametrize(
    "axis,models",
    [
        ("longitudinal", LON),
        ("lateral", LAT),
        ("longitudinal", _wide(LON, 1)),
        ("lateral", _wide(LAT, 2)),
    ],
)
def test_batch_equals_identify(axis, models):
    b = batch_modes(np.stack([m.A for m in models]), axis)
    for k, m in enumerate(models):
        ms = identify(m)
        for name in b.sigma:
            mode = ms.modes.get(name)
            if mode is None:
                assert np.isnan(b.sigma[name][k]), (k, name)
                continue
            assert b.sigma[name][k] == pytest.approx(mode.sigma, rel=1e-9, abs=1e-12), (k, name)
            for attr in ("wn", "zeta"):
                want = getattr(mode, attr)
                got = getattr(b, attr)[name][k]
                assert (want is None and np.isnan(got)) or got == pytest.approx(want, rel=1e-9), (k, name, attr)
    if models is not LON and models is not LAT:
        assert b.fallback.any(), "the stretched set should exercise the one-by-one path"
