"""The planform file and the generator of the ``aeroelastic`` block (issue 17, item 2).

A planform file (YAML, documented in the README, "The planform file") describes lifting surfaces by
span stations, chords, leading-edge position or quarter-chord sweep, section lift slope,
elastic axis and beam stiffnesses. :func:`build_block` turns it into the panel model of
Roskam Part II chapter 7 in influence-coefficient form:

- [A] (ft^2/rad, eqn 7.23), the normal force on panel i per rad of incidence at panel j per
  unit q̄, by **strip** theory (a 2-D lumped-vortex chordwise discretisation per streamwise
  strip: vortex at each panel's 1/4 point, control point at its 3/4 point, scaled by a/2π;
  no spanwise induction) or by a **vortex lattice** (horseshoe vortices on both sides of
  every surface, Biot–Savart, the same chordwise layout);
- [C] (rad/lbf, eqn 7.45), the streamwise incidence change at panel i per lbf of normal
  force at panel j, from a cantilever beam along a straight elastic axis, clamped at the
  root, each side independent: torsion θ(s_i) per torque at s_j = ∫_0^min ds/GJ, bending
  slope per force = ∫_0^min (s_j − s)/EI ds, and Δθ = θ cos Λ − w' sin Λ.

Sign conventions are those of :mod:`workbench.aircraft.aeroelastic` (x forward of the
c.g., y right; lifting normals up; the vertical tail's normal toward −y and its incidence
the sideslip-type angle). Control columns: elevator +1 (trailing edge down), aileron −1 on
the right wing and +1 on the left (right aileron trailing edge up positive, the sign of
Roskam's C_lδa > 0 and of ``aircraft.state_space``), rudder −1 (trailing edge left
positive, C_nδr < 0). Each panel's x, y is its **load point** (the bound vortex, 1/4 of the
panel chord), where its normal force acts; the 3/4-point boundary condition is inside [A].

AeroSandbox's ``VortexLatticeMethod`` was looked at for [A]: it solves one operating
point at a time and keeps its normalwash matrix a local of ``run()``, so it gives no
force-per-panel-incidence matrix; it would also pull casadi into the environment for a
few dozen lines of numpy. The lattice here is written with numpy for that reason.
"""

from __future__ import annotations

import math
from dataclasses import dataclass
from pathlib import Path
from typing import Annotated, Any, Literal

import numpy as np
import yaml
from pydantic import BaseModel, BeforeValidator, ConfigDict, Field, ValidationError, model_validator

from workbench.errors import InputError, quote
from workbench.units import BARE_NUMBERS, UnitParseError, to_internal

__all__ = [
    "PlanformFile",
    "Surface",
    "Control",
    "PanelSet",
    "read_planform",
    "parse_planform",
    "build_panels",
    "build_block",
    "block_yaml",
    "section_matrix",
    "SURFACES",
    "CONTROL_SIGN",
]

#: the surfaces a planform file may hold, in panel order
SurfaceLabel = Literal["wing", "htail", "vtail"]
SURFACES: tuple[SurfaceLabel, ...] = ("wing", "htail", "vtail")

#: control -> (surfaces it may sit on, sign of its column on the right side or the fin,
#: sign on the left side). Aileron: right trailing edge up positive (Roskam, C_lδa > 0), so the
#: right wing's incidence falls; elevator trailing edge down; rudder trailing edge left, which
#: pushes the fin to the right, against its normal (toward −y).
ControlName = Literal["aileron", "elevator", "rudder"]
CONTROL_SIGN: dict[ControlName, tuple[tuple[str, ...], float, float]] = {
    "aileron": (("wing", "htail"), -1.0, +1.0),
    "elevator": (("wing", "htail"), +1.0, +1.0),
    "rudder": (("vtail",), -1.0, -1.0),
}

MAX_PANELS = 220  # two n x n matrices stay under the aircraft loader's 100,000 YAML values

_PROVENANCE = {"published", "estimated", "verified", "note", "source"}


# ------------------------------------------------------------------ quantity parsing


def _quantity(
    unit: str, internal: str | None = None, *, positive: bool = False, fixed: bool = False
) -> BeforeValidator:
    def parse(raw: Any) -> float:
        try:
            value = to_internal(raw, unit, internal, fixed=fixed)
        except UnitParseError as exc:
            raise ValueError(str(exc)) from None
        if positive and not value > 0:
            raise ValueError(f"{quote(raw)} must be positive")
        return value

    return BeforeValidator(parse)


