"""Vectorised metrics of sweep points: the definitions of ``workbench.metrics`` (modal) over
arrays of points (roll performance: ``workbench.roll``; engine out: ``workbench.engine_out``).

A metric is a float array: a finite number, ``+inf`` for an infinite value (a convergent
mode's time to double, a bank never reached) or NaN where it cannot be computed, with one
reason string for those points.
"""

from __future__ import annotations

import math
from dataclasses import dataclass

import numpy as np

from .batch import BatchModes, batch_modes
from .sweep_models import StackedModel
from .transfer import _REL
from .units import G0

__all__ = ["MetricArray", "modal_metrics", "SWEPT_MODAL"]


@dataclass(frozen=True)
class MetricArray:
    value: np.ndarray  # finite, +inf (infinite) or NaN (not available)
    unit: str
    reason: str = ""  # why NaN points are not available

    @property
    def available(self) -> np.ndarray:
        return ~np.isnan(self.value)


def _m(value: np.ndarray, unit: str, reason: str) -> MetricArray:
    return MetricArray(np.asarray(value, dtype=float), unit, reason)


def _t2(sigma: np.ndarray) -> np.ndarray:
    with np.errstate(divide="ignore"):
        t2 = math.log(2) / np.where(sigma > 0, sigma, 1.0)
    return np.where(sigma > 0, t2, np.where(np.isnan(sigma), np.nan, np.inf))


def _osc(b: BatchModes, name: str, values: np.ndarray) -> np.ndarray:
    return np.where(b.form[name] == 1, values, np.nan)


def _n_alpha(lon: StackedModel) -> np.ndarray:
    A, B = lon.A[:, 1:3, 1:3], lon.B[:, 1:3, 0]
    ok = (np.linalg.matrix_rank(A) == 2) & np.any(B != 0, axis=1)
    safe = np.where(ok[:, None, None], A, np.eye(2))
    x = -np.linalg.solve(safe, B[:, :, None])[:, :, 0]
    alpha, q = x[:, 0], x[:, 1]
    ok &= alpha != 0
    with np.errstate(divide="ignore", invalid="ignore"):
        return np.where(ok, lon.V / G0 * q / np.where(ok, alpha, 1.0), np.nan)


def _speed_divergence(b: BatchModes) -> np.ndarray:
    lam = b.eigenvalues
    assert lam is not None
    scale = np.maximum(1.0, np.abs(lam).max(axis=1, keepdims=True))
    real = (np.abs(lam.imag) <= 1e-9 * scale) & (lam.real > 0)
    worst = np.where(real, lam.real, 0.0).max(axis=1)
    with np.errstate(divide="ignore"):
        return np.where(worst > 0, math.log(2) / np.where(worst > 0, worst, 1.0), np.inf)


def _charpoly(A: np.ndarray) -> np.ndarray:
    """Characteristic polynomials [N, n+1] of a stack (np.poly's construction: from the
    eigenvalues, real part kept)."""
    lam = np.linalg.eigvals(A)
    c = np.zeros((A.shape[0], A.shape[1] + 1), dtype=complex)
    c[:, 0] = 1.0
    for k in range(A.shape[1]):
        c[:, 1 : k + 2] = c[:, 1 : k + 2] - lam[:, k : k + 1] * c[:, : k + 1]
    return c.real


def _fastest_real_zero(num: np.ndarray) -> np.ndarray:
    """-z of the fastest stable real root of each numerator row (NaN if none), the
    coefficients trimmed as transfer._trim does."""
    big = np.abs(num).max(axis=1, keepdims=True)
    keep = np.abs(num) > _REL * big
    lead = np.where(keep.any(axis=1), np.argmax(keep, axis=1), num.shape[1] - 1)
    out = np.full(num.shape[0], np.nan)
    for start in np.unique(lead):
        rows = np.nonzero(lead == start)[0]
        p = num[rows, start:]
        deg = p.shape[1] - 1
        if deg < 1:
            continue
        comp = np.zeros((rows.size, deg, deg))
        comp[:, 0, :] = -p[:, 1:] / p[:, :1]
        comp[:, np.arange(1, deg), np.arange(deg - 1)] = 1.0
        z = np.linalg.eigvals(comp)
        real = (np.abs(z.imag) <= 1e-9 * np.maximum(1.0, np.abs(z))) & (z.real < 0)
        fast = np.where(real, -z.real, -np.inf).max(axis=1)
        out[rows] = np.where(np.isfinite(fast), fast, np.nan)
    return out


def _wsp_ttheta2(lon: StackedModel, b: BatchModes) -> np.ndarray:
    """omega_sp T_theta2: theta/delta_e numerator poly(A - B C) - poly(A), C = theta (ss2tf)."""
    A, B = lon.A, lon.B[:, :, 0]
    BC = np.zeros_like(A)
    BC[:, :, 3] = B
    inv_t2 = _fastest_real_zero(_charpoly(A - BC) - _charpoly(A))
    with np.errstate(invalid="ignore", divide="ignore"):
        return _osc(b, "short_period", b.wn["short_period"] / inv_t2)


