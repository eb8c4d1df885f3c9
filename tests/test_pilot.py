"""The pilot in the loop (Roskam Part II ch. 10; seed-methods.md §1.D and VC-20): the ``pilot``
block, dynamics/pilot.py and the results' ``pilot`` section.

Tolerances: the VC-20 [CHK] values are recomputed to the digits printed in seed-methods.md and
are compared to those digits (rounded); the OCR'd Fig 10.9 annotation ("ω = 2.95 ?, ζ = 0.32 ?")
only within seed-methods' own ±5 % on ω and ±0.03 on ζ. Against the independent python-control
compositions the roots agree to 1e-9 (relative); the exact-delay margins agree with a brute
force frequency sweep to the sweep's own resolution (its step times the local slope).
"""

from __future__ import annotations

import copy
import dataclasses
import math

import control
import numpy as np
import pytest
import yaml
from conftest import DB

from workbench.aircraft.loader import parse_aircraft
from workbench.aircraft.pilot import PilotLoop
from workbench.dynamics import pilot as pilot_loop
from workbench.dynamics.linear_model import LinearModel
from workbench.dynamics.sas import Loop, closed_loop_roots, element_tf, pade_tf
from workbench.errors import InputError
from workbench.modes.analysis import analyse_condition
from workbench.results.document import condition_results
from workbench.results.pilot_summary import pilot_section

S = control.tf("s")
BUSINESS_JET = control.tf([-11930, -7652, -78.52], [676, 1359, 5440, 57.44, 45.89])  # VC-02 theta/delta_e


def _business_jet() -> tuple[LinearModel, complex]:
    """VC-02 as a model whose state ``theta`` is the TF's output (a similarity transform of its
    realisation), and its open-loop short-period root."""
    ss = control.ss(BUSINESS_JET)
    A, B, C = (np.asarray(x, dtype=float) for x in (ss.A, ss.B, ss.C))
    M = np.eye(4)
    M[3] = C[0]
    Ti = np.linalg.inv(M)
    model = LinearModel("longitudinal", M @ A @ Ti, M @ B, ("u", "alpha", "q", "theta"), ("elevator",),
                        700.0, 0.0, 0.0, "state_space")
    sp = max(np.linalg.eigvals(model.A), key=abs)
    return model, complex(sp)


def _pilot(gain: float, **keys) -> PilotLoop:
    return PilotLoop(name="pitch", input="theta", surface="elevator", gain=gain, damping=0.3, **keys)


def _wn_zeta(z: complex) -> tuple[float, float]:
    return abs(z), -z.real / abs(z)


def _tf_route(gain: float, delay: str | None, lead: bool) -> complex:
    """The same loop through the sas elements and the transfer-function roots (the route of
    tests/test_sas.py's VC-20 test): the fastest closed-loop complex root."""
    keys = {"delay": delay} if delay else {}
    h = element_tf(Loop.model_validate({"name": "p", "input": "theta", "surface": "elevator", "gain": gain, **keys}))
    if lead:
        h = h * control.tf([0.1, 1.0], [1.0])
    L = -gain * h * BUSINESS_JET
    r = closed_loop_roots(list(L.num[0][0]), list(L.den[0][0]), 1.0)
    return max((z for z in r if z.imag > 1e-9), key=abs)


# --------------------------------------------------------------------------- VC-20


@pytest.mark.parametrize(
    "gain,keys,chk",
    [
        (0.10, {}, (3.09, 0.305)),  # (10.16) pure gain K_p = -0.10: [CHK] wn 3.09, zeta 0.305
        (0.05, {}, (2.96, 0.327)),  # [CHK] "wn = 2.96, zeta = 0.327 occurs at K_p ~ -0.05"
        (0.10, {"delay": "0.1 s"}, (3.06, 0.277)),  # (10.17) Pade delay: [CHK] 3.06, 0.277
        (0.20, {"delay": "0.1 s"}, (None, 0.218)),  # K_p = -0.2: [CHK] zeta 0.218
        (0.10, {"delay": "0.1 s", "lead": "0.1 s"}, (None, 0.305)),  # (10.18) lead + delay: [CHK] 0.305
        (0.20, {"delay": "0.1 s", "lead": "0.1 s"}, (None, 0.269)),  # [CHK] 0.269
    ],
)
def test_vc20_pilot_closes_the_pitch_attitude_loop(gain, keys, chk):
    model, sp = _business_jet()
    st = pilot_loop.study(model, [], _pilot(gain, **keys), sp)
    wn, zeta = _wn_zeta(st.dominant)
    if chk[0] is not None:
        assert round(wn, 2) == chk[0]
    assert round(zeta, 3) == chk[1]
    # the pilot module and the sas-element route of tests/test_sas.py agree
    ref = _tf_route(gain, keys.get("delay"), "lead" in keys)
    assert st.dominant == pytest.approx(ref, rel=1e-9)
    assert st.stable


