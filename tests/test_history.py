"""The results history: recording, picking a baseline (last, run id, date), concurrent
writers, a writer killed mid-write, and files that are not (or not this version's) history."""

from __future__ import annotations

import copy
import json
import os
import sqlite3
import subprocess
import sys
import time
from pathlib import Path

import pytest
from conftest import DB, ROOT, SUBPROCESS_LIMIT

from workbench.aircraft.loader import load_aircraft
from workbench.audit.history import APPLICATION_ID, FORMAT_VERSION, list_runs, record_run, select
from workbench.cli import main
from workbench.errors import WorkbenchError
from workbench.results.document import dumps, results_document

DUTCH_ROLL = "MIL-F-8785C 3.3.1.1"


@pytest.fixture(scope="module")
def doc() -> dict:
    return results_document(load_aircraft(DB / "nt-33a.yaml"))


def _env(**extra: str) -> dict[str, str]:
    return {**os.environ, "PYTHONPATH": str(ROOT), **extra}


def _check_record(history: Path, **env: str) -> subprocess.Popen:
    return subprocess.Popen(
        [
            sys.executable,
            "-m",
            "workbench",
            "check",
            "nt-33a",
            "--record",
            "--history",
            str(history),
            "--json",
            str(history.parent / f"out-{time.monotonic_ns()}.json"),
        ],
        stdout=subprocess.PIPE,
        stderr=subprocess.PIPE,
        text=True,
        env=_env(**env),
        cwd=history.parent,
    )


def _wait_for(path: Path, proc: subprocess.Popen, seconds: float = SUBPROCESS_LIMIT) -> None:
    end = time.monotonic() + seconds
    while not path.exists():
        if proc.poll() is not None:
            raise AssertionError(f"writer ended before the pause: {proc.communicate()}")
        if time.monotonic() > end:
            proc.kill()
            raise AssertionError("writer never reached its transaction")
        time.sleep(0.05)


def _integrity(path: Path) -> str:
    with sqlite3.connect(path) as conn:
        return conn.execute("PRAGMA integrity_check").fetchone()[0]


def _edited(doc: dict, level: int) -> dict:
    """The NT-33A results with the FC1 Dutch-roll finding at ``level``."""
    d = copy.deepcopy(doc)
    c = next(c for c in d["conditions"] if c["id"] == "FC1")
    f = next(f for f in c["findings"] if f["requirement"] == DUTCH_ROLL)
    f.update(level=level, status="pass" if level == 1 else "fail")
    return d


# ----------------------------------------------------------------- recording


def test_check_record_and_history_listing(tmp_path, capsys):
    h = tmp_path / "h.sqlite"
    assert main(["check", "nt-33a", "--record", "--history", str(h), "--json", str(tmp_path / "a.json")]) == 0
    assert f"recorded run 1 in {h}" in capsys.readouterr().out
    assert main(["check", "nt-33a", "--record", "--history", str(h)]) == 0  # JSON on stdout, the note on stderr
    out, err = capsys.readouterr()
    assert json.loads(out)["aircraft"] == "nt-33a" and f"recorded run 2 in {h}" in err
    runs = list_runs(h)
    assert [r.id for r in runs] == [1, 2] and [r.command for r in runs] == ["check", "check"]
    entry = runs[0].entries[0]
    assert (
        entry.aircraft == "nt-33a"
        and entry.input_sha256 == json.loads((tmp_path / "a.json").read_text())["input_sha256"]
    )
    assert set(entry.catalogue) == {"MIL-F-8785C", "MIL-STD-1797A"} and entry.counts["pass"] == 32
    with sqlite3.connect(h) as conn:  # the same document is stored once
        assert conn.execute("SELECT count(*) FROM documents").fetchone()[0] == 1
        assert conn.execute("PRAGMA user_version").fetchone()[0] == FORMAT_VERSION
    assert main(["history", "--history", str(h)]) == 0
    listing = capsys.readouterr().out
    assert "2 runs in" in listing and "nt-33a" in listing and entry.input_sha256[:12] in listing


def test_default_location_and_environment_variable(tmp_path, monkeypatch, capsys):
    monkeypatch.chdir(tmp_path)
    monkeypatch.delenv("WORKBENCH_HISTORY", raising=False)
    assert main(["check", "x-15", "--record", "--json", "x.json"]) == 0
    assert (tmp_path / ".workbench" / "history.sqlite").is_file()
    elsewhere = tmp_path / "nightly" / "h.sqlite"
    monkeypatch.setenv("WORKBENCH_HISTORY", str(elsewhere))
    assert main(["check", "x-15", "--record", "--json", "x.json"]) == 0
    assert [r.id for r in list_runs(elsewhere)] == [1]
    assert main(["history"]) == 0 and str(elsewhere) in capsys.readouterr().out


