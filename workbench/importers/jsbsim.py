"""Import a JSBSim aircraft: trim, linearize, and write an aircraft file.

``jsbsim`` (the Python wheel, an optional extra: ``pip install fq-workbench[jsbsim]``) is
loaded lazily. For each requested speed the model is set up (altitude, true or
calibrated airspeed, flaps, gear, fuel for a requested weight), its engines are started,
it is trimmed in straight and level flight (``do_simple_trim`` 1, the full trim) and
linearized with ``FGLinearization``. The aircraft file gets one condition per speed with
a ``state_space`` block (see :mod:`workbench.aircraft.state_space`); geometry, weight and inertias
come from the model, control travels from its flight-control system, engine positions
and full-throttle thrust from its propulsion system.

JSBSim linearizes against *normalised* commands (``DaCmd`` etc., -1..1). The importer
measures how far each surface moves per unit command (integration suspended, so the
actuators settle at once) and writes the input columns per radian of surface deflection
with the travel at full command as ``controls.*.max``, so the checks see the same
quantities as for derivative data.

Trim failures become a :class:`TrimError` naming the axis JSBSim could not trim, the
residual accelerations and what to try. ``nonlinear_roll`` runs JSBSim itself through a
full-aileron step for the roll-performance cross-check.
"""

from __future__ import annotations

import contextlib
import math
import os
import re
import tempfile
import xml.etree.ElementTree as ET
from collections.abc import Iterator
from dataclasses import dataclass, field
from pathlib import Path
from typing import Any

import numpy as np

from workbench.errors import WorkbenchError

__all__ = [
    "Point",
    "TrimError",
    "ImportedCondition",
    "EngineOutTrim",
    "import_conditions",
    "aircraft_yaml",
    "available_models",
    "engine_out_trim",
]

KT = 1.6878098571011957  # ft/s per knot

#: JSBSim state names -> canonical state names (others are written lower-cased)
STATE_NAMES = {
    "Vt": "u",
    "Alpha": "alpha",
    "Theta": "theta",
    "Q": "q",
    "Beta": "beta",
    "Phi": "phi",
    "P": "p",
    "R": "r",
    "Psi": "psi",
    "Latitude": "latitude",
    "Longitude": "longitude",
    "Alt": "altitude",
}
STATE_UNITS = {"rev/min": "rpm", "ft/s": "ft/s", "rad": "rad", "rad/s": "rad/s", "ft": "ft"}
#: JSBSim input -> (workbench input, command property, candidate surface-position properties)
INPUTS = {
    "ThtlCmd": ("throttle", None, ()),
    "DaCmd": ("aileron", "fcs/aileron-cmd-norm", ("fcs/left-aileron-pos-rad", "fcs/aileron-pos-rad")),
    "DeCmd": ("elevator", "fcs/elevator-cmd-norm", ("fcs/elevator-pos-rad",)),
    "DrCmd": ("rudder", "fcs/rudder-cmd-norm", ("fcs/rudder-pos-rad",)),
}
ACCELERATIONS = {
    "udot": ("accelerations/udot-ft_sec2", "ft/s^2"),
    "vdot": ("accelerations/vdot-ft_sec2", "ft/s^2"),
    "wdot": ("accelerations/wdot-ft_sec2", "ft/s^2"),
    "pdot": ("accelerations/pdot-rad_sec2", "rad/s^2"),
    "qdot": ("accelerations/qdot-rad_sec2", "rad/s^2"),
    "rdot": ("accelerations/rdot-rad_sec2", "rad/s^2"),
}
ADVICE = {
    "udot": "the thrust cannot balance the drag: try a lower speed, gear up or flaps up, or check that the "
    "engines start (JSBSim reports the throttle as ineffective)",
    "wdot": "the lift cannot balance the weight within the angle-of-attack range: try a higher speed, more flap, "
    "or a lower weight",
    "qdot": "the elevator cannot balance the pitching moment: try another speed or flap setting",
    "vdot": "the side force cannot be balanced: check for asymmetric thrust or a lateral c.g. offset",
    "pdot": "the aileron cannot balance the rolling moment (propeller torque, asymmetric thrust)",
    "rdot": "the rudder cannot balance the yawing moment (asymmetric thrust, p-factor)",
}


