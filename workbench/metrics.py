"""Flying-qualities metrics of one analysed condition, each with its unit.

A metric is a number the requirement catalogue can constrain (``short_period.zeta``,
``cap``, ``dutch_roll.phi_beta`` …). Every metric is either a value with a unit or a
*reason* it could not be computed (which data or which mode is missing); a reason is
never silently turned into a number.

Definitions (MIL-F-8785C section 6.2 unless said otherwise):

- ``n_alpha`` [1/rad, i.e. g per rad]: "the steady-state normal acceleration change per
  unit change in angle of attack for an incremental pitch control deflection at constant
  speed". Computed from the model: with the speed held (the u state removed), the
  steady state of the alpha and q equations for a step elevator gives
  ``n/alpha = (V/g) q_ss / alpha_ss`` (equal to (V/g)/T_theta2 of that approximation);
  the elevator's own lift is included.
- ``cap`` [1/s^2]: the control anticipation parameter of Figures 1–3,
  ``omega_sp^2 / (n/alpha)`` with omega_sp the identified short-period frequency.
- ``*.time_to_double`` [s]: ln 2 / sigma of a divergent mode; infinite (written ``"inf"``
  with ``infinite: true`` and the note "convergent") for a convergent one.
- ``dutch_roll.phi_beta`` [-]: |phi/beta| of the Dutch-roll eigenvector (body-axis bank
  angle over sideslip, both in rad).
- ``dutch_roll.cycles_to_tenth`` [-]: cycles for the oscillation to decay to 1/10
  amplitude, ln 10 / (2 pi) * sqrt(1 - zeta^2) / zeta (14 CFR 23.181(b)).
- ``roll_numerator.wphi_wd`` [-]: natural frequency of the complex zeros of phi/delta_a
  over the Dutch-roll frequency.
- ``sp_numerator.wsp_ttheta2`` [-]: omega_sp T_theta2, with 1/T_theta2 the faster real zero
  of theta/delta_e (MIL-STD-1797A's alternative short-term pitch criterion).
- ``speed_divergence.time_to_double`` [s]: of the most divergent real longitudinal root.
"""

from __future__ import annotations

import math
from collections.abc import Callable
from dataclasses import dataclass

import numpy as np

from .analysis import ConditionAnalysis
from .metric_errors import _InfiniteError, _LowerBoundError, _MissingError
from .modes import Mode
from .transfer import transfer_function
from .units import G0

__all__ = ["Metric", "METRICS", "PENDING", "DECLARED", "compute_metrics", "metric_unit"]


@dataclass(frozen=True)
class Metric:
    value: float | None
    unit: str
    reason: str | None = None  # why value is None, or the note on an infinite value
    infinite: bool = False  # value is +infinity (a convergent mode, a bank never reached)
    lower_bound: float | None = None  # value unknown (None), but at least this

    def __post_init__(self) -> None:
        if self.value is None and self.reason == _INF_NOTE:
            object.__setattr__(self, "infinite", True)

    @property
    def available(self) -> bool:
        return self.value is not None or self.infinite

    def as_dict(self) -> dict:
        d: dict = {"value": math.inf if self.infinite else self.value, "unit": self.unit}
        if self.infinite:
            d["infinite"] = True
        if self.lower_bound is not None:
            d["lower_bound"] = self.lower_bound
        if self.reason:
            d["note" if self.available else "reason"] = self.reason
        return d


_INF_NOTE = "convergent"


def _mode(ca: ConditionAnalysis, name: str) -> Mode:
    axis = "longitudinal" if name in ("short_period", "phugoid") else "lateral"
    if axis not in ca.modes:
        raise _MissingError(ca.not_evaluated.get(axis, f"no {axis} model"))
    ms = ca.modes[axis]
    m = ms.modes.get(name)
    if m is None:
        why = "; ".join(ms.notes) or f"no {name.replace('_', ' ')} was identified"
        raise _MissingError(f"no {name.replace('_', ' ')} mode ({why})")
    return m


def _oscillatory(ca: ConditionAnalysis, name: str) -> Mode:
    m = _mode(ca, name)
    if m.form != "oscillatory":
        raise _MissingError(f"the {name.replace('_', ' ')} is not oscillatory ({m.form.replace('_', ' ')})")
    return m


def _wn(name: str) -> Callable[[ConditionAnalysis], float]:
    def f(ca: ConditionAnalysis) -> float:
        m = _mode(ca, name)
        if m.wn is None:
            raise _MissingError(f"the {name.replace('_', ' ')} has no natural frequency (one real root is unstable)")
        return m.wn

    return f


