"""Altitude hold (VC-24) and Mach hold (VC-26) of Roskam Part II §11.5.2–11.5.3 on Airplane J,
as the embedded boeing-747-autopilot file carries them.

The book's statements here are qualitative (seed-methods.md: VC-24 and VC-26 are [SEED
qualitative]: the airplane transfer functions are not printed, the gains are read off the
figures' OCR). What is tested, and how:

VC-24 (cruise low, 20,000 ft, M 0.65; the book's condition is not known, see the file):
- [BOOK, qualitative] "the phugoid mode is driven unstable at very low feedback gain": the
  plain h -> elevator loop at K_h = -0.02 deg/ft [OCR-R] (gain +0.02 deg/ft here) has an
  unstable phugoid, and the gain at which it goes unstable is below a tenth of that (a
  threshold chosen here for "very low"; measured 1/25);
- [BOOK, qualitative] the lead-lag (s + 0.1)(s + 0.4)/((s + 2)(s + 3)) stabilises it: stable
  at the operating gain and at every gain up to it;
- remedy (1) of the book, pitch-attitude feedback inside (a cascade): stable.
VC-26 (cruise high, 40,000 ft, M 0.9):
- [BOOK] the phugoid is degenerate (two real roots) at this condition;
- [BOOK, qualitative] the compensator ((s + 1.5)/1.5)(4/(s + 4)) improves the margins; they are
  "satisfactory" with it. Measured here at the design gain 20 rad/Mach: PM 41.5 -> 54.5 deg,
  GM 4.62 -> 4.96 dB. Against the usual 6 dB / 45 deg (MIL-F-9490D, as commonly quoted; not
  checked on a page here) the compensated PM meets 45 deg, the GM does not reach 6 dB;
- NOT reproduced: "the degenerate phugoid is driven unstable" without the compensator. Here the
  uncompensated loop is stable at the design gain; it goes unstable at 34.0 rad/Mach, on the
  short-period branch (1.18 rad/s). The test pins that.

Every number is checked against an independent python-control composition of the loop written
here from the bare model's matrices (control.feedback / stability_margins), to 1e-6.
"""

from __future__ import annotations

import math

import control
import numpy as np
import pytest
from conftest import DB

from workbench.aircraft.loader import load_aircraft
from workbench.dynamics.sas import broken_loop, loop_margins
from workbench.modes.analysis import analyse_condition

LEAD_LAG = ([1.0, 0.5, 0.04], [1.0, 5.0, 6.0])
MACH_COMP = ([4.0, 6.0], [1.5, 6.0])
SERVO = control.tf([20.0], [1.0, 20.0])
K_H = math.radians(0.02)  # rad/ft: the book's |K_h| = 0.02 deg/ft


@pytest.fixture(scope="module")
def ac():
    return load_aircraft(DB / "boeing-747-autopilot.yaml")


def _analysis(ac, cid):
    return analyse_condition(ac, ac.condition(cid))


def _plant(model, row: np.ndarray) -> control.StateSpace:
    return control.ss(model.A, model.B[:, [0]], row[None, :], [[0.0]])


def _altitude_loop(model, comp: bool) -> control.TransferFunction:
    """h/delta_c through the servo (and the lead-lag): V (theta - alpha)/s."""
    hdot = _plant(model, model.V * np.array([0.0, -1.0, 0.0, 1.0]))
    L = control.ss2tf(hdot) * control.tf([1.0], [1.0, 0.0]) * SERVO
    return L * control.tf(*LEAD_LAG) if comp else L


def _mach_loop(model, comp: bool) -> control.TransferFunction:
    mach = _plant(model, np.array([1.0 / model.speed_of_sound, 0.0, 0.0, 0.0]))
    L = control.ss2tf(mach) * SERVO
    return L * control.tf(*MACH_COMP) if comp else L


def _closed_max_re(L, gain: float) -> float:
    """Largest real part of the closed loop delta = gain * L * delta (positive feedback)."""
    return float(max(control.poles(control.feedback(L, gain, sign=+1)).real))


