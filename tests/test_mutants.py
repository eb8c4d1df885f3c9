# ruff: noqa: E501  (the typed tables are one row each)
"""Tests that kill mutations today's suite let through (issue 12, item 15).

Each test states the mutation it kills and checks the workbench against a value found
independently of the code under test: a hand-derived formula (a kinematic identity, the
definition of a moment), or numbers typed from the source (MIL-F-8785C Table X, checked on
the scan page image, p. 31; Figures 1-3 CAP lines as confirmed in
shared/reference/requirements-reference.md section A.2, V2). None of the expected values
is read from requirements/*.yaml or computed by the function being tested.

How each was shown to fail: the mutation applied in a scratch copy of the worktree
(tests/TOLERANCES.md, "Mutations", lists the commands and the failing test).
"""

from __future__ import annotations

import dataclasses
import math

import numpy as np
import pytest
from conftest import DB
from test_catalogue_mil8785c import C, make_ctx

from workbench.aircraft.blocks import Engine, EngineOut
from workbench.aircraft.loader import load_aircraft
from workbench.catalogue.grading import evaluate_record
from workbench.catalogue.records import load_catalogue
from workbench.dynamics.transfer import transfer_function
from workbench.metrics.engine_out import engine_moment
from workbench.metrics.registry import cap, compute_metrics
from workbench.modes.analysis import analyse_condition
from workbench.units import G0

M = "MIL-F-8785C "


@pytest.fixture(scope="module")
def cat():
    return load_catalogue()


def _response(tf, s: complex) -> complex:
    return complex(np.polyval(tf.num, s) / np.polyval(tf.den, s))


# test frequencies (1/s): below, near and above the modes of the models used
S_POINTS = (0.05j, 0.3 + 0.8j, 2.0j, 1.0 + 6.0j)

# ------------------------------------------------ CAP of an overdamped short period


def test_cap_of_an_overdamped_short_period_uses_the_product_of_its_roots():
    """Mutation killed: CAP = lambda_fast^2 / (n/alpha) (the faster root taken as omega_sp).

    An overdamped short period (NT-33A FC1 with Cm_q -60, Cm_alphadot -20: two real roots)
    has the equivalent second-order frequency omega^2 = lambda1 * lambda2 (the constant
    term of (s - lambda1)(s - lambda2)). Both sides are computed here without metrics.py:
    the two real eigenvalues of the model's A, and n/alpha = (V/g) q_ss / alpha_ss from the
    constant-speed (alpha, q) equations solved by hand (Cramer's rule)."""
    ac = load_aircraft(DB / "nt-33a.yaml")
    fc = ac.condition("FC1-ND")
    ca = analyse_condition(ac, dataclasses.replace(fc, aero={**fc.aero, "Cm_q": -60.0, "Cm_alphadot": -20.0}))
    assert ca.mode("short_period").form == "real_pair"
    m = ca.models["longitudinal"]
    lam = np.linalg.eigvals(m.A)
    reals = sorted((e.real for e in lam if abs(e.imag) < 1e-9), key=abs)
    assert len(reals) == 2 and abs(reals[1] / reals[0]) > 2  # the mutation changes CAP by that ratio
    (a11, a12), (a21, a22) = m.A[1:3, 1:3]
    b1, b2 = m.B[1:3, 0]
    det = a11 * a22 - a12 * a21
    alpha_ss, q_ss = -(b1 * a22 - a12 * b2) / det, -(a11 * b2 - a21 * b1) / det
    n_alpha = m.V / G0 * q_ss / alpha_ss
    want = reals[0] * reals[1] / n_alpha
    assert cap(ca) == pytest.approx(want, rel=1e-9)


# ------------------------------------------------ engine-out: the dead engine's drag