class TrimError(WorkbenchError):
    """JSBSim could not trim the model at a requested point."""


@dataclass(frozen=True)
class Point:
    altitude_ft: float
    speed_kt: float
    calibrated: bool = False
    flaps: float | None = None  # flap command, 0..1
    gear_down: bool | None = None
    weight_lbf: float | None = None

    @property
    def id(self) -> str:
        kind = "kcas" if self.calibrated else "ktas"
        tag = f"h{self.altitude_ft:g}ft-v{self.speed_kt:g}{kind}"
        if self.flaps:
            tag += f"-flaps{self.flaps:g}"
        if self.gear_down:
            tag += "-gear"
        return tag


@dataclass
class ImportedCondition:
    point: Point
    trim: dict[str, float]  # altitude ft, speed ft/s, mach, qbar lbf/ft^2, alpha rad, gamma rad, weight lbf
    inertia: dict[str, float]
    states: list[str]
    state_units: list[str]
    inputs: list[str]
    input_units: list[str]
    A: np.ndarray
    B: np.ndarray
    controls: dict[str, Any]
    engines: list[dict[str, Any]]
    roll: dict[str, Any] | None = None
    notes: list[str] = field(default_factory=list)


def _jsbsim():
    try:
        import jsbsim
    except ImportError:
        raise WorkbenchError(
            "JSBSim is not installed: `.venv/bin/pip install jsbsim` (or install the workbench with the 'jsbsim' extra)"
        ) from None
    jsbsim.FGJSBBase().debug_lvl = 0  # no banner
    return jsbsim


@contextlib.contextmanager
def _captured_stdout() -> Iterator[list[str]]:
    """Collect what JSBSim's C++ code prints on file descriptor 1 (it bypasses sys.stdout)."""
    lines: list[str] = []
    with tempfile.TemporaryFile(mode="w+b") as tmp:
        saved = os.dup(1)
        try:
            os.dup2(tmp.fileno(), 1)
            yield lines
        finally:
            os.dup2(saved, 1)
            os.close(saved)
            tmp.seek(0)
            lines.extend(tmp.read().decode("utf-8", "replace").splitlines())


def available_models(root: str | None = None) -> list[str]:
    base = Path(root) if root else Path(_jsbsim().get_default_root_dir())
    folder = base / "aircraft"
    return sorted(p.name for p in folder.iterdir() if (p / f"{p.name}.xml").exists()) if folder.is_dir() else []


def _load(model: str, root: str | None):
    jsbsim = _jsbsim()
    fdm = jsbsim.FGFDMExec(root)
    _CATALOGUES.pop(id(fdm), None)  # an id can be reused once an earlier FDM is gone
    with _captured_stdout():
        ok = False
        with contextlib.suppress(Exception):
            ok = bool(fdm.load_model(model))
    if not ok:
        import difflib

        where = root or "the jsbsim wheel"
        near = difflib.get_close_matches(model, available_models(root), n=3)
        hint = f"; did you mean {', '.join(near)}?" if near else ""
        raise WorkbenchError(f"JSBSim could not load the model {model!r} from {where}{hint}")
    return fdm


def _set_point(fdm, p: Point) -> None:
    fdm["ic/h-sl-ft"] = p.altitude_ft
    fdm["ic/vc-kts" if p.calibrated else "ic/vt-kts"] = p.speed_kt
    fdm["ic/gamma-deg"] = 0.0
    if p.flaps is not None:
        fdm["fcs/flap-cmd-norm"] = p.flaps
    if p.gear_down is not None:
        fdm["gear/gear-cmd-norm"] = 1.0 if p.gear_down else 0.0
        fdm["gear/gear-pos-norm"] = 1.0 if p.gear_down else 0.0
    if p.weight_lbf is not None:
        _set_weight(fdm, p.weight_lbf)