def _zeta(name: str) -> Callable[[ConditionAnalysis], float]:
    def f(ca: ConditionAnalysis) -> float:
        m = _mode(ca, name)
        if m.zeta is None:
            raise _MissingError(f"the {name.replace('_', ' ')} has no damping ratio (one real root is unstable)")
        return m.zeta

    return f


def _t2(name: str) -> Callable[[ConditionAnalysis], float]:
    def f(ca: ConditionAnalysis) -> float:
        t = _mode(ca, name).time_to_double
        return math.inf if t is None else t

    return f


def n_alpha(ca: ConditionAnalysis) -> float:
    if "longitudinal" not in ca.models:
        raise _MissingError(ca.not_evaluated.get("longitudinal", "no longitudinal model"))
    m = ca.models["longitudinal"]
    A, B = m.A[1:3, 1:3], m.B[1:3, 0]
    if np.linalg.matrix_rank(A) < 2 or not np.any(B):
        raise _MissingError("the constant-speed short-period equations have no steady state (or no elevator)")
    alpha, q = -np.linalg.solve(A, B)
    if alpha == 0:
        raise _MissingError("a step elevator changes no angle of attack at constant speed")
    return m.V / G0 * q / alpha


def cap(ca: ConditionAnalysis) -> float:
    """omega_sp^2/(n/alpha); an overdamped short period (two stable real roots) uses its
    equivalent second-order frequency sqrt(lambda1 lambda2)."""
    wn = _wn("short_period")(ca)
    na = n_alpha(ca)
    if na <= 0:
        raise _MissingError(f"n/alpha is not positive ({na:.4g} per rad)")
    return wn**2 / na


def dr_zeta_wn(ca: ConditionAnalysis) -> float:
    m = _oscillatory(ca, "dutch_roll")
    assert m.wn is not None and m.zeta is not None
    return m.zeta * m.wn


def phi_beta(ca: ConditionAnalysis) -> float:
    m = _oscillatory(ca, "dutch_roll")
    v = m.eigenvector
    assert v is not None
    states = ca.models["lateral"].states
    beta, phi = v[states.index("beta")], v[states.index("phi")]
    if beta == 0:
        raise _MissingError("the Dutch-roll eigenvector has no sideslip")
    return abs(phi / beta)


def cycles_to_tenth(ca: ConditionAnalysis) -> float:
    m = _oscillatory(ca, "dutch_roll")
    z = m.zeta
    assert z is not None
    if z <= 0:
        return math.inf
    return math.log(10) / (2 * math.pi) * math.sqrt(1 - z * z) / z


def roll_tau(ca: ConditionAnalysis) -> float:
    m = _mode(ca, "roll")
    if not m.stable:
        raise _MissingError("the roll mode is divergent")
    assert m.tau is not None
    return m.tau


def rs_zeta_wn(ca: ConditionAnalysis) -> float:
    m = _oscillatory(ca, "roll_spiral")
    assert m.wn is not None and m.zeta is not None
    return m.zeta * m.wn


def speed_divergence_t2(ca: ConditionAnalysis) -> float:
    """Time to double of the most divergent real longitudinal root (inf if none)."""
    if "longitudinal" not in ca.modes:
        raise _MissingError(ca.not_evaluated.get("longitudinal", "no longitudinal model"))
    reals = [
        e.real for m in ca.modes["longitudinal"].modes.values() for e in m.eigenvalues if e.imag == 0 and e.real > 0
    ]
    return math.log(2) / max(reals) if reals else math.inf


def _airframe_numerator(ca: ConditionAnalysis, axis: str, what: str) -> None:
    """Numerator criteria need the airframe's zeros: with loops closed on the axis the
    closed-loop numerator also carries the loops' own zeros (their filter, servo and engine
    poles, and the zeros of other inputs' loops), which no rule here tells apart."""
    if axis in ca.augmented:
        raise _MissingError(
            f"{what} of an augmented aircraft needs a low-order equivalent-system fit (MIL-STD-1797A), "
            "not computed by this version: the closed-loop numerator carries the loops' zeros"
        )


def wsp_ttheta2(ca: ConditionAnalysis) -> float:
    """omega_sp * T_theta2, with 1/T_theta2 the faster real zero of theta/delta_e."""
    _airframe_numerator(ca, "longitudinal", "omega_sp T_theta2")
    sp = _oscillatory(ca, "short_period")
    tf = transfer_function(ca.models["longitudinal"], "elevator", "theta")
    zeros = sorted(-z.real for z in tf.zeros if abs(z.imag) <= 1e-9 * max(1.0, abs(z)) and z.real < 0)
    if not zeros:
        raise _MissingError("theta/delta_e has no stable real zero (1/T_theta2)")
    assert sp.wn is not None
    return sp.wn / zeros[-1]


