"""MkDocs hook: the "Validation suite" page (validation.md), generated from the tests at build time.

Nothing on the page is typed by hand. Three parts, each read from tests/:

1. the published modal values of ``tests/test_published_modes.py`` (its ``CASES`` table),
   recomputed here exactly as the test computes them (``tests/printed.py``: the value, and its
   tolerance from the printed digits of the published value and of every input);
2. the parametrize tables of the validation tests (a table whose test or module cites a
   published source): argument names as columns, one row per case;
3. every comparison of a computed quantity with a literal number
   (``pytest.approx(NUMBER, abs=/rel=...)``) in those tests, with the tolerance and the comment
   the test gives beside it (where the number is printed, or why the tolerance).

The tests' docstrings say what each tolerance is derived from; the page quotes their first lines.
"""

from __future__ import annotations

import ast
import importlib
import re
import sys
from pathlib import Path
from typing import Any

__all__ = ["on_files", "render", "PAGE"]

ROOT = Path(__file__).resolve().parents[2]
TESTS = ROOT / "tests"
PAGE = "validation.md"
#: a test module's section longer than this many lines is folded (collapsible)
FOLD = 80
#: a test (module, function name or docstring) that cites one of these reproduces a published value
SOURCE = re.compile(
    r"(?i:vc-?\d+)|CR-2144|CR-96008|Roskam|Etkin|Megson|Bertin|Goland|Glauert|Table [IVX\d]|Fig\.? ?\d|"
    r"[Ee]qn\.? ?\d|\bbook\b|printed|published|\[CHK\]|seed-methods"
)


def on_files(files: Any, config: Any) -> Any:
    """Add the generated page to the site's files (mkdocs >= 1.6)."""
    from mkdocs.structure.files import File

    files.append(File.generated(config, PAGE, content=render()))
    return files


def render() -> str:
    sys.path.insert(0, str(TESTS))  # the tests import their helpers (conftest, printed) by name
    try:
        parts = [_header(), _published_modes(), *_tests()]
    finally:
        sys.path.remove(str(TESTS))
    return "\n".join(parts)


def _header() -> str:
    return (
        "# Validation suite\n\n"
        "Every number on this page is read from the test suite when the site is built "
        "(`docs/_hooks/validation.py`); each row is an assertion that `python3 tasks.py test` runs, "
        "so a published value the workbench stopped reproducing fails the suite. Tolerances are "
        "derived from the printed digits (half a unit in the last printed digit, plus the "
        "propagated rounding of the printed inputs: `tests/printed.py`), or are the book's own "
        "where it reads a value off a figure (±1 dB, ζ ±0.03); `tests/TOLERANCES.md` explains the "
        "wide ones. A value the tests show is *not* reproduced is asserted as a discrepancy, with "
        "the test's explanation.\n"
    )


def _published_modes() -> str:
    import printed

    return (
        "## Published modal values (NASA CR-2144, CR-96008)\n\n"
        "`tests/test_published_modes.py::test_published_modal_value`, one row per case of its "
        "`CASES` table; *computed* is the workbench's value, *tolerance* half a unit of the "
        "published digits plus the propagated input rounding (its share of the value in brackets).\n\n"
        + printed._table()
    )


def _tests() -> list[str]:
    out = []
    for path in sorted(TESTS.glob("test_*.py")):
        text = path.read_text()
        tree = ast.parse(text)
        module_cites = bool(SOURCE.search(ast.get_docstring(tree) or ""))
        lines = text.splitlines()
        rows: list[str] = []
        tables: list[str] = []
        for fn in tree.body:
            if not (isinstance(fn, ast.FunctionDef) and fn.name.startswith("test_")):
                continue
            doc = ast.get_docstring(fn) or ""
            cites = bool(SOURCE.search(fn.name.replace("_", " ") + " " + doc))
            if not (cites or module_cites):
                continue
            table = _parametrize_table(path, fn, lines)
            if table and (cites or SOURCE.search(table)):
                tables.append(table)
            for row in _comparisons(fn, lines, path.name):
                if cites or SOURCE.search(row):
                    rows.append(row)
        if not rows and not tables:
            continue
        head = (ast.get_docstring(tree) or "").split("\n\n")[0].replace("\n", " ")
        part = [f"## `tests/{path.name}`\n", f"{_md(head)}\n" if head else ""]
        part += tables
        if rows:
            part.append("| test | quantity | published / expected | tolerance | where it is printed, or why |")
            part.append("|---|---|---|---|---|")
            part += rows
        body = "\n".join(p for p in part[1:] if p)
        if body.count("\n") > FOLD:  # a long table (the MIL-F-8785C limits) folds, its heading stays
            body = f'??? info "{body.count(chr(10))} lines: show"\n\n' + "\n".join(
                f"    {line}" if line else "" for line in body.splitlines())
        out.append(part[0] + "\n" + body + "\n")
    return out