def _set_weight(fdm, weight: float) -> None:
    """Reach ``weight`` by scaling the fuel in every tank (between empty and full)."""
    fdm.run_ic()
    tanks = [i for i in range(64) if _has(fdm, f"propulsion/tank[{i}]/contents-lbs")]
    fuel = sum(fdm[f"propulsion/tank[{i}]/contents-lbs"] for i in tanks)
    capacity = sum(_capacity(fdm, i) for i in tanks)
    dry = fdm["inertia/weight-lbs"] - fuel
    if capacity <= 0 or not dry <= weight <= dry + capacity:
        raise WorkbenchError(
            f"--weight {weight:g} lbf: the model weighs {dry:.0f} lbf without fuel and "
            f"{dry + capacity:.0f} lbf with full tanks; the importer sets the weight with fuel only"
        )
    share = (weight - dry) / capacity
    for i in tanks:
        fdm[f"propulsion/tank[{i}]/contents-lbs"] = share * _capacity(fdm, i)


def _capacity(fdm, i: int) -> float:
    """Tank capacity (lbs): JSBSim exposes it only as the full-tank percentage of the contents."""
    pct = fdm[f"propulsion/tank[{i}]/pct-full"]
    return fdm[f"propulsion/tank[{i}]/contents-lbs"] * 100.0 / pct if pct > 0 else 0.0


_CATALOGUES: dict[int, set[str]] = {}


def _has(fdm, prop: str) -> bool:
    names = _CATALOGUES.get(id(fdm))
    if names is None:
        names = _CATALOGUES[id(fdm)] = {c.split(" ")[0] for c in fdm.get_property_catalog()}
    return prop in names or prop.replace("[0]", "") in names


def _trim(fdm, model: str, p: Point, jsbsim) -> None:
    fdm.run_ic()
    fdm["propulsion/set-running"] = -1
    with _captured_stdout() as said:
        failed = None
        try:
            fdm["simulation/do_simple_trim"] = 1
        except jsbsim.TrimFailureError as exc:
            failed = exc
    if failed is None:
        return
    text = " ".join(said)
    axes = re.findall(r"(\w+dot) doesn't appear to be trimmable", text) or [a for a in ACCELERATIONS if a in text]
    residual = ", ".join(f"{k} {fdm[prop]:+.3g} {unit}" for k, (prop, unit) in ACCELERATIONS.items())
    what = ", ".join(dict.fromkeys(axes)) or "no axis named by JSBSim"
    advice = "; ".join(ADVICE[a] for a in dict.fromkeys(axes) if a in ADVICE) or (
        "try another speed, flap setting or weight"
    )
    raise TrimError(
        f"JSBSim could not trim {model} at {p.altitude_ft:g} ft, {p.speed_kt:g} kt "
        f"{'CAS' if p.calibrated else 'TAS'} (straight and level): not trimmable: {what}. "
        f"Residual accelerations at the last iterate: {residual}. Suggestion: {advice}."
    )


def _surface_gain(fdm, cmd: str, candidates: tuple[str, ...]) -> tuple[str, float, float, float]:
    """(position property, rad per unit command, position at -1, at +1), integration suspended."""
    pos = next((c for c in candidates if _has(fdm, c)), None)
    if pos is None:
        raise WorkbenchError(f"the model has none of {', '.join(candidates)}; cannot scale the {cmd} input")
    base = fdm[cmd]
    values = []
    for v in (-1.0, 1.0):
        fdm[cmd] = v
        fdm.run()
        values.append(fdm[pos])
    fdm[cmd] = base
    fdm.run()
    lo, hi = values
    return pos, (hi - lo) / 2.0, lo, hi


def _engines(fdm, path: Path) -> list[dict[str, Any]]:
    """Engine positions (ft from the c.g., y positive right) and full-throttle thrust (lbf)."""
    root = ET.parse(path).getroot()
    n = fdm.get_propulsion().get_num_engines()
    out = []
    locations = []
    for eng in root.iter("engine"):
        loc = eng.find("thruster/location")
        if loc is None:
            continue
        scale = 1.0 / 12.0 if (loc.get("unit") or "IN").upper() == "IN" else 1.0 / 0.3048
        locations.append(float((loc.findtext("y") or "0").strip()) * scale)
    cg_y = fdm["inertia/cg-y-in"] / 12.0
    throttles = [fdm[f"fcs/throttle-cmd-norm[{i}]"] for i in range(n)]
    for i in range(n):
        fdm[f"fcs/throttle-cmd-norm[{i}]"] = 1.0
    fdm.run()
    fdm.get_propulsion().get_steady_state()
    thrust = [fdm[f"propulsion/engine[{i}]/thrust-lbs"] for i in range(n)]
    for i in range(n):
        fdm[f"fcs/throttle-cmd-norm[{i}]"] = throttles[i]
    fdm.run()
    fdm.get_propulsion().get_steady_state()
    for i in range(min(n, len(locations))):
        out.append({"id": str(i + 1), "y": locations[i] - cg_y, "thrust": thrust[i]})
    return out


