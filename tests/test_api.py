"""The public Python API (workbench/api.py) is the command line's code: each function's
document, serialised, is the bytes the verb writes; the frames carry every finding and
metric with its unit; the notebook display shows the findings; bad input raises InputError
naming the file."""

from __future__ import annotations

import html
import json
import subprocess
import sys
from pathlib import Path

import pytest
import yaml
from conftest import DB, ROOT, SUBPROCESS_LIMIT

import workbench
from workbench.cli import main
from workbench.errors import InputError
from workbench.results.tables import FINDING_COLUMNS, METRIC_COLUMNS

TWO = ("navion", "cessna-310")


def _none(x):
    """A frame's missing value (None or NaN, as pandas stores it) as None."""
    return None if x is None or (isinstance(x, float) and x != x) else x


@pytest.fixture(scope="module")
def checked() -> dict[str, workbench.Results]:
    """Each of TWO checked through the API once for the module."""
    return {aid: workbench.check(workbench.load_aircraft(aid)) for aid in TWO}


@pytest.mark.parametrize("aid", TWO)
def test_check_is_the_cli_document_byte_for_byte(aid, checked, tmp_path, capsys):
    from workbench.results.document import dumps

    out = tmp_path / "cli.json"
    assert main(["check", str(DB / f"{aid}.yaml"), "--json", str(out)]) == 0  # the file; the API read the id
    r = checked[aid]
    assert dumps(r.to_dict()) == out.read_text(encoding="utf-8")
    assert r.to_json() == out.read_text(encoding="utf-8")
    written = workbench.write_results(r, tmp_path / "api.json")
    assert Path(written).read_bytes() == out.read_bytes()


def test_to_dict_is_a_copy(checked):
    r = checked["navion"]
    d = r.to_dict()
    d["conditions"].clear()
    assert len(r.to_dict()["conditions"]) == 2


@pytest.mark.parametrize("aid", TWO)
def test_findings_frame_has_every_finding_with_its_unit_and_source(aid, checked):
    r = checked[aid]
    doc = r.to_dict()
    df = r.findings_frame()
    assert tuple(df.columns) == FINDING_COLUMNS
    findings = [(c["id"], f) for c in doc["conditions"] for f in c["findings"]]
    assert len(df) == len(findings) > 50
    for (cid, f), row in zip(findings, df.to_dict("records"), strict=True):
        assert (row["aircraft"], row["condition"], row["requirement"]) == (aid, cid, f["requirement"])
        assert (row["status"], _none(row["unit"]), _none(row["metric"])) == (f["status"], f["unit"], f["metric"])
        assert _none(row["level"]) == f["level"] and _none(row["margin"]) == f["margin"]
    # where the limits are printed, read from the requirement file itself
    raw = yaml.safe_load((ROOT / "requirements" / "mil-f-8785c.yaml").read_text(encoding="utf-8"))
    records = raw["records"] if isinstance(raw, dict) else raw
    src = next(x for x in records if x["id"] == "MIL-F-8785C 3.2.2.1.2")["source"]
    row = df[df.requirement == "MIL-F-8785C 3.2.2.1.2"].iloc[0]
    assert (row.document, row.paragraph, row.table, row.page) == ("MIL-F-8785C", "3.2.2.1.2", src["table"], src["page"])


def test_paragraphs_of_the_civil_documents_keep_their_part(checked):
    df = checked["cessna-310"].findings_frame().drop_duplicates("requirement").set_index("requirement")
    assert df.loc["14 CFR 23.181(b)", ["document", "paragraph"]].tolist() == ["14 CFR 23", "23.181(b)"]
    assert df.loc["CS 23.181(b)", ["document", "paragraph"]].tolist() == ["CS-23", "23.181(b)"]
    assert df.loc["MIL-F-8785C 3.3.1.1", "paragraph"] == "3.3.1.1"


def test_findings_frame_numbers_are_the_documents(checked):
    r = checked["navion"]
    f = next(f for f in r.to_dict()["conditions"][0]["findings"] if f["requirement"] == "MIL-F-8785C 3.2.2.1.2")
    row = r.findings_frame().query("condition == 'nominal' and requirement == 'MIL-F-8785C 3.2.2.1.2'").iloc[0]
    assert row.unit == "dimensionless" and row.metric == "short_period.zeta"
    assert (row.value, row.margin, row.margin_in_unit, row.level) == (f["value"], f["margin"], f["margin_in_unit"], 1)


@pytest.mark.parametrize("aid", TWO)
def test_metrics_frame_has_every_metric_with_its_unit(aid, checked):
    r = checked[aid]
    df = r.metrics_frame()
    assert tuple(df.columns) == METRIC_COLUMNS
    metrics = [(c["id"], k, m) for c in r.to_dict()["conditions"] for k, m in c["metrics"].items()]
    assert len(df) == len(metrics) > 50
    for (cid, name, m), row in zip(metrics, df.to_dict("records"), strict=True):
        assert (row["condition"], row["metric"], _none(row["unit"])) == (cid, name, m["unit"])
        assert _none(row["value"]) == m["value"]
    wn = df.query("condition == @r.conditions[0].id and metric == 'short_period.wn'").iloc[0]
    assert wn.unit == "rad/s"


