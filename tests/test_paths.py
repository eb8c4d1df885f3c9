"""Path signals and beam geometry (Roskam Part II 11.6-11.8; seed-methods VC-30, VC-40).

The worked examples live in the embedded aircraft_db/boeing-747-approach-autopilot.yaml
(Airplane J approach, the book's coupler networks; their OCR-read values are unverified
there). Every closed loop is checked against an independent python-control composition
written here from the bare airframe's matrices (the kinematics from the equations, the
loops with control.feedback), eigenvalue by eigenvalue to 1e-9 (well-scaled matrices of 9
to 14 states; double precision gives ~1e-12 here). The localizer kinematics are checked
against the exact rotation of the velocity vector to the earth frame.
"""

from __future__ import annotations

import math

import control
import numpy as np
import pytest
import yaml
from conftest import DB

from workbench.aircraft.loader import load_aircraft, parse_aircraft
from workbench.aircraft.loops import Loop
from workbench.dynamics import path
from workbench.dynamics.sas import close, open_loop, path_model, sensor_rows
from workbench.dynamics.step import reference_system, step_summary
from workbench.errors import InputError
from workbench.modes.analysis import analyse_condition

FILE = DB / "boeing-747-approach-autopilot.yaml"
G0 = 32.174  # ft/s^2 (standard gravity, the model's)
SERVO = 20.0  # the file's servos 20/(s + 20)
GS_COMP = ([10.0, 3.0], [1.0, 3.0])  # 10(s + 0.3)/(s + 3)
LOC_COMP = ([5.0, 2.0, 1.0], [1.0, 2.0, 1.0])  # 5(s^2 + 0.4 s + 0.2)/(s^2 + 2 s + 1)


@pytest.fixture(scope="module")
def aircraft():
    return load_aircraft(FILE)


@pytest.fixture(scope="module")
def analyses(aircraft):
    return {c.id: analyse_condition(aircraft, c) for c in aircraft.conditions}


def _match(got: np.ndarray, want: np.ndarray) -> float:
    """Largest distance pairing each wanted root with the nearest unused one got."""
    assert len(got) == len(want)
    left = list(got)
    worst = 0.0
    for w in want:
        i = int(np.argmin([abs(g - w) for g in left]))
        worst = max(worst, abs(left.pop(i) - w))
    return worst


def _siso(num, den) -> control.StateSpace:
    return control.tf2ss(control.tf(num, den))


def _mix(rows: list[list[float]], blocks: list[control.StateSpace]) -> control.StateSpace:
    """sum_j rows[i][j] * blocks[j](input j): a MIMO controller from SISO blocks."""
    return control.ss([], [], [], np.asarray(rows, dtype=float)) * control.append(*blocks)


def _loop(cond, name: str) -> Loop:
    return next(lp for lp in cond.sas if lp.name == name)


# ------------------------------------------------------------------ geometry (VC-40)


@pytest.mark.parametrize(("d", "R"), [(100.0, 20000.0), (-350.0, 6076.115), (872.66, 20000.0), (5.0, 1000.0)])
def test_localizer_error_is_57_3_d_over_R(d, R):
    """Eqn 11.46: lambda = 57.3 d/R deg. 180/pi exactly; the book's 57.3 to its printed three
    digits (half a unit of the last digit: 0.05/57.3 = 8.7e-4 relative)."""
    lam = path.localizer_error_deg(d, R)
    assert lam == math.degrees(d / R)
    assert abs(lam - path.DEG_PER_RAD_BOOK * d / R) <= 0.05 / 57.3 * abs(lam)
    assert path.beam_angle(d, R) == d / R


def test_beam_edge_is_the_half_width():
    """A 5 deg localizer beam (+-2.5 deg): full scale at d = R * 2.5 deg in rad; at 20,000 ft
    872.66 ft, where lambda = 2.5 deg again."""
    R, half = 20000.0, math.radians(2.5)
    d = path.beam_edge(R, half)
    assert d == pytest.approx(872.6646, abs=5e-4)
    assert path.localizer_error_deg(d, R) == pytest.approx(2.5, rel=1e-12)
    # the exact angle asin(d/R) is above by half^2/6 = 3.2e-4 relative (the docstring's figure)
    assert math.asin(d / R) / half - 1.0 == pytest.approx(half**2 / 6.0, rel=1e-3)


