"""Autopilot modes and their engage logic (Roskam Part II §11.4 and Appendix E).

The mode catalogue is data, ``workbench/data/autopilot_modes.yaml``: each mode of the book's
function catalogue (§11.4 p. 801) with its axis, the loop inputs it may sense, the surfaces
it may drive and its annunciator (Appendix E's Century 2000 list where the book gives one),
and the conflict rules: groups of modes of which at most one may be engaged at a time ("the
autopilot must be designed so that conflicting modes cannot be selected by the pilot"). The
file is validated hard when it loads (:func:`load_modes`): a bad entry fails every command
with its file and key.

A loop of the ``sas`` block names its mode with ``autopilot_mode:``; an inner loop of a
cascade (the ``target:`` of another loop) that names none belongs to the mode of the loops
that command it (:func:`memberships`). :func:`check_modes` is the engage logic the loader
applies to every ``sas`` list (all loops of a condition's list are engaged together):

* an unknown mode is refused, with the nearest mode name (or the mode whose annunciator was
  written) as a hint;
* a loop that senses a signal its mode does not use, or drives a surface its mode does not
  drive, is **refused**, not warned about: the mode tag decides the engage logic and the
  report's mode section, so a loop under the wrong tag would be checked against the wrong
  rules. The catalogue lists every sensor of the book's block diagrams and their remedies; a
  design beyond them adds the signal to the catalogue (one line);
* two loops of different modes that one conflict rule holds are refused with one line naming
  both loops, their modes and annunciators, and the rule.
"""

from __future__ import annotations

import difflib
import functools
from dataclasses import dataclass
from pathlib import Path
from typing import Literal

import yaml
from pydantic import BaseModel, ConfigDict, ValidationError, field_validator, model_validator

from workbench.aircraft.loops import INPUT_AXIS, SURFACE_AXIS, Loop
from workbench.errors import InputError, quote

__all__ = [
    "ModeSpec",
    "ConflictRule",
    "ModeCatalogue",
    "MODES_FILE",
    "DESIGN_SIGNALS",
    "load_modes",
    "memberships",
    "check_modes",
    "engaged_modes",
    "EngagedMode",
]

MODES_FILE = Path(__file__).resolve().parents[1] / "data" / "autopilot_modes.yaml"

#: loop inputs of issue 19's shared design that the "vertical" and "paths" branches add to
#: loops.INPUT_AXIS: the catalogue may name them before (and after) those branches are merged
DESIGN_SIGNALS = {
    "gamma": "longitudinal",
    "hdot": "longitudinal",
    "mach": "longitudinal",
    "glideslope_deviation": "longitudinal",
    "glideslope_error": "longitudinal",
    "psi": "lateral",
    "localizer_deviation": "lateral",
    "localizer_error": "lateral",
}

Axis = Literal["longitudinal", "lateral"]
Basis = Literal["book", "engineering_practice"]


def _signal_axis() -> dict[str, str]:
    return {**DESIGN_SIGNALS, **INPUT_AXIS}


class _Strict(BaseModel):
    model_config = ConfigDict(extra="forbid", frozen=True)


def _unique(values: list[str], what: str) -> list[str]:
    if not values:
        raise ValueError(f"at least one {what}")
    dup = sorted({v for v in values if values.count(v) > 1})
    if dup:
        raise ValueError(f"{what} {dup[0]!r} is listed twice")
    return values


class ModeSpec(_Strict):
    """One autopilot mode of the catalogue."""

    name: str
    axis: Axis
    function: Literal[
        "longitudinal control/hold",
        "lateral-directional control/hold",
        "longitudinal navigation",
        "lateral-directional navigation",
        "stability augmentation",
    ]
    signals: list[str]
    surfaces: list[str]
    annunciator: str | None
    annunciator_basis: Basis
    source: str

    @field_validator("name", "source")
    @classmethod
    def _text(cls, v: str) -> str:
        if not v.strip():
            raise ValueError("must not be empty")
        return v

    @model_validator(mode="after")
    def _axes(self) -> ModeSpec:
        axes = _signal_axis()
        _unique(self.signals, "signal")
        _unique(self.surfaces, "surface")
        for s in self.signals:
            if s not in axes:
                near = difflib.get_close_matches(s, axes, n=1)
                hint = f" (did you mean {near[0]!r}?)" if near else ""
                raise ValueError(f"signals: {s!r} is not a loop input{hint}")
            if axes[s] != self.axis:
                raise ValueError(f"signals: {s!r} is {axes[s]} but the mode is {self.axis}")
        for s in self.surfaces:
            if s not in SURFACE_AXIS:
                raise ValueError(f"surfaces: {s!r} is not a surface ({', '.join(SURFACE_AXIS)})")
            if SURFACE_AXIS[s] != self.axis:
                raise ValueError(f"surfaces: {s!r} is {SURFACE_AXIS[s]} but the mode is {self.axis}")
        return self