def test_failed_engine_moment_is_thrust_moment_times_one_plus_drag_factor():
    """Mutation killed: (1 + k) -> (1 - k) in the failed engine's yawing moment.

    By definition (engine_out.py, and the 747 file's drag_yaw_factor 0.1): losing an engine
    of thrust T at y adds +y T, and its windmilling drag adds k times that. Outboard JT9D
    of the 747 file: y 69 ft, T 45,000 lbf, k 0.1 -> 69 * 45000 * 1.1 = 3,415,500 lbf ft."""
    e = Engine(id="4", y=69.0, thrust=45000.0)
    assert engine_moment(e, 300.0, 0.1) == pytest.approx(3_415_500.0, rel=1e-12)
    assert engine_moment(Engine(id="1", y=-69.0, thrust=45000.0), 300.0, 0.1) == pytest.approx(-3_415_500.0, rel=1e-12)
    # over arrays (the sweep's points), the same function; a propeller's thrust eta P / V:
    # 285 hp (a plain number is hp) = 156,750 ft lbf/s at eta 0.8 and y -5.83 ft: -5.83 * 0.8 * 156750 / V * 1.1
    prop = Engine(id="p", y=-5.83, power=285.0, propeller_efficiency=0.8)
    want = [-5.83 * 0.8 * 156_750.0 / 100.0 * 1.1, -5.83 * 0.8 * 156_750.0 / 200.0 * 1.1]
    assert engine_moment(prop, np.array([100.0, 200.0]), 0.1) == pytest.approx(want, rel=1e-12)


def test_engine_out_rudder_grows_with_the_dead_engines_drag():
    """Same mutation, through the whole chain: wings level, the trim is linear in the
    failure moment, so the rudder with k = 0.1 is exactly 1.1 times the rudder with k = 0
    (the (1 - k) mutant gives 0.9)."""
    ac = load_aircraft(DB / "boeing-747-100.yaml")
    fc = ac.condition("FC1")
    rudder = {}
    for k in (0.0, 0.1):
        ca = analyse_condition(ac, dataclasses.replace(fc, engine_out=EngineOut(drag_yaw_factor=k)))
        rudder[k] = compute_metrics(ca, only=frozenset({"engine_out.phi0.delta_r"}))["engine_out.phi0.delta_r"].value
    assert rudder[0.0] != 0
    assert rudder[0.1] / rudder[0.0] == pytest.approx(1.1, rel=1e-9)


# ------------------------------------------------ outputs: heading and normal load factor


@pytest.mark.parametrize("condition", ["FC1", "FC2"])  # alpha0 8.5 and 5.7 deg: the sin(alpha0) p term matters
def test_heading_output_is_the_integral_of_the_body_yaw_rate(condition):
    """Mutation killed: the sign of the heading (psi) output.

    Kinematics, wings level: psi_dot = r_body / cos(theta0), with the stability-axis rates
    r_body = sin(alpha0) p + cos(alpha0) r. So s cos(theta0) psi(s) = sin(alpha0) p(s) +
    cos(alpha0) r(s) for every input; p and r are states (their transfer functions are the
    model's own). Checked at four complex frequencies for both inputs."""
    ac = load_aircraft(DB / "boeing-747-100.yaml")
    ca = analyse_condition(ac, ac.condition(condition))
    m = ca.models["lateral"]
    a0, t0 = m.alpha0, m.theta0
    assert a0 > math.radians(5)
    for inp in m.inputs:
        psi, p, r = (transfer_function(m, inp, out) for out in ("psi", "p", "r"))
        for s in S_POINTS:
            lhs = s * math.cos(t0) * _response(psi, s)
            rhs = math.sin(a0) * _response(p, s) + math.cos(a0) * _response(r, s)
            assert abs(lhs - rhs) <= 1e-7 * max(abs(rhs), 1e-12), (inp, s, lhs, rhs)
    # the sign an engineer checks first: at low frequency the heading rate has the sign of r
    psi, r = transfer_function(m, "rudder", "psi"), transfer_function(m, "rudder", "r")
    s = 0.3j
    assert (_response(psi, s) * s / _response(r, s)).real > 0


@pytest.mark.parametrize("aircraft,condition", [("nt-33a", "FC1-ND"), ("boeing-747-100", "FC2")])
def test_normal_load_factor_output_is_v_over_g_times_flight_path_rate(aircraft, condition):
    """Mutation killed: the n_z output with its alpha_dot term halved.

    Kinematics: gamma = theta - alpha and n_z = (V/g) gamma_dot, so n_z(s) = (V/g) s
    (theta(s) - alpha(s)) for the elevator, theta and alpha being states."""
    ac = load_aircraft(DB / f"{aircraft}.yaml")
    ca = analyse_condition(ac, ac.condition(condition))
    m = ca.models["longitudinal"]
    nz, th, al = (transfer_function(m, "elevator", out) for out in ("nz", "theta", "alpha"))
    for s in S_POINTS:
        want = m.V / G0 * s * (_response(th, s) - _response(al, s))
        assert abs(_response(nz, s) - want) <= 1e-7 * abs(want), (s, _response(nz, s), want)


