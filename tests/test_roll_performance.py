"""Roll performance against independent solutions: the exact matrix exponential, and the
single-degree-of-freedom roll approximation."""

from __future__ import annotations

import dataclasses
import math

import numpy as np
import pytest
from conftest import DB
from scipy.linalg import expm
from scipy.optimize import brentq

from workbench.aircraft.blocks import Speeds, Surface
from workbench.aircraft.loader import load_aircraft
from workbench.metrics.roll import KT, roll_response, speed_range
from workbench.modes.analysis import analyse_condition

NAVION = load_aircraft(DB / "navion.yaml")
LAT = analyse_condition(NAVION, NAVION.condition("nominal")).models["lateral"]
DA = math.radians(21.0)


def _phi_exact(model, t: float, amp: float) -> float:
    """phi(t) for a step of the aileron from rest: the augmented matrix exponential."""
    n = model.A.shape[0]
    M = np.zeros((n + 1, n + 1))
    M[:n, :n] = model.A
    M[:n, n] = model.B[:, 0] * amp
    return float(expm(M * t)[3, n])


def test_step_response_equals_the_matrix_exponential():
    r = roll_response(LAT, Surface(max=21))
    for t in (0.1, 0.5, 1.0, 2.0, 5.0):
        i = int(round(t / (r.t[1] - r.t[0])))
        assert r.phi[i] == pytest.approx(_phi_exact(LAT, r.t[i], DA), rel=1e-9, abs=1e-12)


@pytest.mark.parametrize("bank", [30, 60, 90])
def test_time_to_bank_equals_the_exact_crossing(bank):
    r = roll_response(LAT, Surface(max=21))
    exact = brentq(lambda t: abs(_phi_exact(LAT, t, DA)) - math.radians(bank), 1e-6, 10.0, xtol=1e-12)
    # linear interpolation between 5 ms samples: error below dt^2 phi''/8, far under 1 ms here
    assert r.time_to(bank) == pytest.approx(exact, abs=2e-4)


def _one_dof(Lp: float, Lda: float, amp: float, bank_deg: float) -> float:
    """phi(t) = (L_da d/L_p)(tau(1 - exp(-t/tau)) - t), tau = -1/L_p; the time to bank."""
    tau = -1.0 / Lp
    pss = -Lda * amp / Lp

    def phi(t):
        return pss * (t - tau * (1 - math.exp(-t / tau)))

    return brentq(lambda t: abs(phi(t)) - math.radians(bank_deg), 1e-6, 20.0, xtol=1e-12)


def test_decoupled_model_is_the_one_dof_roll():
    A = np.zeros((4, 4))
    A[1, 1] = LAT.A[1, 1]
    A[3, 1] = 1.0
    A[0, 0] = A[2, 2] = -1.0  # sideslip and yaw decoupled and stable
    B = np.zeros((4, 2))
    B[1, 0] = LAT.B[1, 0]
    model = dataclasses.replace(LAT, A=A, B=B, alpha0=0.0)
    r = roll_response(model, Surface(max=21))
    for bank in (30, 60):
        assert r.time_to(bank) == pytest.approx(_one_dof(A[1, 1], B[1, 0], DA, bank), abs=2e-4)


def test_one_dof_bounds_the_full_model():
    """The one-DOF roll (same L_p, L_da, no sideslip) is a lower bound on the time to bank of the
    Navion, whose sideslip retards the roll (dihedral effect with adverse aileron yaw), and is
    within 5 % at 30 deg, where little sideslip has built up (aircraft-data-2.md section 10 finds
    1 to 3 % for the Learjet and the Cessna 310 in cruise)."""
    r = roll_response(LAT, Surface(max=21))
    for bank in (30, 60, 90):
        one = _one_dof(LAT.A[1, 1], LAT.B[1, 0], DA, bank)
        assert r.time_to(bank) >= one
    one30 = _one_dof(LAT.A[1, 1], LAT.B[1, 0], DA, 30)
    assert (r.time_to(30) - one30) / one30 < 0.05


def test_rate_limit_and_actuator_lag():
    step = roll_response(LAT, Surface(max=21)).time_to(30)
    ramp = roll_response(LAT, Surface(max=21, rate_limit=60)).time_to(30)
    lag = roll_response(LAT, Surface(max=21, actuator=0.1)).time_to(30)
    # a ramp to full deflection in t_r = 21/60 s delays the response by about t_r/2; a lag by about tau
    assert ramp - step == pytest.approx(21 / 60 / 2, rel=0.05)
    assert lag - step == pytest.approx(0.1, rel=0.1)


