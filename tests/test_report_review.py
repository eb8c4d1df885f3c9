"""The compliance report as a design review reads it (issue 14): provenance and units on
every finding, twins merged, verdict and deficiencies, the matrix of what was graded,
document control, the input appendix, charts coloured by the Level of their own value,
and the command-line behaviour (--strict, list width)."""

from __future__ import annotations

import copy
import json
import math
from pathlib import Path

import pytest
from matplotlib.patches import Rectangle

from workbench.aircraft.loader import load_aircraft
from workbench.catalogue.grading import matching_case
from workbench.catalogue.records import load_catalogue
from workbench.cli import main
from workbench.report import charts
from workbench.report.compliance import (
    _context,
    _limits_text,
    build_view,
    merge_twins,
    render_handout,
    render_html,
    summary_line,
)
from workbench.report.inputs import input_tables
from workbench.report.typeset import num_text, quantity_text, unit_text
from workbench.results.document import results_document

ROOT = Path(__file__).resolve().parents[1]
DB = ROOT / "aircraft_db"


@pytest.fixture(scope="module")
def cat():
    return load_catalogue()


@pytest.fixture(scope="module")
def nt33(cat):
    ac = load_aircraft(DB / "nt-33a.yaml")
    return ac, results_document(ac, catalogue=cat)


# ------------------------------------------------------------------- typesetting


@pytest.mark.parametrize(
    ("unit", "shown"),
    [
        ("1/s^2", "s⁻²"),
        ("1/s**2", "s⁻²"),
        ("slug/ft^3", "slug/ft³"),
        ("slug*ft^2", "slug·ft²"),
        ("dimensionless", "–"),
        (None, "–"),
        ("1/(ft*s)", "ft⁻¹·s⁻¹"),
        ("lbf/ft^2", "lbf/ft²"),
        ("rad/s", "rad/s"),
        ("lbf/(rad/s)", "lbf/(rad/s)"),  # not recognised: unchanged, not guessed
    ],
)
def test_units_are_typeset(unit, shown):
    assert unit_text(unit) == shown


def test_numbers_are_formatted_for_reading():
    assert quantity_text(564032.0, "lbf") == "564,032 lbf"
    assert num_text(0.000117) == "0.000117"
    assert num_text(1.2345e-7) == "1.234×10⁻⁷" or num_text(1.2345e-7) == "1.235×10⁻⁷"
    assert num_text(math.inf) == "∞" and num_text("inf") == "∞" and num_text("-inf") == "-∞"
    assert quantity_text(0.5867, "dimensionless") == "0.5867"


# ------------------------------------------------------------------ limits, provenance


def _finding(doc, cid, rid):
    cond = next(c for c in doc["conditions"] if c["id"] == cid)
    return cond, next(f for f in cond["findings"] if f["requirement"] == rid)


def test_every_limit_carries_its_unit(nt33):
    _ac, doc = nt33
    _c, f = _finding(doc, "FC1", "MIL-F-8785C 3.3.1.2")  # roll-mode time constant, seconds
    text = _limits_text(f)
    assert "L1: ≤ 1 s" in text and "L2: ≤ 1.4 s" in text
    _c, f = _finding(doc, "FC1", "MIL-F-8785C 3.3.1.1")  # Table VI: "shall exceed" (strict)
    assert "ω_n > 1 rad/s" in _limits_text(f)
    _c, f = _finding(doc, "FC1", "MIL-F-8785C 3.2.1.1")  # min: inf -> says what infinity means
    assert "≥ ∞" not in _limits_text(f) and "no aperiodic divergence" in _limits_text(f)


def test_each_finding_row_names_table_figure_page_and_verification(nt33, cat):
    ac, doc = nt33
    html = render_html(build_view(doc, cat, with_charts=False, inputs=input_tables(ac)))
    row = html[html.index('data-requirement="MIL-F-8785C 3.3.1.1"', html.index('class="finding"')) :]
    row = row[: row.index("</tr>")]
    assert "table VI, p. 21-22" in row and "✓" in row
    row = html[html.index('data-requirement="MIL-F-8785C 3.2.2.1.1"', html.index('class="finding"')) :]
    assert "figure 1-3, p. 14-16" in row[: row.index("</tr>")]


