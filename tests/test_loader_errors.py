"""Bad input: one clear message naming file, condition and key; exit 2; no traceback; no output."""

from __future__ import annotations

from pathlib import Path

import pytest
from conftest import DB

from workbench.aircraft.loader import load_aircraft
from workbench.cli import main
from workbench.errors import InputError

GOOD = (DB / "nt-33a.yaml").read_text()


def _write(tmp_path: Path, text: str, name: str = "nt-33a.yaml") -> Path:
    p = tmp_path / name
    p.write_text(text)
    return p


def _run_check(tmp_path: Path, path: Path, capsys) -> tuple[int, str]:
    out = tmp_path / "out.json"
    code = main(["check", str(path), "--json", str(out)])
    err = capsys.readouterr().err
    assert not out.exists(), "a failed run must not leave an output file"
    assert not list(tmp_path.glob(".out.json*")), "no temporary file may be left behind"
    assert "Traceback" not in err
    return code, err


def _sub(old: str, new: str, count: int = 1) -> str:
    assert old in GOOD, old
    return GOOD.replace(old, new, count)


# (mutated text, substrings the message must contain)
CASES = {
    "yaml syntax": (_sub("    phase: PA\n", "    phase: [PA\n"), ["nt-33a.yaml", "line", "YAML syntax error"]),
    "empty file": ("", ["nt-33a.yaml", "empty"]),
    "comment only": ("# nothing here\n", ["nt-33a.yaml", "empty"]),
    "not a mapping": ("- a\n- b\n", ["nt-33a.yaml", "mapping"]),
    "scalar document": ("42\n", ["nt-33a.yaml", "mapping"]),
    "unknown key with suggestion": (
        _sub("      M_q: -0.694", "      M_qq: -0.694"),
        ["'FC1'", "dimensional.M_qq", "unknown key", "did you mean 'M_q'"],
    ),
    "unknown top-level key": (_sub("name: Calspan NT-33A", "nmae: Calspan NT-33A"), ["'nmae'", "did you mean 'name'"]),
    "unknown aero key": (
        _sub("      Cl_p: -0.57", "      Clp: -0.57"),
        ["'FC1-ND'", "aero.Clp", "did you mean 'Cl_p'"],
    ),
    "missing required top-level": (_sub("class: IV ", "# class: IV "), ["'class'", "missing required value"]),
    "missing stability derivative": (_sub("      M_q: -0.694\n", ""), ["'FC1'", "dimensional", "M_q"]),
    "missing aero stability derivative": (_sub("      Cn_r: -0.16\n", ""), ["'FC1-ND'", "aero", "Cn_r"]),
    "missing weight": (_sub("    weight: 11800 lbf\n", ""), ["'FC1'", "weight"]),
    "missing trim": (
        _sub("    trim: {alpha: 2.2 deg, gamma: 0 deg}\n", "", 1),
        ["'FC1'", "'trim'", "missing required value"],
    ),
    "missing speed": (_sub("    speed: 228 ft/s\n    mach: 0.204\n", ""), ["'FC1'", "speed", "mach"]),
    "wrong dimension": (_sub("S: 234.8 ft^2", "S: 375 ft"), ["'geometry.S'", "is a length", "expected an area"]),
    "wrong dimension in condition": (
        _sub("    speed: 228 ft/s", "    speed: 228 ft"),
        ["'FC1'", "'speed'", "is a length; expected a speed"],
    ),
    "unparseable unit": (
        _sub("    altitude: 0 ft", "    altitude: 0 furlongz"),
        ["'FC1'", "'altitude'", "cannot parse"],
    ),
    "nan": (_sub("      X_u: -0.0391", "      X_u: .nan"), ["'FC1'", "dimensional.X_u", "not a finite number"]),
    "inf": (_sub("      CL: 0.813", "      CL: .inf"), ["'FC1-ND'", "aero.CL", "not a finite number"]),
    "text number": (
        _sub("      Z_w: -0.936", "      Z_w: minus point nine"),
        ["'FC1'", "dimensional.Z_w", "cannot parse"],
    ),
    "boolean number": (_sub("      Z_w: -0.936", "      Z_w: yes"), ["'FC1'", "dimensional.Z_w"]),
    "negative weight": (_sub("    weight: 11800 lbf", "    weight: -11800 lbf"), ["'FC1'", "'weight'", "positive"]),
    "zero mass": (_sub("    weight: 11800 lbf", "    mass: 0 slug"), ["'FC1'", "'mass'", "positive"]),
    "negative inertia": (_sub("Ixx: 12700", "Ixx: -12700"), ["'FC1'", "inertia.Ixx", "positive"]),
    "impossible inertia": (_sub("Ixz: 480 slug*ft^2}", "Ixz: 25000 slug*ft^2}"), ["'FC1'", "inertia", "Ixx*Izz"]),
    "duplicate condition": (_sub("  - id: FC1-ND", "  - id: FC1"), ["duplicate condition id 'FC1'"]),
    "unknown class": (_sub("class: IV ", "class: V "), ["'class'", "unknown MIL-F-8785C class 'V'"]),
    "unknown phase": (
        _sub("    phase: PA", "    phase: PX"),
        ["'FC1'", "'phase'", "unknown MIL-F-8785C flight phase 'PX'", "did you mean 'PA'"],
    ),
    "no derivatives": (
        GOOD[: GOOD.index("    dimensional:")] + GOOD[GOOD.index("  - id: FC1-ND") :],
        ["'FC1'", "no dynamics"],
    ),
    "both derivative forms": (
        _sub("    dimensional:\n", GOOD[GOOD.index("    aero:\n") :] + "    dimensional:\n"),
        ["'FC1'", "not aero and dimensional"],
    ),
    "unknown axes": (_sub("      axes: body\n", "      axes: wind\n"), ["'FC1'", "dimensional.axes", "'wind'"]),
    "primed missing": (_sub("      primed: true\n", ""), ["'FC1'", "dimensional.primed"]),
    "basis unknown": (
        _sub("basis: [MIL-F-8785C", "basis: [MIL-F-8785D"),
        ["'basis", "MIL-F-8785D", "did you mean 'MIL-F-8785C'"],
    ),
    "id not stem": (_sub("id: nt-33a", "id: nt33"), ["'id'", "stem"]),
    "conditions not a list": (GOOD[: GOOD.index("conditions:")] + "conditions: 5\n", ["'conditions'", "list"]),
    "condition not a mapping": (
        GOOD[: GOOD.index("conditions:")] + "conditions:\n  - FC1\n",
        ["condition '#1'", "mapping"],
    ),
    "alpha out of range": (_sub("trim: {alpha: 2.2 deg", "trim: {alpha: 95 deg", 1), ["'FC1'", "trim.alpha"]),
    "geometry cbar missing for aero": (_sub(", cbar: 6.72 ft}", "}"), ["'FC1-ND'", "geometry.cbar"]),
    "starred side force wrong unit": (
        _sub("      Y_dr: 0.0295 1/s", "      Y_dr: 0.0295 ft"),
        ["'FC1'", "Y_dr", "1/s"],
    ),
}