def test_localizer_kinematics_against_the_exact_rotation(analyses):
    """y' = V (cos(gamma0) psi + beta - sin(alpha0) phi) is the linearisation of the earth-frame
    cross-track velocity: rotate the body-axis velocity V (cos a cos b, sin b, sin a cos b) by
    the exact direction cosines of (psi, theta0 + dtheta, phi) and take the y component."""
    m = analyses["localizer-hold"].bare_models["lateral"]
    aug = path_model(m, ["localizer_error"])
    assert aug.states[-2:] == ("psi", "localizer_deviation")
    row = aug.A[aug.states.index("localizer_deviation")]
    a0, th0, V = m.alpha0, m.theta0, m.V

    def cross_track(beta: float, phi: float, psi: float) -> float:
        cph, sph, cth, sth, cps, sps = math.cos(phi), math.sin(phi), math.cos(th0), math.sin(th0), math.cos(psi), math.sin(psi)
        # body -> earth (z down): R = Rz(psi) Ry(theta) Rx(phi); y row
        ry = [sps * cth, sps * sth * sph + cps * cph, sps * sth * cph - cps * sph]
        vb = [V * math.cos(a0) * math.cos(beta), V * math.sin(beta), V * math.sin(a0) * math.cos(beta)]
        return sum(r * v for r, v in zip(ry, vb))

    eps = 1e-6
    for k, (b, ph, ps) in enumerate([(eps, 0, 0), (0, eps, 0), (0, 0, eps)]):
        exact = cross_track(b, ph, ps) / eps
        lin = row[[aug.states.index("beta"), aug.states.index("phi"), aug.states.index("psi")][k]]
        assert abs(exact - lin) < 1e-6 * V  # second order in eps
    # and the heading row is the body heading rate the model itself gives for psi
    Ao, _Bo, _Co, _Do = m.output("psi")
    assert np.allclose(aug.A[aug.states.index("psi"), :4], Ao[-1, :4], rtol=0, atol=1e-15)


def test_localizer_error_row_is_the_deviation_over_R(analyses):
    """The loop's lambda sensor: open_loop's y_k of a localizer loop with no filter is
    (1/R) times the localizer deviation state; VC-40 at d = 500 ft, R = 20,000 ft gives
    1.432 deg."""
    m = analyses["localizer-hold"].bare_models["lateral"]
    R = 20000.0
    lp = Loop(name="loc", input="localizer_error", surface="aileron", gain=0.0, beam={"angle": "2.5 deg", "distance": f"{R} ft"})
    sys = open_loop(m, [lp])
    C = np.asarray(sys.C)[0]
    aug = path_model(m, ["localizer_error"])
    x = np.zeros(sys.nstates)
    x[aug.states.index("localizer_deviation")] = 500.0  # the airframe block's states come first
    lam = float(C @ x)
    assert lam == pytest.approx(500.0 / R, rel=1e-12)
    assert math.degrees(lam) == pytest.approx(57.3 * 500.0 / R, rel=8.7e-4)
    assert sensor_rows(aug, "localizer_error")[0][aug.states.index("localizer_deviation")] == 1.0


# ------------------------------------------------------------------ glideslope (VC-30)


def _scaled_first(num, den, k: float) -> control.StateSpace:
    """k * num/den with k applied at the input (the state is driven by k * input): a
    time-varying k then scales the measured signal itself, as the receiver does (d/R)."""
    c = _siso(num, den)
    return control.ss(c.A, np.asarray(c.B) * k, c.C, np.asarray(c.D) * k)


def _glideslope_independent(m, gains: dict, R: float, comp=GS_COMP, scale_first: bool = True) -> control.StateSpace:
    """Autothrottle (u -> servo 20 -> engine K_T c/(s + c), sensor 1/(s + 1)), pitch attitude
    hold (servo 20) and the glideslope coupler theta_ref = g_gs C(s) d/R, d' = V (theta - alpha):
    control.feedback (positive) of [u, theta, d] over [elevator, throttle]."""
    ia, it = m.states.index("alpha"), m.states.index("theta")
    n = 4
    A = np.zeros((n + 1, n + 1))
    A[:n, :n] = m.A
    A[n, it], A[n, ia] = m.V, -m.V
    B = np.zeros((n + 1, 2))
    B[:n, 0] = m.B[:, m.inputs.index("elevator")]
    B[:n, 1] = m.thrust.b  # x' per lbf of thrust (the model's X_T, M_T column)
    C = np.zeros((3, n + 1))
    C[0, m.states.index("u")], C[1, it], C[2, n] = 1.0, 1.0, 1.0
    plant = control.ss(A, B, C, np.zeros((3, 2)))
    c = 1.0 / 5.0  # spool-up 5 s
    servo = _siso([SERVO], [1.0, SERVO])
    engine = _siso([234858.0 * c], [1.0, c])
    G = plant * control.append(servo, servo * engine)
    g_u, g_th, g_gs = gains["autothrottle"], gains["pitch attitude hold"], gains["glideslope coupler"]
    k = -g_th * g_gs / R
    coupler = _scaled_first(comp[0], comp[1], k) if scale_first else _siso(np.multiply(comp[0], k), comp[1])
    blocks = [_siso([g_u], [1.0, 1.0]), _siso([g_th], [1.0]), coupler]
    K = _mix([[0, 1, 1], [1, 0, 0]], blocks)  # [elevator; throttle] from [u, theta, d]
    return control.feedback(G, K, sign=+1)


