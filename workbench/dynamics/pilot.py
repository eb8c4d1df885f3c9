"""The human pilot closing a loop around the airplane (Roskam Part II ch. 10).

The pilot model of a ``pilot`` entry (:mod:`workbench.aircraft.pilot`) is

    Y_p(s) = K_p e^(-tau s) (T_lead s + 1) / ((T_lag s + 1)(T_N s + 1))

and closes ``input`` on ``surface`` with the condition's ``sas`` loops of that axis closed
inside it. Nothing here changes the airplane's graded modes: the pilot loop is an analysis.

The loop machinery is the ``sas`` block's (:mod:`workbench.dynamics.sas`): the pilot is built
as a :class:`~workbench.aircraft.loops.Loop` (gain, lag, the neuromuscular lag as its sensor
lag, the delay as a Pade approximation) and :func:`sas.broken_loop` gives the single-input
system from the pilot's output to the pilot's perception, the other loops closed. The lead
``T_lead s + 1`` is applied to that system's output exactly (``y + T_lead y'``: ``c + T c A``),
because the book's lead pilot without a lag (eqn 10.18) has an improper ``Y_p`` that a loop
filter cannot hold, while the loop through the airplane stays proper.

Per pilot loop (:func:`study`): the closed-loop roots at the pilot gain (the delay as the
entry's Pade model), the gain and phase margins with the Pade delay (:func:`sas.loop_margins`)
and with the **exact** delay (:func:`exact_margins`, on the exact frequency response of a
:class:`~workbench.dynamics.frequency.DelayedSystem`), the dominant closed-loop root followed
from the mode the pilot controls as the gain grows from 0 (:func:`follow`), its natural
frequency and damping at the gain, the gain ranges in which its damping is at least the
target (edges bisected), and the gain at which the loop goes unstable. With ``delay_model:
exact`` the dominant root is solved on the exact characteristic equation
``1 - K G(s) e^(-tau s) = 0`` by Newton's method from the second-order Pade root
(:func:`exact_root`).

Gains are the ``sas`` convention's (positive feedback, the surface moves by gain·Y_p/K_p·input):
the book's ``K_p`` is ``-gain``.
"""

from __future__ import annotations

import math
from dataclasses import dataclass, field

import control
import numpy as np

from workbench.aircraft.loops import Loop
from workbench.aircraft.pilot import PilotLoop
from workbench.dynamics.frequency import DelayedSystem, crossings
from workbench.dynamics.linear_model import LinearModel
from workbench.dynamics.sas import BrokenLoop, broken_loop, loop_margins, pade_tf

__all__ = [
    "DOMINANT_MODE", "as_loop", "pilot_plant", "pilot_tf", "exact_system", "exact_margins", "exact_root",
    "follow", "PilotStudy", "study", "SWEEP_FACTOR", "N_SWEEP",
]

#: the mode whose closed-loop root is the pilot loop's dominant one, by the pilot's input
DOMINANT_MODE = {"theta": "short_period", "q": "short_period", "phi": "roll", "p": "roll"}
#: the gain sweep runs from 0 to this many times the pilot's gain (same sign), on N_SWEEP points
SWEEP_FACTOR = 20.0
N_SWEEP = 801
#: the exact-delay margins read the frequency response on this grid (rad/s), crossings by Brent
MARGIN_GRID = np.geomspace(1e-3, 1e3, 3001)


def _seconds(v: float) -> str:
    return f"{v!r} s"


def as_loop(pilot: PilotLoop, order: int | None) -> Loop:
    """The pilot as a ``sas`` loop, the lead left out (:func:`pilot_plant` applies it): its
    lag, the neuromuscular lag as the loop's sensor lag, the delay as a Pade approximation of
    ``order`` (None: no delay)."""
    keys: dict[str, object] = {"name": f"pilot: {pilot.name}", "input": pilot.input, "surface": pilot.surface,
                               "gain": pilot.gain}
    if pilot.lag is not None:
        keys["lag"] = _seconds(pilot.lag)
    if pilot.neuromuscular is not None:
        keys["sensor"] = _seconds(pilot.neuromuscular)
    if pilot.delay is not None and order is not None:
        keys["delay"], keys["pade_order"] = _seconds(pilot.delay), order
    return Loop.model_validate(keys)


