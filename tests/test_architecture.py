"""The house: no import circles in the package, verbs imported only when they run, and
`workbench --help` / `workbench list` without the numerical libraries."""

from __future__ import annotations

import importlib
import inspect
import subprocess
import sys

import pytest
from conftest import SUBPROCESS_LIMIT

from workbench.cli.main import COMMANDS, cli


@pytest.mark.parametrize("name", sorted(COMMANDS))
def test_verb_table_matches_the_command(name):
    """`workbench --help` lists each verb from COMMANDS without importing it: the summary
    there must be the first paragraph of the command's own help."""
    module, attr, summary = COMMANDS[name]
    cmd = getattr(importlib.import_module(f"workbench.cli.{module}"), attr)
    assert cmd.name == name
    first = " ".join(inspect.cleandoc(cmd.help or "").split("\n\n")[0].split())
    assert summary == first


def test_every_verb_module_is_in_the_table():
    from pathlib import Path

    folder = Path(importlib.import_module("workbench.cli").__file__).parent
    verbs = {p.stem for p in folder.glob("*.py")} - {"__init__", "main", "common"}
    assert verbs == {m for m, _a, _s in COMMANDS.values()}
    assert set(cli.list_commands(None)) == set(COMMANDS)  # type: ignore[arg-type]


HEAVY = ("numpy", "scipy", "control", "pint", "pydantic", "pandas", "matplotlib", "jinja2", "weasyprint", "rich")


@pytest.mark.parametrize("argv", [["--help"], ["list"]])
def test_light_start(argv):
    """`workbench --help` and `workbench list` import none of the heavy libraries (what keeps
    them under half a second; the time itself is not tested: machines differ)."""
    code = (
        f"import sys; from workbench.cli import main; rc = main({argv!r}); "
        f"print('LOADED:' + ' '.join(sorted(m for m in {HEAVY!r} if m in sys.modules))); sys.exit(rc)"
    )
    out = subprocess.run([sys.executable, "-c", code], capture_output=True, text=True, timeout=SUBPROCESS_LIMIT)
    assert out.returncode == 0, out.stderr
    loaded = out.stdout.rstrip("\n").split("\n")[-1]
    assert loaded == "LOADED:", f"imported at start-up: {loaded}"


def _import_graph() -> dict[str, set[str]]:
    """module -> the workbench modules it imports (anywhere in it: a function-level import is
    an import too), read from the source with ast."""
    import ast
    from pathlib import Path

    root = Path(importlib.import_module("workbench").__file__).parent
    modules = {}
    for path in root.rglob("*.py"):
        parts = path.relative_to(root.parent).with_suffix("").parts
        name = ".".join(parts[:-1] if parts[-1] == "__init__" else parts)
        modules[name] = path
    graph: dict[str, set[str]] = {}
    for name, path in modules.items():
        package = name if path.name == "__init__.py" else name.rpartition(".")[0]
        edges: set[str] = set()
        for node in ast.walk(ast.parse(path.read_text(encoding="utf-8"))):
            if isinstance(node, ast.Import):
                targets = [a.name for a in node.names]
            elif isinstance(node, ast.ImportFrom):
                base = node.module or ""
                if node.level:
                    up = package.split(".")
                    up = up[: len(up) - node.level + 1]
                    base = ".".join([*up, base] if base else up)
                # `from pkg import mod` imports the module pkg.mod when there is one
                targets = [f"{base}.{a.name}" if f"{base}.{a.name}" in modules else base for a in node.names]
            else:
                continue
            edges |= {t for t in targets if t in modules and t != name}
        graph[name] = edges
    return graph


def _circles(graph: dict[str, set[str]]) -> list[list[str]]:
    """The strongly connected components of more than one module (Tarjan)."""
    index: dict[str, int] = {}
    low: dict[str, int] = {}
    stack: list[str] = []
    on: set[str] = set()
    out: list[list[str]] = []

    def visit(v: str) -> None:
        index[v] = low[v] = len(index)
        stack.append(v)
        on.add(v)
        for w in sorted(graph[v]):
            if w not in index:
                visit(w)
                low[v] = min(low[v], low[w])
            elif w in on:
                low[v] = min(low[v], index[w])
        if low[v] == index[v]:
            comp = []
            while True:
                w = stack.pop()
                on.discard(w)
                comp.append(w)
                if w == v:
                    break
            if len(comp) > 1:
                out.append(sorted(comp))

    for v in sorted(graph):
        if v not in index:
            visit(v)
    return out


def test_no_import_circle():
    assert _circles(_import_graph()) == []


def test_the_circle_finder_finds_circles():
    assert _circles({"a": {"b"}, "b": {"c"}, "c": {"a"}, "d": {"a"}}) == [["a", "b", "c"]]
    assert _circles({"a": {"b"}, "b": set()}) == []


def test_architecture_md_names_files_that_exist():
    """ARCHITECTURE.md's map and walkthroughs name files: each must exist (a package's
    paragraph names its modules by their short names)."""
    import re
    from pathlib import Path

    root = Path(__file__).resolve().parent.parent
    text = (root / "ARCHITECTURE.md").read_text(encoding="utf-8")
    missing = [p for p in re.findall(r"`((?:workbench|tests|requirements|aircraft_db)/[\w/.-]+\.(?:py|yaml))`", text)
               if not (root / p).exists()]
    for pkg, para in re.findall(r"^- \*\*`(\w+)/`\*\*(.*?)(?=^- |^#|\Z)", text, flags=re.M | re.S):
        missing += [f"workbench/{pkg}/{m}" for m in re.findall(r"`(\w+\.py)`", para)
                    if not (root / "workbench" / pkg / m).exists()]
    assert len(re.findall(r"`workbench/[\w/]+\.py`", text)) >= 10
    assert missing == []
