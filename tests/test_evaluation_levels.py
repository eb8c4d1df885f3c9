"""Levels of embedded aircraft worked out by hand (the arithmetic is in each comment).

The modal values come from the models (tested against published data elsewhere); the
Levels and margins below were computed by hand from MIL-F-8785C as printed
(requirements-reference.md section A), not from the catalogue.
"""

from __future__ import annotations

import json
from functools import cache

import pytest

from workbench.aircraft.database import embedded_path
from workbench.aircraft.loader import load_aircraft
from workbench.catalogue.records import load_catalogue
from workbench.modes.analysis import analyse_condition
from workbench.results.document import condition_findings, results_document


@cache
def _doc(aircraft: str) -> dict:
    """The aircraft's findings and metrics per condition, as the results document has them
    (results.document.condition_findings: the document's own grading, without the loop studies)."""
    ac, cat = load_aircraft(embedded_path(aircraft)), load_catalogue()
    conditions = []
    for fc in ac.conditions:
        findings, metrics = condition_findings(analyse_condition(ac, fc), cat)
        conditions.append({"id": fc.id, "findings": findings, "metrics": metrics})
    return json.loads(json.dumps({"conditions": conditions}))


def _finding(aircraft: str, condition: str, requirement: str) -> tuple[dict, dict]:
    c = next(c for c in _doc(aircraft)["conditions"] if c["id"] == condition)
    f = next(f for f in c["findings"] if f["requirement"] == requirement)
    return f, {k: v["value"] for k, v in c["metrics"].items()}


