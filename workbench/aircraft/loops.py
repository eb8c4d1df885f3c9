"""The ``sas`` block of a condition: the schema of one feedback loop (what it senses, the
surface it drives or the loop whose reference it commands (``target:``, a cascade), gain,
filters, actuator, delay, sample period), checked at load (:func:`check_targets` checks a
list's cascades); and the
loop *elements* a loop or a command path (:mod:`workbench.aircraft.command`) writes in
series: a general transfer function ``compensator: {num: [...], den: [...]}`` (coefficients
in descending powers of s, s in 1/s) or a named form (``lead``, ``lag``, ``washout``,
``first_order``, ``proportional_integral``, ``second_order``, ``notch``), one mapping or a
list of them in series. ``autopilot_mode:`` names the autopilot mode a loop belongs to (a
cascade's inner loop without one belongs to its outer loop's mode); the mode catalogue and the
engage logic are :mod:`workbench.aircraft.autopilot`'s; ``step_limits: {settling_time: 20 s,
overshoot: 10 %, rise_time: 5 s, source: ..., verified: false}`` are upper limits on the loop's
unit-step response that the report marks and compares (:class:`StepLimits`); ``flare:
{glideslope, touchdown_distance, touchdown_time}`` marks an ``hdot`` loop as a flare coupler
(its response from the flare height is computed,
:mod:`workbench.dynamics.flare`). Closing the loops on a linear model is :mod:`workbench.dynamics.sas`'s.

**Path signals** (Roskam Part II 11.6-11.8; the kinematics are states of the airframe
block, :func:`workbench.dynamics.sas.path_model`): ``psi`` the heading of the body axes (rad,
the integral of r_body/cos(theta0), what a directional gyro reads); ``glideslope_deviation``
d (ft) the perpendicular distance from the glideslope beam, positive *above* it (d' = V
gamma-perturbation, the trim flight path being the beam's); ``glideslope_error`` Gamma = d/R
(rad); ``localizer_deviation`` d (ft) the lateral distance of the c.g. from the localizer
centreline, positive to the right (d' = V (cos(gamma0) psi + beta - sin(alpha0) phi), which is
V (psi + beta) in stability-axis angles); ``localizer_error`` lambda = d/R (rad; the book's
57.3 d/R deg, eqn 11.46). A loop on a ``*_error`` signal needs ``beam: {angle, distance}``:
the beam angle (the glide path angle of a glideslope, the half-width of a localizer beam,
typically 2.5 deg) and the slant range R to the transmitter at the condition (the linear
loop is the one at that R; :mod:`workbench.dynamics.path` lets R shrink in time). ``beam`` is
refused on every other signal."""

from __future__ import annotations

import math
from typing import Annotated, Any, Literal

import numpy as np
from pydantic import BaseModel, BeforeValidator, ConfigDict, field_validator, model_validator

from workbench.aircraft.blocks import PosAngle, PosLength, PosTime, _q
from workbench.errors import quote
from workbench.units import UnitParseError, to_internal

__all__ = [
    "Loop", "INPUT_AXIS", "SURFACE_AXIS", "GAIN_UNITS", "DEFAULT_MODE", "MODES", "MAX_GAIN", "MAX_TIME_CONSTANT",
    "Compensator", "Element", "Elements", "series", "relative_degree", "MAX_COEFFICIENT", "MAX_ORDER",
    "check_targets", "StepLimits", "Flare", "Beam", "PATH_SIGNALS", "BEAM_SIGNALS",
]

