"""Sampled (digital) loops in the z and w′ planes: the numerics behind their time responses,
the sample period where sampling stops behaving like the analog loop, and the w′ transform.

A digital loop (``sample_period: T`` on every loop of an axis, :mod:`workbench.dynamics.sas`)
samples the loops' filtered signals every T s and holds the surface commands (zero-order hold,
ZOH); the airframe, the loop filters H(s) and the actuators stay continuous and are discretised
together (``control.c2d(..., 'zoh')``: x[n] = x(nT) exactly). What this module holds:

* :func:`reference_open_loop` — the continuous open loop of an axis with the loop's input
  signal as its last output (for ``h`` the altitude: the loop's own altimeter state when it is
  one, else an added integrator of V γ), and :func:`sampled_reference_system` — its ZOH closed
  loop from loop k's reference (``surface command = gain · (H y − y_ref)`` at the samples) to the
  signal at the sample instants; :func:`intersample_response` the continuous output between
  the samples (the plant integrated on sub-steps with the held command).
* :func:`pulse_error_constants` — type and K_P, K_V, K_A of the pulse transfer function L(z)
  (lim z→1 of (z − 1)^k L(z) / T^k), the digital counterpart of ``sas.error_constants``.
* :func:`damping_halving_period` — the sample period at which the damping ratio of the loop's
  dominant closed-loop root (the oscillatory analog root nearest the imaginary axis) has halved,
  the sampled root followed from T → 0 by continuity in the s plane (s = ln z / T); beside
  ``sas.critical_sample_period`` (instability) it shows where "digital systems behave almost
  like analog systems" (Roskam Part II ch. 12) stops holding.
* :func:`w_plane` — the w′ transform of Roskam eqn 12.155, z = (1 + T w′/2)/(1 − T w′/2), of a
  discrete state space (so Bode, margins and Routh apply, §12.6.3); :func:`w_plane_polynomial`
  the same substitution on a polynomial (eqn 12.158 for z² + Bz + C); :func:`routh_stable`
  the Routh–Hurwitz test on the result (eqn 12.159).
"""

from __future__ import annotations

import math

import control
import numpy as np
import scipy.linalg

from workbench.dynamics.linear_model import LinearModel
from workbench.dynamics.sas import Loop, open_loop

__all__ = [
    "reference_open_loop",
    "zoh",
    "sampled_reference_system",
    "intersample_response",
    "pulse_error_constants",
    "dominant_root",
    "sampled_roots",
    "damping_halving_period",
    "w_plane",
    "w_plane_polynomial",
    "routh_stable",
]

Matrices = tuple[np.ndarray, np.ndarray, np.ndarray, np.ndarray]


def reference_open_loop(model: LinearModel, loops: list[Loop], index: int) -> Matrices:
    """(A, B, C, D) of the continuous open loop: inputs the pilot's surfaces then the loops'
    commands u_k; outputs the loops' filtered signals y_k then loop ``index``'s input signal.

    For ``h`` the signal row of :func:`sas.open_loop` is the altitude rate V γ; the altitude is
    the row w with w A = c, w B = d when the loops already integrate it (the loop's altimeter:
    h = w x, no second integrator at z = 1), else an integrator state is appended."""
    lp = loops[index]
    sys = open_loop(model, loops, (lp.input,))
    A, B, C, D = (np.asarray(x, dtype=float) for x in (sys.A, sys.B, sys.C, sys.D))
    if lp.input != "h":
        return A, B, C, D
    k = len(loops)
    lhs = np.hstack([A, B]).T
    rhs = np.concatenate([C[k], D[k]])
    w = np.linalg.lstsq(lhs, rhs, rcond=None)[0]
    if np.linalg.norm(lhs @ w - rhs) <= 1e-9 * max(1.0, float(np.linalg.norm(rhs))):
        C, D = C.copy(), D.copy()
        C[k], D[k] = w, 0.0
        return A, B, C, D
    n = A.shape[0]  # no altimeter among the states: integrate h_dot = V gamma
    Aa = np.block([[A, np.zeros((n, 1))], [C[k][None, :], np.zeros((1, 1))]])
    Ba = np.vstack([B, D[k][None, :]])
    Ca = np.hstack([C, np.zeros((C.shape[0], 1))])
    Ca[k] = np.eye(n + 1)[n]
    Da = D.copy()
    Da[k] = 0.0
    return Aa, Ba, Ca, Da


