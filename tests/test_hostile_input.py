"""Inputs not taken on trust (issue 12 items 9-12, issue 13 items 1-4 and 7).

Bare numbers of dimensional keys, files whose numbers contradict each other, hostile YAML
(deep nesting, alias bombs, duplicate keys, surrogates, NUL, huge scalars), non-regular
files, and physically impossible or implausible data: each is refused with one line naming
the file and the key (exit 2, nothing written), or warned in the results and on stderr.
"""

from __future__ import annotations

import json
import math
import os
from pathlib import Path

import pytest
from conftest import DB

from workbench.aircraft.loader import MAX_FILE_BYTES, load_aircraft, parse_aircraft
from workbench.cli import main
from workbench.errors import MAX_MESSAGE, InputError

GOOD = (DB / "nt-33a.yaml").read_text()


def _sub(old: str, new: str, count: int = -1, text: str = GOOD) -> str:
    assert old in text, old
    return text.replace(old, new, count)


def _top(extra: str, text: str = GOOD) -> str:
    """``extra`` YAML inserted at the top level, before ``conditions:``."""
    return _sub("conditions:\n", extra + "conditions:\n", 1, text)


def _write(tmp_path: Path, text: str, name: str = "nt-33a.yaml") -> Path:
    p = tmp_path / name
    p.write_text(text, encoding="utf-8", errors="surrogatepass")
    return p


def _refused(tmp_path: Path, capsys, text: str, *needles: str) -> str:
    path = _write(tmp_path, text)
    out = tmp_path / "out.json"
    code = main(["check", str(path), "--json", str(out)])
    err = capsys.readouterr().err
    assert code == 2, err
    assert not out.exists()
    assert "Traceback" not in err
    assert err.startswith("error: ") and err.count("\n") == 1, repr(err)
    assert str(path) in err
    for n in needles:
        assert n in err, f"{n!r} not in {err!r}"
    return err


def _warnings_of(tmp_path: Path, capsys, text: str) -> tuple[list[str], str]:
    """Load and check: (every condition's warnings in the results, stderr)."""
    path = _write(tmp_path, text)
    out = tmp_path / "out.json"
    code = main(["check", str(path), "--json", str(out)])
    err = capsys.readouterr().err
    assert code == 0, err
    doc = json.loads(out.read_text())
    return [w for c in doc["conditions"] for w in c["warnings"]], err


# ------------------------------------------------------------ units (issue 12 item 9)


def test_bare_speed_is_refused_naming_key_and_dimension(tmp_path, capsys):
    _refused(tmp_path, capsys, _sub("speed: 228 ft/s", "speed: 69.5", 1), "'FC1'", "'speed'", "a speed", "no unit")


def test_bare_geometry_is_refused(tmp_path, capsys):
    text = _sub("geometry: {S: 234.8 ft^2, b: 37.54 ft, cbar: 6.72 ft}", "geometry: {S: 21.8, b: 11.4, cbar: 2}")
    _refused(tmp_path, capsys, text, "'geometry.S'", "an area", "default_units: us-customary")


def test_bare_angle_is_refused(tmp_path, capsys):
    _refused(tmp_path, capsys, _sub("alpha: 2.2 deg", "alpha: 2.2", 1), "'trim.alpha'", "an angle", "no unit")


def test_a_quoted_plain_angle_is_refused_like_a_bare_one(tmp_path, capsys):
    """'2.2' (a string) on an angle key: pint reads it dimensionless and an angle is
    dimensionless to pint, so it once loaded as 2.2 rad; it is the plain number 2.2."""
    _refused(tmp_path, capsys, _sub("alpha: 2.2 deg", "alpha: '2.2'", 1), "'trim.alpha'", "an angle", "no unit")