def _fraction(raw: Any) -> float:
    try:
        value = to_internal(raw, "dimensionless")
    except UnitParseError as exc:
        raise ValueError(str(exc)) from None
    if not 0.0 < value < 1.0:
        raise ValueError(f"{quote(raw)} must lie strictly between 0 and 1 (a fraction of the chord)")
    return value


Length = Annotated[float, _quantity("ft")]
PositiveLength = Annotated[float, _quantity("ft", positive=True)]
Angle = Annotated[float, _quantity("deg", "rad")]
LiftSlope = Annotated[float, _quantity("1/rad", positive=True, fixed=True)]
Stiffness = Annotated[float, _quantity("lbf*ft**2", positive=True)]
MassPerLength = Annotated[float, _quantity("slug/ft")]
Fraction = Annotated[float, BeforeValidator(_fraction)]


class _Strict(BaseModel):
    model_config = ConfigDict(extra="forbid", frozen=True)


class Control(_Strict):
    """A trailing-edge control: its spanwise extent (span stations) and chord fraction E."""

    span: tuple[Length, Length]
    chord_fraction: Fraction

    @model_validator(mode="after")
    def _order(self) -> Control:
        if not 0.0 <= self.span[0] < self.span[1]:
            raise ValueError("span must be [inner, outer] span stations with 0 <= inner < outer")
        return self


class Surface(_Strict):
    """One lifting surface's semi-span (mirrored for wing and htail; the vtail is single)."""

    span_stations: list[Length] = Field(min_length=2)
    chord: list[PositiveLength] = Field(min_length=2)
    x_le: Length | list[Length]
    sweep: Angle | None = None  # of the quarter-chord line, with a scalar x_le
    z: Length = 0.0
    lift_slope: LiftSlope | list[LiftSlope] = 2.0 * math.pi
    elastic_axis: Fraction
    GJ: Stiffness | list[Stiffness]
    EI: Stiffness | list[Stiffness]
    mass: MassPerLength | list[MassPerLength] | None = None
    mass_axis: Fraction | None = None
    clamp: Length | None = None
    strips: int = Field(default=10, ge=1, le=200)
    chordwise: int = Field(default=1, ge=1, le=64)
    controls: dict[ControlName, Control] = Field(default_factory=dict)

    @model_validator(mode="after")
    def _consistent(self) -> Surface:
        s = self.span_stations
        n = len(s)
        if s[0] < 0 or any(b <= a for a, b in zip(s, s[1:])):
            raise ValueError("span_stations must be >= 0 and strictly increasing (root first)")
        for key in ("chord", "x_le", "lift_slope", "GJ", "EI", "mass"):
            value = getattr(self, key)
            if isinstance(value, list) and len(value) != n:
                raise ValueError(f"{key}: {len(value)} values for {n} span_stations")
        if isinstance(self.x_le, list) and self.sweep is not None:
            raise ValueError("give either x_le per station or a root x_le with sweep, not both")
        if self.mass is not None and any(m < 0 for m in np.atleast_1d(self.mass)):
            raise ValueError("mass: a mass per length cannot be negative")
        if self.clamp is not None and not s[0] <= self.clamp < s[-1]:
            raise ValueError("clamp must lie between the first and the last span station")
        hinge = {c.chord_fraction for c in self.controls.values()}
        if len(hinge) > 1:
            raise ValueError("controls: every control of one surface must have the same chord_fraction")
        if hinge and self.chordwise < 2:
            raise ValueError("chordwise must be at least 2 on a surface with a control (one panel on the control)")
        for name, c in self.controls.items():
            if c.span[0] < s[0] or c.span[1] > s[-1]:
                raise ValueError(f"controls.{name}.span must lie within the span stations {s[0]:g}..{s[-1]:g} ft")
        return self


class PlanformFile(_Strict):
    """The whole planform file."""

    source: str = Field(min_length=1)
    name: str | None = None
    notes: str | None = None
    default_units: Literal["us-customary"] | None = None
    method: Literal["strip", "vlm"] = "strip"
    use: Literal["rigid", "elastic"] = "rigid"
    surfaces: dict[SurfaceLabel, Surface] = Field(min_length=1)

    @model_validator(mode="after")
    def _controls(self) -> PlanformFile:
        masses = {s.mass is not None for s in self.surfaces.values()}
        if len(masses) > 1:
            raise ValueError("mass: give a mass per length on every surface or on none")
        for label, surf in self.surfaces.items():
            for name in surf.controls:
                allowed = CONTROL_SIGN[name][0]
                if label not in allowed:
                    raise ValueError(f"surfaces.{label}.controls.{name}: a {name} may sit on {' or '.join(allowed)}")
        return self