def test_twins_with_the_same_metric_and_limits_are_one_row_naming_both(nt33):
    _ac, doc = nt33
    cond = next(c for c in doc["conditions"] if c["id"] == "FC1")
    merged = merge_twins(cond["findings"])
    dr = next(f for f in merged if f["requirement"] == "MIL-F-8785C 3.3.1.1")
    assert dr["requirements"] == ["MIL-F-8785C 3.3.1.1", "MIL-STD-1797A 4.6.1.1"]
    # nothing is lost: every finding is a row or named in one
    named = [r for f in merged for r in f["requirements"]]
    assert sorted(named) == sorted(f["requirement"] for f in cond["findings"])


def test_findings_with_different_limits_are_not_merged(nt33):
    _ac, doc = nt33
    cond = copy.deepcopy(next(c for c in doc["conditions"] if c["id"] == "FC1"))
    twin = next(f for f in cond["findings"] if f["requirement"] == "MIL-STD-1797A 4.6.1.1")
    twin["limits"]["1"][0]["min"] = 0.2
    merged = merge_twins(cond["findings"])
    dr = next(f for f in merged if f["requirement"] == "MIL-F-8785C 3.3.1.1")
    assert dr["requirements"] == ["MIL-F-8785C 3.3.1.1"]


# ------------------------------------------------------------ verdict, deficiencies


def test_verdict_per_document_and_deficiencies_with_shortfall(nt33, cat):
    _ac, doc = nt33
    v = build_view(doc, cat, with_charts=False)
    heads = [d["head"] for d in v.verdicts]
    assert heads == ["MIL-F-8785C, Level 1 required in 2 conditions", "MIL-STD-1797A, Level 1 required in 2 conditions"]
    assert all(d["verdict"] == "does not meet" for d in v.verdicts)
    assert "Dutch roll" in v.verdicts[0]["text"] and "FC1 PA" in v.verdicts[0]["text"]
    failing = {(c["id"], f["requirement"]) for c in doc["conditions"] for f in c["findings"] if f["status"] == "fail"}
    listed = {(d["condition"], r) for d in v.deficiencies for r in d["requirements"]}
    assert listed == failing
    d = next(d for d in v.deficiencies if d["requirement"] == "MIL-F-8785C 3.3.1.1" and d["condition"] == "FC1")
    _c, f = _finding(doc, "FC1", "MIL-F-8785C 3.3.1.1")
    zmin = next(c["min"] for c in f["conditions"] if c["metric"] == "dutch_roll.zeta")
    assert d["shortfall"][0]["by"] == num_text(f["value"] - zmin, 3)
    assert "yaw damper" in d["remedy"] and "workbench gain nt-33a" in d["remedy"]


def test_a_loop_with_a_gain_study_is_the_remedy(cat):
    ac = load_aircraft(DB / "boeing-747-yaw-damper.yaml")
    doc = results_document(ac, catalogue=cat)
    cond = doc["conditions"][0]
    lp = next(lp for lp in cond["sas"] if lp["study"])
    rid = lp["study"]["requirement"]
    f = next(f for f in cond["findings"] if f["requirement"] == rid)
    from workbench.report.compliance import _remedy

    text = _remedy(doc, cond, {**f, "requirements": [rid]})
    lo, hi = lp["study"]["ranges"][str(f["required_level"])][0]
    assert lp["name"] in text and num_text(lo) in text and num_text(hi) in text


# ------------------------------------------------------------------------ matrix


def test_matrix_holds_what_was_graded_and_the_rest_is_listed_with_reasons(nt33, cat):
    _ac, doc = nt33
    v = build_view(doc, cat, with_charts=False)
    graded = {f["requirement"] for c in doc["conditions"] for f in c["findings"] if f["status"] in ("pass", "fail")}
    every = {f["requirement"] for c in doc["conditions"] for f in c["findings"]}
    assert [r["id"] for r in v.matrix] == [
        r for r in dict.fromkeys(f["requirement"] for c in doc["conditions"] for f in c["findings"]) if r in graded
    ]
    assert v.collapsed == len(every - graded)
    assert all(r["title"] for r in v.matrix)
    html = render_html(v)
    missing = html[html.index('id="missing"') :]
    for rid in every - graded:
        assert rid in missing
    matrix = html[html.index('id="matrix"') : html.index('class="condition"')]
    assert '<span class="phase">PA</span>' in matrix


