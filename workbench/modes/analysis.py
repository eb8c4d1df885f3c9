"""One flight condition, analysed: its linear models and identified modes.

This is the computation stage of the pipeline (aircraft -> models -> modes); it holds
no formatting. A condition with a ``sas`` block is analysed twice: the bare airframe
(``bare_models``, ``bare_modes``) and the augmented one (``models``, ``modes``: the loops
closed, see sas.py), which every later stage grades. An axis without data is kept as a
reason, so that every later stage can say *why* something was not evaluated.
"""

from __future__ import annotations

from dataclasses import dataclass, field
from typing import Any

import numpy as np

from workbench.aircraft.command import AXIS_MODEL
from workbench.aircraft.loader import Aircraft, FlightCondition, emit_warnings
from workbench.dynamics.command_path import AXIS_SURFACE, PilotResponse, command_paths, feel_of, pilot_response_of
from workbench.dynamics.linear_model import LinearModel, ModelError, lateral, longitudinal
from workbench.dynamics.sas import Augmented, close
from workbench.errors import InputError
from workbench.modes.identification import ModeSet, identify, identify_closed_loop

__all__ = [
    "ConditionAnalysis", "analyse", "analyse_condition", "estimated_inputs_of", "close_loops", "identify_augmented",
    "close_command", "identify_command", "command_axes",
]

AXES = ("longitudinal", "lateral")

# Which estimated inputs a metric's value rests on. Every input outside the optional blocks
# (derivatives, aero coefficients, trim, Mach, mass, inertia) and the loops (``sas``, the
# autothrottle's ``controls.throttle``) enters the linear model, so every metric; an input
# of a block enters only the metrics that read that block (a metric name starts with one of
# the prefixes). ``n_L`` is the limit-formula variable from ``limits.n_limit``;
# ``controls.controller`` decides applicability only, never a value.
_BLOCK_READERS: dict[str, tuple[str, ...]] = {
    "controls.aileron": ("roll_performance.", "roll_rate_oscillation.", "engine_out."),
    "controls.rudder": ("engine_out.", "pedal_force."),
    "controls.elevator": ("stick_force", "speed_stability.", "static_margin.stick_free", "pitch_force"),
    "controls.controller": (),
    "engines": ("engine_out.",),
    "engine_out": ("engine_out.",),
    "speeds": ("engine_out.",),
    "limits.n_limit": ("stick_force_at_limit", "n_L"),
    "limits": (),
}
_MODEL_BLOCKS = ("sas", "controls.throttle")


def _readers(path: str) -> tuple[str, ...] | None:
    """The metric prefixes reading the input at ``path``; None: every metric (the model)."""
    if any(path == b or path.startswith(b + ".") for b in _MODEL_BLOCKS):
        return None
    block = max((b for b in _BLOCK_READERS if path == b or path.startswith(b + ".")), key=len, default=None)
    if block is None:
        head = path.split(".", 1)[0]
        # the uncertainty block describes other runs' inputs and the pilot block is an analysis
        # only: no value of this one rests on them
        return () if head in ("controls", "engines", "engine_out", "speeds", "limits", "uncertainty", "pilot") else None
    return _BLOCK_READERS[block]


def estimated_inputs_of(names: frozenset[str] | set[str], estimated: tuple[str, ...]) -> list[str]:
    """The estimated inputs (condition-relative paths, aircraft-level ones included) that the
    metrics and formula variables ``names`` rest on, in the order given."""
    out = []
    for path in estimated:
        readers = _readers(path)
        if readers is None or any(n.startswith(r) for n in names for r in readers):
            out.append(path)
    return out


