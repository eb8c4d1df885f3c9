"""Autopilot modes (``autopilot_mode:``) and the engage logic of Roskam Part II §11.4 /
Appendix E ("the autopilot must be designed so that conflicting modes cannot be selected by
the pilot"): the mode catalogue (workbench/data/autopilot_modes.yaml) is validated hard, every
conflict rule refuses its pair on a minimal aircraft file with one line naming the file, the
condition, both loops, both modes and the rule (exit code 2 through the CLI, nothing written),
a compatible set loads, and mis-tagged loops are refused naming the key.

The expected pairs below are written out by hand (not read from the catalogue), so a rule
dropped or a mode moved between groups in the YAML fails here.
"""

from __future__ import annotations

import itertools
from pathlib import Path

import pytest
import yaml
from conftest import DB

from workbench.aircraft.autopilot import MODES_FILE, engaged_modes, load_modes, memberships
from workbench.aircraft.loader import parse_aircraft
from workbench.aircraft.loops import INPUT_AXIS, SURFACE_AXIS
from workbench.cli import main
from workbench.errors import InputError

CAT = load_modes()

#: Roskam §11.4's catalogue and Appendix E's annunciators: the modes the brief asks for
EXPECTED_MODES = {
    "pitch_attitude_hold", "altitude_hold", "vertical_speed_hold", "airspeed_hold", "mach_hold", "glideslope_hold",
    "flare", "control_stick_steering", "bank_angle_hold", "heading_hold", "localizer_hold", "turn_rate_hold",
    "yaw_damper", "pitch_damper", "roll_damper", "autothrottle",
}
#: the annunciators Appendix E (Century 2000) prints, for the modes they name
BOOK_ANNUNCIATORS = {"altitude_hold": "ALT", "glideslope_hold": "GS", "yaw_damper": "YD", "heading_hold": "HDG",
                     "localizer_hold": "NAV/APR", "control_stick_steering": "CWS"}

#: (mode, mode) -> the rule that refuses them together
CONFLICTS = {
    ("altitude_hold", "glideslope_hold"): "vertical_path",
    ("altitude_hold", "vertical_speed_hold"): "vertical_path",
    ("glideslope_hold", "flare"): "vertical_path",
    ("altitude_hold", "mach_hold"): "vertical_path",
    ("altitude_hold", "airspeed_hold"): "vertical_path",
    ("airspeed_hold", "mach_hold"): "vertical_path",
    ("pitch_attitude_hold", "altitude_hold"): "pitch_command",
    ("pitch_attitude_hold", "control_stick_steering"): "pitch_command",
    ("control_stick_steering", "glideslope_hold"): "pitch_command",
    ("heading_hold", "localizer_hold"): "lateral_path",
    ("bank_angle_hold", "heading_hold"): "lateral_path",
    ("turn_rate_hold", "bank_angle_hold"): "lateral_path",
    ("autothrottle", "airspeed_hold"): "speed",
    ("autothrottle", "mach_hold"): "speed",
}
COMPATIBLE = [
    ("yaw_damper", "altitude_hold"), ("autothrottle", "altitude_hold"), ("autothrottle", "glideslope_hold"),
    ("autothrottle", "flare"), ("glideslope_hold", "localizer_hold"), ("pitch_damper", "altitude_hold"),
    ("yaw_damper", "heading_hold"), ("roll_damper", "bank_angle_hold"), ("pitch_damper", "control_stick_steering"),
    ("yaw_damper", "roll_damper"), ("altitude_hold", "heading_hold"),
]

#: a loop that each mode may close with the inputs the loader knows today (the first signal of
#: the mode's list that is a loop input, driving the mode's first surface)
GAIN = {"u": "-0.002 rad/(ft/s)", "h": "-0.0002 rad/ft", "theta": 0.3, "q": 0.3, "nz": "0.01 rad/g_load",
        "alpha": 0.1, "r": 0.5, "beta": 0.1, "p": 0.1, "phi": 0.2,
        # path signals (a *_error loop gets a beam, :func:`_loop`)
        "gamma": 0.1, "hdot": "0.002 rad/(ft/s)", "mach": 0.5, "psi": 0.2,
        "glideslope_deviation": "-0.0002 rad/ft", "glideslope_error": -1.0,
        "localizer_deviation": "0.0002 rad/ft", "localizer_error": 1.0}