def test_a_quoted_plain_angle_takes_the_declared_unit():
    from workbench.units import BARE_NUMBERS, to_internal

    token = BARE_NUMBERS.set(True)
    try:
        assert to_internal("0.3", "deg", "rad") == pytest.approx(math.radians(0.3), rel=1e-15)
        assert to_internal(0.3, "deg", "rad") == to_internal("0.3", "deg", "rad")
        assert to_internal("0.3", "1/deg", "1/rad") == pytest.approx(0.3 * 180 / math.pi, rel=1e-15)
        assert to_internal("0.3 rad", "deg", "rad") == 0.3  # a unit written is the unit
    finally:
        BARE_NUMBERS.reset(token)


def test_declared_default_units_take_bare_numbers():
    bare = _sub("speed: 228 ft/s", "speed: 228")
    bare = _sub("geometry: {S: 234.8 ft^2, b: 37.54 ft, cbar: 6.72 ft}", "geometry: {S: 234.8, b: 37.54, cbar: 6.72}", 1, bare)
    with pytest.raises(InputError):
        parse_aircraft(bare, "x.yaml")
    declared = parse_aircraft("default_units: us-customary\n" + bare, "x.yaml")
    reference = parse_aircraft(GOOD, "x.yaml")
    assert declared.S == reference.S and declared.conditions[0].V == reference.conditions[0].V


def test_only_the_documented_declaration_is_accepted(tmp_path, capsys):
    _refused(tmp_path, capsys, "default_units: si\n" + GOOD, "'default_units'", "us-customary")


def test_derivatives_keep_their_contract_units():
    # the embedded file writes every derivative as a plain number: it loads without a declaration
    ac = parse_aircraft(GOOD, "x.yaml")
    assert ac.conditions[0].dimensional["M_q"] == -0.694


# ------------------------------------------------ consistency (issue 12 item 10)


def _si_mistake() -> str:
    """The issue's example: a speed meant in m/s, written bare under the declaration."""
    text = "default_units: us-customary\n" + GOOD
    text = _sub("    speed: 228 ft/s\n    mach: 0.204\n    qbar: 61.7 lbf/ft^2\n", "    speed: 69.5\n", -1, text)
    return text


def test_cl_against_weight_refused_above_50_percent_with_the_likely_mistake(tmp_path, capsys):
    _refused(tmp_path, capsys, _si_mistake(), "'FC1-ND'", "'aero.CL'", "0.813", "8.7", "m/s")


def test_cl_a_little_off_warns_in_results_and_on_stderr(tmp_path, capsys):
    warned, err = _warnings_of(tmp_path, capsys, _sub("      CL: 0.813", "      CL: 0.9"))
    assert any("trim CL 0.9" in w and "W cos(gamma)/(qbar S)" in w for w in warned), warned
    assert "warning:" in err and "'FC1-ND'" in err


def test_embedded_cl_within_5_percent_is_silent(tmp_path, capsys):
    warned, err = _warnings_of(tmp_path, capsys, GOOD)
    assert warned == [] and "warning" not in err


def test_qbar_far_from_isa_is_refused(tmp_path, capsys):
    _refused(tmp_path, capsys, _sub("qbar: 61.7 lbf/ft^2", "qbar: 6.17 lbf/ft^2", 1), "'FC1'", "'qbar'", "61.", "6.17")


def test_mach_far_from_speed_is_refused(tmp_path, capsys):
    _refused(tmp_path, capsys, _sub("mach: 0.204", "mach: 0.7", 1), "'FC1'", "'mach'", "0.7", "0.204")


def test_list_does_not_warn_about_conditions_it_does_not_analyse(capsys):
    # the 747 FC6 q-bar warning was printed by every command, `list` included
    assert main(["list"]) == 0
    assert "warning" not in capsys.readouterr().err


# ------------------------------------------------------ messages (issue 12 item 11)


def test_weight_in_kg_says_weight_is_a_force(tmp_path, capsys):
    _refused(tmp_path, capsys, _sub("weight: 11800 lbf", "weight: 5352 kg", 1), "'weight'", "is a force", "mass:")


