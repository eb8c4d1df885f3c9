"""Digital (sampled, zero-order-hold) loops and the ramp responses of every loop
(workbench/dynamics/digital.py, step.py, results/digital_summary.py) against independent values:
a first-order plant's ZOH difference equation written by hand (closed form), the analog
response as T -> 0, the hand-written ZOH pulse transfer function of Roskam's roll loop
(VC-31's plant 60 K/(s(s + 10))), python-control's z-plane frequency response, and the error
constants 1/K_V of the textbook. Tolerances are stated at each assertion (rounding-level where
the two sides are the same number computed two ways).
"""

from __future__ import annotations

import math

import control
import numpy as np
import pytest
from conftest import DB
from scipy.optimize import brentq

from workbench.aircraft.loader import load_aircraft
from workbench.dynamics.digital import (
    damping_halving_period,
    pulse_error_constants,
    w_plane,
    w_plane_polynomial,
)
from workbench.dynamics.linear_model import LAT_STATES, LON_STATES, LinearModel
from workbench.dynamics.sas import Loop, broken_loop, critical_sample_period
from workbench.dynamics.step import ramp_summary, reference_system, step_summary, time_responses
from workbench.modes.analysis import analyse_condition

S = control.tf("s")
AIRPLANE_F = -(1841.3 * S + 1540.3) / (189.3 * S * (S**2 + 3.911 * S + 7.463))  # VC-03, theta/delta_e


def _q_plant(a: float, b: float) -> LinearModel:
    """q_dot = -a q + b delta_e (u, alpha and theta decoupled, stable: the loop senses q alone)."""
    A = np.diag([-1.0, -1.0, -a, -0.5])
    A[3, 2] = 1.0
    B = np.zeros((4, 1))
    B[2, 0] = b
    return LinearModel("longitudinal", A, B, LON_STATES, ("elevator",), 200.0, 0.0, 0.0, "test")


def _theta_model(plant: control.TransferFunction) -> LinearModel:
    """theta/delta_e (third order) as a longitudinal model, theta the 4th state (observable
    canonical form; q a decoupled state at -100), as in tests/test_step.py."""
    num = np.asarray(plant.num[0][0], dtype=float)
    den = np.asarray(plant.den[0][0], dtype=float)
    num, den = num / den[0], den / den[0]
    Ac = np.zeros((3, 3))
    Ac[:, 0] = -den[1:]
    Ac[:2, 1:] = np.eye(2)
    bc = np.pad(num, (3 - len(num), 0))
    P = np.zeros((4, 3))
    P[3, 0], P[0, 1], P[1, 2] = 1.0, 1.0, 1.0
    A = P @ Ac @ P.T
    A[2, 2] = -100.0
    return LinearModel("longitudinal", A, (P @ bc)[:, None], LON_STATES, ("elevator",), 200.0, 0.0, 0.0, "test")


def _roll_model() -> LinearModel:
    """VC-31's plant: p_dot = -10 p + 60 delta_a, phi_dot = p (beta, r decoupled)."""
    A = np.diag([-1.0, -10.0, -1.0, 0.0])
    A[3, 1] = 1.0
    B = np.zeros((4, 2))
    B[1, 0] = 60.0
    return LinearModel("lateral", A, B, LAT_STATES, ("aileron", "rudder"), 100.0, 0.0, 0.0, "test")


# ------------------------------------------------------------------ the sampled step response