def _loop(mode: str, name: str | None = None) -> dict:
    spec = CAT.modes[mode]
    signal = next(s for s in spec.signals if s in INPUT_AXIS)
    loop = {"name": name or mode, "input": signal, "surface": spec.surfaces[0], "gain": GAIN[signal],
            "autopilot_mode": mode}
    if signal.endswith("_error"):  # glideslope_error, localizer_error measure against a beam
        loop["beam"] = {"angle": "2.5 deg", "distance": "20000 ft"}
    return loop


def _file(tmp_path: Path, sas: list[dict]) -> Path:
    """The 747 approach condition alone (it has a throttle), with ``sas``."""
    data = yaml.safe_load((DB / "boeing-747-roskam.yaml").read_text())
    data["conditions"] = [c for c in data["conditions"] if c["id"] == "approach"]
    data["conditions"][0]["sas"] = sas
    p = tmp_path / "modes.yaml"
    p.write_text(yaml.safe_dump(data, sort_keys=False))
    return p


def _load(tmp_path: Path, sas: list[dict]):
    p = _file(tmp_path, sas)
    return parse_aircraft(p.read_text(), str(p))


def test_the_catalogue_holds_the_book_modes_and_annunciators():
    assert set(CAT.modes) == EXPECTED_MODES
    for mode, text in BOOK_ANNUNCIATORS.items():
        assert CAT.modes[mode].annunciator == text
        assert CAT.modes[mode].annunciator_basis == "book"
    assert "conflicting modes cannot be selected" in CAT.principle.text
    assert "§11.4" in CAT.principle.source and "Appendix E" in CAT.principle.source
    # every grouping goes beyond the book's one sentence: marked engineering practice, with a reason
    assert {r.id for r in CAT.conflicts} == {"vertical_path", "pitch_command", "lateral_path", "speed"}
    assert all(r.basis == "engineering_practice" and r.reason and r.source for r in CAT.conflicts)
    for spec in CAT.modes.values():
        assert all(SURFACE_AXIS[s] == spec.axis for s in spec.surfaces)


@pytest.mark.parametrize(("pair", "rule"), sorted(CONFLICTS.items()))
def test_conflicting_pairs_and_their_rule(pair, rule):
    a, b = pair
    assert CAT.rule_for(a, b).id == rule
    assert CAT.rule_for(b, a).id == rule


@pytest.mark.parametrize("pair", COMPATIBLE)
def test_compatible_pairs(pair):
    assert CAT.rule_for(*pair) is None


def test_no_other_pair_conflicts():
    """The groups refuse exactly the pairs they hold: any pair not listed above is compatible
    unless both modes share a group (checked against the hand-written table where it speaks)."""
    for a, b in itertools.combinations(sorted(CAT.modes), 2):
        rule = CAT.rule_for(a, b)
        listed = CONFLICTS.get((a, b)) or CONFLICTS.get((b, a))
        if listed is not None:
            assert rule is not None and rule.id == listed
        if (a, b) in COMPATIBLE or (b, a) in COMPATIBLE:
            assert rule is None
        assert CAT.rule_for(a, a) is None


@pytest.mark.parametrize("rule", [r.id for r in CAT.conflicts])
def test_every_rule_fires_on_a_minimal_file(tmp_path, capsys, rule):
    a, b = next(pair for pair, r in CONFLICTS.items() if r == rule)
    sas = [_loop(a, f"{a} loop"), _loop(b, f"{b} loop")]
    path = _file(tmp_path, sas)
    out = tmp_path / "out.json"
    code = main(["check", str(path), "--json", str(out)])
    err = capsys.readouterr().err.strip()
    assert code == 2
    assert not out.exists() and not list(tmp_path.glob(".out.json*"))
    assert "Traceback" not in err
    line = err.splitlines()[-1] if err else ""
    with pytest.raises(InputError) as info:
        parse_aircraft(path.read_text(), str(path))
    msg = str(info.value)
    assert "\n" not in msg
    for part in (str(path), "condition 'approach'", "key 'sas'", f"'{a} loop'", f"'{b} loop'", a, b,
                 f"rule {rule!r}", CAT.rule_for(a, b).rule, "engineering practice"):
        assert part in msg, part
    assert msg in line  # the CLI prints the loader's line


