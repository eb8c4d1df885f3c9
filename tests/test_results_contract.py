"""The results contract shared by every document: infinity written "inf" / "-inf" (never
null), margins normalised by max(|limit|, the metric's scale), margin_in_unit, and the
audit reading both today's encoding and older baselines. Expected margins are computed by
hand from the printed values."""

from __future__ import annotations

import copy
import json
import math

import pytest

from workbench.aircraft.database import embedded_path
from workbench.aircraft.loader import load_aircraft
from workbench.audit.regression import Baseline, audit_document, margin_of, validate_results
from workbench.results.document import dumps, loads, results_document


@pytest.fixture(scope="module")
def b747() -> dict:
    return results_document(load_aircraft(embedded_path("boeing-747-100")))


def _finding(doc: dict, cid: str, rid: str) -> dict:
    cond = next(c for c in doc["conditions"] if c["id"] == cid)
    return next(f for f in cond["findings"] if f["requirement"] == rid)


def test_a_zero_limit_does_not_inflate_the_margin(b747):
    """14 CFR 25.181(b), zeta_d > 0, at the 747 FC9 (zeta_d 0.03512): normalised by the
    Dutch-roll margin scale 0.08 (MIL-F-8785C Table VI, Categories B and C, Level 1), not by
    the record's 0.02: 0.03512 / 0.08 = 0.439 (was 1.756); in the metric's unit 0.03512."""
    f = _finding(b747, "FC9", "14 CFR 25.181(b)")
    assert f["value"] == pytest.approx(0.03512, abs=5e-6)
    assert f["margin"] == pytest.approx(f["value"] / 0.08, rel=1e-6)
    assert f["margin"] == pytest.approx(0.439, abs=1e-3)
    assert f["margin_in_unit"] == pytest.approx(f["value"], rel=1e-6)


def test_margin_in_unit_is_the_governing_boundarys_distance(b747):
    """Table VI: the margin is the smallest of the required Level's conditions; when that
    one bounds another metric than the finding's, margin_in_unit is null and margin_metric
    names it; each condition carries its own margins (hand-computed from min and value)."""
    for f in (c["findings"] for c in b747["conditions"]):
        for x in f:
            if x["status"] not in ("pass", "fail") or not x.get("conditions"):
                continue
            graded = [c for c in x["conditions"] if c["margin"] is not None]
            if not graded:
                continue
            gov = min(graded, key=lambda c: c["margin"])
            assert x["margin"] == gov["margin"]
            if gov["metric"] == x["metric"]:
                assert x["margin_in_unit"] == gov["margin_in_unit"] and "margin_metric" not in x
            else:
                assert x["margin_in_unit"] is None and x["margin_metric"] == gov["metric"]
    sp = _finding(b747, "FC1", "MIL-F-8785C 3.2.2.1.1")
    wn = next(c for c in sp["conditions"] if c["metric"] == "short_period.wn")
    cond = next(c for c in b747["conditions"] if c["id"] == "FC1")
    value = cond["metrics"]["short_period.wn"]["value"]
    assert wn["margin_in_unit"] == pytest.approx(value - wn["min"], rel=1e-6)
    assert wn["margin"] == pytest.approx((value - wn["min"]) / wn["min"], rel=1e-6)


def test_infinity_is_written_inf_never_null(b747):
    text = dumps(b747)
    assert "Infinity" not in text and "NaN" not in text
    raw = json.loads(text)
    fc1 = raw["conditions"][0]
    # FC1's spiral is convergent: its time to double is infinite, as a value and a margin
    assert fc1["metrics"]["spiral.time_to_double"]["value"] == "inf"
    assert fc1["metrics"]["spiral.time_to_double"]["infinite"] is True
    t8 = _finding(raw, "FC1", "MIL-F-8785C 3.3.1.3")
    assert t8["value"] == "inf" and t8["margin"] == "inf" and t8["margin_in_unit"] == "inf"
    # a limit of infinity (no speed divergence allowed) is "inf", not null ("no limit")
    limits = [x for f in fc1["findings"] for lv in f["limits"].values() for x in lv]
    assert any(x.get("min") == "inf" for x in limits)
    assert all(x.get(b, 0) is not None for x in limits for b in ("min", "max"))
    back = loads(text)
    assert back["conditions"][0]["metrics"]["spiral.time_to_double"]["value"] == math.inf
    assert dumps(back) == text


def _older(doc: dict) -> dict:
    """``doc`` as the workbench wrote it before the encoding: every infinity null."""
    old = copy.deepcopy(doc)

    def walk(x):
        if isinstance(x, dict):
            return {k: walk(v) for k, v in x.items()}
        if isinstance(x, list):
            return [walk(v) for v in x]
        return None if isinstance(x, float) and math.isinf(x) else x

    old = walk(old)
    for c in old["conditions"]:
        for f in c["findings"]:
            f.pop("margin_in_unit", None)
    return old


def test_audit_reads_the_encoding_and_older_baselines(b747):
    new = loads(dumps(b747))
    for base in (loads(dumps(b747)), _older(b747)):
        validate_results(base, "base.json")
        audit = audit_document(Baseline("base.json", "base.json", {"boeing-747-100": base}), [new], 0.05)
        assert audit["summary"]["classes"]["unchanged"] == audit["summary"]["findings"]
        assert audit["summary"]["metric_changes"] == 0
    old = _older(b747)
    validate_results(old, "base.json")
    t8 = _finding(old, "FC1", "MIL-F-8785C 3.3.1.3")
    assert t8["value"] == math.inf and margin_of(t8) == math.inf
    doc = audit_document(Baseline("b", "b", {"boeing-747-100": old}), [new], math.inf)
    assert json.loads(dumps(doc))["audit"]["tolerance"] == "inf"