def _gs_gains(cond) -> dict:
    return {lp.name: lp.gain for lp in cond.sas}


def test_glideslope_hold_matches_an_independent_composition(aircraft, analyses):
    ca = analyses["glideslope-hold"]
    cond = aircraft.condition("glideslope-hold")
    coupler = _loop(cond, "glideslope coupler")
    assert coupler.beam.distance == pytest.approx(5 * 6076.115, rel=1e-6)  # 5 nm slant range
    assert coupler.beam.angle == pytest.approx(math.radians(2.5), rel=1e-12)
    want = control.poles(_glideslope_independent(ca.bare_models["longitudinal"], _gs_gains(cond), coupler.beam.distance))
    got = np.linalg.eigvals(ca.models["longitudinal"].A)
    assert _match(got, want) < 1e-9
    assert max(got.real) < 0  # stable at 5 nm with the design gain


def _gs_loops(cond, gain=None, comp=True, R=None) -> list[Loop]:
    out = []
    for lp in cond.sas:
        if lp.name == "glideslope coupler":
            upd: dict = {}
            if gain is not None:
                upd["gain"] = gain
            if not comp:
                upd["compensator"] = None
            if R is not None:
                upd["beam"] = lp.beam.model_copy(update={"distance": R})
            lp = lp.model_copy(update=upd)
        out.append(lp)
    return out


def test_the_loop_gain_is_gain_over_R(aircraft, analyses):
    """Gamma = d/R: the closed loop depends on gain/R only, so doubling both leaves every
    root, and the critical range doubles with the gain (bisection to 1e-6: 1e-5 here)."""
    m = analyses["glideslope-hold"].bare_models["longitudinal"]
    cond = aircraft.condition("glideslope-hold")
    R = _loop(cond, "glideslope coupler").beam.distance
    a = np.linalg.eigvals(close(m, _gs_loops(cond, -10.0, R=R)).model.A)
    b = np.linalg.eigvals(close(m, _gs_loops(cond, -20.0, R=2 * R)).model.A)
    assert _match(a, b) < 1e-9
    r1 = path.critical_range(m, _gs_loops(cond, -10.0), 2, 10.0)
    r2 = path.critical_range(m, _gs_loops(cond, -20.0), 2, 10.0)
    assert r1 is not None and r2 is not None
    assert r2 / r1 == pytest.approx(2.0, rel=1e-5)


def _independent_critical_range(m, gains: dict, R0: float, comp) -> float:
    """Bisection on R of the independent composition's largest real part (scan first)."""
    def unstable(R: float) -> bool:
        return bool(max(control.poles(_glideslope_independent(m, gains, R, comp)).real) >= 0)

    grid = np.geomspace(R0, 10.0, 40)
    prev = R0
    for R in grid[1:]:
        if unstable(float(R)):
            hi, lo = prev, float(R)
            while hi - lo > 1e-7 * hi:
                mid = 0.5 * (hi + lo)
                hi, lo = (hi, mid) if unstable(mid) else (mid, lo)
            return 0.5 * (hi + lo)
        prev = float(R)
    raise AssertionError("no crossing")


def _critical_branch(m, loops, index: int, r_crit: float, R: float) -> complex:
    """The root pair that crosses Re s = 0 at r_crit, followed back to R (1 % steps)."""
    split = path.range_split(m, loops, index)
    roots = path.frozen_roots(split, r_crit * (1 + 1e-9))
    z = complex(roots[np.argmax(roots.real)])
    z = complex(z.real, abs(z.imag))
    for r in np.geomspace(r_crit, R, 400)[1:]:
        roots = path.frozen_roots(split, float(r))
        z = complex(roots[int(np.argmin(np.abs(roots - z)))])
    return z