@pytest.mark.parametrize("T", [0.05, 0.3])
def test_digital_step_is_the_hand_written_zoh_difference_equation(T):
    """q_dot = -a q + b de, de = K (r - q) computed at t = nT and held: the exact ZOH recursion
    q[n+1] = E q[n] + (b/a)(1 - E) K (1 - q[n]), E = exp(-aT), a geometric sequence with
    the closed form q[n] = q_ss (1 - lam^n); between samples q(nT + tau) is the first-order
    response to the held command. Same numbers computed two ways: 1e-12."""
    a, b, K = 2.0, 3.0, 0.8
    loop = Loop(name="q hold", input="q", surface="elevator", gain=-K, sample_period=T)  # de = -gain (r - q)
    st = step_summary(_q_plant(a, b), [loop], 0)
    assert st["evaluated"] and st["sampled"] and st["sample_period"] == {"value": T, "unit": "s"}
    E = math.exp(-a * T)
    g = (b / a) * (1.0 - E) * K
    lam, q_ss = E - g, g / (1.0 - E + g)
    t = np.asarray(st["time"]["value"])
    assert np.allclose(t / T, np.round(t / T), atol=1e-9)  # the sample instants
    n = np.round(t / T)
    assert np.allclose(st["response"]["value"], q_ss * (1.0 - lam**n), atol=1e-12)
    q = [0.0]  # the recursion itself, step by step
    for _ in range(int(n[-1])):
        q.append(E * q[-1] + g * (1.0 - q[-1]))
    assert np.allclose(np.asarray(q)[n.astype(int)], st["response"]["value"], atol=1e-12)
    assert st["steady_state_value"]["value"] == pytest.approx(q_ss, rel=1e-12)
    assert st["steady_state_value"]["unit"] == "rad/s" and st["rise_time"]["unit"] == "s"
    # type 0 (no integrator in q/de): e_ss = 1/(1 + K_P), K_P = L(z = 1) = K b / a
    ec = st["error_constants"]
    assert ec["type"] == 0 and ec["K_P"]["value"] == pytest.approx(K * b / a, rel=1e-9)
    assert ec["step_error"]["value"] == pytest.approx(1.0 - q_ss, rel=1e-9)
    # the continuous output between the samples, the command K (1 - q[j]) held over sample j
    ti, yi = (np.asarray(st["intersample"][k]["value"]) for k in ("time", "response"))
    j = np.minimum(np.floor(ti / T + 1e-9).astype(int), len(q) - 1)
    j = np.where(ti >= (len(q) - 1) * T - 1e-12, len(q) - 2, j)  # the window's last point closes interval n-1
    tau = ti - j * T
    qj = np.asarray(q)[j]
    exact = np.exp(-a * tau) * qj + (b / a) * (1.0 - np.exp(-a * tau)) * K * (1.0 - qj)
    assert np.allclose(yi, exact, atol=1e-12)
    assert len(ti) == 10 * min(len(q) - 1, 200) + 1


def test_digital_step_tends_to_the_analog_one():
    """VC-21's pitch-attitude hold of Airplane F sampled: the samples approach the analog
    response as T -> 0, the gap shrinking like T (first order: the hold delays by T/2), and the
    DC gain is the analog one at every T (ZOH preserves the steady state; type 1: exactly 1)."""
    analog = Loop(name="pah", input="theta", surface="elevator", gain=0.5, actuator=10.0)
    m = _theta_model(AIRPLANE_F)
    cont = reference_system(m, [analog], 0)
    gaps = []
    for T in (0.02, 0.01, 0.005):
        st = step_summary(m, [analog.model_copy(update={"sample_period": T})], 0)
        t = np.asarray(st["time"]["value"])
        y_a = np.asarray(control.step_response(cont, timepts=t).outputs).reshape(-1)
        gaps.append(float(np.max(np.abs(np.asarray(st["response"]["value"]) - y_a))))
        assert st["steady_state_value"]["value"] == pytest.approx(1.0, rel=1e-9)
    assert gaps[0] < 0.02
    for big, small in zip(gaps, gaps[1:]):
        assert 1.7 < big / small < 2.3  # halving T halves the gap (first order in T)


def test_digital_loop_has_its_continuous_counterpart_beside_it():
    """VC-31's roll loop, K = 2: analog s^2 + 10 s + 120, zeta = 0.456, overshoot
    100 exp(-pi zeta/sqrt(1 - zeta^2)) = 20.0 %; sampled at 0.05 s the hold's lag lowers the
    damping: the overshoot at the samples is that of the hand-written ZOH pulse transfer
    function's step response (same samples: 1e-9), larger than the analog one."""
    K, T = 2.0, 0.05
    loop = Loop(name="bank hold", input="phi", surface="aileron", gain=-K, sample_period=T)
    m = _roll_model()
    r = time_responses(m, [loop], 0)
    assert set(r) == {"step", "ramp", "step_continuous", "ramp_continuous"}
    assert r["step"]["sampled"] and "sampled" not in r["step_continuous"]
    assert r["step_continuous"] == step_summary(m, [loop.model_copy(update={"sample_period": None})], 0)
    zeta = 5.0 / math.sqrt(60.0 * K)
    analog_os = 100.0 * math.exp(-math.pi * zeta / math.sqrt(1.0 - zeta**2))
    t_a = r["step_continuous"]["time"]["value"][-1] / 4000  # step_info resolution
    assert r["step_continuous"]["overshoot"]["value"] == pytest.approx(analog_os, abs=1e-3 + 100 * t_a**2)
    char = _zoh_roll_char(K, T)
    num = np.polysub(char, np.poly([1.0, math.exp(-10.0 * T)]))  # G's numerator: char - den
    t = np.asarray(r["step"]["time"]["value"])
    y = np.asarray(control.step_response(control.tf(num, char, dt=T), timepts=t).outputs).reshape(-1)
    assert np.allclose(r["step"]["response"]["value"], y, atol=1e-9)
    assert r["step"]["overshoot"]["value"] == pytest.approx(100.0 * (y.max() - 1.0), abs=1e-7)
    assert r["step"]["overshoot"]["value"] > analog_os + 10.0  # 35 % against 20 %