def pilot_plant(model: LinearModel, sas_loops: list[Loop], pilot: PilotLoop, order: int | None) -> BrokenLoop:
    """The single-input system from the pilot's output (the surface command) to
    ``Y_p/K_p`` of the perceived signal, ``sas_loops`` (those of the pilot's axis) closed;
    the delay as a Pade approximation of ``order`` (None: without the delay)."""
    loops = [*sas_loops, as_loop(pilot, order)]
    bl = broken_loop(model, loops, len(loops) - 1)
    if pilot.lead is None:
        return bl
    if bl.d != 0.0:
        raise ValueError("a pilot lead on a path with direct feedthrough is improper: give a lag or T_N beside it")
    c = bl.c + pilot.lead * (bl.c @ bl.A)  # (T s + 1) y = y + T (c A x + c b u)
    d = pilot.lead * float(bl.c @ bl.b)
    sys = control.ss(bl.A, bl.b[:, None], c[None, :], [[d]])
    return BrokenLoop(sys, bl.A, bl.b, c, d, None)


def pilot_tf(pilot: PilotLoop, order: int | None) -> control.TransferFunction:
    """Y_p(s) with the delay as a Pade approximation of ``order`` (None: no delay), in the
    book's sign (K_p = -gain)."""
    h = control.tf([-pilot.gain], [1.0])
    for t, lag in ((pilot.lead, False), (pilot.lag, True), (pilot.neuromuscular, True)):
        if t is not None:
            h = h * (control.tf([1.0], [t, 1.0]) if lag else control.tf([t, 1.0], [1.0]))
    if pilot.delay is not None and order is not None:
        h = h * pade_tf(pilot.delay, order)
    return h


def exact_system(model: LinearModel, sas_loops: list[Loop], pilot: PilotLoop) -> DelayedSystem:
    """The pilot's plant (:func:`pilot_plant` without the delay) with the pilot's delay exact."""
    bl = pilot_plant(model, sas_loops, pilot, None)
    return DelayedSystem(bl.A, bl.b[:, None], bl.c[None, :], np.array([[bl.d]]), pilot.delay or 0.0)


def _G(ds: DelayedSystem, s: complex) -> complex:
    """The delay-free transfer function of ``ds`` at a complex s."""
    n = ds.A.shape[0]
    x = np.linalg.solve(s * np.eye(n) - ds.A, ds.B[:, 0].astype(complex))
    return complex(ds.C[0] @ x + ds.D[0, 0])


def exact_margins(ds: DelayedSystem, K: float) -> dict[str, float | None]:
    """Gain and phase margins of closing u = K y on ``ds`` (exact delay), in the convention of
    :func:`sas.loop_margins`: L = -K·G(jω)e^(-jωτ) in negative feedback; of several crossings
    the gain margin closest to 0 dB and the smallest phase margin (python-control's rule),
    crossings bracketed on :data:`MARGIN_GRID` and solved by Brent's method."""
    w = MARGIN_GRID

    def L(x: float) -> complex:
        return complex(-K * ds.response(x)[0, 0])

    h = -K * ds.response(w)[0]
    with np.errstate(divide="ignore"):
        wgc = crossings(lambda x: math.log(abs(L(x))), np.log(np.abs(h)), w, 0.0)
    wpc = [x for x in crossings(lambda x: L(x).imag, h.imag, w, 0.0) if L(x).real < 0]
    out: dict[str, float | None] = dict.fromkeys(
        ("gain_margin_db", "phase_crossover", "critical_gain", "phase_margin_deg", "gain_crossover")
    )
    if wpc:
        gms = [1.0 / abs(L(x)) for x in wpc]
        i = int(np.argmin(np.abs(np.log(gms))))
        out["gain_margin_db"] = 20.0 * math.log10(gms[i])
        out["phase_crossover"] = wpc[i]
        out["critical_gain"] = K * gms[i]
    if wgc:
        pms = [abs(float(np.remainder(np.degrees(np.angle(L(x))), 360.0)) - 180.0) for x in wgc]
        i = int(np.argmin(pms))
        out["phase_margin_deg"], out["gain_crossover"] = pms[i], wgc[i]
    return out


