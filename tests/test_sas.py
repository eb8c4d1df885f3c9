"""Augmentation loops: the textbook's worked examples (Roskam Part II, seed-methods.md VC-xx)
and the augmented aircraft against independent python-control computations.

Tolerances: half a unit in the last printed digit for numbers the book computes and prints
(tests/printed.py), the book's own tolerance where it reads a value off a figure (seed-methods.md
section 2: GM +-1 dB, zeta +-0.03), stated at each assertion.
"""

from __future__ import annotations

import json
import math

import control
import numpy as np
import pytest
from conftest import DB, YAW_DAMPER_CHECK

from workbench.aircraft.loader import load_aircraft, parse_aircraft
from workbench.catalogue.records import load_catalogue
from workbench.cli import main
from workbench.dynamics.sas import (
    Loop,
    asymptotes,
    close,
    closed_loop_roots,
    departure_angle,
    element_tf,
    error_constants,
    gain_at,
    jury_stable,
    pade_tf,
    tf_margins,
)
from workbench.errors import InputError
from workbench.modes.analysis import analyse_condition
from workbench.results.gain_study import gain_study

S = control.tf("s")


def _poly(tf: control.TransferFunction) -> tuple[list[float], list[float]]:
    return [float(x) for x in tf.num[0][0]], [float(x) for x in tf.den[0][0]]


def _pairs(roots: np.ndarray) -> list[tuple[float, float]]:
    """(wn, zeta) of the complex roots with positive imaginary part, fastest last."""
    return sorted((abs(r), -r.real / abs(r)) for r in roots if r.imag > 1e-9)


# --------------------------------------------------------------------- VC-14 / VC-17


VC14 = ([1.0, 4.0], [1.0, 6.0, 33.0, 50.0, 0.0])  # K(s+4)/(s(s+2)(s^2+4s+25))


def test_vc14_departure_angle_centroid_and_asymptotes():
    # book: theta = 66.5 - 90 - 90 - 113.5 - 180 = -47 deg at P = -2 + j4.58 (printed to 1 deg)
    assert departure_angle(*VC14, complex(-2, 4.58)) == pytest.approx(-47, abs=0.5)
    centroid, angles = asymptotes(*VC14)
    assert centroid == pytest.approx(-0.67, abs=0.005)  # Fig 9.17 marks -0.67
    assert angles == pytest.approx([60, 180, 300])


def test_vc14_vc17_critical_gain_and_gain_margin():
    m = tf_margins(*VC14)
    assert m["critical_gain"] == pytest.approx(66, abs=0.5)  # "unstable for K > 66"
    assert m["gain_margin_db"] == pytest.approx(36.4, abs=0.05)  # VC-17: GM = 36.4 dB
    assert m["phase_crossover"] == pytest.approx(4.398, abs=0.01)  # [CHK] 4.398 rad/s
    # at the critical gain the locus sits on the imaginary axis: the magnitude condition agrees
    assert gain_at(*VC14, complex(0, m["phase_crossover"])) == pytest.approx(m["critical_gain"], rel=1e-6)
    below = closed_loop_roots(*VC14, 0.99 * m["critical_gain"])
    above = closed_loop_roots(*VC14, 1.01 * m["critical_gain"])
    assert max(below.real) < 0 < max(above.real)


# --------------------------------------------------------------------- VC-15 / VC-16


VC15 = ([1.0, 8.0], list(np.poly([0, -3, -6, -12])))


def test_vc15_vc16_gain_margin_from_the_bode_plot():
    m = tf_margins(*VC15)
    # the book reads GM = 50 dB off Fig 9.19 (+-1 dB) and K = invlog10(50/20) = 316.2
    assert m["gain_margin_db"] == pytest.approx(50, abs=1.0)
    assert 316.2 * 10 ** (-1 / 20) <= m["critical_gain"] <= 316.2 * 10 ** (1 / 20)
    assert m["critical_gain"] == pytest.approx(321.0, abs=0.05)  # [CHK] exact Routh value
    centroid, _ = asymptotes(*VC15)
    assert centroid == pytest.approx(-4.33, abs=0.005)


# --------------------------------------------------------------------------- VC-18