INPUT_AXIS = {
    **dict.fromkeys(("u", "alpha", "q", "theta", "nz", "h"), "longitudinal"),
    **dict.fromkeys(("beta", "p", "r", "phi"), "lateral"),
    # longitudinal path signals: flight-path angle (rad), sink rate h' = V gamma (ft/s) and
    # Mach u / a (a: the condition's speed of sound, V / M)
    **dict.fromkeys(("gamma", "hdot", "mach"), "longitudinal"),
    # path signals (Roskam Part II 11.6-11.8): heading, glideslope and localizer
    **dict.fromkeys(("glideslope_deviation", "glideslope_error"), "longitudinal"),
    **dict.fromkeys(("psi", "localizer_deviation", "localizer_error"), "lateral"),
}
#: signals measured against a beam (a loop on one needs ``beam:``)
BEAM_SIGNALS = ("glideslope_error", "localizer_error")
PATH_SIGNALS = ("psi", "glideslope_deviation", "glideslope_error", "localizer_deviation", "localizer_error")
SURFACE_AXIS = {"elevator": "longitudinal", "aileron": "lateral", "rudder": "lateral", "throttle": "longitudinal"}
#: the unit of ``gain`` (surface rad per unit of the input), pint-readable
GAIN_UNITS = {
    "u": "rad/(ft/s)",
    "alpha": "rad/rad",
    "theta": "rad/rad",
    "beta": "rad/rad",
    "phi": "rad/rad",
    "q": "rad/(rad/s)",
    "p": "rad/(rad/s)",
    "r": "rad/(rad/s)",
    "nz": "rad/g_load",
    "h": "rad/ft",
    # longitudinal path signals
    "gamma": "rad/rad",
    "hdot": "rad/(ft/s)",
    "mach": "rad/dimensionless",  # surface rad per unit Mach
    # path signals
    "psi": "rad/rad",
    "glideslope_deviation": "rad/ft",
    "glideslope_error": "rad/rad",
    "localizer_deviation": "rad/ft",
    "localizer_error": "rad/rad",
}
#: the mode a loop is meant to change, by its input (``mode:`` overrides)
DEFAULT_MODE = {
    "r": "dutch_roll",
    "beta": "dutch_roll",
    "p": "roll",
    "phi": "spiral",
    "q": "short_period",
    "alpha": "short_period",
    "nz": "short_period",
    "theta": "short_period",
    "u": "phugoid",
    "h": "phugoid",
    # longitudinal path signals: each holds the flight path, the phugoid's business
    "gamma": "phugoid",
    "hdot": "phugoid",
    "mach": "phugoid",
    # path signals: the slow modes a heading or path loop moves
    "psi": "spiral",
    "localizer_deviation": "spiral",
    "localizer_error": "spiral",
    "glideslope_deviation": "phugoid",
    "glideslope_error": "phugoid",
}
MODES = ("short_period", "phugoid", "dutch_roll", "roll", "spiral", "roll_spiral")
#: |gain| above this (rad of surface per unit of the input: rad, rad/s, ft/s, ft, g) moves a
#: surface thousands of degrees per unit: no loop does, and following the roots out to such a
#: gain costs the mode identification its whole step budget at every gain of a study
MAX_GAIN = 100.0
#: loop time constants (washout, sensor, lead, lag, delay, sample period and the actuator's
#: 1/a) longer than this, s: slower than any step window (step.T_MAX = 3000 s) can show
MAX_TIME_CONSTANT = 1000.0
#: largest |coefficient| of a compensator polynomial, and most coefficients per polynomial
#: (order 11: a notch, lead-lag and PI in series need 5)
MAX_COEFFICIENT = 1e12
MAX_ORDER = 12

PosRate = Annotated[float, _q("1/s", positive=True)]
#: a beam's slant range above this (ft, about 165 nm) is beyond any glideslope or localizer
MAX_BEAM_DISTANCE = 1.0e6
PosFrequency = Annotated[float, _q("rad/s", positive=True)]


def _coefficients(raw: Any) -> tuple[float, ...]:
    """A polynomial's coefficients (descending powers of s): plain finite numbers, leading
    zeros dropped, not all zero."""
    if not isinstance(raw, list) or not raw:
        raise ValueError(f"expected a non-empty list of numbers (descending powers of s), got {quote(raw)}")
    if len(raw) > MAX_ORDER:
        raise ValueError(f"{len(raw)} coefficients: at most {MAX_ORDER} (order {MAX_ORDER - 1})")
    out = []
    for i, x in enumerate(raw):
        if isinstance(x, bool) or not isinstance(x, (int, float)):
            raise ValueError(f"coefficient {i} is {quote(x)}: coefficients are plain numbers (s in 1/s)")
        if not math.isfinite(x) or abs(x) > MAX_COEFFICIENT:
            raise ValueError(f"coefficient {i} is {quote(x)}: not a finite number of sensible size")
        out.append(float(x))
    while len(out) > 1 and out[0] == 0.0:
        out.pop(0)
    if all(x == 0.0 for x in out):
        raise ValueError("every coefficient is zero")
    return tuple(out)


