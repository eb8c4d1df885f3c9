"""Transfer functions: against the state space they come from, and the standard format."""

from __future__ import annotations

import json

import control
import numpy as np
import pytest
from conftest import DB

from workbench.aircraft.loader import load_aircraft
from workbench.cli import main
from workbench.dynamics.transfer import INPUT_AXIS, OUTPUTS, from_polynomials, transfer_function
from workbench.modes.analysis import analyse_condition

AC = load_aircraft(DB / "nt-33a.yaml")
PAIRS = [(i, o) for i, axis in INPUT_AXIS.items() for o in OUTPUTS[axis]]


def _model(cid: str, axis: str):
    return analyse_condition(AC, AC.condition(cid)).models[axis]


def _freq_response(A, B, C, D, s):
    return (C @ np.linalg.solve(s * np.eye(A.shape[0]) - A, B) + D)[0, 0]


@pytest.mark.parametrize("cid", ["FC1", "FC1-ND"])
@pytest.mark.parametrize("inp,out", PAIRS)
def test_tf_equals_its_state_space(cid, inp, out):
    model = _model(cid, INPUT_AXIS[inp])
    tf = transfer_function(model, inp, out)
    A, B, C, D = model.output(out)
    j = model.inputs.index(inp)
    for w in (0.05, 0.7, 3.0, 20.0):
        s = 1j * w
        want = _freq_response(A, B[:, [j]], C, D[:, [j]], s)
        got = np.polyval(tf.num, s) / np.polyval(tf.den, s)
        assert abs(got - want) <= 1e-8 * max(1.0, abs(want))
    # poles are the model's eigenvalues (plus the heading integrator for psi)
    want_poles = np.sort_complex(np.linalg.eigvals(A))
    assert np.allclose(np.sort_complex(tf.poles), want_poles, atol=1e-7)


@pytest.mark.parametrize("inp,out", PAIRS)
def test_standard_format_reproduces_the_tf(inp, out):
    tf = transfer_function(_model("FC1", INPUT_AXIS[inp]), inp, out)
    sf = tf.standard_format()
    for s in (0.3j, 1.1 + 0.4j, 5j):
        g = sf["gain"] * s ** sf["s_power"]
        for f in sf["numerator"]:
            g *= s / f["a"] + 1 if f["type"] == "first_order" else (s / f["wn"]) ** 2 + 2 * f["zeta"] * s / f["wn"] + 1
        for f in sf["denominator"]:
            g /= s / f["a"] + 1 if f["type"] == "first_order" else (s / f["wn"]) ** 2 + 2 * f["zeta"] * s / f["wn"] + 1
        want = np.polyval(tf.num, s) / np.polyval(tf.den, s)
        assert abs(g - want) <= 1e-6 * abs(want)
    if tf.dc_gain is not None and sf["s_power"] == 0:
        assert np.isclose(sf["gain"], tf.dc_gain, rtol=1e-9)


def test_against_python_control():
    model = _model("FC1", "longitudinal")
    A, B, C, D = model.output("theta")
    ref = control.ss2tf(control.ss(A, B, C, D))
    tf = transfer_function(model, "elevator", "theta")
    num = np.array(ref.num[0][0]) / ref.den[0][0][0]
    num = num[np.argmax(np.abs(num) > 1e-9 * np.abs(num).max()) :]  # drop round-off leading terms
    assert np.allclose(num, tf.num, rtol=1e-8, atol=1e-12)
    assert np.isclose(control.dcgain(ref), tf.dc_gain, rtol=1e-9)


def test_dc_gain_is_minus_c_ainv_b():
    model = _model("FC1-ND", "longitudinal")
    A, B, C, D = model.output("alpha")
    tf = transfer_function(model, "elevator", "alpha")
    assert np.isclose(tf.dc_gain, (-C @ np.linalg.solve(A, B) + D)[0, 0], rtol=1e-9)


def test_gamma_is_theta_minus_alpha():
    model = _model("FC1", "longitudinal")
    g, t, a = (transfer_function(model, "elevator", o) for o in ("gamma", "theta", "alpha"))
    s = 0.9j
    val = lambda tf: np.polyval(tf.num, s) / np.polyval(tf.den, s)  # noqa: E731
    assert abs(val(g) - (val(t) - val(a))) < 1e-9 * abs(val(g))


def test_nz_has_the_elevator_feedthrough():
    """n_z = V (q - alpha_dot)/g responds instantly to the elevator through Z_de."""
    model = _model("FC1", "longitudinal")
    tf = transfer_function(model, "elevator", "nz")
    assert len(tf.num) == len(tf.den)  # proper, not strictly proper
    assert np.isclose(tf.gain, -model.V / 32.17405 * model.B[1, 0], rtol=1e-6)


def test_heading_has_a_free_integrator():
    tf = transfer_function(_model("FC1", "lateral"), "rudder", "psi")
    assert tf.dc_gain is None
    assert tf.standard_format()["s_power"] == -1


def test_tf_cli_json_contract(tmp_path):
    out = tmp_path / "tf.json"
    assert (
        main(["tf", "nt-33a", "--condition", "FC1", "--input", "elevator", "--output", "theta", "--json", str(out)])
        == 0
    )
    d = json.loads(out.read_text())
    for key in ("input", "output", "num", "den", "zeros", "poles", "gain", "dc_gain"):
        assert key in d
    assert d["input"] == "elevator" and d["output"] == "theta"
    assert all(len(p) == 2 for p in d["poles"]) and len(d["poles"]) == 4
    assert d["gain"] == pytest.approx(d["num"][0] / d["den"][0])


def test_tf_cli_rejects_cross_axis(capsys):
    assert main(["tf", "nt-33a", "-c", "FC1", "--input", "elevator", "--output", "phi"]) == 2
    assert "not a longitudinal output" in capsys.readouterr().err


def test_from_polynomials_normalises():
    tf = from_polynomials([0, 0, 2.0, 4.0], [2.0, 6.0, 4.0])
    assert tf.num == (1.0, 2.0) and tf.den == (1.0, 3.0, 2.0)
    assert tf.dc_gain == pytest.approx(1.0)
