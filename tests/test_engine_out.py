"""Engine-out trim solved by hand, and the minimum control speed against its closed form."""

from __future__ import annotations

import math

import numpy as np
import pytest
from conftest import DB

from workbench.aircraft.atmosphere import isa
from workbench.aircraft.loader import parse_aircraft
from workbench.metrics.registry import compute_metrics
from workbench.modes.analysis import analyse_condition

KT = 1.6878099
TEXT = (DB / "cessna-310.yaml").read_text()


def _metrics(text: str, cid: str):
    ac = parse_aircraft(text, "c310.yaml")
    fc = ac.condition(cid)
    return ac, fc, compute_metrics(analyse_condition(ac, fc))


def _hand_trim(ac, fc, thrust_failed: float, y_failed: float, phi: float) -> np.ndarray:
    """Steady straight flight in stability axes, p = r = 0 (Roskam Pt I §4.x, Etkin §6.x):
        CY_b b + CY_da da + CY_dr dr + (W/(q S)) cos(theta0) phi = 0
        Cl_b b + Cl_da da + Cl_dr dr + sin(a0) N / (q S b) = 0
        Cn_b b + Cn_da da + Cn_dr dr + cos(a0) N / (q S b) = 0
    N = y_f T_f is the body-axis yawing moment of the lost thrust; in steady flight the
    inertias drop out."""
    d = fc.aero
    qS, b = fc.qbar * ac.S, ac.b
    N = y_failed * thrust_failed
    M = np.array(
        [
            [d["CY_beta"], d.get("CY_da", 0.0), d["CY_dr"]],
            [d["Cl_beta"], d["Cl_da"], d["Cl_dr"]],
            [d["Cn_beta"], d["Cn_da"], d["Cn_dr"]],
        ]
    )
    rhs = -np.array(
        [
            fc.weight / qS * math.cos(fc.alpha0 + fc.gamma0) * phi,
            math.sin(fc.alpha0) * N / (qS * b),
            math.cos(fc.alpha0) * N / (qS * b),
        ]
    )
    return np.degrees(np.linalg.solve(M, rhs))


@pytest.mark.parametrize("phi_deg,case", [(0.0, "phi0"), (5.0, "phi5")])
def test_trim_equals_the_hand_solution(phi_deg, case):
    ac, fc, met = _metrics(TEXT, "approach")
    # the left engine is critical (a tie, first listed); T = eta P / V
    T = 0.8 * 285 * 550 / fc.V
    beta, da, dr = _hand_trim(ac, fc, T, -5.83, math.radians(phi_deg))  # bank toward the live (right) engine
    assert met[f"engine_out.{case}.beta"].value == pytest.approx(beta, rel=1e-6)
    assert met[f"engine_out.{case}.delta_a"].value == pytest.approx(da, rel=1e-6)
    assert met[f"engine_out.{case}.delta_r"].value == pytest.approx(dr, rel=1e-6)


def _jet(text: str, thrust: float) -> str:
    out = text.replace(
        'power: {value: 285 hp, published: "Continental IO-520-MB, 285 BHP (Cessna 310R)"}, propeller_efficiency: {value: 0.8, estimated: "typical constant-speed propeller at low speed"}',
        f"thrust: {thrust} lbf",
    )
    out = out.replace(
        'power: {value: 285 hp, published: "Continental IO-520-MB, 285 BHP"}, propeller_efficiency: {value: 0.8, estimated: "typical constant-speed propeller at low speed"}',
        f"thrust: {thrust} lbf",
    )
    assert out.count(f"thrust: {thrust} lbf") == 2
    return out


def test_wings_level_rudder_vmc_closed_form():
    """Constant thrust, wings level: the trim scales as 1/V^2, so Vmc = V0 sqrt(|dr(V0)|/dr_max)."""
    ac, fc, met = _metrics(_jet(TEXT, 900.0), "approach")
    dr0 = abs(met["engine_out.phi0.delta_r"].value)
    v_tas = fc.V * math.sqrt(dr0 / 27.0)
    v_eas_kt = v_tas * math.sqrt(fc.rho / isa(0.0).rho) / KT
    assert met["engine_out.vmc_wings_level"].value == pytest.approx(v_eas_kt, rel=1e-9)