class ConflictRule(_Strict):
    """A group of modes of which at most one may be engaged at a condition."""

    id: str
    rule: str
    modes: list[str]
    reason: str
    basis: Basis
    source: str

    @field_validator("modes")
    @classmethod
    def _two(cls, v: list[str]) -> list[str]:
        _unique(v, "mode")
        if len(v) < 2:
            raise ValueError("a conflict group needs at least two modes")
        return v


class Principle(_Strict):
    text: str
    source: str


class ModeCatalogue(_Strict):
    """The modes by id and the conflict rules in the order they are checked."""

    version: Literal[1]
    principle: Principle
    modes: dict[str, ModeSpec]
    conflicts: list[ConflictRule]

    @model_validator(mode="after")
    def _known(self) -> ModeCatalogue:
        for mid in self.modes:
            if not mid.isidentifier() or mid != mid.lower():
                raise ValueError(f"modes: {mid!r} is not a lower-case identifier")
        ids = [r.id for r in self.conflicts]
        _unique(ids, "conflict rule id")
        for r in self.conflicts:
            for m in r.modes:
                if m not in self.modes:
                    near = difflib.get_close_matches(m, self.modes, n=1)
                    hint = f" (did you mean {near[0]!r}?)" if near else ""
                    raise ValueError(f"conflicts: rule {r.id!r} names {m!r}, not a mode of the catalogue{hint}")
        return self

    def rule_for(self, a: str, b: str) -> ConflictRule | None:
        """The first rule that holds both modes (None: they may be engaged together)."""
        if a == b:
            return None
        return next((r for r in self.conflicts if a in r.modes and b in r.modes), None)

    def hint(self, mode: str) -> str:
        """' (did you mean ...?)' for an unknown mode name (an annunciator counts)."""
        by_annunciator = {
            part.strip().lower(): mid
            for mid, spec in self.modes.items()
            if spec.annunciator
            for part in spec.annunciator.split("/")
        }
        if mode.strip().lower() in by_annunciator:
            return f" (did you mean {by_annunciator[mode.strip().lower()]!r}? {mode!r} is its annunciator)"
        near = difflib.get_close_matches(mode, self.modes, n=1, cutoff=0.5)
        return f" (did you mean {near[0]!r}?)" if near else ""


def _first_problem(exc: ValidationError) -> tuple[str, str]:
    err = exc.errors()[0]
    key = ".".join(str(p) for p in err["loc"])
    msg = err["msg"].removeprefix("Value error, ")
    return key, msg


@functools.lru_cache(maxsize=4)
def load_modes(path: str | Path | None = None) -> ModeCatalogue:
    """The mode catalogue (the shipped file by default), validated hard: an InputError names
    the file and key of the first problem."""
    p = Path(path) if path is not None else MODES_FILE
    try:
        raw = yaml.safe_load(p.read_text(encoding="utf-8"))
    except OSError as exc:
        raise InputError(f"cannot read the autopilot mode catalogue ({exc.strerror})", file=str(p)) from None
    except yaml.YAMLError as exc:
        raise InputError(f"not YAML: {str(exc).splitlines()[0]}", file=str(p)) from None
    if not isinstance(raw, dict):
        raise InputError("expected a mapping (version, principle, modes, conflicts)", file=str(p))
    try:
        return ModeCatalogue.model_validate(raw)
    except ValidationError as exc:
        key, msg = _first_problem(exc)
        raise InputError(msg, file=str(p), key=key or None) from None


def memberships(loops: list[Loop] | tuple[Loop, ...]) -> dict[str, tuple[str, ...]]:
    """Loop name -> the modes it belongs to: its own ``autopilot_mode``, or, for an untagged
    loop that other loops command (a cascade's inner loop), the modes of those loops (an
    untagged loop nobody commands belongs to none). The cascades are acyclic (check_targets)."""
    by_name = {lp.name: lp for lp in loops}
    commanders: dict[str, list[str]] = {}
    for lp in loops:
        if lp.target is not None:
            commanders.setdefault(lp.target, []).append(lp.name)
    out: dict[str, tuple[str, ...]] = {}

    def of(name: str) -> tuple[str, ...]:
        if name in out:
            return out[name]
        lp = by_name[name]
        if lp.autopilot_mode is not None:
            modes: tuple[str, ...] = (lp.autopilot_mode,)
        else:
            seen: list[str] = []
            for c in commanders.get(name, []):
                for m in of(c):
                    if m not in seen:
                        seen.append(m)
            modes = tuple(seen)
        out[name] = modes
        return modes

    for lp in loops:
        of(lp.name)
    return {lp.name: out[lp.name] for lp in loops}


