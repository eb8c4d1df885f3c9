"""Envelope sweeps: one flight condition re-scaled over a Cartesian grid of speed, altitude,
weight and centre of gravity, as stacked linear models.

A sweep is anchored to its condition: at the condition's own speed, altitude and weight
every quantity (alpha, CL, CD, inertias, qbar, Mach, density) is exactly the condition's,
as the file gives it, so that the point is the condition ``workbench check`` evaluates
(the same models, ``linear_model``'s builders over a stack of one). Away from it the
non-dimensional derivatives of the condition (``aero``, stability axes) are held and the
small-change rules below apply to the *differences* from the condition (stated in every
result; subscript c is the condition):

- ISA ratios: ``qbar = qbar_c (rho/rho_c) (V/V_c)^2``, ``Mach = Mach_c (V/V_c) (a_c/a)``
  (``workbench.aircraft.atmosphere``), so a given qbar or Mach that differs from the ISA is honoured;
- the change of trim lift, one formula at both ends, ``dCL = W cos(gamma0)/(qbar S) -
  W_c cos(gamma0)/(qbar_c S)`` (exactly 0 at the own point, whatever the given CL),
  ``CL = CL_c + dCL``;
- angle of attack ``alpha = alpha_c + dCL / CL_alpha``;
- drag ``CD = CD_c + dCL CD_alpha / CL_alpha`` (the polar the derivatives imply);
- mass and inertias scale with the weight (radii of gyration held); the condition's
  stability-axis inertias (given, or rotated from the body axes by alpha_c) are rotated
  about y by ``alpha - alpha_c``;
- Mach derivatives (``CL_M``, ``CD_M``, ``Cm_M``) use the Mach number of the point.

A ``cg`` axis moves the moment reference along the stability x axis from the condition's
centre of gravity (``--cg-ref``, a fraction of the mean aerodynamic chord, positive aft).
With ``dh = h - h_ref`` and ``e = dh cbar / b``, rigid-body transfer of the forces and
moments and of the flow at the old reference point (alpha there is
``alpha - 2 dh qhat``, beta is ``beta + 2 e rhat``) gives:

- ``Cm_alpha' = Cm_alpha + dh CL_alpha`` (the static-margin relation
  ``Cm_alpha = CL_alpha (h - h_n)``, Etkin & Reid, *Dynamics of Flight*, 3rd ed., ch. 2);
  likewise ``Cm_alphadot``, ``Cm_u``, ``Cm_de`` with ``CL_alphadot``, ``CL_u``, ``CL_de``;
- ``CL_q' = CL_q - 2 dh CL_alpha`` (and, when given, ``CD_q' = CD_q - 2 dh CD_alpha``) and
  ``Cm_q' = Cm_q + dh CL_q - 2 dh Cm_alpha - 2 dh^2 CL_alpha`` (the tail-arm dependence of
  Roskam, *Airplane Flight Dynamics* Part I, ch. 4, in general form);
- ``Cn_beta' = Cn_beta + e CY_beta``, ``Cn_p' = Cn_p + e CY_p``, ``Cn_da' = Cn_da + e CY_da``,
  ``Cn_dr' = Cn_dr + e CY_dr``, ``CY_r' = CY_r + 2 e CY_beta``, ``Cl_r' = Cl_r + 2 e Cl_beta``,
  ``Cn_r' = Cn_r + 2 e Cn_beta + e CY_r + 2 e^2 CY_beta``; rolling moments and the other
  side-force derivatives are unchanged (a shift along x moves no rolling-moment arm).

Assumptions of the transfer: the shift is along the stability x axis (the drag's moment
arm is zero), the elevator re-trims (Cm = 0 at every point), the inertias are unchanged by
the shift.

Dimensional derivatives (CR-2144 tables) hold the dynamic pressure, mass and inertias of
their condition inside every number: they are converted, at the condition, to the
equivalent stability-axis non-dimensional set (``workbench.dynamics.nondimensional``, whose
assumptions join the results'), which is held as above; the model at a point is the
condition's own dimensional model plus the change of the non-dimensional models from the
condition to the point (``sweep_models``), so at the own point it is the dimensional model
itself. A ``state_space`` block cannot be re-scaled: a sweep of it evaluates its own point
only (every ``--vary`` START = STOP at the condition's value, N = 1), any other grid is
refused with the reason. A condition with ``sas`` loops is swept augmented (each point's
loops closed on its airframe, as `check` does), or as its bare airframe with ``--bare``.
"""

from __future__ import annotations

import dataclasses
import math
from dataclasses import dataclass