def wphi_wd(ca: ConditionAnalysis) -> float:
    _airframe_numerator(ca, "lateral", "omega_phi/omega_d")
    dr = _oscillatory(ca, "dutch_roll")
    tf = transfer_function(ca.models["lateral"], "aileron", "phi")
    zeros = [z for z in tf.zeros if z.imag > 1e-9 * max(1.0, abs(z))]
    if len(zeros) != 1:
        raise _MissingError("phi/delta_a has no complex pair of zeros")
    assert dr.wn is not None
    return abs(zeros[0]) / dr.wn


# name: (function, unit)
METRICS: dict[str, tuple[Callable[[ConditionAnalysis], float], str]] = {
    "short_period.wn": (_wn("short_period"), "rad/s"),
    "short_period.zeta": (_zeta("short_period"), "dimensionless"),
    "n_alpha": (n_alpha, "1/rad"),
    "cap": (cap, "1/s^2"),
    "phugoid.wn": (_wn("phugoid"), "rad/s"),
    "phugoid.zeta": (_zeta("phugoid"), "dimensionless"),
    "phugoid.time_to_double": (_t2("phugoid"), "s"),
    "dutch_roll.wn": (_wn("dutch_roll"), "rad/s"),
    "dutch_roll.zeta": (_zeta("dutch_roll"), "dimensionless"),
    "dutch_roll.zeta_wn": (dr_zeta_wn, "rad/s"),
    "dutch_roll.phi_beta": (phi_beta, "dimensionless"),
    "dutch_roll.cycles_to_tenth": (cycles_to_tenth, "dimensionless"),
    "roll.tau": (roll_tau, "s"),
    "spiral.time_to_double": (_t2("spiral"), "s"),
    "roll_spiral.zeta_wn": (rs_zeta_wn, "rad/s"),
    "roll_numerator.wphi_wd": (wphi_wd, "dimensionless"),
    "speed_divergence.time_to_double": (speed_divergence_t2, "s"),
    "sp_numerator.wsp_ttheta2": (wsp_ttheta2, "dimensionless"),
}

_ROLL = "a roll-performance simulation (controls.aileron.max and speeds), not yet computed by this version"
_FORCES = "control-force data (controls: feel system or hinge moments and gearing), not yet computed by this version"
_ENGINE = "engine-out data (engines, engine_out, controls and speeds), not yet computed by this version"
_NONLIN = "data beyond a linear bare-airframe model, not computed by this version"

