"""The results history: every recorded run's results documents, in one SQLite file.

``workbench check AIRCRAFT --record`` (and ``workbench audit ... --record``) append a *run*:
its time (UTC), the workbench version, the command, and per aircraft the input-file sha256,
the catalogue documents' sha256 and the results document itself. Documents are stored once
per content (keyed by the sha256 of their JSON text, zlib-compressed), so a nightly run on
unchanged data adds a few rows, not a megabyte.

Safety:

- every write is one ``BEGIN IMMEDIATE`` transaction in SQLite's rollback-journal mode, so
  a run that is killed mid-write leaves a hot journal that the next opener rolls back: the
  history holds every committed run and nothing of the killed one;
- two runs at once serialise on the database lock (a busy timeout of :data:`BUSY_TIMEOUT`
  seconds), both runs are kept;
- the file carries an application id and a format version (``PRAGMA application_id``,
  ``PRAGMA user_version``); a file of another program, a newer format or an older one is
  rejected with a message naming the file, never read with the wrong meaning;
- a stored document's sha256 is checked when it is read back.

Default location: ``$WORKBENCH_HISTORY``, else ``.workbench/history.sqlite`` in the working
directory.
"""

from __future__ import annotations

import datetime as _dt
import hashlib
import json
import os
import re
import sqlite3
import tempfile
import time
import zlib
from collections.abc import Iterator, Sequence
from contextlib import contextmanager
from dataclasses import dataclass
from pathlib import Path
from typing import Any

from workbench import __version__
from workbench.errors import InputError, WorkbenchError

__all__ = [
    "APPLICATION_ID",
    "BUSY_TIMEOUT",
    "DEFAULT_PATH",
    "ENV_VAR",
    "FORMAT_VERSION",
    "Entry",
    "Run",
    "check_usable",
    "default_path",
    "is_history_key",
    "list_runs",
    "record_run",
    "select",
]

FORMAT_VERSION = 1
APPLICATION_ID = 0x46515742  # "FQWB": tells a workbench history from any other SQLite file
BUSY_TIMEOUT = 60.0  # s a writer waits for another run's transaction
DEFAULT_PATH = Path(".workbench") / "history.sqlite"
ENV_VAR = "WORKBENCH_HISTORY"
# Test hook: when set to a file name, a writer creates that file inside its transaction and
# then sleeps, so a test can kill it mid-write or start a second writer against the lock.
_PAUSE_VAR = "WORKBENCH_TEST_HISTORY_PAUSE"
_SQLITE_MAGIC = b"SQLite format 3\x00"
# a damaged file can also make the sqlite3 module fail to decode its own message or a text cell
_SQL_ERRORS = (sqlite3.Error, UnicodeDecodeError)
_DATE = re.compile(r"^\d{4}-\d{2}-\d{2}$")

_SCHEMA = """  -- split into statements at each semicolon: comments must hold none
CREATE TABLE meta (key TEXT PRIMARY KEY, value TEXT NOT NULL);
CREATE TABLE runs (
  id INTEGER PRIMARY KEY AUTOINCREMENT,
  recorded_at TEXT NOT NULL,            -- ISO 8601, UTC, e.g. 2026-05-09T02:00:03Z
  workbench_version TEXT NOT NULL,
  command TEXT NOT NULL
);
CREATE TABLE documents (
  sha256 TEXT PRIMARY KEY,              -- of the uncompressed JSON text
  body BLOB NOT NULL                    -- zlib-compressed results document (UTF-8 JSON)
);
CREATE TABLE results (
  run_id INTEGER NOT NULL REFERENCES runs(id),
  aircraft TEXT NOT NULL,
  input_sha256 TEXT NOT NULL,
  catalogue TEXT NOT NULL,              -- JSON object: document -> sha256
  counts TEXT NOT NULL,                 -- JSON object: finding status -> count
  document_sha256 TEXT NOT NULL REFERENCES documents(sha256),
  PRIMARY KEY (run_id, aircraft)
);
CREATE INDEX results_by_aircraft ON results(aircraft, run_id);
"""
_TABLES = {"meta", "runs", "documents", "results"}