Coefficients = Annotated[tuple[float, ...], BeforeValidator(_coefficients)]


class _Strict(BaseModel):
    model_config = ConfigDict(extra="forbid", frozen=True)


class Compensator(_Strict):
    """num(s)/den(s), coefficients in descending powers of s (s in 1/s); proper."""

    num: Coefficients
    den: Coefficients

    @model_validator(mode="after")
    def _proper(self) -> Compensator:
        if len(self.num) > len(self.den):
            raise ValueError(
                f"num has order {len(self.num) - 1} above den's {len(self.den) - 1}: the transfer function "
                "must be proper (no pure differentiator)"
            )
        return self


class SecondOrder(_Strict):
    wn: PosFrequency
    zeta: Annotated[float, _q("dimensionless", positive=True)]


class Notch(_Strict):
    """(s^2 + 2 zeta_zero wn s + wn^2)/(s^2 + 2 zeta_pole wn s + wn^2): unit gain away from wn."""

    wn: PosFrequency
    zeta_zero: Annotated[float, _q("dimensionless", nonnegative=True)]
    zeta_pole: Annotated[float, _q("dimensionless", positive=True)]


#: the named element forms (one key each) and what they are
ELEMENT_FORMS = {
    "compensator": "num(s)/den(s)",
    "lead": "T s + 1",
    "lag": "1/(T s + 1)",
    "washout": "T s/(T s + 1)",
    "first_order": "a/(s + a)",
    "proportional_integral": "(s + k_i)/s",
    "second_order": "wn^2/(s^2 + 2 zeta wn s + wn^2)",
    "notch": "(s^2 + 2 zeta_zero wn s + wn^2)/(s^2 + 2 zeta_pole wn s + wn^2)",
}


class Element(_Strict):
    """One transfer-function element: exactly one of the forms of :data:`ELEMENT_FORMS`."""

    compensator: Compensator | None = None
    lead: PosTime | None = None
    lag: PosTime | None = None
    washout: PosTime | None = None
    first_order: PosRate | None = None
    proportional_integral: PosRate | None = None
    second_order: SecondOrder | None = None
    notch: Notch | None = None

    @model_validator(mode="after")
    def _one(self) -> Element:
        given = [k for k in ELEMENT_FORMS if getattr(self, k) is not None]
        if len(given) != 1:
            forms = ", ".join(ELEMENT_FORMS)
            raise ValueError(
                f"an element is exactly one of {forms}; got {', '.join(given) if given else 'none'}"
            )
        for key in ("lead", "lag", "washout"):
            v = getattr(self, key)
            if v is not None and v > MAX_TIME_CONSTANT:
                raise ValueError(f"{key}: {v:.4g} s is longer than {MAX_TIME_CONSTANT:g} s")
        for key in ("first_order", "proportional_integral"):
            v = getattr(self, key)
            if v is not None and 1.0 / v > MAX_TIME_CONSTANT:
                raise ValueError(f"{key}: {v:.4g} 1/s is a time constant longer than {MAX_TIME_CONSTANT:g} s")
        return self

    def polynomials(self) -> tuple[tuple[float, ...], tuple[float, ...]]:
        """(num, den) in descending powers of s."""
        if self.compensator is not None:
            return self.compensator.num, self.compensator.den
        if self.lead is not None:
            return (self.lead, 1.0), (1.0,)
        if self.lag is not None:
            return (1.0,), (self.lag, 1.0)
        if self.washout is not None:
            return (self.washout, 0.0), (self.washout, 1.0)
        if self.first_order is not None:
            return (self.first_order,), (1.0, self.first_order)
        if self.proportional_integral is not None:
            return (1.0, self.proportional_integral), (1.0, 0.0)
        if self.second_order is not None:
            w, z = self.second_order.wn, self.second_order.zeta
            return (w * w,), (1.0, 2.0 * z * w, w * w)
        n = self.notch
        assert n is not None
        return (1.0, 2.0 * n.zeta_zero * n.wn, n.wn**2), (1.0, 2.0 * n.zeta_pole * n.wn, n.wn**2)

    def describe(self) -> str:
        for key in ELEMENT_FORMS:
            v = getattr(self, key)
            if v is None:
                continue
            if isinstance(v, Compensator):
                return f"({_poly_text(v.num)})/({_poly_text(v.den)})"
            if isinstance(v, BaseModel):
                return f"{key} " + " ".join(f"{k} {x:.4g}" for k, x in v.model_dump().items())
            unit = "s" if key in ("lead", "lag", "washout") else "1/s"
            return f"{key} {v:.4g} {unit}"
        return ""