def test_report_refuses_too_and_writes_nothing(tmp_path, capsys):
    path = _file(tmp_path, [_loop("altitude_hold"), _loop("airspeed_hold")])
    out = tmp_path / "report"
    assert main(["report", str(path), "--out", str(out)]) == 2
    assert not out.exists() or not any(out.iterdir())
    assert "vertical-path" in capsys.readouterr().err


def test_a_compatible_set_loads(tmp_path):
    """Yaw damper + altitude hold (a cascade: its attitude loop untagged) + autothrottle."""
    sas = [
        {"name": "yaw damper", "input": "r", "surface": "rudder", "gain": 0.5, "washout": "3 s",
         "autopilot_mode": "yaw_damper"},
        {"name": "attitude hold", "input": "theta", "surface": "elevator", "gain": 0.5, "actuator": "20 1/s"},
        {"name": "altitude hold", "input": "h", "target": "attitude hold", "gain": "-0.0005 rad/ft",
         "autopilot_mode": "altitude_hold"},
        {"name": "autothrottle", "input": "u", "surface": "throttle", "gain": "-0.02 rad/(ft/s)",
         "actuator": "20 1/s", "sensor": "1 s", "autopilot_mode": "autothrottle"},
    ]
    loops = _load(tmp_path, sas).condition("approach").sas
    assert memberships(loops) == {"yaw damper": ("yaw_damper",), "attitude hold": ("altitude_hold",),
                                  "altitude hold": ("altitude_hold",), "autothrottle": ("autothrottle",)}
    modes = engaged_modes(loops)
    assert [m.mode for m in modes] == ["yaw_damper", "altitude_hold", "autothrottle"]
    alt = modes[1]
    assert alt.outer == ("altitude hold",) and alt.chains["altitude hold"] == ("altitude hold", "attitude hold")
    assert alt.spec.annunciator == "ALT"


def test_tagging_the_inner_loop_with_a_conflicting_mode_says_how(tmp_path):
    sas = [
        {"name": "attitude hold", "input": "theta", "surface": "elevator", "gain": 0.5,
         "autopilot_mode": "pitch_attitude_hold"},
        {"name": "altitude hold", "input": "h", "target": "attitude hold", "gain": "-0.0005 rad/ft",
         "autopilot_mode": "altitude_hold"},
    ]
    with pytest.raises(InputError, match=r"rule 'pitch_command'.*inner loop belongs to its outer loop's mode"):
        _load(tmp_path, sas)
    # a damper below an attitude hold is compatible: the inner loop keeps its own mode
    sas[0] = {**sas[0], "input": "q", "autopilot_mode": "pitch_damper"}
    sas[1] = {**sas[1], "input": "theta", "gain": 0.5, "autopilot_mode": "pitch_attitude_hold"}
    loops = _load(tmp_path, sas).condition("approach").sas
    assert memberships(loops) == {"attitude hold": ("pitch_damper",), "altitude hold": ("pitch_attitude_hold",)}


@pytest.mark.parametrize(
    ("patch", "parts"),
    [
        ({"autopilot_mode": "altitude_hld"}, ["loop 'x'", "autopilot_mode: 'altitude_hld'", "did you mean 'altitude_hold'"]),
        ({"autopilot_mode": "ALT"}, ["autopilot_mode: 'ALT'", "did you mean 'altitude_hold'", "annunciator"]),
        ({"autopilot_mode": "APR", "input": "phi", "surface": "aileron", "gain": 0.1}, ["did you mean 'localizer_hold'"]),
        ({"autopilot_mode": "altitude_hold", "input": "u", "gain": "-0.001 rad/(ft/s)"},
         ["loop 'x' (autopilot_mode altitude_hold)", "input: 'u' is not a signal", "altitude hold"]),
        ({"autopilot_mode": "airspeed_hold", "input": "u", "surface": "throttle", "gain": "-0.001 rad/(ft/s)"},
         ["surface: 'throttle' is not a surface", "airspeed hold"]),
        ({"autopilot_mode": "yaw_damper", "input": "r", "surface": "aileron", "gain": 0.1},
         ["surface: 'aileron'", "yaw damper"]),
    ],
)
def test_mis_tagged_loops_are_refused_naming_the_key(tmp_path, patch, parts):
    loop = {"name": "x", "input": "h", "surface": "elevator", "gain": "-0.0002 rad/ft", **patch}
    with pytest.raises(InputError) as info:
        _load(tmp_path, [loop])
    msg = str(info.value)
    assert "\n" not in msg and "condition 'approach'" in msg and "key 'sas'" in msg
    for part in parts:
        assert part in msg, part


