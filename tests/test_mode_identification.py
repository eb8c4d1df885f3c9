"""Mode identification on the cases that break naive (frequency-order) code.

Each case is built from the NT-33A FC1-ND model with physically meaningful changes, so
the expected identification follows from the physics stated in each test.
"""

from __future__ import annotations

import dataclasses

import numpy as np
import pytest
from conftest import DB

from workbench.aircraft import load_aircraft
from workbench.analysis import analyse_condition
from workbench.linear_model import LinearModel
from workbench.modes import identify, participation

AC = load_aircraft(DB / "nt-33a.yaml")
FC = AC.condition("FC1-ND")


def _analyse(**aero):
    changed = dict(FC.aero)
    changed.update(aero)
    return analyse_condition(AC, dataclasses.replace(FC, aero=changed))


def _all_roots(ms) -> list[complex]:
    return sorted((e for m in ms.modes.values() for e in m.eigenvalues), key=lambda z: (z.real, z.imag))


def _check_complete(model: LinearModel, ms) -> None:
    """Every eigenvalue is reported exactly once."""
    got = _all_roots(ms)
    want = sorted(np.linalg.eigvals(model.A), key=lambda z: (z.real, z.imag))
    assert len(got) == len(want)
    assert np.allclose(got, want, atol=1e-9)


def test_classical_modes_have_no_notes():
    ca = _analyse()
    assert set(ca.modes["longitudinal"].modes) == {"short_period", "phugoid"}
    assert set(ca.modes["lateral"].modes) == {"dutch_roll", "roll", "spiral"}
    assert not ca.modes["longitudinal"].notes and not ca.modes["lateral"].notes


def test_short_period_split_into_two_real_roots():
    """Heavy pitch damping (Cm_q -60, Cm_alphadot -20) overdamps the short period."""
    ca = _analyse(Cm_q=-60.0, Cm_alphadot=-20.0)
    sp = ca.mode("short_period")
    assert sp.form == "real_pair" and sp.stable
    assert sp.zeta > 1.0  # the equivalent second-order damping of the two real roots
    assert ca.mode("phugoid").form == "oscillatory"
    assert any("short period is split" in n for n in ca.modes["longitudinal"].notes)
    _check_complete(ca.models["longitudinal"], ca.modes["longitudinal"])


def test_third_oscillatory_mode_from_relaxed_static_stability():
    """Cm_alpha > 0: one short-period root couples with a phugoid root (MIL-STD-1797A's
    third oscillatory mode). No short period or phugoid may be invented."""
    ca = _analyse(Cm_alpha=0.02)
    ms = ca.modes["longitudinal"]
    assert set(ms.modes) == {"third_oscillatory", "pitch_subsidence", "speed_subsidence"}
    assert ms.modes["speed_subsidence"].time_to_double is not None  # the statically unstable airplane diverges
    assert any("third oscillatory" in n for n in ms.notes)
    _check_complete(ca.models["longitudinal"], ms)


def test_coupled_roll_spiral_oscillation():
    """A bank-angle feedback to the ailerons (a roll-attitude autopilot, 3 rad/rad) gives the
    (p, phi) subsystem a stiffness: roll and spiral roots coalesce into an oscillation."""
    lat = _analyse().models["lateral"]
    A = lat.A - 3.0 * np.outer(lat.B[:, 0], np.eye(4)[3])
    model = dataclasses.replace(lat, A=A)
    ms = identify(model)
    assert set(ms.modes) == {"dutch_roll", "roll_spiral"}
    rs = ms.modes["roll_spiral"]
    assert rs.form == "oscillatory"
    assert rs.participation["p"] + rs.participation["phi"] > 0.9
    assert any("roll-spiral" in n for n in ms.notes)
    _check_complete(model, ms)


def test_unstable_dutch_roll_keeps_its_name():
    """Positive yaw damping derivative: the Dutch roll diverges; it is still the Dutch roll."""
    ca = _analyse(Cn_r=0.1, Cn_beta=0.02)
    dr = ca.mode("dutch_roll")
    assert dr.form == "oscillatory" and not dr.stable
    assert dr.zeta < 0 and dr.time_to_double is not None and dr.time_to_half is None
    assert ca.mode("roll") is not None and ca.mode("spiral") is not None


def test_degenerate_dutch_roll_lateral_phugoid():
    """C_nbeta = 0 (Roskam §11.3.3): the Dutch roll degenerates into a slow, slightly
    unstable sideslip-bank oscillation, the 'lateral phugoid'."""
    ca = _analyse(Cn_beta=0.0, Cn_r=-0.05)
    dr = ca.mode("dutch_roll")
    assert dr.form == "oscillatory" and dr.zeta < 0 and dr.wn < 0.8
    assert any("lateral phugoid" in n for n in ca.modes["lateral"].notes)
    assert "roll_spiral" not in ca.modes["lateral"].modes