# ------------------------------------------------ MIL-F-8785C Table X (scan p. 31)

# (classes, categories) -> {controller kind: (Level 1, Level 2, Level 3 maximum force, lbf)}
TABLE_X = {
    (("I", "II-C", "IV"), ("A", "B")): {"stick": (20, 30, 35), "wheel": (40, 60, 70)},
    (("I", "II-C", "IV"), ("C",)): {"stick": (20, 20, 35), "wheel": (20, 20, 70)},
    (("II-L", "III"), ("A", "B")): {"stick": (25, 30, 35), "wheel": (50, 60, 70)},
    (("II-L", "III"), ("C",)): {"stick": (25, 30, 35), "wheel": (25, 30, 70)},
}
# 3.3.4.3: "nor less than the breakout force plus: Level 1 one-fourth, Level 2 one-eighth
# the values in table X, Level 3 zero"
FRACTION = {1: 0.25, 2: 0.125, 3: 0.0}
CONTROLLERS = {"stick": ("centerstick", "sidestick"), "wheel": ("wheel",)}
BREAKOUT = 1.5  # lbf, any value: the minima are relative to it

TABLE_X_ROWS = [
    (cls, cat_, controller, kind, fmax)
    for (classes, cats), kinds in TABLE_X.items()
    for cls in classes
    for cat_ in cats
    for kind, fmax in kinds.items()
    for controller in CONTROLLERS[kind]
]


def _roll_force(cat, cls, cat_, controller, force, required=1):
    ctx = make_ctx(C(cls, cat_, controller=controller), {"roll_force": force, "breakout.roll": BREAKOUT}, required)
    return evaluate_record(cat.record(M + "3.3.4.3"), "levels", ctx)


@pytest.mark.parametrize("cls,cat_,controller,kind,fmax", TABLE_X_ROWS)
def test_table_x_limits_reported_are_the_printed_ones(cat, cls, cat_, controller, kind, fmax):
    """Mutations killed: any Table X maximum or minimum changed, including a limit shared by
    two Levels (Cat C 20/20) whose change a boundary row cannot see. The finding reports
    every Level's limits; they must be the printed maxima and the breakout plus the
    printed fraction of them."""
    f = _roll_force(cat, cls, cat_, controller, 0.5 * (fmax[0] + BREAKOUT))
    assert f["reason"] is None, f
    for level in (1, 2, 3):
        (lim,) = f["limits"][str(level)]
        assert lim["max"] == pytest.approx(fmax[level - 1], rel=1e-12), (level, lim)
        assert lim["min"] == pytest.approx(BREAKOUT + FRACTION[level] * fmax[level - 1], rel=1e-12), (level, lim)


@pytest.mark.parametrize("cls,cat_,controller,kind,fmax", TABLE_X_ROWS)
def test_table_x_minimum_forces_grade(cat, cls, cat_, controller, kind, fmax):
    """Mutation killed: the roll-force minima (the light-force boundaries, untested before).
    On each Level's minimum: that Level; just below it: the next Level."""
    eps = 1e-6
    for level in (1, 2):
        floor = BREAKOUT + FRACTION[level] * fmax[level - 1]
        assert _roll_force(cat, cls, cat_, controller, floor)["level"] == level
        below = _roll_force(cat, cls, cat_, controller, floor - eps)["level"]
        assert below is not None and below > level
    # Level 3: at least the breakout force itself
    assert _roll_force(cat, cls, cat_, controller, BREAKOUT)["level"] is not None
    assert _roll_force(cat, cls, cat_, controller, BREAKOUT - eps)["level"] is None


# ------------------------------------------------ MIL-F-8785C Figures 1-3, CAP lines

# (category, class) -> CAP (min, max) per Level, typed from requirements-reference.md A.2
# (Figs 1-3 of the scan, pp. 14-16): Levels 2 & 3 share the lower line ("Levels 2 & 3").
CAP_LINES = {
    ("A", "IV"): {1: (0.28, 3.6), 2: (0.16, 10.0), 3: (0.16, None)},
    ("B", "III"): {1: (0.085, 3.6), 2: (0.038, 10.0), 3: (0.038, None)},
    ("C", "IV"): {1: (0.16, 3.6), 2: (0.096, 10.0), 3: (0.096, None)},
    ("C", "III"): {1: (0.16, 3.6), 2: (0.096, 10.0), 3: (0.096, None)},
}