# ------------------------------------------------------------------ reading


def _strip_provenance(data: Any) -> Any:
    """``{value: x, verified: false, note: ...}`` (or published/estimated/source) -> x."""
    if isinstance(data, dict):
        keys = set(data)
        if "value" in keys and keys - {"value"} and keys - {"value"} <= _PROVENANCE:
            return _strip_provenance(data["value"])
        return {k: _strip_provenance(v) for k, v in data.items()}
    if isinstance(data, list):
        return [_strip_provenance(v) for v in data]
    return data


def _key(loc: tuple[Any, ...]) -> str:
    """The dotted key of a pydantic error location, without its union-member tags."""
    tags = ("function-", "list[", "tuple[", "dict[")
    parts = [str(p) for p in loc if not (isinstance(p, str) and (p.startswith(tags) or p in _TYPE_TAGS))]
    return ".".join(parts)


_TYPE_TAGS = {"float", "int", "str", "list", "none", "null", "Surface", "Control"}


def parse_planform(text: str, path: str = "<planform>") -> PlanformFile:
    """The validated planform file; :class:`InputError` naming the file and key otherwise."""
    try:
        raw = yaml.safe_load(text)
    except yaml.MarkedYAMLError as exc:
        mark = exc.problem_mark or exc.context_mark
        raise InputError(
            f"YAML syntax error: {exc.problem or exc.context or 'invalid YAML'}",
            file=path,
            line=mark.line + 1 if mark else None,
        ) from None
    except yaml.YAMLError as exc:
        raise InputError(f"YAML error: {exc}", file=path) from None
    if not isinstance(raw, dict):
        raise InputError("expected a mapping of keys at the top level", file=path)
    data = _strip_provenance(raw)
    token = BARE_NUMBERS.set(data.get("default_units") == "us-customary")
    try:
        model = PlanformFile.model_validate(data)
    except ValidationError as exc:
        # an unknown key first (a typo explains the rest); else the deepest location: of a
        # union (a value or a list of values per station) the member the user meant
        errors = sorted(exc.errors(), key=lambda e: (e["type"] != "extra_forbidden", -len(e["loc"])))
        err = errors[0]
        msg = str(err["msg"]).removeprefix("Value error, ")
        key = _key(tuple(err["loc"]))
        if err["type"] == "extra_forbidden":
            msg = "unknown key (the documentation's 'Planform files' page, docs/planform.md, lists the keys)"
        elif not key and msg.startswith("surfaces.") and ": " in msg:  # a check across surfaces names its key
            key, msg = msg.split(": ", 1)
        raise InputError(msg, file=path, key=key or None) from None
    finally:
        BARE_NUMBERS.reset(token)
    return model


def read_planform(path: str | Path) -> PlanformFile:
    """Read and validate a planform file."""
    from workbench.aircraft.loader import read_text

    return parse_planform(read_text(path), str(path))


# ------------------------------------------------------------------ geometry


def _per_station(value: float | list[float] | None, n: int) -> np.ndarray | None:
    if value is None:
        return None
    return np.full(n, float(value)) if not isinstance(value, list) else np.asarray(value, dtype=float)


def _breakpoints(s: Surface) -> np.ndarray:
    pts = {s.span_stations[0], s.span_stations[-1], *s.span_stations}
    for c in s.controls.values():
        pts.update(c.span)
    if s.clamp is not None:
        pts.add(s.clamp)
    return np.array(sorted(pts))


def _strip_edges(s: Surface) -> np.ndarray:
    """Strip edges (span stations): the breakpoints (stations, control ends, clamp) are edges;
    ``strips`` is shared among the intervals by length (largest remainder, at least one each)."""
    bp = _breakpoints(s)
    lengths = np.diff(bp)
    n = max(s.strips, lengths.size)
    share = lengths / lengths.sum() * n
    counts = np.maximum(1, np.floor(share).astype(int))
    while counts.sum() < n:
        counts[np.argmax(share - counts)] += 1
    while counts.sum() > n:
        counts[np.argmax(np.where(counts > 1, counts - share, -np.inf))] -= 1
    edges = [bp[0]]
    for a, b, k in zip(bp[:-1], bp[1:], counts):
        edges.extend(np.linspace(a, b, k + 1)[1:])
    return np.asarray(edges)


