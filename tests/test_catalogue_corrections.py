"""The catalogue corrections of issue 12 item 7, each tested from the source's own numbers and
words, typed here from the MIL-F-8785C scan (pages named in each row) and from
shared/reference/requirements-reference.md — not read from the YAML."""

from __future__ import annotations

import pytest

from workbench.catalogue.grading import Context, evaluate_condition, evaluate_record
from workbench.catalogue.records import load_catalogue
from workbench.metrics.registry import DECLARED, Metric

EPS = 1e-6


@pytest.fixture(scope="module")
def cat():
    return load_catalogue()


def _ctx(cls: str, cat: str, phase: str, metrics: dict[str, float], **kw) -> Context:
    return Context(
        aircraft_class=cls,
        category=cat,
        phase=phase,
        metrics={k: Metric(v, DECLARED[k]) for k, v in metrics.items()},
        modes=frozenset({"short_period", "phugoid", "dutch_roll", "roll", "spiral"}),
        **kw,
    )


def _grade(cat, rid: str, ctx: Context) -> dict:
    rec = cat.record(rid)
    return evaluate_record(rec, cat.grading(rec), ctx, cat.document_of(rec).document)


# (record, context, metrics, expected (level, status)); numbers typed from the source
ROWS = [
    # 8785C p.17, 3.2.2.2.1: "All local force gradients shall be within the limits of table V". Centre stick,
    # n_L 7, n/alpha 20: Level 1 from max(21/6, 3.0) = 3.5 to max(min(240/20, 28.0), 56/6) = 12 lb/g
    ("MIL-F-8785C 3.2.2.2.1", ("IV", "A", "RC"), {"stick_force_per_g": 12.0, "n_alpha": 20.0},
     {"controller": "centerstick", "n_L": 7.0}, (1, "pass")),
    ("MIL-F-8785C 3.2.2.2.1", ("IV", "A", "RC"), {"stick_force_per_g": 3.5 * (1 - EPS), "n_alpha": 20.0},
     {"controller": "centerstick", "n_L": 7.0}, (2, "fail")),
    # 8785C p.11, 3.2.1.1.1 a: centre stick at most 3 lb per 0.01 M and 10 lb; side sticks: no numbers
    ("MIL-F-8785C 3.2.1.1.1", ("IV", "A", "RC"),
     {"speed_stability.unstable_gradient": 3.0, "speed_stability.unstable_force_change": 10.0},
     {"controller": "centerstick"}, (1, "pass")),
    ("MIL-F-8785C 3.2.1.1.1", ("IV", "A", "RC"),
     {"speed_stability.unstable_gradient": 3.0, "speed_stability.unstable_force_change": 10.0},
     {"controller": "sidestick"}, (None, "not-evaluated")),
    # 8785C p.17, 3.2.2.3.1: "the inverse amplitude is greater than" 14/(n_L - 1) (one-handed, Level 1)
    ("MIL-F-8785C 3.2.2.3.1", ("IV", "A", "RC"), {"pio_inverse_amplitude": 14.0 / 6.0},
     {"controller": "centerstick", "n_L": 7.0}, (2, "fail")),
    ("MIL-F-8785C 3.2.2.3.1", ("IV", "A", "RC"), {"pio_inverse_amplitude": 14.0 / 6.0 * (1 + EPS)},
     {"controller": "centerstick", "n_L": 7.0}, (1, "pass")),
    # 8785C p.21, 3.3.1.1: omega_nd and zeta_d "shall exceed the minimum values in table VI": Cat B,
    # Level 1 zeta_d 0.08 (omega 3 rad/s, |phi/beta| 1: zeta*omega 0.15/3 = 0.05 does not govern)
    ("MIL-F-8785C 3.3.1.1", ("III", "B", "CR"),
     {"dutch_roll.zeta": 0.08, "dutch_roll.wn": 3.0, "dutch_roll.zeta_wn": 0.24, "dutch_roll.phi_beta": 1.0}, {},
     (2, "fail")),
    ("MIL-F-8785C 3.3.1.1", ("III", "B", "CR"),
     {"dutch_roll.zeta": 0.08 * (1 + EPS), "dutch_roll.wn": 3.0, "dutch_roll.zeta_wn": 0.24, "dutch_roll.phi_beta": 1.0},
     {}, (1, "pass")),
    # Table VI minimum omega_nd 0.4 (Cat B): 0.4 itself does not exceed it at any Level
    ("MIL-F-8785C 3.3.1.1", ("III", "B", "CR"),
     {"dutch_roll.zeta": 0.9, "dutch_roll.wn": 0.4, "dutch_roll.zeta_wn": 0.36, "dutch_roll.phi_beta": 1.0}, {},
     (None, "fail")),
    # 8785C p.34, 3.3.9.1: 30 ft and 180 lb in the take-off RUN; a small airborne trim pedal force shows nothing
    ("MIL-F-8785C 3.3.9.1", ("III", "C", "TO"), {"engine_out.pedal_force": 10.0}, {"engines": 4},
     (None, "not-evaluated")),
    # 1797A omega_sp*T_theta2: S8's 1.85 / 1.0 with the Category A omega_sp floors 1.0 / 0.6; no B or C source
    ("MIL-STD-1797A 4.2.1.2 (omega_sp T_theta2)", ("IV", "A", "RC"),
     {"sp_numerator.wsp_ttheta2": 1.85, "short_period.wn": 2.0}, {}, (1, "pass")),
    ("MIL-STD-1797A 4.2.1.2 (omega_sp T_theta2)", ("IV", "B", "CR"),
     {"sp_numerator.wsp_ttheta2": 1.85, "short_period.wn": 2.0}, {}, (None, "not-evaluated")),
    ("MIL-STD-1797A 4.2.1.2 (omega_sp T_theta2)", ("II-L", "C", "PA"),
     {"sp_numerator.wsp_ttheta2": 0.5, "short_period.wn": 2.0}, {}, (None, "not-evaluated")),
    # 25.181(b) "positively damped": zeta_d > 0, so 0 fails
    ("14 CFR 25.181(b)", ("III", "B", "CR"), {"dutch_roll.zeta": 0.0}, {}, (None, "fail")),
    ("14 CFR 25.181(b)", ("III", "B", "CR"), {"dutch_roll.zeta": EPS}, {}, (None, "pass")),
    # AMC 25.253(a)(4): 20 deg to 20 deg in 8 s near VDF/MDF: not at approach, graded in cruise
    ("CS-25 AMC 25.253(a)(4)", ("III", "C", "PA"), {"roll_performance.time_reverse_20": 5.0}, {},
     (None, "not-applicable")),
    ("CS-25 AMC 25.253(a)(4)", ("III", "B", "CR"), {"roll_performance.time_reverse_20": 8.0}, {}, (None, "pass")),
    ("CS-25 AMC 25.253(a)(4)", ("III", "B", "CR"), {"roll_performance.time_reverse_20": 8.0 * (1 + EPS)}, {},
     (None, "fail")),
]  # fmt: skip