def test_vc18_gain_interval_for_error_and_margin():
    num, den = [1.0], list(np.poly([-1, -3, -7]))
    ec = error_constants(num, den)
    assert ec["type"] == 0 and ec["K_P"] == pytest.approx(1 / 21)  # K_P = K/(1*3*7) = 0.048 K
    k_low = (1 / 0.5 - 1) / ec["K_P"]  # e_ss = 1/(1 + K_P K) < 0.5
    assert k_low == pytest.approx(21, abs=0.5)  # book: K > 21
    m = tf_margins(num, den)
    assert m["gain_margin_db"] == pytest.approx(50, abs=1.0)  # read off Fig 9.41 (+-1 dB)
    k_high = m["critical_gain"] / 10 ** (10 / 20)  # GM >= 10 dB
    assert 100 * 10 ** (-1 / 20) <= k_high <= 100 * 10 ** (1 / 20)  # book: K <= 100
    assert k_low < k_high


# ------------------------------------------------------------------- VC-21 / VC-22

AIRPLANE_F = -(1841.3 * S + 1540.3) / (189.3 * S * (S**2 + 3.911 * S + 7.463))  # VC-03
AIRPLANE_J = -(1072.8 * S + 380.6) / (871.5 * S * (S**2 + 0.936 * S + 1.78))  # VC-04


def _attitude_hold(plant, servo: float, k_theta: float):
    """The book's loop: delta_e = K_theta (theta_ref - theta) through the servo, i.e. the
    contract's gain = -K_theta (sas.py); closed with the product's loop elements."""
    loop = Loop(name="pitch attitude hold", input="theta", surface="elevator", gain=-k_theta, actuator=servo)
    act = control.tf([loop.actuator], [1, loop.actuator])
    L = -loop.gain * element_tf(loop) * act * plant  # negative-feedback form for the margins
    return _poly(L)


@pytest.mark.parametrize(
    "plant,servo,gm_book,k_book,zeta_book",
    [
        # Fig 11.24/11.25: GM ~ 13.1 dB, unstable at -4.5 deg/deg; zeta 0.43 read off the locus
        (AIRPLANE_F, 10.0, 13.1, -4.5, 0.43),
        # Fig 11.27/11.28: GM ~ 21 dB, unstable at -11.2 deg/deg; zeta 0.26 at -0.5
        (AIRPLANE_J, 20.0, 21.0, -11.2, 0.26),
    ],
    ids=["VC-21 Airplane F", "VC-22 Airplane J"],
)
def test_pitch_attitude_hold(plant, servo, gm_book, k_book, zeta_book):
    num, den = _attitude_hold(plant, servo, -1.0)  # margins at |K_theta| = 1, as the book draws them
    m = tf_margins(num, den)
    assert m["gain_margin_db"] == pytest.approx(gm_book, abs=1.0)  # read off a Bode figure: +-1 dB
    # the critical gain is the book's 10^(GM/20): the same +-1 dB
    assert abs(k_book) * 10 ** (-1 / 20) <= m["critical_gain"] <= abs(k_book) * 10 ** (1 / 20)
    roots = closed_loop_roots(num, den, 0.5)  # K_theta = -0.5 deg/deg
    wn, zeta = _pairs(roots)[-1]
    if zeta_book == 0.43:
        # Airplane F: NOT reproduced within the figure tolerance. At exactly -0.5 deg/deg the
        # book's printed plant and servo give zeta = 0.464 (seed-methods [CHK]: 0.46), 0.034
        # above the 0.43 the book reads off Fig 11.25 (tolerance 0.03). The book calls the gain
        # "approximately -0.5"; zeta = 0.43 is reached at -0.592. No modelling error was found
        # (same loop as the GM and K_crit above, which agree); recorded here and in the README.
        assert zeta == pytest.approx(0.46, abs=0.005)  # [CHK], printed to two digits
        assert abs(zeta - zeta_book) == pytest.approx(0.034, abs=0.001)  # the discrepancy, documented
        assert _gain_for_zeta(num, den, 0.43) == pytest.approx(0.592, abs=0.001)
        assert zeta > 0.35  # "still respectable": above the 0.35 of Part I 6.3.4
    else:
        assert zeta == pytest.approx(zeta_book, abs=0.03)  # read off Fig 11.28
        assert zeta < 0.35  # "unacceptable"


