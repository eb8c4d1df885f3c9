"""Automatic flare (Roskam Part II §11.7.3, eqns 11.33–11.42, Table 11.5; seed-methods VC-28, VC-29).

Book values [BOOK] and their tolerances (half a unit of the last printed digit):
- ḣ at the flare's start −9.64 ft/s (±0.005), τ = 1.66 s (±0.005), h_flare = 16 ft (±0.5),
  the law ḣ = −0.6 h (±0.05), from U1 = 221 ft/s, 2.5°, touchdown 1,100 ft past the
  transmitter at t = 4τ;
- Table 11.5: vertical touchdown speed V tan 2.5° at six forward speeds, printed to 0.1 ft/s
  from forward speeds printed to 1 ft/s.

The flare loop on Airplane J (embedded boeing-747-autopilot, conditions ``flare`` and
``flare-high-gain``: the approach data, U1 221 ft/s, trimmed on the 2.5° glideslope) is
checked against an independent python-control composition written here from the bare
model's matrices, in total (not perturbation) variables with the altitude as a state.
"""

from __future__ import annotations

import dataclasses
import math

import control
import numpy as np
import pytest
from conftest import DB

from workbench.aircraft.loader import load_aircraft
from workbench.dynamics.flare import flare_geometry, flare_law, flare_path, flare_response, touchdown_sink_rate
from workbench.modes.analysis import analyse_condition

GS = math.radians(2.5)
K_THETA = 0.5  # the attitude hold's gain (K_theta = -0.5 deg/deg)
SERVO = 20.0


def test_flare_geometry_against_the_book():
    g = flare_geometry(221.0, GS, 1100.0, 4.0)
    assert g.hdot_flare == pytest.approx(-9.64, abs=0.005)  # (11.34)/(11.39)
    assert g.tau == pytest.approx(1.66, abs=0.005)  # (11.41)
    assert g.h_flare == pytest.approx(16.0, abs=0.5)
    assert g.hdot_per_h == pytest.approx(-0.6, abs=0.05)  # (11.42)
    # the geometry closes: x1 + x2 = n tau U1 (11.36), x2 = h_flare / tan(gamma) (11.38)
    assert 1100.0 + g.x_flare == pytest.approx(4.0 * g.tau * 221.0, rel=1e-12)
    assert g.x_flare == pytest.approx(g.h_flare / math.tan(GS), rel=1e-12)
    # the book's x2 = 221 tau (11.40) drops cos(2.5 deg) = 0.99905
    assert g.x_flare == pytest.approx(221.0 * g.tau, rel=1.5e-3)


def test_flare_law_is_the_exponential_tangent_to_the_glideslope():
    g = flare_geometry(221.0)
    t = np.linspace(0.0, 4.0 * g.tau, 9)
    h, hdot = flare_path(t, g)
    assert h[0] == pytest.approx(g.h_flare) and hdot[0] == pytest.approx(g.hdot_flare, rel=1e-12)
    assert np.allclose(hdot, flare_law(h, g.tau), rtol=1e-15)
    fine = np.linspace(0.0, 4.0 * g.tau, 4001)  # d/dt of the path is the law (2nd-order differences, dt 1.7 ms)
    hf, hdf = flare_path(fine, g)
    assert np.allclose(np.gradient(hf, fine, edge_order=2), hdf, rtol=1e-5)
    # at the book's touchdown, t = 4 tau: h = 16 e^-4 = 0.29 ft, h_dot = -9.64 e^-4 = -0.18 ft/s
    assert h[-1] == pytest.approx(g.h_flare * math.exp(-4.0), rel=1e-12)
    assert hdot[-1] == pytest.approx(-9.64 * math.exp(-4.0), abs=0.005)


@pytest.mark.parametrize("bad", [(-221.0, GS), (221.0, 0.0), (221.0, math.radians(95.0))])
def test_bad_geometry_is_refused(bad):
    with pytest.raises(ValueError, match="flare geometry"):
        flare_geometry(*bad)


# Table 11.5: forward speed (kt, ft/s as printed), vertical speed (ft/s as printed)
TABLE_11_5 = [(10, 17, 0.7), (20, 34, 1.5), (40, 68, 3.0), (80, 135, 6.0), (120, 203, 9.0), (160, 270, 12.0)]


@pytest.mark.parametrize(("kt", "fps", "printed"), TABLE_11_5[:3])
def test_table_11_5_low_speed_rows(kt, fps, printed):
    """V tan 2.5 deg at the printed forward speed, within the print (0.05 ft/s) plus the
    forward speed's own rounding (0.5 ft/s x tan 2.5 deg = 0.022 ft/s)."""
    assert kt * 1.68781 == pytest.approx(fps, abs=0.5)  # the printed ft/s are the knots converted
    assert float(touchdown_sink_rate(fps)) == pytest.approx(printed, abs=0.05 + 0.5 * math.tan(GS))