def test_vc20_fig_10_9_annotation_and_no_instability_without_delay():
    model, sp = _business_jet()
    st = pilot_loop.study(model, [], _pilot(0.10), sp)
    wn, zeta = _wn_zeta(st.dominant)
    # OCR'd "K_p = -0.10, w = 2.95 ?, zeta = 0.32 ?": seed-methods allows +-5 % on w, +-0.03 on zeta
    assert wn == pytest.approx(2.95, rel=0.05) and zeta == pytest.approx(0.32, abs=0.03)
    # n - m = 2: "the system cannot be driven unstable at any gain"
    assert st.unstable_gain is None and st.unstable_gain_exact is None
    assert st.margins_exact["gain_margin_db"] is None and st.margins_pade is None
    # the delay deteriorates the damping, the lead restores it (Figs 10.10, 10.11)
    z_delay = _wn_zeta(pilot_loop.study(model, [], _pilot(0.10, delay="0.1 s"), sp).dominant)[1]
    z_lead = _wn_zeta(pilot_loop.study(model, [], _pilot(0.10, delay="0.1 s", lead="0.1 s"), sp).dominant)[1]
    assert z_delay < zeta and z_lead > z_delay


def test_eqn_10_17_pade_of_the_pilot():
    p = _pilot(0.10, delay="0.1 s")
    h = pilot_loop.pilot_tf(p, 1)
    ref = -0.10 * (-(S - 20) / (S + 20))  # K_p = -0.10 times eqn 10.17
    assert np.allclose(h.num[0][0] / h.den[0][0][0], ref.num[0][0] / ref.den[0][0][0], rtol=1e-12)
    assert np.allclose(h.den[0][0] / h.den[0][0][0], ref.den[0][0] / ref.den[0][0][0], rtol=1e-12)


def test_damping_range_edges_and_the_unstable_gain():
    model, sp = _business_jet()
    p = _pilot(0.10, delay="0.1 s")
    st = pilot_loop.study(model, [], p, sp)
    bl = pilot_loop.pilot_plant(model, [], p, 1)
    (lo, hi), = st.ranges
    assert lo == 0.0  # the open-loop short period (zeta 0.353 [CHK VC-02]) is above the target 0.3
    # at the edge the followed root has the target damping, just inside above it, just outside below
    def zeta_at(k: float) -> float:
        z = min(bl.eigenvalues(k), key=lambda r: abs(r - st.dominant) if r.imag > 0 else np.inf)
        return -z.real / abs(z)

    assert zeta_at(hi) == pytest.approx(0.3, abs=1e-5)
    assert zeta_at(0.99 * hi) > 0.3 > zeta_at(1.01 * hi)
    # the Pade loop goes unstable at its critical gain (gain margin times the gain)
    assert st.unstable_gain == pytest.approx(st.margins_pade["critical_gain"], rel=1e-5)
    assert max(bl.eigenvalues(0.999 * st.unstable_gain).real) < 0 < max(bl.eigenvalues(1.001 * st.unstable_gain).real)


def test_exact_delay_root_solves_the_characteristic_equation():
    model, sp = _business_jet()
    exact = pilot_loop.study(model, [], _pilot(0.10, delay="0.1 s", delay_model="exact"), sp)
    s = exact.dominant
    ds = pilot_loop.exact_system(model, [], _pilot(0.10, delay="0.1 s"))
    G = complex(ds.C[0] @ np.linalg.solve(s * np.eye(ds.A.shape[0]) - ds.A, ds.B[:, 0]) + ds.D[0, 0])
    assert abs(1.0 - 0.10 * G * np.exp(-s * 0.1)) < 1e-10
    p1 = pilot_loop.study(model, [], _pilot(0.10, delay="0.1 s"), sp).dominant
    p2 = pilot_loop.study(model, [], _pilot(0.10, delay="0.1 s", delay_model="pade2"), sp).dominant
    assert abs(p2 - s) < abs(p1 - s)  # the second-order Pade is the closer one
    assert round(_wn_zeta(s)[1], 3) == 0.277  # the [CHK] value holds with the exact delay too