def test_dutch_roll_split_into_two_real_roots():
    """Almost no weathercock stability (C_nbeta 0.002), strong yaw damping (C_nr -0.5) and no
    dihedral effect: the sideslip-yaw motion is two real roots, reported as such."""
    ca = _analyse(Cl_beta=0.0, Cn_beta=0.002, Cn_r=-0.5)
    dr = ca.mode("dutch_roll")
    assert dr.form == "real_pair" and dr.stable and dr.zeta > 1
    assert any("split into two real roots" in n for n in ca.modes["lateral"].notes)
    _check_complete(ca.models["lateral"], ca.modes["lateral"])


def test_directional_divergence():
    """C_nbeta < 0: one real Dutch-roll root is unstable; no damping ratio is invented."""
    ca = _analyse(Cl_beta=0.0, Cn_beta=-0.02)
    dr = ca.mode("dutch_roll")
    assert dr.form == "real_pair" and not dr.stable
    assert dr.wn is None and dr.zeta is None and dr.time_to_double is not None


def test_no_root_is_forced_into_a_slot():
    """A very strong yaw damper (r -> rudder, 10 rad/(rad/s), no washout) turns the yaw motion
    into a fast yaw-rate subsidence. It is not a spiral and must not be called one."""
    lat = _analyse().models["lateral"]
    model = dataclasses.replace(lat, A=lat.A + np.outer(lat.B[:, 1], 10.0 * np.eye(4)[2]))
    ms = identify(model)
    assert "spiral" not in ms.modes
    other = [m for n, m in ms.modes.items() if n.startswith("other_")]
    assert len(other) == 1 and other[0].participation["r"] > 0.9
    assert any("no root fits the spiral" in n for n in ms.notes)
    _check_complete(model, ms)


def test_extra_states_and_a_surplus_oscillatory_mode():
    """A lightly damped structural mode (two extra states, weakly coupled to q) must not be
    taken for the short period or the phugoid; it is reported as another mode."""
    lon = _analyse().models["longitudinal"]
    n = 6
    A = np.zeros((n, n))
    A[:4, :4] = lon.A
    w, z = 12.0, 0.02
    A[4, 5] = 1.0
    A[5, 4], A[5, 5] = -w * w, -2 * z * w
    A[2, 4] = 0.05  # structural deflection feeds pitch acceleration weakly
    A[5, 2] = 0.5
    B = np.vstack([lon.B, np.zeros((2, 1))])
    model = dataclasses.replace(lon, A=A, B=B, states=lon.states + ("eta", "eta_dot"))
    ms = identify(model)
    assert ms.modes["short_period"].form == "oscillatory"
    assert abs(ms.modes["short_period"].wn - 1.594) < 0.01
    assert abs(ms.modes["phugoid"].wn - 0.1718) < 0.002
    others = [m for name, m in ms.modes.items() if name.startswith("other_")]
    assert len(others) == 1 and abs(others[0].wn - 12.0) < 0.1
    _check_complete(model, ms)


def test_participation_factors_do_not_depend_on_state_units():
    """Scaling a state (ft/s -> knots) changes eigenvectors but not participation factors."""
    lon = _analyse().models["longitudinal"]
    T = np.diag([1 / 1.68781, 1.0, 1.0, 1.0])
    _, _, P1 = participation(lon.A)
    _, _, P2 = participation(T @ lon.A @ np.linalg.inv(T))
    assert np.allclose(np.sort(P1, axis=1), np.sort(P2, axis=1), atol=1e-9)


def test_ambiguity_is_reported():
    """Two lateral oscillations with nearly equal participation in every state cannot be
    told apart; the result must say so rather than guess silently."""
    a = np.array([[-0.5, 2.0], [-2.0, -0.5]])
    A = np.zeros((4, 4))
    A[:2, :2] = a
    A[2:, 2:] = a * 1.01
    # mix the states so both pairs live equally in all four states
    M = np.array([[1, 1, 1, 1], [1, -1, 1, -1], [1, 1, -1, -1], [1, -1, -1, 1]], dtype=float) / 2
    A = M @ A @ M.T
    model = LinearModel(
        "lateral", A, np.zeros((4, 2)), ("beta", "p", "r", "phi"), ("aileron", "rudder"), 200.0, 0.0, 0.0, "test"
    )
    ms = identify(model)
    assert any("ambiguous" in n for n in ms.notes), ms.notes


@pytest.mark.parametrize(
    "aircraft",
    ["boeing-747-100", "navion", "a-7a", "a-4d", "x-15", "f-4c", "boeing-747-roskam", "boeing-747-etkin-reid"],
)
def test_embedded_aircraft_identify_cleanly(aircraft):
    ac = load_aircraft(DB / f"{aircraft}.yaml")
    for fc in ac.conditions:
        ca = analyse_condition(ac, fc)
        for axis, ms in ca.modes.items():
            assert not any("ambiguous" in n for n in ms.notes), (fc.id, ms.notes)
            _check_complete(ca.models[axis], ms)
