"""Mode identification on the cases that break naive (frequency-order) code.

Each case is built from the NT-33A FC1-ND model with physically meaningful changes, so
the expected identification follows from the physics stated in each test.
"""

from __future__ import annotations

import dataclasses

import numpy as np
import pytest
from conftest import DB

from workbench.aircraft.loader import load_aircraft
from workbench.dynamics.linear_model import LinearModel
from workbench.modes.analysis import analyse_condition
from workbench.modes.identification import identify, participation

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


def _two_pairs_mixed(axis: str, share: float) -> LinearModel:
    """Two well-separated oscillations (1 and 3 rad/s, zeta 0.3), each living a fraction
    ``share`` in its "own" two states and 1 - share in the other axis-mate's two states.

    The matrix is M diag(J1, J2) M^T with M orthogonal and each J normal, so the
    participation of the first pair in a state is half the squared norm of that state's
    row of M over the pair's two columns: ``share`` / 2 in each of its own states. The
    first pair lives in (states[0], states[1]), the second in (states[2], states[3]), and
    assigning them the other way round scores 1 - share: the two assignments are
    1 - share (longitudinal; lateral: the Dutch-roll scorer also accepts beta + phi, so the
    swapped Dutch roll scores 0.5 and the assignment (0.5 + 1 - share) / 2), known in closed
    form, nowhere near a rounding tie."""

    def block(wn: float, zeta: float) -> np.ndarray:
        s, w = -zeta * wn, wn * np.sqrt(1 - zeta**2)
        return np.array([[s, w], [-w, s]])

    c, s = np.sqrt(share), np.sqrt(1.0 - share)
    J = np.zeros((4, 4))
    J[:2, :2], J[2:, 2:] = block(1.0, 0.3), block(3.0, 0.3)
    # modal coordinates (z1, z2 | z3, z4) -> states: z1, z2 mostly in states 0, 1
    M = np.array([[c, 0, -s, 0], [0, c, 0, -s], [s, 0, c, 0], [0, s, 0, c]])
    if axis == "longitudinal":
        states = ("alpha", "q", "u", "theta")  # the slow pair in the short-period states
        order = ("u", "alpha", "q", "theta")
    else:
        states = ("beta", "r", "p", "phi")  # the slow pair in the Dutch-roll states
        order = ("beta", "p", "r", "phi")
    A = M @ J @ M.T
    perm = [states.index(x) for x in order]
    A = A[np.ix_(perm, perm)]
    return LinearModel(axis, A, np.zeros((4, 1)), order, ("elevator",), 200.0, 0.0, 0.0, "test")


@pytest.mark.parametrize("axis", ["longitudinal", "lateral"])
def test_ambiguity_is_reported_for_a_clearly_ambiguous_case(axis):
    """share 0.51: the intended assignment scores 0.51, the swapped one 0.49 (lateral 0.495).
    0.02 apart is well inside the margin (0.05) and the swapped one's modes score at least
    0.49, well above ADMISSIBLE - margin (0.45): ambiguous on every machine, no tie at any
    threshold."""
    from workbench.modes.identification import ADMISSIBLE, AMBIGUITY_MARGIN

    share = 0.51
    assert 2 * share - 1 < AMBIGUITY_MARGIN / 2 and 1 - share > ADMISSIBLE - AMBIGUITY_MARGIN / 2
    model = _two_pairs_mixed(axis, share)
    ms = identify(model)
    assert any("ambiguous" in n for n in ms.notes), ms.notes
    note = next(n for n in ms.notes if "ambiguous" in n)
    swapped = 1 - share if axis == "longitudinal" else (0.5 + 1 - share) / 2
    assert f"scores {swapped:.3f} against {share:.3f}" in note, note
    _check_complete(model, ms)


@pytest.mark.parametrize("axis", ["longitudinal", "lateral"])
@pytest.mark.parametrize("share", [0.6, 0.8])
def test_a_clearly_identified_case_is_not_called_ambiguous(axis, share):
    """share 0.6 or 0.8: the swapped assignment scores 0.4 or 0.2, below ADMISSIBLE - margin;
    the answer is the intended one and no ambiguity is claimed."""
    model = _two_pairs_mixed(axis, share)
    ms = identify(model)
    assert not any("ambiguous" in n for n in ms.notes), ms.notes
    slow = "short_period" if axis == "longitudinal" else "dutch_roll"
    assert abs(ms.modes[slow].wn - 1.0) < 1e-9, ms.modes  # the pair built in its states
    assert abs(ms.score - share) < 1e-9


def test_exact_tie_at_the_admissibility_threshold_is_the_same_everywhere():
    """Both lateral pairs live exactly 0.25 in each state: every score is 0.5 in exact
    arithmetic, ADMISSIBLE itself. Eigensolver rounding (~1e-16) used to decide whether
    the swapped assignment was admissible (a BLAS-dependent answer); scores are rounded to
    SCORE_DECIMALS first, so both assignments count and the tie is reported."""
    a = np.array([[-0.5, 2.0], [-2.0, -0.5]])
    A = np.zeros((4, 4))
    A[:2, :2] = a
    A[2:, 2:] = a * 1.01
    M = np.array([[1, 1, 1, 1], [1, -1, 1, -1], [1, 1, -1, -1], [1, -1, -1, 1]], dtype=float) / 2
    A = M @ A @ M.T
    model = LinearModel(
        "lateral", A, np.zeros((4, 2)), ("beta", "p", "r", "phi"), ("aileron", "rudder"), 200.0, 0.0, 0.0, "test"
    )
    for eps in (0.0, 1e-13, -1e-13):  # perturbations far below the rounding, of either sign
        ms = identify(dataclasses.replace(model, A=A + eps * np.eye(4)[[1, 0, 3, 2]]))
        assert any("ambiguous" in n for n in ms.notes), (eps, ms.notes)
        assert set(ms.modes) == {"dutch_roll", "roll_spiral"}


def test_vectorised_path_rounds_scores_like_the_search():
    """The vectorised path decides admissibility on the same rounded scores as the search."""
    from workbench.dynamics.linear_model import StackedModel
    from workbench.modes.identification import identify_stack

    for share in (0.51, 0.6, 0.8):
        model = _two_pairs_mixed("longitudinal", share)
        bm = identify_stack(StackedModel.of([model]))
        ms = identify(model)
        assert abs(bm.wn["short_period"][0] - ms.modes["short_period"].wn) < 1e-12
        assert abs(bm.wn["phugoid"][0] - ms.modes["phugoid"].wn) < 1e-12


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
