"""Step responses of the loops (workbench/step.py) against independent python-control
computations: Roskam's pitch-attitude hold of Airplanes F and J (seed-methods VC-21, VC-22)
and the embedded autothrottle (VC-05); the steady state against the final-value theorem.
"""

from __future__ import annotations

import json
import math

import control
import numpy as np
import pytest
from conftest import DB

from workbench.aircraft.loader import load_aircraft
from workbench.cli import main
from workbench.dynamics.linear_model import LON_STATES, LinearModel
from workbench.dynamics.sas import Loop
from workbench.dynamics.step import N_SIM, step_summary
from workbench.modes.analysis import analyse_condition

S = control.tf("s")
AIRPLANE_F = -(1841.3 * S + 1540.3) / (189.3 * S * (S**2 + 3.911 * S + 7.463))  # VC-03, theta/delta_e
AIRPLANE_J = -(1072.8 * S + 380.6) / (871.5 * S * (S**2 + 0.936 * S + 1.78))  # VC-04


def _theta_model(plant: control.TransferFunction) -> LinearModel:
    """theta/delta_e as a longitudinal model: observable canonical form with theta the 4th
    state (theta = y), the first two states the canonical ones, q a decoupled state at -100."""
    num = np.asarray(plant.num[0][0], dtype=float)
    den = np.asarray(plant.den[0][0], dtype=float)
    num, den = num / den[0], den / den[0]
    Ac = np.zeros((3, 3))
    Ac[:, 0] = -den[1:]
    Ac[:2, 1:] = np.eye(2)
    bc = np.pad(num, (3 - len(num), 0))
    P = np.zeros((4, 3))  # canonical (c0, c1, c2) -> (u, alpha, q, theta) = (c1, c2, -, c0)
    P[3, 0], P[0, 1], P[1, 2] = 1.0, 1.0, 1.0
    A = P @ Ac @ P.T
    A[2, 2] = -100.0
    return LinearModel("longitudinal", A, (P @ bc)[:, None], LON_STATES, ("elevator",), 200.0, 0.0, 0.0, "test")


def _independent(plant, servo: float, k_theta: float):
    """The book's loop delta_e = K_theta (theta_ref - theta) through the servo, control.feedback."""
    cl = control.feedback(k_theta * (servo / (S + servo)) * plant, 1)
    poles = control.poles(cl)
    t_final = min(max(8.0 / min(-p.real for p in poles), 5.0), 3000.0)
    t = np.linspace(0.0, t_final, N_SIM)
    num, den = np.asarray(cl.num[0][0], dtype=float), np.asarray(cl.den[0][0], dtype=float)
    fvt = num[-1] / den[-1]  # final-value theorem: lim s->0 of s * (theta/theta_ref)(s) * 1/s
    return control.step_info(cl, timepts=t, final_output=fvt), fvt, t


@pytest.mark.parametrize("plant,servo", [(AIRPLANE_F, 10.0), (AIRPLANE_J, 20.0)], ids=["VC-21 F", "VC-22 J"])
def test_pitch_attitude_hold_step_against_control_feedback(plant, servo):
    loop = Loop(name="pitch attitude hold", input="theta", surface="elevator", gain=0.5, actuator=servo)  # K = -0.5
    st = step_summary(_theta_model(plant), [loop], 0)
    info, fvt, t = _independent(plant, servo, -0.5)
    dt = t[1] - t[0]
    assert st["time"]["value"][-1] == pytest.approx(t[-1], rel=1e-9)  # the same grid rule
    assert st["rise_time"]["value"] == pytest.approx(info["RiseTime"], abs=dt)
    assert st["settling_time"]["value"] == pytest.approx(info["SettlingTime"], abs=dt)
    assert st["peak_time"]["value"] == pytest.approx(info["PeakTime"], abs=dt)
    assert st["overshoot"]["value"] == pytest.approx(info["Overshoot"], rel=1e-6, abs=1e-9)
    assert st["peak"]["value"] == pytest.approx(info["Peak"], rel=1e-6)
    # type 1 (theta/delta_e has a free integrator): the final-value theorem gives exactly 1
    assert fvt == pytest.approx(1.0, rel=1e-12)
    assert st["steady_state_value"]["value"] == pytest.approx(fvt, rel=1e-9)
    assert st["steady_state_error"]["value"] == pytest.approx(0.0, abs=1e-9)
    ec = st["error_constants"]
    assert ec["applies"] and ec["type"] == 1 and ec["K_P"]["value"] == math.inf  # K_P infinite ("inf")
    # K_V = lim s L(s) with L = -gain servo G = 0.5 * 1540.3/(189.3*7.463) (F) ...
    k_v = 0.5 * (plant.num[0][0][-1] / -plant.den[0][0][-2])
    assert ec["K_V"]["value"] == pytest.approx(abs(k_v), rel=1e-6)
    for key in ("rise_time", "settling_time", "overshoot", "peak", "steady_state_value", "time", "response"):
        assert st[key]["unit"]


