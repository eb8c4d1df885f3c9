"""The published JSON Schemas (`workbench schema NAME`, schemas/): generated from the models the
code validates with, so a file or document the workbench accepts validates against its schema
(checked with the independent `jsonschema` validator) and a misspelt key is refused by both."""

from __future__ import annotations

import copy
import json
from pathlib import Path

import jsonschema
import pytest
import yaml
from conftest import DB, ROOT, YAW_DAMPER_CHECK

from workbench.cli import main
from workbench.cli.schema import SCHEMAS, file_name, schema_of, schema_text
from workbench.errors import InputError

AIRCRAFT = sorted(p.stem for p in DB.glob("*.yaml"))
CATALOGUE = sorted((ROOT / "requirements").glob("*.yaml"))


def _validator(name: str) -> jsonschema.Draft202012Validator:
    schema = schema_of(name)
    jsonschema.Draft202012Validator.check_schema(schema)
    return jsonschema.Draft202012Validator(schema)


@pytest.fixture(scope="module")
def validators() -> dict[str, jsonschema.Draft202012Validator]:
    return {name: _validator(name) for name in SCHEMAS}


def _problems(v: jsonschema.Draft202012Validator, data) -> list[str]:
    return [f"{list(e.absolute_path)}: {e.message[:200]}" for e in v.iter_errors(data)]


# ------------------------------------------------------------------ the command and the files


@pytest.mark.parametrize("name", sorted(SCHEMAS))
def test_schema_command_prints_a_versioned_deterministic_schema(name, capsys):
    assert main(["schema", name]) == 0
    text = capsys.readouterr().out
    schema = json.loads(text)
    jsonschema.Draft202012Validator.check_schema(schema)
    assert schema["$schema"] == "https://json-schema.org/draft/2020-12/schema"
    assert schema["$id"] == f"urn:fq-workbench:schema:{name}/{schema['x-schema-version']}"
    assert schema["x-schema-version"] == "1.0"
    assert text == schema_text(name)  # the same text every time (keys sorted)


def test_checked_in_schemas_are_the_generated_ones():
    """schemas/ is written by `workbench schema --write schemas`; regenerate it when a model changes."""
    folder = ROOT / "schemas"
    assert sorted(p.name for p in folder.glob("*.schema.json")) == sorted(file_name(n) for n in SCHEMAS)
    stale = [n for n in SCHEMAS if (folder / file_name(n)).read_text(encoding="utf-8") != schema_text(n)]
    assert stale == [], "run `workbench schema --write schemas`"


def test_write_writes_every_schema(tmp_path, capsys):
    assert main(["schema", "--write", str(tmp_path / "s")]) == 0
    assert sorted(p.name for p in (tmp_path / "s").iterdir()) == sorted(file_name(n) for n in SCHEMAS)
    assert main(["schema"]) == 2 and main(["schema", "nothing"]) == 2
    assert main(["schema", "results", "--write", str(tmp_path)]) == 2


def test_the_literals_of_the_schemas_are_the_codes():
    from typing import get_args

    from workbench.audit.regression import CLASSES
    from workbench.audit.schema import CLASS
    from workbench.catalogue.grading import STATUSES
    from workbench.results.schema import STATUS
    from workbench.uncertainty.schema import LEVEL_KEY
    from workbench.uncertainty.statistics import LEVEL_KEYS

    assert get_args(STATUS) == tuple(STATUSES)
    assert get_args(CLASS) == CLASSES
    assert get_args(LEVEL_KEY) == LEVEL_KEYS


# ------------------------------------------------------------------ aircraft files


@pytest.mark.parametrize("stem", AIRCRAFT)
def test_every_embedded_aircraft_file_validates_and_names_the_schema(stem, validators):
    path = DB / f"{stem}.yaml"
    text = path.read_text(encoding="utf-8")
    first = text.splitlines()[0]
    assert first == "# yaml-language-server: $schema=../schemas/aircraft.schema.json"
    assert (path.parent / first.split("$schema=")[1]).resolve() == ROOT / "schemas" / "aircraft.schema.json"
    assert _problems(validators["aircraft"], yaml.safe_load(text)) == []


