"""JSBSim import (issue 8) and the JSBSim engine-out cross-check (issue 4).

Three shipped models: a single-engine light airplane (c172p), a twin (DHC6) and a jet
transport (737). The reference in every comparison is JSBSim itself, driven here
directly through its Python API (not through :mod:`workbench.importers.jsbsim`): its own
trim and its own ``FGLinearization`` system matrix.
"""

from __future__ import annotations

import math
import os
import subprocess
import sys

import numpy as np
import pytest
import yaml

from workbench.aircraft.loader import parse_aircraft
from workbench.importers.jsbsim import Point, aircraft_yaml, engine_out_trim, import_conditions
from workbench.metrics import engine_out
from workbench.modes.analysis import analyse
from workbench.results.document import results_document

jsbsim = pytest.importorskip("jsbsim", reason="the test extras install jsbsim")

MODELS = {  # model: (altitude ft, true airspeed kt)
    "c172p": (5000.0, 100.0),
    "DHC6": (5000.0, 120.0),
    "737": (30000.0, 450.0),
}
KINEMATIC = {"psi", "latitude", "longitude"}
WORKBENCH = [sys.executable, "-m", "workbench"]


def _jsbsim_system_matrix(model: str, altitude: float, speed: float) -> tuple[list[str], np.ndarray]:
    """JSBSim's own trim and linearization, straight from its API."""
    fdm = jsbsim.FGFDMExec(None)
    fdm.set_debug_level(0)
    assert fdm.load_model(model)
    fdm["ic/h-sl-ft"] = altitude
    fdm["ic/vt-kts"] = speed
    fdm["ic/gamma-deg"] = 0.0
    fdm.run_ic()
    fdm["propulsion/set-running"] = -1
    fdm["simulation/do_simple_trim"] = 1
    lin = jsbsim.FGLinearization(fdm)
    return list(lin.x_names), np.array(lin.system_matrix, dtype=float)


@pytest.fixture(scope="module")
def imported() -> dict[str, str]:
    texts = {}
    for model, (h, v) in MODELS.items():
        facts, conds = import_conditions(model, [Point(h, v)], roll=True)
        texts[model] = aircraft_yaml(model.lower(), model, facts, conds, "I", "CR", ["MIL-F-8785C"], "test")
    return texts


@pytest.mark.parametrize("model", MODELS)
def test_identified_modes_are_the_eigenvalues_of_jsbsim_system_matrix(imported, model):
    names, A = _jsbsim_system_matrix(model, *MODELS[model])
    full = np.linalg.eigvals(A)
    keep = [i for i, n in enumerate(names) if n.lower() not in KINEMATIC]
    assert len(keep) < len(names), "JSBSim's state vector carries psi and position"
    reduced = np.linalg.eigvals(A[np.ix_(keep, keep)])
    # dropping psi/latitude/longitude moves the other roots by this much (round earth)
    shift = max(float(np.min(np.abs(full - lam))) for lam in reduced)
    ac = parse_aircraft(imported[model], path=f"{model}.yaml", stem=model.lower())
    (ca,) = analyse(ac)
    roots = [e for ms in ca.modes.values() for m in ms.modes.values() for e in m.eigenvalues]
    assert {"short_period", "phugoid", "dutch_roll"} <= {n for ms in ca.modes.values() for n in ms.modes}
    # every dynamic root once: the two axis models share one coupled matrix
    assert len(roots) == len(reduced)
    unused = list(reduced)
    for lam in roots:
        j = int(np.argmin([abs(lam - r) for r in unused]))
        # the file keeps 10 significant digits: roots agree to ~1e-8 relative
        assert abs(lam - unused.pop(j)) <= 1e-6 * max(1.0, abs(lam)), (model, lam)
        assert float(np.min(np.abs(full - lam))) <= shift + 1e-6 * max(1.0, abs(lam)), (model, lam)


def test_c172p_modes_match_jsbsim_printed_digits(imported):
    """The numbers quoted in the README for c172p, 5000 ft, 100 kt TAS."""
    (ca,) = analyse(parse_aircraft(imported["c172p"], path="c172p.yaml", stem="c172p"))
    sp, dr, roll = ca.mode("short_period"), ca.mode("dutch_roll"), ca.mode("roll")
    assert sp.wn == pytest.approx(6.542, abs=5e-4) and sp.zeta == pytest.approx(0.5976, abs=5e-5)
    assert dr.wn == pytest.approx(2.282, abs=5e-4) and dr.zeta == pytest.approx(0.1852, abs=5e-5)
    assert -1.0 / roll.eigenvalues[0].real == pytest.approx(0.160, abs=5e-4)


