"""Metrics against closed forms written out independently here."""

from __future__ import annotations

import dataclasses
import math

import numpy as np
import pytest
from conftest import DB
from scipy.linalg import null_space

from workbench.aircraft.loader import load_aircraft
from workbench.metrics.registry import compute_metrics
from workbench.modes.analysis import analyse_condition

G = 9.80665 / 0.3048
AC = load_aircraft(DB / "nt-33a.yaml")


def _metrics(cid: str, **aero):
    fc = AC.condition(cid)
    if aero:
        fc = dataclasses.replace(fc, aero={**fc.aero, **aero})
    ca = analyse_condition(AC, fc)
    return ca, compute_metrics(ca)


def test_n_alpha_closed_form_constant_speed():
    """MIL-F-8785C 6.2: steady normal acceleration per alpha for a pitch-control step at constant
    speed. With u = 0 and alpha_dot = q_dot = 0 in the stability-axis equations:
        q/alpha = -(Z_a - Z_de M_a/M_de) / (U + Z_q - Z_de M_q/M_de),  n/alpha = (U/g) q/alpha."""
    fc = AC.condition("FC1-ND")
    d = fc.aero
    m, U, qS, c, Iyy = fc.mass, fc.V, fc.qbar * AC.S, AC.cbar, fc.inertia.Iyy
    Za = -qS * (d["CL_alpha"] + d["CD"]) / m
    Zq = -qS * c * d["CL_q"] / (2 * m * U)
    Zde = -qS * d["CL_de"] / m
    Ma = qS * c * d["Cm_alpha"] / Iyy
    Mq = qS * c * c * d["Cm_q"] / (2 * Iyy * U)
    Mde = qS * c * d["Cm_de"] / Iyy
    q_over_a = -(Za - Zde * Ma / Mde) / (U + Zq - Zde * Mq / Mde)
    want = U / G * q_over_a
    _, met = _metrics("FC1-ND")
    assert met["n_alpha"].value == pytest.approx(want, rel=1e-9)
    assert met["n_alpha"].unit == "1/rad"
    sp_wn = met["short_period.wn"].value
    assert met["cap"].value == pytest.approx(sp_wn**2 / want, rel=1e-9)
    assert met["cap"].unit == "1/s^2"


def test_phi_beta_from_the_null_space():
    ca, met = _metrics("FC1")
    lat = ca.models["lateral"]
    dr = ca.mode("dutch_roll")
    v = null_space(lat.A - dr.eigenvalues[0] * np.eye(4), rcond=1e-9)[:, 0]
    want = abs(v[3] / v[0])
    assert met["dutch_roll.phi_beta"].value == pytest.approx(want, rel=1e-7)
    assert met["dutch_roll.zeta_wn"].value == pytest.approx(dr.zeta * dr.wn, rel=1e-12)


@pytest.mark.parametrize("cycles,zeta", [(7, 0.0523), (13, 0.0282)])
def test_cycles_to_tenth_matches_the_derived_23_181_thresholds(cycles, zeta):
    """requirements-reference.md C.1: 1/10 amplitude in N cycles <=> zeta/sqrt(1-zeta^2) = ln10/(2 pi N).
    N = 7 -> zeta 0.0523, N = 13 -> zeta 0.0282 (printed to 3 significant digits)."""
    exact = math.log(10) / (2 * math.pi * cycles)
    z = exact / math.sqrt(1 + exact**2)
    assert z == pytest.approx(zeta, abs=5e-5)
    # and the metric: the amplitude after N cycles of the NT-33A's Dutch roll is one tenth
    ca, met = _metrics("FC1")
    dr = ca.mode("dutch_roll")
    n = met["dutch_roll.cycles_to_tenth"].value
    sigma, wd = -dr.eigenvalues[0].real, dr.eigenvalues[0].imag
    assert math.exp(-sigma * n * 2 * math.pi / wd) == pytest.approx(0.1, rel=1e-9)


def test_convergent_times_to_double_are_infinite_not_missing():
    _, met = _metrics("FC1")
    m = met["spiral.time_to_double"]
    assert m.value is None and m.reason == "convergent" and m.available