@pytest.mark.parametrize("k_rate,wn_chk,zeta_chk", [(-1.0, 1.54, 0.74), (-1.5, 1.65, 0.93)])
def test_pitch_rate_inner_loop_of_airplane_j(k_rate, wn_chk, zeta_chk):
    """VC-23 inner loop: q/delta_e = s * theta/delta_e (VC-04) with the 20/(s + 20) servo,
    K_theta_dot = -1.0 and -1.5 deg/deg/s "move the short period poles toward much higher
    damping ratios"; seed-methods [CHK] values, printed to two or three digits: +-half a unit."""
    num, den = _attitude_hold(AIRPLANE_J * S, 20.0, -1.0)  # the q loop through the product's elements
    wn, zeta = _pairs(closed_loop_roots(num, den, -k_rate))[-1]
    assert wn == pytest.approx(wn_chk, abs=0.005)
    assert zeta == pytest.approx(zeta_chk, abs=0.005)
    _open_wn, open_zeta = _pairs(np.roots(den))[-1]
    assert zeta > open_zeta  # "toward much higher damping ratios"


def _gain_for_zeta(num, den, target: float) -> float:
    lo, hi = 0.1, 3.0
    for _ in range(60):
        mid = 0.5 * (lo + hi)
        z = _pairs(closed_loop_roots(num, den, mid))[-1][1]
        lo, hi = (mid, hi) if z > target else (lo, mid)
    return 0.5 * (lo + hi)


# --------------------------------------------------------------------------- VC-05


def _autothrottle(engine: float, sensor: float):
    u_dT = (0.0033 / 228.5) * (S - 0.11) * (S**2 + 1.015 * S + 0.599) / ((S**2 + 0.951 * S + 0.594) * (S**2 - 0.0005 * S + 0.0281))
    return _poly((20 / (S + 20)) * (234858 * engine / (S + engine)) * u_dT * (sensor / (S + sensor)))


def test_vc05_autothrottle_airplane_j():
    num, den = _autothrottle(0.2, 1.0)
    roots = closed_loop_roots(num, den, 0.02)  # Ku = 0.02 rad/(ft/s): "this system works well"
    assert max(roots.real) < 0
    (wn_ph, z_ph), (wn_sp, z_sp) = _pairs(roots)
    # [CHK] phugoid zeta -0.0015 -> about 0.17 (computed here from the factored TF: 0.179),
    # short period almost unchanged (0.769, 0.618)
    assert z_ph == pytest.approx(0.179, abs=0.0005) and wn_ph == pytest.approx(0.187, abs=0.0005)
    assert wn_sp == pytest.approx(0.769, abs=0.0005) and z_sp == pytest.approx(0.618, abs=0.0005)
    m = tf_margins([0.02 * x for x in num], den)
    # "the gain margin is certainly sufficient": a real root crosses the origin (negative dc
    # gain of u/dT, zero at +0.11) at Ku = 0.0747 from the factored TF (seed-methods [CHK] 0.081
    # uses the polynomial form, whose constant -0.0002 is rounded to one digit), 11.4 dB up
    assert m["phase_crossover"] == 0.0
    assert m["gain_margin_db"] == pytest.approx(11.44, abs=0.005)
    dc = np.polyval(num, 0) / np.polyval(den, 0)
    assert m["critical_gain"] * 0.02 == pytest.approx(-1 / dc, rel=1e-6)
    # a 10 s engine and a 5 s sensor: "no longer has acceptable closed loop characteristics"
    slow = _pairs(closed_loop_roots(*_autothrottle(0.1, 0.2), 0.02))[0]
    assert slow[1] < 0.05  # [CHK] phugoid zeta ~ 0.02


# --------------------------------------------------------------------------- VC-20

BUSINESS_JET = control.tf([-11930, -7652, -78.52], [676, 1359, 5440, 57.44, 45.89])  # VC-02


def _pilot(**elements) -> tuple[float, float]:
    """Closed-loop short period with the pilot K_p = -0.10 (contract gain 0.10). The book's
    lead (0.1 s + 1) has no lag beside it: it is applied to the plant here (an aircraft-file
    loop needs the pilot's neuromuscular lag for a proper H(s))."""
    lead = elements.pop("lead", None)
    pilot = Loop(name="pilot", input="theta", surface="elevator", gain=0.10, **elements)
    h = element_tf(pilot) * (control.tf([0.1, 1.0], [1.0]) if lead else 1)
    num, den = _poly(-pilot.gain * h * BUSINESS_JET)
    return _pairs(closed_loop_roots(num, den, 1.0))[-1]