def test_roll_rate_ratio_from_a_dense_independent_response():
    ca = analyse_condition(load_aircraft(DB / "nt-33a.yaml"), load_aircraft(DB / "nt-33a.yaml").condition("FC1"))
    lat = ca.models["lateral"]
    r = roll_response(lat, Surface(max=20))
    t = np.linspace(0, 15, 30001)
    s, c = math.sin(lat.alpha0), math.cos(lat.alpha0)
    n = 4
    M = np.zeros((n + 1, n + 1))
    M[:n, :n] = lat.A
    M[:n, n] = lat.B[:, 0] * math.radians(20)
    E = expm(M * (t[1] - t[0]))
    x = np.zeros(n + 1)
    x[n] = 1.0
    p = []
    for _ in t:
        p.append(c * x[1] - s * x[2])
        x = E @ x
    p = np.array(p)
    k = next(i for i in range(1, len(p) - 1) if p[i] >= p[i - 1] and p[i] > p[i + 1])
    m = next(i for i in range(k + 1, len(p) - 1) if p[i] <= p[i - 1] and p[i] < p[i + 1])
    assert r.roll_rate_ratio() == pytest.approx(100 * p[m] / p[k], abs=0.2)


SPEEDS = Speeds(Vmin=100 * KT, Vmax=500 * KT, Vo_min=110 * KT, Vo_max=450 * KT)


@pytest.mark.parametrize(
    "klass,v_kt,expected",
    [
        # Class IV, Level 1 definitions (3.3.4.1): VL Vo_min <= V < Vmin + 20; L max(Vmin + 20, Vo_min) <= V < 1.4 Vmin;
        # M 1.4 Vo_min <= V < min(0.7 Vmax, Vo_max); H from there to Vo_max
        ("IV", 110.01, "VL"),
        ("IV", 119.9, "VL"),
        ("IV", 120.01, "L"),
        ("IV", 139.9, "L"),
        ("IV", 154.01, "M"),
        ("IV", 349.9, "M"),
        ("IV", 350.01, "H"),
        ("IV", 450, "H"),
        # 140..154 kt lies in no Level 1 range (1.4 Vmin = 140 < 1.4 Vo_min = 154): Levels 2-3 give M
        ("IV", 145, "M"),
        # Class III (3.3.4.2): L V < 1.8 Vmin; M max(1.8 Vmin, Vo_min) <= V < min(0.7 Vmax, Vo_max); H above
        ("III", 150, "L"),
        ("III", 180.01, "M"),
        ("III", 349.9, "M"),
        ("III", 350.01, "H"),
        ("I", 200, None),
    ],
)
def test_speed_ranges(klass, v_kt, expected):
    assert speed_range(klass, v_kt * KT, SPEEDS) == expected


def test_speed_range_needs_vmin_and_vmax():
    assert speed_range("IV", 200 * KT, Speeds(Vmin=100 * KT)) is None


# ------------------------------------------- bank angles not reached in the 15 s run

B747 = load_aircraft(DB / "boeing-747-100.yaml")
LAT747 = analyse_condition(B747, B747.condition("FC2")).models["lateral"]


def test_bank_reached_after_the_run_is_timed_not_infinite():
    """The 747 FC2 (every mode convergent) with 20 deg of aileron held reaches 45 deg after
    16.7 s: the first crossing of the exact matrix-exponential response (brentq), not ∞."""
    amp = math.radians(20.0)
    r = roll_response(LAT747, Surface(max=20))
    assert r.time_to(45) is None  # not within the 15 s run
    exact = brentq(lambda t: abs(_phi_exact(LAT747, t, amp)) - math.radians(45), 15.0, 30.0, xtol=1e-12)
    b = r.time_beyond(45)
    assert b.kind == "reached"
    assert b.time == pytest.approx(exact, abs=2e-4)  # 5 ms samples, linear interpolation


def test_bank_never_reached_is_proven_from_the_steady_state():
    """10 deg of aileron: the held-control steady bank -C A^-1 B u is 42.6 deg (< 45) and a
    dense exact response to 600 s never exceeds 45 deg: ∞, with the steady bank stated."""
    amp = math.radians(10.0)
    steady = abs(np.linalg.solve(LAT747.A, LAT747.B[:, 0] * amp)[3])
    b = roll_response(LAT747, Surface(max=10)).time_beyond(45)
    assert b.kind == "never" and math.isinf(b.time)
    assert b.steady == pytest.approx(math.degrees(steady), rel=1e-9)
    assert max(abs(_phi_exact(LAT747, t, amp)) for t in np.linspace(0, 600, 3001)) < math.radians(45)


