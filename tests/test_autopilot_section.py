"""The results' ``autopilot_modes`` section (workbench/results/autopilot_summary.py).

Altitude hold (h through Roskam's lead-lag (s + 0.1)(s + 0.4)/((s + 2)(s + 3)), Fig 11.38,
seed-methods.md VC-24) commanding an untagged pitch-attitude hold (theta -> elevator through a
20/(s + 20) servo, VC-22) on the embedded 747 cruise-high condition. The outer gain's root locus
with the inner loop closed, and the gain and phase margins of both loops, are checked against
an independent python-control composition written here from the bare model's matrices
(control.feedback, control.stability_margins): roots to 1e-8 1/s (eigenvalues of well-scaled
8-state matrices, two realizations), margins to 1e-6 relative (control's crossover search on
two realizations of one transfer function).
"""

from __future__ import annotations

import math

import control
import numpy as np
import pytest
import yaml
from conftest import DB

from workbench.aircraft.loader import parse_aircraft
from workbench.modes.analysis import analyse_condition
from workbench.results.autopilot_summary import LOCUS_SAMPLES, autopilot_section, step_checks
from workbench.results.document import _augmented
from workbench.results.sas_summary import loop_summaries

G_THETA = 0.5
G_H = -0.0005
LEAD_LAG = {"num": [1.0, 0.5, 0.04], "den": [1.0, 5.0, 6.0]}
SERVO = 20.0


def _sas(limits: dict | None = None, tag_inner: str | None = None) -> list[dict]:
    inner = {"name": "attitude hold", "input": "theta", "surface": "elevator", "gain": G_THETA,
             "actuator": f"{SERVO} 1/s"}
    if tag_inner:
        inner["autopilot_mode"] = tag_inner
    outer = {"name": "altitude hold", "input": "h", "target": "attitude hold", "gain": f"{G_H} rad/ft",
             "compensator": LEAD_LAG, "autopilot_mode": "altitude_hold"}
    if limits:
        outer["step_limits"] = limits
    return [inner, outer]


def _analysis(sas: list[dict]):
    data = yaml.safe_load((DB / "boeing-747-roskam.yaml").read_text())
    cond = next(c for c in data["conditions"] if c["id"] == "cruise-high")
    cond["sas"] = sas
    ac = parse_aircraft(yaml.safe_dump(data, sort_keys=False), "747-modes.yaml")
    return analyse_condition(ac, ac.condition("cruise-high"))


@pytest.fixture(scope="module", autouse=True)
def _no_sampling_search():
    """The sas section's critical-sample-period search (120 interconnections, ~10 s) is not
    what this file tests: its value is not read by the autopilot section."""
    with pytest.MonkeyPatch.context() as mp:
        mp.setattr("workbench.results.sas_summary.critical_sample_period", lambda model, loops: None)
        yield


@pytest.fixture(scope="module")
def cascade(_no_sampling_search):
    ca = _analysis(_sas({"settling_time": "1000 s", "overshoot": "0 %", "source": "test limits", "verified": False}))
    sas = loop_summaries(ca, [], None)  # no catalogue: no gain study (not what is tested here)
    return ca, sas, autopilot_section(ca, sas)


def _plant(model):
    """[theta; h] / delta_e_cmd through the servo, h the integral of V (theta - alpha)."""
    ia, it = model.states.index("alpha"), model.states.index("theta")
    assert model.gamma0 == 0.0 and model.states == ("u", "alpha", "q", "theta")
    n = model.A.shape[0]
    A = np.zeros((n + 1, n + 1))
    A[:n, :n] = model.A
    A[n, it], A[n, ia] = model.V, -model.V
    B = np.zeros((n + 1, 1))
    B[:n, 0] = model.B[:, model.inputs.index("elevator")]
    C = np.zeros((2, n + 1))
    C[0, it], C[1, n] = 1.0, 1.0
    return control.ss(A, B, C, np.zeros((2, 1))) * control.tf([SERVO], [1.0, SERVO])


def _closed(model, k_h: float) -> control.StateSpace:
    """delta_e = servo G_THETA (theta - k_h C(s) h): control.feedback (positive)."""
    c = control.tf2ss(control.tf(LEAD_LAG["num"], LEAD_LAG["den"]))
    k = -G_THETA * k_h
    K = control.ss(c.A, np.column_stack([np.zeros(c.nstates), np.asarray(c.B)[:, 0]]), k * np.asarray(c.C),
                   [[G_THETA, k * float(c.D[0, 0])]])
    return control.feedback(_plant(model), K, sign=+1)