@dataclass(frozen=True)
class Entry:
    """One aircraft's results in one run."""

    run_id: int
    aircraft: str
    input_sha256: str
    catalogue: dict[str, str]
    counts: dict[str, int]
    document_sha256: str


@dataclass(frozen=True)
class Run:
    id: int
    recorded_at: str
    workbench_version: str
    command: str
    entries: tuple[Entry, ...]


def default_path() -> Path:
    env = os.environ.get(ENV_VAR)
    return Path(env) if env else DEFAULT_PATH


def is_history_key(text: str) -> bool:
    """``last``, a run id or a date: the baseline names a history entry, not a file."""
    return text == "last" or text.isdigit() or bool(_DATE.match(text))


# ------------------------------------------------------------------ opening


def _reject(path: Path, message: str) -> InputError:
    # SQLite's own reports (quick_check, errors) may span lines: the message is one line
    return InputError(" ".join(message.split()), file=str(path))


def _check_header(path: Path) -> None:
    """A file that is not SQLite at all is named as such before SQLite guesses."""
    try:
        with path.open("rb") as f:
            head = f.read(len(_SQLITE_MAGIC))
    except OSError as exc:
        raise _reject(path, f"cannot read the results history: {exc.strerror or exc}") from None
    if not head:  # a new history is created whole (see record_run): an empty file is a damaged one
        raise _reject(
            path, "an empty file (0 bytes), not a workbench results history; remove it to start a new history"
        )
    if head != _SQLITE_MAGIC:
        raise _reject(path, "not a workbench results history (not an SQLite database)")


def _connect(path: Path, create: bool) -> sqlite3.Connection:
    if path.exists():
        if path.is_dir():
            raise _reject(path, "is a folder, not a results history file")
        _check_header(path)
    elif not create:
        raise _reject(
            path, "no results history here (record runs with `workbench check AIRCRAFT --record`, or give --history)"
        )
    else:
        _make_parent(path)
    # mode=rw never creates a file; read-write even for readers, so that the first opener after
    # a killed writer can roll its hot journal back
    uri = path.resolve().as_uri() + ("?mode=rwc" if create else "?mode=rw")
    try:
        conn = sqlite3.connect(uri, uri=True, timeout=BUSY_TIMEOUT, isolation_level=None)
        conn.execute("PRAGMA synchronous = FULL")
        conn.execute("PRAGMA foreign_keys = ON")
    except _SQL_ERRORS as exc:
        raise _reject(path, f"cannot open the results history: {exc}") from None
    return conn


def _make_parent(path: Path) -> None:
    try:
        path.parent.mkdir(parents=True, exist_ok=True)
    except OSError as exc:  # e.g. a regular file where a folder of the path should be
        raise _reject(
            path, f"cannot create the results history's folder {path.parent}: {exc.strerror or exc}"
        ) from None


def _tables(conn: sqlite3.Connection) -> set[str]:
    rows = conn.execute("SELECT name FROM sqlite_master WHERE type = 'table'").fetchall()
    return {r[0] for r in rows if not r[0].startswith("sqlite_")}


def _format(conn: sqlite3.Connection, path: Path) -> int:
    """The file's format version. Raises for anything not ours."""
    try:
        app = conn.execute("PRAGMA application_id").fetchone()[0]
        version = conn.execute("PRAGMA user_version").fetchone()[0]
        tables = _tables(conn)
    except _SQL_ERRORS as exc:
        raise _reject(path, f"not a readable results history ({exc})") from None
    if app == 0 and version == 0 and not tables:
        raise _reject(path, "an empty SQLite database, not a workbench results history")
    if app != APPLICATION_ID:
        listed = ", ".join(sorted(tables)) or "none"
        raise _reject(path, f"an SQLite database, but not a workbench results history (tables: {listed})")
    if version > FORMAT_VERSION:
        by = _meta(conn).get("created_by", "a newer workbench")
        raise _reject(
            path,
            f"results history format {version} (written by {by}) is newer than this workbench "
            f"{__version__} reads (format {FORMAT_VERSION}); upgrade the workbench",
        )
    if version < FORMAT_VERSION:
        raise _reject(
            path,
            f"results history format {version} is older than this workbench reads (format {FORMAT_VERSION}) "
            "and has no conversion; keep it with the workbench that wrote it and start a new history",
        )
    if not _TABLES <= tables:
        raise _reject(path, f"damaged results history: missing tables {', '.join(sorted(_TABLES - tables))}")
    return version