@pytest.mark.parametrize("rid", [M + "3.2.2.1.1", "MIL-STD-1797A 4.2.1.2 (CAP)"])  # 1797A reuses the 8785C lines
@pytest.mark.parametrize("category,cls", list(CAP_LINES))
def test_cap_lines_reported_are_the_printed_ones(cat, category, cls, rid):
    """Mutations killed: the Level-3 CAP floors, and the Level-2 floor it shares its value
    with (a Level-3 floor raised up to the Level-2 one grades nothing differently, because
    Level 3 is only consulted when Level 2 fails; the reported limits show it)."""
    wn, n_alpha = 2.0, 10.0  # CAP 0.4
    ctx = make_ctx(C(cls, category), {"cap": wn * wn / n_alpha, "short_period.wn": wn, "n_alpha": n_alpha})
    f = evaluate_record(cat.record(rid), "levels", ctx)
    for level, (lo, hi) in CAP_LINES[(category, cls)].items():
        (lim,) = [x for x in f["limits"][str(level)] if x["metric"] == "cap"]
        assert lim["min"] == pytest.approx(lo, rel=1e-12), (level, lim)
        assert lim.get("max") == (pytest.approx(hi, rel=1e-12) if hi is not None else None), (level, lim)


def test_level_3_cap_floor_grades_when_level_2_fails_on_frequency(cat):
    """Mutation killed: the Level-3 CAP floor of Fig. 1 raised (0.16 -> 0.17). omega_sp 0.4
    rad/s is below the Level-2 floor 0.6, so only Level 3 (CAP >= 0.16, no omega floor) can
    hold: CAP exactly 0.16 (n/alpha 1.0) is Level 3, just below it worse than Level 3."""
    rec = cat.record(M + "3.2.2.1.1")
    for cap_, want in ((0.16, 3), (0.16 * (1 - 1e-6), None)):
        n_alpha = 0.4**2 / cap_
        f = evaluate_record(rec, "levels", make_ctx(C("IV", "A"), {"cap": cap_, "short_period.wn": 0.4, "n_alpha": n_alpha}))
        assert f["level"] == want, (cap_, f["level"])


# ------------------------------------------------ MIL-F-8785C Table IV (and its 1797A copies)

# short-period damping ratio (min, max) per Level, typed from requirements-reference.md A.2
# (Table IV, scan p. 13, V2): Category B shares its maximum 2.00 between Levels 1 and 2
TABLE_IV = {
    ("A", "C"): {1: (0.35, 1.30), 2: (0.25, 2.00), 3: (0.15, None)},
    ("B",): {1: (0.30, 2.00), 2: (0.20, 2.00), 3: (0.15, None)},
}
TABLE_IV_RECORDS = [
    (M + "3.2.2.1.2", cats, cat_) for cats in TABLE_IV for cat_ in cats
] + [
    ("MIL-STD-1797A 4.2.1.2 (damping, Categories A and C)", ("A", "C"), "A"),
    ("MIL-STD-1797A 4.2.1.2 (damping, Categories A and C)", ("A", "C"), "C"),
    ("MIL-STD-1797A 4.2.1.2 (damping, Category B)", ("B",), "B"),
]


@pytest.mark.parametrize("rid,cats,cat_", TABLE_IV_RECORDS)
def test_table_iv_limits_reported_are_the_printed_ones(cat, rid, cats, cat_):
    """Mutation killed (found by the random catalogue experiment): the Category B Level-2
    maximum 2.00 (shared with Level 1, so no grade changes) lowered in the 1797A copy."""
    f = evaluate_record(cat.record(rid), "levels", make_ctx(C("IV", cat_), {"short_period.zeta": 0.7}))
    assert f["reason"] is None and f["level"] == 1, f
    for level, (lo, hi) in TABLE_IV[cats].items():
        (lim,) = f["limits"][str(level)]
        assert lim["min"] == pytest.approx(lo, rel=1e-12), (level, lim)
        assert lim.get("max") == (pytest.approx(hi, rel=1e-12) if hi is not None else None), (level, lim)