def test_imported_file_carries_the_model_geometry_mass_and_controls(imported):
    fdm = jsbsim.FGFDMExec(None)
    fdm.set_debug_level(0)
    fdm.load_model("737")
    fdm.run_ic()
    ac = parse_aircraft(imported["737"], path="737.yaml", stem="737")
    fc = ac.conditions[0]
    assert ac.S == pytest.approx(fdm["metrics/Sw-sqft"], rel=1e-9)
    assert ac.b == pytest.approx(fdm["metrics/bw-ft"], rel=1e-9)
    assert fc.weight == pytest.approx(fdm["inertia/weight-lbs"], rel=1e-9)
    assert len(fc.engines) == 2 and fc.engines[0].y == pytest.approx(-fc.engines[1].y, rel=1e-6)
    assert fc.controls.aileron.max > 0 and fc.controls.rudder.max > 0


def test_repeated_imports_are_byte_identical(tmp_path):
    outs = []
    for k in range(2):
        out = tmp_path / str(k) / "c172p.yaml"
        cmd = [*WORKBENCH, "import-jsbsim", "c172p", "--altitude", "5000ft", "--speed", "100kt", "--speed", "80kt"]
        r = subprocess.run([*cmd, "--nonlinear-roll", "--out", str(out)], capture_output=True, text=True)
        assert r.returncode == 0, r.stderr
        outs.append(out.read_bytes())
    assert outs[0] == outs[1]
    ac = yaml.safe_load(outs[0])
    assert [c["id"] for c in ac["conditions"]] == ["h5000ft-v100ktas", "h5000ft-v80ktas"]
    assert ac["conditions"][0]["speed"] == pytest.approx(100 * 1.6878098571, rel=1e-9) or str(
        ac["conditions"][0]["speed"]
    ).startswith("168.78")


def test_import_then_report_from_the_command_line(tmp_path):
    """The README's example, as written."""
    env = {**os.environ, "SOURCE_DATE_EPOCH": "1765670400"}
    r = subprocess.run(
        [*WORKBENCH, "import-jsbsim", "c172p", "--altitude", "5000ft", "--speed", "100kt", "--out", "c172p.yaml"],
        cwd=tmp_path, capture_output=True, text=True, env=env,
    )
    assert r.returncode == 0, r.stderr
    assert "no --class given; Class I assumed" in r.stderr and "no --phase given" in r.stderr
    r = subprocess.run(
        [*WORKBENCH, "report", "c172p.yaml", "--out", "reports", "--format", "html"],
        cwd=tmp_path, capture_output=True, text=True, env=env,
    )
    assert r.returncode == 0, r.stderr
    html = (tmp_path / "reports" / "c172p.html").read_text()
    assert "MIL-F-8785C 3.3.1.1" in html and "state_space/body" in html


def test_untrimmable_model_gets_the_diagnostic_and_writes_nothing(tmp_path):
    out = tmp_path / "c310.yaml"
    r = subprocess.run(
        [*WORKBENCH, "import-jsbsim", "c310", "--altitude", "5000ft", "--speed", "120kt", "--out", str(out)],
        capture_output=True, text=True,
    )
    assert r.returncode == 2
    assert "Traceback" not in r.stderr and r.stdout == ""
    line = r.stderr.strip().splitlines()[-1]
    assert line.startswith("error: JSBSim could not trim c310 at 5000 ft, 120 kt TAS")
    assert "not trimmable: udot" in line  # the axis JSBSim named
    for acc in ("udot", "vdot", "wdot", "pdot", "qdot", "rdot"):
        assert f"{acc} " in line.split("Residual accelerations")[1]
    assert "Suggestion: the thrust cannot balance the drag" in line
    assert not out.exists() and list(tmp_path.iterdir()) == []


@pytest.mark.parametrize(
    "args, message",
    [
        (["c999"], "JSBSim could not load the model 'c999' from the jsbsim wheel"),
        (["c172p", "--speed", "100 furlong"], "--speed '100 furlong'"),
        (["c172p", "--weight", "100lbf"], "--weight 100 lbf: the model weighs"),
    ],
)
def test_bad_import_arguments_are_one_line_errors(tmp_path, args, message):
    out = tmp_path / "x.yaml"
    base = ["--altitude", "5000ft"] + ([] if "--speed" in args else ["--speed", "100kt"])
    r = subprocess.run([*WORKBENCH, "import-jsbsim", *args, *base, "--out", str(out)], capture_output=True, text=True)
    assert r.returncode == 2, r.stderr
    assert "Traceback" not in r.stderr and message in r.stderr
    assert not out.exists()


# ----------------------------------------------------------- nonlinear roll cross-check


def test_nonlinear_roll_is_shown_beside_the_linear_prediction(imported):
    ac = parse_aircraft(imported["c172p"], path="c172p.yaml", stem="c172p")
    doc = results_document(ac)
    roll = doc["conditions"][0]["roll_response"]
    nl = roll["nonlinear"]
    rows = {r["bank"]["value"]: r for r in nl["time_to_bank"]}
    # the linear column is the findings' metric, the nonlinear one the crossing of JSBSim's history
    metrics = doc["conditions"][0]["metrics"]
    assert rows[30]["linear"]["value"] == metrics["roll_performance.time_to_bank_30"]["value"]
    t, phi = np.array(nl["t"]["value"]), np.array(nl["phi"]["value"])
    i = int(np.argmax(np.abs(phi) >= 30.0))
    assert t[i - 1] <= rows[30]["nonlinear"]["value"] <= t[i]
    # small bank changes: the linear model is JSBSim's own linearization, they agree closely
    assert abs(rows[30]["difference"]["value"]) < 10.0
    assert rows[30]["nonlinear"]["unit"] == "s" and rows[30]["difference"]["unit"] == "percent"
    assert max(abs(phi)) > 180.0, "the Euler angle is unwrapped: a full roll is timed"