def _meta(conn: sqlite3.Connection) -> dict[str, str]:
    try:
        return dict(conn.execute("SELECT key, value FROM meta").fetchall())
    except _SQL_ERRORS:
        return {}


@contextmanager
def _reading(path: Path) -> Iterator[sqlite3.Connection]:
    """A connection to an existing history of this format, its pages checked."""
    conn = _connect(path, create=False)
    try:
        _format(conn, path)
        _quick_check(conn, path)
        yield conn
    except _SQL_ERRORS as exc:
        raise _reject(path, f"cannot read the results history: {exc}") from None
    finally:
        conn.close()


def _quick_check(conn: sqlite3.Connection, path: Path) -> None:
    """SQLite's own page and index check (``PRAGMA quick_check``): a file with bytes overwritten
    is refused before anything reads its rows with the wrong meaning or writes over them."""
    try:
        rows = conn.execute("PRAGMA quick_check(5)").fetchall()
    except _SQL_ERRORS as exc:
        raise _reject(
            path, f"damaged results history ({exc}); nothing read or written, the file is left as it is"
        ) from None
    problems = [str(r[0]) for r in rows if r and r[0] != "ok"]
    if problems:
        raise _reject(
            path,
            f"damaged results history (integrity check: {problems[0][:120]}); nothing read or written, "
            "the file is left as it is",
        )


_STAMP = re.compile(r"^\d{4}-\d{2}-\d{2}T\d{2}:\d{2}:\d{2}Z$")
_WORD = re.compile(r"^[A-Za-z0-9][A-Za-z0-9 ._+-]*$")
_HEX = re.compile(r"^[0-9a-f]{64}$")


def _verify(conn: sqlite3.Connection, path: Path) -> None:
    """Every row readable with its meaning: each run's time, version and command well formed;
    every document decompresses to its sha256, and each results row agrees with the document
    it points at (aircraft, input sha256, catalogue, counts). Run before a write, so a run is
    never appended to a history whose earlier runs could not be read back as recorded."""
    for run in _runs(conn, path):
        if not (
            _STAMP.match(run.recorded_at or "")
            and _WORD.match(run.workbench_version or "")
            and _WORD.match(run.command or "")
        ):
            raise _reject(path, f"damaged results history: run {run.id} has a malformed time, version or command")
    docs: dict[str, dict[str, Any]] = {}
    for e in _entries(conn, path):
        if e.document_sha256 not in docs:
            docs[e.document_sha256] = _document(conn, path, e.document_sha256)
        doc = docs[e.document_sha256]
        recorded = (e.aircraft, e.input_sha256, e.catalogue, e.counts)
        if recorded != (doc.get("aircraft"), doc.get("input_sha256", ""), doc.get("catalogue", {}), _counts(doc)):
            raise _reject(
                path,
                f"damaged results history: run {e.run_id}'s entry for {e.aircraft!r} does not agree with the "
                f"document it points at (the results of {doc.get('aircraft')!r})",
            )


def check_usable(path: Path) -> None:
    """Raise now if ``path`` is no history this version can read and extend (or cannot be
    created), so a command fails before it writes any other output."""
    if path.exists():
        with _reading(path) as conn:
            _verify(conn, path)
        return
    for folder in path.parents:  # the first existing folder of the path must be a folder
        if folder.exists():
            if not folder.is_dir():
                raise _reject(path, f"cannot create the results history: {folder} is a file, not a folder")
            break


# ------------------------------------------------------------------ writing