def test_vc20_pilot_with_pade_delay():
    assert _poly(pade_tf(0.1, 1)) == _poly(-(S - 20) / (S + 20))  # eqn 10.17, exactly
    wn, zeta = _pilot()
    # Fig 10.9, OCR-damaged "K_p = -0.10, w = 2.95 ?, zeta = 0.32 ?": seed-methods allows +-5 % on w
    # and +-0.03 on zeta; [CHK] 3.09, 0.305
    assert wn == pytest.approx(2.95, rel=0.05) and zeta == pytest.approx(0.32, abs=0.03)
    assert (round(wn, 2), round(zeta, 3)) == (3.09, 0.305)
    wn_d, zeta_d = _pilot(delay="0.1 s")
    assert zeta_d < zeta  # "the closed loop damping ratio ... begins to deteriorate"
    assert round(zeta_d, 3) == 0.277  # [CHK] 0.277
    wn_l, zeta_l = _pilot(delay="0.1 s", lead="0.1 s")
    assert zeta_l > zeta_d  # the lead (0.1 s + 1) improves the damping (Fig 10.11)
    assert round(zeta_l, 3) == 0.305  # [CHK] back to the no-delay value


def test_pade_second_order():
    num, den = _poly(pade_tf(0.1, 2))
    tau = 0.1
    assert np.allclose(np.array(num) / num[0], np.array([tau**2 / 12, -tau / 2, 1]) / (tau**2 / 12))
    assert np.allclose(np.array(den) / den[0], np.array([tau**2 / 12, tau / 2, 1]) / (tau**2 / 12))


# --------------------------------------------------------------------------- VC-31


def _roll_char(K: float, T: float) -> list[float]:
    """Closed-loop characteristic polynomial of K * 60/(s(s+10)) sampled (impulse-sampled, as
    the book's eqn 12.151), computed here from the partial fractions of the plant."""
    e = math.exp(-10 * T)
    # 60/(s(s+10)) = 6/s - 6/(s+10): Z = 6 z/(z-1) - 6 z/(z-e) = 6 (1-e) z / ((z-1)(z-e))
    den = np.poly([1.0, e])
    num = np.array([0.0, 6 * (1 - e), 0.0])
    return list(den + K * num)


@pytest.mark.parametrize("T,k_chk", [(0.01, 6.67), (0.02, 3.34), (0.05, 1.36), (0.10, 0.721), (0.15, 0.525), (0.20, 0.438)])
def test_vc31_jury_boundary_of_the_sampled_roll_loop(T, k_chk):
    e = math.exp(-10 * T)
    book = (1 + e) / (3 * (1 - e))  # F(-1) > 0 (eqn 12.154)
    # the char. polynomial rebuilt from the plant is the book's eqn 12.152
    assert np.allclose(_roll_char(2.0, T), [1, -e - 1 + 6 * 2.0 * (1 - e), e])
    lo, hi = 0.0, 20.0
    for _ in range(60):
        mid = 0.5 * (lo + hi)
        lo, hi = (mid, hi) if jury_stable(_roll_char(mid, T)) else (lo, mid)
    assert lo == pytest.approx(book, rel=1e-9)
    assert lo == pytest.approx(k_chk, abs=0.5 * 10 ** -(len(f"{k_chk}".split(".")[1])))
    # Jury agrees with the roots
    for K in (0.9 * book, 1.1 * book):
        assert jury_stable(_roll_char(K, T)) == (max(abs(np.roots(_roll_char(K, T)))) < 1)