@pytest.mark.parametrize("name", sorted(CASES))
def test_bad_input_is_rejected(name, tmp_path, capsys):
    text, needles = CASES[name]
    path = _write(tmp_path, text)
    code, err = _run_check(tmp_path, path, capsys)
    assert code == 2, err
    assert err.startswith("error: "), err
    assert err.count("\n") == 1, f"one line expected: {err!r}"
    assert str(path) in err
    for n in needles:
        assert n in err, f"{n!r} not in {err!r}"


def test_yaml_syntax_error_names_the_line(tmp_path, capsys):
    lines = GOOD.splitlines(keepends=True)
    n = next(i for i, line in enumerate(lines) if line.strip() == "phase: PA")
    lines[n] = "    phase: [PA\n"
    path = _write(tmp_path, "".join(lines))
    with pytest.raises(InputError) as exc:
        load_aircraft(path)
    assert exc.value.line is not None and abs(exc.value.line - (n + 1)) <= 2


def test_key_error_names_the_line(tmp_path):
    path = _write(tmp_path, _sub("      M_q: -0.694", "      M_qq: -0.694"))
    n = GOOD.splitlines().index("      M_q: -0.694") + 1
    with pytest.raises(InputError) as exc:
        load_aircraft(path)
    assert exc.value.line == n


def test_missing_file(tmp_path, capsys):
    code = main(["check", str(tmp_path / "nope.yaml")])
    err = capsys.readouterr().err
    assert code == 2 and "no such file" in err and "Traceback" not in err


def test_unknown_embedded_id(capsys):
    code = main(["check", "nt-33"])
    err = capsys.readouterr().err
    assert code == 2 and "did you mean 'nt-33a'" in err


def test_not_utf8(tmp_path, capsys):
    path = tmp_path / "nt-33a.yaml"
    path.write_bytes(b"id: \xff\xfe\n")
    code, err = _run_check(tmp_path, path, capsys)
    assert code == 2 and "UTF-8" in err


def test_qbar_far_from_isa_warns(tmp_path, capsys):
    path = _write(tmp_path, _sub("    qbar: 61.7 lbf/ft^2", "    qbar: 70 lbf/ft^2"))
    code = main(["check", str(path), "--json", str(tmp_path / "o.json")])
    err = capsys.readouterr().err
    assert code == 0
    assert "warning:" in err and "'FC1'" in err and "ISA" in err


def test_qbar_close_to_isa_is_silent(tmp_path, capsys):
    code = main(["check", str(DB / "nt-33a.yaml"), "--json", str(tmp_path / "o.json")])
    assert code == 0 and "warning" not in capsys.readouterr().err


def test_existing_output_survives_a_failed_run(tmp_path, capsys):
    out = tmp_path / "out.json"
    out.write_text("previous results\n")
    path = _write(tmp_path, "")
    assert main(["check", str(path), "--json", str(out)]) == 2
    assert out.read_text() == "previous results\n"