def _strip_count(s: Surface) -> int:
    return int(_strip_edges(s).size - 1)


def _chord_fractions(s: Surface) -> np.ndarray:
    """Chordwise panel edges as fractions of the local chord from the leading edge; the hinge
    line of the surface's controls is a panel edge (the aft panels are the control's)."""
    m = s.chordwise
    if not s.controls:
        return np.linspace(0.0, 1.0, m + 1)
    e = next(iter(s.controls.values())).chord_fraction
    aft = min(m - 1, max(1, round(m * e)))
    return np.concatenate([np.linspace(0.0, 1.0 - e, m - aft + 1), np.linspace(1.0 - e, 1.0, aft + 1)[1:]])


@dataclass(frozen=True)
class _Planform:
    """A surface's planform functions of the span station."""

    stations: np.ndarray
    chord: np.ndarray
    x_le: np.ndarray
    slope: np.ndarray

    def at(self, eta: np.ndarray | float) -> tuple[np.ndarray, np.ndarray, np.ndarray]:
        c = np.interp(eta, self.stations, self.chord)
        return c, np.interp(eta, self.stations, self.x_le), np.interp(eta, self.stations, self.slope)


def _planform(s: Surface) -> _Planform:
    st = np.asarray(s.span_stations, dtype=float)
    n = st.size
    chord = np.asarray(s.chord, dtype=float)
    if isinstance(s.x_le, list):
        x_le = np.asarray(s.x_le, dtype=float)
    else:  # root leading edge and the quarter-chord sweep (x positive forward: sweepback moves aft)
        x_qc = (s.x_le - chord[0] / 4.0) - (st - st[0]) * math.tan(s.sweep or 0.0)
        x_le = x_qc + chord / 4.0
    slope = _per_station(s.lift_slope, n)
    assert slope is not None
    return _Planform(st, chord, x_le, slope)


@dataclass(frozen=True)
class PanelSet:
    """The panels of a planform, in block order, with what [A] and [C] need."""

    label: list[str]
    side: np.ndarray  # +1 right (or the fin), -1 left
    x: np.ndarray  # ft, load point (1/4 of the panel), forward of the c.g.
    y: np.ndarray  # ft
    z: np.ndarray  # ft, height (vlm only)
    area: np.ndarray  # ft^2
    mass: np.ndarray | None
    controls: dict[str, np.ndarray]
    # for the lattice: bound-leg ends and the control point, (X aft, y right, z up), ft
    bound_a: np.ndarray  # [n, 3]
    bound_b: np.ndarray  # [n, 3]
    control_point: np.ndarray  # [n, 3]
    normal: np.ndarray  # [n, 3]
    slope: np.ndarray  # [n] section lift slope, per rad
    strip: np.ndarray  # [n] strip index (global), for the strip method
    # per surface-side: (indices, beam flexibility matrix) for [C]
    beams: list[tuple[np.ndarray, np.ndarray]]

    @property
    def size(self) -> int:
        return int(self.x.size)