@pytest.mark.parametrize("T,k_chk", [(0.01, 6.67), (0.02, 3.34), (0.05, 1.36), (0.10, 0.721), (0.15, 0.525), (0.20, 0.438)])
def test_vc32_w_plane_routh_of_the_sampled_roll_loop(T, k_chk):
    """VC-32: z = (1 + T w'/2)/(1 - T w'/2) (eqn 12.155) takes z^2 + Bz + C to eqn 12.158,
    w'^2 (1 - B + C) T^2/4 + w' (1 - C) T + (1 + B + C); Routh (12.159) on it is Jury on the
    z polynomial, 1 - C > 0 always, 1 + B + C = F(1), and the critical 1 - B + C > 0 is
    F(-1) > 0: the same K_max as VC-31."""
    from workbench.dynamics.digital import routh_stable, w_plane_polynomial

    e = math.exp(-10 * T)
    for K in (0.3, 2.0, 8.0):
        _, B, C = _roll_char(K, T)
        book = [(1 - B + C) * T**2 / 4, (1 - C) * T, 1 + B + C]
        assert np.allclose(w_plane_polynomial(_roll_char(K, T), T), book, rtol=1e-12, atol=1e-15)
        assert 1 - C > 0 and (1 + B + C) == pytest.approx(6 * K * (1 - e), rel=1e-12)
        assert (1 - B + C) == pytest.approx(2 + 2 * e - 6 * K * (1 - e), rel=1e-9, abs=1e-12)  # F(-1)
        assert routh_stable(w_plane_polynomial(_roll_char(K, T), T)) == jury_stable(_roll_char(K, T))
    lo, hi = 0.0, 20.0
    for _ in range(60):
        mid = 0.5 * (lo + hi)
        lo, hi = (mid, hi) if routh_stable(w_plane_polynomial(_roll_char(mid, T), T)) else (lo, mid)
    assert lo == pytest.approx((1 + e) / (3 * (1 - e)), rel=1e-9)
    assert lo == pytest.approx(k_chk, abs=0.5 * 10 ** -(len(f"{k_chk}".split(".")[1])))


def test_routh_matches_roots_on_random_polynomials():
    from workbench.dynamics.digital import routh_stable

    rng = np.random.default_rng(11)
    for _ in range(300):
        p = [1.0, *rng.uniform(0.0, 4.0, size=int(rng.integers(1, 6)))]
        assert routh_stable(p) == (max(np.roots(p).real) < 0)


def test_jury_matches_roots_on_random_polynomials():
    rng = np.random.default_rng(7)
    for _ in range(300):
        p = [1.0, *rng.uniform(-1.5, 1.5, size=int(rng.integers(1, 5)))]
        assert jury_stable(p) == (max(abs(np.roots(p))) < 1)


# ------------------------------------------------------------ a yaw damper on the 747

YD = """
sas:
  - name: yaw damper
    input: r
    surface: rudder
    gain: 1.2
    washout: 3 s
    actuator: 10 1/s
"""


def _747_with(block: str):
    text = (DB / "boeing-747-100.yaml").read_text() + block
    return parse_aircraft(text, "747-yd.yaml")


def _independent_closed_loop(ca, K: float) -> np.ndarray:
    """Closed-loop roots by control.feedback: rudder actuator, airframe r_body/delta_r,
    washout, positive feedback delta_r = K * washout * r_body."""
    m = ca.bare_models["lateral"]
    a = m.alpha0
    C = np.array([[0.0, math.sin(a), math.cos(a), 0.0]])  # body-axis yaw rate
    plant = control.ss(m.A, m.B[:, [1]], C, [[0.0]]) * control.tf([10.0], [1.0, 10.0])
    washout = control.tf([3.0, 0.0], [3.0, 1.0])
    return np.asarray(control.poles(control.feedback(plant, K * washout, sign=+1)))


@pytest.mark.parametrize("cid", ["FC2", "FC5"])
def test_747_yaw_damper_against_control_feedback(cid):
    ac = _747_with(YD)
    ca = analyse_condition(ac, ac.condition(cid))
    want = np.sort_complex(_independent_closed_loop(ca, 1.2))
    got = np.sort_complex(np.linalg.eigvals(ca.models["lateral"].A))
    assert np.allclose(got, want, atol=1e-8)
    dr = ca.modes["lateral"].modes["dutch_roll"]
    bare = ca.bare_modes["lateral"].modes["dutch_roll"]
    # the Dutch roll is the closed-loop pair that continues the bare one
    pair = min((r for r in want if r.imag > 0), key=lambda r: abs(r - bare.eigenvalues[0]))
    assert dr.eigenvalues[0] == pytest.approx(pair, abs=1e-9)
    assert dr.zeta > 2 * bare.zeta
    assert {"roll", "spiral"} <= set(ca.modes["lateral"].modes)  # the washout root did not take a name