def _poly_text(p: tuple[float, ...]) -> str:
    n = len(p) - 1
    terms = []
    for i, c in enumerate(p):
        k = n - i
        if c == 0:
            continue
        terms.append(f"{c:.4g}" + ("" if k == 0 else ("·s" if k == 1 else f"·s^{k}")))
    return " + ".join(terms).replace("+ -", "− ") or "0"


def _element_list(raw: Any) -> Any:
    """One element mapping or a list of them (in series); a bare ``{num, den}`` mapping is a
    compensator (so a loop's ``compensator: {num: [...], den: [...]}`` reads as written)."""

    def one(x: Any) -> Any:
        return {"compensator": x} if isinstance(x, dict) and ("num" in x or "den" in x) else x

    if isinstance(raw, dict):
        return [one(raw)]
    if isinstance(raw, list):
        if not raw:
            raise ValueError("an empty list of elements: leave the key out instead")
        return [one(x) for x in raw]
    return raw


#: elements in series: one mapping or a list of them
# the schema of the input: one element, a bare {num, den} compensator, or a list of them
Elements = Annotated[
    tuple[Element, ...],
    BeforeValidator(_element_list, json_schema_input_type=Element | Compensator | list[Element | Compensator]),
]


def series(elements: tuple[Element, ...] | None) -> tuple[np.ndarray, np.ndarray]:
    """(num, den) of ``elements`` in series (1/1 for none), descending powers of s."""
    num, den = np.array([1.0]), np.array([1.0])
    for el in elements or ():
        n, d = el.polynomials()
        num, den = np.polymul(num, n), np.polymul(den, d)
    return num, den


def relative_degree(elements: tuple[Element, ...] | None) -> int:
    """Poles minus zeros of ``elements`` in series (negative: improper)."""
    num, den = series(elements)
    return len(den) - len(num)


class StepLimits(_Strict):
    """Upper limits on a loop's closed-loop unit-step response (``step_limits:``): rise time
    (10-90 %), settling time (2 %) and overshoot (percent of the steady state), at least one,
    with where they come from and whether they were checked on that page."""

    rise_time: PosTime | None = None
    settling_time: PosTime | None = None
    overshoot: Annotated[float, _q("percent", nonnegative=True)] | None = None
    source: str
    verified: bool = False

    @model_validator(mode="after")
    def _some(self) -> StepLimits:
        if self.rise_time is None and self.settling_time is None and self.overshoot is None:
            raise ValueError("step_limits: give at least one of rise_time, settling_time, overshoot")
        if not self.source.strip():
            raise ValueError("step_limits: source: where the limits come from (a requirement, the book's page)")
        return self


