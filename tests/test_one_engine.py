"""One engine per concept: a sweep point at the condition's own speed, altitude and weight
is the condition `workbench check` evaluates (same models, same numbers), and away from it
the sweep's documented small-change rules hold (computed here independently)."""

from __future__ import annotations

import math
from pathlib import Path

import numpy as np
import pytest

from workbench.aircraft.atmosphere import isa
from workbench.aircraft.loader import load_aircraft
from workbench.catalogue.grading import STATUS_CODES, WORSE
from workbench.catalogue.records import load_catalogue
from workbench.dynamics.linear_model import lateral, longitudinal
from workbench.dynamics.nondimensional import converted_condition
from workbench.modes.analysis import analyse_condition
from workbench.results.document import condition_findings
from workbench.sweep.grid import Vary, make_grid, points, sweep_condition
from workbench.sweep.models import lateral as stacked_lateral
from workbench.sweep.models import longitudinal as stacked_longitudinal
from workbench.sweep.run import SweepJob, run_sweep, swept_records

DB = Path(__file__).parent.parent / "aircraft_db"
STATE_SPACE = Path(__file__).parent / "data" / "c172p-jsbsim.yaml"


def _cases() -> list[tuple[str, str]]:
    out = []
    for path in sorted(DB.glob("*.yaml")):
        ac = load_aircraft(path)
        out += [(str(path), c.id) for c in ac.conditions]
    ss = load_aircraft(STATE_SPACE)
    out += [(str(STATE_SPACE), c.id) for c in ss.conditions if c.state_space is not None]
    return out


CASES = _cases()
_CATALOGUE = load_catalogue()


def _own_grid(fc):
    return make_grid(
        [
            Vary("speed", fc.V, fc.V, 1),
            Vary("altitude", fc.altitude, fc.altitude, 1),
            Vary("weight", fc.weight, fc.weight, 1),
        ]
    )


def _one_point(ac, cid, grid=None):
    given = ac.condition(cid)
    grid = grid or _own_grid(given)
    fc = sweep_condition(ac, cid, grid=grid)
    recs, _skipped = swept_records(_CATALOGUE, ac.basis)
    return fc, run_sweep(SweepJob(ac, fc, grid, None, tuple(recs)))


def test_every_embedded_kind_is_covered():
    kinds = {
        ("aero" if c.aero else "dimensional" if c.dimensional else "state_space")
        for path, cid in CASES
        for c in [load_aircraft(path).condition(cid)]
    }
    assert kinds == {"aero", "dimensional", "state_space"} and len(CASES) >= 25
    augmented = [(p, c) for p, c in CASES if load_aircraft(p).condition(c).sas]
    throttle = [
        (p, c) for p, c in augmented if any(lp.surface == "throttle" for lp in load_aircraft(p).condition(c).sas)
    ]
    assert len(augmented) >= 2 and throttle  # the yaw damper and the 747 autothrottle


def test_yaw_damper_sweep_grades_the_augmented_dutch_roll():
    """`workbench sweep boeing-747-yaw-damper` without --bare: the Dutch roll of the aircraft
    with its yaw damper (Level 1 at the condition, as check says: the equivalent system's, from
    the same fit at the point), not the bare airframe's."""
    from workbench.metrics.registry import compute_metrics

    ac = load_aircraft(DB / "boeing-747-yaw-damper.yaml")
    cid = "cruise-40kft"
    fc = ac.condition(cid)
    ca = analyse_condition(ac, fc)
    zeta = compute_metrics(ca)["dutch_roll.zeta"].value
    assert zeta != pytest.approx(ca.mode("dutch_roll").zeta, rel=1e-3)  # the fit's, not the root's
    _held, res = _one_point(ac, cid)
    assert float(res.metrics["dutch_roll.zeta"].value[0]) == pytest.approx(zeta, rel=1e-9)
    assert int(res.findings["MIL-F-8785C 3.3.1.1"].level[0]) == 1
    grid = _own_grid(fc)
    bare = sweep_condition(ac, cid, bare=True, grid=grid)
    recs, _skipped = swept_records(_CATALOGUE, ac.basis)
    open_loop = run_sweep(SweepJob(ac, bare, grid, None, tuple(recs)))
    bare_zeta = ca.bare().mode("dutch_roll").zeta
    assert float(open_loop.metrics["dutch_roll.zeta"].value[0]) == pytest.approx(bare_zeta, rel=1e-9)
    assert bare_zeta < 0.5 * zeta and int(open_loop.findings["MIL-F-8785C 3.3.1.1"].level[0]) > 1