def _critical(L, lo: float, hi: float) -> float:
    """The gain between lo (stable) and hi (unstable) where the closed loop goes unstable."""
    assert _closed_max_re(L, lo) < 0 <= _closed_max_re(L, hi)
    while abs(hi - lo) > 1e-6 * abs(hi):
        mid = 0.5 * (lo + hi)
        lo, hi = (lo, mid) if _closed_max_re(L, mid) >= 0 else (mid, hi)
    return hi


def _match(got: np.ndarray, want: np.ndarray) -> float:
    assert len(got) == len(want)
    left, worst = list(got), 0.0
    for w in want:
        i = int(np.argmin([abs(g - w) for g in left]))
        worst = max(worst, abs(left.pop(i) - w))
    return worst


def _margins(L, gain: float) -> tuple[float, float]:
    """(GM dB, PM deg) of the negative-feedback loop -gain * L, independent of sas.loop_margins."""
    gm, pm, _sm, _wpc, _wgc, _wms = control.stability_margins(-gain * L)
    return 20.0 * math.log10(gm), float(pm)


# ------------------------------------------------------------------ VC-24 altitude hold


def test_altitude_hold_without_the_fix_drives_the_phugoid_unstable(ac):
    ca = _analysis(ac, "altitude-hold-uncompensated")
    model = ca.bare_models["longitudinal"]
    lp = ac.condition("altitude-hold-uncompensated").sas[0]
    assert lp.gain == pytest.approx(K_H, rel=1e-12)
    L = _altitude_loop(model, comp=False)
    # the workbench's closed loop is the independent one
    want = np.asarray(control.poles(control.feedback(L, lp.gain, sign=+1)))
    assert _match(np.linalg.eigvals(ca.models["longitudinal"].A), want) < 1e-9
    assert not ca.modes["longitudinal"].modes["phugoid"].stable
    assert ca.bare_modes["longitudinal"].modes["phugoid"].stable  # the airframe's own phugoid is stable
    # "at very low feedback gain": the critical gain is below a tenth of the operating gain
    crit = _critical(L, 1e-3 * K_H, K_H)
    assert crit < 0.1 * K_H
    assert math.degrees(crit) == pytest.approx(8.1e-4, rel=0.01)  # measured: 8.10e-4 deg/ft, 1/25 of 0.02
    # the workbench's critical gain (margins) is the same crossing
    m = loop_margins(broken_loop(model, [lp], 0), lp.gain)
    assert m["critical_gain"] == pytest.approx(crit, rel=1e-5)


def test_lead_lag_stabilises_the_altitude_hold(ac):
    ca = _analysis(ac, "altitude-hold")
    model = ca.bare_models["longitudinal"]
    lp = ac.condition("altitude-hold").sas[0]
    L = _altitude_loop(model, comp=True)
    want = np.asarray(control.poles(control.feedback(L, lp.gain, sign=+1)))
    got = np.linalg.eigvals(ca.models["longitudinal"].A)
    assert _match(got, want) < 1e-9
    assert max(got.real) < 0
    assert ca.modes["longitudinal"].modes["phugoid"].stable
    # stable at every gain up to the operating one, where the plain loop is unstable above 1/25 of it
    plain = _altitude_loop(model, comp=False)
    for k in np.geomspace(1e-3, 1.0, 13) * K_H:
        assert _closed_max_re(L, k) < 0
    assert _closed_max_re(plain, 0.1 * K_H) > 0
    gm, pm = _margins(L, lp.gain)
    assert gm == pytest.approx(35.17, abs=0.01) and pm == pytest.approx(58.50, abs=0.01)  # measured


def test_attitude_feedback_inside_also_holds_altitude(ac):
    """Remedy (1) of §11.5.2: the altitude error commands a pitch-attitude hold (cascade)."""
    ca = _analysis(ac, "altitude-hold-attitude")
    got = np.linalg.eigvals(ca.models["longitudinal"].A)
    model = ca.bare_models["longitudinal"]
    # theta_ref = g_h h; delta_c = g_t (theta - theta_ref) -> the loop from delta_c to [theta; h]
    rows = np.array([[0.0, 0.0, 0.0, 1.0], [0.0, -model.V, 0.0, model.V]])
    plant = control.ss(model.A, model.B[:, [0]], rows, np.zeros((2, 1))) * SERVO
    g_t, g_h = 0.5, -K_H
    # delta_c = g_t theta - g_t g_h h, the altimeter's integrator the controller's state
    K = control.ss([[0.0]], [[0.0, 1.0]], [[-g_t * g_h]], [[g_t, 0.0]])
    want = np.asarray(control.poles(control.feedback(plant, K, sign=+1)))
    assert _match(got, want) < 1e-9
    assert max(got.real) < 0


