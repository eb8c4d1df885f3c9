"""Dimensional -> non-dimensional conversion (``workbench.dynamics.nondimensional``): for every
dimensional condition of the embedded database the converted ``aero`` set gives the same
linear models (A, B, the steady-manoeuvre derivatives, hence the modes) as the dimensional
set; sets the aero form cannot represent are refused with the term named."""

from __future__ import annotations

import warnings

import numpy as np
import pytest
import yaml

from workbench.aircraft.database import embedded_path
from workbench.aircraft.loader import load_aircraft, parse_aircraft
from workbench.dynamics.linear_model import lateral, longitudinal
from workbench.dynamics.nondimensional import converted_condition, to_nondimensional
from workbench.errors import InputError

_DB = sorted(embedded_path("navion").parent.glob("*.yaml"))


def _dimensional_cases() -> list[tuple[str, str]]:
    out = []
    with warnings.catch_warnings():
        warnings.simplefilter("ignore")
        for path in _DB:
            ac = load_aircraft(path)
            out += [(path.stem, fc.id) for fc in ac.conditions if fc.dimensional is not None]
    return out


CASES = _dimensional_cases()


def test_every_dimensional_condition_is_covered():
    ids = {a for a, _c in CASES}
    assert {"nt-33a", "boeing-747-100", "x-15", "a-4d", "a-7a", "navion"} <= ids
    assert sum(a == "boeing-747-100" for a, _c in CASES) == 10


def _close(got: np.ndarray, want: np.ndarray) -> None:
    # structural zeros of the stability-axis form come out of the body-axis rotation as
    # rounding (1e-18); everything else must agree to 1e-9
    np.testing.assert_allclose(got, want, rtol=1e-9, atol=1e-12 * np.abs(want).max())


@pytest.mark.parametrize("aid,cid", CASES)
def test_round_trip_models_equal(aid, cid):
    with warnings.catch_warnings():
        warnings.simplefilter("ignore")
        ac = load_aircraft(embedded_path(aid))
    fc = ac.condition(cid)
    nd = converted_condition(ac, fc)
    assert nd.dimensional is None and nd.aero is not None
    for build in (longitudinal, lateral):
        dim, conv = build(ac, fc), build(ac, nd)
        assert dim is not None and conv is not None
        assert conv.source == "aero"
        _close(conv.A, dim.A)
        _close(conv.B, dim.B)
        for k, v in dim.derivatives.items():
            assert conv.derivatives[k] == pytest.approx(v, rel=1e-9, abs=1e-12), k
        ev_d, ev_c = np.sort_complex(np.linalg.eigvals(dim.A)), np.sort_complex(np.linalg.eigvals(conv.A))
        np.testing.assert_allclose(ev_c, ev_d, rtol=1e-8)


def test_747_fc2_matches_table_ix2():
    """FC2's converted set (from the body-axis, primed Tables IX-4/IX-8) against Table
    IX-2's stability-axis FC2-ND: every derivative both give agrees to the tables' rounding
    (2 %), the inferred trim drag included; the body-axis X_de is the tilt of the lift
    (CD_de vanishes). Not compared: Cm_u (-0.0075 from the starred M_u*, 0.067 from Table
    IX-2's Cm_M: the tables disagree there)."""
    ac = load_aircraft(embedded_path("boeing-747-100"))
    got = to_nondimensional(ac, ac.condition("FC2")).aero
    table = ac.condition("FC2-ND").aero
    assert table is not None
    keys = [k for k in table if k in got and not k.endswith("_u") and table[k] != 0]
    assert len(keys) == 23
    for k in keys:
        assert got[k] == pytest.approx(table[k], rel=0.02), k
    assert got["CL_u"] == pytest.approx(0.249 * table["CL_M"], rel=0.07)
    assert abs(got["CD_de"]) < 1e-3


def _with(aid: str, cid: str, edit) -> str:
    raw = yaml.safe_load(embedded_path(aid).read_text())
    c = next(c for c in raw["conditions"] if c["id"] == cid)
    edit(c)
    return yaml.safe_dump(raw, sort_keys=False)


def test_explicit_udot_term_is_refused():
    """An explicit u_dot derivative survives into stability axes, where the aero form has
    none: the dimensional model differs from any aero model, and the conversion says so."""
    text = _with("nt-33a", "FC1", lambda c: c["dimensional"].update(Z_udot=0.01))
    ac = parse_aircraft(text, "t.yaml")
    fc = ac.condition("FC1")
    with pytest.raises(InputError) as e:
        converted_condition(ac, fc)
    assert e.value.key.startswith("dimensional.") and e.value.key.endswith("dot") and e.value.condition == "FC1"
    assert "cannot be converted exactly" in str(e.value)


def test_missing_inertia_is_refused():
    def drop(c):
        c.pop("inertia")
        for k in [k for k in c["dimensional"] if k[0] in "YLN"]:
            del c["dimensional"][k]

    ac = parse_aircraft(_with("boeing-747-100", "FC2", drop), "t.yaml")
    with pytest.raises(InputError) as e:
        to_nondimensional(ac, ac.condition("FC2"))
    assert (e.value.key, e.value.condition, e.value.file) == ("inertia", "FC2", "t.yaml")


def test_non_positive_equivalent_drag_is_stated():
    """A positive (speed-unstable) X_u* still converts exactly, with the unphysical
    equivalent drag said, not hidden."""
    ac = parse_aircraft(_with("navion", "nominal", lambda c: c["dimensional"].update(X_u=0.02)), "navion.yaml")
    fc = ac.condition("nominal")
    conv = to_nondimensional(ac, fc)
    assert conv.aero["CD"] < 0 and any("not positive" in n for n in conv.notes)
    nd = converted_condition(ac, fc)
    _close(longitudinal(ac, nd).A, longitudinal(ac, fc).A)
    plain = load_aircraft(embedded_path("navion"))
    assert not any("not positive" in n for n in to_nondimensional(plain, plain.condition("nominal")).notes)