def test_condition_modes_frame_and_display(checked):
    c = checked["navion"].condition("nominal")
    modes = c.to_dict()["modes"]
    df = c.modes_frame()
    assert {"mode", "wn [rad/s]", "zeta [dimensionless]", "period [s]", "time_to_half [s]"} <= set(df.columns)
    sp = df.set_index("mode").loc["short_period"]
    assert (sp["wn [rad/s]"], sp["zeta [dimensionless]"]) == (modes["short_period"]["wn"], modes["short_period"]["zeta"])
    page = c._repr_html_()
    for name in modes:
        assert f">{name}</td>" in page
    assert f"{modes['short_period']['wn']:.4g}" in page and "wn [rad/s]" in page
    with pytest.raises(InputError, match="no condition 'cruise'"):
        checked["navion"].condition("cruise")


@pytest.mark.parametrize("aid", TWO)
def test_repr_html_is_the_compliance_matrix(aid, checked):
    r = checked[aid]
    page = r._repr_html_()
    assert page.startswith("<table") and page.count("<table") == 1
    shown = [f for c in r.to_dict()["conditions"] for f in c["findings"] if f["status"] != "not-applicable"]
    assert page.count("<tr>") == len(shown) + 1  # the header and one row per finding
    for f in shown:
        assert html.escape(f["requirement"]) in page
    assert page.count(">pass</span>") == sum(1 for f in shown if f["status"] == "pass")
    graded = [f for f in shown if f["grading"] == "levels" and f["status"] in ("pass", "fail")]
    assert page.count("(req. ") == sum(1 for f in graded if f["required_level"] is not None) > 5
    hidden = sum(1 for c in r.to_dict()["conditions"] for f in c["findings"] if f["status"] == "not-applicable")
    assert f"{hidden} not applicable" in page
    # the margin in the metric's unit, signed, with the unit
    timed = next(f for f in shown if f["unit"] == "s" and f["margin_in_unit"] is not None)
    assert f"{timed['margin_in_unit']:+.4g} s" in page


def test_sweep_is_the_cli_document_and_table(tmp_path, capsys):
    args = ["navion", "--condition", "nominal-ND", "--vary", "speed=120ft/s:260ft/s:3"]
    assert main(["sweep", *args, "--json", str(tmp_path / "s.json"), "--quiet",
                 "--report", str(tmp_path / "cli")]) == 0
    seen: list[tuple[int, int]] = []
    s = workbench.sweep("navion", "nominal-ND", "speed=120ft/s:260ft/s:3", progress=lambda n, t: seen.append((n, t)))
    assert s.to_json() == (tmp_path / "s.json").read_text(encoding="utf-8")
    assert seen[0] == (0, 3) and sum(n for n, _t in seen) == 3
    df = s.table()
    assert len(df) == 3 and "speed [ft/s]" in df.columns
    assert list(df["speed [ft/s]"]) == pytest.approx([120.0, 190.0, 260.0], rel=1e-12)
    written = s.write(report=tmp_path / "api")
    assert [Path(p).name for p in written] == ["navion-nominal-ND-sweep.html"]
    assert Path(written[0]).read_bytes() == (tmp_path / "cli" / "navion-nominal-ND-sweep.html").read_bytes()


def test_uncertainty_is_the_cli_document(tmp_path, capsys):
    vary = "aero.Cn_r=uniform(-20%,+90%)"
    assert main(["uncertainty", "navion", "--condition", "nominal-ND", "--vary", vary, "--samples", "64",
                 "--seed", "3", "--json", str(tmp_path / "u.json"), "--quiet"]) == 0
    u = workbench.uncertainty("navion", "nominal-ND", vary, samples=64, seed=3)
    assert u.to_json() == (tmp_path / "u.json").read_text(encoding="utf-8")
    assert len(u.table()) == 64 and "aero.Cn_r [dimensionless]" in u.table().columns


def test_audit_is_the_cli_document(checked, tmp_path, capsys):
    base = workbench.write_results([checked["navion"]], tmp_path / "baseline.json")  # a list, as audit reads
    out = tmp_path / "cli.json"
    assert main(["audit", "navion", "--baseline", base, "--json", str(out), "--junit", str(tmp_path / "a.xml")]) == 0
    a = workbench.audit("navion", base)
    assert a.to_json() == out.read_text(encoding="utf-8")
    assert a.junit_xml() == (tmp_path / "a.xml").read_text(encoding="utf-8")
    assert a.exit_code == 0 and a.document["summary"]["classes"]["unchanged"] == a.document["summary"]["findings"]
    assert [r.to_json() for r in a.results] == [checked["navion"].to_json()]
    # results in memory are the same baseline as the file of them, but for its name
    mem = workbench.audit("navion", checked["navion"]).to_dict()
    assert mem["audit"]["baseline"]["given"] == "results in memory"
    del mem["audit"]["baseline"]
    filed = a.to_dict()
    del filed["audit"]["baseline"]
    assert mem == filed