import numpy as np

from workbench.aircraft.atmosphere import isa
from workbench.aircraft.loader import Aircraft, FlightCondition
from workbench.dynamics.flexible import apply_increments, elastic_derivatives, increments, is_elastic
from workbench.dynamics.points import Points
from workbench.errors import InputError
from workbench.units import UnitParseError, to_internal

__all__ = ["Vary", "SweepError", "parse_vary", "Grid", "make_grid", "Points", "points", "VARY_UNITS", "sweep_condition"]

#: the quantities a sweep may vary, with their internal (and default) unit
VARY_UNITS = {"speed": "ft/s", "altitude": "ft", "weight": "lbf", "cg": "dimensionless"}
MAX_POINTS = 500_000  # about 2.3 kB of results per point are kept for the document and the table


class SweepError(InputError):
    """A bad sweep specification (one line, exit 2): bad input, as the API raises it."""


@dataclass(frozen=True)
class Vary:
    name: str
    start: float  # internal unit
    stop: float
    n: int

    @property
    def unit(self) -> str:
        return VARY_UNITS[self.name]

    def values(self) -> np.ndarray:
        return np.linspace(self.start, self.stop, self.n)


def _bound(text: str, name: str, spec: str) -> float:
    try:
        return to_internal(text, VARY_UNITS[name])
    except UnitParseError as exc:
        raise SweepError(f"--vary {spec!r}: {name}: {exc}") from None


def parse_vary(spec: str) -> Vary:
    """``NAME=START:STOP:N`` (e.g. ``speed=200ft/s:400ft/s:100``) into a :class:`Vary`."""
    name, eq, rest = spec.partition("=")
    name = name.strip()
    if not eq:
        raise SweepError(f"--vary {spec!r}: expected NAME=START:STOP:N")
    if name not in VARY_UNITS:
        raise SweepError(f"--vary {spec!r}: unknown quantity {name!r}; use {', '.join(VARY_UNITS)}")
    parts = rest.split(":")
    if len(parts) != 3:
        raise SweepError(f"--vary {spec!r}: expected NAME=START:STOP:N (three fields after '=')")
    start, stop = _bound(parts[0], name, spec), _bound(parts[1], name, spec)
    try:
        n = int(parts[2].strip())
    except ValueError:
        raise SweepError(f"--vary {spec!r}: N must be a whole number, got {parts[2]!r}") from None
    if n < 1:
        raise SweepError(f"--vary {spec!r}: N must be at least 1")
    if n == 1 and start != stop:
        raise SweepError(f"--vary {spec!r}: one point needs START = STOP")
    if name in ("speed", "weight") and min(start, stop) <= 0:
        raise SweepError(f"--vary {spec!r}: {name} must be positive")
    if name == "altitude" and not (-16000.0 <= min(start, stop) and max(start, stop) <= 260000.0):
        raise SweepError(f"--vary {spec!r}: altitude outside the ISA range (-16,000 ft to 260,000 ft)")
    return Vary(name, start, stop, n)


@dataclass(frozen=True)
class Grid:
    """The Cartesian grid, flattened in C order (the last --vary varies fastest)."""

    varies: tuple[Vary, ...]

    @property
    def shape(self) -> tuple[int, ...]:
        return tuple(v.n for v in self.varies)

    @property
    def size(self) -> int:
        return int(np.prod(self.shape)) if self.varies else 1

    def coordinates(self, index: np.ndarray) -> dict[str, np.ndarray]:
        """Values of each varied quantity at the flat indices ``index``."""
        sub = np.unravel_index(index, self.shape)
        return {v.name: v.values()[s] for v, s in zip(self.varies, sub)}


def make_grid(varies: list[Vary]) -> Grid:
    names = [v.name for v in varies]
    for n in names:
        if names.count(n) > 1:
            raise SweepError(f"--vary {n}: given more than once")
    grid = Grid(tuple(varies))
    if grid.size > MAX_POINTS:
        raise SweepError(f"--vary: {grid.size:,} points is more than the {MAX_POINTS:,} a sweep evaluates")
    return grid


def _one_axis(ac: Aircraft, cid: str, missing: str) -> InputError:
    return InputError(
        f"a sweep needs both axes' derivatives; this condition has no {missing} set",
        file=ac.path or ac.id,
        condition=cid,
        key="--condition",
    )