def _linearize(fdm, jsbsim) -> tuple[list[str], list[str], list[str], np.ndarray, np.ndarray]:
    lin = jsbsim.FGLinearization(fdm)
    A, B, _C, _D = lin.state_space
    states = [STATE_NAMES.get(s, re.sub(r"^Rpm(\d+)$", r"rpm_\1", s).lower()) for s in lin.x_names]
    units = [STATE_UNITS.get(u, u) for u in lin.x_units]
    return states, units, list(lin.u_names), np.array(A, dtype=float), np.array(B, dtype=float)


def nonlinear_roll(fdm, gain: float, duration: float = 8.0, dt: float = 0.05) -> dict[str, Any]:
    """Bank angle after a full right-aileron step from the trim, JSBSim itself (rudder fixed)."""
    fdm.resume_integration()
    if fdm.get_delta_t() == 0:  # FGLinearization leaves the step suspended; resume restores 0
        fdm.set_dt(1.0 / 120.0)
    base = fdm["fcs/aileron-cmd-norm"]
    phi0 = fdm["attitude/phi-rad"]
    fdm["fcs/aileron-cmd-norm"] = 1.0
    t0 = fdm["simulation/sim-time-sec"]
    times, phis = [0.0], [phi0]
    next_sample = dt
    while fdm["simulation/sim-time-sec"] - t0 < duration - 1e-9:
        fdm.run()
        t = fdm["simulation/sim-time-sec"] - t0
        if t >= next_sample - 1e-9:
            times.append(round(next_sample, 6))
            phis.append(fdm["attitude/phi-rad"])
            next_sample += dt
    fdm["fcs/aileron-cmd-norm"] = base
    # phi is an Euler angle wrapping at 180 deg: unwrap it to the bank change
    change = np.unwrap(np.asarray(phis)) - phi0
    return {"aileron": gain, "t": times, "phi": [float(x) for x in change]}


def import_conditions(
    model: str, points: list[Point], root: str | None = None, roll: bool = False
) -> tuple[dict[str, Any], list[ImportedCondition]]:
    """Trim and linearize ``model`` at every point; returns (aircraft facts, conditions)."""
    jsbsim = _jsbsim()
    conditions = []
    facts: dict[str, Any] = {}
    for p in points:
        fdm = _load(model, root)
        if not facts:
            facts = {
                "name": fdm.get_aircraft().get_aircraft_name() or model,
                "S": fdm["metrics/Sw-sqft"],
                "b": fdm["metrics/bw-ft"],
                "cbar": fdm["metrics/cbarw-ft"],
                "path": str(Path(fdm.get_aircraft_path()) / model / f"{model}.xml"),
                "version": getattr(jsbsim, "__version__", "?"),
            }
        _set_point(fdm, p)
        _trim(fdm, model, p, jsbsim)
        conditions.append(_condition(fdm, p, facts, jsbsim, roll))
    return facts, conditions