def _now() -> str:
    return _dt.datetime.now(_dt.UTC).strftime("%Y-%m-%dT%H:%M:%SZ")


def _counts(doc: dict[str, Any]) -> dict[str, int]:
    counts: dict[str, int] = {}
    for cond in doc.get("conditions", []):
        for f in cond.get("findings", []):
            counts[f["status"]] = counts.get(f["status"], 0) + 1
    return dict(sorted(counts.items()))


def _test_pause() -> None:
    marker = os.environ.get(_PAUSE_VAR)
    if marker:
        Path(marker).write_text(str(os.getpid()))
        time.sleep(float(os.environ.get(_PAUSE_VAR + "_SECONDS", "30")))


_Row = tuple[str, str, str, str, str, bytes]  # aircraft, input sha, catalogue, counts, document sha, body


def _rows(path: Path, docs: Sequence[dict[str, Any]]) -> list[_Row]:
    """The rows of a run, serialised before any file is opened: a document that cannot be
    stored fails here and leaves the history as it was (or absent)."""
    from workbench.results.document import dumps  # the exact bytes `check --json` writes

    rows = []
    for doc in docs:
        try:
            text = dumps(doc).encode("utf-8")
        except UnicodeEncodeError as exc:
            raise WorkbenchError(
                f"{path}: the run was not recorded: the results of {doc.get('aircraft')!r} hold text "
                f"that is not valid Unicode ({exc.reason})"
            ) from None
        rows.append(
            (
                str(doc["aircraft"]),
                str(doc.get("input_sha256", "")),
                json.dumps(doc.get("catalogue", {}), sort_keys=True),
                json.dumps(_counts(doc)),
                hashlib.sha256(text).hexdigest(),
                zlib.compress(text, 6),
            )
        )
    return rows


def _insert(conn: sqlite3.Connection, rows: list[_Row], command: str, recorded_at: str | None) -> int:
    cur = conn.execute(
        "INSERT INTO runs (recorded_at, workbench_version, command) VALUES (?, ?, ?)",
        (recorded_at or _now(), __version__, command),
    )
    run_id = int(cur.lastrowid or 0)
    for aircraft, input_sha, catalogue, counts, sha, body in rows:
        conn.execute("INSERT OR IGNORE INTO documents (sha256, body) VALUES (?, ?)", (sha, body))
        conn.execute(
            "INSERT INTO results (run_id, aircraft, input_sha256, catalogue, counts, document_sha256)"
            " VALUES (?, ?, ?, ?, ?, ?)",
            (run_id, aircraft, input_sha, catalogue, counts, sha),
        )
    return run_id


def _not_recorded(path: Path, exc: Exception) -> WorkbenchError:
    if isinstance(exc, sqlite3.IntegrityError):
        return WorkbenchError(f"{path}: the run was not recorded ({exc}; an aircraft given twice?)")
    if isinstance(exc, sqlite3.OperationalError) and ("locked" in str(exc) or "busy" in str(exc)):
        return WorkbenchError(
            f"{path}: the results history stayed locked by another run for {BUSY_TIMEOUT:g} s; nothing recorded"
        )
    return WorkbenchError(" ".join(f"{path}: the run was not recorded ({exc})".split()))


def _create_whole(path: Path, rows: list[_Row], command: str, recorded_at: str | None) -> int | None:
    """A new history holding its first run, built beside ``path`` and linked into place only
    when complete: a failure (or a kill) leaves no file, never an empty one. None when another
    writer created the history first (the caller then appends to it)."""
    _make_parent(path)
    try:
        fd, tmp = tempfile.mkstemp(dir=path.parent, prefix=f".{path.name}.", suffix=".new")
    except OSError as exc:
        raise _reject(path, f"cannot create the results history: {exc.strerror or exc}") from None
    os.close(fd)
    try:
        conn = sqlite3.connect(tmp, isolation_level=None)
        try:
            conn.execute("PRAGMA synchronous = FULL")
            conn.execute("BEGIN IMMEDIATE")
            _create(conn)
            run_id = _insert(conn, rows, command, recorded_at)
            _test_pause()
            conn.execute("COMMIT")
        except sqlite3.Error as exc:
            raise _not_recorded(path, exc) from None
        finally:
            conn.close()
        mask = os.umask(0)
        os.umask(mask)
        os.chmod(tmp, 0o666 & ~mask)  # mkstemp makes 0600; a shared history has the usual mode
        try:
            os.link(tmp, path)  # fails if the file appeared meanwhile: never replaces a history
        except FileExistsError:
            return None
        except OSError as exc:
            raise _reject(path, f"cannot create the results history: {exc.strerror or exc}") from None
        return run_id
    finally:
        Path(tmp).unlink(missing_ok=True)


