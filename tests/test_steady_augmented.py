"""Steady-state metrics of augmented aircraft (metrics._steady_view).

A loop enters a steady state through gain * H(0) * (its input's steady value). Washed-out
loops, loops whose input is zero in that steady state (speed in a constant-speed pull-up;
roll and yaw rate in straight flight) and the throttle in a throttle-fixed test leave the
bare airframe's value, exactly; any other loop makes the metric not evaluated, with the
loop named, rather than a value that silently ignores (or half-includes) it.
"""

from __future__ import annotations

import dataclasses
from pathlib import Path

import yaml
from conftest import DB

from workbench.aircraft.loader import load_aircraft
from workbench.metrics.registry import compute_metrics
from workbench.modes.analysis import analyse_condition


def _with_loop(tmp_path: Path, stem: str, cid: str, loop: dict) -> Path:
    raw = yaml.safe_load((DB / f"{stem}.yaml").read_text())
    cond = next(c for c in raw["conditions"] if c["id"] == cid)
    cond["sas"] = [loop]
    path = tmp_path / f"{stem}.yaml"
    path.write_text(yaml.safe_dump(raw, sort_keys=False))
    return path


def _bare(path: Path, cid: str):
    ac = load_aircraft(path)
    return ac, dataclasses.replace(ac.condition(cid), sas=None)


def _metrics(path: Path, cid: str) -> dict:
    ac = load_aircraft(path)
    return compute_metrics(analyse_condition(ac, ac.condition(cid)))


def test_pitch_damper_without_washout_is_not_evaluated_with_washout_is_bare(tmp_path):
    bare = _metrics(DB / "boeing-747-100.yaml", "FC5")["elevator_per_g"]
    assert bare.value is not None
    damper = {"name": "pitch damper", "input": "q", "surface": "elevator", "gain": 0.5, "actuator": "20 1/s"}
    m = _metrics(_with_loop(tmp_path, "boeing-747-100", "FC5", damper), "FC5")
    assert m["elevator_per_g"].value is None and "pitch damper" in m["elevator_per_g"].reason
    assert "closed-loop steady-state solution" in m["elevator_per_g"].reason
    washed = _metrics(_with_loop(tmp_path, "boeing-747-100", "FC5", {**damper, "washout": "2 s"}), "FC5")
    assert washed["elevator_per_g"].value == bare.value
    # the dynamic metrics are the closed loop's: the damper changes the short period
    assert m["short_period.zeta"].value != _metrics(DB / "boeing-747-100.yaml", "FC5")["short_period.zeta"].value


def test_speed_loop_leaves_constant_speed_manoeuvres_bare(tmp_path):
    """An airspeed-to-elevator loop: zero input in a constant-speed pull-up (bare, exactly),
    but it acts in the throttle-fixed speed-stability test (not evaluated)."""
    bare = _metrics(DB / "boeing-747-100.yaml", "FC5")
    loop = {"name": "speed hold", "input": "u", "surface": "elevator", "gain": 0.001}
    m = _metrics(_with_loop(tmp_path, "boeing-747-100", "FC5", loop), "FC5")
    assert m["elevator_per_g"].value == bare["elevator_per_g"].value
    assert m["speed_stability.force_gradient"].value is None
    assert "speed hold" in m["speed_stability.force_gradient"].reason
    # a throttle loop is held open by the throttle-fixed definition: the reason is the bare one
    throttle = _metrics(DB / "boeing-747-roskam.yaml", "approach")
    bare_rk = compute_metrics(analyse_condition(*_bare(DB / "boeing-747-roskam.yaml", "approach")))
    assert throttle["speed_stability.force_gradient"].reason == bare_rk["speed_stability.force_gradient"].reason


def test_engine_out_with_a_yaw_damper_is_bare_and_with_sideslip_feedback_not_evaluated(tmp_path):
    bare = _metrics(DB / "cessna-310.yaml", "approach")
    assert bare["engine_out.vmc"].value is not None
    yaw_damper = {"name": "yaw damper", "input": "r", "surface": "rudder", "gain": 0.5, "actuator": "10 1/s"}
    m = _metrics(_with_loop(tmp_path, "cessna-310", "approach", yaw_damper), "approach")
    for k in ("engine_out.vmc", "engine_out.phi0.delta_r", "engine_out.phi5.beta", "engine_out.bank"):
        assert m[k].value == bare[k].value, k  # r = 0 in steady straight flight
    beta = {"name": "sideslip feedback", "input": "beta", "surface": "rudder", "gain": -0.5}
    m = _metrics(_with_loop(tmp_path, "cessna-310", "approach", beta), "approach")
    assert m["engine_out.vmc"].value is None and "sideslip feedback" in m["engine_out.vmc"].reason
    assert m["roll_performance.time_to_bank_30"].value is not None  # dynamic: closed loop