def test_vc30_glideslope_near_the_transmitter(aircraft, analyses):
    """VC-30 [SEED qualitative, OCR]: "the loop becomes critical as R shrinks"; at 5 nm the
    10(s + 0.3)/(s + 3) compensator "improves the critical branch" (design gain 10).

    What the physics of this model gives (gain -10 rad/rad = the book's 10 deg/deg). The
    critical branch is the root pair that reaches Re s = 0 as R shrinks, followed back to 5 nm:
    - every coupler loses stability at a finite range (critical as R shrinks): confirmed;
    - at 5 nm the compensated coupler and the pure gain 10 are both stable: the book's reading
      "uncompensated unstable at 5 nm" is NOT reproduced at gain 10 (a pure gain is unstable at
      5 nm only above ~127);
    - against a pure gain of the same high-frequency gain (100) the compensator improves the
      critical branch at 5 nm by every measure (zeta 0.35 against 0.08, decay rate 0.30 against
      0.04 1/s) and moves the critical range in from 3.9 nm to 0.55 nm: confirmed in that sense;
    - against a pure gain of the same low-frequency gain (10) the branch decays faster (0.30
      against 0.12 1/s) but with slightly less damping ratio (0.354 against 0.382), and the
      compensated loop goes critical at a larger range (0.55 nm against 0.39 nm).
    The critical ranges are checked against an independent bisection on the python-control
    composition (1e-5)."""
    m = analyses["glideslope-hold"].bare_models["longitudinal"]
    cond = aircraft.condition("glideslope-hold")
    R5 = _loop(cond, "glideslope coupler").beam.distance
    gains = _gs_gains(cond)
    assert gains["glideslope coupler"] == -10.0
    comp = _gs_loops(cond)
    bare = _gs_loops(cond, comp=False)
    bare100 = _gs_loops(cond, gain=-100.0, comp=False)
    r_comp = path.critical_range(m, comp, 2, 10.0)
    r_bare = path.critical_range(m, bare, 2, 10.0)
    r_bare100 = path.critical_range(m, bare100, 2, 10.0)
    assert r_comp is not None and r_bare is not None and r_bare100 is not None
    assert r_comp < R5 and r_bare < R5 and r_bare100 < R5  # all stable at 5 nm
    assert r_comp == pytest.approx(_independent_critical_range(m, gains, R5, GS_COMP), rel=1e-5)
    assert r_bare == pytest.approx(_independent_critical_range(m, gains, R5, ([1.0], [1.0])), rel=1e-5)
    g100 = {**gains, "glideslope coupler": -100.0}
    assert r_bare100 == pytest.approx(_independent_critical_range(m, g100, R5, ([1.0], [1.0])), rel=1e-5)
    # the critical branch at 5 nm: better damped with the compensator
    z_comp = _critical_branch(m, comp, 2, r_comp, R5)
    z_bare = _critical_branch(m, bare, 2, r_bare, R5)
    z_100 = _critical_branch(m, bare100, 2, r_bare100, R5)
    zeta = {k: -z.real / abs(z) for k, z in (("comp", z_comp), ("bare", z_bare), ("bare100", z_100))}
    assert zeta["comp"] > 4.0 * zeta["bare100"] and -z_comp.real > 4.0 * -z_100.real
    assert -z_comp.real > 2.0 * -z_bare.real  # faster than the pure gain 10 ...
    assert zeta["comp"] < zeta["bare"]  # ... though not better damped (the docstring)
    assert r_bare < r_comp < r_bare100 / 5.0


