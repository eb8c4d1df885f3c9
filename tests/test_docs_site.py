"""The documentation site and the README (issue 20 items 3 and 4).

- ``mkdocs build --strict`` of the site (warnings are errors: a broken link, an anchor that is
  gone, a page left out of the nav, a docstring mkdocstrings cannot render) into a temporary
  folder; the generated pages hold what they are generated from (every published modal value
  of ``test_published_modes.CASES``, every verb of the command line).
- The README fits on a screen or two (under 250 lines), links only to files that exist, and
  its tour writes only into ``out/`` (which git ignores).

The ``docs`` extra is part of the ``test`` extra, so the build never skips in CI.
"""

from __future__ import annotations

import re
import shlex
import subprocess
import sys
from pathlib import Path

import pytest
from conftest import ROOT, SUBPROCESS_LIMIT

README = ROOT / "README.md"
#: options whose value is a path the command writes
WRITES = {"--json", "--out", "--report", "--junit", "--html", "--table", "--history"}


@pytest.fixture(scope="module")
def site(tmp_path_factory: pytest.TempPathFactory) -> Path:
    out = tmp_path_factory.mktemp("site")
    r = subprocess.run(
        [sys.executable, "-m", "mkdocs", "build", "--strict", "--site-dir", str(out)],
        cwd=ROOT, capture_output=True, text=True, timeout=SUBPROCESS_LIMIT,
        env={**__import__("os").environ, "NO_MKDOCS_2_WARNING": "1", "PYTHONPATH": str(ROOT)},
    )
    assert r.returncode == 0, r.stderr[-4000:]
    assert "WARNING" not in r.stderr, r.stderr[-4000:]
    return out


@pytest.mark.slow
def test_site_builds_strict_with_every_page(site):
    import yaml

    nav = yaml.safe_load((ROOT / "mkdocs.yml").read_text().split("\nnav:\n")[1].join(["nav:\n", ""]))["nav"]

    def pages(entries):
        for e in entries:
            for v in e.values():
                yield from (pages(v) if isinstance(v, list) else [v])

    listed = list(pages(nav))
    for page in listed:
        assert (site / page.replace(".md", "") / "index.html").exists() or page == "index.md", page
    # every page under docs/ is in the nav (mkdocs' omitted_files warning is an error: strict)
    on_disk = {p.name for p in (ROOT / "docs").glob("*.md")} | {"validation.md", "commands.md"}
    assert on_disk == set(listed)


@pytest.mark.slow
def test_validation_page_is_generated_from_the_tests(site):
    import test_published_modes as t

    html = (site / "validation" / "index.html").read_text()
    for aircraft, cond, mode, what, printed, _where in t.CASES:
        name = f"{mode}.{'1/T' if what == 'inv_tau' else what}"
        row = re.search(
            rf"<td>{re.escape(aircraft)}</td>\s*<td>{re.escape(cond)}</td>\s*<td>{re.escape(name)}</td>\s*"
            rf"<td>{re.escape(printed)}</td>", html)
        assert row, (aircraft, cond, name, printed)
    # the textbook cases of the loop tests (their parametrize tables and literal comparisons)
    assert "test_vc31_jury_boundary_of_the_sampled_roll_loop" in html and "6.67" in html
    assert "VC-17: GM = 36.4 dB" in html


@pytest.mark.slow
def test_commands_page_lists_every_verb(site):
    from click import Context

    from workbench.cli.main import cli

    html = (site / "commands" / "index.html").read_text()
    for verb in cli.list_commands(Context(cli)):
        assert f"workbench {verb}" in html, verb


def test_readme_fits_on_a_screen_or_two_and_links_exist():
    text = README.read_text()
    assert len(text.splitlines()) < 250
    for target in re.findall(r"\]\(([^)#]+)\)", text):
        if not target.startswith("http"):
            assert (ROOT / target).exists(), target


def _tour() -> list[list[str]]:
    block = README.read_text().split("## A short tour", 1)[1].split("```sh\n", 1)[1].split("```", 1)[0]
    return [shlex.split(line, comments=True) for line in block.splitlines() if line.strip()]


def test_readme_tour_writes_only_into_out():
    """Each path the tour writes is under out/, and out/ is ignored (the tour leaves `git status`
    clean; run by hand from a fresh clone for issue 20)."""
    commands = _tour()
    assert len(commands) >= 8
    for argv in commands:
        assert argv[0] == ".venv/bin/workbench", argv
        for i, arg in enumerate(argv):
            if arg in WRITES and argv[1] != "aeroelastic" or arg == "--out":
                assert argv[i + 1].startswith("out/"), argv
            if arg == "--baseline":
                assert argv[i + 1].startswith("out/") or argv[i + 1] == "last", argv
            assert "--record" not in argv or "--history" in argv, argv
    assert "/out/" in (ROOT / ".gitignore").read_text().splitlines()