# --------------------------------------------------------------------------- bank angle, Navion


@pytest.fixture(scope="module")
def navion():
    from workbench.aircraft.loader import load_aircraft

    ac = load_aircraft(DB / "navion.yaml")
    fc = next(c for c in ac.conditions if c.id == "nominal")
    return ac, fc, analyse_condition(ac, fc)


def _composition(model: LinearModel, signal: str, surface: str, pilot: PilotLoop, order: int | None):
    """The closed loop composed with python-control alone: surface = gain·Y_p/K_p·signal."""
    j = model.inputs.index(surface)
    C = np.zeros((1, model.A.shape[0]))
    C[0, model.states.index(signal)] = 1.0
    G = control.ss(model.A, model.B[:, [j]], C, [[0.0]])
    Y = control.tf([pilot.gain], [1.0])
    if pilot.neuromuscular is not None:
        Y = Y * control.tf([1.0], [pilot.neuromuscular, 1.0])
    if pilot.delay is not None and order is not None:
        num, den = control.pade(pilot.delay, order)
        Y = Y * control.tf(num, den)
    return control.feedback(G, control.ss(Y), sign=+1)


def _same_roots(a: np.ndarray, b: np.ndarray, rel: float) -> None:
    assert len(a) == len(b)
    left = list(b)
    for z in a:
        k = int(np.argmin([abs(z - w) for w in left]))
        assert abs(z - left[k]) <= rel * max(1.0, abs(z)), (z, left[k])
        left.pop(k)


@pytest.mark.parametrize("name,order", [("bank angle, Pade 1", 1), ("bank angle, Pade 2", 2)])
def test_bank_angle_loop_against_a_python_control_composition(navion, name, order):
    ac, fc, ca = navion
    p = next(p for p in fc.pilot if p.name == name)
    model = ca.models["lateral"]
    st = pilot_loop.study(model, [], p, complex(ca.modes["lateral"].modes["roll"].eigenvalues[0]))
    ref = _composition(model, "phi", "aileron", p, order)
    _same_roots(st.roots, np.linalg.eigvals(np.asarray(ref.A)), 1e-9)
    # Fig 10.8: the first-order Pade misplaces the instability, the second-order one is near exact
    assert st.unstable_gain_exact == pytest.approx(-3.192, abs=0.0005)
    if order == 1:
        assert abs(st.unstable_gain / st.unstable_gain_exact - 1) > 0.03
    else:
        assert st.unstable_gain == pytest.approx(st.unstable_gain_exact, rel=2e-3)


def _brute_margins(model: LinearModel, p: PilotLoop, signal: str, surface: str) -> dict[str, tuple[float, float]]:
    """Margins read off L(jw) = -gain·G(jw)·e^(-jw tau)/(T_N jw + 1) on a dense linear grid (numpy
    only); each with its resolution: the grid step times the local slope."""
    w = np.linspace(0.02, 40.0, 400001)
    dw = w[1] - w[0]
    j, i = model.inputs.index(surface), model.states.index(signal)
    n = model.A.shape[0]
    X = np.linalg.solve(1j * w[:, None, None] * np.eye(n)[None] - model.A[None], np.broadcast_to(model.B[:, [j]], (w.size, n, 1)))
    G = X[:, i, 0]
    L = -p.gain * G * np.exp(-1j * w * (p.delay or 0.0))
    if p.neuromuscular is not None:
        L = L / (1j * w * p.neuromuscular + 1.0)
    mag, ph = np.abs(L), np.degrees(np.unwrap(np.angle(L)))
    gc = int(np.argmin(np.abs(np.log(mag))))
    pm = abs(float(np.remainder(ph[gc], 360.0)) - 180.0)
    pm_tol = abs(ph[gc + 1] - ph[gc - 1]) / 2 + 1e-9
    change = np.flatnonzero(np.diff(np.sign(np.remainder(ph + 180.0, 360.0) - 180.0)) != 0)
    pc = min((i for i in change if np.real(L[i]) < 0), key=lambda i: abs(np.log(mag[i])))
    gm = -20.0 * math.log10(mag[pc])
    gm_tol = abs(20.0 * math.log10(mag[pc + 1] / mag[pc])) + 1e-9
    return {"pm": (pm, pm_tol), "wgc": (w[gc], dw), "gm": (gm, gm_tol), "wpc": (w[pc], dw)}