def test_glideslope_capture_with_the_range_shrinking(aircraft, analyses):
    """Capture from 100 ft above the beam at 5 nm, R(t) = R0 - V cos(2.5 deg) t down to 500 ft:
    scipy's DOP853 on (A0 + A1/R(t)) x against an independent fixed-step RK4 (dt 0.01 s) on the
    python-control composition with 1/R(t) at the receiver (before the coupler's filter; the
    independent system is affine in 1/R too). Agreement 1e-3 ft on 100 ft (RK4 at 0.01 s and
    the linear read-out between its steps: ~1e-5 ft measured). The same composition with 1/R
    applied after the filter differs by more than 0.5 ft: the test sees where the 1/R acts.
    The deviation is captured (below 10 %) well before the frozen loop goes unstable."""
    m = analyses["glideslope-hold"].bare_models["longitudinal"]
    cond = aircraft.condition("glideslope-hold")
    loops = list(cond.sas)
    cap = path.capture(m, loops, 2, 100.0, 500.0)
    vg = m.V * math.cos(math.radians(2.5))
    assert cap.ground_speed == pytest.approx(vg, rel=1e-12)
    assert cap.range[0] == loops[2].beam.distance and cap.range[-1] == pytest.approx(500.0, rel=1e-9)
    gains = _gs_gains(cond)
    R0 = loops[2].beam.distance
    ref = _rk4_capture(m, gains, R0, vg, cap.time, scale_first=True)
    assert np.max(np.abs(ref - cap.deviation)) < 1e-3
    late = _rk4_capture(m, gains, R0, vg, cap.time, scale_first=False)
    assert np.max(np.abs(late - cap.deviation)) > 0.5
    assert cap.critical_range is not None and cap.critical_time is not None
    assert cap.critical_time == pytest.approx((R0 - cap.critical_range) / vg, rel=1e-12)
    before = cap.range > 2 * cap.critical_range
    assert np.min(np.abs(cap.deviation[before])) < 10.0
    assert np.allclose(cap.angle, cap.deviation / cap.range, rtol=1e-15)


def _rk4_capture(m, gains: dict, R0: float, vg: float, t_out: np.ndarray, scale_first: bool) -> np.ndarray:
    """d(t) of the independent composition from d(0) = 100 ft, fixed-step RK4 (0.01 s)."""
    # the independent closed loop is affine in 1/R as well: A(u) = A0 + u A1 from two u
    a1 = np.asarray(_glideslope_independent(m, gains, 1.0, scale_first=scale_first).A)
    a2 = np.asarray(_glideslope_independent(m, gains, 2.0, scale_first=scale_first).A)
    A1 = 2.0 * (a1 - a2)
    A0 = a1 - A1
    sysi = _glideslope_independent(m, gains, R0, scale_first=scale_first)
    # the d state of the independent system: the state its output d reads
    Ci = np.asarray(sysi.C)[2]
    i_d = int(np.argmax(np.abs(Ci)))
    assert Ci[i_d] == 1.0 and np.count_nonzero(Ci) == 1
    assert np.allclose(np.asarray(sysi.A), A0 + A1 / R0, atol=1e-12)
    x = np.zeros(A0.shape[0])
    x[i_d] = 100.0
    dt, t = 0.01, 0.0
    f = lambda t, x: (A0 + A1 / (R0 - vg * t)) @ x  # noqa: E731
    samples = {}
    k_next = 0
    while k_next < len(t_out):
        while t_out[k_next] <= t + 1e-9:
            samples[k_next] = x[i_d] + (t_out[k_next] - t) * f(t, x)[i_d]  # within one RK4 step: linear
            k_next += 1
            if k_next == len(t_out):
                break
        h = dt
        k1 = f(t, x)
        k2 = f(t + h / 2, x + h / 2 * k1)
        k3 = f(t + h / 2, x + h / 2 * k2)
        k4 = f(t + h, x + h * k3)
        x, t = x + h / 6 * (k1 + 2 * k2 + 2 * k3 + k4), t + h
    return np.array([samples[k] for k in range(len(t_out))])


# ------------------------------------------------------------------ heading hold