CASES = [
    # NT-33A FC1, Class IV, PA (Category C). Table IV Cat C: Level 1 0.35 <= zeta_sp <= 1.30.
    # zeta_sp = 0.6219 -> Level 1; margin = min((0.6219-0.35)/0.35, (1.30-0.6219)/1.30)
    #                                     = min(0.777, 0.5216) = 0.5216
    ("nt-33a", "FC1", "MIL-F-8785C 3.2.2.1.2", 1, "pass", 0.5216),
    # Table VI Cat C, Classes I/II-C/IV, Level 1: zeta_d >= max(0.08, 0.15/wnd), wnd >= 1.0.
    # wnd = 1.1297, |phi/beta| = 2.147: wnd^2 |phi/beta| = 2.74 < 20, no increase.
    # 0.15/1.1297 = 0.1328 > 0.08 -> required 0.1328; zeta_d = 0.0607 fails Level 1.
    # Level 2: max(0.02, 0.05/1.1297 = 0.0443) = 0.0443 <= 0.0607, wnd >= 0.4 -> Level 2.
    # margin to Level 1: min((0.0607-0.1328)/0.1328, (1.1297-1.0)/1.0) = -0.543
    ("nt-33a", "FC1", "MIL-F-8785C 3.3.1.1", 2, "fail", -0.543),
    # Table VII Cat C, Class IV: tau_R <= 1.0 s (Level 1). tau_R = 1/2.1929 = 0.456 s -> Level 1,
    # margin (1.0-0.456)/1.0 = 0.544
    ("nt-33a", "FC1", "MIL-F-8785C 3.3.1.2", 1, "pass", 0.544),
    # 3.2.1.2: zeta_p = 0.0949 >= 0.04 -> Level 1, margin (0.0949-0.04)/0.04 = 1.372
    ("nt-33a", "FC1", "MIL-F-8785C 3.2.1.2", 1, "pass", 1.372),
    # Fig. 3, Classes I/II-C/IV, Level 1: 0.16 <= CAP <= 3.6, wsp >= 0.86, n/alpha >= 2.7.
    # CAP = 1.5945^2/6.329 = 0.4017; margins: (0.4017-0.16)/0.16 = 1.51, (3.6-0.4017)/3.6 = 0.888,
    # (1.5945-0.86)/0.86 = 0.854, (6.329-2.7)/2.7 = 1.34 -> Level 1, margin 0.854
    ("nt-33a", "FC1", "MIL-F-8785C 3.2.2.1.1", 1, "pass", 0.854),
    # 747 FC1, Class III, PA (Cat C), Fig. 3 Classes II-L/III, Level 1: 0.16 <= CAP <= 3.6,
    # wsp >= 0.7, n/alpha >= 2.0. CAP = 0.7700^2/3.1546 = 0.1880: (0.188-0.16)/0.16 = 0.175;
    # (0.7700-0.7)/0.7 = 0.100; (3.155-2.0)/2.0 = 0.577 -> Level 1, margin 0.100
    ("boeing-747-100", "FC1", "MIL-F-8785C 3.2.2.1.1", 1, "pass", 0.100),
    # 747 FC1 Table VI Cat C Classes II-L/III Level 1: zeta_d >= max(0.08, 0.10/0.7339 = 0.1363);
    # wnd^2 |phi/beta| = 0.5387*1.539 = 0.83 < 20. zeta_d = 0.0881 fails; Level 2:
    # max(0.02, 0.05/0.7339 = 0.0681) <= 0.0881 -> Level 2; margin (0.0881-0.1363)/0.1363 = -0.353
    ("boeing-747-100", "FC1", "MIL-F-8785C 3.3.1.1", 2, "fail", -0.353),
    # 747 FC5, cruise (Cat B): zeta_p = 0.0250 < 0.04 but >= 0 -> Level 2;
    # margin to Level 1 (0.0250-0.04)/0.04 = -0.374
    ("boeing-747-100", "FC5", "MIL-F-8785C 3.2.1.2", 2, "fail", -0.374),
    # 747 FC8 (Cat B): Table VI Level 2 zeta_d >= max(0.02, 0.05/0.7871 = 0.0635); zeta_d = 0.0570
    # fails; Level 3 zeta_d >= 0 and wnd 0.787 >= 0.4 -> Level 3.
    # Level 1 needs max(0.08, 0.15/0.7871 = 0.1906): margin (0.0570-0.1906)/0.1906 = -0.701
    ("boeing-747-100", "FC8", "MIL-F-8785C 3.3.1.1", 3, "fail", -0.701),
    # 747 FC8: Table VII Cat B tau_R <= 1.4 (L1), 3.0 (L2). tau_R = 2.166 s -> Level 2,
    # margin (1.4-2.166)/1.4 = -0.547
    ("boeing-747-100", "FC8", "MIL-F-8785C 3.3.1.2", 2, "fail", -0.547),
    # 747 FC8: divergent spiral, T2 = ln2/0.002323 = 298.3 s >= 20 s (Cat B Level 1) -> Level 1,
    # margin (298.3-20)/20 = 13.915
    ("boeing-747-100", "FC8", "MIL-F-8785C 3.3.1.3", 1, "pass", 13.915),
    # X-15 (Class IV, cruise, Cat B): Table IV Level 3 needs zeta_sp >= 0.15; zeta_sp = 0.0676
    # -> worse than Level 3 (level None); margin to Level 1 (0.0676-0.30)/0.30 = -0.775
    ("x-15", "M2-60kft", "MIL-F-8785C 3.2.2.1.2", None, "fail", -0.775),
    # X-15 Table VI Cat B: wnd^2|phi/beta| = 11.25*0.1438 = 1.6 < 20; Level 1 zeta_d >=
    # max(0.08, 0.15/3.355 = 0.0447) = 0.08; zeta_d = 0.0488 fails; Level 2 max(0.02, 0.0149)
    # = 0.02 -> Level 2; margin (0.0488-0.08)/0.08 = -0.390
    ("x-15", "M2-60kft", "MIL-F-8785C 3.3.1.1", 2, "fail", -0.390),
    # A-7A FC1 (Class IV, Cat B): Table VI Level 1 zeta_d >= max(0.08, 0.15/1.8107 = 0.0828);
    # wnd^2 |phi/beta| = 3.279*2.806 = 9.2 < 20. zeta_d = 0.2377 -> Level 1,
    # margin min((0.2377-0.0828)/0.0828, (1.8107-0.4)/0.4) = min(1.870, 3.53) = 1.870
    ("a-7a", "FC1", "MIL-F-8785C 3.3.1.1", 1, "pass", 1.870),
    # Navion (Class I, cruise, Cat B): Table VII tau_R <= 1.4 s; 1/8.4345 = 0.1186 s -> Level 1,
    # margin (1.4-0.1186)/1.4 = 0.915
    ("navion", "nominal", "MIL-F-8785C 3.3.1.2", 1, "pass", 0.915),
]