def _condition(fdm, p: Point, facts: dict[str, Any], jsbsim, roll: bool) -> ImportedCondition:
    trim = {
        "altitude": fdm["position/h-sl-ft"],
        "speed": fdm["velocities/vt-fps"],
        "mach": fdm["velocities/mach"],
        "qbar": fdm["aero/qbar-psf"],
        "alpha": fdm["aero/alpha-rad"],
        "gamma": fdm["flight-path/gamma-rad"],
        "weight": fdm["inertia/weight-lbs"],
        "phi": fdm["attitude/phi-rad"],
        "beta": fdm["aero/beta-rad"],
    }
    inertia = {k: fdm[f"inertia/{k.lower()}-slugs_ft2"] for k in ("Ixx", "Iyy", "Izz", "Ixz")}
    states, state_units, jnames, A, B = _linearize(fdm, jsbsim)
    fdm.suspend_integration()
    inputs: list[str] = []
    input_units: list[str] = []
    controls: dict[str, dict[str, Any]] = {}
    notes: list[str] = []
    aileron_max = None
    for j, name in enumerate(jnames):
        ours, cmd, candidates = INPUTS.get(name, (name.lower(), None, ()))
        if cmd is None:
            inputs.append(ours)
            input_units.append("dimensionless")
            continue
        pos, gain, lo, hi = _surface_gain(fdm, cmd, candidates)
        if gain == 0:
            raise WorkbenchError(f"the {ours} command moves {pos} by nothing; cannot scale the input")
        B[:, j] /= gain  # per rad of surface deflection
        inputs.append(ours)
        input_units.append("rad")
        if ours == "elevator":
            controls["elevator"] = {"max_up": abs(min(lo, hi)), "max_down": abs(max(lo, hi)), "property": pos}
        else:
            controls[ours] = {"max": abs(gain), "property": pos}
            if ours == "aileron":
                aileron_max = abs(gain)
        if abs(abs(lo) - abs(hi)) > 1e-3 * abs(gain):
            notes.append(
                f"{ours}: {pos} moves {math.degrees(lo):.3g} / {math.degrees(hi):.3g} deg at full command; "
                f"the input is their mean ({math.degrees(gain):.4g} deg per unit command)"
            )
    engines = _engines(fdm, Path(facts["path"]))
    roll_data = None
    if roll and aileron_max is not None:
        roll_data = nonlinear_roll(fdm, aileron_max)
    return ImportedCondition(
        p, trim, inertia, states, state_units, inputs, input_units, A, B, controls, engines, roll_data, notes
    )


# -------------------------------------------------------------- engine out


PROPULSION_LOADS = ("forces/fby-prop-lbs", "moments/l-prop-lbsft", "moments/n-prop-lbsft")


@dataclass(frozen=True)
class EngineOutTrim:
    """JSBSim's own steady straight flight with one engine failed (zero sideslip)."""

    V: float  # ft/s
    phi: float  # rad, bank (positive right wing down)
    delta_a: float  # rad, change of the mean aileron deflection from the symmetric trim
    delta_r: float  # rad, change of the rudder deflection from the symmetric trim
    thrust_live: float  # lbf, the live engine's thrust (throttle as trimmed with both running)
    thrust_dead: float  # lbf, the failed engine's (feathered) thrust, negative for drag
    residual: tuple[float, float, float]  # v_dot/V, p_dot, r_dot at the solution
    # change of the propulsion side force (lbf), rolling and yawing moments (lbf ft), body
    # axes, from the symmetric trim to the solution: thrust loss, propeller torque, P-factor
    propulsion_change: tuple[float, float, float] = (0.0, 0.0, 0.0)