def test_angle_message_names_an_angle(tmp_path, capsys):
    err = _refused(tmp_path, capsys, _sub("alpha: 2.2 deg", "alpha: 2.2 m", 1), "'trim.alpha'", "expected an angle")
    assert "dimensionless" not in err


def test_more_problems_point_to_validate_which_lists_them_all(tmp_path, capsys):
    text = _sub("speed: 228 ft/s", "speed: 228")  # two conditions
    text = _sub("weight: 11800 lbf", "weight: 5352 kg", -1, text)
    err = _refused(tmp_path, capsys, text, "more problems", "workbench validate")
    path = tmp_path / "nt-33a.yaml"
    assert main(["validate", str(path), "nt-33a"]) == 2
    out = capsys.readouterr().out.splitlines()
    errors = [line for line in out if line.startswith("error: ")]
    assert len(errors) == 4, out
    assert {"'speed'" in e or "'weight'" in e for e in errors} == {True}
    assert out[-1].endswith("valid (2 conditions, 0 warnings)"), out
    assert err.count("error:") == 1


def test_validate_of_good_files_exits_0(capsys):
    assert main(["validate", str(DB / "nt-33a.yaml"), "navion"]) == 0
    assert "error" not in capsys.readouterr().out


def test_a_long_bad_value_is_quoted_by_a_prefix(tmp_path, capsys):
    err = _refused(tmp_path, capsys, _sub("phase: PA", "phase: " + "P" * 100_000, 1), "'phase'", "characters")
    assert len(err) < MAX_MESSAGE + 10


def test_nul_gives_one_line(tmp_path, capsys):
    _refused(tmp_path, capsys, _sub("name: Calspan NT-33A", 'name: "Calspan\\0NT-33A"'), "'name'", "NUL")
    line = GOOD.splitlines().index("name: Calspan NT-33A") + 1  # line 10 of the embedded file
    _refused(tmp_path, capsys, _sub("name: Calspan NT-33A", "name: Calspan\0NT-33A"), f"line {line}")


# -------------------------------------------------- reused embedded id (item 12)


def test_reused_embedded_id_with_other_content_warns(tmp_path, capsys):
    warned, err = _warnings_of(tmp_path, capsys, _sub("      M_q: -0.694", "      M_q: -0.9"))
    assert any("embedded aircraft" in w and "sha256" in w for w in warned), warned
    assert "embedded aircraft" in err


def test_identical_copy_of_an_embedded_file_does_not_warn(tmp_path, capsys):
    warned, _err = _warnings_of(tmp_path, capsys, GOOD)
    assert warned == []


# --------------------------------------------------- hostile YAML (issue 13 items 1, 2, 4)


def test_deep_nesting_is_refused(tmp_path, capsys):
    _refused(tmp_path, capsys, _top("notes: " + "[" * 1000 + "]" * 1000 + "\n"), "'notes", "nested")
    _refused(tmp_path, capsys, _top("notes: " + "{a: " * 1000 + "1" + "}" * 1000 + "\n"), "nested")


def test_wrapped_conditions_with_a_bad_condition_name_it(tmp_path, capsys):
    body = GOOD[GOOD.index("conditions:\n") + len("conditions:\n") :]
    body = "\n".join("  " + line if line else line for line in body.splitlines()) + "\n"
    body = _sub("      M_q: -0.694", "      M_q: lots", 1, body)
    text = GOOD[: GOOD.index("conditions:\n")] + "conditions:\n  estimated: wrapped\n  value:\n" + body
    _refused(tmp_path, capsys, text, "'FC1'", "dimensional.M_q")


def test_tiny_speed_is_refused_not_divided_by(tmp_path, capsys):
    _refused(tmp_path, capsys, _sub("speed: 228 ft/s\n    mach: 0.204\n    qbar: 61.7 lbf/ft^2", "speed: 1e-300 ft/s", 1),
             "'FC1'", "'speed'", "dynamic pressure")