# ------------------------------------------------------------------ index, handout


def test_summary_of_an_aircraft_with_nothing_failed_counts_what_was_not_evaluated(nt33, cat):
    _ac, doc = nt33
    doc = copy.deepcopy(doc)
    for c in doc["conditions"]:
        for f in c["findings"]:
            if f["status"] == "fail":
                f["status"] = "not-evaluated"
                f["reason"] = "test"
    line = summary_line(build_view(doc, cat, with_charts=False))
    ne = sum(1 for c in doc["conditions"] for f in c["findings"] if f["status"] == "not-evaluated")
    assert line["worst"] == f"none failed; {ne} not evaluated"


def test_handout_merges_twins_and_shows_one_chart_per_kind(nt33, cat):
    _ac, doc = nt33
    v = build_view(doc, cat, png=True)
    text = render_handout(v)
    worst = text[text.index("Five worst findings") :]
    assert "MIL-F-8785C 3.3.1.1 = MIL-STD-1797A 4.6.1.1" in worst
    assert text.count("Dutch roll.</b>") <= 1  # figure captions: the Dutch-roll chart once
    assert "Verdict" in text


# ------------------------------------------------------------------------ charts


def _bands(fig, label):
    ax = fig.axes[0]
    return [p for p in ax.patches if isinstance(p, Rectangle) and (p.get_gid() or "").startswith(f"{label}-band-")]


@pytest.mark.parametrize(("t2", "level", "colour"), [(20.0, None, None), (math.inf, 1, 1), (300.0, 2, 2)])
def test_phugoid_bar_under_the_value_has_the_colour_of_its_level(nt33, cat, t2, level, colour):
    """MIL-F-8785C 3.2.1.2 grades Levels 1-2 on the damping and Level 3 on T2 >= 55 s: a
    phugoid doubling in 20 s is worse than Level 3 and its bar must be red, not green."""
    _ac, doc = nt33
    cond = doc["conditions"][0]
    ctx = _context(doc, cond)
    case = matching_case(cat.record("MIL-F-8785C 3.2.1.2"), ctx)
    row = {
        "label": "phugoid T2",
        "case": case,
        "metric": "phugoid.time_to_double",
        "value": t2,
        "x_max": 1000.0,
        "level": level,
    }
    fig = charts.range_chart([row], "t", "time [s]", log=True)
    bands = _bands(fig, "phugoid T2")
    mine = [b for b in bands if "-value-" in b.get_gid()]
    assert len(mine) == 1
    from matplotlib.colors import to_hex

    assert to_hex(mine[0].get_facecolor()) == charts.LEVEL_COLOURS[colour]
    x = min(t2, 1000.0)
    assert mine[0].get_x() <= x <= mine[0].get_x() + mine[0].get_width()
    # below the 55 s boundary nothing earns a Level on the time alone: red, whatever the value
    low = next(b for b in bands if b.get_x() < 1.0)
    if t2 >= 55:
        assert to_hex(low.get_facecolor()) == charts.LEVEL_COLOURS[None]
    import matplotlib.pyplot as plt

    plt.close(fig)


def test_cap_labels_and_note_stay_inside_the_axes_clear_of_the_legend(nt33, cat):
    _ac, doc = nt33
    cond = doc["conditions"][0]
    case = matching_case(cat.record("MIL-F-8785C 3.2.2.1.1"), _context(doc, cond))
    fig = charts.cap_chart(case, [(5.0, 2.0, "FC1")], "t")
    fig.canvas.draw()
    ax = fig.axes[0]
    r = fig.canvas.get_renderer()
    box = ax.get_window_extent(r)
    labels = [t for t in ax.texts if (t.get_gid() or "").startswith("cap-label=")]
    assert labels
    for t in labels:
        e = t.get_window_extent(r)
        assert box.x0 - 1 <= e.x0 and e.x1 <= box.x1 + 1 and e.y1 <= box.y1 + 1, t.get_text()
    note = next(t for t in ax.texts if t.get_gid() == "cap-note").get_window_extent(r)
    legend = ax.get_legend().get_window_extent(r)
    assert not note.overlaps(legend)
    import matplotlib.pyplot as plt

    plt.close(fig)


# ------------------------------------------------------------- input appendix