def engine_out_trim(model: str, p: Point, dead: int, root: str | None = None) -> EngineOutTrim:
    """Trim ``model`` at ``p`` with both engines, fail engine ``dead`` (feathered, the
    throttles held) and solve JSBSim's lateral-directional equations for bank, aileron and
    rudder at zero sideslip, the longitudinal state held (as the workbench's trim does)."""
    jsbsim = _jsbsim()
    fdm = _load(model, root)
    _set_point(fdm, p)
    _trim(fdm, model, p, jsbsim)
    prop0 = [fdm[k] for k in PROPULSION_LOADS]
    held = {k: fdm[k] for k in ("velocities/vt-fps", "aero/alpha-rad", "attitude/theta-rad", "position/h-sl-ft")}
    cmds = {k: fdm[k] for k in ("fcs/aileron-cmd-norm", "fcs/rudder-cmd-norm", "fcs/elevator-cmd-norm")}
    cmds["fcs/pitch-trim-cmd-norm"] = fdm["fcs/pitch-trim-cmd-norm"]
    n = fdm.get_propulsion().get_num_engines()
    throttles = [fdm[f"fcs/throttle-cmd-norm[{i}]"] for i in range(n)]
    fdm.suspend_integration()
    _, a_gain, *_ = _surface_gain(fdm, "fcs/aileron-cmd-norm", INPUTS["DaCmd"][2])
    _, r_gain, *_ = _surface_gain(fdm, "fcs/rudder-cmd-norm", INPUTS["DrCmd"][2])

    def evaluate(phi: float, da: float, dr: float) -> tuple[np.ndarray, list[float]]:
        fdm["ic/vt-fps"], fdm["ic/alpha-rad"] = held["velocities/vt-fps"], held["aero/alpha-rad"]
        fdm["ic/theta-rad"], fdm["ic/h-sl-ft"] = held["attitude/theta-rad"], held["position/h-sl-ft"]
        fdm["ic/beta-rad"], fdm["ic/phi-rad"] = 0.0, phi
        for rate in ("p", "q", "r"):
            fdm[f"ic/{rate}-rad_sec"] = 0.0
        for k, v in cmds.items():
            fdm[k] = v
        fdm["fcs/aileron-cmd-norm"] = cmds["fcs/aileron-cmd-norm"] + da
        fdm["fcs/rudder-cmd-norm"] = cmds["fcs/rudder-cmd-norm"] + dr
        for i in range(n):
            fdm[f"fcs/throttle-cmd-norm[{i}]"] = throttles[i]
        fdm.run_ic()
        for i in range(n):
            fdm[f"propulsion/engine[{i}]/set-running"] = 0 if i == dead else 1
        if _has(fdm, f"fcs/feather-cmd-norm[{dead}]"):
            fdm[f"fcs/feather-cmd-norm[{dead}]"] = 1.0
        fdm.run()
        fdm.get_propulsion().get_steady_state()
        fdm.run()
        V = held["velocities/vt-fps"]
        acc = np.array([fdm["accelerations/vdot-ft_sec2"] / V, fdm["accelerations/pdot-rad_sec2"]])
        acc = np.append(acc, fdm["accelerations/rdot-rad_sec2"])
        thrusts = [fdm[f"propulsion/engine[{i}]/thrust-lbs"] for i in range(n)]
        return acc, [*thrusts, *(fdm[k] for k in PROPULSION_LOADS)]

    with _captured_stdout():
        x, res, thrust = _newton(lambda v: evaluate(*v), np.zeros(3))
    if not np.all(np.abs(res) < 1e-8):
        raise TrimError(
            f"JSBSim engine-out trim of {model} did not converge: residual v_dot/V, p_dot, r_dot = "
            + ", ".join(f"{r:.2g}" for r in res)
        )
    live = next(i for i in range(n) if i != dead)
    return EngineOutTrim(
        held["velocities/vt-fps"],
        float(x[0]),
        float(x[1] * a_gain),
        float(x[2] * r_gain),
        thrust[live],
        thrust[dead],
        (float(res[0]), float(res[1]), float(res[2])),
        tuple(float(a - b) for a, b in zip(thrust[n:], prop0, strict=True)),  # type: ignore[arg-type]
    )


def _newton(f, x: np.ndarray, step: float = 1e-3, iterations: int = 12):
    """Newton's method with a forward-difference Jacobian. The step is large on purpose:
    JSBSim's engine steady state is iterated to a tolerance, so tiny steps see noise."""
    res, extra = f(x)
    for _ in range(iterations):
        if np.all(np.abs(res) < 1e-10):
            break
        J = np.column_stack([(f(x + step * e)[0] - res) / step for e in np.eye(x.size)])
        x = x - np.linalg.solve(J, res)
        res, extra = f(x)
    return x, res, extra


# ------------------------------------------------------------------------- YAML


def _f(x: float) -> str:
    """A float as YAML text: 10 significant digits, so repeated imports compare equal."""
    if x == 0 or not math.isfinite(x):
        return "0.0"
    text = f"{x:.10g}"
    return text if any(c in text for c in ".e") else text + ".0"


def _row(values) -> str:
    return "[" + ", ".join(_f(float(v)) for v in values) + "]"


def _quote(text: str) -> str:
    return '"' + text.replace("\\", "\\\\").replace('"', '\\"') + '"'


def guess_class(weight: float) -> str:
    """MIL-F-8785C 1.3 by weight only (a fighter must say --class IV)."""
    if weight <= 12_500:
        return "I"
    return "II-L" if weight <= 300_000 else "III"