#: metrics the catalogue may name that this version does not compute: (unit, what is needed)
PENDING: dict[str, tuple[str, str]] = {
    **{
        f"roll_performance_loaded.time_to_bank_{a}": ("s", _ROLL + " (rolls started at load factor)")
        for a in (30, 50, 90, 180)
    },
    "sideslip_excursion.adverse": ("deg", _ROLL),
    "sideslip_excursion.proverse": ("deg", _ROLL),
    "roll_force": ("lbf", _FORCES),
    "roll_force_min": ("lbf", _FORCES),
    "roll_sensitivity": ("deg/lbf", _FORCES + " (bank angle in 1 s per lb)"),
    "wheel_throw": ("deg", _FORCES),
    "pitch_force_per_deflection": ("lbf/in", _FORCES),
    "pitch_force_per_degree": ("lbf/deg", _FORCES + " (side-stick force per degree)"),
    "roll_force.dihedral": ("lbf", _FORCES),
    "roll_force.crosswind": ("lbf", _FORCES),
    "pio_inverse_amplitude": ("lbf/g", _FORCES + " (minimum of |Fs/nz| above 1 rad/s)"),
    "speed_stability.unstable_gradient": ("lbf", _FORCES + " (unstable gradient, lb per 0.01 M)"),
    "speed_stability.unstable_force_change": ("lbf", _FORCES),
    "flight_path.dgamma_dV": ("deg/kt", "a thrust model at Vo_min, not yet computed by this version"),
    "flight_path.slope_change_5kt": ("deg/kt", "a thrust model at Vo_min, not yet computed by this version"),
    "pedal_force.roll_coordination": ("lbf", _FORCES),
    "pedal_force.turn": ("lbf", _FORCES),
    "roll_force.turn_free": ("lbf", _FORCES),
    "pedal_force.speed_change": ("lbf", _FORCES),
    "pedal_force.asymmetric_loading": ("lbf", _FORCES),
    "pedal_force.wave_off": ("lbf", _FORCES),
    "pedal_force.crosswind": ("lbf", _FORCES),
    "pedal_force.dive": ("lbf", _FORCES),
    "roll_force.dive": ("lbf", _FORCES),
    "roll_control.dihedral_fraction": ("dimensionless", _FORCES),
    "roll_control.crosswind_fraction": ("dimensionless", _FORCES),
    "crosswind.sideslip_capability": ("deg", _FORCES),
    "crosswind.capability": ("kt", _FORCES),
    "breakout.pitch": ("lbf", _FORCES),
    "breakout.roll": ("lbf", _FORCES),
    "breakout.yaw": ("lbf", _FORCES),
    "surface_lag": ("deg", _NONLIN + " (control-surface actuator data)"),
    "equivalent_time_delay": ("s", _NONLIN + " (an equivalent-system match of the augmented response)"),
    "pitch_bandwidth": ("rad/s", _NONLIN + " (pitch-attitude frequency response of the augmented airplane)"),
    "residual_oscillation.nz": ("dimensionless", _NONLIN + " (limit cycles, g at the pilot)"),
    "control_force.pitch": ("lbf", _FORCES + " (short-term, temporary application)"),
    "control_force.roll": ("lbf", _FORCES + " (short-term, temporary application)"),
    "control_force.yaw": ("lbf", _FORCES + " (short-term, temporary application)"),
    "control_force.pitch_prolonged": ("lbf", _FORCES + " (long-term, prolonged application)"),
    "control_force.roll_prolonged": ("lbf", _FORCES + " (long-term, prolonged application)"),
    "control_force.yaw_prolonged": ("lbf", _FORCES + " (long-term, prolonged application)"),
    "speed_stability.free_return": ("dimensionless", _FORCES + " (free-return speed band as a fraction of trim speed)"),
    "engine_out.runway_deviation": ("ft", _ENGINE),
    "engine_out.bank_after_failure": ("deg", _ENGINE),
    "engine_out.heading_change": ("deg", _ENGINE),
    "engine_out.pedal_force_at_vmcg": (
        "lbf",
        "a ground-run model for VMCG (main- and nose-gear side forces, runway friction, the takeoff acceleration"
        " and the failure transient), not computed by this version",
    ),
}

from .performance import PERFORMANCE  # noqa: E402  (a late import left where it was; no longer a cycle)

#: every metric name the catalogue may use, with its unit
DECLARED: dict[str, str] = {
    **{k: u for k, (_f, u) in METRICS.items()},
    **{k: u for k, (_f, u) in PERFORMANCE.items()},
    **{k: u for k, (u, _n) in PENDING.items()},
}


def metric_unit(name: str) -> str:
    return DECLARED[name]


# Steady-state metrics (trims, steady manoeuvres): the axis whose loops could enter them, the
# loop inputs that are zero in that steady state, and loops the definition holds open.
_Steady = tuple[str, frozenset[str], frozenset[str]]
_NONE: frozenset[str] = frozenset()
_MANOEUVRE: _Steady = ("longitudinal", frozenset({"u"}), _NONE)  # constant-speed pull-up and turn
_SPEED: _Steady = ("longitudinal", _NONE, frozenset({"throttle"}))  # 25.173: throttle fixed
_STRAIGHT: _Steady = ("lateral", frozenset({"p", "r"}), _NONE)  # engine out: steady straight flight
_EO_ROLLS = ("engine_out.time_to_bank_20", "engine_out.time_to_bank_20_at_vmcl", "engine_out.time_reverse_30")
STEADY: dict[str, _Steady] = {
    **{k: _MANOEUVRE for k in (
        "elevator_per_g", "elevator_per_g_turn", "stick_force_per_g", "stick_force_per_g_turn", "stick_force_at_limit",
    )},
    "speed_stability.force_gradient": _SPEED,
    # the engine-out trims and speeds; not the rolls (dynamic responses, computed on the analysis itself)
    **{k: _STRAIGHT for k in PERFORMANCE if k.startswith("engine_out.") and k not in _EO_ROLLS},
}


def _steady_view(ca: ConditionAnalysis, kind: _Steady) -> ConditionAnalysis | str:
    """The analysis a steady-state metric is computed on, or why there is none.

    A loop enters a steady state through gain * H(0) * (its input's steady value): nothing
    with a washout (H(0) = 0), nothing when its input is zero in that steady state (speed in
    a constant-speed pull-up, roll and yaw rate in straight flight), nothing when the
    definition holds it open (the throttle in a throttle-fixed speed-stability test). When
    no loop of the axis enters, the steady metric is the bare airframe's, exactly; otherwise
    it needs the closed-loop steady-state solution, which this version does not compute."""
    axis, zero_inputs, held_open = kind
    if axis not in ca.augmented:
        return ca
    acting = [
        lp.name
        for lp in ca.condition.sas or ()
        if lp.axis == axis and lp.washout is None and lp.input not in zero_inputs and lp.surface not in held_open
    ]
    if acting:
        return (
            f"a steady state with the {axis} loop(s) {', '.join(acting)} closed (they act in this steady state) "
            "needs the closed-loop steady-state solution, not computed by this version; the bare findings grade "
            "the airframe"
        )
    return ca.bare()