class Flare(_Strict):
    """The flare geometry of an ``hdot`` flare-coupler loop (Roskam Part II eqns 11.33-11.42):
    the glideslope angle, the touchdown point's distance past the glideslope transmitter and
    the touchdown time in units of the flare's time constant (the book: 2.5 deg, 1,100 ft, 4)."""

    glideslope: PosAngle
    touchdown_distance: PosLength
    touchdown_time: Annotated[float, _q("dimensionless", positive=True)] = 4.0

    @model_validator(mode="after")
    def _sensible(self) -> Flare:
        if not self.glideslope < math.radians(30.0):
            raise ValueError(f"glideslope: {math.degrees(self.glideslope):.4g} deg is no glideslope (below 30 deg)")
        if not self.touchdown_time > 1.0:
            raise ValueError(f"touchdown_time: {self.touchdown_time:.4g} tau: touchdown comes after t = tau (above 1)")
        return self


class Beam(_Strict):
    """The beam a ``*_error`` loop measures against: ``angle`` (rad; glide path angle or the
    localizer half-width) and ``distance`` R (ft), the slant range to the transmitter."""

    angle: Annotated[float, _q("deg", "rad", positive=True)]
    distance: Annotated[float, _q("ft", positive=True)]

    @model_validator(mode="after")
    def _sizes(self) -> Beam:
        if self.angle >= math.radians(45.0):
            raise ValueError(f"angle: {math.degrees(self.angle):.4g} deg: a beam angle is a few degrees (below 45 deg)")
        if self.distance > MAX_BEAM_DISTANCE:
            raise ValueError(f"distance: {self.distance:.4g} ft is beyond {MAX_BEAM_DISTANCE:g} ft of slant range")
        return self


