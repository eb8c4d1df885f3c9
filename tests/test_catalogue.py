"""The catalogue as data: malformed files rejected with file/record/key; formulas are safe;
a new requirement is a YAML change only."""

from __future__ import annotations

import json
from pathlib import Path

import pytest
import yaml

from workbench.catalogue.records import CatalogueError, load_catalogue, load_document
from workbench.cli import main

GOOD = {
    "document": "TEST-1",
    "title": "A test document",
    "source": "tests",
    "grading": "levels",
    "records": [
        {
            "id": "TEST-1 1.1",
            "title": "Short-period damping",
            "metrics": ["short_period.zeta"],
            "levels": {
                1: [{"metric": "short_period.zeta", "min": 0.4}],
                2: [{"metric": "short_period.zeta", "min": 0.2}],
            },
            "source": {"document": "TEST-1", "page": 1},
            "verified": False,
        }
    ],
}


def _write(tmp_path: Path, data) -> Path:
    p = tmp_path / "test-1.yaml"
    p.write_text(yaml.safe_dump(data, sort_keys=False) if not isinstance(data, str) else data)
    return p


def _mutate(path: tuple, value) -> dict:
    data = json.loads(json.dumps(GOOD))
    target = data
    for key in path[:-1]:
        target = target[key]
    if value is KeyError:
        del target[path[-1]]
    else:
        target[path[-1]] = value
    return data


LEVEL = ("records", 0, "levels", "1", 0)
BAD = {
    "unknown key": (_mutate(("records", 0, "titel"), "x"), ["record 'TEST-1 1.1'", "titel", "unknown key"]),
    "missing verified": (_mutate(("records", 0, "verified"), KeyError), ["record 'TEST-1 1.1'", "verified"]),
    "unknown metric": (
        _mutate(("records", 0, "metrics"), ["short_period.zeda"]),
        ["record 'TEST-1 1.1'", "metrics", "did you mean 'short_period.zeta'"],
    ),
    "unknown name in formula": (
        _mutate(LEVEL + ("min",), "0.1 + foo"),
        ["record 'TEST-1 1.1'", "levels.1[0].min", "unknown name 'foo'"],
    ),
    "call of a non-whitelisted function": (
        _mutate(LEVEL + ("min",), "__import__('os').system('true')"),
        ["record 'TEST-1 1.1'", "only the functions"],
    ),
    "dunder attribute": (_mutate(LEVEL + ("min",), "short_period.__class__"), ["unknown name"]),
    "formula syntax": (_mutate(LEVEL + ("min",), "0.1 +"), ["does not parse"]),
    "zero limit without scale": (_mutate(LEVEL + ("min",), 0), ["zero limit needs `scale`"]),
    "no bound": (_mutate(LEVEL + ("min",), KeyError), ["min, max or both"]),
    "bad level key": (
        _mutate(("records", 0, "levels"), {"4": [{"metric": "short_period.zeta", "min": 0.1}]}),
        ["level key '4'"],
    ),
    "unit of the wrong dimension": (_mutate(LEVEL + ("unit",), "ft"), ["levels.1[0].unit", "cannot express"]),
    "wrong id prefix": (_mutate(("records", 0, "id"), "OTHER 1.1"), ["must start with the document name"]),
    "unknown class": (_mutate(("records", 0, "applies"), {"classes": ["V"]}), ["unknown class 'V'"]),
    "unknown phase": (_mutate(("records", 0, "applies"), {"phases": ["XX"]}), ["unknown flight phase 'XX'"]),
    "check without limits": (_mutate(("records", 0, "levels"), KeyError), ["exactly one of `levels` and `cases`"]),
    "not a mapping": ("- 1\n- 2\n", ["mapping"]),
    "yaml syntax": ("document: [x\n", ["YAML syntax error", "line"]),
}