def zoh(A: np.ndarray, B: np.ndarray, T: float) -> tuple[np.ndarray, np.ndarray]:
    """(Ad, Bd) of the zero-order-hold discretisation: expm of [[A, B], [0, 0]] T."""
    n, m = B.shape
    E = scipy.linalg.expm(np.block([[A, B], [np.zeros((m, n + m))]]) * T)
    return E[:n, :n], E[:n, n:]


def _gains_matrix(loops: list[Loop], D: np.ndarray, m: int) -> np.ndarray:
    """M = (I − G D_uu)^-1 G: the loops' commands u = M (C_loops x − e r) with G = diag(gains)."""
    k = len(loops)
    G = np.diag([lp.gain for lp in loops])
    return np.linalg.solve(np.eye(k) - G @ D[:k, m : m + k], G)


def _closed(mats: Matrices, loops: list[Loop], index: int, m: int) -> Matrices:
    """From r (loop ``index``'s reference) to the signal row: (A_cl, b, c, d) with u = M(C x − e r)."""
    A, B, C, D = mats
    k = len(loops)
    M = _gains_matrix(loops, D, m)
    e = np.eye(k)[index]
    Bu = B[:, m : m + k]
    Acl = A + Bu @ M @ C[:k]
    b = -Bu @ M @ e
    c = C[k] + D[k, m : m + k] @ M @ C[:k]
    d = -D[k, m : m + k] @ M @ e
    return Acl, b[:, None], c[None, :], np.array([[float(d)]])


def sampled_reference_system(model: LinearModel, loops: list[Loop], index: int, T: float) -> control.StateSpace:
    """The ZOH closed loop (dt = T) from loop ``index``'s reference to its input signal at the
    sample instants, every loop of the axis sampled every T s and closed at its gain."""
    A, B, C, D = reference_open_loop(model, loops, index)
    Ad, Bd = zoh(A, B, T)
    return control.ss(*_closed((Ad, Bd, C, D), loops, index, len(model.inputs)), dt=T)


def intersample_response(
    model: LinearModel, loops: list[Loop], index: int, T: float, reference: np.ndarray, sub: int
) -> tuple[np.ndarray, np.ndarray]:
    """The continuous output between the samples: the reference sampled at t = nT
    (``reference[n]``), the commands computed at the samples and held, the open loop integrated
    exactly on ``sub`` sub-steps per sample (ZOH at T/sub). Returns (t, y) on n·sub + 1 points."""
    A, B, C, D = reference_open_loop(model, loops, index)
    m, k = len(model.inputs), len(loops)
    Ah, Bh = zoh(A, B[:, m : m + k], T / sub)
    M = _gains_matrix(loops, D, m)
    e = np.eye(k)[index]
    x = np.zeros(A.shape[0])
    y = np.empty(len(reference) * sub + 1)
    u = np.zeros(k)
    for n, r in enumerate(reference):
        u = M @ (C[:k] @ x - e * r)
        for j in range(sub):
            y[n * sub + j] = C[k] @ x + D[k, m : m + k] @ u
            x = Ah @ x + Bh @ u
    y[-1] = C[k] @ x + D[k, m : m + k] @ u  # the last held interval's end (its command still held)
    t = np.arange(len(y)) * (T / sub)
    return t, y