def sweep_condition(
    ac: Aircraft, cid: str, bare: bool = False, grid: Grid | None = None, cg_ref: float | None = None
) -> FlightCondition:
    """The condition ``cid`` of ``ac`` in the non-dimensional form a sweep re-scales
    (dimensional derivatives converted at the condition, ``workbench.dynamics.nondimensional``).
    A state-space condition is held as it is, for a ``grid`` of its own point only (any
    other grid, or none given, is refused with the reason).

    A condition with ``sas`` loops is swept augmented: each point's loops are closed on its
    airframe, as `check` closes them; ``bare`` asks for the airframe with its loops open
    (said in the assumptions). A throttle loop needs the thrust column of the point's mass
    matrix, which the sweep does not re-scale: such a condition is swept at its own point
    only (any other grid is refused with the reason)."""
    fc = ac.condition(cid)
    if fc.sas and bare:
        names = ", ".join(lp.name for lp in fc.sas)
        fc = dataclasses.replace(
            fc, sas=None, derivation=(*fc.derivation, f"bare airframe: the condition's loops ({names}) are open")
        )
    throttle = [lp.name for lp in fc.sas or () if lp.surface == "throttle"]
    if throttle:
        off = _off_condition(fc, grid, cg_ref) if grid is not None else None
        if off is None or off:
            raise InputError(
                f"condition {cid!r} closes a throttle loop ({', '.join(throttle)}), whose thrust column the sweep does "
                "not re-scale: sweep it at its own point only (each --vary START = STOP at the condition's value), "
                "or give --bare to sweep the airframe with its loops open",
                file=ac.path or ac.id,
                key="sas",
            )
    axes = (("longitudinal", fc.has_longitudinal), ("lateral", fc.has_lateral))
    missing = [axis for axis, given in axes if not given]
    if fc.aero is None and fc.state_space is not None:
        off = _off_condition(fc, grid, cg_ref) if grid is not None else None
        if off is None or off:
            raise _state_space_refusal(ac, fc, off)
        if missing:
            raise _one_axis(ac, cid, missing[0])
        return fc
    if ac.cbar is None or ac.b is None:
        raise InputError("a sweep needs geometry.cbar and geometry.b", file=ac.path or ac.id, key="geometry")
    if missing:
        raise _one_axis(ac, cid, missing[0])
    if fc.aero is None:
        from workbench.dynamics.nondimensional import converted_condition

        fc = converted_condition(ac, fc)
    return fc


def _isa(alt: np.ndarray) -> tuple[np.ndarray, np.ndarray]:
    """Density and speed of sound per point (the ISA of each distinct altitude)."""
    uniq, inv = np.unique(alt, return_inverse=True)
    rho = np.array([isa(float(h)).rho for h in uniq])
    a = np.array([isa(float(h)).a for h in uniq])
    return rho[inv], a[inv]


def _cg_shift(d: dict[str, np.ndarray], dh: np.ndarray, e: np.ndarray) -> dict[str, np.ndarray]:
    """The derivatives about a moment reference moved aft by dh cbar (e = dh cbar / b)."""
    g = dict(d)
    z = np.zeros_like(dh)
    get = lambda k: d.get(k, z)  # noqa: E731
    for m, lift in (("Cm_alpha", "CL_alpha"), ("Cm_alphadot", "CL_alphadot"), ("Cm_de", "CL_de")):
        g[m] = get(m) + dh * get(lift)
    if "Cm_u" in d or "CL_u" in d:
        g["Cm_u"] = get("Cm_u") + dh * get("CL_u")
    if "Cm_M" in d or "CL_M" in d:
        g["Cm_M"] = get("Cm_M") + dh * get("CL_M")
    g["CL_q"] = get("CL_q") - 2 * dh * get("CL_alpha")
    if "CD_q" in d:
        g["CD_q"] = d["CD_q"] - 2 * dh * get("CD_alpha")
    g["Cm_q"] = get("Cm_q") + dh * get("CL_q") - 2 * dh * get("Cm_alpha") - 2 * dh * dh * get("CL_alpha")
    for n, y in (("Cn_beta", "CY_beta"), ("Cn_p", "CY_p"), ("Cn_da", "CY_da"), ("Cn_dr", "CY_dr")):
        g[n] = get(n) + e * get(y)
    g["CY_r"] = get("CY_r") + 2 * e * get("CY_beta")
    g["Cl_r"] = get("Cl_r") + 2 * e * get("Cl_beta")
    g["Cn_r"] = get("Cn_r") + 2 * e * get("Cn_beta") + e * get("CY_r") + 2 * e * e * get("CY_beta")
    return g