def _comparisons(fn: ast.FunctionDef, lines: list[str], module: str) -> list[str]:
    """``<expr> == pytest.approx(NUMBER, abs=...)`` comparisons of one test function."""
    rows = []
    for node in ast.walk(fn):
        if not isinstance(node, ast.Compare) or len(node.comparators) != 1:
            continue
        row = _abs_difference(node, lines, fn.name)
        if row:
            rows.append(row)
            continue
        call = node.comparators[0]
        if not (isinstance(call, ast.Call) and getattr(call.func, "attr", "") == "approx" and call.args):
            continue
        try:
            value = ast.literal_eval(call.args[0])
        except ValueError:
            continue
        if not isinstance(value, int | float) or isinstance(value, bool):
            continue
        tol = ", ".join(ast.unparse(k) for k in call.keywords) or "rel=1e-6 (pytest's default)"
        rows.append(
            f"| `{fn.name}` | `{_md(ast.unparse(node.left))}` | {value:g} | `{_md(tol)}` | "
            f"{_md(_comment(lines, node.lineno))} |"
        )
    return rows


def _abs_difference(node: ast.Compare, lines: list[str], name: str) -> str:
    """``abs(<expr> - NUMBER) <= TOL``: the other form the tests write a comparison in."""
    left = node.left
    if not (isinstance(node.ops[0], ast.LtE | ast.Lt) and isinstance(left, ast.Call)
            and getattr(left.func, "id", "") == "abs" and len(left.args) == 1
            and isinstance(left.args[0], ast.BinOp) and isinstance(left.args[0].op, ast.Sub)):
        return ""
    try:
        value = ast.literal_eval(left.args[0].right)
    except ValueError:
        return ""
    if not isinstance(value, int | float) or isinstance(value, bool):
        return ""
    tol = ast.unparse(node.comparators[0])
    return (f"| `{name}` | `{_md(ast.unparse(left.args[0].left))}` | {value:g} | `{_md(tol)}` | "
            f"{_md(_comment(lines, node.lineno))} |")


def _comment(lines: list[str], lineno: int) -> str:
    """The comment on the comparison's line, else the comment lines just above it."""
    line = lines[lineno - 1]
    if "#" in line and not line.lstrip().startswith("#"):
        return line.split("#", 1)[1].strip()
    above: list[str] = []
    i = lineno - 2
    while i >= 0 and lines[i].lstrip().startswith("#"):
        above.insert(0, lines[i].lstrip()[1:].strip())
        i -= 1
    return " ".join(above)


def _parametrize_table(path: Path, fn: ast.FunctionDef, lines: list[str]) -> str:
    """The test's ``@pytest.mark.parametrize`` cases as a table, read from the imported module
    (so a table built by code, like ``CASES``, is the one pytest runs)."""
    if not any(isinstance(d, ast.Call) and "parametrize" in ast.unparse(d.func) for d in fn.decorator_list):
        return ""
    module = importlib.import_module(path.stem)
    marks = [m for m in getattr(getattr(module, fn.name), "pytestmark", []) if m.name == "parametrize"]
    if not marks:
        return ""
    blocks = []
    for mark in marks:
        names = mark.args[0] if isinstance(mark.args[0], list | tuple) else mark.args[0].split(",")
        names = [n.strip() for n in names]
        cases = list(mark.args[1])
        ids = mark.kwargs.get("ids")
        cells = [[_cell(v) for v in (c if len(names) > 1 else (c,))] for c in cases]
        if all(not any(ch.isdigit() for ch in "".join(row)) for row in cells):
            continue  # no numbers: not a table of values
        head = (["case"] if ids else []) + names
        rows = ["| " + " | ".join(head) + " |", "|" + "---|" * len(head)]
        for i, row in enumerate(cells):
            rows.append("| " + " | ".join(([str(ids[i])] if ids else []) + row) + " |")
        blocks.append(rows)
    if not blocks:
        return ""
    doc = (ast.get_docstring(fn) or "").split("\n\n")[0].replace("\n", " ")
    text = f"**`{fn.name}`**" + (f": {_md(doc)}" if doc else "") + "\n\n"
    return text + "\n\n".join("\n".join(b) for b in blocks) + "\n"


def _cell(value: Any) -> str:
    if isinstance(value, int | float | str) and not isinstance(value, bool):
        return _md(str(value))
    return "(object)"


def _md(text: str) -> str:
    """Text safe inside a Markdown table cell."""
    return text.replace("|", "\\|").replace("\n", " ")


if __name__ == "__main__":
    print(render())