def aircraft_yaml(
    aircraft_id: str,
    model: str,
    facts: dict[str, Any],
    conditions: list[ImportedCondition],
    klass: str,
    phase: str,
    basis: list[str],
    command: str,
) -> str:
    source = f"JSBSim {facts['version']} aircraft/{model}/{model}.xml"
    lines = [
        f"# Imported from JSBSim {facts['version']} model {model!r} by the flying-qualities workbench:",
        f"#   {command}",
        "# Trimmed straight and level (do_simple_trim 1) and linearized with FGLinearization.",
        f"id: {_quote(aircraft_id)}",
        f"name: {_quote(str(facts['name']) + ' (JSBSim)')}",
        f"class: {klass}",
        f"basis: [{', '.join(_quote(b) for b in basis)}]",
        f"source: {_quote(source)}",
        f"geometry: {{S: {_f(facts['S'])} ft^2, b: {_f(facts['b'])} ft, cbar: {_f(facts['cbar'])} ft}}",
        "conditions:",
    ]
    for c in conditions:
        lines += _condition_yaml(model, c, phase)
    return "\n".join(lines) + "\n"


def _condition_yaml(model: str, c: ImportedCondition, phase: str) -> list[str]:
    t = c.trim
    p = c.point
    desc = f"{p.altitude_ft:g} ft, {p.speed_kt:g} kt {'CAS' if p.calibrated else 'TAS'}"
    if p.flaps:
        desc += f", flap command {p.flaps:g}"
    if p.gear_down is not None:
        desc += ", gear down" if p.gear_down else ", gear up"
    out = [
        f"  - id: {p.id}",
        f"    description: {_quote(desc + ', trimmed straight and level by JSBSim')}",
        f"    source: {_quote(f'JSBSim trim and FGLinearization of {model}')}",
        f"    phase: {phase}",
        f"    altitude: {_f(t['altitude'])} ft",
        f"    speed: {_f(t['speed'])} ft/s",
        f"    mach: {_f(t['mach'])}",
        f"    qbar: {_f(t['qbar'])} lbf/ft^2",
        f"    weight: {_f(t['weight'])} lbf",
        "    inertia: {axes: body, "
        + ", ".join(f"{k}: {_f(v)} slug*ft^2" for k, v in c.inertia.items())
        + "}   # JSBSim body axes",
        f"    trim: {{alpha: {_f(math.degrees(t['alpha']))} deg, gamma: {_f(math.degrees(t['gamma']))} deg}}",
        "    controls:",
    ]
    for name, ctl in c.controls.items():
        src = f"published: {_quote('JSBSim FCS, ' + ctl['property'] + ' at full command')}"
        if name == "elevator":
            out.append(
                f"      elevator: {{max_up: {{value: {_f(math.degrees(ctl['max_up']))} deg, {src}}}, "
                f"max_down: {{value: {_f(math.degrees(ctl['max_down']))} deg, {src}}}}}"
            )
        else:
            out.append(f"      {name}: {{max: {{value: {_f(math.degrees(ctl['max']))} deg, {src}}}}}")
    if c.engines:
        out.append("    engines:   # thruster y from the model's XML, relative to the c.g.; thrust at full throttle")
        for e in c.engines:
            out.append(f"      - {{id: {_quote(e['id'])}, y: {_f(e['y'])} ft, thrust: {_f(e['thrust'])} lbf}}")
    for note in c.notes:
        out.append(f"    # {note}")
    out += [
        "    state_space:",
        f"      source: {_quote('JSBSim FGLinearization at the trim; inputs per rad of surface deflection')}",
        "      axes: body",
        f"      states: [{', '.join(c.states)}]",
        f"      state_units: [{', '.join(c.state_units)}]",
        f"      inputs: [{', '.join(c.inputs)}]",
        f"      input_units: [{', '.join(c.input_units)}]",
        "      A:",
        *(f"        - {_row(r)}" for r in c.A),
        "      B:",
        *(f"        - {_row(r)}" for r in c.B),
    ]
    if c.roll is not None:
        out += [
            "    nonlinear_roll:   # JSBSim itself: full right aileron from the trim, rudder fixed",
            f"      source: {_quote(f'JSBSim {model}, full aileron command from the trim, 0.05 s samples')}",
            f"      aileron: {_f(math.degrees(c.roll['aileron']))} deg",
            f"      t: {_row(c.roll['t'])}",
            f"      phi: {_row(c.roll['phi'])}",
        ]
    return out