def _inertia(fc: FlightCondition, alpha: np.ndarray, scale: np.ndarray) -> dict[str, np.ndarray]:
    """Stability-axis inertias at trim angle of attack ``alpha``: the condition's own
    stability-axis inertias (as given, or rotated from the body axes by its alpha0) rotated
    about y by ``alpha - alpha0`` and scaled by ``scale``, so that at the condition's own
    trim they are exactly the ones its single-condition model uses."""
    if fc.inertia is None:  # a state space without inertias: nothing of the sweep's needs them
        nan = np.full_like(alpha, np.nan)
        return {"Ixx": nan, "Iyy": nan, "Izz": nan, "Ixz": nan}
    i = fc.inertia.rotated(fc.alpha0, "stability")
    d = alpha - fc.alpha0
    c, s = np.cos(d), np.sin(d)
    ixx = i.Ixx * c * c + i.Izz * s * s - i.Ixz * 2 * s * c
    izz = i.Ixx * s * s + i.Izz * c * c + i.Ixz * 2 * s * c
    ixz = 0.5 * (i.Ixx - i.Izz) * 2 * s * c + i.Ixz * (c * c - s * s)
    return {"Ixx": ixx * scale, "Iyy": np.full_like(alpha, i.Iyy) * scale, "Izz": izz * scale, "Ixz": ixz * scale}


def given_condition(ac: Aircraft, fc: FlightCondition) -> FlightCondition:
    """The condition ``fc`` (as :func:`sweep_condition` holds it) as the file gives it: the
    dimensional condition of the same id when ``fc`` is its converted set, else ``fc``."""
    if fc.aero is not None and fc.dimensional is None:
        own = next((c for c in ac.conditions if c.id == fc.id), None)
        if own is not None and own.dimensional is not None and own.aero is None:
            return own
    return fc


def _off_condition(fc: FlightCondition, grid: Grid, cg_ref: float | None) -> list[str]:
    """The --vary quantities that leave the condition's own point (N > 1, or a value other
    than the condition's; 1e-12 relative allows for the rounding of a unit conversion)."""
    own = {"speed": fc.V, "altitude": fc.altitude, "weight": fc.weight, "cg": cg_ref or 0.0}
    same = lambda x, x0: abs(x - x0) <= 1e-12 * abs(x0)  # noqa: E731
    return [v.name for v in grid.varies if v.n != 1 or not (same(v.start, own[v.name]) and same(v.stop, own[v.name]))]


def _state_space_refusal(ac: Aircraft, fc: FlightCondition, off: list[str] | None) -> InputError:
    alt = [c.id for c in ac.conditions if c.aero is not None or c.dimensional is not None]
    hint = f"; conditions of this file with derivatives: {', '.join(alt)}" if alt else ""
    own = (
        f"speed={fc.V!r}ft/s:{fc.V!r}ft/s:1, altitude={fc.altitude!r}ft:{fc.altitude!r}ft:1, "
        f"weight={fc.weight!r}lbf:{fc.weight!r}lbf:1"
    )
    varied = f" (--vary {', '.join(off)} {'leaves' if len(off) == 1 else 'leave'} it)" if off else ""
    return InputError(
        f"condition {fc.id!r} gives a state_space block, which holds its dynamic pressure, mass and inertias and "
        f"cannot be re-scaled to other speeds, altitudes or weights; a sweep of it evaluates its own point only "
        f"({own}){varied}, elsewhere a sweep needs derivatives{hint}",
        file=ac.path or ac.id,
        key="--condition",
    )