def pulse_error_constants(num: np.ndarray, den: np.ndarray, T: float) -> dict[str, float]:
    """Type (poles at z = 1) and K_P = L(1), K_V = lim (z − 1) L / T, K_A = lim (z − 1)² L / T²
    of a pulse transfer function L(z) = num/den (descending powers of z), inf where infinite."""
    num = np.trim_zeros(np.asarray(num, dtype=float), "f")
    den = np.trim_zeros(np.asarray(den, dtype=float), "f")
    scale = float(np.sum(np.abs(den)))
    kind = 0
    while len(den) > 1 and abs(np.polyval(den, 1.0)) <= 1e-9 * scale:
        den, _ = np.polydiv(den, [1.0, -1.0])
        kind += 1
    base = float(np.polyval(num, 1.0) / np.polyval(den, 1.0))
    out = {"type": float(kind)}
    for j, name in enumerate(("K_P", "K_V", "K_A")):
        out[name] = math.inf if j < kind else (base / T**j if j == kind else 0.0)
    return out


# ------------------------------------------------------------------ where sampling stops being analog


def dominant_root(roots: np.ndarray) -> complex | None:
    """The oscillatory root (imaginary part > 0) nearest the imaginary axis: the slowest-decaying
    oscillation, the one that shapes the response; None when no root oscillates."""
    osc = [complex(r) for r in roots if r.imag > 1e-9 * max(1.0, abs(r))]
    if not osc:
        return None
    return min(osc, key=lambda r: (-r.real, r.imag))


def _zeta(s: complex) -> float:
    return -s.real / abs(s)


def sampled_roots(mats: Matrices, gains: np.ndarray, m: int, T: float) -> np.ndarray:
    """s-plane roots (ln z / T, principal branch) of the open loop ``mats`` sampled every T s
    (ZOH) and closed at ``gains`` (the first ``m`` inputs the pilot's)."""
    A, B, C, D = mats
    k = len(gains)
    Ad, Bd = zoh(A, B[:, m : m + k], T)
    G = np.diag(gains)
    M = np.linalg.solve(np.eye(k) - G @ D[:k, m : m + k], G)
    z = np.linalg.eigvals(Ad + Bd @ M @ C[:k])
    return np.log(z.astype(complex)) / T


def damping_halving_period(
    model: LinearModel, loops: list[Loop], t_max: float = 2.0
) -> dict[str, float | complex | None | str]:
    """The sample period (s) at which the damping ratio of the analog closed loop's dominant
    root has halved once every loop of the axis is sampled (ZOH) every T s.

    The root is followed from T → 0 (where the sampled roots are the analog ones) by
    continuity: on a geometric grid of T and then by bisection to 0.1 %, always the sampled
    root nearest the one before. Returns the period (None: ζ stays above ζ0/2 up to ``t_max``),
    the analog root and ζ0, and the sampled root at the period."""
    analog = [lp.model_copy(update={"sample_period": None}) for lp in loops]
    sys = open_loop(model, analog)
    mats = tuple(np.asarray(x, dtype=float) for x in (sys.A, sys.B, sys.C, sys.D))
    m = len(model.inputs)
    g = np.array([lp.gain for lp in analog])
    A, B, C, D = mats
    Mg = np.linalg.solve(np.eye(len(g)) - np.diag(g) @ D[:, m:][: len(g)], np.diag(g))
    roots = np.linalg.eigvals(A + B[:, m:] @ Mg @ C[: len(g)])
    s0 = dominant_root(roots)
    out: dict[str, float | complex | None | str] = {"period": None, "root": s0, "zeta": None, "root_at_period": None}
    if s0 is None:
        out["note"] = "the analog closed loop has no oscillatory root: no damping ratio to halve"
        return out
    if s0.real >= 0:
        out["note"] = "the analog closed loop's dominant root is not stable"
        return out
    z0 = _zeta(s0)
    out["zeta"] = z0
    target = 0.5 * z0

    def follow(prev: complex, T: float) -> complex:
        r = sampled_roots(mats, g, m, T)  # type: ignore[arg-type]
        r = r[r.imag >= -1e-12]
        return complex(r[np.argmin(np.abs(r - prev))])

    t0 = min(1e-3, 1e-3 / abs(s0))
    prev, t_prev = s0, 0.0
    for T in np.geomspace(t0, t_max, 120):
        cur = follow(prev, float(T))
        if _zeta(cur) <= target:
            lo, hi, root_lo = t_prev, float(T), prev
            while hi - lo > 1e-3 * hi:
                mid = 0.5 * (lo + hi)
                r = follow(root_lo, mid)
                if _zeta(r) <= target:
                    hi, cur = mid, r
                else:
                    lo, root_lo = mid, r
            out["period"], out["root_at_period"] = hi, cur
            return out
        prev, t_prev = cur, float(T)
    out["note"] = f"the dominant root's damping ratio stays above half its analog value up to {t_max:g} s"
    return out