@pytest.mark.parametrize("name,signal,surface", [("bank angle, Pade 1", "phi", "aileron"),
                                                 ("pitch attitude", "theta", "elevator")])
def test_exact_delay_margins_against_a_brute_force_sweep(navion, name, signal, surface):
    ac, fc, ca = navion
    p = next(p for p in fc.pilot if p.name == name)
    axis = "lateral" if signal == "phi" else "longitudinal"
    model = ca.models[axis]
    m = pilot_loop.exact_margins(pilot_loop.exact_system(model, [], p), p.gain)
    ref = _brute_margins(model, p, signal, surface)
    assert m["phase_margin_deg"] == pytest.approx(ref["pm"][0], abs=ref["pm"][1])
    assert m["gain_crossover"] == pytest.approx(ref["wgc"][0], abs=ref["wgc"][1])
    assert m["gain_margin_db"] == pytest.approx(ref["gm"][0], abs=ref["gm"][1])
    assert m["phase_crossover"] == pytest.approx(ref["wpc"][0], abs=ref["wpc"][1])


# --------------------------------------------------------------------------- sas inside, results


def _navion_data() -> dict:
    return yaml.safe_load((DB / "navion.yaml").read_text(encoding="utf-8"))


def _parse(data: dict):
    return parse_aircraft(yaml.safe_dump(data, sort_keys=False), "navion.yaml")


def test_sas_loops_are_closed_inside_the_pilot_loop():
    data = _navion_data()
    cond = data["conditions"][0]
    cond["sas"] = [{"name": "pitch damper", "input": "q", "surface": "elevator", "gain": "0.1 rad/(rad/s)",
                    "actuator": "20 1/s"}]
    ac = _parse(data)
    fc = ac.conditions[0]
    ca = analyse_condition(ac, fc)
    section = pilot_section(ca)
    pitch = next(s for s in section if s["name"] == "pitch attitude")
    assert pitch["evaluated"] and pitch["sas_inside"] == ["pitch damper"]
    # independent: the damper closed with control.feedback, then the pilot around it
    model = ca.bare_models["longitudinal"]
    j = model.inputs.index("elevator")
    C = np.zeros((2, 4))
    C[0, model.states.index("q")] = 1.0
    C[1, model.states.index("theta")] = 1.0
    G = control.ss(model.A, model.B[:, [j]], C, np.zeros((2, 1)))
    # the damper's actuator moves the damper's command only (sas.py): delta = pilot + 20/(s+20)·0.1 q
    act = control.ss(control.tf([20.0], [1.0, 20.0]))
    inner = control.feedback(G, act * control.ss([], [], [], [[0.1, 0.0]]), sign=+1)
    p = next(p for p in fc.pilot if p.name == "pitch attitude")
    Y = control.ss(p.gain * control.tf([1.0], [p.neuromuscular, 1.0]) * pade_tf(p.delay, 1))
    sel = control.ss([], [], [], [[0.0, 1.0]])  # the pilot sees theta
    closed = control.feedback(inner, Y * sel, sign=+1)
    roots = np.array([complex(*z) for z in pitch["roots"]["value"]])
    _same_roots(roots, np.linalg.eigvals(np.asarray(closed.A)), 1e-6)  # the document keeps 7 digits
    # the graded modes are the damper's alone: the pilot block changes none of them
    no_pilot = copy.deepcopy(data)
    del no_pilot["conditions"][0]["pilot"]
    ac0 = _parse(no_pilot)
    ca0 = analyse_condition(ac0, ac0.conditions[0])
    assert {k: m.eigenvalues for k, m in ca.modes["longitudinal"].modes.items()} == \
        {k: m.eigenvalues for k, m in ca0.modes["longitudinal"].modes.items()}


@pytest.fixture(scope="module")
def navion_results(navion):
    return condition_results(navion[2])


