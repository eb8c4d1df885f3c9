"""Load-time validation of the catalogue (issue 12 item 13, issue 13 items 1 and 5): each
mistake that used to load — and sometimes turned a failure into a pass — is refused with one
line naming the file, the record and the key; the grader never passes a finding with no
condition checked."""

from __future__ import annotations

import json
import os
import shutil
from pathlib import Path

import pytest
import yaml

from workbench.catalogue.grading import Context, evaluate_record
from workbench.catalogue.records import CatalogueError, load_catalogue, load_document
from workbench.cli import main
from workbench.metrics.registry import Metric

SHIPPED = Path(__file__).resolve().parents[1] / "requirements"

BASE = {
    "document": "TEST-1",
    "title": "A test document",
    "source": "tests",
    "grading": "levels",
    "records": [
        {
            "id": "TEST-1 1.1",
            "title": "Phugoid",
            "metrics": ["phugoid.zeta", "phugoid.time_to_double", "dutch_roll.wn", "dutch_roll.zeta"],
            "levels": {
                1: [{"metric": "phugoid.zeta", "min": 0.04}],
                2: [{"metric": "phugoid.zeta", "min": 0.02}],
                3: [{"metric": "phugoid.time_to_double", "min": 55, "unit": "s"}],
            },
            "source": {"document": "TEST-1", "page": 1},
            "verified": False,
        }
    ],
}


def _doc(**record_changes) -> dict:
    data = json.loads(json.dumps(BASE))
    data["records"][0].update(record_changes)
    return data


def _lv(**levels) -> dict:
    return {k.removeprefix("L"): v for k, v in levels.items()}


def _c(metric="phugoid.zeta", **kw) -> dict:
    return {"metric": metric, **kw}