def test_audit_against_last_run_id_and_date(tmp_path, doc, capsys):
    h = tmp_path / "h.sqlite"
    record_run(h, [_edited(doc, 1)], "check", recorded_at="2026-01-10T23:30:00Z")  # run 1: Dutch roll Level 1
    record_run(h, [doc], "check", recorded_at="2026-01-12T02:00:00Z")  # run 2: as today (Level 2)
    navion = results_document(load_aircraft(DB / "navion.yaml"))
    record_run(h, [navion], "check", recorded_at="2026-01-13T02:00:00Z")  # run 3: another aircraft only

    def audit(key: str) -> tuple[int, dict]:
        out = tmp_path / f"audit-{key}.json"
        code = main(["audit", "nt-33a", "--baseline", key, "--history", str(h), "--json", str(out)])
        return code, json.loads(out.read_text())

    for key, run, code in (
        ("last", 2, 0),
        ("2", 2, 0),
        ("1", 1, 1),
        ("2026-01-10", 1, 1),
        ("2026-01-11", 1, 1),
        ("2026-01-12", 2, 0),
        ("2030-01-01", 2, 0),
    ):
        got, a = audit(key)
        assert (got, a["inputs"][0]["baseline_run"]["run"]) == (code, run), key
    # a date picks the last run recorded on or before that day (UTC)
    picked, how = select(h, "2026-01-11", ["nt-33a", "navion"])
    assert {k: r.id for k, (r, _d) in picked.items()} == {"nt-33a": 1} and "on or before 2026-01-11" in how
    assert main(["audit", "nt-33a", "--baseline", "2026-01-09", "--history", str(h)]) == 2
    assert "none of the audited aircraft" in capsys.readouterr().err
    assert main(["audit", "nt-33a", "--baseline", "7", "--history", str(h)]) == 2
    assert "no run 7 in the results history (runs 1–3)" in capsys.readouterr().err
    assert main(["audit", "nt-33a", "--baseline", "2026-02-30", "--history", str(h)]) == 2
    assert "not a calendar date" in capsys.readouterr().err


def test_audit_record_makes_the_next_baseline(tmp_path, doc, capsys):
    h = tmp_path / "h.sqlite"
    record_run(h, [_edited(doc, 1)], "check")
    args = ["audit", "nt-33a", "--baseline", "last", "--history", str(h), "--record"]
    assert main(args) == 1  # against the edited run
    assert "recorded run 2" in capsys.readouterr().out
    assert main(args) == 0  # against what the first audit recorded
    assert [r.command for r in list_runs(h)] == ["check", "audit", "audit"]


def test_no_history_yet(tmp_path, capsys):
    h = tmp_path / "none.sqlite"
    assert main(["audit", "nt-33a", "--baseline", "last", "--history", str(h)]) == 2
    assert "no results history here" in capsys.readouterr().err and not h.exists()
    assert main(["history", "--history", str(h)]) == 0
    assert "no results history at" in capsys.readouterr().out and not h.exists()


# -------------------------------------------------------------- concurrency


def test_second_writer_waits_for_the_first(tmp_path, doc):
    h = tmp_path / "h.sqlite"
    # the history exists, so both writers take its write lock (BEGIN IMMEDIATE); a history that
    # does not exist yet is made in a side file and renamed, which holds no lock on the path
    # (test_two_writers_create_a_new_history_at_once covers that race)
    record_run(h, [doc], "check")
    marker = tmp_path / "in-transaction"
    first = _check_record(h, WORKBENCH_TEST_HISTORY_PAUSE=str(marker), WORKBENCH_TEST_HISTORY_PAUSE_SECONDS="3")
    _wait_for(marker, first)
    second = _check_record(h)  # starts while the first holds the write lock
    out1, err1 = first.communicate(timeout=SUBPROCESS_LIMIT)
    out2, err2 = second.communicate(timeout=SUBPROCESS_LIMIT)
    assert first.returncode == 0 and second.returncode == 0, (err1, err2)
    assert "recorded run 2" in out1 and "recorded run 3" in out2
    assert [r.id for r in list_runs(h)] == [1, 2, 3] and _integrity(h) == "ok"