def test_unavailable_metrics_name_the_reason():
    _, met = _metrics("FC1-ND", Cm_alpha=0.02)  # third oscillatory mode: no short period
    assert met["short_period.zeta"].value is None
    assert "third oscillatory" in met["short_period.zeta"].reason
    assert met["cap"].value is None and "short period" in met["cap"].reason
    assert "needs" in met["roll_performance.time_to_bank_30"].reason


def test_wsp_ttheta2():
    ca, met = _metrics("FC1")
    from workbench.dynamics.transfer import transfer_function

    z = max(-r.real for r in transfer_function(ca.models["longitudinal"], "elevator", "theta").zeros)
    assert met["sp_numerator.wsp_ttheta2"].value == pytest.approx(ca.mode("short_period").wn / z, rel=1e-12)


# ------------------------------------------ a short period split into two real roots


def _c310_cruise():
    ac = load_aircraft(DB / "cessna-310.yaml")
    return analyse_condition(ac, ac.condition("cruise"))


def test_cap_of_an_overdamped_short_period_is_the_equivalent_pair():
    """Cessna 310 cruise: the short period is two real roots (-11.7 and -1.54 1/s). Its
    equivalent second-order pair has omega^2 = l1 l2 (not the faster root squared), so
    CAP = l1 l2 / (n/alpha), with l1, l2 the two fastest roots of the longitudinal matrix
    and n/alpha the constant-speed steady state q/alpha times V/g (Cramer's rule here)."""
    ca = _c310_cruise()
    m = ca.models["longitudinal"]
    roots = sorted(np.linalg.eigvals(m.A), key=lambda e: -abs(e))[:2]
    assert all(abs(r.imag) < 1e-12 and r.real < 0 for r in roots)
    l1, l2 = (float(r.real) for r in roots)
    (a11, a12), (a21, a22) = m.A[1:3, 1:3]
    b1, b2 = m.B[1:3, 0]
    det = a11 * a22 - a12 * a21
    alpha_ss, q_ss = -(b1 * a22 - a12 * b2) / det, -(a11 * b2 - a21 * b1) / det
    n_alpha = m.V / 32.174049 * q_ss / alpha_ss
    got = compute_metrics(ca)
    assert got["n_alpha"].value == pytest.approx(n_alpha, rel=1e-7)  # g to 8 digits here
    assert got["cap"].value == pytest.approx(l1 * l2 / n_alpha, rel=1e-7)
    assert got["cap"].value < 0.2 * max(l1 * l1, l2 * l2) / n_alpha  # far from the faster root's
    zeta = -(l1 + l2) / (2 * math.sqrt(l1 * l2))
    assert got["short_period.zeta"].value == pytest.approx(zeta, rel=1e-9)
    assert zeta == pytest.approx(1.560, abs=5e-4)


def test_split_short_period_findings_say_zeta_is_the_equivalent_pairs():
    from workbench.catalogue.records import load_catalogue
    from workbench.results.document import condition_results

    res = condition_results(_c310_cruise(), load_catalogue())
    assert "equivalent pair" in res["metrics"]["short_period.zeta"]["note"]
    for rid in ("MIL-F-8785C 3.2.2.1.2", "MIL-F-8785C 3.2.2.1.1", "14 CFR 23.181(a) (workbench reading)"):
        f = next(f for f in res["findings"] if f["requirement"] == rid)
        assert "equivalent pair" in f["value_note"] and "-11.72" in f["value_note"], rid
    # Table IV, Category B (cruise): Level 1 is 0.30 <= zeta <= 2.00, so 1.56 is Level 1
    # within the overdamped maximum, margin (2.00 - 1.5604)/2.00 in the normalised form
    t4 = next(f for f in res["findings"] if f["requirement"] == "MIL-F-8785C 3.2.2.1.2")
    assert t4["level"] == 1
    assert t4["margin"] == pytest.approx((2.0 - t4["value"]) / 2.0, rel=1e-6)
    assert t4["margin_in_unit"] == pytest.approx(2.0 - t4["value"], rel=1e-6)


# ------------------------------------------ the array metrics on hand-built stacks
#
# Block-triangular models whose roots, steady states, eigenvectors and numerators are known in
# closed form: every modal metric over N systems against the value worked out by hand.

