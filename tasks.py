#!/usr/bin/env python3
"""Set-up and the two commands of the README, with nothing but Python >= 3.11 installed.

    python3 tasks.py report   # the main job on the embedded database
    python3 tasks.py test     # the test suite, on every core (extra arguments go to pytest)
    python3 tasks.py lint     # ruff and mypy
    python3 tasks.py docs     # the documentation site into site/ (mkdocs build --strict)
    python3 tasks.py screenshot   # docs/report-nt-33a.png, the README's picture (needs Chromium)

Each command first makes sure ``.venv`` exists and holds what that command needs: ``report``
and ``screenshot`` the package alone, ``docs`` the package with its ``docs`` extra, ``test``
and ``lint`` the ``test`` extra (the test tools and every optional extra). What is installed
is stamped per extras set (``.venv/.installed-<set>``, the hash of pyproject.toml), so a
command re-installs only when pyproject.toml changed or it needs more than is there; pip's
own lines show the progress.
"""

from __future__ import annotations

import hashlib
import os
import subprocess
import sys
import venv
from pathlib import Path

ROOT = Path(__file__).resolve().parent
VENV = ROOT / ".venv"
BIN = VENV / ("Scripts" if os.name == "nt" else "bin")
#: what each command installs: the extras set of the package (``""``: the package alone)
NEEDS = {"report": "", "screenshot": "", "docs": "docs", "test": "test", "lint": "test"}
#: the sets each set includes (the ``test`` extra pulls in every other one)
INCLUDES = {"": {""}, "docs": {"", "docs"}, "test": {"", "docs", "test"}}


def _python() -> Path:
    return BIN / ("python.exe" if os.name == "nt" else "python")


def _stamp(extras: str) -> Path:
    return VENV / f".installed-{extras or 'base'}"


def ensure_venv(extras: str = "") -> None:
    """``.venv`` with this package and ``extras`` installed (editable), unless a current stamp
    of that set, or of a set that includes it, says they are there already."""
    if sys.version_info < (3, 11):  # noqa: UP036 (this script runs before the venv exists)
        sys.exit(f"Python >= 3.11 is required, this is {sys.version.split()[0]}")
    want = hashlib.sha256((ROOT / "pyproject.toml").read_bytes()).hexdigest()
    current = [e for e, inside in INCLUDES.items() if extras in inside and _stamp(e).exists()]
    if _python().exists() and any(_stamp(e).read_text().strip() == want for e in current):
        return
    what = f"the workbench with its '{extras}' extra" if extras else "the workbench (no test tools)"
    steps = 2 if _python().exists() else 3
    step = 1
    if not _python().exists():
        print(f"[{step}/{steps}] creating .venv ...", flush=True)
        venv.EnvBuilder(with_pip=True).create(VENV)
        step += 1
    print(f"[{step}/{steps}] upgrading pip in .venv ...", flush=True)
    pip = [str(_python()), "-m", "pip", "install", "--disable-pip-version-check"]
    subprocess.run([*pip, "--quiet", "--upgrade", "pip"], check=True)
    print(f"[{step + 1}/{steps}] installing {what} into .venv (pip's lines follow) ...", flush=True)
    target = f"{ROOT}[{extras}]" if extras else str(ROOT)
    subprocess.run([*pip, "--progress-bar", "on", "-e", target], check=True)
    _stamp(extras).write_text(want + "\n")  # a stale stamp of another set stays stale: its hash differs
    print("done: .venv is ready", flush=True)


def run(*cmd: str, env: dict[str, str] | None = None) -> int:
    return subprocess.run(list(cmd), cwd=ROOT, env={**os.environ, **(env or {})}).returncode


def main(argv: list[str]) -> int:
    if not argv or argv[0] not in NEEDS:
        print(__doc__)
        return 2
    task, rest = argv[0], argv[1:]
    ensure_venv(NEEDS[task])
    if task == "report":
        return run(str(BIN / "workbench"), "report", "--all", "--out", "reports", *rest)
    if task == "screenshot":
        return screenshot()
    if task == "docs":
        # (Material's banner about MkDocs 2 off: the build's own warnings are what counts)
        return run(str(BIN / "mkdocs"), "build", "--strict", "--site-dir", "site", *rest,
                   env={"NO_MKDOCS_2_WARNING": "1"})
    if task == "test":
        workers = [] if any(a.startswith("-n") for a in rest) else ["-n", "auto"]  # 2 cores on CI
        return run(str(_python()), "-m", "pytest", *workers, *rest)
    return run(str(BIN / "ruff"), "check", "workbench", "tests", "benchmarks", "tasks.py") or run(
        str(BIN / "mypy"), "workbench"
    )


def screenshot() -> int:
    """The first screen of the NT-33A report, as the README shows it."""
    import shutil
    import tempfile

    browser = next((b for b in ("chromium", "chromium-browser", "google-chrome") if shutil.which(b)), None)
    if browser is None:
        print("screenshot: Chromium is not installed (apt-get install chromium)", file=sys.stderr)
        return 2
    with tempfile.TemporaryDirectory() as tmp:
        env = {**os.environ, "SOURCE_DATE_EPOCH": os.environ.get("SOURCE_DATE_EPOCH", "1765670400")}
        rc = subprocess.run(
            [str(BIN / "workbench"), "report", "nt-33a", "--out", tmp, "--format", "html", "-q"], cwd=ROOT, env=env
        ).returncode
        if rc:
            return rc
        shot = ROOT / "docs" / "report-nt-33a.png"
        cmd = [browser, "--headless", "--no-sandbox", "--disable-gpu", "--disable-background-networking"]
        cmd += ["--hide-scrollbars", f"--screenshot={shot}", "--window-size=1280,2400"]
        rc = subprocess.run([*cmd, Path(tmp, "nt-33a.html").as_uri()], capture_output=True, env=env).returncode
        print(f"wrote {shot}" if rc == 0 else "screenshot: Chromium failed")
        return rc


if __name__ == "__main__":
    sys.exit(main(sys.argv[1:]))
