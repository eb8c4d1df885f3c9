"""Hostile loops and interrupted reports (issue 13): a loop the step response or the gain
study cannot handle is refused at load or left not evaluated with the reason, never a
traceback; a `$` in a label is a dollar; Ctrl-C during `report --all` stops the workers and
leaves, per aircraft, its complete report or none of it."""

from __future__ import annotations

import json
import os
import signal
import subprocess
import sys
import time
from pathlib import Path

import pytest
from conftest import DB, ROOT

from workbench.aircraft.loader import load_aircraft
from workbench.cli import main
from workbench.dynamics.sas import MAX_GAIN, Loop
from workbench.dynamics.step import step_summary
from workbench.modes.analysis import analyse_condition

YAW_DAMPER = DB / "boeing-747-yaw-damper.yaml"


def _variant(tmp_path: Path, old: str, new: str) -> Path:
    """The 747 yaw-damper file with one text replaced, under its own name in a folder of its own."""
    text = YAW_DAMPER.read_text()
    assert old in text
    path = tmp_path / "v" / YAW_DAMPER.name
    path.parent.mkdir(exist_ok=True)
    path.write_text(text.replace(old, new, 1))
    return path


def _one_line(err: str) -> str:
    assert err.startswith("error: ") and err.count("\n") == 1 and "Traceback" not in err, err
    return err


@pytest.mark.parametrize(
    ("old", "new", "message"),
    [
        ("actuator: 10 1/s", "actuator: 1e-9 1/s", "actuator: 1e-09 1/s is a time constant of 1e+09 s"),
        ("washout: 3 s", "washout: 1e6 s", "washout: 1e+06 s is longer than 1000 s"),
        ("gain: 1.5 ", "gain: 1e6 ", f"gain: 1e+06 rad/(rad/s) is beyond ±{MAX_GAIN:g} rad/(rad/s)"),
    ],
)
def test_extreme_loops_are_refused_naming_file_and_key(tmp_path, capsys, old, new, message):
    path = _variant(tmp_path, old, new)
    out = tmp_path / "out.json"
    assert main(["check", str(path), "--json", str(out)]) == 2
    err = _one_line(capsys.readouterr().err)
    assert err.startswith(f"error: {path} (line ") and "key 'sas.0'" in err and message in err, err
    assert not out.exists()


def test_loop_bounds_are_inclusive_of_real_loops():
    assert Loop(name="x", input="q", surface="elevator", gain=MAX_GAIN).gain == MAX_GAIN
    with pytest.raises(ValueError, match="beyond"):
        Loop(name="x", input="q", surface="elevator", gain=-1.01 * MAX_GAIN)
    assert Loop(name="x", input="r", surface="rudder", gain=1.0, washout="1000 s", actuator="0.001 1/s").washout == 1000


def test_a_step_with_nothing_to_rise_to_is_not_evaluated():
    ac = load_aircraft(YAW_DAMPER)
    fc = ac.conditions[0]
    model = analyse_condition(ac, fc).bare_models["lateral"]
    st = step_summary(model, [fc.sas[0].model_copy(update={"gain": 0.0})], 0)
    assert st["evaluated"] is False and "steady-state response to the reference is zero" in st["note"]


def test_a_loop_at_gain_zero_is_checked_and_its_study_explained(tmp_path, capsys):
    path = _variant(tmp_path, "gain: 1.5 ", "gain: 0 ")
    out = tmp_path / "out.json"
    assert main(["check", str(path), "--json", str(out)]) == 0
    loops = [lp for c in json.loads(out.read_text())["conditions"] for lp in c.get("sas", [])]
    assert loops and all(lp["study"] is None and "--range LO:HI" in lp["study_note"] for lp in loops)
    capsys.readouterr()
    args = ["gain", str(path), "-c", "cruise-40kft", "--loop", "yaw damper", "-r", "MIL-F-8785C 3.3.1.1"]
    assert main(args) == 2
    err = _one_line(capsys.readouterr().err)
    assert err.startswith(f"error: {path}: condition 'cruise-40kft': key 'sas': loop 'yaw damper'"), err
    assert "give `workbench gain ... --range LO:HI`" in err