def _lon_metrics(lon: StackedModel, b: BatchModes) -> dict[str, MetricArray]:
    sp_wn, na = b.wn["short_period"], _n_alpha(lon)
    with np.errstate(invalid="ignore", divide="ignore"):
        cap = np.where(na > 0, sp_wn**2 / np.where(na > 0, na, 1.0), np.nan)
    return {
        "short_period.wn": _m(sp_wn, "rad/s", "no short period with a natural frequency at these points"),
        "short_period.zeta": _m(b.zeta["short_period"], "dimensionless", "no short period with a damping ratio"),
        "n_alpha": _m(na, "1/rad", "the constant-speed short-period equations have no steady state"),
        "cap": _m(cap, "1/s^2", "no short-period frequency, or n/alpha not positive"),
        "phugoid.wn": _m(b.wn["phugoid"], "rad/s", "no phugoid with a natural frequency"),
        "phugoid.zeta": _m(b.zeta["phugoid"], "dimensionless", "no phugoid with a damping ratio"),
        "phugoid.time_to_double": _m(_t2(b.sigma["phugoid"]), "s", "no phugoid mode"),
        "speed_divergence.time_to_double": _m(_speed_divergence(b), "s", ""),
        "sp_numerator.wsp_ttheta2": _m(
            _wsp_ttheta2(lon, b), "dimensionless", "no oscillatory short period, or no stable real theta/delta_e zero"
        ),
    }


def _phi_beta(b: BatchModes) -> np.ndarray:
    v = b.vector["dutch_roll"]
    beta, phi = v[:, 0], v[:, 3]
    with np.errstate(invalid="ignore", divide="ignore"):
        r = np.abs(phi / np.where(beta == 0, 1.0, beta))
    return _osc(b, "dutch_roll", np.where(beta == 0, np.nan, r))


def _cycles(z: np.ndarray) -> np.ndarray:
    with np.errstate(invalid="ignore", divide="ignore"):
        c = math.log(10) / (2 * math.pi) * np.sqrt(1 - z * z) / np.where(z > 0, z, 1.0)
    return np.where(np.isnan(z), np.nan, np.where(z <= 0, np.inf, c))


def _lat_metrics(b: BatchModes) -> dict[str, MetricArray]:
    dr_wn, dr_z = b.wn["dutch_roll"], b.zeta["dutch_roll"]
    roll = b.sigma["roll"]
    with np.errstate(divide="ignore"):
        tau = np.where(roll < 0, -1.0 / np.where(roll < 0, roll, -1.0), np.nan)
    rs = b.wn["roll_spiral"] * b.zeta["roll_spiral"]
    return {
        "dutch_roll.wn": _m(dr_wn, "rad/s", "no Dutch roll with a natural frequency"),
        "dutch_roll.zeta": _m(dr_z, "dimensionless", "no Dutch roll with a damping ratio"),
        "dutch_roll.zeta_wn": _m(_osc(b, "dutch_roll", dr_wn * dr_z), "rad/s", "the Dutch roll is not oscillatory"),
        "dutch_roll.phi_beta": _m(_phi_beta(b), "dimensionless", "the Dutch roll is not oscillatory"),
        "dutch_roll.cycles_to_tenth": _m(
            _cycles(_osc(b, "dutch_roll", dr_z)), "dimensionless", "the Dutch roll is not oscillatory"
        ),
        "roll.tau": _m(tau, "s", "no roll mode, or the roll mode is divergent"),
        "spiral.time_to_double": _m(_t2(b.sigma["spiral"]), "s", "no spiral mode"),
        "roll_spiral.zeta_wn": _m(_osc(b, "roll_spiral", rs), "rad/s", "no roll-spiral oscillation"),
    }


SWEPT_MODAL = (
    "short_period.wn short_period.zeta n_alpha cap phugoid.wn phugoid.zeta phugoid.time_to_double "
    "speed_divergence.time_to_double sp_numerator.wsp_ttheta2 "
    "dutch_roll.wn dutch_roll.zeta dutch_roll.zeta_wn dutch_roll.phi_beta dutch_roll.cycles_to_tenth "
    "roll.tau spiral.time_to_double roll_spiral.zeta_wn"
).split()


def modal_metrics(
    lon: StackedModel | None, lat: StackedModel | None
) -> tuple[dict[str, MetricArray], dict[str, BatchModes]]:
    out: dict[str, MetricArray] = {}
    modes: dict[str, BatchModes] = {}
    if lon is not None:
        modes["longitudinal"] = batch_modes(lon.A, "longitudinal")
        out.update(_lon_metrics(lon, modes["longitudinal"]))
    if lat is not None:
        modes["lateral"] = batch_modes(lat.A, "lateral")
        out.update(_lat_metrics(modes["lateral"]))
    return out, modes