def test_unstable_sampled_loop_is_not_stepped():
    loop = Loop(name="bank hold", input="phi", surface="aileron", gain=-2.0, sample_period=0.5)  # T_crit 0.292 s
    st = step_summary(_roll_model(), [loop], 0)
    assert st["evaluated"] is False and "|z|" in st["note"]


# ------------------------------------------------------------------ ramps and error constants


@pytest.mark.parametrize("T", [None, 0.05])
def test_type_1_ramp_error_tends_to_one_over_kv(T):
    """Airplane F's attitude hold (theta/de has a free integrator): unity feedback, type 1,
    K_V = 0.5 * 1540.3/(189.3 * 7.463) 1/s; the ramp's tracking error tends to 1/K_V. The
    closed form (c A^-2 b) equals 1/K_V to rounding; the simulated error at the end of the
    window (8 slowest time constants, a transient of e^-8 ~ 3e-4 of its start left) to 1e-3."""
    loop = Loop(name="pah", input="theta", surface="elevator", gain=0.5, actuator=10.0, sample_period=T)
    r = ramp_summary(_theta_model(AIRPLANE_F), [loop], 0)
    k_v = 0.5 * 1540.3 / (189.3 * 7.463)
    c = r["error_constant"]
    assert c["applies"] and c["type"] == 1 and c["K_V"]["value"] == pytest.approx(k_v, rel=1e-6)
    assert c["value"]["value"] == pytest.approx(1.0 / k_v, rel=1e-6)
    assert r["steady_state_error"]["value"] == pytest.approx(1.0 / k_v, rel=1e-6)
    assert r["final_error"]["value"] == pytest.approx(1.0 / k_v, rel=1e-3)
    assert r["error_growth_rate"]["value"] == pytest.approx(0.0, abs=1e-12)
    assert r["reference"]["unit"] == "rad/s" and r["tracking_error"]["unit"] == "rad"
    assert r.get("sampled", False) is (T is not None)


def test_type_2_ramp_error_is_zero():
    """theta/de = (s + 1)/(s^2 (s + 5)) with de = 2 (theta_ref - theta): s^3 + 5s^2 + 2s + 2,
    stable (Routh: 5 * 2 > 2); type 2, K_V infinite: the ramp error tends to 0."""
    loop = Loop(name="pah", input="theta", surface="elevator", gain=-2.0)
    r = ramp_summary(_theta_model((S + 1) / (S**2 * (S + 5))), [loop], 0)
    c = r["error_constant"]
    assert c["type"] == 2 and c["K_V"]["value"] == math.inf and c["value"]["value"] == 0.0
    assert r["steady_state_error"]["value"] == pytest.approx(0.0, abs=1e-9)
    assert abs(r["final_error"]["value"]) < 1e-3