def _lon_stack(ks, F=((0.02, -1.0), (0.04, 0.0))):
    """States (u, alpha, q, theta). The short period is the (alpha, q) block
    [[-1, 1], [-4k, -2]] (s^2 + 3 s + 2 + 4k, not driven by u or theta); the (u, theta) block F
    carries the phugoid, driven by alpha and q. The elevator acts on q only (-2): at constant
    speed q = alpha in the steady state, so n/alpha = V/g = 2 with V = 2 g."""
    from workbench.dynamics.linear_model import LinearModel, StackedModel
    from workbench.units import G0

    models = []
    for k in ks:
        A = np.zeros((4, 4))
        A[1, 1:3], A[2, 1:3] = (-1.0, 1.0), (-4.0 * k, -2.0)
        A[0, 0], A[0, 3], A[3, 0], A[3, 3] = F[0][0], F[0][1], F[1][0], F[1][1]
        A[0, 1], A[3, 2] = -0.3, 0.1  # the phugoid block driven by the short period's states
        B = np.array([[0.0], [0.0], [-2.0], [0.0]])
        models.append(LinearModel("longitudinal", A, B, ("u", "alpha", "q", "theta"), ("elevator",), 2 * G0, 0.0,
                                  0.0, "hand"))
    return StackedModel.of(models)


def test_cap_over_arrays_closed_form_including_an_overdamped_short_period():
    """CAP = omega_sp^2 / (n/alpha) = (2 + 4k) / 2; k = -0.05 splits the short period into two
    real roots whose product 1.8 is the equivalent omega^2 (CAP 0.9)."""
    from workbench.metrics.registry import cap_of, n_alpha_of
    from workbench.modes.identification import identify_stack

    ks = (1.0, 2.0, 3.0, -0.05)
    lon = _lon_stack(ks)
    b = identify_stack(lon)
    assert list(b.form["short_period"]) == [1, 1, 1, 2]
    assert n_alpha_of(lon).value == pytest.approx([2.0] * 4, rel=1e-12)
    assert cap_of(lon, b).value == pytest.approx([(2 + 4 * k) / 2 for k in ks], rel=1e-12)
    assert b.zeta["short_period"][3] == pytest.approx(3 / (2 * math.sqrt(1.8)), rel=1e-12)


def test_phugoid_and_speed_divergence_times_to_double_closed_form():
    """Phugoid s^2 - 0.02 s + 0.04: sigma = 0.01, T2 = ln2/0.01, omega 0.2, zeta -0.05. A
    speed root +0.1 (F diagonal): the phugoid is two real roots of opposite sign (no omega_n)
    and the speed divergence doubles in ln2/0.1."""
    from workbench.metrics.registry import mode_time_to_double, mode_wn, speed_divergence_of
    from workbench.modes.identification import identify_stack

    b = identify_stack(_lon_stack((1.0,)))
    assert mode_time_to_double(b, "phugoid").value[0] == pytest.approx(math.log(2) / 0.01, rel=1e-9)
    assert b.wn["phugoid"][0] == pytest.approx(0.2, rel=1e-12)
    assert b.zeta["phugoid"][0] == pytest.approx(-0.05, rel=1e-9)
    assert speed_divergence_of(b).value[0] == np.inf  # no real divergent root
    b = identify_stack(_lon_stack((1.0,), F=((0.1, 0.0), (0.0, -0.5))))
    assert b.form["phugoid"][0] == 2 and np.isnan(mode_wn(b, "phugoid").value[0])
    assert speed_divergence_of(b).value[0] == pytest.approx(math.log(2) / 0.1, rel=1e-12)
    assert mode_time_to_double(b, "phugoid").value[0] == pytest.approx(math.log(2) / 0.1, rel=1e-12)


def _lat_stack(spirals):
    """States (beta, p, r, phi). Dutch roll: the (beta, r) block D = [[-0.1, -1], [2, -0.2]]
    (s^2 + 0.3 s + 2.02); roll: p_dot = -4 beta - 2 p + 0.5 r + 5 da (root -2); spiral: phi_dot
    = p + s phi (root s). The rudder (0.3) acts on r. phi/da's numerator, worked out from the
    triangular structure: 5 s^2 + 1.65 s + 11.315."""
    from workbench.dynamics.linear_model import LinearModel, StackedModel

    models = []
    for s in spirals:
        A = np.array([[-0.1, 0.0, -1.0, 0.0], [-4.0, -2.0, 0.5, 0.0], [2.0, 0.0, -0.2, 0.0], [0.0, 1.0, 0.0, s]])
        B = np.array([[0.0, 0.0], [5.0, 0.0], [0.3, 0.3], [0.0, 0.0]])
        models.append(LinearModel("lateral", A, B, ("beta", "p", "r", "phi"), ("aileron", "rudder"), 300.0, 0.0,
                                  0.0, "hand"))
    return StackedModel.of(models)