# name -> (YAML text or data, substrings the one-line message must hold)
REFUSED: dict[str, tuple[object, list[str]]] = {
    "duplicate YAML key": (
        "document: TEST-1\ntitle: a\ntitle: b\nsource: s\ngrading: levels\nrecords: []\n",
        ["duplicate key 'title'", "first at line 2", "line 3"],
    ),
    "duplicate key inside a record": (
        yaml.safe_dump(_doc(), sort_keys=False).replace("  verified: false\n", "  verified: false\n  verified: true\n"),
        ["duplicate key 'verified'"],
    ),
    "band with min above max": (
        _doc(levels=_lv(L1=[_c(min=0.5, max=0.2)])),
        ["record 'TEST-1 1.1'", "levels.1", "min 0.5 above max 0.2"],
    ),
    "Level 2 stricter than Level 1": (
        _doc(levels=_lv(L1=[_c(min=0.02)], L2=[_c(min=0.04)])),
        ["levels.2", "Level 2 is stricter than Level 1", "phugoid.zeta minimum 0.04 against 0.02"],
    ),
    "Level 3 maximum below Level 2": (
        _doc(
            levels=_lv(
                L1=[_c("dutch_roll.wn", max=3.0, unit="rad/s")],
                L2=[_c("dutch_roll.wn", max=4.0, unit="rad/s")],
                L3=[_c("dutch_roll.wn", max=2.0, unit="rad/s")],
            )
        ),
        ["Level 3 is stricter than Level 2"],
    ),
    "negative time limit": (
        _doc(levels=_lv(L1=[_c("phugoid.time_to_double", min=-5, unit="s")])),
        ["levels.1[0].min", "time limit must not be negative", "-5 s"],
    ),
    "limit in Hz": (
        _doc(levels=_lv(L1=[_c("dutch_roll.wn", min=0.4, unit="Hz")])),
        ["levels.1[0].unit", "1 Hz = 2*pi rad/s"],
    ),
    "deg on a dimensionless limit": (
        _doc(levels=_lv(L1=[_c(min=0.04, unit="deg")])),
        ["levels.1[0].unit", "is an angle", "dimensionless"],
    ),
    "unit carrying a number (0 s)": (
        _doc(levels=_lv(L1=[_c("phugoid.time_to_double", min=55, unit="0 s")])),
        ["levels.1[0].unit", "carries a number"],
    ),
    "typo in a class literal": (
        _doc(levels=_lv(L1=[_c(min="0.04 if aircraft_class == 'IIl' else 0.05")])),
        ["aircraft_class is never 'IIl'", "did you mean"],
    ),
    "class literal 'II' (never a value)": (
        _doc(levels=_lv(L1=[_c(min="0.04 if aircraft_class == 'II' else 0.05")])),
        ["aircraft_class is never 'II'"],
    ),
    "category typo": (
        _doc(levels=_lv(L1=[_c(min="0.04 if category == 'a' else 0.05")])),
        ["category is never 'a'"],
    ),
    "text not compared": (
        _doc(levels=_lv(L1=[_c(min="max('A', 0.04)")])),
        ["the text 'A' is not compared"],
    ),
    "verified as text": (_doc(verified="yes"), ["record 'TEST-1 1.1'", "verified", "boolean"]),
    "strict as text": (_doc(levels=_lv(L1=[_c(min=0.04, strict="yes")])), ["strict", "boolean"]),
    "a case shadowing a later one": (
        _doc(
            levels=None,
            cases=[
                {"applies": {"categories": ["A", "B"]}, "levels": _lv(L1=[_c(min=0.04)])},
                {"applies": {"categories": ["B"], "classes": ["III"]}, "levels": _lv(L1=[_c(min=0.05)])},
            ],
        ),
        ["cases[1].applies", "cases[1] is never used", "cases[0]"],
    ),
    "an unconditional case first": (
        _doc(
            levels=None,
            cases=[
                {"levels": _lv(L1=[_c(min=0.04)])},
                {"applies": {"phases": ["PA"]}, "levels": _lv(L1=[_c(min=0.05)])},
            ],
        ),
        ["cases[1] is never used"],
    ),
    "empty pass list": (
        {**_doc(levels={"pass": []}), "grading": "pass-fail"},
        ["levels.pass", "at least 1"],
    ),
    "empty Level 1 list": (_doc(levels={1: []}), ["levels.1", "at least 1"]),
    "empty levels mapping": (_doc(levels={}), ["`levels` is empty"]),
    "limit 'nan'": (_doc(levels=_lv(L1=[_c(min="nan")])), ["must not be NaN"]),
    "limit 'inf - inf'": (_doc(levels=_lv(L1=[_c(min="inf - inf")])), ["gives NaN"]),
    "negative scale": (_doc(levels=_lv(L1=[_c(min=0, scale=-1)])), ["`scale` is the positive normaliser"]),
    "max of inf": (_doc(levels=_lv(L1=[_c(max="inf")])), ["bounds nothing"]),
    "formula giving a truth value": (
        _doc(levels=_lv(L1=[_c(min="dutch_roll.wn > 1")])),
        ["gives bool, not a number"],
    ),
    "formula giving a complex number": (
        _doc(levels=_lv(L1=[_c(min="(n_L - 10) ** 0.5")])),
        ["gives complex, not a number"],
    ),
    "formula of a huge integer power": (  # once an OverflowError out of the loader
        _doc(levels=_lv(L1=[_c(min="10 ** 400")])),
        ["cannot be evaluated at any trial point"],
    ),
    "formula never evaluable": (
        _doc(levels=_lv(L1=[_c(min="1 / (n_L - n_L)")])),
        ["cannot be evaluated at any trial point"],
    ),
    "3,000-term formula": (
        _doc(levels=_lv(L1=[_c(min=" + ".join(["dutch_roll.wn"] * 3000))])),
        ["at most 400 are accepted"],
    ),
    "subscript in a formula": (_doc(levels=_lv(L1=[_c(min="(0.1, 0.2)[0]")])), ["is not allowed in formulas"]),
    "case with levels and prohibited": (
        _doc(levels=None, cases=[{"levels": _lv(L1=[_c(min=0.04)]), "prohibited": "no"}]),
        ["exactly one of `levels`, `prohibited` and `not_evaluated`"],
    ),
    "YAML nested 1,000 levels": (
        "document: TEST-1\nnotes: " + "[" * 1000 + "]" * 1000 + "\n",
        ["nest"],
    ),
}


@pytest.mark.parametrize("name", sorted(REFUSED))
def test_each_mistake_is_refused_in_one_line(name, tmp_path):
    data, needles = REFUSED[name]
    path = tmp_path / "test-1.yaml"
    path.write_text(data if isinstance(data, str) else yaml.safe_dump(data, sort_keys=False))
    with pytest.raises(CatalogueError) as exc:
        load_document(path)
    msg = str(exc.value)
    assert msg.startswith(str(path)) and "\n" not in msg, msg
    for n in needles:
        assert n in msg, (n, msg)


def test_the_base_document_loads(tmp_path):
    """The mutations above start from a valid document (so each refusal is the mutation's)."""
    path = tmp_path / "test-1.yaml"
    path.write_text(yaml.safe_dump(_doc(), sort_keys=False))
    doc, _ = load_document(path)
    assert doc.records[0].id == "TEST-1 1.1"