def test_metric_is_the_continued_time_and_infinity_only_when_proven():
    from workbench.metrics.registry import compute_metrics

    fc = B747.condition("FC2")
    for amp, finite in ((20.0, True), (10.0, False)):
        ctl = fc.controls.model_copy(update={"aileron": Surface(max=amp)})
        ca = analyse_condition(B747, dataclasses.replace(fc, controls=ctl))
        m = compute_metrics(ca, {}, frozenset({"roll_performance.time_to_bank_45"}))[
            "roll_performance.time_to_bank_45"
        ]
        if finite:
            assert m.value is not None and 16.0 < m.value < 17.5 and not m.infinite
        else:
            assert m.value is None and m.infinite and "never reached" in (m.reason or "")


def test_divergent_spiral_with_no_growth_excited_gives_a_lower_bound():
    """A neutral integrator (phi' = p, p' = -p + u with u = 0): phi stays 0, no proof of
    convergence is possible (a zero eigenvalue) and the run ends at the horizon."""
    from workbench.metrics.roll import beyond_run

    A = np.zeros((4, 4))
    A[1, 1], A[3, 1] = -1.0, 1.0
    # a stack of two: the integrator, and beside it a point that reaches 30 deg (its result
    # must not leak into the other's)
    A2 = np.stack([A, A])
    bu = np.array([[0.0, 0.0, 0.0, 0.0], [0.0, 1.0, 0.0, 0.0]])
    time, steady = beyond_run(A2, bu, np.zeros((2, 4)), 15.0, 30.0)
    assert math.isnan(time[0]) and math.isnan(steady[0])  # NaN: not reached by HORIZON, a lower bound
    # the second: p -> 1 rad/s, phi = t - 1 + e^-t from rest at t0 = 15 s reaches 30 deg at t0 + 1.3 s or so
    exact = 15.0 + brentq(lambda s: s - 1 + math.exp(-s) - math.radians(30.0), 0.1, 5.0, xtol=1e-12)
    assert time[1] == pytest.approx(exact, abs=2e-4)


@pytest.mark.parametrize("aileron", [Surface(max=21, rate_limit=60), Surface(max=21, actuator=0.1)])
def test_ramp_and_lag_equal_scipy_lsim(aileron):
    """The ramp (input linear between samples) and the lagged surface (a fifth state) against
    scipy.signal.lsim with linear interpolation of the same sampled input, an independent
    implementation of the exact first-order-hold discretization."""
    from scipy import signal

    r = roll_response(LAT, aileron)
    n = 4
    if aileron.actuator is not None:
        tau = aileron.actuator
        A = np.zeros((n + 1, n + 1))
        A[:n, :n], A[:n, n], A[n, n] = LAT.A, LAT.B[:, 0], -1.0 / tau
        B = np.zeros((n + 1, 1))
        B[n, 0] = 1.0 / tau
        u = np.full(r.t.size, DA)
    else:
        A, B = LAT.A, LAT.B[:, [0]]
        u = np.minimum(math.radians(60.0) * r.t, DA)
    _, _, x = signal.lsim(signal.StateSpace(A, B, np.eye(A.shape[0]), np.zeros((A.shape[0], 1))), u, r.t, interp=True)
    assert r.phi == pytest.approx(x[:, 3], rel=1e-9, abs=1e-12)


def test_a_stack_is_its_points():
    """check's stack of one and a sweep's stack of several give each point the same run: a
    rate-limited aileron with a different deflection per point, three different models."""
    from workbench.dynamics.linear_model import StackedModel
    from workbench.metrics.roll import roll_run

    nt = analyse_condition(load_aircraft(DB / "nt-33a.yaml"), load_aircraft(DB / "nt-33a.yaml").condition("FC1"))
    models = [LAT, LAT747, nt.models["lateral"]]
    amps = np.radians([21.0, -10.0, 15.0])
    run = roll_run(StackedModel.of(models), amps, rate_limit=math.radians(60.0))
    for i, (m, a) in enumerate(zip(models, amps, strict=True)):
        one = roll_response(m, Surface(max=abs(math.degrees(a)), rate_limit=60), math.copysign(1.0, a))
        for bank in (30, 45, 90):
            want = one.time_to(bank)
            got = float(run.time_to(bank)[i])
            assert (want is None and math.isinf(got)) or got == pytest.approx(want, rel=1e-12), (i, bank)
        assert run.ratio[i] == pytest.approx(one.roll_rate_ratio(), rel=1e-12)
