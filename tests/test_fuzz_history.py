"""Damaged results histories: random bytes, truncation, 0-byte files, wrong pragmas.

Each case damages a copy of a small history of three runs and then tries to record a fourth
run. A history that is refused must be left byte for byte as it was, with a one-line error;
one that is accepted must still read back every earlier run exactly as recorded (the damage
hit bytes no row depends on, e.g. a page's free space). Nothing else may happen: no other
exception, no silent change of a recorded result. The counts are printed (``-s``).

    python3 tasks.py test tests/test_fuzz_history.py --fuzz-cases 10000
"""

from __future__ import annotations

import random
import shutil
import struct
from pathlib import Path

import pytest

from workbench.audit.history import list_runs, record_run, select
from workbench.errors import WorkbenchError

AIRCRAFT = ("nt-33a", "navion", "f-4c")


def _doc(aircraft: str, run: int) -> dict:
    """A small results document (the history stores any document; its counts are derived)."""
    statuses = ["pass", "fail", "not-evaluated", "pass"][: 1 + (run + len(aircraft)) % 4]
    return {
        "aircraft": aircraft,
        "input_sha256": f"{run:02d}{aircraft.encode().hex()}".ljust(64, "0")[:64],
        "catalogue": {"MIL-F-8785C": "ab" * 32},
        "conditions": [
            {"id": f"FC{i}", "findings": [{"requirement": f"R{j}", "status": s} for j, s in enumerate(statuses)]}
            for i in range(1, 3)
        ],
    }


def _snapshot(path: Path) -> tuple:
    runs = list_runs(path)
    docs = {a: select(path, "last", [a])[0][a][1] for a in AIRCRAFT}
    return runs, docs


@pytest.fixture(scope="module")
def base(tmp_path_factory) -> tuple[bytes, tuple]:
    h = tmp_path_factory.mktemp("base") / "h.sqlite"
    for run in range(3):
        record_run(h, [_doc(a, run) for a in AIRCRAFT], "check", recorded_at=f"2026-05-0{run + 1}T02:00:00Z")
    return h.read_bytes(), _snapshot(h)


def _mutate(rng: random.Random, data: bytes) -> tuple[str, bytes]:
    kind = rng.choice(("bytes", "bytes", "bytes", "truncate", "empty", "pragma", "header"))
    b = bytearray(data)
    if kind == "bytes":  # a few runs of random bytes anywhere past the header
        for _ in range(rng.randint(1, 4)):
            at, n = rng.randrange(100, len(b)), rng.randint(1, 64)
            b[at : at + n] = rng.randbytes(min(n, len(b) - at))
    elif kind == "truncate":
        del b[rng.randrange(1, len(b)) :]
    elif kind == "empty":
        b = bytearray()
    elif kind == "pragma":  # application_id (offset 68) or user_version (offset 60)
        offset = rng.choice((60, 68))
        b[offset : offset + 4] = struct.pack(">I", rng.choice((0, 1, 2, rng.getrandbits(32))))
    else:  # the 100-byte database header
        at = rng.randrange(0, 100)
        b[at : at + 1] = rng.randbytes(1)
    return kind, bytes(b)


def test_damaged_histories_are_refused_untouched(tmp_path, base, fuzz_cases):
    data, snapshot = base
    rng = random.Random(13)
    counts = {"cases": 0, "refused untouched": 0, "accepted, earlier runs intact": 0}
    kinds: dict[str, int] = {}
    for case in range(fuzz_cases):
        kind, damaged = _mutate(rng, data)
        h = tmp_path / f"case-{case}" / "h.sqlite"
        h.parent.mkdir()
        h.write_bytes(damaged)
        counts["cases"] += 1
        try:
            record_run(h, [_doc("nt-33a", 9)], "check", recorded_at="2026-05-09T02:00:00Z")
        except WorkbenchError as exc:
            assert "\n" not in str(exc) and str(h) in str(exc), (case, kind, str(exc))
            assert h.read_bytes() == damaged, (case, kind, "a refused history was changed")
            counts["refused untouched"] += 1
            kinds[kind] = kinds.get(kind, 0) + 1
        else:  # nothing that a row depends on was hit: every earlier run reads back as recorded
            runs, docs = _snapshot(h)
            assert runs[:3] == snapshot[0] and [r.id for r in runs] == [1, 2, 3, 4], (case, kind)
            assert {a: d for a, d in docs.items() if a != "nt-33a"} == {
                a: d for a, d in snapshot[1].items() if a != "nt-33a"
            }, (case, kind)
            counts["accepted, earlier runs intact"] += 1
        shutil.rmtree(h.parent)
    print(f"\nhistory fuzz: {counts}; refused by damage kind: {dict(sorted(kinds.items()))}")
    assert counts["refused untouched"] > 0 and counts["cases"] == fuzz_cases