def _lateral_independent(m, loops: dict[str, Loop], with_localizer: bool) -> control.StateSpace:
    """Yaw damper (body r -> washout 3 s -> rudder servo 20), roll damper (body p) and bank
    hold (phi) -> one aileron servo 20, heading hold phi_ref = g_psi (psi - psi_ref) and, with the localizer, psi_ref =
    g_loc C(s) y/R; psi' = r_body/cos(theta0), y' = V (cos(gamma0) psi + beta - sin(alpha0) phi)."""
    sa, ca_, ct = math.sin(m.alpha0), math.cos(m.alpha0), math.cos(m.theta0)
    ib, ip, ir, iphi = (m.states.index(s) for s in ("beta", "p", "r", "phi"))
    n = 4
    A = np.zeros((n + 2, n + 2))
    A[:n, :n] = m.A
    A[n, ip], A[n, ir] = sa / ct, ca_ / ct
    A[n + 1, ib], A[n + 1, iphi], A[n + 1, n] = m.V, -m.V * sa, m.V * math.cos(m.gamma0)
    B = np.zeros((n + 2, 2))
    B[:n] = m.B[:, [m.inputs.index("aileron"), m.inputs.index("rudder")]]
    C = np.zeros((6, n + 2))
    C[0, ip], C[0, ir] = sa, ca_  # body yaw rate
    C[1, iphi], C[2, n], C[3, n + 1], C[4, ib] = 1.0, 1.0, 1.0, 1.0  # phi, psi, y; beta (read only)
    C[5, ip], C[5, ir] = ca_, -sa  # body roll rate
    servo = _siso([SERVO], [1.0, SERVO])
    G = control.ss(A, B, C, np.zeros((6, 2))) * control.append(servo, servo)
    yd, bank, hdg = loops["yaw damper"], loops["bank angle hold"], loops["heading hold"]
    blocks = [_siso([yd.gain * 3.0, 0.0], [3.0, 1.0]), _siso([bank.gain], [1.0]), _siso([-bank.gain * hdg.gain], [1.0])]
    rows = [[0, 1, 1, 0, 0, 1], [1, 0, 0, 0, 0, 0]]
    if with_localizer:
        loc = loops["localizer coupler"]
        k = bank.gain * hdg.gain * loc.gain / loc.beam.distance
        blocks.append(_siso(np.multiply(LOC_COMP[0], k), LOC_COMP[1]))
        rows = [[0, 1, 1, 1, 0, 1], [1, 0, 0, 0, 0, 0]]
    else:
        blocks.append(_siso([0.0], [1.0]))
    blocks.append(_siso([0.0], [1.0]))  # beta is not fed back
    blocks.append(_siso([loops["roll damper"].gain], [1.0]))
    K = _mix(rows, blocks)  # [aileron; rudder] from [r_b, phi, psi, y, beta, p_b]
    return control.feedback(G, K, sign=+1)


def test_heading_hold_matches_an_independent_composition(aircraft, analyses):
    ca = analyses["heading-hold"]
    loops = {lp.name: lp for lp in aircraft.condition("heading-hold").sas}
    sys = _lateral_independent(ca.bare_models["lateral"], loops, with_localizer=False)
    want = control.poles(sys)
    got = np.linalg.eigvals(ca.models["lateral"].A)
    # the independent system carries the unused cross-track integrator (one extra root at 0);
    # the workbench gives the roll damper and the bank hold a servo each (one extra at -20)
    got = np.append(got, 0.0)
    want = np.append(want, -SERVO)
    assert _match(got, want) < 1e-9
    assert max(np.linalg.eigvals(ca.models["lateral"].A).real) < 0