def test_747_level1_gain_bound_against_a_brute_force_sweep():
    """The bisected bound against a plain scan graded finding by finding (the catalogue's
    Table VI formula depends on |phi/beta| and wn, so each gain is graded in full)."""
    from workbench.catalogue.context import condition_context as context
    from workbench.catalogue.grading import evaluate_record, record_metrics
    from workbench.metrics.registry import compute_metrics

    ac = _747_with(YD)
    fc = ac.condition("FC2")
    cat = load_catalogue()
    rec = cat.record("MIL-F-8785C 3.3.1.1")
    study = gain_study(ac, fc, "yaw damper", rec, cat, (0.0, 3.0))
    k1 = study["level1_min_gain"]["value"]

    def level(K: float) -> int | None:
        ca = analyse_condition(ac, fc, {"yaw damper": float(K)})
        return evaluate_record(rec, "levels", context(ca, compute_metrics(ca, {}, record_metrics(rec))))["level"]

    coarse = next(K for K in np.arange(0.0, 1.5, 0.005) if level(K) == 1)
    brute = next(K for K in np.arange(coarse - 0.005, coarse + 0.0005, 0.0002) if level(K) == 1)
    assert k1 == pytest.approx(brute, rel=0.01)  # to 1 % as asked; the bisection goes to 0.1 %
    assert abs(k1 - brute) <= 0.001 * brute + 0.0002
    assert level(0.99 * k1) != 1 and level(k1) == 1


# --------------------------------------------------------------- loops and the file


def test_loop_units_and_sign_errors():
    lp = Loop(name="yd", input="r", surface="rudder", gain="0.5 deg/(deg/s)", actuator="20 1/s", washout="2000 ms")
    assert lp.gain == pytest.approx(0.5) and lp.actuator == 20 and lp.washout == 2.0
    assert Loop(name="q", input="u", surface="elevator", gain="0.01 deg/(ft/s)").gain == pytest.approx(math.radians(0.01))
    with pytest.raises(ValueError, match="one axis"):
        Loop(name="x", input="r", surface="elevator", gain=1)
    with pytest.raises(ValueError, match="gain"):
        Loop(name="x", input="r", surface="rudder", gain="1 ft")
    with pytest.raises(ValueError, match="proper"):
        Loop(name="pilot", input="theta", surface="elevator", gain=0.1, lead="0.1 s")


def test_file_errors_name_the_key():
    bad = YD.replace("surface: rudder", "surface: rudder\n    washout_time: 3 s")
    with pytest.raises(InputError, match=r"key 'sas.0.washout_time': unknown key"):
        _747_with(bad)
    with pytest.raises(InputError, match="duplicate sas loop name"):
        _747_with(YD + YD.replace("sas:\n", ""))


def test_condition_sas_replaces_the_aircraft_one():
    ac = _747_with(YD)
    assert all(c.sas and c.sas[0].gain == 1.2 for c in ac.conditions)


def test_digital_loop_z_plane_and_equivalent_model():
    ac = _747_with(YD.replace("actuator: 10 1/s", "actuator: 10 1/s\n    sample_period: 0.1 s"))
    ca = analyse_condition(ac, ac.condition("FC2"))
    aug = ca.augmented["lateral"]
    z = np.sort_complex(np.array(aug.z_eigenvalues))
    # the equivalent continuous model's roots are ln z / T
    s = np.sort_complex(np.linalg.eigvals(ca.models["lateral"].A))
    assert np.allclose(np.sort_complex(np.exp(s * 0.1)), z, atol=1e-9)
    analog = analyse_condition(_747_with(YD), _747_with(YD).condition("FC2"))
    dr_d = ca.modes["lateral"].modes["dutch_roll"]
    dr_a = analog.modes["lateral"].modes["dutch_roll"]
    assert dr_d.zeta == pytest.approx(dr_a.zeta, abs=0.02)  # 10 Hz sampling of a 0.7 rad/s mode


@YAW_DAMPER_CHECK
def test_results_carry_bare_modes_and_the_loop_study(yaw_damper_check):
    c = json.loads(yaw_damper_check.read_text())["conditions"][0]
    assert set(c["bare_modes"]) >= {"dutch_roll", "roll", "spiral"}
    assert set(c["modes"]) >= {"dutch_roll", "roll", "spiral"}
    f = next(f for f in c["findings"] if f["requirement"] == "MIL-F-8785C 3.3.1.1")
    b = next(f for f in c["bare_findings"] if f["requirement"] == "MIL-F-8785C 3.3.1.1")
    assert (b["status"], f["status"], f["level"]) == ("fail", "pass", 1)
    loop = c["sas"][0]
    assert loop["gain"]["unit"] == "rad/(rad/s)" and loop["margins"]["phase_margin"]["unit"] == "deg"
    lo, hi = loop["study"]["ranges"]["1"][0]
    assert lo < loop["gain"]["value"] < hi