def record_run(path: Path, docs: Sequence[dict[str, Any]], command: str, recorded_at: str | None = None) -> int:
    """Append one run holding ``docs`` (results documents); returns its id.

    A damaged history (SQLite's quick_check, or rows that do not read back) is refused and
    left byte for byte as it was."""
    if not docs:
        raise WorkbenchError("nothing to record")
    rows = _rows(path, docs)
    if not path.exists():
        run_id = _create_whole(path, rows, command, recorded_at)
        if run_id is not None:
            return run_id
    conn = _connect(path, create=False)
    try:
        conn.execute("BEGIN IMMEDIATE")  # takes the write lock now: the checks below cannot go stale
        _format(conn, path)
        _quick_check(conn, path)
        _verify(conn, path)
        run_id = _insert(conn, rows, command, recorded_at)
        _test_pause()
        conn.execute("COMMIT")
        return run_id
    except _SQL_ERRORS as exc:
        raise _not_recorded(path, exc) from None
    finally:
        try:
            if conn.in_transaction:
                conn.execute("ROLLBACK")
        except sqlite3.Error:
            pass  # the journal is rolled back by the next opener; the first error is the one to report
        conn.close()


def _create(conn: sqlite3.Connection) -> None:
    """The schema, inside the caller's transaction (executescript would commit it early)."""
    for statement in _SCHEMA.split(";"):
        if statement.strip():
            conn.execute(statement)
    conn.execute(
        "INSERT INTO meta (key, value) VALUES ('format', ?), ('created_by', ?)",
        (str(FORMAT_VERSION), f"workbench {__version__}"),
    )
    conn.execute(f"PRAGMA application_id = {APPLICATION_ID}")
    conn.execute(f"PRAGMA user_version = {FORMAT_VERSION}")


# ------------------------------------------------------------------ reading


def _json_field(path: Path, row: tuple, column: str, text: Any, kind: type) -> Any:
    try:
        value = json.loads(text)
    except (TypeError, ValueError):
        value = None
    if not isinstance(value, dict) or not all(isinstance(v, kind) and not isinstance(v, bool) for v in value.values()):
        raise _reject(
            path,
            f"damaged results history: run {row[0]}, aircraft {row[1]!r}: results.{column} is not a JSON object "
            f"of {kind.__name__}s",
        )
    return value


def _entries(conn: sqlite3.Connection, path: Path) -> list[Entry]:
    rows = conn.execute(
        "SELECT run_id, aircraft, input_sha256, catalogue, counts, document_sha256 FROM results"
        " ORDER BY run_id, aircraft"
    ).fetchall()
    out = []
    for r in rows:
        if not (isinstance(r[0], int) and all(isinstance(x, str) for x in (r[1], r[2], r[5]))):
            raise _reject(path, f"damaged results history: a results row of run {r[0]!r} has values of the wrong type")
        out.append(
            Entry(
                r[0],
                r[1],
                r[2],
                _json_field(path, r, "catalogue", r[3], str),
                _json_field(path, r, "counts", r[4], int),
                r[5],
            )
        )
    return out


def list_runs(path: Path) -> list[Run]:
    """Every run, oldest first."""
    with _reading(path) as conn:
        return _runs(conn, path)