def _match(got, want) -> float:
    assert len(got) == len(want)
    left = list(got)
    worst = 0.0
    for w in want:
        i = int(np.argmin([abs(g - w) for g in left]))
        worst = max(worst, abs(left.pop(i) - w))
    return worst


def test_one_mode_with_its_outer_and_inner_loop(cascade):
    _ca, _sas_, section = cascade
    assert [m["mode"] for m in section] == ["altitude_hold"]
    m = section[0]
    assert m["annunciator"] == "ALT" and m["annunciator_basis"] == "book" and "§11.5.2" in m["source"]
    assert [(lp["name"], lp["role"], lp["modes"]) for lp in m["loops"]] == [
        ("attitude hold", "inner", ["altitude_hold"]), ("altitude hold", "outer", ["altitude_hold"])]
    assert m["loops"][0]["autopilot_mode"] is None  # inherited, not written
    (study,) = m["studies"]
    assert study["outer"] == "altitude hold" and study["chain"] == ["altitude hold", "attitude hold"]


def test_outer_locus_with_the_inner_loop_closed_matches_control_feedback(cascade):
    ca, _sas_, section = cascade
    loc = section[0]["studies"][0]["root_locus"]
    assert loc["evaluated"] and loc["range"]["value"] == [4 * G_H, 0.0] and loc["range"]["unit"] == "rad/ft"
    gains = loc["gain"]["value"]
    assert len(gains) == LOCUS_SAMPLES
    model = ca.bare_models["longitudinal"]
    for i in (0, 20, 40, 80):
        got = np.array([complex(*p) for p in loc["poles"]["value"][i]])
        want = np.asarray(control.poles(_closed(model, gains[i])))
        assert _match(got, want) < 1e-8, gains[i]
    nominal = np.array([complex(*p) for p in loc["nominal_poles"]["value"]])
    assert _match(nominal, np.asarray(control.poles(_closed(model, G_H)))) < 1e-8
    # the nominal roots are the augmented condition's own
    assert _match(nominal, np.linalg.eigvals(ca.models["longitudinal"].A)) < 1e-8
    # the locus moves the roots (the outer loop is not inert)
    first = np.array([complex(*p) for p in loc["poles"]["value"][0]])
    assert _match(first, nominal) > 1e-3


def _margins(L) -> tuple[float, float]:
    gm, pm, _sm, _wpc, _wgc, _wms = control.stability_margins(L)
    return 20.0 * math.log10(gm), abs((pm + 180.0) % 360.0 - 180.0)  # distance of the phase from -180 deg


def test_margins_of_both_loops_match_independent_loop_transfer_functions(cascade):
    ca, _sas_, section = cascade
    rows = {r["loop"]: r for r in section[0]["studies"][0]["margins"]}
    assert rows["altitude hold"]["role"] == "outer" and rows["attitude hold"]["role"] == "inner"
    P = _plant(ca.bare_models["longitudinal"])
    C = control.tf(LEAD_LAG["num"], LEAD_LAG["den"])
    # inner broken at its surface command, the outer loop closed: delta_e = G_THETA (theta - G_H C h)
    L_inner = -G_THETA * (P[0, 0] - G_H * C * P[1, 0])
    # outer broken at the inner loop's reference r, the inner loop closed: w = G_THETA theta - G_THETA r
    inner_closed = control.feedback(P, control.ss([], [], [], [[G_THETA, 0.0]]), sign=+1)
    L_outer = -G_H * C * (-G_THETA * inner_closed[1, 0])
    for name, L in (("attitude hold", L_inner), ("altitude hold", L_outer)):
        gm, pm = _margins(L)
        assert rows[name]["gain_margin"]["value"] == pytest.approx(gm, rel=1e-6), name
        assert rows[name]["phase_margin"]["value"] == pytest.approx(pm, rel=1e-6), name
        assert rows[name]["gain_margin"]["unit"] == "dB" and rows[name]["phase_margin"]["unit"] == "deg"


def test_step_of_the_outer_loop_and_its_limits(cascade):
    _ca, sas, section = cascade
    study = section[0]["studies"][0]
    outer = next(d for d in sas if d["name"] == "altitude hold")
    assert study["step"] == outer["step"] and study["step"]["evaluated"]
    lim = study["step_limits"]
    assert lim["given"] and lim["source"] == "test limits" and lim["verified"] is False
    rows = {r["metric"]: r for r in lim["checks"]}
    ts, os_ = study["step"]["settling_time"]["value"], study["step"]["overshoot"]["value"]
    assert rows["settling_time"]["status"] == ("pass" if ts <= 1000.0 else "fail")
    assert rows["settling_time"]["value"] == {"value": ts, "unit": "s"}
    assert rows["settling_time"]["limit"] == {"value": 1000.0, "unit": "s"}
    assert rows["overshoot"]["status"] == ("pass" if os_ <= 0.0 else "fail")
    assert "rise_time" not in rows


