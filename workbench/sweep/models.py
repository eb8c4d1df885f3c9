"""The linear models of a sweep's points: the builders of ``linear_model`` (the same code a
single condition's model is, N = 1) over the points' arrays, anchored to the condition.

- A non-dimensional (``aero``) condition: the stability-axis set at each point
  (``sweep.points``) through ``linear_model.lon_aero_stack`` / ``lat_aero_stack``.
- A dimensional condition (held as its converted non-dimensional set): the condition's own
  dimensional model plus the change the non-dimensional models make between the condition
  and the point, ``A = A_dim(condition) + (A_nd(point) - A_nd(condition))`` (likewise B and
  the steady-manoeuvre derivatives), so that at the condition's own point the model is
  exactly the one ``workbench check`` evaluates, and away from it the re-scaling is the
  non-dimensional one.
- A state-space condition: the given matrices, at its own point only (``sweep.points``
  refuses any other).
"""

from __future__ import annotations

import dataclasses

import numpy as np

from workbench.aircraft.loader import Aircraft
from workbench.dynamics import linear_model as lm
from workbench.dynamics.linear_model import StackedModel
from workbench.sweep.grid import Points

__all__ = ["StackedModel", "longitudinal", "lateral"]


def _anchored(nd: StackedModel, nd_c: StackedModel, given: StackedModel) -> StackedModel:
    """``given`` (the condition's model, a stack of one) moved by the change of the
    non-dimensional models from the condition (``nd_c``) to the points (``nd``)."""
    return dataclasses.replace(
        nd,
        A=given.A + (nd.A - nd_c.A),
        B=given.B + (nd.B - nd_c.B),
        derivatives={k: given.derivatives[k] + (v - nd_c.derivatives[k]) for k, v in nd.derivatives.items()},
    )


def _repeat(one: StackedModel, n: int) -> StackedModel:
    """The stack of one repeated at n points (a state space is the model of its own point)."""
    rep = lambda a: np.repeat(a, n, axis=0)  # noqa: E731
    return dataclasses.replace(
        one,
        A=rep(one.A),
        B=rep(one.B),
        V=rep(one.V),
        alpha0=rep(one.alpha0),
        gamma0=rep(np.atleast_1d(one.gamma0)),
        derivatives={k: rep(v) for k, v in one.derivatives.items()},
    )


def longitudinal(ac: Aircraft, P: Points) -> StackedModel:
    given = P.given
    if given.state_space is not None:
        return _repeat(lm.state_space_stack(given, "longitudinal")[0], P.size)
    assert ac.cbar is not None
    nd, _E = lm.lon_aero_stack(
        P.aero, ac.S, ac.cbar, P.V, P.qbar, P.mass, P.weight, P.mach, P.alpha0, P.gamma0, P.inertia["Iyy"]
    )
    if given.dimensional is None:
        return nd
    held = P.condition
    assert held.aero is not None and held.inertia is not None
    nd_c, _E = lm.lon_aero_stack(
        held.aero, ac.S, ac.cbar, held.V, held.qbar, held.mass, held.weight, held.mach, held.alpha0, held.gamma0,
        held.inertia.Iyy,
    )
    dim = StackedModel.of([lm.longitudinal(ac, given)])  # type: ignore[list-item]
    return _anchored(nd, nd_c, dim)


def lateral(ac: Aircraft, P: Points) -> StackedModel:
    given = P.given
    if given.state_space is not None:
        return _repeat(lm.state_space_stack(given, "lateral")[0], P.size)
    assert ac.b is not None
    nd = lm.lat_aero_stack(P.aero, ac.S, ac.b, P.V, P.qbar, P.mass, P.alpha0, P.gamma0, P.inertia)
    if given.dimensional is None:
        return nd
    held = P.condition
    assert held.aero is not None and held.inertia is not None
    i = held.inertia.rotated(held.alpha0, "stability")
    inertia = {"Ixx": i.Ixx, "Iyy": i.Iyy, "Izz": i.Izz, "Ixz": i.Ixz}
    nd_c = lm.lat_aero_stack(held.aero, ac.S, ac.b, held.V, held.qbar, held.mass, held.alpha0, held.gamma0, inertia)
    dim = StackedModel.of([lm.lateral(ac, given)])  # type: ignore[list-item]
    return _anchored(nd, nd_c, dim)