def _beam_flexibility(s: Surface, pf: _Planform, x: np.ndarray, eta: np.ndarray) -> np.ndarray:
    """[C] of one side of one surface: load points (x forward, eta the span station), both
    in the surface's planform coordinates. A straight elastic axis from the clamp to the tip
    at ``elastic_axis`` of the chord, clamped at the root; loads inboard of the clamp (or
    projecting behind it) go to the fuselage, loads projecting beyond the tip act through a
    rigid arm."""
    eta0 = s.span_stations[0] if s.clamp is None else s.clamp
    eta1 = s.span_stations[-1]
    c0, xle0, _ = pf.at(eta0)
    c1, xle1, _ = pf.at(eta1)
    root = np.array([float(xle0) - s.elastic_axis * float(c0), eta0])
    tip = np.array([float(xle1) - s.elastic_axis * float(c1), eta1])
    length = float(np.hypot(*(tip - root)))
    t = (tip - root) / length  # along the axis, outward
    sin_sweep, cos_sweep = -t[0], t[1]  # sweepback positive (the tip aft)
    forward = np.array([t[1], -t[0]])  # perpendicular to the axis, forward
    rel = np.stack([x, eta], axis=1) - root
    s_load = rel @ t  # beam station of each load point
    arm = rel @ forward  # distance ahead of the elastic axis
    # cumulative integrals along the beam of 1/GJ, 1/EI and s/EI (trapezoid on a fine grid:
    # exact for uniform beams, O(h^2) for stations-interpolated GJ(y), EI(y))
    grid = np.linspace(0.0, length, 4001)
    eta_grid = eta0 + grid * cos_sweep
    st = np.asarray(s.span_stations, dtype=float)
    gj = np.asarray(np.interp(eta_grid, st, _per_station(s.GJ, st.size)))  # type: ignore[arg-type]
    ei = np.asarray(np.interp(eta_grid, st, _per_station(s.EI, st.size)))  # type: ignore[arg-type]

    def cumulative(f: np.ndarray) -> np.ndarray:
        return np.concatenate([[0.0], np.cumsum(0.5 * (f[1:] + f[:-1]) * np.diff(grid))])

    F_t, G0, G1 = cumulative(1.0 / gj), cumulative(1.0 / ei), cumulative(grid / ei)
    upper = np.clip(np.minimum.outer(s_load, s_load), 0.0, length)  # [i, j]
    torsion = np.interp(upper, grid, F_t) * arm[None, :]  # twist at i per unit force at j
    slope = s_load[None, :] * np.interp(upper, grid, G0) - np.interp(upper, grid, G1)
    flex = cos_sweep * torsion - sin_sweep * slope
    outside = (eta < eta0 - 1e-9) | (s_load <= 0.0)
    flex[outside, :] = 0.0
    flex[:, outside] = 0.0
    return flex