def _copy_shipped(tmp_path: Path) -> Path:
    folder = tmp_path / "req"
    shutil.copytree(SHIPPED, folder)
    return folder


def _check(folder: Path, tmp_path: Path, capsys) -> tuple[int, str]:
    out = tmp_path / "o.json"
    code = main(["check", "cessna-310", "--catalogue", str(folder), "--json", str(out)])
    err = capsys.readouterr().err
    assert "Traceback" not in err
    if code == 2:
        assert not out.exists()
    return code, err


def test_twins_whose_numbers_differ_are_refused(tmp_path, capsys):
    """CS 23.173(b) says "differences: None known" of its FAR twin: a changed number is refused."""
    folder = _copy_shipped(tmp_path)
    cs = folder / "cs-23.yaml"
    text = cs.read_text()
    start = text.index("- id: CS 23.173(b)")
    end = text.index("\n  - id:", start + 1)
    block = text[start:end]
    assert "max: 0.075" in block and "differences: None known." in block
    cs.write_text(text[:start] + block.replace("max: 0.075", "max: 0.085", 1) + text[end:])
    code, err = _check(folder, tmp_path, capsys)
    assert code == 2 and "its limits differ from those of its twin '14 CFR 23.173(b)'" in err, err


@pytest.mark.parametrize(
    "kind", ["broken symlink", "empty folder", "levels {}", "pass []", "3000-term formula", "fifo"]
)
def test_hostile_catalogue_folders_give_one_line_and_exit_2(kind, tmp_path, capsys):
    folder = _copy_shipped(tmp_path)
    if kind == "broken symlink":
        os.symlink(tmp_path / "missing.yaml", folder / "zz-broken.yaml")
        needle = "a broken symbolic link"
    elif kind == "empty folder":
        shutil.rmtree(folder)
        folder.mkdir()
        needle = "no requirement documents"
    elif kind == "fifo":
        os.mkfifo(folder / "zz-fifo.yaml")
        needle = "not a regular file"
    else:
        p = folder / "14cfr-part23.yaml"
        text = p.read_text()
        start = text.index("- id: 14 CFR 23.155")
        end = text.index("\n  - id:", start + 1)
        block = text[start:end]
        lv = block.index("    levels:")
        src = block.index("    source:")
        replacement = {
            "levels {}": "    levels: {}\n",
            "pass []": "    levels: {pass: []}\n",
            "3000-term formula": "    levels: {pass: [{metric: stick_force_per_g, min: \""
            + " + ".join(["weight"] * 3000)
            + "\"}]}\n",
        }[kind]
        p.write_text(text[:start] + block[:lv] + replacement + block[src:] + text[end:])
        needle = {"levels {}": "a case needs exactly one of `levels`", "pass []": "at least 1", "3000-term formula": "at most 400"}[kind]
    code, err = _check(folder, tmp_path, capsys)
    assert code == 2, err
    assert needle in err and len(err.strip().splitlines()) == 1, err


def _ctx(**metrics: float) -> Context:
    return Context(
        aircraft_class="I", category="B", phase="CR", metrics={k: Metric(v, "dimensionless") for k, v in metrics.items()}, n_L=3.8
    )


def test_a_finding_with_no_condition_checked_never_passes():
    """The grader's own guard (behind the load-time refusal): a case whose limit lists are
    empty, built past validation, is not evaluated, never a pass."""
    from workbench.catalogue.records import Case, Record

    rec = Record.model_validate(
        {"id": "X 1", "title": "x", "metrics": ["short_period.zeta"], "source": {"document": "X"}, "verified": False,
         "levels": {"pass": [{"metric": "short_period.zeta", "min": 0.3}]}}  # fmt: skip
    )
    empty = Case.model_construct(applies=rec.applies, levels={"pass": []}, prohibited=None, not_evaluated=None)
    hollow = rec.model_copy(update={"levels": None, "cases": [empty]})
    d = evaluate_record(hollow, "pass-fail", _ctx(**{"short_period.zeta": 0.5}))
    assert d["status"] == "not-evaluated" and "no condition" in d["reason"]
    empty_levels = Case.model_construct(applies=rec.applies, levels={"1": []}, prohibited=None, not_evaluated=None)
    hollow = rec.model_copy(update={"levels": None, "cases": [empty_levels]})
    d = evaluate_record(hollow, "levels", _ctx(**{"short_period.zeta": 0.5}))
    assert d["status"] == "not-evaluated"


def test_the_shipped_catalogue_passes_every_check():
    cat = load_catalogue()
    assert len(cat.records()) > 100
    for name, doc in cat.documents.items():
        assert doc.amendment, name