def points(ac: Aircraft, fc: FlightCondition, grid: Grid, index: np.ndarray, cg_ref: float | None) -> Points:
    """The flight conditions of the grid points ``index``, anchored to the condition ``fc``
    (as :func:`sweep_condition` holds it): at its own speed, altitude and weight every
    quantity is the condition's own; away from it the differences follow the small-change
    rules of the module docstring."""
    given = given_condition(ac, fc)
    coords = grid.coordinates(index)
    n = index.size
    if fc.state_space is not None:
        off = _off_condition(fc, grid, cg_ref)
        if off:
            raise _state_space_refusal(ac, fc, off)
        coords = {}  # the condition's own values, exactly
    V = coords.get("speed", np.full(n, fc.V))
    h = coords.get("altitude", np.full(n, fc.altitude))
    W = coords.get("weight", np.full(n, fc.weight))
    dh = coords["cg"] - (cg_ref or 0.0) if "cg" in coords else np.zeros(n)
    rho_isa, a = _isa(h)
    own = isa(float(fc.altitude))
    ratio = rho_isa / own.rho  # 1 at the condition's altitude: a given qbar or density is kept
    rho = fc.rho * ratio
    qbar = fc.qbar * ratio * (V / fc.V) ** 2
    mach = fc.mach * (V / fc.V) * (own.a / a)
    mass = fc.mass * (W / fc.weight)
    cos_g = math.cos(fc.gamma0)
    # the change of trim lift, one formula at both ends: exactly 0 at the condition's own point
    dCL = W * cos_g / (qbar * ac.S) - fc.weight * cos_g / (fc.qbar * ac.S)
    d0 = fc.aero
    aero: dict[str, np.ndarray] = {}
    if d0 is None:  # a state space: the trim of the file, CL as the weight gives it
        CL = fc.weight * cos_g / (fc.qbar * ac.S) + dCL
        alpha = np.full(n, fc.alpha0)
    else:
        aero = {k: np.full(n, v) for k, v in d0.items()}
        aero["CL"] = CL = d0["CL"] + dCL
        if is_elastic(fc):  # the elastic increments at each point's q̄, Mach, speed and trim lift
            assert fc.aeroelastic is not None
            ed = elastic_derivatives(fc.aeroelastic, ac, qbar, mach, V, CL, fc.gamma0, fc.id)
            aero = apply_increments(aero, increments(ed), mach)
        aero["CD"] = d0["CD"] + dCL * d0["CD_alpha"] / aero["CL_alpha"]
        alpha = fc.alpha0 + dCL / aero["CL_alpha"]
        if "cg" in coords:
            assert ac.cbar is not None and ac.b is not None
            aero = _cg_shift(aero, dh, dh * ac.cbar / ac.b)
    inertia = _inertia(fc, alpha, mass / fc.mass)
    return Points(index, V, h, W, dh, rho, mach, qbar, mass, alpha, fc.gamma0, CL, fc, given, aero, inertia)


def assumptions(
    grid: Grid, cg_ref: float | None, fc: FlightCondition | None = None, ac: Aircraft | None = None
) -> list[str]:
    given = given_condition(ac, fc) if ac is not None and fc is not None else fc
    if fc is not None and fc.state_space is not None:
        names = ", ".join(lp.name for lp in fc.sas or ())
        loops = [f"augmented: the condition's loops ({names}) closed as check closes them"]
        return [
            "the condition's state-space matrices (its own dynamic pressure, mass and inertias): "
            "evaluated at its own point only",
            *fc.derivation,
            *(loops if fc.sas else []),
        ]
    out = [
        "anchored to the condition: at its own speed, altitude and weight every quantity is the condition's "
        "(qbar, Mach, alpha, CL, CD, inertias as the file gives them); away from it the differences follow "
        "small-change rules",
        "non-dimensional derivatives of the condition held at every point",
        *(fc.derivation if fc is not None else ()),
        "ISA ratios: qbar = qbar_c (rho/rho_c) (V/V_c)^2, Mach = Mach_c (V/V_c) (a_c/a)",
        "trim dCL = W cos(gamma0)/(qbar S) - W_c cos(gamma0)/(qbar_c S); CL = CL_c + dCL; "
        "alpha = alpha_c + dCL/CL_alpha; CD = CD_c + dCL CD_alpha/CL_alpha",
        "mass and inertias scale with the weight (radii of gyration held); the condition's stability-axis "
        "inertias rotated by alpha - alpha_c",
        "Mach derivatives use the Mach number of each point",
    ]
    if fc is not None and fc.sas:
        out.append(
            f"augmented: the condition's loops ({', '.join(lp.name for lp in fc.sas)}) closed on each point's "
            "airframe as check closes them, their roots followed from the bare airframe's modes; steady-state "
            "metrics (engine out) are the bare airframe's where no loop acts in that steady state, else not evaluated"
        )
    if given is not None and given.dimensional is not None:
        out.append(
            "model at a point: the condition's dimensional model plus the change of the non-dimensional models "
            "from the condition to the point (A = A_dim + A_nd(point) - A_nd(condition), likewise B): "
            "exactly the dimensional model at the condition's own point"
        )
    if any(v.name == "cg" for v in grid.varies):
        out.append(
            f"cg shift from {cg_ref:g} cbar along the stability x axis: derivatives transferred by rigid-body "
            "kinematics (Cm_alpha += dh CL_alpha, Cm_q += dh CL_q - 2 dh Cm_alpha - 2 dh^2 CL_alpha, "
            "CL_q -= 2 dh CL_alpha, Cn_beta += e CY_beta, Cn_r += 2 e Cn_beta + e CY_r + 2 e^2 CY_beta, "
            "e = dh cbar/b); elevator re-trimmed, inertias unchanged by the shift"
        )
    return out
