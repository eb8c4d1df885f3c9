"""Benchmark: the modes of 10,000 conditions, batched, against a python-control loop.

Both run in this process on the same models, so the ratio is meaningful on a noisy
machine. The loop is what one writes by hand: ``control.ss`` and ``control.damp`` per
condition, short period taken as the faster pair. The batched path is
:func:`workbench.modes.identification.identify_stack` (stacked eigenproblems, participation-factor
identification). Run: ``.venv/bin/python benchmarks/modes.py [N]``.
"""

from __future__ import annotations

import sys
import time
from pathlib import Path

import control
import numpy as np

sys.path.insert(0, str(Path(__file__).resolve().parent))
from common import perturbed_models  # noqa: E402

from workbench.modes.identification import identify_stack  # noqa: E402
from workbench.sweep.models import StackedModel  # noqa: E402


def loop(models_lon, models_lat) -> np.ndarray:
    out = np.empty((len(models_lon), 4))
    for k, (lon, lat) in enumerate(zip(models_lon, models_lat)):
        wn, zeta, _ = control.damp(control.ss(lon.A, lon.B, np.eye(4), np.zeros((4, 1))), doprint=False)
        i = int(np.argmax(wn))
        out[k, 0], out[k, 1] = wn[i], zeta[i]
        wn, zeta, poles = control.damp(control.ss(lat.A, lat.B, np.eye(4), np.zeros((4, 2))), doprint=False)
        osc = np.abs(poles.imag) > 0
        j = int(np.argmax(np.where(osc, wn, -1)))
        out[k, 2], out[k, 3] = wn[j], zeta[j]
    return out


def batched(models_lon, models_lat) -> np.ndarray:
    lon = identify_stack(StackedModel.of(models_lon))
    lat = identify_stack(StackedModel.of(models_lat))
    return np.column_stack(
        [lon.wn["short_period"], lon.zeta["short_period"], lat.wn["dutch_roll"], lat.zeta["dutch_roll"]]
    )


def main() -> None:
    n = int(sys.argv[1]) if len(sys.argv) > 1 else 10_000
    t = time.perf_counter()
    lon, lat = perturbed_models(n)
    print(f"built {n} conditions (longitudinal + lateral models) in {time.perf_counter() - t:.1f} s")
    best = {}
    for name, fn in (("batched", batched), ("python-control loop", loop)):
        times = []
        for _ in range(3):
            t = time.perf_counter()
            result = fn(lon, lat)
            times.append(time.perf_counter() - t)
        best[name] = (min(times), result)
        print(f"{name:>20}: {min(times):.3f} s  ({n / min(times):,.0f} conditions/s, best of 3)")
    tb, rb = best["batched"]
    tl, rl = best["python-control loop"]
    agree = np.isclose(rb, rl, rtol=1e-9, equal_nan=True).all(axis=1).mean()
    print(f"ratio (loop / batched): {tl / tb:.1f}x; short period and Dutch roll agree on {agree:.1%} of conditions")


if __name__ == "__main__":
    main()