@pytest.mark.parametrize(("kt", "fps", "printed"), TABLE_11_5[3:])
def test_table_11_5_high_speed_rows_are_printed_high(kt, fps, printed):
    """The 80, 120 and 160 kt rows are not V tan 2.5 deg to their print: 5.89, 8.86, 11.79 ft/s
    against the printed 6.0, 9.0, 12.0 (1.5-2 % high). The printed rows are 0.075 ft/s per kt,
    i.e. tan 2.545 deg. This test pins the discrepancy, it does not hide it."""
    got = float(touchdown_sink_rate(fps))
    assert abs(got - printed) > 0.05 + 0.5 * math.tan(GS)  # outside the print's tolerance
    assert 0.015 < (printed - got) / printed < 0.021
    assert printed == pytest.approx(0.075 * kt, abs=0.005)


def _ac():
    return load_aircraft(DB / "boeing-747-autopilot.yaml")


def _independent(model, kc_rad: float, tau: float) -> control.StateSpace:
    """Total variables: x = [u, alpha, q, theta (perturbations), h, servo]; input 1 (a constant)
    carries the trim sink rate h_dot_0 = V sin(gamma0). h_dot = h_dot_0 + V (theta - alpha);
    e = h_dot + h/tau; theta_ref = -K_c e; delta_c = K_theta (theta - theta_ref); servo 20/(s+20)."""
    A, B = model.A, model.B[:, [0]]
    V, hd0 = model.V, model.V * math.sin(model.gamma0)
    n = 4
    Af = np.zeros((n + 2, n + 2))
    Bf = np.zeros((n + 2, 1))
    Af[:n, :n] = A
    Af[:n, n + 1] = B[:, 0]  # the elevator is the servo's output
    gam = np.array([0.0, -V, 0.0, V])  # V gamma perturbation row
    Af[n, :n] = gam
    Bf[n, 0] = hd0
    # servo: d' = SERVO (delta_c - d), delta_c = K_theta (theta + K_c (h_dot + h/tau))
    row = np.zeros(n + 2)
    row[3] = K_THETA
    row[:n] += K_THETA * kc_rad * gam
    row[n] = K_THETA * kc_rad / tau
    Af[n + 1] = SERVO * row
    Af[n + 1, n + 1] -= SERVO
    Bf[n + 1, 0] = SERVO * K_THETA * kc_rad * hd0
    C = np.zeros((2, n + 2))
    C[0, n] = 1.0
    C[1, :n] = gam
    return control.ss(Af, Bf, C, np.array([[0.0], [hd0]]))


@pytest.mark.parametrize(("cid", "kc_deg", "stable"), [("flare", 0.1, True), ("flare-high-gain", 1.0, False)])
def test_flare_loop_roots_and_the_books_coupler_gain_claim(cid, kc_deg, stable):
    """[BOOK, qualitative] 'the stability of the operating point is strongly influenced by the
    selection of the coupler gain': on this model K_c = 0.1 deg/(ft/s) is stable, 1.0 is not."""
    ac = _ac()
    fc = ac.condition(cid)
    ca = analyse_condition(ac, fc)
    g = flare_geometry(fc.V, -fc.gamma0)
    assert fc.sas[1].compensator[0].proportional_integral == pytest.approx(1.0 / g.tau, abs=5e-5)
    want = np.linalg.eigvals(_independent(ca.bare_models["longitudinal"], math.radians(kc_deg), 1.0 / 0.6029).A)
    got = np.linalg.eigvals(ca.models["longitudinal"].A)
    # the independent system has the altitude; the workbench the PI's integrator (the same root)
    assert len(got) == len(want)
    left = list(got)
    for w in want:
        i = int(np.argmin([abs(x - w) for x in left]))
        assert abs(left.pop(i) - w) < 1e-9
    assert (max(got.real) < 0) == stable
    assert ca.modes["longitudinal"].modes["phugoid"].stable == stable


def test_books_design_gain_is_one_over_tau():
    """[OCR] 'design gain 0.6020': within 1/tau for the printed tau = 1.66 +- 0.005 s."""
    g = flare_geometry(221.0)
    assert 1.0 / 1.665 < 0.6020 < 1.0 / 1.655
    assert 1.0 / 1.665 < 1.0 / g.tau < 1.0 / 1.655