@pytest.mark.parametrize("key", ["name", "id", "description"])
def test_lone_surrogate_is_refused_at_load(tmp_path, capsys, key):
    line = {"name": "name: Calspan NT-33A", "id": "id: nt-33a", "description": "    description: sea level"}[key]
    head, _sep, value = line.partition(": ")
    _refused(tmp_path, capsys, _sub(line, f'{head}: "{value}\\ud800"', 1), "surrogate", key)


def test_alias_bomb_is_refused(tmp_path, capsys):
    bomb = "lol: &l0 [x, x, x, x, x, x, x, x, x]\n"
    for i in range(1, 10):
        bomb += f"lol{i}: &l{i} [" + ", ".join([f"*l{i - 1}"] * 9) + "]\n"
    _refused(tmp_path, capsys, _top(bomb), "alias")


def test_recursive_alias_is_refused(tmp_path, capsys):
    _refused(tmp_path, capsys, _top("notes: &loop [1, *loop]\n"), "recursive")


def test_long_quantity_string_is_refused(tmp_path, capsys):
    _refused(tmp_path, capsys, _sub("speed: 228 ft/s", "speed: " + "1" * 20_000 + " ft/s", 1), "'speed'", "characters")


def test_huge_scalar_is_refused(tmp_path, capsys):
    _refused(tmp_path, capsys, _top("notes: " + "a" * 30_000 + "\n"), "'notes'", "characters")


def test_duplicate_key_is_refused(tmp_path, capsys):
    text = _sub("    weight: 11800 lbf\n", "    weight: -5 lbf\n    weight: 11800 lbf\n", 1)
    _refused(tmp_path, capsys, text, "duplicate key 'weight'", "'FC1'")


def test_duplicate_key_in_a_flow_mapping_is_refused(tmp_path, capsys):
    _refused(tmp_path, capsys, _sub("{alpha: 2.2 deg,", "{alpha: 2.2 deg, alpha: 3 deg,", 1), "duplicate key 'alpha'")


def test_dev_zero_is_refused(capsys):
    code = main(["check", "/dev/zero"])
    err = capsys.readouterr().err
    assert code == 2 and "not a regular file" in err and err.count("\n") == 1


@pytest.mark.skipif(not hasattr(os, "mkfifo"), reason="no FIFOs here")
def test_fifo_is_refused_without_blocking(tmp_path, capsys):
    fifo = tmp_path / "nt-33a.yaml"
    os.mkfifo(fifo)
    code = main(["check", str(fifo)])
    err = capsys.readouterr().err
    assert code == 2 and "FIFO" in err


def test_directory_is_refused(tmp_path, capsys):
    (tmp_path / "d.yaml").mkdir()
    assert main(["check", str(tmp_path / "d.yaml")]) == 2
    assert "not a regular file" in capsys.readouterr().err


def test_oversized_file_is_refused(tmp_path, capsys):
    _refused(tmp_path, capsys, GOOD + "#" * (MAX_FILE_BYTES + 1) + "\n", "bytes")


# --------------------------------------------------- absurd data (issue 13 item 3)

_CONTROLS = "controls:\n  aileron: {max: 20 deg}\n  elevator: {max_up: 20 deg, max_down: 15 deg, feel: {force_per_deflection: 3 lbf/deg}}\n"
_EXTRAS = _CONTROLS + "limits: {n_limit: 7.33}\nspeeds: {Vs: 110 kt, Vmax: 500 kt}\nengines:\n  - {id: one, y: 0 ft, thrust: 5000 lbf}\n"

