#!/usr/bin/env python3
"""Set-up and the two commands of the README, with nothing but Python >= 3.11 installed.

    python3 tasks.py report   # the main job on the embedded database
    python3 tasks.py test     # the test suite, on every core (extra arguments go to pytest)
    python3 tasks.py lint     # ruff and mypy
    python3 tasks.py screenshot   # docs/report-nt-33a.png, the README's picture (needs Chromium)

Each command first makes sure ``.venv`` exists and holds this package with its test
extras, re-installing when pyproject.toml changed.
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
STAMP = VENV / ".installed"


def _python() -> Path:
    return BIN / ("python.exe" if os.name == "nt" else "python")


def ensure_venv() -> None:
    if sys.version_info < (3, 11):  # noqa: UP036 (this script runs before the venv exists)
        sys.exit(f"Python >= 3.11 is required, this is {sys.version.split()[0]}")
    want = hashlib.sha256((ROOT / "pyproject.toml").read_bytes()).hexdigest()
    if STAMP.exists() and STAMP.read_text().strip() == want and _python().exists():
        return
    if not _python().exists():
        print("creating .venv ...", flush=True)
        venv.EnvBuilder(with_pip=True).create(VENV)
    print("installing the workbench and its test tools into .venv ...", flush=True)
    pip = [str(_python()), "-m", "pip", "install", "--quiet", "--disable-pip-version-check"]
    subprocess.run([*pip, "--upgrade", "pip"], check=True)
    subprocess.run([*pip, "-e", f"{ROOT}[test]"], check=True)
    STAMP.write_text(want + "\n")


def run(*cmd: str) -> int:
    return subprocess.run(list(cmd), cwd=ROOT).returncode


def main(argv: list[str]) -> int:
    if not argv or argv[0] not in ("report", "test", "lint", "screenshot"):
        print(__doc__)
        return 2
    ensure_venv()
    task, rest = argv[0], argv[1:]
    if task == "report":
        return run(str(BIN / "workbench"), "report", "--all", "--out", "reports", *rest)
    if task == "screenshot":
        return screenshot()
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