@pytest.mark.parametrize("rid,cc,metrics,kw,expected", ROWS, ids=[f"{i}:{r[0]}" for i, r in enumerate(ROWS)])
def test_correction(cat, rid, cc, metrics, kw, expected):
    d = _grade(cat, rid, _ctx(*cc, metrics, **kw))
    assert (d["level"], d["status"]) == expected, d.get("reason")


def test_table_v_is_under_3_2_2_2_1_and_3_2_2_2_is_gone(cat):
    ids = {r.id for r in cat.records("MIL-F-8785C")}
    assert "MIL-F-8785C 3.2.2.2.1" in ids and "MIL-F-8785C 3.2.2.2" not in ids
    assert cat.record("MIL-F-8785C 3.2.2.2.1").source.table == "V"


def test_heavily_damped_readings_say_so_in_the_id_and_the_finding(cat):
    for rid in ("14 CFR 23.181(a)", "14 CFR 25.181(a)", "CS 23.181(a)", "CS 25.181(a)"):
        assert rid not in {r.id for r in cat.records()}
        rec = cat.record(rid + " (workbench reading)")
        d = _grade(cat, rec.id, _ctx("III", "B", "CR", {"short_period.zeta": 0.5}))
        assert d["status"] == "pass" and "not regulatory" in d["interpretation"]
    b = cat.record("14 CFR 25.181(b)")
    cond = b.levels["pass"][0]
    assert cond.strict and ">= 0" not in (b.interpretation or "")


def test_25_177_is_covered_from_a_to_d(cat):
    ids = {r.id for r in cat.records("14 CFR 25")}
    assert {"14 CFR 25.177(a)", "14 CFR 25.177(b)", "14 CFR 25.177"} <= ids
    assert "(c) and (d)" in cat.record("14 CFR 25.177").title


def test_findings_carry_the_amendment_of_their_document(cat):
    assert "23-62" in cat.documents["14 CFR 23"].amendment
    ctx = _ctx("I", "B", "CR", {"short_period.zeta": 0.5})
    findings = evaluate_condition(cat, ("14 CFR 23", "MIL-F-8785C"), ctx)
    by_doc = {f["document"]: f["amendment"] for f in findings}
    assert by_doc["14 CFR 23"] == cat.documents["14 CFR 23"].amendment
    assert "1980" in by_doc["MIL-F-8785C"]
