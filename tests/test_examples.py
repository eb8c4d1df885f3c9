"""The worked examples (examples/*.py, executed by the documentation build) run as written,
write only into the folder they are given, and use only the documented API."""

from __future__ import annotations

import ast
import json
import os
import subprocess
import sys
import xml.etree.ElementTree as ET

import pytest
from conftest import ROOT, SUBPROCESS_LIMIT

import workbench

EXAMPLES = ROOT / "examples"


def _run(script: str, *args: str, cwd) -> subprocess.CompletedProcess[str]:
    env = {**os.environ, "PYTHONPATH": str(ROOT)}
    return subprocess.run([sys.executable, str(EXAMPLES / script), *args], cwd=cwd, env=env, capture_output=True,
                          text=True, timeout=SUBPROCESS_LIMIT)


@pytest.mark.parametrize("script", ["own_aircraft.py", "nightly_audit.py"])
def test_examples_use_only_the_documented_api(script):
    tree = ast.parse((EXAMPLES / script).read_text(encoding="utf-8"))
    used = {n.attr for n in ast.walk(tree) if isinstance(n, ast.Attribute) and isinstance(n.value, ast.Name)
            and n.value.id == "workbench"}
    imports = {n.module for n in ast.walk(tree) if isinstance(n, ast.ImportFrom)} - {"__future__"}
    assert used and used <= set(workbench.__all__)
    assert not any(m and m.startswith("workbench") for m in imports)


def test_own_aircraft_from_scratch_to_report(tmp_path):
    r = _run("own_aircraft.py", "--out", "out", "--points", "3", cwd=tmp_path)
    assert r.returncode == 0, r.stderr
    out = tmp_path / "out"
    assert sorted(p.name for p in tmp_path.iterdir()) == ["out"]  # nothing written beside it
    names = {p.name for p in out.iterdir()}
    assert {"my-trainer.yaml", "my-trainer.json", "my-trainer-sweep.json", "my-trainer-cruise-sweep.html",
            "my-trainer.html"} <= names
    doc = json.loads((out / "my-trainer.json").read_text(encoding="utf-8"))
    assert doc["aircraft"] == "my-trainer" and [c["id"] for c in doc["conditions"]] == ["cruise", "approach"]
    graded = sum(1 for c in doc["conditions"] for f in c["findings"] if f["status"] in ("pass", "fail"))
    assert f"{graded} graded findings" in r.stdout and "short_period" in r.stdout
    assert json.loads((out / "my-trainer-sweep.json").read_text(encoding="utf-8"))["points"] == 3
    assert "my-trainer" in (out / "my-trainer.html").read_text(encoding="utf-8")


def test_nightly_audit_against_its_own_baseline(tmp_path):
    r = _run("nightly_audit.py", "--out", "out", "--aircraft", "navion", "cessna-310", cwd=tmp_path)
    assert r.returncode == 0, r.stderr
    out = tmp_path / "out"
    assert sorted(p.name for p in out.iterdir()) == ["audit.html", "audit.json", "audit.xml", "baseline.json"]
    baseline = json.loads((out / "baseline.json").read_text(encoding="utf-8"))
    assert [d["aircraft"] for d in baseline] == ["navion", "cessna-310"]
    audit = json.loads((out / "audit.json").read_text(encoding="utf-8"))
    summary = audit["summary"]
    total = sum(len(c["findings"]) for d in baseline for c in d["conditions"])
    assert summary["findings"] == summary["classes"]["unchanged"] == total and summary["exit_code"] == 0
    assert ET.parse(out / "audit.xml").getroot().tag in ("testsuites", "testsuite")
    assert "nothing got worse" in r.stdout