def test_two_writers_create_a_new_history_at_once(tmp_path, doc):
    h = tmp_path / "fresh" / "h.sqlite"
    src = tmp_path / "doc.json"
    src.write_text(json.dumps(doc))
    code = (
        "import json, sys; from pathlib import Path; from workbench.audit.history import record_run; "
        "print(record_run(Path(sys.argv[1]), [json.loads(Path(sys.argv[2]).read_text())], 'test'))"
    )
    procs = [
        subprocess.Popen(
            [sys.executable, "-c", code, str(h), str(src)],
            stdout=subprocess.PIPE,
            stderr=subprocess.PIPE,
            text=True,
            env=_env(),
        )
        for _ in range(2)
    ]
    outs = [p.communicate(timeout=SUBPROCESS_LIMIT) for p in procs]
    assert [p.returncode for p in procs] == [0, 0], outs
    assert sorted(int(o.strip()) for o, _e in outs) == [1, 2]
    assert len(list_runs(h)) == 2 and _integrity(h) == "ok"


def test_killed_writer_leaves_the_history_intact(tmp_path, doc, capsys):
    h = tmp_path / "h.sqlite"
    record_run(h, [doc], "check")
    before = list_runs(h)
    marker = tmp_path / "in-transaction"
    victim = _check_record(h, WORKBENCH_TEST_HISTORY_PAUSE=str(marker), WORKBENCH_TEST_HISTORY_PAUSE_SECONDS="120")
    _wait_for(marker, victim)  # its run and results rows are inserted, not committed
    victim.kill()
    victim.wait(timeout=SUBPROCESS_LIMIT)
    assert list_runs(h) == before and _integrity(h) == "ok"
    assert main(["audit", "nt-33a", "--baseline", "last", "--history", str(h)]) == 0
    assert record_run(h, [doc], "check") == 2  # the killed run's id was never committed
    assert [r.id for r in list_runs(h)] == [1, 2]
    capsys.readouterr()


# ----------------------------------------------------- foreign and old files


def _handmade(path: Path, app: int, version: int, schema: str) -> Path:
    with sqlite3.connect(path) as conn:
        conn.executescript(schema)
        conn.execute(f"PRAGMA application_id = {app}")
        conn.execute(f"PRAGMA user_version = {version}")
    return path


def _text(path: Path, text: str) -> Path:
    path.write_text(text)
    return path


OLD_FORMAT = "CREATE TABLE runs (id INTEGER PRIMARY KEY, time TEXT, results TEXT); INSERT INTO runs VALUES (1, '2025-06-01', '{}');"
NEWER = "CREATE TABLE meta (key TEXT PRIMARY KEY, value TEXT); INSERT INTO meta VALUES ('created_by', 'workbench 9.0');"


@pytest.mark.parametrize(
    ("label", "make", "message"),
    [
        (
            "text file",
            lambda p: _text(p, "run,time\n1,2025-06-01\n"),
            "not a workbench results history (not an SQLite database)",
        ),
        (
            "foreign sqlite",
            lambda p: _handmade(p, 0, 0, "CREATE TABLE songs (title TEXT);"),
            "an SQLite database, but not a workbench results history (tables: songs)",
        ),
        (
            "older format",
            lambda p: _handmade(p, APPLICATION_ID, 0, OLD_FORMAT),
            "results history format 0 is older than this workbench reads (format 1)",
        ),
        (
            "newer format",
            lambda p: _handmade(p, APPLICATION_ID, 2, NEWER),
            "results history format 2 (written by workbench 9.0) is newer",
        ),
        (
            "empty file",
            lambda p: _text(p, ""),
            "an empty file (0 bytes), not a workbench results history; remove it to start a new history",
        ),
        (
            "damaged",
            lambda p: _handmade(p, APPLICATION_ID, 1, "CREATE TABLE runs (id INTEGER);"),
            "damaged results history: missing tables documents, meta, results",
        ),
    ],
)
def test_unusable_history_is_rejected_and_left_alone(tmp_path, capsys, label, make, message):
    h = make(tmp_path / "h.sqlite")
    original = h.read_bytes()
    out = tmp_path / "out.json"
    for args in (
        ["history", "--history", str(h)],
        ["audit", "nt-33a", "--baseline", "last", "--history", str(h), "--json", str(out)],
        ["check", "nt-33a", "--record", "--history", str(h), "--json", str(out)],
    ):
        assert main(args) == 2, args
        err = capsys.readouterr().err
        assert err.startswith(f"error: {h}: {message}") and err.count("\n") == 1, err
    assert h.read_bytes() == original and not out.exists()


