"""The longitudinal path signals a loop may sense: ``gamma`` (theta - alpha, rad), ``hdot``
(V gamma, ft/s) and ``mach`` (u / a, the condition's speed of sound a = V / M).

Each is checked against an independent construction: the closed loop of the signal equals
the closed loop of an equivalent loop written with the existing signals (a ``mach`` loop of
gain g is a ``u`` loop of gain g / a; an ``hdot`` loop is an ``h`` loop with the altimeter's
integrator cancelled by an s), and against control.feedback of the airframe's state space
with the output row written here from the model's matrices. Eigenvalues to 1e-9 (well-scaled
5- to 7-state matrices in double precision).
"""

from __future__ import annotations

import math

import control
import numpy as np
import pytest
import yaml
from conftest import DB

from workbench.aircraft.atmosphere import isa
from workbench.aircraft.loader import load_aircraft, parse_aircraft
from workbench.aircraft.loops import DEFAULT_MODE, GAIN_UNITS, INPUT_AXIS, Loop
from workbench.dynamics.linear_model import longitudinal
from workbench.dynamics.sas import close, sensor_rows
from workbench.dynamics.step import SIGNAL_UNITS, step_summary
from workbench.errors import InputError


def _model(cid: str = "cruise-high"):
    ac = load_aircraft(DB / "boeing-747-roskam.yaml")
    return longitudinal(ac, ac.condition(cid))


def _match(got: np.ndarray, want: np.ndarray) -> float:
    assert len(got) == len(want)
    left, worst = list(got), 0.0
    for w in want:
        i = int(np.argmin([abs(g - w) for g in left]))
        worst = max(worst, abs(left.pop(i) - w))
    return worst


def test_the_signals_are_declared_with_their_units():
    for sig in ("gamma", "hdot", "mach"):
        assert INPUT_AXIS[sig] == "longitudinal" and DEFAULT_MODE[sig] == "phugoid"
    assert (GAIN_UNITS["gamma"], GAIN_UNITS["hdot"], GAIN_UNITS["mach"]) == ("rad/rad", "rad/(ft/s)", "rad/dimensionless")
    assert (SIGNAL_UNITS["gamma"], SIGNAL_UNITS["hdot"], SIGNAL_UNITS["mach"]) == ("rad", "ft/s", "dimensionless")
    # pint reads the gains: degrees of surface per unit Mach, per ft/s
    assert Loop(name="m", input="mach", surface="elevator", gain="20 deg").gain == pytest.approx(math.radians(20.0))
    assert Loop(name="m", input="mach", surface="elevator", gain=-20).gain == -20.0
    assert Loop(name="c", input="hdot", surface="elevator", gain="1 deg/(ft/s)").gain == pytest.approx(math.radians(1))


def test_speed_of_sound_is_the_conditions():
    """40,000 ft, M 0.900, 871 ft/s: a = V / M = 967.8 ft/s; the ISA gives 968.1 ft/s there."""
    m = _model()
    assert m.speed_of_sound == pytest.approx(871.0 / 0.9, rel=1e-12)
    assert m.speed_of_sound == pytest.approx(isa(40000.0).a, rel=1e-3)


def test_sensor_rows_from_the_states():
    m = _model()
    C, D = sensor_rows(m, "gamma")
    assert np.array_equal(C, np.array([0.0, -1.0, 0.0, 1.0])) and not D.any()
    C, D = sensor_rows(m, "hdot")
    assert np.allclose(C, m.V * np.array([0.0, -1.0, 0.0, 1.0]), rtol=1e-15) and not D.any()
    C, D = sensor_rows(m, "mach")
    assert np.allclose(C, np.array([1.0 / m.speed_of_sound, 0.0, 0.0, 0.0]), rtol=1e-15) and not D.any()


def test_mach_loop_is_a_speed_loop_scaled_by_the_speed_of_sound():
    m = _model()
    mach = Loop(name="mach hold", input="mach", surface="elevator", gain=-20.0, actuator="20 1/s")
    speed = Loop(name="speed", input="u", surface="elevator", gain=-20.0 / m.speed_of_sound, actuator="20 1/s")
    got = np.linalg.eigvals(close(m, [mach]).model.A)
    want = np.linalg.eigvals(close(m, [speed]).model.A)
    assert _match(got, want) < 1e-9
    # and the gain moves the roots (not an inert loop)
    assert _match(got, np.append(np.linalg.eigvals(m.A), -20.0)) > 1e-2


def test_hdot_and_gamma_loops_against_control_feedback():
    m = _model("cruise-low")
    plant = control.ss(m.A, m.B, np.array([[0.0, -m.V, 0.0, m.V], [0.0, -1.0, 0.0, 1.0]]), np.zeros((2, 1)))
    servo = control.tf([20.0], [1.0, 20.0])
    for k, (sig, g) in enumerate((("hdot", 0.002), ("gamma", 0.5))):
        lp = Loop(name="x", input=sig, surface="elevator", gain=g, actuator="20 1/s")
        want = control.poles(control.feedback(plant[k, 0] * servo, g, sign=+1))
        assert _match(np.linalg.eigvals(close(m, [lp]).model.A), np.asarray(want)) < 1e-9


def test_step_response_of_a_mach_hold_is_in_mach():
    m = _model()
    lp = Loop(name="mach hold", input="mach", surface="elevator", gain=-20.0, actuator="20 1/s")
    step = step_summary(m, [lp], 0)
    assert step["reference"] == {"value": 1.0, "unit": "dimensionless"}
    assert step["evaluated"] and step["response"]["unit"] == "dimensionless"


def _with(sas: list[dict]):
    data = yaml.safe_load((DB / "boeing-747-roskam.yaml").read_text())
    cond = next(c for c in data["conditions"] if c["id"] == "cruise-high")
    cond["sas"] = sas
    return parse_aircraft(yaml.safe_dump(data, sort_keys=False), "747-signals.yaml")


@pytest.mark.parametrize(
    ("loop", "message"),
    [
        ({"name": "m", "input": "mach", "surface": "rudder", "gain": 1.0}, r"input 'mach' is longitudinal but surface 'rudder'"),
        ({"name": "m", "input": "mach", "surface": "elevator", "gain": "1 rad/ft"}, r"gain: .*"),
        ({"name": "m", "input": "hdot", "surface": "elevator", "gain": "1 deg/ft"}, r"gain: .*"),
    ],
)
def test_bad_signal_loops_are_one_line_errors(loop, message):
    with pytest.raises(InputError, match=r"condition 'cruise-high': key 'sas.*" + message) as info:
        _with([loop])
    assert "\n" not in str(info.value)