@pytest.mark.parametrize("name", sorted(BAD))
def test_malformed_catalogue_is_rejected(name, tmp_path):
    data, needles = BAD[name]
    path = _write(tmp_path, data)
    with pytest.raises(CatalogueError) as exc:
        load_document(path)
    msg = str(exc.value)
    assert str(path) in msg
    for n in needles:
        assert n in msg, (n, msg)


def test_duplicate_record_id(tmp_path):
    data = json.loads(json.dumps(GOOD))
    data["records"].append(data["records"][0])
    with pytest.raises(CatalogueError, match="duplicate record id 'TEST-1 1.1'"):
        load_document(_write(tmp_path, data))


def test_bad_catalogue_on_the_command_line(tmp_path, capsys):
    _write(tmp_path, _mutate(LEVEL + ("min",), "0.1 + foo"))
    code = main(["check", "nt-33a", "--catalogue", str(tmp_path), "--json", str(tmp_path / "o.json")])
    err = capsys.readouterr().err
    assert code == 2 and "unknown name 'foo'" in err and "Traceback" not in err
    assert not (tmp_path / "o.json").exists()


def test_shipped_catalogue_loads_and_every_record_is_sourced():
    cat = load_catalogue()
    assert "MIL-F-8785C" in cat.documents
    for rec in cat.records():
        assert rec.source.page is not None or rec.source.url or rec.source.note or rec.source.document, rec.id
        assert isinstance(rec.verified, bool)
    assert all(len(h) == 64 for h in cat.hashes.values())


def test_a_new_requirement_is_a_yaml_change(tmp_path):
    """The README example: a new document with one record, evaluated with no code change."""
    folder = tmp_path / "reqs"
    folder.mkdir()
    for p in Path(load_catalogue().paths["MIL-F-8785C"]).parent.glob("*.yaml"):
        (folder / p.name).write_text(p.read_text())
    text = (folder / "mil-f-8785c.yaml").read_text()
    text += """
  - id: MIL-F-8785C 9.9.9
    title: Example added in YAML only (Dutch-roll damping at least 0.05)
    metrics: [dutch_roll.zeta]
    levels:
      1: [{metric: dutch_roll.zeta, min: 0.05}]
    source: {document: MIL-F-8785C, note: "an example, not in the specification"}
    verified: false
"""
    (folder / "mil-f-8785c.yaml").write_text(text)
    out = tmp_path / "nt.json"
    assert main(["check", "nt-33a", "--catalogue", str(folder), "--json", str(out)]) == 0
    c = json.loads(out.read_text())["conditions"][0]
    f = next(f for f in c["findings"] if f["requirement"] == "MIL-F-8785C 9.9.9")
    assert f["status"] == "pass" and f["level"] == 1 and f["verified"] is False
    # normalised by max(|limit|, the zeta_d margin scale 0.08) (README "Margins")
    assert f["margin"] == pytest.approx((0.06074 - 0.05) / 0.08, rel=1e-3)
    assert f["margin_in_unit"] == pytest.approx(0.06074 - 0.05, rel=1e-3)


def test_explain_and_requirements(capsys):
    assert main(["explain", "MIL-F-8785C 3.2.2.1.2"]) == 0
    out = capsys.readouterr().out
    assert "Level 1: short_period.zeta >= 0.35 and <= 1.3" in out and "page 13" in out and "verified: yes" in out
    assert main(["requirements", "--document", "MIL-F-8785C"]) == 0
    assert "MIL-F-8785C 3.3.1.1" in capsys.readouterr().out
    assert main(["explain", "MIL-F-8785C 3.3.1.11"]) == 2
    assert "did you mean 'MIL-F-8785C 3.3.1.1'" in capsys.readouterr().err


def test_grading_and_level_keys_must_agree(tmp_path):
    data = json.loads(json.dumps(GOOD))
    data["grading"] = "pass-fail"
    with pytest.raises(CatalogueError, match="pass-fail document's limits use the single key `pass`"):
        load_document(_write(tmp_path, data))