def compute_metrics(
    ca: ConditionAnalysis, cache: dict | None = None, only: frozenset[str] | None = None
) -> dict[str, Metric]:
    """Every declared metric of one condition (or those named in ``only``). ``cache``
    (optional) receives the shared intermediate results (the roll response under "roll",
    the engine-out trims under "eo")."""
    out: dict[str, Metric] = {}
    cache = {} if cache is None else cache

    def modal(fn: Callable[[ConditionAnalysis], float]) -> Callable[[ConditionAnalysis, dict], float]:
        return lambda ca, _cache: fn(ca)

    registry = [(name, modal(fn), unit) for name, (fn, unit) in METRICS.items()]
    registry += [(name, fn, unit) for name, (fn, unit) in PERFORMANCE.items()]
    if only is not None:
        registry = [r for r in registry if r[0] in only]
    views = {kind: _steady_view(ca, kind) for kind in (_MANOEUVRE, _SPEED, _STRAIGHT)}
    for name, fn, unit in registry:
        view = views[STEADY[name]] if name in STEADY else ca
        if isinstance(view, str):
            out[name] = Metric(None, unit, view)
            continue
        try:
            with np.errstate(all="ignore"):
                value = fn(view, cache)
        except _MissingError as exc:
            out[name] = Metric(None, unit, str(exc))
            continue
        except _InfiniteError as exc:
            out[name] = Metric(None, unit, str(exc), infinite=True)
            continue
        except _LowerBoundError as exc:  # not evaluated: the findings say the bound in the reason
            out[name] = Metric(None, unit, str(exc), lower_bound=exc.bound)
            continue
        except (np.linalg.LinAlgError, ZeroDivisionError, OverflowError, ArithmeticError, ValueError) as exc:
            # degenerate data (a singular trim, an overflowing response): say so, never guess
            out[name] = Metric(None, unit, f"could not be computed from these data ({exc.__class__.__name__}: {exc})")
            continue
        if math.isinf(value) and value > 0:
            out[name] = Metric(None, unit, _INF_NOTE, infinite=True)
        elif not math.isfinite(value):
            out[name] = Metric(None, unit, "not finite")
        else:
            out[name] = Metric(float(value), unit)
    for name, (unit, needs) in PENDING.items():
        if name not in out and (only is None or name in only):
            out[name] = Metric(None, unit, f"needs {needs}")
    note = _split_short_period_note(ca)
    if note:
        for name in _EQUIVALENT_PAIR_METRICS:
            m = out.get(name)
            if m is not None and m.value is not None:
                out[name] = Metric(m.value, m.unit, note)
    return out


#: metrics that, for a short period split into two real roots, are the equivalent pair's
_EQUIVALENT_PAIR_METRICS = ("short_period.wn", "short_period.zeta", "cap")


def _split_short_period_note(ca: ConditionAnalysis) -> str | None:
    """What a split short period's omega_sp, zeta_sp and CAP are: MIL-F-8785C 3.1.12 applies
    the numerical requirements to the equivalent classical system, which for two stable real
    roots l1, l2 is the second-order pair with the same roots (omega = sqrt(l1 l2),
    zeta = (l1 + l2) / (2 omega) > 1); Table IV's maxima (1.30 Categories A and C, 2.00
    Category B) are the paragraph's bound on such an overdamped response."""
    ms = ca.modes.get("longitudinal")
    sp = ms.modes.get("short_period") if ms is not None else None
    if sp is None or sp.form != "real_pair" or sp.wn is None or sp.zeta is None:
        return None
    r1, r2 = sorted(e.real for e in sp.eigenvalues[:2])
    return (
        f"equivalent pair of the split short period (two real roots {r1:.4g} and {r2:.4g} 1/s): "
        f"omega_sp = sqrt(l1 l2) = {sp.wn:.4g} rad/s, zeta_sp = (l1 + l2)/(2 omega_sp) = {sp.zeta:.4g} "
        "(overdamped); MIL-F-8785C 3.1.12 grades the equivalent classical system, Table IV's maxima bound it"
    )