def test_tampered_document_is_not_read(tmp_path, doc, capsys):
    h = tmp_path / "h.sqlite"
    record_run(h, [doc], "check")
    import zlib

    with sqlite3.connect(h) as conn:
        body = zlib.decompress(conn.execute("SELECT body FROM documents").fetchone()[0])
        conn.execute("UPDATE documents SET body = ?", (zlib.compress(body.replace(b'"level": 2', b'"level": 1', 1)),))
    assert main(["audit", "nt-33a", "--baseline", "last", "--history", str(h)]) == 2
    assert "does not match its sha256" in capsys.readouterr().err


# ------------------------------------------------------ damaged histories


def _one_line_error(capsys) -> str:
    err = capsys.readouterr().err
    assert err.startswith("error: ") and err.count("\n") == 1 and "Traceback" not in err, err
    return err


def test_counts_that_are_not_json_are_refused(tmp_path, doc, capsys):
    h = tmp_path / "h.sqlite"
    record_run(h, [doc], "check")
    with sqlite3.connect(h) as conn:
        conn.execute("UPDATE results SET counts = '{\"pass\": 3,'")
    original = h.read_bytes()
    assert main(["history", "--history", str(h)]) == 2
    assert "run 1, aircraft 'nt-33a': results.counts is not a JSON object" in _one_line_error(capsys)
    with pytest.raises(WorkbenchError, match="results.counts"):
        record_run(h, [doc], "check")
    assert h.read_bytes() == original


def test_an_entry_never_yields_another_aircrafts_document(tmp_path, doc, capsys):
    other = {**copy.deepcopy(doc), "aircraft": "navion"}
    h = tmp_path / "h.sqlite"
    record_run(h, [doc, other], "check")
    with sqlite3.connect(h) as conn:  # navion's entry now points at the NT-33A's document
        sha = conn.execute("SELECT document_sha256 FROM results WHERE aircraft = 'nt-33a'").fetchone()[0]
        conn.execute("UPDATE results SET document_sha256 = ? WHERE aircraft = 'navion'", (sha,))
    original = h.read_bytes()
    with pytest.raises(WorkbenchError, match="entry for 'navion' points at the results of 'nt-33a'"):
        select(h, "last", ["navion"])
    assert select(h, "last", ["nt-33a"])[0]["nt-33a"][1] == json.loads(dumps(doc))  # as stored: the JSON encoding ("inf")
    with pytest.raises(WorkbenchError, match="does not agree with the document"):
        record_run(h, [doc], "check")
    assert h.read_bytes() == original


def test_overwritten_bytes_are_refused_and_the_file_left_alone(tmp_path, doc, capsys):
    h = tmp_path / "h.sqlite"
    record_run(h, [doc], "check")
    data = bytearray(h.read_bytes())
    page = int.from_bytes(data[16:18], "big")
    data[page : page + 8] = b"\xff" * 8  # page 2's b-tree header
    h.write_bytes(bytes(data))
    out = tmp_path / "out.json"
    assert main(["check", "nt-33a", "--record", "--history", str(h), "--json", str(out)]) == 2
    assert "damaged results history" in _one_line_error(capsys)
    assert h.read_bytes() == bytes(data) and not out.exists()


def test_a_failed_first_record_leaves_no_file(tmp_path, doc):
    h = tmp_path / "new" / "h.sqlite"
    bad = {**copy.deepcopy(doc), "name": "NT-33A \ud800"}  # a lone surrogate cannot be stored as UTF-8
    with pytest.raises(WorkbenchError, match="not valid Unicode"):
        record_run(h, [bad], "check")
    assert not h.exists() and (not h.parent.exists() or not any(h.parent.iterdir()))
    assert record_run(h, [doc], "check") == 1 and [p.name for p in h.parent.iterdir()] == ["h.sqlite"]


def test_history_under_a_regular_file(tmp_path, capsys):
    blocker = tmp_path / "blocker"
    blocker.write_text("not a folder")
    out = tmp_path / "out.json"
    h = blocker / "h.sqlite"
    assert main(["check", "nt-33a", "--record", "--history", str(h), "--json", str(out)]) == 2
    assert f"{h}: cannot create the results history: {blocker} is a file, not a folder" in _one_line_error(capsys)
    assert not out.exists() and blocker.read_text() == "not a folder"