# ------------------------------------------------------------------ VC-26 Mach hold


def test_the_cruise_high_phugoid_is_degenerate(ac):
    bare = _analysis(ac, "mach-hold").bare_modes["longitudinal"].modes["phugoid"]
    assert all(abs(z.imag) == 0.0 for z in bare.eigenvalues) and all(z.real < 0 for z in bare.eigenvalues)


@pytest.mark.parametrize(("cid", "comp", "gm_db", "pm_deg"), [
    ("mach-hold-uncompensated", False, 4.616, 41.53),
    ("mach-hold", True, 4.956, 54.46),
])
def test_mach_hold_margins_against_an_independent_loop(ac, cid, comp, gm_db, pm_deg):
    ca = _analysis(ac, cid)
    model = ca.bare_models["longitudinal"]
    lp = ac.condition(cid).sas[0]
    assert lp.gain == -20.0 and lp.gain_unit == "rad/dimensionless"
    L = _mach_loop(model, comp)
    want = np.asarray(control.poles(control.feedback(L, lp.gain, sign=+1)))
    assert _match(np.linalg.eigvals(ca.models["longitudinal"].A), want) < 1e-9
    gm, pm = _margins(L, lp.gain)
    assert gm == pytest.approx(gm_db, abs=0.001) and pm == pytest.approx(pm_deg, abs=0.01)  # measured
    m = loop_margins(broken_loop(model, [lp], 0), lp.gain)
    assert m["gain_margin_db"] == pytest.approx(gm, abs=1e-6) and m["phase_margin_deg"] == pytest.approx(pm, abs=1e-6)


def test_the_compensator_improves_the_mach_hold_margins(ac):
    """[BOOK, qualitative] the compensator fixes the loop, margins 'satisfactory'. Here: both
    margins improve; PM crosses 45 deg with it (41.5 -> 54.5); GM stays under 6 dB (4.6 -> 5.0)."""
    model = _analysis(ac, "mach-hold").bare_models["longitudinal"]
    g0, p0 = _margins(_mach_loop(model, False), -20.0)
    g1, p1 = _margins(_mach_loop(model, True), -20.0)
    assert g1 > g0 and p1 > p0 + 10.0
    assert p0 < 45.0 <= p1
    assert g1 < 6.0  # not 'satisfactory' by a 6 dB criterion: said in the docs, not hidden


def test_uncompensated_mach_hold_is_not_unstable_at_the_design_gain(ac):
    """NOT the book's statement: on this model the uncompensated loop is stable at 20 rad/Mach and
    goes unstable at 34.0 rad/Mach (compensated: 35.4), on the short-period branch; with the
    other sign (speed up -> nose down) the degenerate phugoid's real root goes unstable at once
    (0.143 rad/Mach) -- a sign no compensator fixes, so it is not the book's design case."""
    ca = _analysis(ac, "mach-hold-uncompensated")
    model = ca.bare_models["longitudinal"]
    assert ca.modes["longitudinal"].modes["phugoid"].stable and ca.modes["longitudinal"].modes["short_period"].stable
    L0, L1 = _mach_loop(model, False), _mach_loop(model, True)
    assert _critical(L0, -20.0, -60.0) == pytest.approx(-34.03, abs=0.01)
    assert _critical(L1, -20.0, -60.0) == pytest.approx(-35.39, abs=0.01)
    assert _critical(L0, 0.0, 1.0) == pytest.approx(0.143, abs=0.001)
    # the branch that crosses at -34 rad/Mach is the short period's (about 1.18 rad/s)
    cl = control.poles(control.feedback(L0, -34.1, sign=+1))
    crossing = cl[np.argmax(cl.real)]
    assert abs(crossing.imag) == pytest.approx(1.185, abs=0.01)