@pytest.mark.parametrize("T", [None, 0.1])
def test_type_0_ramp_error_grows(T):
    """q_dot = -2 q + 3 de, de = 0.8 (r - q): type 0, T_cl(0) = 1.2/2.2; the error grows at
    1 - T_cl(0) = 1/(1 + K_P) per second (the simulated slope over the last tenth of the window:
    the transient is gone there, to e^-7)."""
    loop = Loop(name="q hold", input="q", surface="elevator", gain=-0.8, sample_period=T)
    r = ramp_summary(_q_plant(2.0, 3.0), [loop], 0)
    assert r["steady_state_error"]["value"] == math.inf and r["error_constant"]["value"]["value"] == math.inf
    rate = 1.0 / (1.0 + 1.2)
    assert r["error_growth_rate"]["value"] == pytest.approx(rate, rel=1e-9)
    t, e = (np.asarray(r[k]["value"]) for k in ("time", "tracking_error"))
    tail = t >= 0.9 * t[-1]
    slope = np.polyfit(t[tail], e[tail], 1)[0]
    assert slope == pytest.approx(rate, rel=1e-3)


def test_ramp_of_a_filtered_loop_says_the_error_constant_does_not_apply():
    """A sensor lag: H(0) = 1 but H != 1, the ramp error is 1/K_V - tau (not 1/K_V); the
    closed form still holds the simulation."""
    loop = Loop(name="pah", input="theta", surface="elevator", gain=0.5, actuator=10.0, sensor=0.2)
    r = ramp_summary(_theta_model(AIRPLANE_F), [loop], 0)
    assert r["error_constant"]["applies"] is False
    k_v = 0.5 * 1540.3 / (189.3 * 7.463)
    assert r["steady_state_error"]["value"] == pytest.approx(1.0 / k_v - 0.2, rel=1e-6)
    assert r["final_error"]["value"] == pytest.approx(r["steady_state_error"]["value"], rel=1e-3)


def test_pulse_error_constants_equal_the_analog_ones():
    """ZOH keeps DC: K_V of L(z) (lim (z - 1) L / T) is the analog K_V, for any T."""
    for T in (0.01, 0.1, 0.5):
        g = control.c2d(control.tf([6.0], [1.0, 10.0, 0.0]), T, method="zoh")
        ec = pulse_error_constants(g.num[0][0], g.den[0][0], T)
        assert ec["type"] == 1 and ec["K_V"] == pytest.approx(0.6, rel=1e-9) and ec["K_P"] == math.inf
    g = control.c2d(control.tf([3.0], [1.0, 2.0]), 0.1, method="zoh")
    ec = pulse_error_constants(g.num[0][0], g.den[0][0], 0.1)
    assert ec["type"] == 0 and ec["K_P"] == pytest.approx(1.5, rel=1e-9) and ec["K_V"] == 0.0


# ------------------------------------------------------------------ where sampling stops being analog


def _zoh_roll_char(K: float, T: float) -> np.ndarray:
    """Closed-loop characteristic polynomial of 60 K/(s(s + 10)) with ZOH, from the hand-written
    pulse transfer function (1 - 1/z) Z{6K a/(s^2 (s + a))}, a = 10:
    G(z) = 6K [(aT - 1 + E) z + (1 - E - aT E)] / (a (z - 1)(z - E)), E = exp(-aT)."""
    a = 10.0
    E = math.exp(-a * T)
    num = 6.0 * K / a * np.array([a * T - 1.0 + E, 1.0 - E - a * T * E])
    return np.polyadd(np.poly([1.0, E]), num)


@pytest.mark.parametrize("K", [0.5, 2.0])
def test_damping_halving_period_of_the_roll_loop(K):
    """The analog loop s^2 + 10 s + 60 K: zeta0 = 5/sqrt(60 K). The sampled root from the
    hand-written ZOH polynomial, s = ln z / T, zeta(T) = zeta0/2 solved by brentq (to 1e-12):
    the product's bisection is to 0.1 %. It comes before the loop goes unstable."""
    loop = Loop(name="bank hold", input="phi", surface="aileron", gain=-K)
    got = damping_halving_period(_roll_model(), [loop])
    zeta0 = 5.0 / math.sqrt(60.0 * K)
    assert got["zeta"] == pytest.approx(zeta0, rel=1e-9)

    def zeta(T: float) -> float:
        z = np.roots(_zoh_roll_char(K, T))
        s = np.log(z[np.argmax(z.imag)].astype(complex)) / T
        return -s.real / abs(s)

    grid = np.geomspace(1e-3, 2.0, 400)
    first = next(T for T in grid if zeta(T) <= zeta0 / 2)
    prev = grid[list(grid).index(first) - 1]
    book = brentq(lambda T: zeta(T) - zeta0 / 2, prev, first, xtol=1e-12)
    assert got["period"] == pytest.approx(book, rel=2e-3)
    s = got["root_at_period"]
    assert -s.real / abs(s) == pytest.approx(zeta0 / 2, abs=0.01)
    assert got["period"] < critical_sample_period(_roll_model(), [loop])