def build_panels(pf_file: PlanformFile) -> PanelSet:
    """Lay out the panels of every surface (right side then left, root to tip, leading edge
    to trailing edge) and the beams that carry them."""
    cols: dict[str, list[Any]] = {k: [] for k in ("label", "side", "x", "y", "z", "area", "mass", "slope", "strip")}
    geo: dict[str, list[np.ndarray]] = {k: [] for k in ("a", "b", "cp", "n")}
    controls: dict[str, list[np.ndarray]] = {}
    beams: list[tuple[np.ndarray, np.ndarray]] = []
    ctrl_names: list[ControlName] = [n for n in CONTROL_SIGN if any(n in s.controls for s in pf_file.surfaces.values())]
    start = 0
    strip0 = 0
    for label in SURFACES:
        surf = pf_file.surfaces.get(label)
        if surf is None:
            continue
        pf = _planform(surf)
        edges = _strip_edges(surf)
        frac = _chord_fractions(surf)
        ea, eb = edges[:-1], edges[1:]
        em = 0.5 * (ea + eb)
        ca, xa, _ = pf.at(ea)
        cb, xb, _ = pf.at(eb)
        cm, xm, am = pf.at(em)
        f0, f1 = frac[:-1], frac[1:]
        df = f1 - f0
        # [strip, chordwise] arrays
        x_load = xm[:, None] - (f0 + df / 4.0)[None, :] * cm[:, None]
        eta_load = np.broadcast_to(em[:, None], x_load.shape)
        area = (eb - ea)[:, None] * df[None, :] * cm[:, None]
        xa_q = xa[:, None] - (f0 + df / 4.0)[None, :] * ca[:, None]
        xb_q = xb[:, None] - (f0 + df / 4.0)[None, :] * cb[:, None]
        x_cp = xm[:, None] - (f0 + 0.75 * df)[None, :] * cm[:, None]
        mass = None
        if surf.mass is not None:
            mpl = np.interp(em, pf.stations, _per_station(surf.mass, pf.stations.size))  # type: ignore[arg-type]
            mass = _distribute_mass(mpl * (eb - ea), xm - (surf.mass_axis or surf.elastic_axis) * cm, x_load)
        ns, m = x_load.shape
        ctl_cols = {}
        for name in ctrl_names:
            on = np.zeros((ns, m))
            c = surf.controls.get(name)
            if c is not None:
                span_on = (em > c.span[0]) & (em < c.span[1])
                chord_on = f0 >= 1.0 - c.chord_fraction - 1e-12
                on = np.outer(span_on, chord_on).astype(float)
            ctl_cols[name] = on
        sides = (1.0,) if label == "vtail" else (1.0, -1.0)
        flex = _beam_flexibility(surf, pf, x_load.ravel(), eta_load.ravel())
        for side in sides:
            n = ns * m
            idx = np.arange(start, start + n)
            beams.append((idx, flex))
            start += n
            cols["label"].extend([label] * n)
            cols["side"].append(np.full(n, side))
            cols["x"].append(x_load.ravel())
            cols["area"].append(area.ravel())
            cols["slope"].append(np.repeat(am, m))
            cols["strip"].append(strip0 + np.repeat(np.arange(ns), m))
            strip0 += ns
            if mass is not None:
                cols["mass"].append(mass.ravel())
            zeros = np.zeros(n)
            if label == "vtail":  # the fin in the plane of symmetry, span upward
                cols["y"].append(zeros)
                cols["z"].append(surf.z + eta_load.ravel())
                lo = np.stack([-xa_q.ravel(), zeros, surf.z + np.repeat(ea, m)], axis=1)
                hi = np.stack([-xb_q.ravel(), zeros, surf.z + np.repeat(eb, m)], axis=1)
                cp = np.stack([-x_cp.ravel(), zeros, surf.z + eta_load.ravel()], axis=1)
                normal = np.tile([0.0, -1.0, 0.0], (n, 1))
            else:
                cols["y"].append(side * eta_load.ravel())
                cols["z"].append(np.full(n, surf.z))
                ya, yb = side * np.repeat(ea, m), side * np.repeat(eb, m)
                pa = np.stack([-xa_q.ravel(), ya, np.full(n, surf.z)], axis=1)
                pb = np.stack([-xb_q.ravel(), yb, np.full(n, surf.z)], axis=1)
                lo, hi = (pa, pb) if side > 0 else (pb, pa)  # bound leg toward +y
                cp = np.stack([-x_cp.ravel(), side * eta_load.ravel(), np.full(n, surf.z)], axis=1)
                normal = np.tile([0.0, 0.0, 1.0], (n, 1))
            geo["a"].append(lo)
            geo["b"].append(hi)
            geo["cp"].append(cp)
            geo["n"].append(normal)
            for name in ctrl_names:
                sign = CONTROL_SIGN[name][1] if side > 0 else CONTROL_SIGN[name][2]
                controls.setdefault(name, []).append(sign * ctl_cols[name].ravel())
    has_mass = all(s.mass is not None for s in pf_file.surfaces.values())
    return PanelSet(
        label=cols["label"],
        side=np.concatenate(cols["side"]),
        x=np.concatenate(cols["x"]),
        y=np.concatenate(cols["y"]),
        z=np.concatenate(cols["z"]),
        area=np.concatenate(cols["area"]),
        mass=np.concatenate(cols["mass"]) if has_mass else None,
        controls={k: np.concatenate(v) for k, v in controls.items()},
        bound_a=np.concatenate(geo["a"]),
        bound_b=np.concatenate(geo["b"]),
        control_point=np.concatenate(geo["cp"]),
        normal=np.concatenate(geo["n"]),
        slope=np.concatenate(cols["slope"]),
        strip=np.concatenate(cols["strip"]),
        beams=beams,
    )


def _distribute_mass(strip_mass: np.ndarray, x_cg: np.ndarray, x_load: np.ndarray) -> np.ndarray:
    """Each strip's mass split between the two load points bracketing its section c.g. (so the
    first moment is kept); a c.g. outside the load points goes to the nearest one."""
    ns, m = x_load.shape
    out = np.zeros((ns, m))
    for k in range(ns):
        xs = x_load[k]  # decreasing (leading edge first)
        if m == 1 or x_cg[k] >= xs[0]:
            out[k, 0] = strip_mass[k]
        elif x_cg[k] <= xs[-1]:
            out[k, -1] = strip_mass[k]
        else:
            j = int(np.searchsorted(-xs, -x_cg[k])) - 1
            w = (xs[j] - x_cg[k]) / (xs[j] - xs[j + 1])
            out[k, j], out[k, j + 1] = strip_mass[k] * (1.0 - w), strip_mass[k] * w
    return out


# ------------------------------------------------------------------ aerodynamics


