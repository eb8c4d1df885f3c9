"""Fuzzing the catalogue's record shapes (issue 13 items 1, 5 and 8): every shipped record,
mutated at random (a key deleted, a leaf replaced by a hostile value, Levels swapped, limit
lists emptied, units changed, bounds swapped or negated, a shadowing case put first, a key
written twice), is either refused at load with one line naming the file, or loads and is
graded without a silent pass: a pass always rests on conditions that were checked and held.

The number of cases is ``--fuzz-cases`` (default 200); the counts are printed (run with -s).
"""

from __future__ import annotations

import copy
import json
import math
import random
from collections import Counter
from pathlib import Path
from typing import Any

import yaml

from workbench.aircraft.loader import CLASSES
from workbench.catalogue.grading import STATUSES, Context, evaluate_record
from workbench.catalogue.records import CatalogueError, load_document
from workbench.metrics.registry import DECLARED, Metric

SHIPPED = Path(__file__).resolve().parents[1] / "requirements"
_LOADER = getattr(yaml, "CSafeLoader", yaml.SafeLoader)
_DUMPER = getattr(yaml, "CSafeDumper", yaml.SafeDumper)


def _dump(data: Any) -> str:
    return yaml.dump(data, Dumper=_DUMPER, sort_keys=False, allow_unicode=True)

HOSTILE: list[Any] = [
    None, True, "yes", -1, 0, -5.0, 1e308, math.nan, "nan", "inf", "-inf", "inf - inf", "", [], {},
    "0 s", "Hz", "deg", "IIl", "__import__('os')", "1/0", "weight > 1", "aircraft_class == 'IIl'",
    " + ".join(["n_L"] * 3000), {"value": 1}, [[[[1]]]], "A", 10**400 if False else 1e-300,
]  # fmt: skip
UNITS = ["Hz", "deg", "0 s", "10 s", "rad/s", "s", "percent", "lbf", "kt", "1/s", "cycle/s", "dimensionless"]


def _documents() -> list[tuple[dict, list[dict]]]:
    out = []
    for path in sorted(SHIPPED.glob("*.yaml")):
        data = yaml.load(path.read_text(), Loader=_LOADER)  # noqa: S506 - a safe loader
        header = {k: v for k, v in data.items() if k != "records"}
        out.append((header, data["records"]))
    return out


def _paths(node: Any, prefix: tuple = ()) -> list[tuple]:
    out = [prefix] if prefix else []
    if isinstance(node, dict):
        for k, v in node.items():
            out += _paths(v, (*prefix, k))
    elif isinstance(node, list):
        for i, v in enumerate(node):
            out += _paths(v, (*prefix, i))
    return out


def _get(node: Any, path: tuple) -> Any:
    for p in path:
        node = node[p]
    return node


def _set(node: Any, path: tuple, value: Any) -> None:
    _get(node, path[:-1])[path[-1]] = value


def _conditions(rec: dict) -> list[dict]:
    cases = rec.get("cases") or ([{"levels": rec["levels"]}] if isinstance(rec.get("levels"), dict) else [])
    return [c for case in cases for conds in (case.get("levels") or {}).values() for c in conds]


def _mutate(rec: dict, rng: random.Random) -> tuple[dict | str, str]:
    """A mutated copy of ``rec`` (or the document text, for textual mutations) and its kind."""
    rec = copy.deepcopy(rec)
    kind = rng.choice(
        ["delete", "hostile", "swap levels", "empty list", "empty levels", "unit", "swap bounds", "negate",
         "shadow", "literal", "duplicate key", "scale"]
    )  # fmt: skip
    paths = _paths(rec)
    conds = _conditions(rec)
    levels_holder = rec["cases"][0] if rec.get("cases") and "levels" in rec["cases"][0] else rec
    if kind == "delete":
        path = rng.choice(paths)
        del _get(rec, path[:-1])[path[-1]]
    elif kind == "hostile":
        _set(rec, rng.choice(paths), rng.choice(HOSTILE))
    elif kind == "swap levels" and isinstance(levels_holder.get("levels"), dict) and len(levels_holder["levels"]) > 1:
        keys = list(levels_holder["levels"])
        a, b = rng.sample(keys, 2)
        lv = levels_holder["levels"]
        lv[a], lv[b] = lv[b], lv[a]
    elif kind == "empty list" and isinstance(levels_holder.get("levels"), dict) and levels_holder["levels"]:
        levels_holder["levels"][rng.choice(list(levels_holder["levels"]))] = []
    elif kind == "empty levels" and "levels" in levels_holder:
        levels_holder["levels"] = {}
    elif kind == "unit" and conds:
        rng.choice(conds)["unit"] = rng.choice(UNITS)
    elif kind == "swap bounds" and conds:
        c = rng.choice(conds)
        c["min"], c["max"] = c.get("max"), c.get("min")
        for b in ("min", "max"):
            if c[b] is None:
                del c[b]
    elif kind == "negate" and conds:
        c = rng.choice(conds)
        b = "min" if "min" in c else "max"
        c[b] = -c[b] if isinstance(c[b], (int, float)) else f"-({c[b]})"
    elif kind == "shadow" and rec.get("cases"):
        rec["cases"].insert(0, {**copy.deepcopy(rec["cases"][-1]), "applies": {}})
    elif kind == "literal":
        text = json.dumps(rec)
        for old, new in (("'III'", "'IIl'"), ("'A'", "'a'"), ("max(", "maxx("), ("n_L", "nL")):
            if old in text:
                rec = json.loads(text.replace(old, new, 1))
                break
    elif kind == "scale" and conds:
        rng.choice(conds)["scale"] = rng.choice([-1, 0, math.inf, "x"])
    elif kind == "duplicate key":
        body = _dump([rec])
        lines = body.splitlines(keepends=True)
        key_lines = [i for i, ln in enumerate(lines) if ln.startswith("  ") and ":" in ln and not ln.startswith("   ")]
        if key_lines:
            i = rng.choice(key_lines)
            lines.insert(i + 1, lines[i])
        return "".join(lines), kind
    else:
        kind = "hostile"
        _set(rec, rng.choice(paths), rng.choice(HOSTILE))
    return rec, kind