def test_banked_vmc_by_brute_force():
    """With 5 deg of bank toward the live engine the gravity term breaks the 1/V^2 scaling; the
    bisection must agree with a dense scan of the hand-solved trim."""
    text = _jet(TEXT, 900.0)
    ac, fc, met = _metrics(text, "approach")
    rho = fc.rho
    speeds = np.linspace(30, 200, 17001) * KT
    ok = []
    for V in speeds:
        q = 0.5 * rho * V * V
        fcv = type(fc)(**{**fc.__dict__, "V": V, "qbar": q})
        ok.append(abs(_hand_trim(ac, fcv, 900.0, -5.83, math.radians(5.0))[2]) <= 27.0)
    v_min = speeds[np.argmax(ok)]
    assert met["engine_out.vmc"].value == pytest.approx(v_min * math.sqrt(rho / isa(0.0).rho) / KT, abs=0.02)


def test_propeller_vmc_is_plausible_against_the_owners_manual():
    """aircraft-data-2.md 3.3: the published 81 KIAS lies between the wings-level and the 5 deg bank
    estimates (91.1 and 70.2 kt there); our model gives both sides of it."""
    _, _, met = _metrics(TEXT, "approach")
    assert met["engine_out.vmc"].value < 81 < met["engine_out.vmc_wings_level"].value
    assert met["engine_out.vmc_wings_level"].value == pytest.approx(91.1, rel=0.03)
    assert met["engine_out.vmc"].value == pytest.approx(70.2, rel=0.03)


def test_engine_out_needs_engines_and_says_so():
    from workbench.aircraft.loader import load_aircraft

    ac = load_aircraft(DB / "navion.yaml")
    met = compute_metrics(analyse_condition(ac, ac.condition("nominal")))
    assert "needs engines" in met["engine_out.vmc"].reason


def test_critical_engine_is_the_outboard_one():
    from workbench.aircraft.loader import load_aircraft

    ac = load_aircraft(DB / "boeing-747-100.yaml")
    ca = analyse_condition(ac, ac.condition("FC1"))
    cache: dict = {}
    compute_metrics(ca, cache)
    assert abs(cache["eo"]["engine"].y) == pytest.approx(69.0)


def test_sweep_points_trim_with_the_dead_engines_drag_by_hand():
    """The failed engine's drag factor k, independently of any workbench trim: at every
    point of a sweep (speed x altitude, each point its own trim alpha, dynamic pressure and
    propeller thrust eta P / V), the engine-out trims equal the hand-solved equations with the
    moment y T (1 + k), k = 0.3 (a (1 - k) or a dropped k would be 0.7 / 1.3 or 1 / 1.3 of it:
    the trim is linear in the moment, wings level)."""
    from types import SimpleNamespace

    from workbench.metrics.engine_out import engine_out_metrics
    from workbench.sweep.grid import make_grid, parse_vary, points, sweep_condition
    from workbench.sweep.models import lateral

    k = 0.3
    text = TEXT.replace("engine_out: {drag_yaw_factor: 0.0}", f"engine_out: {{drag_yaw_factor: {k}}}")
    assert text != TEXT
    ac = parse_aircraft(text, "c310.yaml")
    fc = sweep_condition(ac, "approach")
    grid = make_grid([parse_vary("speed=130ft/s:220ft/s:3"), parse_vary("altitude=0ft:8000ft:2")])
    P = points(ac, fc, grid, np.arange(grid.size), None)
    met = engine_out_metrics(fc, P, lateral(ac, P))
    for i in range(P.size):
        pt = SimpleNamespace(
            aero={name: float(v[i]) for name, v in P.aero.items()},
            qbar=float(P.qbar[i]), alpha0=float(P.alpha0[i]), gamma0=P.gamma0, weight=float(P.weight[i]),
        )
        T = 0.8 * 285 * 550 / P.V[i]  # the left engine is critical (a tie, first listed)
        for phi_deg, case in ((0.0, "phi0"), (5.0, "phi5")):
            beta, da, dr = _hand_trim(ac, pt, T * (1 + k), -5.83, math.radians(phi_deg))
            assert met[f"engine_out.{case}.beta"].value[i] == pytest.approx(beta, rel=1e-6)
            assert met[f"engine_out.{case}.delta_a"].value[i] == pytest.approx(da, rel=1e-6)
            assert met[f"engine_out.{case}.delta_r"].value[i] == pytest.approx(dr, rel=1e-6)
