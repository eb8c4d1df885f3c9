"""Property-based fuzzing of the loader and the pipeline behind it.

Valid aircraft files are mutated at random (keys deleted, renamed or added; values
replaced by text, odd numbers, NaN/inf, lists, mappings, unit strings; bytes of the text
changed). Whatever happens, the only exception that may escape loading and analysis is
the loader's own :class:`InputError`.
"""

from __future__ import annotations

import copy
import warnings
from typing import Any

import yaml
from conftest import DB
from hypothesis import HealthCheck, given, settings
from hypothesis import strategies as st

from workbench.aircraft import parse_aircraft
from workbench.errors import InputError
from workbench.results import dumps, results_document

SOURCES = {name: (DB / f"{name}.yaml").read_text() for name in ("nt-33a",)}

scalars = st.one_of(
    st.none(),
    st.booleans(),
    st.integers(min_value=-(10**30), max_value=10**30),
    st.floats(allow_nan=True, allow_infinity=True),
    st.text(max_size=12),
    st.sampled_from(
        ["1e400", "-0", "12 ft", "3 m^2", "5 kg", "1/s", "nan deg", "0x10", "1 1/s", "2 lbf/deg", "1e-320"]
    ),
)
values = st.one_of(scalars, st.lists(scalars, max_size=3), st.dictionaries(st.text(max_size=6), scalars, max_size=3))


def _paths(data: Any, prefix: tuple = ()) -> list[tuple]:
    out = [prefix] if prefix else []
    if isinstance(data, dict):
        for k, v in data.items():
            out.extend(_paths(v, prefix + (k,)))
    elif isinstance(data, list):
        for i, v in enumerate(data):
            out.extend(_paths(v, prefix + (i,)))
    return out


def _mutate(data: Any, path: tuple, op: str, value: Any, name: str) -> Any:
    data = copy.deepcopy(data)
    parent = data
    for p in path[:-1]:
        parent = parent[p]
    key = path[-1]
    if op == "delete":
        del parent[key]
    elif op == "replace":
        parent[key] = value
    elif op == "rename" and isinstance(parent, dict):
        parent[name] = parent.pop(key)
    elif op == "add" and isinstance(parent, dict):
        parent[name] = value
    elif op == "scale" and isinstance(parent[key], (int, float)) and not isinstance(parent[key], bool):
        parent[key] = parent[key] * (value if isinstance(value, (int, float)) and not isinstance(value, bool) else -1)
    return data


def _pipeline(text: str) -> None:
    with warnings.catch_warnings():
        warnings.simplefilter("ignore")
        try:
            ac = parse_aircraft(text, "fuzz.yaml", stem="nt-33a")
            dumps(results_document(ac))
        except InputError:
            pass


@settings(max_examples=300, deadline=None, suppress_health_check=[HealthCheck.too_slow])
@given(st.data())
def test_structural_mutations(data):
    src = yaml.safe_load(SOURCES["nt-33a"])
    mutated = src
    for _ in range(data.draw(st.integers(1, 3))):
        paths = _paths(mutated)
        if not paths:
            break
        path = data.draw(st.sampled_from(paths))
        op = data.draw(st.sampled_from(["delete", "replace", "rename", "add", "scale"]))
        mutated = _mutate(mutated, path, op, data.draw(values), data.draw(st.text(min_size=1, max_size=8)))
    _pipeline(yaml.safe_dump(mutated, allow_unicode=True))


@settings(max_examples=200, deadline=None)
@given(st.data())
def test_text_mutations(data):
    text = SOURCES["nt-33a"]
    for _ in range(data.draw(st.integers(1, 4))):
        i = data.draw(st.integers(0, len(text)))
        j = data.draw(st.integers(i, min(len(text), i + 8)))
        text = text[:i] + data.draw(st.text(max_size=6)) + text[j:]
    _pipeline(text)


@settings(max_examples=150, deadline=None)
@given(
    st.floats(allow_nan=False, allow_infinity=False),
    st.sampled_from(
        ["X_u", "Z_w", "M_q", "Z_wdot", "M_wdot", "Y_v", "L_p", "N_r", "CL_alphadot", "Cm_q", "CL", "Cl_p", "CY_beta"]
    ),
)
def test_extreme_derivative_values(x, key):
    src = yaml.safe_load(SOURCES["nt-33a"])
    for c in src["conditions"]:
        block = c.get("dimensional") or c.get("aero")
        if key in block:
            block[key] = x
    _pipeline(yaml.safe_dump(src))