IMPOSSIBLE = {
    "negative drag": (_sub("      CD: 0.135", "      CD: -0.5"), ["'FC1-ND'", "'aero.CD'", "negative"]),
    "aileron travel 400 deg": (_top(_sub("max: 20 deg", "max: 400 deg", 1, _EXTRAS)), ["aileron.max", "90 deg"]),
    "stall above the maximum speed": (_top(_sub("Vs: 110 kt", "Vs: 600 kt", 1, _EXTRAS)), ["speeds", "Vs", "Vmax"]),
    "zero speed": (_sub("speed: 228 ft/s", "speed: 0 ft/s", 1), ["'speed'", "positive"]),
    "negative weight": (_sub("weight: 11800 lbf", "weight: -1 lbf", 1), ["'weight'", "positive"]),
    "zero inertia": (_sub("Iyy: 20700 slug*ft^2", "Iyy: 0 slug*ft^2"), ["inertia.Iyy", "positive"]),
    "trim alpha 89.9 deg": (_sub("alpha: 2.2 deg", "alpha: 89.9 deg", 1), ["'trim.alpha'", "80 deg"]),
    "Mach 50": (_sub("mach: 0.204", "mach: 50", 1), ["'mach'", "50"]),
    "NaN weight": (_sub("weight: 11800 lbf", "weight: nan lbf", 1), ["'weight'", "finite"]),
}


@pytest.mark.parametrize("name", sorted(IMPOSSIBLE))
def test_impossible_data_is_refused(name, tmp_path, capsys):
    text, needles = IMPOSSIBLE[name]
    _refused(tmp_path, capsys, text, *needles)


IMPLAUSIBLE = {
    "aileron travel 60 deg": (_sub("max: 20 deg", "max: 60 deg", 1, _EXTRAS), "controls.aileron.max"),
    "elevator feel 1e-9 lbf/deg": (_sub("3 lbf/deg", "1e-9 lbf/deg", 1, _EXTRAS), "force_per_deflection"),
    "n_limit 1e6": (_sub("n_limit: 7.33", "n_limit: 1e6", 1, _EXTRAS), "limits.n_limit"),
    "thrust 1e14 lbf": (_sub("thrust: 5000 lbf", "thrust: 1e14 lbf", 1, _EXTRAS), "thrust / weight"),
    "stall speed 0.5 kt": (_sub("Vs: 110 kt", "Vs: 0.5 kt", 1, _EXTRAS), "speeds.Vs"),
}


@pytest.mark.parametrize("name", sorted(IMPLAUSIBLE))
def test_implausible_data_is_warned_in_the_results(name, tmp_path, capsys):
    extra, needle = IMPLAUSIBLE[name]
    warned, err = _warnings_of(tmp_path, capsys, _top(extra))
    assert any(needle in w and "plausible" in w for w in warned), warned
    assert needle in err


def test_implausible_values_that_contradict_the_lift_are_refused(tmp_path, capsys):
    # S = 1e-6 ft^2, weight 1 lbf, CL_alpha -5, inertias 1e-3: refused or warned, never graded silently
    for old, new in (
        ("S: 234.8 ft^2", "S: 1e-6 ft^2"),
        ("weight: 11800 lbf", "weight: 1 lbf"),
    ):
        _refused(tmp_path, capsys, _sub(old, new), "'aero.CL'", "contradicts")
    warned, _err = _warnings_of(tmp_path, capsys, _sub("      CL_alpha: 5.22", "      CL_alpha: -5"))
    assert any("CL_alpha" in w for w in warned)
    text = _sub("Ixx: 12700 slug*ft^2, Iyy: 20700 slug*ft^2, Izz: 32001 slug*ft^2, Ixz: 480 slug*ft^2",
                "Ixx: 1e-3 slug*ft^2, Iyy: 1e-3 slug*ft^2, Izz: 1e-3 slug*ft^2, Ixz: 0 slug*ft^2")
    warned, _err = _warnings_of(tmp_path, capsys, text)
    assert any("inertia.Ixx" in w and "gyration" in w for w in warned), warned


def test_load_aircraft_raises_only_input_error(tmp_path):
    with pytest.raises(InputError):
        load_aircraft(_write(tmp_path, _top("notes: " + "[" * 5000 + "]" * 5000 + "\n")))