@dataclass(frozen=True)
class ConditionAnalysis:
    aircraft: Aircraft
    condition: FlightCondition
    models: dict[str, LinearModel]
    modes: dict[str, ModeSet]
    not_evaluated: dict[str, str] = field(default_factory=dict)
    bare_models: dict[str, LinearModel] = field(default_factory=dict)  # only with loops
    bare_modes: dict[str, ModeSet] = field(default_factory=dict)
    augmented: dict[str, Augmented] = field(default_factory=dict)  # sas loops closed, by model axis
    # the pilot's command paths closed around the (sas-closed) airframe, by model axis: the
    # ``models`` and ``modes`` of that axis are then the command path's closed loop
    command: dict[str, PilotResponse] = field(default_factory=dict)

    @property
    def is_augmented(self) -> bool:
        return bool(self.augmented) or bool(self.command)

    @property
    def augmented_axes(self) -> frozenset[str]:
        """The model axes with loops closed: sas loops or a command path."""
        return frozenset(self.augmented) | frozenset(self.command)

    def bare(self) -> ConditionAnalysis:
        """The same condition without its loops and command paths."""
        if not self.is_augmented:
            return self
        return ConditionAnalysis(self.aircraft, self.condition, self.bare_models, self.bare_modes, self.not_evaluated)

    @property
    def assumptions(self) -> tuple[str, ...]:
        out: list[str] = []
        for axis in AXES:
            if axis in self.models:
                out.extend(self.models[axis].assumptions)
        return tuple(dict.fromkeys(out))  # a coupled state space states its assumptions once per axis

    def mode(self, name: str):
        for ms in self.modes.values():
            if name in ms.modes:
                return ms.modes[name]
        return None


def _identify(ac: Aircraft, fc: FlightCondition, axis: str, model: LinearModel) -> ModeSet:
    try:
        return identify(model)
    except np.linalg.LinAlgError:
        raise InputError(
            f"the {axis} model has no eigen-decomposition (check the derivatives)", file=ac.path, condition=fc.id
        ) from None


def identify_augmented(ac: Aircraft, fc: FlightCondition, axis: str, aug: Augmented, bare: ModeSet) -> ModeSet:
    try:
        with np.errstate(all="ignore"):
            return identify_closed_loop(aug.model, bare, aug.eigenvalues_scaled)
    except (np.linalg.LinAlgError, ValueError):
        raise InputError(
            f"the augmented {axis} model has no eigen-decomposition (a defective closed loop)",
            file=ac.path, condition=fc.id, key="sas",
        ) from None


def close_loops(
    ac: Aircraft, fc: FlightCondition, axis: str, model: LinearModel, gains: dict[str, float]
) -> Augmented:
    loops = [lp for lp in fc.sas or () if lp.axis == axis]
    loops = [lp.model_copy(update={"gain": gains[lp.name]}) if lp.name in gains else lp for lp in loops]
    try:
        with np.errstate(all="ignore"):
            return close(model, loops)
    except (ValueError, np.linalg.LinAlgError) as exc:
        raise InputError(
            f"the {axis} loops cannot be closed: {exc}", file=ac.path, condition=fc.id, key="sas"
        ) from None


def command_axes(fc: FlightCondition, model_axis: str) -> dict[str, Any]:
    """The condition's command paths that act on ``model_axis``, by pilot axis."""
    return {a: p for a, p in command_paths(fc).items() if AXIS_MODEL[a] == model_axis}


def close_command(ac: Aircraft, fc: FlightCondition, axis: str, model: LinearModel) -> PilotResponse | None:
    """The command paths of ``axis`` closed around ``model`` (the airframe with its sas loops
    closed), or None without a path; its ``closed_model()`` is the axis's closed loop."""
    paths = command_axes(fc, axis)
    if not paths:
        return None
    first = next(iter(paths))
    feel = feel_of(fc, AXIS_SURFACE[first])
    try:
        with np.errstate(all="ignore"):
            return pilot_response_of(model, first, paths, pilot_x=ac.pilot_x, feel=feel)
    except (ValueError, np.linalg.LinAlgError) as exc:
        raise InputError(
            f"the {axis} command path cannot be closed: {exc}", file=ac.path, condition=fc.id, key="command"
        ) from None


def identify_command(
    ac: Aircraft, fc: FlightCondition, axis: str, pr: PilotResponse, start: ModeSet
) -> tuple[LinearModel, ModeSet]:
    """The closed command path's model and its modes, followed from ``start`` (the modes of
    the airframe the paths drive) as the path's feedback gains grow from 0 to their values."""
    try:
        with np.errstate(all="ignore"):
            model = pr.closed_model()
            return model, identify_closed_loop(model, start, pr.eigenvalues_scaled)
    except (np.linalg.LinAlgError, ValueError):
        raise InputError(
            f"the {axis} command path's closed loop has no eigen-decomposition (a defective closed loop)",
            file=ac.path, condition=fc.id, key="command",
        ) from None