@pytest.mark.parametrize("aircraft,condition,requirement,level,status,margin", CASES)
def test_hand_worked_level(aircraft, condition, requirement, level, status, margin):
    f, _ = _finding(aircraft, condition, requirement)
    assert f["level"] == level, f
    assert f["status"] == status
    # the hand arithmetic above carries 3 to 4 digits
    assert f["margin"] == pytest.approx(margin, rel=2e-3, abs=2e-3)


def test_every_embedded_aircraft_has_modal_findings_with_reasons():
    """All applicable modal paragraphs give findings; nothing is not-evaluated without a reason."""
    modal = {
        "MIL-F-8785C 3.2.1.2",
        "MIL-F-8785C 3.2.2.1.1",
        "MIL-F-8785C 3.2.2.1.2",
        "MIL-F-8785C 3.3.1.1",
        "MIL-F-8785C 3.3.1.2",
        "MIL-F-8785C 3.3.1.3",
    }
    from workbench.aircraft.database import embedded_ids

    for aid in embedded_ids():
        for c in _doc(aid)["conditions"]:
            got = {f["requirement"]: f for f in c["findings"]}
            for rid in modal:
                assert got[rid]["status"] in ("pass", "fail"), (aid, c["id"], rid, got[rid]["reason"])
            for f in c["findings"]:
                if f["status"] in ("not-evaluated", "not-applicable"):
                    assert f["reason"], (aid, c["id"], f["requirement"])


def test_cessna_310_approach_reports_the_30_degree_roll_it_is_judged_on():
    # Table IXa, Class I, Category C: 30 deg in 1.3/1.8/2.6 s. The record lists 60 deg first
    # (Categories A and B); the finding must show the 30 deg time, 1.77 s -> Level 2.
    f, m = _finding("cessna-310", "approach", "MIL-F-8785C 3.3.4")
    assert f["metric"] == "roll_performance.time_to_bank_30"
    assert f["value"] == m["roll_performance.time_to_bank_30"]
    assert f["level"] == 2


@pytest.mark.parametrize("aircraft", ["cessna-310", "navion", "boeing-747-100", "nt-33a", "f-4c"])
def test_headline_metric_is_one_the_finding_is_judged_on(aircraft):
    for c in _doc(aircraft)["conditions"]:
        for f in c["findings"]:
            if f["status"] in ("pass", "fail") and f["limits"]:
                judged = {lim["metric"] for limits in f["limits"].values() for lim in limits}
                assert f["metric"] in judged, (c["id"], f["requirement"])


def test_aircraft_level_estimates_reach_only_the_findings_that_rest_on_them():
    """The 747's engine thrust and position and rudder travel are estimates written at
    aircraft level: the engine-out findings carry them, the Dutch-roll finding (the model
    only, no estimate) does not; a condition's own estimates (Cessna 310 aero.CL) reach
    every finding on the model."""
    doc = results_document(load_aircraft(embedded_path("boeing-747-100")))
    fc1 = doc["conditions"][0]
    assert {"controls.rudder.max", "engines.0.thrust", "engines.3.y"} <= set(fc1["estimated_inputs"])
    by_id = {f["requirement"]: f for f in fc1["findings"]}
    assert "engines.0.thrust" in by_id["14 CFR 25.149(b)"]["estimated_inputs"]
    assert "estimated_inputs" not in by_id["MIL-F-8785C 3.3.1.1"]
    conds = results_document(load_aircraft(embedded_path("cessna-310")))["conditions"]
    c310 = next(c for c in conds if "aero.CL" in c["estimated_inputs"])
    assert "engines.0.y" in c310["estimated_inputs"]
    sp = next(f for f in c310["findings"] if f["requirement"] == "MIL-F-8785C 3.2.2.1.2")
    assert "aero.CL" in sp["estimated_inputs"] and "engines.0.y" not in sp["estimated_inputs"]
