"""The ``state_space`` block of the aircraft file, without JSBSim installed.

``tests/data/c172p-jsbsim.yaml`` was written by ``workbench import-jsbsim c172p
--altitude 5000ft --speed 100kt --nonlinear-roll`` (JSBSim 1.3.3); tests/test_jsbsim.py
checks such files against JSBSim itself.
"""

from __future__ import annotations

from pathlib import Path

import numpy as np
import pytest
import yaml

from workbench.aircraft.loader import load_aircraft
from workbench.cli import main
from workbench.modes.analysis import analyse

FILE = Path(__file__).parent / "data" / "c172p-jsbsim.yaml"
GOOD = FILE.read_text()
STATES = "states: [u, alpha, theta, q, rpm_0, beta, phi, p, psi, r, latitude, longitude, altitude]"
UNITS = "state_units: [ft/s, rad, rad, rad/s, rpm, rad, rad, rad/s, rad, rad/s, rad, rad, ft]"


def _sub(old: str, new: str) -> str:
    assert GOOD.count(old) == 1, old
    return GOOD.replace(old, new)


def _first_A_row() -> str:
    """The first line after ``A:``: row 0 of the system matrix."""
    lines = GOOD.splitlines()
    return lines[lines.index("      A:") + 1]


CASES = {
    "duplicate state": (_sub(STATES, STATES.replace("rpm_0", "u")), ["states", "duplicate name(s): u"]),
    "lateral incomplete": (_sub(STATES, STATES.replace(" r,", " yaw_rate,")), ["missing r"]),
    "wrong unit": (_sub(UNITS, UNITS.replace("ft/s, rad,", "ft/s, ft,", 1)), ["state 'alpha'", "ft"]),
    "units count": (_sub(UNITS, UNITS.replace(", ft]", "]")), ["state_units has 12 entries for 13 states"]),
    "axes": (_sub("axes: body\n      states", "axes: wind\n      states"), ["state_space.axes"]),
    "A shape": (_sub(_first_A_row(), _first_A_row().rsplit(",", 1)[0] + "]"), ["A must be 13 x 13"]),
    "not finite": (_sub(_first_A_row(), _first_A_row().replace("[", "[.nan, ", 1).rsplit(",", 1)[0] + "]"), ["A[0][0]"]),
}


@pytest.mark.parametrize("name", sorted(CASES))
def test_bad_state_space_is_a_clear_error(name, tmp_path, capsys):
    text, needles = CASES[name]
    path = tmp_path / "c172p-jsbsim.yaml"
    path.write_text(text)
    out = tmp_path / "out.json"
    code = main(["check", str(path), "--json", str(out)])
    err = capsys.readouterr().err
    assert code == 2 and not out.exists() and "Traceback" not in err
    line = err.strip().splitlines()[-1]
    for needle in ["c172p-jsbsim.yaml", "h5000ft-v100ktas", *needles]:
        assert needle in line, (needle, line)


def test_modes_are_the_eigenvalues_of_the_file_matrix():
    """The identified modes are the roots of A without psi, latitude, longitude, each once."""
    ac = load_aircraft(FILE)
    (ca,) = analyse(ac)
    ss = yaml.safe_load(GOOD)["conditions"][0]["state_space"]
    keep = [i for i, s in enumerate(ss["states"]) if s not in ("psi", "latitude", "longitude")]
    A = np.array(ss["A"])[np.ix_(keep, keep)]
    expected = sorted(np.linalg.eigvals(A), key=lambda z: (round(z.real, 9), z.imag))
    got = sorted(
        (e for ms in ca.modes.values() for m in ms.modes.values() for e in m.eigenvalues),
        key=lambda z: (round(z.real, 9), z.imag),
    )
    assert np.allclose(got, expected, rtol=1e-9, atol=1e-12)
    assert ca.mode("short_period").wn == pytest.approx(6.542, abs=5e-4)
    assert ca.mode("dutch_roll").zeta == pytest.approx(0.1852, abs=5e-5)
    # each axis model owns its roots; the assumptions are stated once
    assert len(ca.assumptions) == len(set(ca.assumptions))
    # JSBSim's extra states are modes of their own, said so
    assert "other real 1: mostly rpm_0 (participation 1.00)" in ca.modes["longitudinal"].notes
    assert "other real 2: mostly altitude (participation 0.99)" in ca.modes["longitudinal"].notes


def test_imported_file_report_shows_the_nonlinear_roll(tmp_path, monkeypatch):
    monkeypatch.setenv("SOURCE_DATE_EPOCH", "1765670400")
    assert main(["report", str(FILE), "--out", str(tmp_path), "--format", "html"]) == 0
    html = (tmp_path / "c172p-jsbsim.html").read_text()
    assert "Roll performance: linear model and nonlinear simulation" in html
    assert 'id="nonlinear"' in html  # the dashed JSBSim history in the roll chart
    assert "JSBSim c172p, full aileron command from the trim" in html