def _outer_of(loop: Loop, loops: list[Loop] | tuple[Loop, ...]) -> str:
    """The loop whose tag an untagged inner loop inherits (for messages)."""
    for lp in loops:
        if lp.target == loop.name:
            return lp.name
    return loop.name


def check_modes(loops: list[Loop] | tuple[Loop, ...], catalogue: ModeCatalogue | None = None) -> None:
    """The engage logic of one ``sas`` list (module docstring). Raises ValueError with one line
    naming the loop(s), the key, the mode(s) and the rule; the loader adds file and condition."""
    cat = catalogue or load_modes()
    for lp in loops:
        m = lp.autopilot_mode
        if m is not None and m not in cat.modes:
            raise ValueError(f"loop {lp.name!r}: autopilot_mode: {quote(m)} is not an autopilot mode{cat.hint(m)}")
    member = memberships(loops)
    for lp in loops:
        for m in member[lp.name]:
            spec = cat.modes[m]
            whose = (
                f"loop {lp.name!r} (autopilot_mode {m})" if lp.autopilot_mode is not None
                else f"loop {lp.name!r} (inner loop of {_outer_of(lp, loops)!r}, so of its mode {m})"
            )
            if lp.input not in spec.signals:
                raise ValueError(
                    f"{whose}: input: {lp.input!r} is not a signal the {spec.name} mode senses "
                    f"({', '.join(spec.signals)}); give the loop its own autopilot_mode or another input"
                )
            if lp.surface is not None and lp.surface not in spec.surfaces:
                raise ValueError(
                    f"{whose}: surface: {lp.surface!r} is not a surface the {spec.name} mode drives "
                    f"({', '.join(spec.surfaces)})"
                )
    tagged = [lp for lp in loops if lp.autopilot_mode is not None]
    for i, a in enumerate(tagged):
        for b in tagged[i + 1:]:
            assert a.autopilot_mode is not None and b.autopilot_mode is not None
            rule = cat.rule_for(a.autopilot_mode, b.autopilot_mode)
            if rule is None:
                continue
            basis = "engineering practice" if rule.basis == "engineering_practice" else "the book"
            cascade = " (a cascade's inner loop belongs to its outer loop's mode: leave its autopilot_mode out)" if (
                a.target == b.name or b.target == a.name) else ""
            raise ValueError(
                f"loops {a.name!r} ({_label(cat, a.autopilot_mode)}) and {b.name!r} ({_label(cat, b.autopilot_mode)}) "
                f"are engaged together but conflict: {rule.rule} (rule {rule.id!r}, {basis}; "
                f"conflicting modes cannot be selected, {cat.principle.source.split(';')[0]}){cascade}"
            )


def _label(cat: ModeCatalogue, mode: str) -> str:
    a = cat.modes[mode].annunciator
    return f"{mode}, {a}" if a else mode


@dataclass(frozen=True)
class EngagedMode:
    """One mode engaged at a condition: its loops in the ``sas`` list's order, the outer ones
    (members no other member commands) and, per outer loop, the chain of loops below it."""

    mode: str
    spec: ModeSpec
    loops: tuple[str, ...]
    outer: tuple[str, ...]
    chains: dict[str, tuple[str, ...]]


def engaged_modes(loops: list[Loop] | tuple[Loop, ...], catalogue: ModeCatalogue | None = None) -> list[EngagedMode]:
    """The modes engaged by a ``sas`` list, in the order their first loop appears."""
    cat = catalogue or load_modes()
    member = memberships(loops)
    by_name = {lp.name: lp for lp in loops}
    order: list[str] = []
    for lp in loops:
        for m in member[lp.name]:
            if m not in order:
                order.append(m)
    out = []
    for m in order:
        names = tuple(lp.name for lp in loops if m in member[lp.name])
        commanded = {by_name[n].target for n in names if by_name[n].target is not None}
        outer = tuple(n for n in names if n not in commanded)
        chains = {}
        for n in outer:
            chain, cur = [n], by_name[n]
            while cur.target is not None:  # the loops below, whatever their own mode
                chain.append(cur.target)
                cur = by_name[cur.target]
            chains[n] = tuple(chain)
        out.append(EngagedMode(m, cat.modes[m], names, outer, chains))
    return out