def section_matrix(fractions: np.ndarray) -> np.ndarray:
    """The 2-D lumped-vortex matrix of one strip per unit chord and unit width, for a = 2π:
    the lift of chordwise panel p per rad of incidence at panel q (vortex at each panel's 1/4
    point, control point at its 3/4 point). Summed over p it gives c_l per rad, exactly 2π for
    uniform incidence."""
    f0, f1 = fractions[:-1], fractions[1:]
    df = f1 - f0
    x_v = f0 + df / 4.0
    x_c = f0 + 0.75 * df
    K = 1.0 / (2.0 * math.pi * (x_c[:, None] - x_v[None, :]))  # downwash per unit circulation
    return 2.0 * np.linalg.inv(K)  # N/(q c) = 2 Γ/(U c), Γ = U K^-1 θ


def _strip_aic(
    p: PanelSet, fractions_of: dict[int, np.ndarray], chord_of: dict[int, float], width_of: dict[int, float]
) -> np.ndarray:
    """[A] of strip theory: block-diagonal by strip (no spanwise induction)."""
    n = p.size
    A = np.zeros((n, n))
    for k in np.unique(p.strip):
        idx = np.flatnonzero(p.strip == k)
        S = section_matrix(fractions_of[int(k)])
        A[np.ix_(idx, idx)] = (p.slope[idx][:, None] / (2.0 * math.pi)) * S * chord_of[int(k)] * width_of[int(k)]
    return A


def _segment(P: np.ndarray, A: np.ndarray, B: np.ndarray, core: float) -> np.ndarray:
    """Velocity at points P [n,1,3] of unit-strength straight vortex segments A->B [1,m,3]."""
    r1, r2 = P - A, P - B
    r0 = B - A
    cross = np.cross(r1, r2)
    n1, n2 = np.linalg.norm(r1, axis=-1), np.linalg.norm(r2, axis=-1)
    denom = np.sum(cross * cross, axis=-1) + (core * np.linalg.norm(r0, axis=-1)) ** 2
    k = np.sum(r0 * (r1 / n1[..., None] - r2 / n2[..., None]), axis=-1) / (4.0 * math.pi * denom)
    return cross * k[..., None]


def _semi_infinite(P: np.ndarray, A: np.ndarray, d: np.ndarray, core: float) -> np.ndarray:
    """Velocity at P of a unit vortex from A to infinity along the unit vector d."""
    r = P - A
    dxr = np.cross(np.broadcast_to(d, r.shape), r)
    rn = np.linalg.norm(r, axis=-1)
    denom = np.sum(dxr * dxr, axis=-1) + core**2
    k = (1.0 + (r @ d) / rn) / (4.0 * math.pi * denom)
    return dxr * k[..., None]


def horseshoe_normalwash(p: PanelSet, core: float) -> np.ndarray:
    """D[i, j]: velocity along panel i's normal at its control point per unit circulation of
    horseshoe j (trailing legs to +infinity along X aft, the free stream's direction)."""
    P = p.control_point[:, None, :]
    A, B = p.bound_a[None, :, :], p.bound_b[None, :, :]
    aft = np.array([1.0, 0.0, 0.0])
    v = _segment(P, A, B, core) + _semi_infinite(P, B, aft, core) - _semi_infinite(P, A, aft, core)
    return np.einsum("ijk,ik->ij", v, p.normal)


def vlm_aic(p: PanelSet) -> np.ndarray:
    """[A] by the horseshoe vortex lattice (U = 1): tangency D Γ = −θ, and the normal force
    of panel j, ρ U Γ_j (X̂ × l_j)·n_j, per q̄; rows scaled by the section's a/2π."""
    span = float(np.ptp(np.concatenate([p.bound_a, p.bound_b])[:, 1:], axis=0).max())
    D = horseshoe_normalwash(p, core=1e-6 * span)
    leg = p.bound_b - p.bound_a
    w = np.einsum("ij,ij->i", np.cross(np.array([1.0, 0.0, 0.0]), leg), p.normal)
    A = -2.0 * w[:, None] * np.linalg.inv(D)
    return (p.slope / (2.0 * math.pi))[:, None] * A


# ------------------------------------------------------------------ the block


def _strip_tables(pf_file: PlanformFile) -> tuple[dict[int, np.ndarray], dict[int, float], dict[int, float]]:
    """Per strip (numbered as :func:`build_panels` numbers them): chordwise fractions, chord, width."""
    fr: dict[int, np.ndarray] = {}
    chord: dict[int, float] = {}
    width: dict[int, float] = {}
    k = 0
    for label in SURFACES:
        surf = pf_file.surfaces.get(label)
        if surf is None:
            continue
        pf = _planform(surf)
        edges = _strip_edges(surf)
        frac = _chord_fractions(surf)
        cm, _x, _a = pf.at(0.5 * (edges[:-1] + edges[1:]))
        for _side in (1,) if label == "vtail" else (1, -1):
            for i in range(edges.size - 1):
                fr[k], chord[k], width[k] = frac, float(cm[i]), float(edges[i + 1] - edges[i])
                k += 1
    return fr, chord, width