class Loop(BaseModel):
    """One feedback loop of the ``sas`` block (internal units: s, 1/s, rad per input unit)."""

    model_config = ConfigDict(extra="forbid", frozen=True)

    name: str
    input: Literal[
        "u", "alpha", "q", "theta", "nz", "h", "beta", "p", "r", "phi",
        "gamma", "hdot", "mach",  # longitudinal path signals
        "psi", "glideslope_deviation", "glideslope_error", "localizer_deviation", "localizer_error",
    ]
    surface: Literal["elevator", "aileron", "rudder", "throttle"] | None = None
    # a cascade: this loop's output gain*H(s)*input is the reference of the loop so named,
    # whose surface then moves by gain_t*H_t(s)*(input_t - reference) (check_targets)
    target: str | None = None
    gain: Any
    washout: PosTime | None = None
    actuator: Any = None
    sensor: PosTime | None = None
    lead: PosTime | None = None
    lag: PosTime | None = None
    delay: PosTime | None = None
    pade_order: Literal[1, 2] = 1
    sample_period: PosTime | None = None
    compensator: Elements | None = None  # general transfer functions in series (after the named ones)
    mode: Literal["short_period", "phugoid", "dutch_roll", "roll", "spiral", "roll_spiral"] | None = None
    # the autopilot mode the loop belongs to (workbench/data/autopilot_modes.yaml); checked with
    # the engage logic of the whole list by workbench.aircraft.autopilot.check_modes at load
    autopilot_mode: str | None = None
    # what the loop's unit-step response should meet (a requirement or the book's value), marked
    # and compared in the report's autopilot-mode section; the loops do not depend on it
    step_limits: StepLimits | None = None
    # an hdot loop that is a flare coupler: its response from the flare height (dynamics/flare.py)
    flare: Flare | None = None
    beam: Beam | None = None  # required on glideslope_error / localizer_error, refused elsewhere

    @field_validator("name")
    @classmethod
    def _name(cls, v: str) -> str:
        if not v.strip():
            raise ValueError("the loop needs a name")
        return v

    @field_validator("actuator", mode="before")
    @classmethod
    def _actuator(cls, v: Any) -> float | None:
        if v is None:
            return None
        return _q("1/s", positive=True).func(v)

    @model_validator(mode="after")
    def _consistent(self) -> Loop:
        if self.input in BEAM_SIGNALS and self.beam is None:
            raise ValueError(
                f"beam: a loop on {self.input!r} needs beam: {{angle: ..., distance: ...}} (the beam angle and "
                "the slant range to the transmitter)"
            )
        if self.input not in BEAM_SIGNALS and self.beam is not None:
            raise ValueError(
                f"beam: only a loop on {' or '.join(BEAM_SIGNALS)} measures against a beam, not one on {self.input!r}"
            )
        if (self.surface is None) == (self.target is None):
            raise ValueError(
                "a loop drives exactly one of `surface:` (a control surface) or `target:` (the reference "
                "of another loop, a cascade); got " + ("both" if self.surface is not None else "neither")
            )
        if self.target is not None:
            if not self.target.strip():
                raise ValueError("target: the name of the loop whose reference this loop commands")
            if self.actuator is not None:
                raise ValueError("actuator: a loop with a `target:` moves no surface (its target's actuator does)")
        elif self.surface is not None and INPUT_AXIS[self.input] != SURFACE_AXIS[self.surface]:
            raise ValueError(
                f"input {self.input!r} is {INPUT_AXIS[self.input]} but surface {self.surface!r} is "
                f"{SURFACE_AXIS[self.surface]}: a loop must stay in one axis"
            )
        if self.flare is not None and self.input != "hdot":
            raise ValueError(f"flare: a flare coupler senses hdot (the sink rate), not {self.input!r}")
        # a compensator is proper by itself; one with a pole excess may carry the lead
        if self.lead is not None and self.lag is None and self.sensor is None and relative_degree(self.compensator) < 1:
            raise ValueError(
                "a lead (T s + 1) needs a lag or a sensor lag beside it (H(s) must be proper; "
                "for a pilot, the neuromuscular lag T_N)"
            )
        unit = GAIN_UNITS[self.input]
        try:
            object.__setattr__(self, "gain", to_internal(self.gain, unit, fixed=True))  # the unit is the contract's
        except UnitParseError as exc:
            raise ValueError(f"gain: {exc}") from None
        if abs(self.gain) > MAX_GAIN:
            raise ValueError(f"gain: {self.gain:.4g} {unit} is beyond ±{MAX_GAIN:g} {unit}: no surface moves that far")
        for key in ("washout", "sensor", "lead", "lag", "delay", "sample_period"):
            value = getattr(self, key)
            if value is not None and value > MAX_TIME_CONSTANT:
                raise ValueError(f"{key}: {value:.4g} s is longer than {MAX_TIME_CONSTANT:g} s")
        if self.actuator is not None and 1.0 / self.actuator > MAX_TIME_CONSTANT:
            raise ValueError(
                f"actuator: {self.actuator:.4g} 1/s is a time constant of {1.0 / self.actuator:.4g} s, "
                f"longer than {MAX_TIME_CONSTANT:g} s"
            )
        return self

    @property
    def axis(self) -> str:
        return SURFACE_AXIS[self.surface] if self.surface is not None else INPUT_AXIS[self.input]

    @property
    def gain_unit(self) -> str:
        return GAIN_UNITS[self.input]

    @property
    def affected_mode(self) -> str:
        return self.mode or DEFAULT_MODE[self.input]



def check_targets(loops: list[Loop] | tuple[Loop, ...]) -> None:
    """The cascades of one ``sas`` list: every ``target:`` names another loop of the list, on
    the same axis, and following targets never comes back to a loop (no cycle). A ValueError
    names the loop and the key otherwise."""
    by_name = {lp.name: lp for lp in loops}
    for lp in loops:
        if lp.target is None:
            continue
        inner = by_name.get(lp.target)
        if inner is None:
            known = ", ".join(repr(n) for n in by_name if n != lp.name) or "none"
            raise ValueError(f"loop {lp.name!r}: target: {lp.target!r} is not a loop of this sas list (loops: {known})")
        if inner.axis != lp.axis:
            raise ValueError(
                f"loop {lp.name!r}: target: {lp.target!r} is a {inner.axis} loop but {lp.name!r} senses "
                f"{lp.input!r} ({lp.axis}): a cascade stays in one axis"
            )
        seen = [lp.name]
        cur: Loop | None = inner
        while cur is not None:
            if cur.name in seen:
                chain = " -> ".join([*seen, cur.name])
                raise ValueError(f"loop {lp.name!r}: target: the cascade {chain} is a cycle")
            seen.append(cur.name)
            cur = by_name.get(cur.target) if cur.target is not None else None