def test_lateral_array_metrics_closed_form():
    from workbench.metrics.registry import (
        cycles_to_tenth_of,
        mode_time_to_double,
        mode_zeta_wn,
        phi_beta_of,
        roll_tau_of,
        wphi_wd_of,
    )
    from workbench.modes.identification import identify_stack

    lat = _lat_stack((0.05, -0.01))
    b = identify_stack(lat)
    assert mode_zeta_wn(b, "dutch_roll").value == pytest.approx([0.15, 0.15], rel=1e-12)
    assert roll_tau_of(b).value == pytest.approx([0.5, 0.5], rel=1e-12)
    t2 = mode_time_to_double(b, "spiral").value
    assert t2[0] == pytest.approx(math.log(2) / 0.05, rel=1e-12) and t2[1] == np.inf
    # phi/beta of the Dutch-roll eigenvector: (beta, r) from D, then p and phi from their rows
    for k, s in enumerate((0.05, -0.01)):
        lam = complex(-0.15, math.sqrt(2.02 - 0.15**2))
        v_beta, v_r = 1.0, -(lam + 0.1)  # first row of (D - lam I) v = 0
        v_p = (-4.0 * v_beta + 0.5 * v_r) / (lam + 2.0)
        v_phi = v_p / (lam - s)
        assert phi_beta_of(lat, b).value[k] == pytest.approx(abs(v_phi / v_beta), rel=1e-9)
    z = 0.15 / math.sqrt(2.02)
    assert cycles_to_tenth_of(b).value == pytest.approx(
        [math.log(10) / (2 * math.pi) * math.sqrt(1 - z * z) / z] * 2, rel=1e-12
    )
    assert wphi_wd_of(lat, b).value == pytest.approx([math.sqrt(11.315 / 5 / 2.02)] * 2, rel=1e-9)
    # an aileron acting on p alone does not excite the Dutch roll: the zeros cancel its poles
    # (numerator 5 (s^2 + 0.3 s + 2.02)), omega_phi/omega_d = 1
    pure = dataclasses.replace(lat, B=lat.B * np.array([0.0, 1.0, 0.0, 0.0])[None, :, None])
    assert wphi_wd_of(pure, b).value == pytest.approx([1.0, 1.0], rel=1e-9)
    # and with no aileron at all there are no zeros: not available, with its reason
    none = dataclasses.replace(lat, B=lat.B * 0.0)
    w = wphi_wd_of(none, b)
    assert np.isnan(w.value).all() and (w.why > 0).all()


def test_wsp_ttheta2_over_arrays_closed_form():
    """theta/de of the hand model: theta_dot = 0.04 u + 0.1 q with u driven by alpha and theta;
    checked against the zeros of the numerator sampled from C (sI - A)^-1 B det(sI - A)."""
    from workbench.metrics.registry import wsp_ttheta2_of
    from workbench.modes.identification import identify_stack

    lon = _lon_stack((1.0, 2.0))
    b = identify_stack(lon)
    got = wsp_ttheta2_of(lon, b).value
    for k in range(2):
        A, B = lon.A[k], lon.B[k, :, 0]
        s = np.linspace(-3, 3, 9) + 0.5j
        num = [np.linalg.det(x * np.eye(4) - A) * np.linalg.solve(x * np.eye(4) - A, B)[3] for x in s]
        coef = np.polyfit(s, num, 3)
        coef = coef[np.argmax(np.abs(coef) > 1e-9 * np.abs(coef).max()) :]  # the fit's ~1e-17 s^3: none
        assert len(coef) == 3  # -0.2 s^2 - 0.196 s + 0.028 (zeros -1.107 and +0.127)
        zeros = np.roots(coef.real)
        fast = max(-z.real for z in zeros if abs(z.imag) < 1e-6 and z.real < 0)
        assert got[k] == pytest.approx(b.wn["short_period"][k] / fast, rel=1e-7)