def matrices(pf_file: PlanformFile) -> tuple[PanelSet, np.ndarray, np.ndarray]:
    """The panels, [A] (ft^2/rad) and [C] (rad/lbf) of a planform."""
    p = build_panels(pf_file)
    if pf_file.method == "strip":
        A = _strip_aic(p, *_strip_tables(pf_file))
    else:
        A = vlm_aic(p)
    C = np.zeros((p.size, p.size))
    for idx, flex in p.beams:
        C[np.ix_(idx, idx)] = flex
    return p, A, C


def build_block(pf_file: PlanformFile, path: str = "<planform>") -> dict[str, Any]:
    """The ``aeroelastic`` block of a planform (internal units), a dict ready to dump as YAML."""
    total = sum((1 if label == "vtail" else 2) * _strip_count(s) * s.chordwise for label, s in pf_file.surfaces.items())
    if total > MAX_PANELS:
        raise InputError(
            f"{total} panels; at most {MAX_PANELS} in an aircraft file (two n x n matrices): fewer strips "
            "or chordwise panels",
            file=path,
            key="surfaces",
        )
    try:
        p, A, C = matrices(pf_file)
    except ValueError as exc:  # a layout the schema could not see (chordwise vs controls)
        raise InputError(str(exc), file=path, key="surfaces") from None
    if not (np.all(np.isfinite(A)) and np.all(np.isfinite(C))):
        raise InputError("the influence matrices are not finite (coincident panels?)", file=path, key="surfaces")
    method = "strip theory (2-D lumped vortex per strip)" if pf_file.method == "strip" else "vortex lattice"
    panels: dict[str, Any] = {
        "x": p.x.tolist(),
        "y": p.y.tolist(),
        "area": p.area.tolist(),
    }
    if p.mass is not None:
        panels["mass"] = p.mass.tolist()
    panels["surface"] = list(p.label)
    if p.controls:
        panels["controls"] = {k: v.tolist() for k, v in p.controls.items()}
    units = {"x": "ft", "y": "ft", "area": "ft^2"}
    if p.mass is not None:
        units["mass"] = "slug"
    return {
        "source": f"{pf_file.source} | workbench aeroelastic build: [A] by {method}, [C] cantilever beam "
        "(torsion and bending along the elastic axis)",
        "panels": panels,
        "panel_units": units,
        "aic": A.tolist(),
        "aic_unit": "ft^2/rad",
        "sic": C.tolist(),
        "sic_unit": "rad/lbf",
        "use": pf_file.use,
    }


def _num(v: float) -> str:
    text = f"{v:.9g}"
    return "0" if text in ("0", "-0") else text


def _row(values: list[float]) -> str:
    return "[" + ", ".join(_num(v) for v in values) + "]"


def block_yaml(block: dict[str, Any], header: str = "") -> str:
    """The block as YAML under a top-level ``aeroelastic:`` key (rows of the matrices on one
    line each, 9 significant digits)."""
    out = [f"# {line}" if line else "#" for line in header.splitlines()]
    out.append("aeroelastic:")
    out.append(f"  source: {yaml.safe_dump(block['source'], default_style=chr(34), width=10**6).strip()}")
    out.append("  panels:")
    pn = block["panels"]
    for key in ("x", "y", "area", "mass"):
        if key in pn:
            out.append(f"    {key}: {_row(pn[key])}")
    out.append("    surface: [" + ", ".join(pn["surface"]) + "]")
    if "controls" in pn:
        out.append("    controls:")
        for name, col in pn["controls"].items():
            out.append(f"      {name}: {_row(col)}")
    out.append("  panel_units: {" + ", ".join(f"{k}: {v}" for k, v in block["panel_units"].items()) + "}")
    for key in ("aic", "sic"):
        out.append(f"  {key}:")
        out.extend(f"    - {_row(r)}" for r in block[key])
        out.append(f"  {key}_unit: {block[key + '_unit']}")
    out.append(f"  use: {block['use']}")
    return "\n".join(out) + "\n"
