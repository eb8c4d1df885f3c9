"""One flight condition, analysed: its linear models and identified modes.

This is the computation stage of the pipeline (aircraft -> models -> modes); it holds
no formatting. An axis without data is kept as a reason, so that every later stage can
say *why* something was not evaluated.
"""

from __future__ import annotations

from dataclasses import dataclass, field

import numpy as np

from .aircraft import Aircraft, FlightCondition
from .errors import InputError
from .linear_model import LinearModel, ModelError, lateral, longitudinal
from .modes import ModeSet, identify

__all__ = ["ConditionAnalysis", "analyse", "analyse_condition"]

AXES = ("longitudinal", "lateral")


@dataclass(frozen=True)
class ConditionAnalysis:
    aircraft: Aircraft
    condition: FlightCondition
    models: dict[str, LinearModel]
    modes: dict[str, ModeSet]
    not_evaluated: dict[str, str] = field(default_factory=dict)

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


def analyse_condition(ac: Aircraft, fc: FlightCondition) -> ConditionAnalysis:
    models: dict[str, LinearModel] = {}
    modes: dict[str, ModeSet] = {}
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
        try:
            modes[axis] = identify(model)
        except np.linalg.LinAlgError:
            raise InputError(
                f"the {axis} model has no eigen-decomposition (check the derivatives)", file=ac.path, condition=fc.id
            ) from None
    return ConditionAnalysis(ac, fc, models, modes, missing)


def analyse(ac: Aircraft) -> list[ConditionAnalysis]:
    return [analyse_condition(ac, fc) for fc in ac.conditions]