def _context(rng: random.Random) -> Context:
    metrics = {k: Metric(rng.choice([0.01, 0.3, 1.0, 2.5, 40.0, 900.0]), u) for k, u in DECLARED.items()}
    category = rng.choice("ABC")
    phase = {"A": "CO", "B": "CR", "C": "PA"}[category]
    return Context(
        aircraft_class=rng.choice(CLASSES), category=category, phase=phase, metrics=metrics,
        altitude=10000.0, weight=20000.0, n_L=rng.choice([2.0, 3.8, 7.33]), controller=rng.choice(["wheel", "centerstick", "sidestick"]),
        engines=rng.choice([1, 2, 4]), speed_range="M", part23_category="normal", propulsion=rng.choice(["jet", "propeller"]),
        modes=frozenset({"short_period", "phugoid", "dutch_roll", "roll", "spiral"}),
    )  # fmt: skip


def _no_silent_pass(d: dict[str, Any], grading: str) -> None:
    assert d["status"] in STATUSES, d
    if d["status"] != "pass":
        return
    conds = d.get("conditions") or []
    assert conds, f"a pass with no condition checked: {d}"
    assert all(c["satisfied"] for c in conds), d
    assert d["value"] is not None or d.get("value_note"), d
    if grading == "levels":
        assert d["level"] is not None and d["level"] <= d["required_level"], d
    if d.get("margin") is not None:
        assert d["margin"] >= 0, f"a pass with a negative margin: {d}"


def test_mutated_records_are_refused_or_graded_without_a_silent_pass(fuzz_cases, tmp_path):
    docs = _documents()
    pool = [(h, r) for h, recs in docs for r in recs]
    counts: Counter[str] = Counter()
    statuses: Counter[str] = Counter()
    for i in range(fuzz_cases):
        rng = random.Random(20261217 + i)
        header, rec = rng.choice(pool)
        mutated, kind = _mutate(rec, rng)
        path = tmp_path / f"case-{i}.yaml"
        head = _dump(header)
        if isinstance(mutated, str):
            path.write_text(head + "records:\n" + mutated)
        else:
            path.write_text(head + _dump({"records": [mutated]}))
        counts[kind] += 1
        try:
            doc, _digest = load_document(path)
        except CatalogueError as exc:
            msg = str(exc)
            assert msg.startswith(str(path)) and "\n" not in msg and len(msg) < 1000, (kind, msg)
            counts["refused"] += 1
            continue
        counts["loaded"] += 1
        for rec_obj in doc.records:
            for _ in range(3):
                d = evaluate_record(rec_obj, doc.grading, _context(rng), doc.document)
                _no_silent_pass(d, doc.grading)
                statuses[d["status"]] += 1
        path.unlink()
    print(
        f"\ncatalogue fuzz: {fuzz_cases} cases, {counts['refused']} refused at load (one line), "
        f"{counts['loaded']} loaded and graded {sum(statuses.values())} times: {dict(sorted(statuses.items()))}; "
        f"mutations {dict(sorted((k, v) for k, v in counts.items() if k not in ('refused', 'loaded')))}"
    )
    assert counts["refused"] + counts["loaded"] == fuzz_cases
    assert counts["refused"] > 0 and counts["loaded"] > 0  # both outcomes are exercised