def test_a_throttle_loop_is_swept_at_its_own_point_only():
    from workbench.errors import InputError

    ac = next(
        load_aircraft(p)
        for p, c in CASES
        if any(lp.surface == "throttle" for lp in load_aircraft(p).condition(c).sas or ())
    )
    fc = next(c for c in ac.conditions if any(lp.surface == "throttle" for lp in c.sas or ()))
    grid = make_grid([Vary("speed", fc.V, fc.V + 10.0, 2)])
    with pytest.raises(InputError, match="throttle loop"):
        sweep_condition(ac, fc.id, grid=grid)
    assert sweep_condition(ac, fc.id, bare=True, grid=grid).sas is None


@pytest.mark.parametrize("path,cid", CASES, ids=[f"{Path(p).stem}:{c}" for p, c in CASES])
def test_own_point_equals_check(path, cid):
    """At its own point a one-point sweep gives check's findings (status, Level, margin to
    1e-9 relative) and the condition's own flight values, exactly."""
    ac = load_aircraft(path)
    given = ac.condition(cid)
    fc, res = _one_point(ac, cid)
    flight = {k: float(v[0]) for k, v in res.flight.items()}
    assert flight["alpha"] == math.degrees(given.alpha0)
    assert flight["qbar"] == given.qbar and flight["mach"] == given.mach
    assert flight["speed"] == given.V and flight["altitude"] == given.altitude and flight["weight"] == given.weight
    if given.aero is not None:
        assert flight["CL"] == given.aero["CL"]
    elif given.dimensional is not None:  # the converted set's trim CL
        assert flight["CL"] == converted_condition(ac, given).aero["CL"]
    check = {f["requirement"]: f for f in condition_findings(analyse_condition(ac, given), _CATALOGUE)[0]}
    differ = []
    for rid, ra in res.findings.items():
        f = check[rid]
        status = STATUS_CODES[ra.status[0]]
        level = None if ra.level[0] in (0, WORSE) else int(ra.level[0])
        margin = None if np.isnan(ra.margin[0]) else float(ra.margin[0])
        same = status == f["status"]
        if same and status in ("pass", "fail"):
            same = level == f["level"]
            if f["margin"] is None or margin is None:
                same = same and f["margin"] is None and margin is None
            else:
                same = same and (margin == f["margin"] or margin == pytest.approx(f["margin"], rel=1e-9, abs=1e-12))
        if not same:
            differ.append((rid, (f["status"], f["level"], f["margin"]), (status, level, margin)))
    assert differ == [], differ


def test_747_fc2_nd_own_point_and_small_change():
    """FC2-ND gives alpha 5.7 deg with W/(qbar S) = 1.1165 (not its CL): the own point keeps
    5.7 deg; 10 ft/s faster alpha moves by dCL/CL_alpha, dCL from W cos(gamma)/(qbar S) at both."""
    ac = load_aircraft(DB / "boeing-747-100.yaml")
    fc = ac.condition("FC2-ND")
    assert math.degrees(fc.alpha0) == pytest.approx(5.7, abs=1e-12)
    V1 = fc.V + 10.0
    grid = make_grid([Vary("speed", fc.V, V1, 2), Vary("altitude", fc.altitude, fc.altitude, 1)])
    held = sweep_condition(ac, "FC2-ND", grid=grid)
    P = points(ac, held, grid, np.arange(2), None)
    assert P.alpha0[0] == fc.alpha0 and P.aero["CL"][0] == fc.aero["CL"] and P.qbar[0] == fc.qbar
    # independently: the ISA ratio at one altitude is 1, so qbar scales with V^2
    q1 = fc.qbar * (V1 / fc.V) ** 2
    dCL = fc.weight * math.cos(fc.gamma0) / (ac.S) * (1 / q1 - 1 / fc.qbar)
    assert P.qbar[1] == pytest.approx(q1, rel=1e-14)
    assert P.alpha0[1] == pytest.approx(fc.alpha0 + dCL / fc.aero["CL_alpha"], rel=1e-12)
    assert P.aero["CD"][1] == pytest.approx(fc.aero["CD"] + dCL * fc.aero["CD_alpha"] / fc.aero["CL_alpha"], rel=1e-12)
    assert P.mach[1] == pytest.approx(fc.mach * V1 / fc.V, rel=1e-14)
    assert dCL < 0 and P.alpha0[1] < fc.alpha0