def test_heading_step_and_the_coordinated_turn(aircraft, analyses):
    """A heading-reference step: the workbench's psi response equals the independent one
    (1e-9 on the samples; the composition's reference enters as psi_ref), settles on the
    reference (an integrator in the loop: no steady error). The turn: bank hold alone holding
    phi, the steady heading rate per bank is the STD psi' = (g/U1) phi within the sideslip
    the uncoordinated linear turn keeps (tolerance from the model's own beta_ss)."""
    ca = analyses["heading-hold"]
    m = ca.bare_models["lateral"]
    cond = aircraft.condition("heading-hold")
    lat = [lp for lp in cond.sas if lp.axis == "lateral"]
    i = [lp.name for lp in lat].index("heading hold")
    st = step_summary(m, lat, i)
    assert st["evaluated"] and st["output"] == "psi" and st["reference"]["unit"] == "rad"
    assert st["steady_state_value"]["value"] == pytest.approx(1.0, abs=1e-9)
    ws = reference_system(m, lat, i)
    # independent: psi_ref enters phi_ref = g_psi (psi - psi_ref): a column -g_phi*(-g_psi) on aileron
    loops = {lp.name: lp for lp in cond.sas}
    sysi = _lateral_independent(m, loops, with_localizer=False)
    bank, hdg = loops["bank angle hold"], loops["heading hold"]
    col = np.asarray(sysi.B)[:, 0] * (bank.gain * hdg.gain)  # psi_ref -> aileron command gain g_phi g_psi
    ref_i = control.ss(sysi.A, col[:, None], np.asarray(sysi.C)[[2]], [[0.0]])
    t = np.linspace(0.0, 60.0, 601)
    yw = np.asarray(control.step_response(ws, timepts=t).outputs).reshape(-1)
    yi = np.asarray(control.step_response(ref_i, timepts=t).outputs).reshape(-1)
    assert np.max(np.abs(yw - yi)) < 1e-9
    # the steady turn: bank hold (and the washed-out yaw damper) with phi_ref; heading gain 0
    no_hdg = {**loops, "heading hold": hdg.model_copy(update={"gain": 0.0})}
    s0 = _lateral_independent(m, no_hdg, with_localizer=False)
    bank_only = control.ss(s0.A, (np.asarray(s0.B)[:, 0] * -bank.gain)[:, None], np.eye(s0.nstates), np.zeros((s0.nstates, 1)))
    del sysi
    # steady state with the heading and cross-track integrators excluded (nothing reads them)
    A = np.asarray(bank_only.A)
    b = np.asarray(bank_only.B)[:, 0]
    Cs = np.asarray(s0.C)
    i_psi, i_y = (int(np.argmax(np.abs(Cs[k]))) for k in (2, 3))
    i_phi = int(np.argmax(np.abs(Cs[1])))
    keep = [k for k in range(A.shape[0]) if k not in (i_psi, i_y)]
    xs = np.linalg.solve(A[np.ix_(keep, keep)], -b[keep])
    x = np.zeros(A.shape[0])
    x[keep] = xs
    psi_rate = float(A[i_psi] @ x)
    phi_ss = float(x[i_phi])
    # beta: the airframe's first state; find it as the state whose row is the model's beta row
    i_beta = int(np.argmax(np.abs(Cs[4])))
    beta_ss = float(x[i_beta])
    ratio = psi_rate / phi_ss
    std = G0 / m.V
    # the linear side-force balance r = (g/V) phi + (Y_beta/V) beta (+ alpha0 geometry):
    # the STD turn rate is off by the sideslip term; allow |Y_beta beta|/(g phi) + 2 % geometry
    Y_beta_over_V = m.A[m.states.index("beta"), m.states.index("beta")]
    allow = abs(Y_beta_over_V * beta_ss / (std * phi_ss)) + 0.02
    assert abs(ratio / std - 1.0) <= allow
    assert phi_ss == pytest.approx(1.0, rel=0.2)  # the bank loop holds its reference (type 0)


# ------------------------------------------------------------------ localizer hold


def test_localizer_hold_matches_an_independent_composition(aircraft, analyses):
    ca = analyses["localizer-hold"]
    loops = {lp.name: lp for lp in aircraft.condition("localizer-hold").sas}
    sys = _lateral_independent(ca.bare_models["lateral"], loops, with_localizer=True)
    got = np.linalg.eigvals(ca.models["lateral"].A)
    want = np.append(control.poles(sys), -SERVO)  # the workbench's two aileron servos: one extra at -20
    assert _match(got, want) < 1e-9
    assert max(got.real) < 0


def _loc_loops(cond, K_per_ft: float, R: float, comp: bool = True) -> list[Loop]:
    out = []
    for lp in cond.sas:
        if lp.axis != "lateral":
            continue
        if lp.name == "localizer coupler":
            lp = lp.model_copy(update={
                "gain": -K_per_ft * R, "beam": lp.beam.model_copy(update={"distance": R}),
                **({} if comp else {"compensator": None}),
            })
        out.append(lp)
    return out


def test_localizer_design_gain_per_foot_of_range(aircraft, analyses):
    """The book's design gains 1e-4 to 2e-4 (OCR) read as the coupler gain per foot of range
    K = K_c/R: the closed loop is the same at every R for one K (1e-9), stable across the
    range at both gains, and the network 5(s^2 + 0.4 s + 0.2)/(s^2 + 2 s + 1) lets it fly
    closer to the transmitter than a pure gain (critical range smaller)."""
    m = analyses["localizer-hold"].bare_models["lateral"]
    cond = aircraft.condition("localizer-hold")
    for K in (1e-4, 2e-4):
        roots = [np.linalg.eigvals(close(m, _loc_loops(cond, K, R)).model.A) for R in (10000.0, 20000.0, 40000.0)]
        assert _match(roots[0], roots[1]) < 1e-9 and _match(roots[0], roots[2]) < 1e-9
        assert max(roots[0].real) < 0
        loops = _loc_loops(cond, K, 20000.0)
        idx = [lp.name for lp in loops].index("localizer coupler")
        r_comp = path.critical_range(m, loops, idx, 10.0)
        r_bare = path.critical_range(m, _loc_loops(cond, K, 20000.0, comp=False), idx, 10.0)
        assert r_comp is not None and r_bare is not None
        assert r_comp < r_bare < 20000.0