def _document(conn: sqlite3.Connection, path: Path, sha: str) -> dict[str, Any]:
    row = conn.execute("SELECT body FROM documents WHERE sha256 = ?", (sha,)).fetchone()
    if row is None:
        raise _reject(path, f"damaged results history: document {sha[:12]} is missing")
    try:
        text = zlib.decompress(row[0])
    except (zlib.error, TypeError):
        raise _reject(path, f"damaged results history: document {sha[:12]} does not decompress") from None
    if hashlib.sha256(text).hexdigest() != sha:
        raise _reject(path, f"damaged results history: document {sha[:12]} does not match its sha256")
    try:
        doc = json.loads(text)
    except ValueError:
        doc = None
    if not isinstance(doc, dict):
        raise _reject(path, f"damaged results history: document {sha[:12]} is not a results document")
    return doc


def select(path: Path, key: str, aircraft: Sequence[str]) -> tuple[dict[str, tuple[Run, dict[str, Any]]], str]:
    """The baseline named by ``key`` for each of ``aircraft`` that has one, and what was picked.

    ``last``: per aircraft, the latest run that holds it. ``<run id>``: that run.
    ``YYYY-MM-DD``: per aircraft, the latest run recorded on or before that day (UTC).
    Aircraft without an entry are left out; the caller decides what that means."""
    with _reading(path) as conn:
        runs = {r.id: r for r in _runs(conn, path)}
        if not runs:
            raise _reject(path, "the results history holds no runs yet")
        picked: dict[str, tuple[Run, dict[str, Any]]] = {}
        for name in aircraft:
            run_id = _pick(conn, path, key, name, runs)
            if run_id is None:
                continue
            entry = next(e for e in runs[run_id].entries if e.aircraft == name)
            doc = _document(conn, path, entry.document_sha256)
            if doc.get("aircraft") != name:  # a baseline is only ever the aircraft's own results
                raise _reject(
                    path,
                    f"damaged results history: run {run_id}'s entry for {name!r} points at the results of "
                    f"{doc.get('aircraft')!r}",
                )
            picked[name] = (runs[run_id], doc)
    if key.isdigit():
        how = f"run {key}"
    elif key == "last":
        how = "the last run of each aircraft"
    else:
        how = f"the last run of each aircraft recorded on or before {key} (UTC)"
    return picked, how


def _runs(conn: sqlite3.Connection, path: Path) -> list[Run]:
    by_run: dict[int, list[Entry]] = {}
    for e in _entries(conn, path):
        by_run.setdefault(e.run_id, []).append(e)
    rows = conn.execute("SELECT id, recorded_at, workbench_version, command FROM runs ORDER BY id").fetchall()
    return [Run(r[0], r[1], r[2], r[3], tuple(by_run.get(r[0], ()))) for r in rows]


def _pick(conn: sqlite3.Connection, path: Path, key: str, aircraft: str, runs: dict[int, Run]) -> int | None:
    if key.isdigit():
        if int(key) not in runs:
            raise _reject(path, f"no run {key} in the results history (runs {min(runs)}–{max(runs)})")
        return int(key) if any(e.aircraft == aircraft for e in runs[int(key)].entries) else None
    # run ids grow in commit order, so the latest run is the largest id even if the clock jumped back
    if key == "last":
        row = conn.execute("SELECT max(run_id) FROM results WHERE aircraft = ?", (aircraft,)).fetchone()
    elif _DATE.match(key):
        try:
            _dt.date.fromisoformat(key)
        except ValueError:
            raise WorkbenchError(f"--baseline {key}: not a calendar date (YYYY-MM-DD)") from None
        row = conn.execute(
            "SELECT max(r.run_id) FROM results r JOIN runs u ON u.id = r.run_id"
            " WHERE r.aircraft = ? AND u.recorded_at <= ?",
            (aircraft, f"{key}T23:59:59Z"),
        ).fetchone()
    else:
        raise WorkbenchError(f"--baseline {key}: not a history entry (last, a run id, or a date YYYY-MM-DD)")
    return None if row is None or row[0] is None else int(row[0])