def test_the_loader_ignores_the_modeline():
    from workbench.aircraft.loader import parse_aircraft

    text = (DB / "navion.yaml").read_text(encoding="utf-8")
    assert text.startswith("# yaml-language-server:")
    bare = text.split("\n", 1)[1]
    a, b = parse_aircraft(text, "navion.yaml", "navion"), parse_aircraft(bare, "navion.yaml", "navion")
    assert a.conditions == b.conditions and a.sha256 != b.sha256  # the hash is of the text as written


def _navion() -> dict:
    return yaml.safe_load((DB / "navion.yaml").read_text(encoding="utf-8"))


def _accepted_by_loader(data: dict) -> bool:
    from workbench.aircraft.loader import parse_aircraft

    try:
        parse_aircraft(yaml.safe_dump(data, sort_keys=False), "navion.yaml", "navion")
    except InputError:
        return False
    return True


def _misspelt_condition_key(d):
    d["conditions"][0]["phse"] = d["conditions"][0].pop("phase")


def _misspelt_top_key(d):
    d["geometri"] = d.pop("geometry")


def _misspelt_derivative(d):
    aero = next(c["aero"] for c in d["conditions"] if "aero" in c)
    aero["Cm_qq"] = aero.pop("Cm_q")


def _not_a_quantity(d):
    d["conditions"][0]["altitude"] = "sea level"


def _bad_provenance_key(d):
    d["geometry"]["S"] = {"value": d["geometry"]["S"], "source": "a note under a key the loader does not know"}


def _bad_block_type(d):
    d["conditions"][0]["trim"] = "level"


def _unknown_phase(d):
    d["conditions"][0]["phase"] = "CRUISE"


def _unknown_document(d):
    d["basis"] = [*d["basis"], "MIL-F-8785B"]


REFUSED = [_misspelt_condition_key, _misspelt_top_key, _misspelt_derivative, _not_a_quantity, _bad_provenance_key,
           _bad_block_type, _unknown_phase, _unknown_document]


@pytest.mark.parametrize("mutate", REFUSED, ids=[m.__name__.strip("_") for m in REFUSED])
def test_the_aircraft_schema_refuses_what_the_loader_refuses(mutate, validators):
    data = _navion()
    assert _problems(validators["aircraft"], data) == [] and _accepted_by_loader(data)
    mutate(data)
    assert _problems(validators["aircraft"], data) != []
    assert not _accepted_by_loader(data)


def _estimated_wrapper(d):
    d["geometry"]["b"] = {"value": d["geometry"]["b"], "estimated": "a note"}


def _si_units(d):
    d["conditions"][0]["altitude"] = "100 m"


ACCEPTED = [_estimated_wrapper, _si_units]


@pytest.mark.parametrize("mutate", ACCEPTED, ids=[m.__name__.strip("_") for m in ACCEPTED])
def test_the_aircraft_schema_accepts_what_the_loader_accepts(mutate, validators):
    data = _navion()
    mutate(data)
    assert _problems(validators["aircraft"], data) == [] and _accepted_by_loader(data)


# ------------------------------------------------------------------ catalogue files


@pytest.mark.parametrize("path", CATALOGUE, ids=[p.stem for p in CATALOGUE])
def test_every_catalogue_file_validates(path, validators):
    assert _problems(validators["catalogue"], yaml.safe_load(path.read_text(encoding="utf-8"))) == []


def test_the_catalogue_schema_refuses_a_misspelt_record_key(validators):
    data = yaml.safe_load((ROOT / "requirements" / "mil-f-8785c.yaml").read_text(encoding="utf-8"))
    data["records"][0]["titel"] = data["records"][0].pop("title")
    assert _problems(validators["catalogue"], data) != []


# ------------------------------------------------------------------ results documents


@pytest.fixture(scope="module")
def catalogue():
    from workbench.catalogue.records import load_catalogue

    return load_catalogue()


def _results_text(stem: str, catalogue) -> str:
    from workbench.aircraft.loader import load_aircraft
    from workbench.results.document import dumps, results_document

    return dumps(results_document(load_aircraft(DB / f"{stem}.yaml"), catalogue=catalogue))


# the yaw damper's results are the session's (conftest: computed once, its gain study is long)
_RESULTS = [pytest.param(s, marks=YAW_DAMPER_CHECK) if s == "boeing-747-yaw-damper" else s for s in AIRCRAFT]