def test_the_pilot_block_changes_no_finding_and_is_deterministic(navion, navion_results):
    ac, fc, ca = navion
    with_pilot = navion_results
    bare_fc = dataclasses.replace(fc, pilot=None)
    without = condition_results(analyse_condition(ac, bare_fc))
    assert {k: v for k, v in with_pilot.items() if k != "pilot"} == without
    assert "pilot" not in without
    again = condition_results(analyse_condition(ac, fc))
    assert again["pilot"] == with_pilot["pilot"]
    for entry in with_pilot["pilot"]:  # every number carries its unit
        for key in ("gain", "book_gain", "wn", "zeta", "roots", "gain_ranges", "unstable_gain", "unstable_gain_exact"):
            assert set(entry[key]) == {"value", "unit"}
        for key in ("num", "den"):
            assert set(entry["transfer_function"][key]) == {"value", "unit"}
        for m in (entry["margins_pade"], entry["margins_exact"]):
            assert all(set(m[k]) == {"value", "unit"} for k in ("gain_margin", "phase_margin", "critical_gain"))


# --------------------------------------------------------------------------- bad input


@pytest.mark.parametrize(
    "patch,message",
    [
        ({"damping": 1.5}, r"key 'pilot.0.damping'.*damping ratio between 0 and 1"),
        ({"surface": "aileron"}, r"key 'pilot.0'.*one axis"),
        ({"delay_model": "exact", "delay": None}, r"key 'pilot.0'.*delay_model.*needs a `delay:`"),
        ({"gain": 0}, r"key 'pilot.0'.*zero gain"),
        ({"gain": "0.2 ft"}, r"key 'pilot.0'.*gain"),
        ({"delay": "-0.1 s"}, r"key 'pilot.0.delay'"),
        ({"delay": "1e-9 s"}, r"key 'pilot.0'.*delay.*shorter than 0.001 s"),
        ({"neuromuscle": "0.1 s"}, r"key 'pilot.0.neuromuscle': unknown key"),
        ({"input": "beta"}, r"key 'pilot.0.input'"),
    ],
)
def test_bad_pilot_entries_are_one_line_errors_naming_the_key(patch, message):
    data = _navion_data()
    entry = data["conditions"][0]["pilot"][0]
    for k, v in patch.items():
        if v is None:
            entry.pop(k, None)
        else:
            entry[k] = v
    with pytest.raises(InputError, match=message) as info:
        _parse(data)
    assert "\n" not in str(info.value)


def test_duplicate_names_and_aircraft_level_block_replaced_by_the_condition():
    data = _navion_data()
    data["conditions"][0]["pilot"][1]["name"] = "pitch attitude"
    with pytest.raises(InputError, match="named twice"):
        _parse(data)
    data = _navion_data()
    data["pilot"] = [dict(data["conditions"][0]["pilot"][0], name="aircraft-level pitch")]
    ac = _parse(data)
    assert [p.name for p in ac.conditions[0].pilot] != ["aircraft-level pitch"]  # the condition's list wins
    assert [p.name for p in ac.conditions[1].pilot] == ["aircraft-level pitch"]  # inherited


def test_report_part_and_input_appendix(navion, navion_results):
    from workbench.report.compliance import _env
    from workbench.report.inputs import input_tables
    from workbench.report.pilot import pilot_view

    view = pilot_view(navion_results)
    assert [v["name"] for v in view] == ["pitch attitude", "bank angle, Pade 1", "bank angle, Pade 2"]
    html = _env().get_template("pilot.html.j2").render(c={"pilot_view": view}, print_mode=False)
    assert "Pilot in the loop" in html and html.count('id="target-damping') == 2 * len(view)
    pitch = navion_results["pilot"][0]
    lo, hi = pitch["gain_ranges"]["value"][0]
    assert f"0 to {hi:.4g} rad/rad" in html  # the range printed is the document's
    assert "K_p = -0.2" in html and "exact: 20.5 dB at 4.45 rad/s" in html
    rows = [r for t in input_tables(navion[0])["nominal"] for r in t["rows"] if str(r[0]).startswith("pilot loop")]
    assert len(rows) == 3 and "gain 0.2 rad/rad" in rows[0][3] and "delay 0.1 s" in rows[0][3]


def test_a_bad_pilot_entry_exits_2_and_writes_nothing(tmp_path, capsys):
    from workbench.cli import main

    data = _navion_data()
    data["conditions"][0]["pilot"][0]["damping"] = 0
    bad = tmp_path / "navion.yaml"
    bad.write_text(yaml.safe_dump(data, sort_keys=False), encoding="utf-8")
    out = tmp_path / "out.json"
    assert main(["check", str(bad), "--json", str(out)]) == 2
    assert not out.exists()
    err = capsys.readouterr().err.strip()
    assert "condition 'nominal'" in err and "pilot.0.damping" in err and len(err.splitlines()) == 1