def test_given_qbar_and_mach_are_honoured():
    """A condition whose given qbar (747 FC6) or Mach differs from the ISA keeps it at its own
    point and scales it by ISA ratios elsewhere."""
    ac = load_aircraft(DB / "boeing-747-100.yaml")
    fc = ac.condition("FC6")
    assert abs(fc.qbar - 0.5 * isa(fc.altitude).rho * fc.V**2) > 0.02 * fc.qbar
    h1 = fc.altitude + 3000.0
    grid = make_grid([Vary("altitude", fc.altitude, h1, 2)])
    P = points(ac, sweep_condition(ac, "FC6"), grid, np.arange(2), None)
    assert P.qbar[0] == fc.qbar and P.mach[0] == fc.mach
    assert P.qbar[1] == pytest.approx(fc.qbar * isa(h1).rho / isa(fc.altitude).rho, rel=1e-14)
    assert P.mach[1] == pytest.approx(fc.mach * isa(fc.altitude).a / isa(h1).a, rel=1e-14)


@pytest.mark.parametrize("aid,cid", [("boeing-747-100", "FC2"), ("nt-33a", "FC1"), ("navion", "nominal")])
def test_dimensional_delta_rule(aid, cid):
    """Away from a dimensional condition the model is the condition's dimensional model plus
    (non-dimensional model at the point - non-dimensional model at the condition), each
    built here as the single-condition model of a written-out condition."""
    import dataclasses

    ac = load_aircraft(DB / f"{aid}.yaml")
    given = ac.condition(cid)
    nd = converted_condition(ac, given)
    V, h, W = given.V + 20.0, given.altitude + 2000.0, given.weight * 1.1
    grid = make_grid([Vary("speed", V, V, 1), Vary("altitude", h, h, 1), Vary("weight", W, W, 1)])
    P = points(ac, sweep_condition(ac, cid), grid, np.arange(1), None)
    # the non-dimensional condition at the point, by the documented rules
    ratio = isa(h).rho / isa(given.altitude).rho
    q = given.qbar * ratio * (V / given.V) ** 2
    dCL = W * math.cos(given.gamma0) / (q * ac.S) - given.weight * math.cos(given.gamma0) / (given.qbar * ac.S)
    d = dict(nd.aero)
    alpha = given.alpha0 + dCL / d["CL_alpha"]
    d["CD"] = d["CD"] + dCL * d["CD_alpha"] / d["CL_alpha"]
    d["CL"] = d["CL"] + dCL
    st = given.inertia.rotated(given.alpha0, "stability").rotated(given.alpha0 - alpha, "body")
    k = W / given.weight
    inertia = dataclasses.replace(st, axes="stability", Ixx=st.Ixx * k, Iyy=st.Iyy * k, Izz=st.Izz * k, Ixz=st.Ixz * k)
    at = dataclasses.replace(
        nd,
        V=V,
        altitude=h,
        weight=W,
        mass=given.mass * k,
        qbar=q,
        rho=given.rho * ratio,
        mach=given.mach * (V / given.V) * isa(given.altitude).a / isa(h).a,
        alpha0=alpha,
        aero=d,
        inertia=inertia,
    )
    for single, stacked in ((longitudinal, stacked_longitudinal), (lateral, stacked_lateral)):
        want_A = single(ac, given).A + (single(ac, at).A - single(ac, nd).A)
        want_B = single(ac, given).B + (single(ac, at).B - single(ac, nd).B)
        got = stacked(ac, P)
        scale = np.abs(want_A).max()
        np.testing.assert_allclose(got.A[0], want_A, rtol=1e-10, atol=1e-13 * scale)
        np.testing.assert_allclose(got.B[0], want_B, rtol=1e-10, atol=1e-13 * np.abs(want_B).max())
        # and it is not the non-dimensional model alone (the anchoring is visible)
        assert not np.array_equal(got.A[0], single(ac, at).A)
    lon = stacked_longitudinal(ac, P)
    d_given, d_at, d_nd = (longitudinal(ac, c).derivatives for c in (given, at, nd))
    for name, v in lon.derivatives.items():
        assert v[0] == pytest.approx(d_given[name] + (d_at[name] - d_nd[name]), rel=1e-10, abs=1e-13), name


def test_state_space_own_point_only():
    """A state-space condition sweeps at its own point (the given matrices) and nowhere else."""
    from workbench.errors import InputError

    ac = load_aircraft(STATE_SPACE)
    cid = next(c.id for c in ac.conditions if c.state_space is not None)
    fc = ac.condition(cid)
    grid = _own_grid(fc)
    P = points(ac, sweep_condition(ac, cid, grid=grid), grid, np.arange(1), None)
    for single, stacked in ((longitudinal, stacked_longitudinal), (lateral, stacked_lateral)):
        assert np.array_equal(stacked(ac, P).A[0], single(ac, fc).A)
    off = make_grid([Vary("speed", fc.V, fc.V + 10.0, 2)])
    with pytest.raises(InputError, match="state_space block.*own point only.*--vary speed leaves it"):
        sweep_condition(ac, cid, grid=off)
    with pytest.raises(InputError, match="own point only"):
        points(ac, fc, off, np.arange(2), None)