def test_gain_command_is_deterministic_and_fails_cleanly(tmp_path, capsys):
    args = ["gain", str(DB / "boeing-747-yaw-damper.yaml"), "-c", "cruise-40kft", "--loop", "yaw damper",
            "-r", "MIL-F-8785C 3.3.1.1", "--range", "0:3"]
    a, b = tmp_path / "a.json", tmp_path / "b.json"
    assert main([*args, "--json", str(a)]) == 0
    assert main([*args, "--json", str(b)]) == 0
    assert a.read_bytes() == b.read_bytes()
    doc = json.loads(a.read_text())
    assert set(doc["ranges"]) == {"1", "2", "3"} and doc["level1_min_gain"]["unit"] == "rad/(rad/s)"
    capsys.readouterr()
    bad = tmp_path / "bad.json"
    assert main([*args[:6], "--loop", "yaw dampr", "-r", "MIL-F-8785C 3.3.1.1", "--json", str(bad)]) == 2
    err = capsys.readouterr().err
    assert "boeing-747-yaw-damper.yaml" in err and "cruise-40kft" in err and "'sas'" in err
    assert err.count("\n") == 1 and "Traceback" not in err and not bad.exists()
    assert main([*args[:-1], "3:1", "--json", str(bad)]) == 2 and not bad.exists()


def _roll_model():
    """VC-31's plant as a lateral model: p_dot = L_p p + L_da da, phi_dot = p (beta, r decoupled)."""
    from workbench.dynamics.linear_model import LAT_STATES, LinearModel

    A = np.diag([-1.0, -10.0, -1.0, 0.0])
    A[3, 1] = 1.0
    B = np.zeros((4, 2))
    B[1, 0] = 60.0
    return LinearModel("lateral", A, B, LAT_STATES, ("aileron", "rudder"), 100.0, 0.0, 0.0, "test")


@pytest.mark.parametrize("K", [0.5, 2.0])
def test_critical_sample_period_of_the_roll_loop(K):
    from workbench.dynamics.sas import critical_sample_period

    loop = Loop(name="bank hold", input="phi", surface="aileron", gain=-K)  # delta_a = -K phi
    t_crit = critical_sample_period(_roll_model(), [loop])

    def unstable(T: float) -> bool:  # independent: control.c2d of K*60/(s(s+10)) and feedback
        g = control.c2d(control.tf([60.0 * K], [1.0, 10.0, 0.0]), T, method="zoh")
        return max(abs(control.poles(control.feedback(g, 1)))) >= 1

    lo, hi = 1e-3, 2.0
    for _ in range(50):
        mid = 0.5 * (lo + hi)
        lo, hi = (lo, mid) if unstable(mid) else (mid, hi)
    assert t_crit == pytest.approx(hi, rel=2e-3)  # the product bisects to 0.1 %
    # the analog loop is stable at any gain (n - m = 2); sampling makes it unstable
    aug = close(_roll_model(), [loop])
    assert max(np.linalg.eigvals(aug.model.A).real) < 0


PILOT = """
sas:
  - name: pilot
    input: theta
    surface: elevator
    gain: 0.5            # K_p = -0.5 deg/deg in the textbook's sign
    delay: 0.2 s
    lead: 0.3 s
    lag: 0.1 s           # the neuromuscular lag T_N
"""


def test_pilot_closing_the_pitch_attitude_loop_of_the_nt33a():
    ac = parse_aircraft((DB / "nt-33a.yaml").read_text() + PILOT, "nt-33a-pilot.yaml")
    ca = analyse_condition(ac, ac.condition("FC1"))
    m = ca.bare_models["longitudinal"]
    plant = control.ss(m.A, m.B, np.eye(4)[[3]], [[0.0]])  # theta / elevator
    pilot = 0.5 * control.tf([0.3, 1.0], [0.1, 1.0]) * pade_tf(0.2, 1)
    want = np.sort_complex(np.asarray(control.poles(control.feedback(plant, pilot, sign=+1))))
    got = np.sort_complex(np.linalg.eigvals(ca.models["longitudinal"].A))
    assert np.allclose(got, want, atol=1e-8)
    sp, sp0 = ca.modes["longitudinal"].modes["short_period"], ca.bare_modes["longitudinal"].modes["short_period"]
    assert sp.wn > sp0.wn  # a pure-gain attitude loop stiffens the short period ...
    no_delay = parse_aircraft((DB / "nt-33a.yaml").read_text() + PILOT.replace("    delay: 0.2 s\n", ""), "p.yaml")
    sp_nd = analyse_condition(no_delay, no_delay.condition("FC1")).modes["longitudinal"].modes["short_period"]
    assert sp.zeta < sp_nd.zeta  # ... and the reaction-time delay costs damping