@pytest.mark.slow  # one check per embedded aircraft (~60 s of CPU in all)
@pytest.mark.parametrize("stem", _RESULTS)
def test_the_results_of_every_embedded_aircraft_validate(stem, validators, catalogue, request):
    from workbench.audit.regression import validate_results
    from workbench.results.document import loads

    if stem == "boeing-747-yaw-damper":
        text = Path(request.getfixturevalue("yaw_damper_check")).read_text(encoding="utf-8")
    else:
        text = _results_text(stem, catalogue)
    assert _problems(validators["results"], json.loads(text)) == []
    validate_results(loads(text), f"{stem}.json")  # the audit's reader: the same model


@pytest.fixture(scope="module")
def navion_results(catalogue) -> str:
    return _results_text("navion", catalogue)


def _finding_key(d):
    f = d["conditions"][0]["findings"][0]
    f["statuss"] = f["status"]


def _metric_key(d):
    next(iter(d["conditions"][0]["metrics"].values()))["units"] = "s"


def _condition_key(d):
    d["conditions"][0]["flight_conditions"] = d["conditions"][0]["flight_condition"]


def _quantity_text(d):
    d["conditions"][0]["flight_condition"]["speed"]["value"] = "176 ft/s"


def _status_word(d):
    d["conditions"][0]["findings"][0]["status"] = "passed"


def _infinity_word(d):
    next(iter(d["conditions"][0]["metrics"].values()))["value"] = "infinity"


MUTATIONS = [_finding_key, _metric_key, _condition_key, _quantity_text, _status_word, _infinity_word]


@pytest.mark.parametrize("mutate", MUTATIONS, ids=[m.__name__.strip("_") for m in MUTATIONS])
def test_a_mutated_results_document_is_refused_by_the_schema_and_the_audit(mutate, navion_results, validators):
    from workbench.audit.regression import validate_results
    from workbench.results.document import dumps, loads

    doc = json.loads(navion_results)
    assert any(m.get("value") == "inf" for c in doc["conditions"] for m in c["metrics"].values())  # "inf" is valid
    mutate(doc)
    assert _problems(validators["results"], doc) != []
    with pytest.raises(InputError, match="not a results document"):
        validate_results(loads(dumps(loads(json.dumps(doc)))), "mutated.json")


def test_the_audit_names_the_misspelt_key(navion_results):
    from workbench.audit.regression import validate_results
    from workbench.results.document import loads

    doc = loads(navion_results)
    doc["conditions"][1]["findings"][2]["margin_in_units"] = 0.1
    with pytest.raises(InputError) as err:
        validate_results(doc, "base.json")
    cid = doc["conditions"][1]["id"]
    assert str(err.value) == (
        f"base.json: not a results document: conditions[1] ({cid}): findings[2]: margin_in_units: unknown key "
        "(`workbench schema results`)"
    )


# ------------------------------------------------------------------ sweep, audit, uncertainty


def _doc(path: Path) -> dict:
    return json.loads(path.read_text(encoding="utf-8"))


def test_a_sweep_document_validates_and_a_misspelt_key_is_refused(tmp_path, validators):
    out = tmp_path / "sweep.json"
    assert main(["sweep", "navion", "--condition", "nominal-ND", "--vary", "speed=120ft/s:260ft/s:4",
                 "--vary", "altitude=0ft:10000ft:2", "--json", str(out), "--quiet"]) == 0
    doc = _doc(out)
    assert any(r["boundaries"] for r in doc["requirements"])  # the boundary entries are exercised
    assert _problems(validators["sweep"], doc) == []
    bad = copy.deepcopy(doc)
    bad["requirements"][0]["wurst"] = bad["requirements"][0].pop("worst")
    assert _problems(validators["sweep"], bad) != []


def test_an_uncertainty_document_validates_and_a_misspelt_key_is_refused(tmp_path, validators):
    out = tmp_path / "u.json"
    assert main(["uncertainty", "navion", "--condition", "nominal-ND", "--vary", "aero.Cn_r=uniform(-20%,+20%)",
                 "--vary", "aero.Cl_beta=normal(0,15%)", "--samples", "64", "--json", str(out), "--quiet"]) == 0
    doc = _doc(out)
    assert _problems(validators["uncertainty"], doc) == []
    bad = copy.deepcopy(doc)
    bad["findings"][0]["p_passed"] = bad["findings"][0].pop("p_pass")
    assert _problems(validators["uncertainty"], bad) != []


