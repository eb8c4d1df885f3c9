"""Control stick steering of an inherently unstable airplane (Roskam Part II §11.5.4, Figs
11.56–11.59; seed-methods VC-27) on an INVENTED stand-in: the example file
aircraft_db/examples/a-4d-aft-cg-stick-steering.yaml (not embedded: invented data stay out of
the database, its audits and its invariants), the A-4D's FC1 (CR-96008) with the c.g. moved 1.5 ft aft until
M_w > 0 (C_m_alpha > 0). The book's own airplane (Part I Table 5.5) is not available, so the
book's GM = 19 dB and PM = 45 deg are NOT claimed here.

What is tested, each against an independent python-control computation written here in the
book's form (rate gyro K_rg on q, integrating servo 1/s, servo 40/(s + 40)), not the file's
theta realisation of it:
- the c.g. shift is the formula the file states, and it makes the airframe unstable;
- [BOOK, qualitative] "the loop stabilizes the airplane": closed-loop roots all stable at the
  book's K_rg = 0.5 and 1.0 deg/deg/s;
- [BOOK, qualitative] "conditionally stable": a gain margin both down (to the lower critical
  gain, where the unstable airframe returns) and up (where the servo and short period go);
  measured: stable for 0.2076 < K_rg < 4.776 deg/deg/s; at 0.5: GM -7.64 / +19.60 dB,
  PM 13.7 deg; at 1.0: GM -13.66 / +13.58 dB, PM 13.2 deg.
"""

from __future__ import annotations

import control
import numpy as np
import pytest
import yaml
from conftest import DB

from workbench.aircraft.loader import load_aircraft
from workbench.dynamics.sas import broken_loop, loop_margins
from workbench.modes.analysis import analyse_condition

FILE = DB / "examples" / "a-4d-aft-cg-stick-steering.yaml"  # not embedded: invented data


@pytest.fixture(scope="module")
def ac():
    return load_aircraft(FILE)


def _book_form(model) -> control.TransferFunction:
    """q/delta_e times the integrating servo 1/s and the 40 rad/s servo."""
    q = control.ss(model.A, model.B[:, [0]], np.array([[0.0, 0.0, 1.0, 0.0]]), [[0.0]])
    return control.ss2tf(q) * control.tf([1.0], [1.0, 0.0]) * control.tf([40.0], [1.0, 40.0])


def _max_re(L, k: float) -> float:
    poles = np.asarray(control.poles(control.feedback(L, k, sign=+1)))
    # the servo integrator's root at the origin is cancelled by q/delta_e's zero (|s| ~ 1e-15)
    return float(max(p.real for p in poles if abs(p) > 1e-9))


def test_the_cg_shift_is_the_stated_formula_and_destabilises():
    base = yaml.safe_load((DB / "a-4d.yaml").read_text())["conditions"][0]["dimensional"]
    moved = yaml.safe_load(FILE.read_text())["conditions"][0]["dimensional"]
    m, iyy, dx = 17578.0 / 32.174, 25900.0, 1.5
    for key, z in (("M_w", "Z_w"), ("M_u", "Z_u"), ("M_de", "Z_de")):
        assert moved[key]["value"] == pytest.approx(base[key] - dx * base[z] * m / iyy, abs=1e-6)
        assert moved[key]["estimated"].startswith("INVENTED")
    assert moved["M_w"]["value"] > 0 > base["M_w"]  # statically unstable, from stable
    for key in set(base) - {"M_w", "M_u", "M_de"}:
        assert moved[key] == base[key]


@pytest.mark.parametrize(("cid", "k_rg"), [("aft-cg-krg-0.5", 0.5), ("aft-cg-krg-1.0", 1.0)])
def test_stick_steering_stabilises_the_unstable_airplane(ac, cid, k_rg):
    ca = analyse_condition(ac, ac.condition(cid))
    model = ca.bare_models["longitudinal"]
    assert max(np.linalg.eigvals(model.A).real) > 0.3  # bare: divergent (0.342 +- 0.276j)
    lp = ac.condition(cid).sas[0]
    assert lp.gain == k_rg and lp.input == "theta"
    L = _book_form(model)
    want = [p for p in np.asarray(control.poles(control.feedback(L, k_rg, sign=+1))) if abs(p) > 1e-9]
    got = np.linalg.eigvals(ca.models["longitudinal"].A)
    assert len(got) == len(want)
    left = list(got)
    for w in want:
        i = int(np.argmin([abs(x - w) for x in left]))
        assert abs(left.pop(i) - w) < 1e-8
    assert max(got.real) < 0
    assert all(mode.stable for mode in ca.modes["longitudinal"].modes.values())


def _critical(L, lo: float, hi: float) -> float:
    """Bisection for the crossing between a stable gain and an unstable one."""
    s_lo = _max_re(L, lo) < 0
    assert s_lo != (_max_re(L, hi) < 0)
    while abs(hi - lo) > 1e-7:
        mid = 0.5 * (lo + hi)
        if (_max_re(L, mid) < 0) == s_lo:
            lo = mid
        else:
            hi = mid
    return 0.5 * (lo + hi)


@pytest.mark.parametrize(("cid", "gm_down", "gm_up", "pm"), [
    ("aft-cg-krg-0.5", -7.635, 19.601, 13.66),
    ("aft-cg-krg-1.0", -13.656, 13.581, 13.18),
])
def test_conditionally_stable_with_margins_both_ways(ac, cid, gm_down, gm_up, pm):
    ca = analyse_condition(ac, ac.condition(cid))
    model = ca.bare_models["longitudinal"]
    lp = ac.condition(cid).sas[0]
    L = _book_form(model)
    k_low = _critical(L, 0.01, lp.gain)
    k_high = _critical(L, lp.gain, 20.0)
    assert k_low == pytest.approx(0.20759, abs=1e-4) and k_high == pytest.approx(4.7756, abs=1e-3)  # measured
    # the margins of the book form (python-control, every crossover) are the bisection's
    gms, pms, _sm, _wpc, _wgc, _wms = control.stability_margins(-lp.gain * L, returnall=True)
    gms_db = sorted(20.0 * np.log10(np.asarray(gms)))
    assert gms_db[0] == pytest.approx(20.0 * np.log10(k_low / lp.gain), abs=1e-3)
    assert gms_db[-1] == pytest.approx(20.0 * np.log10(k_high / lp.gain), abs=1e-3)
    assert gms_db[0] == pytest.approx(gm_down, abs=0.002) and gms_db[-1] == pytest.approx(gm_up, abs=0.002)
    assert gms_db[0] < 0 < gms_db[-1]  # conditionally stable: the gain may neither fall nor rise far
    phase = [p for p in np.asarray(pms) if p > 0]
    assert min(phase) == pytest.approx(pm, abs=0.01)
    # the workbench reports the nearer of the two gain margins and the same phase margin
    m = loop_margins(broken_loop(model, [lp], 0), lp.gain)
    nearer = min(gms_db, key=abs)
    assert m["gain_margin_db"] == pytest.approx(nearer, abs=1e-3)
    assert m["phase_margin_deg"] == pytest.approx(pm, abs=0.01)