def test_report_shows_bare_and_augmented_and_the_loop_charts():
    from workbench.report import charts
    from workbench.report.compliance import build_view, render_html
    from workbench.results.document import results_document

    cat = load_catalogue()
    doc = results_document(load_aircraft(DB / "boeing-747-yaw-damper.yaml"), catalogue=cat)
    cond = doc["conditions"][0]
    loop = cond["sas"][0]
    # the root-locus shading grades a root as the catalogue does: the bare and the augmented
    # Dutch roll land in the Levels of their findings
    for modes, findings in ((cond["bare_modes"], cond["bare_findings"]), (cond["modes"], cond["findings"])):
        re, im = modes["dutch_roll"]["eigenvalues"][0]
        f = next(f for f in findings if f["requirement"] == "MIL-F-8785C 3.3.1.1")
        level = charts._mode_level_grid(loop["study"]["limits"], "dutch_roll", np.array([re]), np.array([im]))[0]
        assert level == f["level"]
    fig = charts.root_locus_chart(loop, "t")
    ax = fig.axes[0]
    assert "[1/s]" in ax.get_xlabel() and "[rad/s]" in ax.get_ylabel()
    chosen = next(ln for ln in ax.lines if ln.get_label().startswith("chosen gain"))
    assert sorted(chosen.get_xdata()) == sorted(p[0] for p in loop["nominal_poles"]["value"])
    bode = charts.bode_chart(loop, "t")
    assert [a.get_ylabel() for a in bode.axes] == ["magnitude  [dB]", "phase  [deg]"]
    assert any(ln.get_label().startswith("PM 80.4 deg") for ln in bode.axes[1].lines)
    html = render_html(build_view(doc, cat))
    assert "Root locus: yaw damper" in html and "Bode plot: yaw damper" in html
    row = html[html.index('<tr data-requirement="MIL-F-8785C 3.3.1.1">') :].split("</tr>")[0]
    assert "3✗" in row and "badge l1" in row
    assert "0.8648 to 3.894 rad/(rad/s)" in html


def test_vc24_altitude_hold_drives_the_phugoid_unstable():
    """Roskam 11.5.2: with K_h = -0.02 deg/ft "the phugoid mode is driven unstable at very low
    feedback gain" (qualitative; the book's airplane TF is not given): the 747 FC2 approach."""
    block = "\nsas:\n  - name: altitude hold\n    input: h\n    surface: elevator\n    gain: {g}\n    actuator: 20 1/s\n"
    zetas = []
    for g in ("0.001 deg/ft", "0.005 deg/ft", "0.02 deg/ft"):
        ac = _747_with(block.format(g=g))
        ca = analyse_condition(ac, ac.condition("FC2"))
        m = ca.bare_models["longitudinal"]
        C = m.V * (np.eye(4)[3] - np.eye(4)[1])  # h_dot = V (theta - alpha)
        plant = control.ss(m.A, m.B, C[None, :], [[0.0]]) * control.tf([20.0], [1.0, 20.0])
        K = math.radians(float(g.split()[0]))
        want = np.sort_complex(np.asarray(control.poles(control.feedback(plant, K * control.tf([1.0], [1.0, 0.0]), sign=+1))))
        assert np.allclose(np.sort_complex(np.linalg.eigvals(ca.models["longitudinal"].A)), want, atol=1e-9)
        zetas.append(ca.modes["longitudinal"].modes["phugoid"].zeta)
    bare = ca.bare_modes["longitudinal"].modes["phugoid"].zeta
    assert bare > zetas[0] > 0 > zetas[1] > zetas[2]  # unstable from 0.005 deg/ft on


def test_loop_on_a_missing_axis_is_an_input_error():
    import dataclasses

    from workbench.modes.analysis import _check_loop_axes

    ac = load_aircraft(DB / "boeing-747-100.yaml")
    fc = dataclasses.replace(ac.condition("FC2"), sas=(Loop(name="yd", input="r", surface="rudder", gain=1.0),))
    with pytest.raises(InputError, match="key 'sas': loop 'yd' needs the lateral model"):
        _check_loop_axes(ac, fc, {})
