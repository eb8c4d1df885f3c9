"""Stick force per g, speed stability and neutral points against hand calculations."""

from __future__ import annotations

import math

import numpy as np
import pytest
from conftest import DB

from workbench.aircraft.loader import parse_aircraft
from workbench.metrics.registry import compute_metrics
from workbench.modes.analysis import analyse_condition

G = 9.80665 / 0.3048
BASE = (DB / "nt-33a.yaml").read_text()
FEEL = "controls:\n  controller: centerstick\n  elevator: {max_up: 25 deg, max_down: 15 deg, feel: {force_per_deflection: 3.0 lbf/deg}}\nlimits: {n_limit: 7.33}\nconditions:"
HINGE = (
    "controls:\n  controller: centerstick\n  elevator:\n    max_up: 25 deg\n    max_down: 15 deg\n"
    "    hinge: {Ch_alpha: -0.12, Ch_delta: -0.35, area: 12 ft^2, chord: 1.2 ft, gearing: 1.1, eta: 0.9, deps_dalpha: 0.4, arm: 18 ft}\n"
    "limits: {n_limit: 7.33}\nconditions:"
)


def _setup(block: str):
    ac = parse_aircraft(BASE.replace("conditions:", block, 1), "nt-33a.yaml")
    fc = ac.condition("FC1-ND")
    return ac, fc, compute_metrics(analyse_condition(ac, fc))


def _hand_per_g(ac, fc, q_per_g: float) -> tuple[float, float]:
    """Etkin & Reid §6.8 at constant speed (alpha_dot = q_dot = 0), stability axes:
        (CL_a + CD) da + CL_q (c/2V) q + CL_de dde = (W/(q S)) dn      (normal force; thrust along x)
        Cm_a da + Cm_q (c/2V) q + Cm_de dde = 0
    per unit dn, with q = g/V (pull-up) or 2g/V (steady turn at 1 g)."""
    d = fc.aero
    c, V, qS = ac.cbar, fc.V, fc.qbar * ac.S
    qhat = c / (2 * V) * q_per_g
    M = np.array([[d["CL_alpha"] + d["CD"], d["CL_de"]], [d["Cm_alpha"], d["Cm_de"]]])
    rhs = np.array([fc.weight / qS - d["CL_q"] * qhat, -d["Cm_q"] * qhat])
    da, dde = np.linalg.solve(M, rhs)
    return da, dde


@pytest.mark.parametrize("turn", [False, True])
def test_feel_spring_stick_force_per_g(turn):
    ac, fc, met = _setup(FEEL)
    q = (2 if turn else 1) * G / fc.V
    _, dde = _hand_per_g(ac, fc, q)
    suffix = "_turn" if turn else ""
    assert met["elevator_per_g" + suffix].value == pytest.approx(math.degrees(dde), rel=1e-9)
    # pull positive: F = -k * delta_e for a trailing-edge-up-is-nose-up elevator (Cm_de < 0)
    assert met["stick_force_per_g" + suffix].value == pytest.approx(-3.0 * math.degrees(dde), rel=1e-9)
    assert met["stick_force_per_g"].unit == "lbf/g"


def test_hinge_moment_stick_force_per_g():
    ac, fc, met = _setup(HINGE)
    q = G / fc.V
    da, dde = _hand_per_g(ac, fc, q)
    ch = -0.12 * (da * (1 - 0.4) + q * 18 / fc.V) + -0.35 * dde
    want = 1.1 * 0.9 * fc.qbar * 12 * 1.2 * ch
    assert met["stick_force_per_g"].value == pytest.approx(want, rel=1e-9)
    assert met["stick_force_at_limit"].value == pytest.approx(want * (7.33 - 1), rel=1e-9)


def test_speed_stability_gradient_and_neutral_points():
    """Throttle fixed, gamma0 = 0: the steady state of the Z and M equations for an elevator change
        Z_u u + Z_a a + Z_de de = 0,  M_u u + M_a a + M_de de = 0
    gives u/de; the push per knot is k * KT / (u/de) for the feel spring."""
    ac, fc, met = _setup(FEEL)
    d = fc.aero
    m, U, qS, c, Iyy = fc.mass, fc.V, fc.qbar * ac.S, ac.cbar, fc.inertia.Iyy
    Zu = -qS * (d["CL_u"] + 2 * d["CL"]) / (m * U)
    Za = -qS * (d["CL_alpha"] + d["CD"]) / m
    Zde = -qS * d["CL_de"] / m
    Mu = qS * c * d["Cm_u"] / (Iyy * U)
    Ma = qS * c * d["Cm_alpha"] / Iyy
    Mde = qS * c * d["Cm_de"] / Iyy
    u_per_de = np.linalg.solve(np.array([[Zu, Za], [Mu, Ma]]), -np.array([Zde, Mde]))[0]
    k = 3.0 * 180 / math.pi  # lbf/rad
    want = k * 1.6878099 / u_per_de  # push (lbf) per knot: a faster trim needs trailing edge down
    assert met["speed_stability.force_gradient"].value == pytest.approx(want, rel=1e-9)
    assert met["speed_stability.force_gradient"].value > 0  # stable
    assert met["static_margin.stick_fixed"].value == pytest.approx(0.401 / 5.22, rel=1e-12)


def test_stick_free_neutral_point():
    ac, fc, met = _setup(HINGE)
    d = fc.aero
    r = (-0.12 / -0.35) * (1 - 0.4)
    want = -(d["Cm_alpha"] - d["Cm_de"] * r) / (d["CL_alpha"] - d["CL_de"] * r)
    assert met["static_margin.stick_free"].value == pytest.approx(want, rel=1e-12)
    assert met["static_margin.stick_free"].value < met["static_margin.stick_fixed"].value


def test_table_v_on_a_centre_stick_airplane(tmp_path):
    """MIL-F-8785C Table V with the computed n/alpha and n_L: the finding is evaluated."""
    ac, fc, met = _setup(FEEL)
    from workbench.catalogue.records import load_catalogue
    from workbench.results.document import results_document

    doc = results_document(ac, catalogue=load_catalogue())
    c = next(c for c in doc["conditions"] if c["id"] == "FC1-ND")
    f = next(f for f in c["findings"] if f["requirement"] == "MIL-F-8785C 3.2.2.2.1")
    fs, na = met["stick_force_per_g"].value, met["n_alpha"].value
    # Level 1 (centre stick): max(21/(n_L-1), 3) <= Fs/n <= max(min(240/(n/a), 28), 56/(n_L-1))
    lo, hi = max(21 / 6.33, 3.0), max(min(240 / na, 28.0), 56 / 6.33)
    assert f["status"] in ("pass", "fail")
    assert (f["level"] == 1) == (lo <= fs <= hi)
    assert f["limits"]["1"][0]["min"] == pytest.approx(lo) and f["limits"]["1"][0]["max"] == pytest.approx(hi)
