"""Installing the workbench (issue 20 item 5).

- ``tasks.py`` installs per command what that command needs: ``report`` the package alone,
  ``test`` the test extra; a current stamp of a set, or of a set that includes it, installs
  nothing (pip is not run at all).
- Dask is the optional ``dask`` extra: without ``distributed`` a ``--scheduler`` is one line
  naming the extra (exit 2), and every other command runs.
- The built wheel installs into a fresh virtual environment and runs outside the repository
  (the dependencies come from this interpreter's environment, through a ``.pth`` file, so the
  test needs no package index).
"""

from __future__ import annotations

import importlib.util
import os
import subprocess
import sys
import tomllib
import venv
from pathlib import Path

import pytest
from conftest import ROOT, SUBPROCESS_LIMIT

from workbench.errors import InputError


def _tasks():
    spec = importlib.util.spec_from_file_location("tasks", ROOT / "tasks.py")
    module = importlib.util.module_from_spec(spec)
    spec.loader.exec_module(module)
    return module


@pytest.fixture
def tasks(tmp_path, monkeypatch):
    t = _tasks()
    monkeypatch.setattr(t, "VENV", tmp_path / ".venv")
    monkeypatch.setattr(t, "BIN", tmp_path / ".venv" / "bin")
    (tmp_path / ".venv" / "bin").mkdir(parents=True)
    (tmp_path / ".venv" / "bin" / "python").write_text("")
    calls: list[list[str]] = []
    monkeypatch.setattr(t.subprocess, "run", lambda cmd, **kw: calls.append(list(cmd)))
    t.calls = calls
    return t


def test_report_installs_the_package_without_extras(tasks):
    tasks.ensure_venv(tasks.NEEDS["report"])
    install = tasks.calls[-1]
    assert install[-2:] == ["-e", str(tasks.ROOT)]  # no [test]: no test tools
    assert "--quiet" not in install  # pip's lines are the progress
    assert (tasks.VENV / ".installed-base").exists()


def test_stamps_per_extras_set(tasks):
    tasks.ensure_venv("test")
    assert tasks.calls[-1][-1] == f"{tasks.ROOT}[test]"
    n = len(tasks.calls)
    tasks.ensure_venv("")  # test includes the package alone: nothing to install
    tasks.ensure_venv("docs")  # ... and the docs extra
    tasks.ensure_venv("test")
    assert len(tasks.calls) == n
    (tasks.VENV / ".installed-test").write_text("another pyproject\n")  # pyproject.toml changed
    tasks.ensure_venv("")
    assert tasks.calls[-1][-1] == str(tasks.ROOT) and len(tasks.calls) > n


def test_the_test_extra_carries_every_optional_extra():
    project = tomllib.loads((ROOT / "pyproject.toml").read_text())["project"]
    extras = project["optional-dependencies"]
    assert {"jsbsim", "dask", "docs", "test"} <= set(extras)
    assert "fq-workbench[jsbsim,dask,docs]" in extras["test"]
    assert not any(d.startswith("dask") for d in project["dependencies"])


def test_scheduler_without_dask_names_the_extra(monkeypatch):
    from workbench import distributed

    monkeypatch.setitem(sys.modules, "distributed", None)  # import distributed -> ImportError
    with pytest.raises(InputError) as err:
        distributed.check_scheduler("tcp://127.0.0.1:8786")
    assert "pip install 'fq-workbench[dask]'" in str(err.value) and "--scheduler" in str(err.value)
    # the command line: one line, exit 2, nothing else needed
    from workbench.cli import main

    assert main(["sweep", "navion", "--condition", "nominal", "--vary", "speed=150ft/s:250ft/s:2",
                 "--scheduler", "tcp://127.0.0.1:8786"]) == 2


def test_no_module_imports_dask_at_import_time():
    """Every import of dask / distributed stays inside a function (the extra is optional)."""
    import ast

    for path in (ROOT / "workbench").rglob("*.py"):
        for node in ast.parse(path.read_text()).body:
            names = [a.name for a in node.names] if isinstance(node, ast.Import) else (
                [node.module or ""] if isinstance(node, ast.ImportFrom) else [])
            assert not any(n.split(".")[0] in ("dask", "distributed") for n in names), path


@pytest.mark.slow
def test_wheel_installs_in_a_fresh_venv(tmp_path):
    """pip install of the built wheel into a new virtual environment; `workbench check navion`
    from a folder outside the repository (the data folders come from the wheel)."""
    wheels = tmp_path / "dist"
    subprocess.run([sys.executable, "-m", "pip", "wheel", "--no-deps", "--no-build-isolation", "-q", "-w",
                    str(wheels), str(ROOT)], check=True, capture_output=True, timeout=SUBPROCESS_LIMIT)
    env_dir = tmp_path / "venv"
    venv.EnvBuilder(with_pip=False).create(env_dir)
    python = env_dir / ("Scripts/python.exe" if os.name == "nt" else "bin/python")
    site = subprocess.run([str(python), "-c", "import sysconfig; print(sysconfig.get_path('purelib'))"],
                          capture_output=True, text=True, check=True).stdout.strip()
    deps = [p for p in sys.path if p.endswith("site-packages")]  # numpy, scipy, ... of this environment
    Path(site, "zz_test_deps.pth").write_text("\n".join(deps) + "\n")
    wheel = next(wheels.glob("*.whl"))
    subprocess.run([sys.executable, "-m", "pip", "--python", str(python), "install", "--no-deps", "--no-index",
                    "-q", str(wheel)], check=True, capture_output=True, timeout=SUBPROCESS_LIMIT)
    away = tmp_path / "elsewhere"
    away.mkdir()
    env = {k: v for k, v in os.environ.items() if k != "PYTHONPATH"}
    script = env_dir / ("Scripts/workbench.exe" if os.name == "nt" else "bin/workbench")
    r = subprocess.run([str(script), "check", "navion", "--json", "navion.json"], cwd=away, env=env,
                       capture_output=True, text=True, timeout=SUBPROCESS_LIMIT)
    assert r.returncode == 0, r.stderr
    assert (away / "navion.json").exists()
    where = subprocess.run([str(python), "-c", "import workbench; print(workbench.__file__)"], cwd=away, env=env,
                           capture_output=True, text=True, check=True).stdout
    assert where.startswith(site) and str(ROOT) not in where
    # a notebook-style script on the documented API alone: load, check, frames, sweep, report;
    # its check is the command's JSON byte for byte
    notebook = (
        "import workbench\n"
        "ac = workbench.load_aircraft('navion')\n"
        "results = workbench.check(ac)\n"
        "open('api.json', 'w').write(results.to_json())\n"
        "frame = results.findings_frame()\n"
        "assert {'requirement', 'status', 'level', 'value', 'unit', 'page'} <= set(frame.columns)\n"
        "assert len(frame) == sum(len(c['findings']) for c in results.to_dict()['conditions'])\n"
        "assert len(results.metrics_frame()) > 0\n"
        "sw = workbench.sweep(ac, 'nominal-ND', 'speed=150ft/s:250ft/s:3')\n"
        "assert len(sw.table()) == 3\n"
        "rep = workbench.report(ac, 'reports')\n"
        "print([f.html.name for f in rep.files])\n"
    )
    r = subprocess.run([str(python), "-c", notebook], cwd=away, env=env, capture_output=True, text=True,
                       timeout=SUBPROCESS_LIMIT)
    assert r.returncode == 0, r.stderr
    assert (away / "api.json").read_bytes() == (away / "navion.json").read_bytes()
    assert "navion.html" in r.stdout