def test_an_inner_loop_inherits_the_mode_and_its_signals_are_checked(tmp_path):
    sas = [
        {"name": "alpha loop", "input": "alpha", "surface": "elevator", "gain": 0.1},
        {"name": "altitude hold", "input": "h", "target": "alpha loop", "gain": "-0.0005 rad/ft",
         "autopilot_mode": "altitude_hold"},
    ]
    with pytest.raises(InputError, match=r"loop 'alpha loop' \(inner loop of 'altitude hold', so of its mode "
                                         r"altitude_hold\): input: 'alpha' is not a signal"):
        _load(tmp_path, sas)
    sas[0]["autopilot_mode"] = "pitch_damper"  # tagged, it is its own mode (compatible)
    assert memberships(_load(tmp_path, sas).condition("approach").sas)["alpha loop"] == ("pitch_damper",)


def test_aircraft_level_conflicts_are_refused(tmp_path):
    data = yaml.safe_load((DB / "boeing-747-roskam.yaml").read_text())
    data["sas"] = [_loop("bank_angle_hold"), _loop("heading_hold")]
    with pytest.raises(InputError, match=r"key 'sas': loops 'bank_angle_hold' \(bank_angle_hold, ROL\) and "
                                         r"'heading_hold' \(heading_hold, HDG\) .*rule 'lateral_path'"):
        parse_aircraft(yaml.safe_dump(data, sort_keys=False), "ac.yaml")


def test_the_embedded_autothrottle_is_tagged():
    from workbench.aircraft.loader import load_aircraft

    ac = load_aircraft(DB / "boeing-747-roskam.yaml")
    assert [m.mode for m in engaged_modes(ac.condition("approach").sas)] == ["autothrottle"]


@pytest.mark.parametrize(
    ("edit", "key", "text"),
    [
        (lambda d: d["modes"]["yaw_damper"].update(signals=["r", "q"]), "modes.yaw_damper",
         "'q' is longitudinal but the mode is lateral"),
        (lambda d: d["modes"]["flare"].update(signals=["h", "hdt"]), "modes.flare", "did you mean 'hdot'"),
        (lambda d: d["modes"]["autothrottle"].update(surfaces=["rudder"]), "modes.autothrottle", "'rudder' is lateral"),
        (lambda d: d["conflicts"][0]["modes"].append("altitude_hld"), None, "did you mean 'altitude_hold'"),
        (lambda d: d["conflicts"][1].update(modes=["flare"]), "conflicts.1.modes", "at least two modes"),
        (lambda d: d["modes"]["roll_damper"].update(colour="red"), "modes.roll_damper.colour", "Extra inputs"),
        (lambda d: d["modes"]["heading_hold"].update(annunciator_basis="folklore"), "modes.heading_hold.annunciator_basis",
         "book"),
        (lambda d: d.update(version=2), "version", "1"),
    ],
)
def test_a_bad_catalogue_names_its_file_and_key(tmp_path, edit, key, text):
    data = yaml.safe_load(MODES_FILE.read_text())
    edit(data)
    p = tmp_path / "modes.yaml"
    p.write_text(yaml.safe_dump(data, sort_keys=False))
    with pytest.raises(InputError) as info:
        load_modes(p)
    msg = str(info.value)
    assert str(p) in msg and text in msg and "\n" not in msg
    if key is not None:
        assert f"key {key!r}" in msg