def test_damping_halving_needs_an_oscillatory_root():
    loop = Loop(name="q hold", input="q", surface="elevator", gain=-0.8)
    got = damping_halving_period(_q_plant(2.0, 3.0), [loop])
    assert got["period"] is None and "no oscillatory root" in got["note"]


# ------------------------------------------------------------------ the w' plane


def _digital_yaw_damper():
    ac = load_aircraft(DB / "boeing-747-yaw-damper.yaml")
    fc = ac.condition("cruise-40kft-digital")
    ca = analyse_condition(ac, fc)
    return ca, ca.bare_models["lateral"], list(fc.sas)


def test_w_plane_bode_is_the_z_plane_response():
    """The embedded sampled yaw damper: L(w') at w' = j nu equals L(z) at z = exp(j omega T),
    nu = (2/T) tan(omega T / 2) (python-control's discrete frequency response), to 1e-9."""
    _ca, m, loops = _digital_yaw_damper()
    bl = broken_loop(m, loops, 0)
    T = bl.T
    assert T == 0.5
    L = -loops[0].gain * bl.sys
    omega = np.geomspace(1e-3, 0.999 * math.pi / T, 300)
    nu = (2.0 / T) * np.tan(omega * T / 2.0)
    hz = np.asarray(control.frequency_response(L, omega).complex).reshape(-1)
    hw = np.asarray(control.frequency_response(w_plane(L), nu).complex).reshape(-1)
    assert np.allclose(hw, hz, rtol=1e-9, atol=0)
    # the polynomial substitution of eqn 12.155 gives the same function (denominator of L(z))
    den = np.poly(np.asarray(bl.sys.A))
    wden = w_plane_polynomial(den, T)
    for v in (0.3, 1.0, 3.0):
        w = 1j * v
        z = (1 + T * w / 2) / (1 - T * w / 2)
        assert np.polyval(wden, w) == pytest.approx(np.polyval(den, z) * (1 - T * w / 2) ** len(den[1:]), rel=1e-9)


def test_digital_condition_in_the_results():
    """The embedded sampled yaw damper's results entry: the sampled step beside the continuous,
    the ramps, the w' Bode with the z-plane margins, the damping-halving period; units on every
    number. The report's chart draws both step responses."""
    from workbench.report import charts
    from workbench.results.sas_summary import loop_summaries

    ca, _m, _loops = _digital_yaw_damper()
    lp = loop_summaries(ca, [], None)[0]
    assert lp["step"]["evaluated"] and lp["step"]["sampled"] and lp["step_continuous"]["evaluated"]
    assert lp["step"]["steady_state_value"]["value"] == pytest.approx(
        lp["step_continuous"]["steady_state_value"]["value"], rel=1e-9)  # ZOH keeps DC
    wb = lp["w_plane_bode"]
    assert wb["evaluated"] and wb["frequency"]["unit"] == "rad/s" and wb["magnitude"]["unit"] == "dB"
    # the margins are the z-plane ones (the w' map only warps the frequency)
    assert wb["margins"]["phase_margin"]["value"] == pytest.approx(lp["margins"]["phase_margin"]["value"], abs=1e-6)
    assert wb["margins"]["gain_crossover_omega"]["value"] == pytest.approx(
        lp["margins"]["gain_crossover"]["value"], rel=1e-6)
    dh = lp["damping_halving_period"]
    assert dh["unit"] == "s" and dh["analog_root"]["zeta"]["unit"] == "dimensionless"
    # sampling this yaw damper raises the Dutch-roll damping: it never halves, nor goes unstable, up to 2 s
    assert dh["value"] is None and lp["critical_sample_period"]["value"] is None
    fig = charts.digital_step_chart(lp, "t")
    labels = [ln.get_label() for ax in fig.axes for ln in ax.lines]
    assert any("sampled" in x for x in labels) and any("continuous" in x for x in labels)
    fig = charts.w_plane_bode_chart(lp, "t")
    assert fig.axes[0].get_ylabel() == "magnitude  [dB]"