def test_step_numbers_of_the_pitch_attitude_holds():
    """The numbers the README quotes (K_theta = -0.5 deg/deg, 2 % settling): neither overshoots;
    both are dominated by the slow real closed-loop root the attitude loop pulls from the
    origin (VC-21 [CHK] -0.378 for F), so the short-period damping (F 0.46, J 0.26) hardly shows."""
    got = []
    for plant, servo in ((AIRPLANE_F, 10.0), (AIRPLANE_J, 20.0)):
        loop = Loop(name="pah", input="theta", surface="elevator", gain=0.5, actuator=servo)
        st = step_summary(_theta_model(plant), [loop], 0)
        got.append(tuple(round(st[k]["value"], 3) for k in ("rise_time", "settling_time", "overshoot")))
    assert got == [(4.559, 9.118, 0.0), (20.758, 38.45, 0.0)]


def test_embedded_autothrottle_steady_state_is_the_final_value_theorem():
    """u/u_ref(0) = L(0)/(1 + L(0)), L(0) = Ku K_T u/T(0) = -0.869: the speed settles the wrong
    way (-6.64 ft/s per ft/s) - elevator fixed, more thrust pitches the nose up (z_T > 0) and
    the airplane trims slower; e_ss = 1/(1 + K_P) = 1 - y_ss."""
    ac = load_aircraft(DB / "boeing-747-roskam.yaml")
    fc = ac.condition("approach")
    m = analyse_condition(ac, fc).bare_models["longitudinal"]
    st = step_summary(m, list(fc.sas), 0)
    u_T0 = control.dcgain(control.ss(m.A, m.thrust.b[:, None], np.eye(4)[[0]], [[0.0]]))
    L0 = 0.02 * 234858.0 * float(u_T0)  # servo, engine and sensor are 1 at DC
    assert st["error_constants"]["K_P"]["value"] == pytest.approx(L0, rel=1e-6)
    assert st["steady_state_value"]["value"] == pytest.approx(L0 / (1 + L0), rel=1e-6)
    assert st["steady_state_error"]["value"] == pytest.approx(st["error_constants"]["step_error"]["value"], rel=1e-6)
    assert round(st["steady_state_value"]["value"], 3) == -6.637
    assert st["response"]["value"][-1] == pytest.approx(L0 / (1 + L0), rel=0.01)  # the simulation got there


def test_step_in_results_and_report(tmp_path):
    from workbench.report import charts

    out = tmp_path / "r.json"
    assert main(["check", str(DB / "boeing-747-roskam.yaml"), "--json", str(out)]) == 0
    st = json.loads(out.read_text())["conditions"][0]["sas"][0]["step"]
    assert st["evaluated"] and st["steady_state_value"]["unit"] == "ft/s" and st["settling_time"]["unit"] == "s"
    lp = json.loads(out.read_text())["conditions"][0]["sas"][0]
    ax = charts.step_chart(lp, "t").axes[0]
    assert ax.get_xlabel() == "time  [s]" and ax.get_ylabel() == "u  [ft/s]"
    line = next(ln for ln in ax.lines if ln.get_label().startswith("steady state"))
    assert list(line.get_ydata()) == [st["steady_state_value"]["value"]] * 2


def test_unstable_loops_are_not_stepped_digital_ones_are():
    """The autothrottle past its critical gain is not stepped; sampled (ZOH, 0.1 s) it is, at
    the samples, with the analog steady state (the hold keeps DC; tests/test_digital.py checks
    the sampled response itself)."""
    ac = load_aircraft(DB / "boeing-747-roskam.yaml")
    m = analyse_condition(ac, ac.condition("approach")).bare_models["longitudinal"]
    lp = ac.condition("approach").sas[0]
    assert step_summary(m, [lp.model_copy(update={"gain": -0.03})], 0)["evaluated"] is False  # past -0.0230
    st = step_summary(m, [lp.model_copy(update={"sample_period": 0.1})], 0)
    assert st["evaluated"] and st["sampled"] and st["sample_period"] == {"value": 0.1, "unit": "s"}
    assert st["steady_state_value"]["value"] == pytest.approx(step_summary(m, [lp], 0)["steady_state_value"]["value"],
                                                              rel=1e-9)
    sampled_unstable = step_summary(m, [lp.model_copy(update={"gain": -0.03, "sample_period": 0.1})], 0)
    assert sampled_unstable["evaluated"] is False and "|z|" in sampled_unstable["note"]