def test_step_checks_pass_fail_and_not_evaluated():
    from workbench.aircraft.loops import StepLimits

    lim = StepLimits(settling_time="20 s", overshoot="10 %", rise_time="5 s", source="book")
    step = {"evaluated": True, "rise_time": {"value": 5.0, "unit": "s"}, "settling_time": {"value": 20.5, "unit": "s"},
            "overshoot": {"value": None, "unit": "%"}}
    rows = {r["metric"]: r for r in step_checks(lim, step)["checks"]}
    assert rows["rise_time"]["status"] == "pass"  # at the limit: met
    assert rows["settling_time"]["status"] == "fail"
    assert rows["overshoot"]["status"] == "not-evaluated" and "no overshoot" in rows["overshoot"]["reason"]
    off = step_checks(lim, {"evaluated": False, "note": "digital loop: the step response is not computed"})
    assert {r["status"] for r in off["checks"]} == {"not-evaluated"}
    assert all(r["reason"].startswith("digital loop") for r in off["checks"])
    assert step_checks(None, step) == {"given": False,
                                       "note": "the loop gives no step_limits: no requirement or book value to mark"}


def test_bad_step_limits_name_the_key():
    from workbench.errors import InputError

    with pytest.raises(InputError, match=r"condition 'cruise-high': key 'sas\.1\.step_limits.*at least one"):
        _analysis(_sas({"source": "x"}))
    with pytest.raises(InputError, match=r"key 'sas\.1\.step_limits\.overshoot'.*negative"):
        _analysis(_sas({"overshoot": "-5 %", "source": "x"}))


def test_the_results_carry_the_section_only_when_a_mode_is_tagged(cascade):
    ca, _sas_, section = cascade
    assert _augmented(ca, [], None)["autopilot_modes"] == section
    untagged = _sas()
    untagged[1].pop("autopilot_mode")
    assert "autopilot_modes" not in _augmented(_analysis(untagged), [], None)


def test_a_tagged_inner_loop_is_its_own_mode_and_still_in_the_chain():
    ca = _analysis(_sas(tag_inner=None))
    sas = _sas()
    sas[0] = {**sas[0], "input": "q", "autopilot_mode": "pitch_damper"}
    sas[1] = {**sas[1], "input": "theta", "gain": 0.5, "autopilot_mode": "pitch_attitude_hold"}
    sas[1].pop("compensator")
    ca = _analysis(sas)
    section = autopilot_section(ca, loop_summaries(ca, [], None))
    assert [m["mode"] for m in section] == ["pitch_damper", "pitch_attitude_hold"]
    pah = section[1]
    assert [(lp["name"], lp["role"], lp["modes"]) for lp in pah["loops"]] == [
        ("attitude hold", "inner", ["pitch_damper"]), ("altitude hold", "outer", ["pitch_attitude_hold"])]
    assert [r["loop"] for r in pah["studies"][0]["margins"]] == ["altitude hold", "attitude hold"]


def test_the_report_block_renders_the_section(cascade):
    """templates/autopilot_modes.html.j2 under StrictUndefined, with its two charts; the numbers
    on the page are the section's."""
    from workbench.report.compliance import _env, _num, autopilot_view

    _ca, _sas_, section = cascade
    view = autopilot_view({"autopilot_modes": section})
    html = _env().get_template("autopilot_modes.html.j2").render(c={"autopilot_view": view}, print_mode=False)
    study = section[0]["studies"][0]
    assert "altitude_hold (ALT) — altitude hold" in html
    assert "(inherited from the outer loop)" in html
    for r in study["margins"]:
        assert f"{_num(r['gain_margin']['value'], 3)} dB" in html
    assert f"≤ {_num(1000.0)} s" in html and "test limits" in html and "not verified" in html
    assert html.count("<svg") == 2
    assert 'id="limit-settling_time"' in html and 'id="limit-overshoot"' in html
    # no charts asked: the tables alone
    bare = _env().get_template("autopilot_modes.html.j2").render(
        c={"autopilot_view": autopilot_view({"autopilot_modes": section}, with_charts=False)}, print_mode=False)
    assert "<svg" not in bare and "altitude_hold (ALT)" in bare