# ----------------------------------------------------------- engine out (issue 4)


@pytest.fixture(scope="module")
def dhc6() -> dict[float, str]:
    out = {}
    for speed in (120.0, 90.0):
        facts, conds = import_conditions("DHC6", [Point(5000.0, speed)])
        out[speed] = aircraft_yaml("dhc6", "DHC6", facts, conds, "II-L", "CR", ["MIL-F-8785C"], "test")
    return out


def _workbench_trim(text: str, js) -> tuple[float, float, float]:
    """(bank, aileron, rudder) in deg of the workbench's zero-sideslip trim (the product's
    code path: stability-axis lateral model, rotated inertia, engine_moment), with the
    failed engine's thrust loss as JSBSim computed it. The linear trim is linear in the bank."""
    (ca,) = analyse(parse_aircraft(text, path="dhc6.yaml", stem="dhc6"))
    fc, model = ca.condition, ca.models["lateral"]
    dead = min(fc.engines, key=lambda e: e.y)  # engine 0 of the JSBSim model is the left one
    # changes from the symmetric trim, throttles held: the failed engine's thrust is lost at its arm
    N_body = engine_out.engine_moment(dead.model_copy(update={"thrust": js.thrust_live - js.thrust_dead}), js.V, 0.0)
    t0, t1 = (engine_out.trim(fc, model, N_body, phi, js.V) for phi in (0.0, 0.01))
    phi = -t0.beta * 0.01 / (t1.beta - t0.beta)
    t = engine_out.trim(fc, model, N_body, phi, js.V)
    assert abs(t.beta) < 1e-12
    return math.degrees(phi), math.degrees(t.delta_a), math.degrees(t.delta_r)


def _body_axis_trim(text: str, N_body: float) -> np.ndarray:
    """The same trim solved directly on JSBSim's body-axis matrices as written in the file."""
    c = yaml.safe_load(text)["conditions"][0]
    ss, inertia = c["state_space"], c["inertia"]
    A, B = np.array(ss["A"]), np.array(ss["B"])
    rows = [ss["states"].index(x) for x in ("beta", "p", "r")]
    M = np.column_stack(
        [A[rows, ss["states"].index("phi")], B[rows, ss["inputs"].index("aileron")], B[rows, ss["inputs"].index("rudder")]]
    )
    inertia = {k: float(str(v).split()[0]) for k, v in inertia.items() if k != "axes"}  # "1524.5 slug*ft^2"
    J = np.array([[inertia["Ixx"], -inertia["Ixz"]], [-inertia["Ixz"], inertia["Izz"]]])
    pdot, rdot = np.linalg.solve(J, [0.0, N_body])
    return np.degrees(np.linalg.solve(M, [0.0, -pdot, -rdot]))


@pytest.mark.parametrize("speed", [120.0, 90.0])
def test_engine_out_trim_against_jsbsim(dhc6, speed):
    """Zero-sideslip trim with the left engine failed (feathered, throttles held).

    1. JSBSim's propulsion yawing moment changes by exactly the workbench's engine_moment
       (the DHC6 model has no propeller torque or side force: both changes are zero).
    2. The workbench's trim (stability axes) equals the trim solved on JSBSim's body-axis
       linearization: the axis transformations, inertia and moment rows are exact.
    3. Against JSBSim's nonlinear trim, the directions agree; the differences (README:
       bank 0.07 %, rudder 0.3 %, aileron 0.1 deg at 120 kt) are JSBSim's nonlinearity,
       since (2) holds to 1e-6."""
    js = engine_out_trim("DHC6", Point(5000.0, speed), dead=0)
    assert max(abs(x) for x in js.residual) < 1e-6
    (ca,) = analyse(parse_aircraft(dhc6[speed], path="dhc6.yaml", stem="dhc6"))
    dead = min(ca.condition.engines, key=lambda e: e.y)
    Y, L, N = js.propulsion_change
    assert N == pytest.approx(dead.y * (js.thrust_live - js.thrust_dead), rel=1e-6)
    assert abs(Y) < 1e-6 * abs(N) and abs(L) < 1e-6 * abs(N)
    bank, aileron, rudder = _workbench_trim(dhc6[speed], js)
    assert [bank, aileron, rudder] == pytest.approx(list(_body_axis_trim(dhc6[speed], N)), rel=1e-6)
    # left engine out: bank and rudder toward the live (right) engine, as JSBSim has them
    assert bank > 0 and js.phi > 0 and rudder < 0 and js.delta_r < 0
    assert aileron * js.delta_a > 0