def test_an_audit_document_validates_and_a_misspelt_key_is_refused(tmp_path, navion_results, validators):
    base = tmp_path / "base.json"
    doc = json.loads(navion_results)
    doc["conditions"] = doc["conditions"][:1]  # a condition gone: the audit's "new" rows are exercised too
    base.write_text(json.dumps(doc), encoding="utf-8")
    out = tmp_path / "audit.json"
    assert main(["audit", "navion", "--baseline", str(base), "--json", str(out)]) == 0
    audit = _doc(out)
    assert audit["summary"]["classes"]["new"] > 0 and audit["summary"]["classes"]["unchanged"] > 0
    assert _problems(validators["audit"], audit) == []
    bad = copy.deepcopy(audit)
    bad["findings"][0]["klass"] = bad["findings"][0].pop("class")
    assert _problems(validators["audit"], bad) != []


# ------------------------------------------------------------------ validate: every problem


def test_validate_lists_every_problem_of_every_file(tmp_path, capsys):
    text = (DB / "nt-33a.yaml").read_text(encoding="utf-8")
    broken = (
        text.replace("    phase: PA", "    phse: PA", 1)  # FC1: a misspelt key (and so a missing one)
        .replace("  - id: FC1-ND\n", "  - id: FC1-ND\n    required_level: 4\n", 1)  # FC1-ND: a bad value
        .replace("      Cm_q: -", "      Cm_qq_gone: -", 1)
        .replace("    mach: 0.204\n", "    mach: fast\n", 1)
    )
    assert broken.count("phse") == 1 and "Cm_qq_gone" in broken and "mach: fast" in broken
    a = tmp_path / "nt-33a.yaml"
    a.write_text(broken, encoding="utf-8")
    b = tmp_path / "navion.yaml"  # a second file: its problems are listed too
    b.write_text((DB / "navion.yaml").read_text(encoding="utf-8").replace("class: I", "class: V", 1), encoding="utf-8")
    good = DB / "x-15.yaml"
    assert main(["validate", str(a), str(good), str(b)]) == 2
    out = capsys.readouterr().out.splitlines()
    errors = [ln for ln in out if ln.startswith("error: ")]
    expected = [
        (str(a), "condition 'FC1'", "key 'phse': unknown key (did you mean 'phase'?)"),
        (str(a), "condition 'FC1'", "key 'phase': missing required value"),
        (str(a), "condition 'FC1'", "key 'mach'"),
        (str(a), "condition 'FC1-ND'", "key 'required_level'"),
        (str(a), "condition 'FC1-ND'", "key 'aero.Cm_qq_gone': unknown key"),
        (str(b), "", "key 'class': unknown MIL-F-8785C class 'V'"),
    ]
    for where, cond, what in expected:
        assert sum(1 for e in errors if where in e and cond in e and what in e) == 1, (what, errors)
    assert len(errors) == len(expected)
    assert f"{good}: valid (1 condition, 0 warnings)" in out
    assert f"{a}: {len(expected) - 1} problems" in out and f"{b}: 1 problem" in out


def test_validate_also_lists_the_incomplete_axes_of_a_file_with_other_problems(tmp_path, capsys):
    """The derivative-set checks run on the blocks that validate on their own, beside the
    file's other problems (before, a file with a misspelt key hid its incomplete axes)."""
    text = (DB / "nt-33a.yaml").read_text(encoding="utf-8")
    broken = text.replace("    phase: PA", "    phse: PA", 1).replace("      Cm_q: -", "      # Cm_q: -", 1)
    a = tmp_path / "nt-33a.yaml"
    a.write_text(broken, encoding="utf-8")
    assert main(["validate", str(a)]) == 2
    errors = [ln for ln in capsys.readouterr().out.splitlines() if ln.startswith("error: ")]
    assert any("condition 'FC1'" in e and "key 'phse'" in e for e in errors), errors
    assert any("condition 'FC1-ND'" in e and "key 'aero.Cm_q': missing stability derivative" in e for e in errors)