def test_input_appendix_lists_every_derivative_with_unit_and_marks_estimates(cat):
    ac = load_aircraft(DB / "boeing-747-100.yaml")
    tables = input_tables(ac)
    fc1 = tables["FC1"]
    given = next(t for t in fc1 if t["title"].startswith("Derivatives as given"))
    cells = [c for row in given["rows"] for c in row]
    for key, value in ac.conditions[0].dimensional.items():
        if isinstance(value, float):
            assert key in cells
    assert "M_de" in cells and cells[cells.index("M_de") + 2] == "s⁻²"
    assert any(t["title"].startswith("As used: longitudinal") for t in fc1)
    controls = next(t for t in fc1 if t["title"].startswith("Controls"))
    est = [r for r in controls["rows"] if "◆" in r[0]]
    assert any("rudder" in r[0] for r in est) and all(r[3].startswith("estimated") for r in est)
    inertia = next(t for t in fc1 if t["title"].startswith("Inertias"))
    assert "body axes" in inertia["title"] and inertia["rows"][0][1] == "14,200,000"


# ------------------------------------------------------------- document control, CLI


def test_title_page_from_config_and_options(tmp_path):
    cfg = tmp_path / "report.yaml"
    cfg.write_text(
        "number: FQ-{aircraft}-7\nrevision: B\nprepared: A. Engineer\n"
        "revisions:\n  - {revision: A, date: 2026-01-01, description: first issue}\n"
    )
    assert (
        main(
            [
                "report",
                "navion",
                "--out",
                str(tmp_path),
                "--format",
                "html",
                "-q",
                "--config",
                str(cfg),
                "--checked",
                "B. Checker",
            ]
        )
        == 0
    )
    html = (tmp_path / "navion.html").read_text()
    assert "FQ-navion-7" in html and "A. Engineer" in html and "B. Checker" in html and "first issue" in html


def test_bad_report_config_is_one_line_and_exit_2(tmp_path, capsys):
    cfg = tmp_path / "report.yaml"
    cfg.write_text("numbr: 1\n")
    rc = main(["report", "navion", "--out", str(tmp_path / "out"), "--format", "html", "-q", "--config", str(cfg)])
    err = capsys.readouterr().err
    assert rc == 2 and "numbr" in err and "report.yaml" in err and "Traceback" not in err
    assert not (tmp_path / "out").exists()


def test_revision_history_lists_changes_against_a_baseline(tmp_path, cat):
    doc = results_document(load_aircraft(DB / "navion.yaml"), catalogue=cat)
    cond = doc["conditions"][0]
    f = next(f for f in cond["findings"] if f["status"] == "pass")
    f["status"], f["level"] = "fail", None  # the baseline had it failing: today it improved
    base = tmp_path / "base.json"
    base.write_text(json.dumps(doc))
    assert (
        main(
            [
                "report",
                "navion",
                "--out",
                str(tmp_path),
                "--format",
                "html",
                "-q",
                "--revision",
                "C",
                "--baseline",
                str(base),
            ]
        )
        == 0
    )
    html = (tmp_path / "navion.html").read_text()
    history = html[html.index("Revision history") : html.index('id="summary"')]
    assert f"{cond['id']} {f['requirement']}: improved" in history


def test_check_strict_exits_1_when_a_finding_fails(tmp_path, capsys):
    out = tmp_path / "r.json"
    assert main(["check", "nt-33a", "--json", str(out)]) == 0
    assert main(["check", "nt-33a", "--json", str(out), "--strict"]) == 1
    assert "below the required Level" in capsys.readouterr().err


def test_list_fits_100_columns(capsys):
    assert main(["list"]) == 0
    lines = capsys.readouterr().out.splitlines()
    assert lines and max(len(line) for line in lines) <= 100
    assert any("boeing-747-100" in line for line in lines)


def test_no_failure_with_findings_not_evaluated_is_not_a_plain_meets(nt33, cat):
    _ac, doc = nt33
    doc = copy.deepcopy(doc)
    for c in doc["conditions"]:
        for f in c["findings"]:
            if f["status"] == "fail":
                f["status"], f["level"] = "pass", 1
    verdicts = {d["document"]: d["verdict"] for d in build_view(doc, cat, with_charts=False).verdicts}
    assert verdicts["MIL-F-8785C"] == "meets where graded"  # 68 of its findings are not evaluated