# ------------------------------------------------------------------ the w′ plane


def w_plane(sys: control.StateSpace) -> control.StateSpace:
    """The w′-plane system of a discrete one (dt = T): L_w(w′) = L_z(z) with
    z = (1 + T w′/2)/(1 − T w′/2) (Roskam eqn 12.155), a continuous state space

        A_w = (2/T)(I + A_d)^-1 (A_d − I),  B_w = B_d,  C_w = (4/T) C_d (I + A_d)^-2,
        D_w = D_d − C_d (I + A_d)^-1 B_d

    (from (zI − A_d)^-1 = (1 − T w′/2)(2/T)(I + A_d)^-1 (w′I − A_w)^-1). On w′ = jν it is the
    z-plane response at z = e^{jωT}, ν = (2/T) tan(ωT/2). A pole at z = −1 has no w′ image."""
    T = float(sys.dt)
    Ad, Bd, Cd, Dd = (np.asarray(x, dtype=float) for x in (sys.A, sys.B, sys.C, sys.D))
    n = Ad.shape[0]
    P = np.eye(n) + Ad
    if n and np.linalg.cond(P) > 1e12:
        raise ValueError("the pulse transfer function has a pole at z = -1: no w' image")
    Pi = np.linalg.inv(P) if n else P
    Aw = (2.0 / T) * Pi @ (Ad - np.eye(n))
    Cw = (4.0 / T) * Cd @ Pi @ Pi
    Dw = Dd - Cd @ Pi @ Bd
    return control.ss(Aw, Bd, Cw, Dw)


def w_plane_polynomial(coeffs: list[float] | np.ndarray, T: float) -> np.ndarray:
    """A polynomial in z (descending powers) with z = (1 + T w′/2)/(1 − T w′/2), multiplied
    by (1 − T w′/2)^n: the polynomial in w′ (descending powers; eqn 12.158 for n = 2)."""
    a = np.asarray(coeffs, dtype=float)
    n = len(a) - 1
    plus, minus = np.array([T / 2.0, 1.0]), np.array([-T / 2.0, 1.0])
    out = np.zeros(n + 1)
    for i, c in enumerate(a):
        k = n - i  # the power of z
        term = np.array([1.0])
        for _ in range(k):
            term = np.polymul(term, plus)
        for _ in range(n - k):
            term = np.polymul(term, minus)
        out = np.polyadd(out, c * term)
    return np.pad(out, (n + 1 - len(out), 0))


def routh_stable(coeffs: list[float] | np.ndarray) -> bool:
    """Routh–Hurwitz: every root of the polynomial (descending powers) in Re < 0. The first
    column of the Routh array keeps one sign; a zero in it (a root on or symmetric about the
    imaginary axis) is not stable."""
    a = np.trim_zeros(np.asarray(coeffs, dtype=float), "f")
    if a[0] < 0:
        a = -a
    n = len(a) - 1
    if n == 0:
        return True
    if np.any(a <= 0):  # necessary condition: every coefficient positive
        return False
    width = n // 2 + 1
    r0 = np.zeros(width)
    r1 = np.zeros(width)
    r0[: len(a[0::2])] = a[0::2]
    r1[: len(a[1::2])] = a[1::2]
    scale = float(np.max(np.abs(a)))
    for _ in range(n - 1):  # rows s^(n-2) ... s^0; the first column must stay positive
        if r1[0] <= 1e-12 * scale:
            return False
        nxt = np.zeros(width)
        nxt[:-1] = (r1[0] * r0[1:] - r0[0] * r1[1:]) / r1[0]
        r0, r1 = r1, nxt
    return bool(r1[0] > 1e-12 * scale)