def exact_root(ds: DelayedSystem, K: float, s0: complex) -> complex:
    """The root of 1 - K G(s) e^(-tau s) = 0 nearest ``s0``, solved as 1/G(s) - K e^(-tau s) = 0
    (analytic at the open-loop poles, where the root starts at K = 0) by Newton's method with
    a central-difference derivative. Raises ValueError when it does not converge."""
    if K == 0.0:
        return complex(s0)
    tau = ds.delay

    def f(s: complex) -> complex:
        return 1.0 / _G(ds, s) - K * complex(np.exp(-s * tau))

    s = complex(s0)
    for _ in range(60):
        h = 1e-6 * max(1.0, abs(s))
        df = (f(s + h) - f(s - h)) / (2.0 * h)
        step = f(s) / df
        s -= step
        if abs(step) < 1e-13 * max(1.0, abs(s)):
            return s
    raise ValueError(f"the exact-delay root near {s0:.4g} did not converge")


def _first_instability(ds: DelayedSystem, K: float) -> float | None:
    """The smallest gain in the sign of ``K`` at which the exact-delay loop passes through -1:
    the smallest 1/|G(jω)| over the frequencies where sign(K)·G(jω)e^(-jωτ) is real and
    positive (a closed-loop root on the imaginary axis), None when there is none on
    :data:`MARGIN_GRID`."""
    w = MARGIN_GRID
    sgn = math.copysign(1.0, K)

    def L(x: float) -> complex:
        return complex(sgn * ds.response(x)[0, 0])

    h = sgn * ds.response(w)[0]
    found = [1.0 / abs(L(x)) for x in crossings(lambda x: L(x).imag, h.imag, w, 0.0) if L(x).real > 0]
    return sgn * min(found) if found else None


def _upper(z: complex) -> complex:
    return z.conjugate() if z.imag < 0 else z


def _zeta(z: complex) -> float:
    return -z.real / abs(z) if z != 0 else 1.0


def follow(bl: BrokenLoop, gains: np.ndarray, start: complex) -> np.ndarray:
    """The closed-loop root followed from the open-loop root nearest ``start`` (gain 0) along
    ``gains`` (increasing in magnitude from 0): at each gain the root nearest the previous one,
    upper half plane."""
    return _follow([bl.eigenvalues(float(K)) for K in gains], start)


def _follow(eigenvalues: list[np.ndarray], start: complex) -> np.ndarray:
    prev = _upper(complex(start))
    out = np.empty(len(eigenvalues), dtype=complex)
    for i, lam in enumerate(eigenvalues):
        prev = _upper(complex(lam[int(np.argmin(np.abs(lam - prev)))]))
        out[i] = prev
    return out


@dataclass(frozen=True)
class PilotStudy:
    """One pilot loop closed (gains in the pilot entry's unit, the ``sas`` sign)."""

    pilot: PilotLoop
    order: int  # the Pade order of the roots' model (2 for delay_model: exact)
    roots: np.ndarray  # closed-loop roots at the gain (Pade model)
    dominant: complex  # the dominant root at the gain (exact-delay root for delay_model: exact)
    dominant_mode: str
    margins_pade: dict[str, float | None] | None  # None without a delay
    margins_exact: dict[str, float | None]
    ranges: list[tuple[float, float]]  # gains with the dominant damping >= the target
    sweep: tuple[float, float]
    unstable_gain: float | None  # the smallest gain (from 0) making the Pade closed loop unstable
    unstable_gain_exact: float | None  # the smallest gain whose exact-delay loop passes -1 (_first_instability)
    stable: bool
    gains: np.ndarray = field(repr=False)  # the locus: a subsample of the sweep
    locus: np.ndarray = field(repr=False)  # roots per gain (Pade model)
    branch: np.ndarray = field(repr=False)  # the dominant root per gain of the locus
    notes: tuple[str, ...] = ()