def _check_loop_axes(ac: Aircraft, fc: FlightCondition, models: dict[str, LinearModel]) -> None:
    for lp in fc.sas or ():
        if lp.axis not in models:
            raise InputError(
                f"loop {lp.name!r} needs the {lp.axis} model, which the condition does not give",
                file=ac.path,
                condition=fc.id,
                key="sas",
            )


def _bare_models(ac: Aircraft, fc: FlightCondition) -> tuple[dict[str, LinearModel], dict[str, str]]:
    models: dict[str, LinearModel] = {}
    missing: dict[str, str] = {}
    for axis, build in (("longitudinal", longitudinal), ("lateral", lateral)):
        try:
            with np.errstate(all="ignore"):
                model = build(ac, fc)
        except (ModelError, ZeroDivisionError, OverflowError) as exc:
            raise InputError(f"{axis} model: {exc}", file=ac.path, condition=fc.id) from None
        if model is None:
            missing[axis] = f"the condition gives no {axis} derivatives"
            continue
        if not np.all(np.isfinite(model.A)) or not np.all(np.isfinite(model.B)):
            raise InputError(
                f"the {axis} model has non-finite coefficients (check the derivatives)", file=ac.path, condition=fc.id
            )
        models[axis] = model
    return models, missing


def analyse_condition(
    ac: Aircraft, fc: FlightCondition, gains: dict[str, float] | None = None, memo: dict[Any, Any] | None = None
) -> ConditionAnalysis:
    """Models and modes of one condition; with ``sas`` loops, the augmented ones (``gains``
    overrides loop gains by loop name, for gain studies). ``memo`` (a dict the caller keeps for
    one aircraft and condition, e.g. a gain study's) holds the bare models and modes and each
    axis's closed loops by that axis's gains: a study of one loop re-closes only its own axis."""
    ca = _analyse_condition(ac, fc, gains, {} if memo is None else memo)
    emit_warnings(ac, fc)  # the condition's input warnings, shown once it is analysed (not when it fails)
    return ca


def _analyse_condition(
    ac: Aircraft, fc: FlightCondition, gains: dict[str, float] | None, memo: dict[Any, Any]
) -> ConditionAnalysis:
    if "bare" not in memo:
        bare, missing = _bare_models(ac, fc)
        memo["bare"] = (bare, missing, {axis: _identify(ac, fc, axis, m) for axis, m in bare.items()})
    bare, missing, bare_modes = memo["bare"]
    bare, bare_modes = dict(bare), dict(bare_modes)  # the caller's copies; the memo keeps its own
    if not fc.sas and fc.command is None:
        return ConditionAnalysis(ac, fc, bare, bare_modes, missing)
    _check_loop_axes(ac, fc, bare)
    augmented: dict[str, Augmented] = {}
    modes = dict(bare_modes)
    for axis, m in bare.items():
        axis_gains = tuple((lp.name, (gains or {}).get(lp.name, lp.gain)) for lp in fc.sas or () if lp.axis == axis)
        if not axis_gains:
            continue
        key = ("closed", axis, axis_gains)
        if key not in memo:
            aug = close_loops(ac, fc, axis, m, gains or {})
            memo[key] = (aug, identify_augmented(ac, fc, axis, aug, bare_modes[axis]))
        augmented[axis], modes[axis] = memo[key]
    models = {axis: augmented[axis].model if axis in augmented else m for axis, m in bare.items()}
    command: dict[str, PilotResponse] = {}
    for axis in list(models):
        pr = close_command(ac, fc, axis, models[axis])
        if pr is not None:
            command[axis] = pr
            models[axis], modes[axis] = identify_command(ac, fc, axis, pr, modes[axis])
    return ConditionAnalysis(ac, fc, models, modes, missing, bare, bare_modes, augmented, command)


def analyse(ac: Aircraft) -> list[ConditionAnalysis]:
    return [analyse_condition(ac, fc) for fc in ac.conditions]