def test_a_dollar_in_a_loop_name_is_plain_text(tmp_path, capsys):
    path = _variant(tmp_path, "name: yaw damper", "name: yaw $\\damper$ 2")
    out = tmp_path / "reports"
    assert main(["report", str(path), "--out", str(out), "--format", "html", "--quiet"]) == 0, capsys.readouterr()
    html = (out / "boeing-747-yaw-damper.html").read_text()
    assert "yaw $\\damper$ 2" in html  # drawn in the charts as typed, not as TeX


# ----------------------------------------------------------- Ctrl-C in report --all


def test_ctrl_c_during_report_all_leaves_complete_reports_or_none(tmp_path):
    out = tmp_path / "reports"
    proc = subprocess.Popen(
        [sys.executable, "-m", "workbench", "report", "--all", "--out", str(out), "--quiet"],
        stdout=subprocess.PIPE,
        stderr=subprocess.PIPE,
        text=True,
        env={**os.environ, "PYTHONPATH": str(ROOT)},
        cwd=tmp_path,
        # Ctrl-C as a terminal sends it: a SIGINT disposition inherited from the test process
        # (ignored there by something else in the suite) must not decide the outcome
        preexec_fn=lambda: signal.signal(signal.SIGINT, signal.SIG_DFL),
    )
    end = time.monotonic() + 900
    while proc.poll() is None and not list(out.glob("*.pdf")) and time.monotonic() < end:
        time.sleep(0.2)  # interrupt once the first report is complete, the others under way
    if proc.poll() is not None:
        pytest.fail(f"report --all ended before it could be interrupted: {proc.communicate()}")
    proc.send_signal(signal.SIGINT)
    try:
        _out, err = proc.communicate(timeout=120)  # generous: the workers are terminated at once
    except subprocess.TimeoutExpired:
        try:  # what the process did with signals, for the failure message
            status = Path(f"/proc/{proc.pid}/status").read_text()
            sig = " ".join(ln for ln in status.splitlines() if ln.startswith(("SigIgn", "SigCgt", "State")))
        except OSError:
            sig = "no /proc status"
        proc.kill()
        _out, err = proc.communicate()
        raise AssertionError(f"report --all kept running after Ctrl-C ({sig}); stderr: {err[-500:]}") from None
    assert proc.returncode == 130, err
    time.sleep(1.0)  # a worker that outlived its parent would still be writing
    names = sorted(p.name for p in out.iterdir())
    assert not [n for n in names if n.startswith(".")], names  # no staging folder or temporary file left
    assert "index.html" not in names
    stems = {n.rsplit(".", 1)[0] for n in names}
    assert stems, names
    for stem in stems:  # each aircraft: both files or neither
        assert {f"{stem}.html", f"{stem}.pdf"} <= set(names), names
    pdf = out / f"{sorted(stems)[0]}.pdf"
    assert pdf.read_bytes().startswith(b"%PDF") and pdf.read_bytes().rstrip().endswith(b"%%EOF")


def test_the_gain_study_bisection_stops_at_its_budget():
    """A locus whose Level changes at every scale (the worst case of a flickering locus) is bisected
    at most MAX_REFINEMENTS times, and the study then says its boundaries are not all bracketed."""
    from workbench.results.gain_study import MAX_REFINEMENTS, _bracketed, _refine

    class Flicker:
        calls = 0

        def level(self, gain: float) -> int:
            self.calls += 1
            return 10 + self.calls  # every bisection point differs from both ends: both halves go on

    grader, levels, budget = Flicker(), {1.0: 1, 1e6: 2}, [MAX_REFINEMENTS]
    _refine(grader, 1.0, 1, 1e6, 2, levels, budget)  # type: ignore[arg-type]
    assert grader.calls == MAX_REFINEMENTS and budget == [0]
    assert not _bracketed(sorted(levels.items()))
    assert _bracketed([(1.0, 1), (1.0005, 2)]) and not _bracketed([(1.0, 1), (1.01, 2)])