def _edge(f, a: float, b: float) -> float:
    """Bisection of a sign change of f between a and b (to 1e-6 relative)."""
    fa = f(a) >= 0
    for _ in range(60):
        m = 0.5 * (a + b)
        if (f(m) >= 0) == fa:
            a = m
        else:
            b = m
        if abs(b - a) <= 1e-7 * max(abs(a), abs(b)):
            break
    return 0.5 * (a + b)


def study(
    model: LinearModel, sas_loops: list[Loop], pilot: PilotLoop, start: complex, locus_points: int = 121
) -> PilotStudy:
    """The pilot loop ``pilot`` closed around ``model`` with ``sas_loops`` (its axis) inside;
    ``start`` is the open-loop root of the mode the pilot controls (the dominant root is
    followed from it)."""
    order = pilot.pade_order or 2
    bl = pilot_plant(model, sas_loops, pilot, order if pilot.delay is not None else None)
    ds = exact_system(model, sas_loops, pilot)
    K = pilot.gain
    exact = pilot.delay is not None and pilot.pade_order is None
    notes: list[str] = []

    unstable_exact = _first_instability(ds, K)
    span = SWEEP_FACTOR * abs(K) if unstable_exact is None else max(4.0 * abs(K), 1.5 * abs(unstable_exact))
    gains = np.linspace(0.0, math.copysign(span, K), N_SWEEP)
    eigs = [bl.eigenvalues(float(k)) for k in gains]
    branch = _follow(eigs, start)

    def nearest(k: float, guess: complex) -> complex:
        lam = bl.eigenvalues(k)
        z = _upper(complex(lam[int(np.argmin(np.abs(lam - guess)))]))
        return _upper(exact_root(ds, k, z)) if exact else z

    dom = np.array([nearest(float(k), z) for k, z in zip(gains, branch)]) if exact else branch
    zeta = np.array([_zeta(z) for z in dom])
    target = pilot.damping
    ranges: list[tuple[float, float]] = []
    ok = zeta >= target
    i = 0
    while i < len(gains):
        if not ok[i]:
            i += 1
            continue
        j = i
        while j + 1 < len(gains) and ok[j + 1]:
            j += 1
        lo = float(gains[i]) if i == 0 else _edge(
            lambda k, g=dom[i]: _zeta(nearest(k, g)) - target, float(gains[i - 1]), float(gains[i])
        )
        hi = float(gains[j]) if j == len(gains) - 1 else _edge(
            lambda k, g=dom[j]: _zeta(nearest(k, g)) - target, float(gains[j]), float(gains[j + 1])
        )
        ranges.append((min(lo, hi), max(lo, hi)))
        i = j + 1
    if ok[-1]:
        notes.append(f"the last damping range runs to the end of the sweep ({float(gains[-1]):.4g} {pilot.gain_unit})")

    stable_on = [bool(np.max(lam.real) < 0) for lam in eigs]
    unstable_gain = None
    for a in range(1, len(gains)):
        if stable_on[a - 1] and not stable_on[a]:
            unstable_gain = _edge(
                lambda k: -float(np.max(bl.eigenvalues(k).real)), float(gains[a - 1]), float(gains[a])
            )
            break

    roots = bl.eigenvalues(K)
    z0 = _upper(complex(roots[int(np.argmin(np.abs(roots - dom[int(np.argmin(np.abs(gains - K)))])))]))
    dominant = _upper(exact_root(ds, K, z0)) if exact else z0
    if exact:
        notes.append(
            "the dominant root solves the exact characteristic equation 1 - gain·G(s)·e^(-τs) = 0; the other roots "
            "and the locus use the second-order Padé model"
        )
    margins_pade = loop_margins(bl, K) if pilot.delay is not None else None
    margins_exact = exact_margins(ds, K)
    pick = np.unique(np.linspace(0, len(gains) - 1, locus_points).round().astype(int))
    locus = np.array([np.sort_complex(eigs[p]) for p in pick])
    return PilotStudy(
        pilot, order, np.sort_complex(roots), dominant, DOMINANT_MODE[pilot.input], margins_pade, margins_exact,
        ranges, (0.0, float(gains[-1])), unstable_gain, unstable_exact, bool(np.max(roots.real) < 0),
        gains[pick], locus, dom[pick], tuple(notes),
    )