def test_audit_catches_a_regression_against_results_in_memory(checked, tmp_path):
    """An edited copy (weaker yaw damping) audited against the embedded file's results."""
    text = (DB / "navion.yaml").read_text(encoding="utf-8").replace("Cn_r: -0.125", "Cn_r: -0.02")
    path = tmp_path / "navion.yaml"
    path.write_text(text, encoding="utf-8")
    with pytest.warns(UserWarning, match="embedded aircraft"):
        a = workbench.audit(path, checked["navion"])
    assert a.exit_code == 1
    worse = {r["requirement"] for r in a.document["findings"] if r["class"] == "regressed"}
    assert "MIL-F-8785C 3.3.1.1" in worse  # the Dutch roll damping


def test_report_is_the_cli_report(checked, tmp_path, monkeypatch, capsys):
    monkeypatch.setenv("SOURCE_DATE_EPOCH", "1700000000")
    monkeypatch.chdir(tmp_path)
    assert main(["report", "navion", "--out", "cli", "--format", "html", "--quiet"]) == 0
    ticks: list[tuple[str | None, int]] = []
    made = workbench.report("navion", "api", progress=lambda a, n: ticks.append((a, n)))
    assert ticks == [(None, 1), ("navion", 1)]
    assert made.index is None and made.pdf_errors == []
    assert made.files[0].html.resolve() == tmp_path / "api" / "navion.html"
    assert made.files[0].html.read_bytes() == (tmp_path / "cli" / "navion.html").read_bytes()
    assert made.results[0].to_json() == checked["navion"].to_json()


def test_bad_input_raises_input_error_naming_the_file(tmp_path):
    missing = tmp_path / "no-such-plane.yaml"
    with pytest.raises(InputError, match="no-such-plane.yaml"):
        workbench.load_aircraft(missing)
    with pytest.raises(InputError, match="no-such-plane.yaml"):
        workbench.check(str(missing))
    bad = tmp_path / "typo.yaml"
    bad.write_text((DB / "navion.yaml").read_text(encoding="utf-8").replace("  cbar: 5.7 ft", "  cbarr: 5.7 ft"))
    with pytest.raises(InputError, match=r"typo\.yaml.*cbarr"):
        workbench.load_aircraft(bad)
    with pytest.raises(InputError, match="did you mean 'navion'"):
        workbench.load_aircraft("navio")
    with pytest.raises(InputError, match="no condition|condition"):
        workbench.sweep("navion", "no-such-condition", "speed=120ft/s:260ft/s:3")
    with pytest.raises(InputError, match="speed=fast"):  # a bad grid is bad input too
        workbench.sweep("navion", "nominal-ND", "speed=fast")
    with pytest.raises(InputError, match="formats"):
        workbench.report("navion", tmp_path / "out", formats=("docx",))
    assert not (tmp_path / "out").exists()  # nothing written


def test_the_package_exports_the_api_lazily():
    code = (
        "import sys, workbench; assert 'numpy' not in sys.modules and 'workbench.api' not in sys.modules; "
        "import workbench.api as api; assert sorted(workbench.__all__) == sorted(api.__all__); "
        "assert all(getattr(getattr(workbench, n), '__wrapped__', getattr(workbench, n)) is getattr(api, n) "
        "for n in api.__all__); print('ok')"
    )
    out = subprocess.run([sys.executable, "-c", code], capture_output=True, text=True, timeout=SUBPROCESS_LIMIT)
    assert out.stdout.strip() == "ok", out.stderr
    with pytest.raises(AttributeError):
        _ = workbench.no_such_name  # type: ignore[attr-defined]


def test_api_functions_named_like_packages_leave_the_packages_importable():
    """workbench.sweep is the API function; the package workbench.sweep stays importable and
    its modules reachable through it (imports, monkeypatching by attribute)."""
    import inspect

    import workbench.sweep.run as run
    from workbench.sweep import grid

    assert callable(workbench.sweep) and workbench.sweep.__name__ == "sweep"
    assert "vary" in inspect.signature(workbench.sweep).parameters
    assert workbench.sweep.run is run and workbench.sweep.grid is grid
    assert sys.modules["workbench.sweep"].run is run
    for name in ("uncertainty", "report", "audit"):
        assert callable(getattr(workbench, name)) and getattr(workbench, name).__doc__ == getattr(
            sys.modules["workbench.api"], name).__doc__


def test_api_names_are_documented():
    import workbench.api as api

    for name in api.__all__:
        obj = getattr(api, name)
        assert (obj.__doc__ or "").strip(), name
    assert json.loads(json.dumps(workbench.embedded_aircraft())) == sorted(p.stem for p in DB.glob("*.yaml"))