def test_localizer_capture(aircraft, analyses):
    """From 500 ft right of the centreline at 20,000 ft (lambda 1.43 deg, inside the 2.5 deg
    half-width) with R shrinking at V: captured below 5 % before the frozen loop goes
    unstable; the time of the crossing is (R0 - R_crit)/V."""
    m = analyses["localizer-hold"].bare_models["lateral"]
    cond = aircraft.condition("localizer-hold")
    loops = [lp for lp in cond.sas if lp.axis == "lateral"]
    idx = [lp.name for lp in loops].index("localizer coupler")
    cap = path.capture(m, loops, idx, 500.0, 300.0)
    assert cap.ground_speed == m.V
    assert math.degrees(cap.angle[0]) == pytest.approx(57.3 * 500.0 / 20000.0, rel=8.7e-4)
    assert abs(cap.angle[0]) < math.radians(2.5)
    assert cap.critical_range is not None
    before = cap.range > 1.5 * cap.critical_range
    assert np.min(np.abs(cap.deviation[before])) < 25.0
    assert cap.critical_time == pytest.approx((20000.0 - cap.critical_range) / m.V, rel=1e-12)


# ------------------------------------------------------------------ the beam key


def _with_loop(extra: dict):
    data = yaml.safe_load(FILE.read_text())
    cond = next(c for c in data["conditions"] if c["id"] == "glideslope-hold")
    cond["sas"] = [cond["sas"][1], {"name": "probe", "target": "pitch attitude hold", "gain": -1.0, **extra}]
    return parse_aircraft(yaml.safe_dump(data, sort_keys=False), "paths.yaml")


@pytest.mark.parametrize(
    ("extra", "message"),
    [
        ({"input": "glideslope_error"}, r"key 'sas\.1'.*beam: a loop on 'glideslope_error' needs beam"),
        ({"input": "theta", "beam": {"angle": "2.5 deg", "distance": "5 nmi"}}, r"key 'sas\.1'.*beam: only a loop on"),
        ({"input": "glideslope_deviation", "beam": {"angle": "2.5 deg", "distance": "1000 ft"}}, r"key 'sas\.1'.*beam: only"),
        ({"input": "glideslope_error", "beam": {"angle": "-2.5 deg", "distance": "1000 ft"}}, r"beam\.angle.*must be positive"),
        ({"input": "glideslope_error", "beam": {"angle": "2.5 deg", "distance": "0 ft"}}, r"beam\.distance.*must be positive"),
        ({"input": "glideslope_error", "beam": {"angle": "60 deg", "distance": "1 nmi"}}, r"beam.*below 45 deg"),
        ({"input": "glideslope_error", "beam": {"angle": "2.5 deg", "distance": "3 kg"}}, r"beam\.distance"),
        ({"input": "glideslope_error", "beam": {"angle": "2.5 deg", "range": "1 nmi"}}, r"beam\.(range|distance)"),
    ],
)
def test_beam_errors_are_one_line_and_name_the_key(extra, message):
    with pytest.raises(InputError, match=message) as info:
        _with_loop(extra)
    assert "\n" not in str(info.value)
    assert "condition 'glideslope-hold'" in str(info.value)


def test_lateral_path_signal_on_a_longitudinal_target_is_refused():
    with pytest.raises(InputError, match=r"a cascade stays in one axis") as info:
        _with_loop({"input": "localizer_error", "beam": {"angle": "2.5 deg", "distance": "1 nmi"}})
    assert "\n" not in str(info.value)


def test_embedded_file_steps_are_evaluated(aircraft, analyses):
    """Every path loop's step response is computed (a stable closed loop, units on it)."""
    for cid, name, unit in (("glideslope-hold", "glideslope coupler", "rad"), ("heading-hold", "heading hold", "rad"),
                            ("localizer-hold", "localizer coupler", "rad")):
        cond = aircraft.condition(cid)
        lp = _loop(cond, name)
        loops = [x for x in cond.sas if x.axis == lp.axis]
        st = step_summary(analyses[cid].bare_models[lp.axis], loops, loops.index(lp))
        assert st["evaluated"], st.get("note")
        assert st["reference"]["unit"] == unit