def test_flare_response_from_the_flare_height():
    """The closed flare (K_c 0.1 deg/(ft/s)) from h(0) = h_flare on the glideslope, against the
    independent total-variable composition; and what it shows: a 747 on this attitude loop does
    not arrest a 9.64 ft/s sink rate within 16 ft (touchdown at t ~ tau, 9.6 ft/s; the ideal law
    would give 0.18 ft/s at t = 4 tau)."""
    ac = _ac()
    fc = ac.condition("flare")
    ca = analyse_condition(ac, fc)
    model = ca.bare_models["longitudinal"]
    g = flare_geometry(fc.V, -fc.gamma0)
    assert g.h_flare == pytest.approx(16.0, abs=0.5)
    t = np.linspace(0.0, 4.0 * g.tau, 2001)
    got = flare_response(model, list(fc.sas), 1, g, t)
    tau_file = 1.0 / 0.6029  # the file's PI zero (1/tau to 4 digits)
    ind = _independent(model, math.radians(0.1), tau_file)
    x0 = np.zeros(6)
    x0[4] = g.h_flare
    resp = control.forced_response(ind, timepts=t, inputs=np.ones_like(t), initial_state=x0)
    h_ind, hdot_ind = np.asarray(resp.outputs)
    # the file's 1/tau is rounded to 4 digits: the law differs by 1.2e-5 relative; the response by far less than 1e-3 ft
    assert np.max(np.abs(got.h - h_ind)) < 1e-3 and np.max(np.abs(got.hdot - hdot_ind)) < 1e-3
    assert got.h[0] == pytest.approx(g.h_flare) and got.hdot[0] == pytest.approx(g.hdot_flare, rel=1e-12)
    assert abs(got.error[0]) < 1e-12  # on the law at the start (tangency)
    td = got.touchdown()
    assert td is not None
    t_td, hdot_td = td
    i = int(np.argmax(h_ind <= 0.0))
    f = h_ind[i - 1] / (h_ind[i - 1] - h_ind[i])
    assert t_td == pytest.approx(t[i - 1] + f * (t[i] - t[i - 1]), abs=1e-6)
    # measured: 9.62 ft/s at 1.659 s (no flare: 9.64 ft/s at 16/9.64 = 1.659 s)
    assert -9.64 < hdot_td < -0.95 * 9.64
    assert t_td == pytest.approx(g.h_flare / -g.hdot_flare, rel=0.01)


def test_flare_summary_in_the_results():
    """The ``flare:`` key puts the flare into the loop's results: the law's numbers, the closed
    loop's touchdown (the same as flare_response's), every number with its unit."""
    from workbench.dynamics.flare import flare_summary

    ac = _ac()
    fc = ac.condition("flare")
    model = analyse_condition(ac, fc).bare_models["longitudinal"]
    loops = list(fc.sas)
    s = flare_summary(model, loops, 1)
    g = flare_geometry(221.0)
    assert s["evaluated"] and s["closed_loop_stable"] and s["notes"] == []
    assert s["tau"] == {"value": pytest.approx(g.tau, rel=1e-12), "unit": "s"}
    assert s["h_flare"]["value"] == pytest.approx(g.h_flare, rel=1e-12) and s["h_flare"]["unit"] == "ft"
    t = np.linspace(0.0, 4.0 * g.tau, 4001)
    td = flare_response(model, loops, 1, g, t).touchdown()
    assert td is not None
    assert s["touchdown"]["time"]["value"] == pytest.approx(td[0], abs=1e-12)
    assert s["touchdown"]["sink_rate"] == {"value": pytest.approx(-td[1], abs=1e-12), "unit": "ft/s"}
    assert s["no_flare_sink_rate"]["value"] == pytest.approx(221.0 * math.tan(GS), rel=1e-12)
    assert len(s["time"]["value"]) == len(s["h"]["value"]) == len(s["ideal_h"]["value"]) == 401
    assert s == flare_summary(model, loops, 1)  # deterministic

    def units(x):
        if isinstance(x, dict):
            if "value" in x:
                assert "unit" in x, x
            for v in x.values():
                units(v)
    units(s)
    # a loop not trimmed on the glideslope says so
    level = flare_summary(dataclasses.replace(model, gamma0=0.0), loops, 1)
    assert any("not on the" in n for n in level["notes"])


@pytest.mark.parametrize(("patch", "message"), [
    ({"input": "h"}, r"flare: a flare coupler senses hdot"),
    ({"flare": {"glideslope": "45 deg", "touchdown_distance": "1100 ft"}}, r"glideslope: 45 deg is no glideslope"),
    ({"flare": {"glideslope": "2.5 deg", "touchdown_distance": "-1100 ft"}}, r"touchdown_distance"),
    ({"flare": {"glideslope": "2.5 deg", "touchdown_distance": "1100 ft", "touchdown_time": 0.5}}, r"touchdown_time"),
])
def test_bad_flare_keys_are_one_line_errors(patch, message):
    import yaml

    from workbench.aircraft.loader import parse_aircraft
    from workbench.errors import InputError

    data = yaml.safe_load((DB / "boeing-747-autopilot.yaml").read_text())
    cond = next(c for c in data["conditions"] if c["id"] == "flare")
    cond["sas"][1].update(patch)
    with pytest.raises(InputError, match=r"condition 'flare': key 'sas\.1.*" + message) as info:
        parse_aircraft(yaml.safe_dump(data, sort_keys=False), "747-flare.yaml")
    assert "\n" not in str(info.value)
