"""The ``sas`` section of an augmented condition's results: one study per loop.

For each loop (computation only, in internal units with unit strings): its definition, the
gain and phase margins at the nominal gain (control.stability_margins), the Bode data of the
loop transfer function, the root-locus asymptotes, the sample period at which the loop,
implemented digitally with a zero-order hold, goes unstable and the one at which its dominant
root's damping has halved (digital_summary.py), the step and ramp responses (a digital loop's
beside its continuous counterpart), a sampled loop's w′-plane Bode data, and — for the requirement that
grades the loop's mode (the first evaluated finding on it, e.g. MIL-F-8785C 3.3.1.1 for a
yaw damper) — the gain study of gain_study.py: Level ranges, the smallest Level-1 gain and the
root locus; for a glideslope or localizer loop, its range study (``beam``,
:func:`workbench.dynamics.path.beam_summary`). The report draws these numbers and computes none.
"""

from __future__ import annotations

from typing import Any

import control
import numpy as np

from workbench.catalogue.records import Catalogue
from workbench.dynamics.flare import flare_summary
from workbench.dynamics.path import beam_summary
from workbench.dynamics.sas import Loop, broken_loop, critical_sample_period, loop_margins
from workbench.dynamics.step import time_responses
from workbench.dynamics.transfer import _trim
from workbench.modes.analysis import ConditionAnalysis
from workbench.results.digital_summary import damping_halving_entry, w_plane_bode
from workbench.results.gain_study import NO_DEFAULT_RANGE, _loop_dict, _margins, gain_study

__all__ = ["loop_summaries", "governing_finding"]

N_FREQ = 200


def governing_finding(loop: Loop, findings: list[dict[str, Any]]) -> dict[str, Any] | None:
    """The first graded finding on the loop's mode (Levels, not pass/fail)."""
    for f in findings:
        metric = f.get("metric") or ""
        if metric.startswith(loop.affected_mode + ".") and f["status"] in ("pass", "fail") and f["grading"] == "levels":
            return f
    return None


def _bode(bl: Any, K: float) -> dict[str, Any]:
    L = -K * bl.sys
    hi = 100.0 if bl.T is None else 0.999 * np.pi / bl.T
    w = np.geomspace(1e-3, hi, N_FREQ)
    resp = control.frequency_response(L, w)
    h = np.asarray(resp.complex).reshape(-1)
    mag = 20.0 * np.log10(np.maximum(np.abs(h), 1e-300))
    phase = np.degrees(np.unwrap(np.angle(h)))
    return {
        "frequency": {"value": [float(x) for x in w], "unit": "rad/s"},
        "magnitude": {"value": [float(x) for x in mag], "unit": "dB"},
        "phase": {"value": [float(x) for x in phase], "unit": "deg"},
        "loop": "L(s) = -gain * H(s) * actuator(s) * input(s)/surface(s), other loops closed; "
        "the closed loop is stable when L's Nyquist plot respects the negative-feedback criterion",
    }


def _asymptotes(bl: Any, K: float) -> dict[str, Any]:
    """Centroid and angles of the locus as the loop's gain grows from 0 in the sign of K.

    Closing u = K y is 1 - K G(s) = 0 with G = c N/D (N, D monic): the classical (180 deg)
    locus when -K c > 0, the complementary (0 deg) one otherwise."""
    if bl.T is not None:
        return {"centroid": None, "angles": {"value": [], "unit": "deg"}, "note": "z-plane loop: no s-plane asymptotes"}
    tf = control.ss2tf(bl.sys)
    num = _trim(np.asarray(tf.num[0][0], dtype=float) / float(tf.den[0][0][0]))
    den = _trim(np.asarray(tf.den[0][0], dtype=float) / float(tf.den[0][0][0]))
    k = len(den) - len(num)
    if k <= 0 or num.size == 0:
        return {"centroid": None, "angles": {"value": [], "unit": "deg"}}
    c = num[0] / den[0]
    base = 180.0 if -K * c > 0 else 0.0
    p, z = np.roots(den), np.roots(num)
    return {
        "centroid": {"value": float(np.real(p.sum() - z.sum()) / k), "unit": "1/s"},
        "angles": {"value": sorted(((base + 360.0 * i) / k) % 360.0 for i in range(k)), "unit": "deg"},
    }


def _study(ca: ConditionAnalysis, loop: Loop, finding: dict[str, Any] | None, catalogue: Catalogue | None):
    if finding is None or catalogue is None:
        return None
    rec = catalogue.record(finding["requirement"])
    study = gain_study(ca.aircraft, ca.condition, loop.name, rec, catalogue)
    keep = ("requirement", "metric", "range", "ranges", "worse_than_level_3", "unstable", "level1_min_gain",
            "boundaries", "gain")
    out = {k: study[k] for k in keep if k in study}
    out["poles"] = study["poles"]
    out["limits"] = finding.get("limits", {})
    return out


def _sorted_roots(r: np.ndarray) -> list[list[float]]:
    return [[float(z.real), float(z.imag)] for z in sorted((complex(x) for x in r), key=lambda z: (z.real, z.imag))]


def loop_summaries(
    ca: ConditionAnalysis, findings: list[dict[str, Any]], catalogue: Catalogue | None
) -> list[dict[str, Any]]:
    out = []
    for loop in ca.condition.sas or ():
        model = ca.bare_models[loop.axis]
        axis_loops = [lp for lp in ca.condition.sas or () if lp.axis == loop.axis]
        bl = broken_loop(model, axis_loops, axis_loops.index(loop))
        margins = _margins(loop, loop_margins(bl, loop.gain))
        analog = [lp.model_copy(update={"sample_period": None}) for lp in axis_loops]
        t_crit = critical_sample_period(model, analog)
        aug = ca.augmented[loop.axis]
        d: dict[str, Any] = {
            **_loop_dict(loop),
            "margins": margins,
            "bode": _bode(bl, loop.gain),
            "asymptotes": _asymptotes(bl, loop.gain if loop.gain != 0 else 1.0),
            "critical_sample_period": {
                "value": t_crit,
                "unit": "s",
                "note": "smallest zero-order-hold sample period (all loops of the axis sampled) that "
                "makes the closed loop unstable" + ("" if t_crit is not None else ": none up to 2 s"),
            },
            "damping_halving_period": damping_halving_entry(model, analog),
            "study": _study(ca, loop, governing_finding(loop, findings), catalogue) if loop.gain != 0 else None,
            "nominal_poles": {"value": _sorted_roots(np.linalg.eigvals(aug.model.A)), "unit": "1/s"},
            **time_responses(model, axis_loops, axis_loops.index(loop)),  # step, ramp (digital: and continuous)
        }
        if loop.flare is not None:  # a flare coupler: its response from the flare height
            d["flare"] = flare_summary(model, axis_loops, axis_loops.index(loop))
        if bl.T is not None:
            d["w_plane_bode"] = w_plane_bode(bl, loop.gain)
        if loop.beam is not None:  # a glideslope or localizer loop: the range study (path.py)
            d["beam"] = beam_summary(model, axis_loops, axis_loops.index(loop))
        if loop.gain == 0:  # `check` has no --range: the study is left out, with the reason
            d["study_note"] = NO_DEFAULT_RANGE + "; `workbench gain ... --range LO:HI` studies it"
        if aug.sample_period is not None:
            d["z_eigenvalues"] = [[z.real, z.imag] for z in sorted(aug.z_eigenvalues, key=lambda z: (z.real, z.imag))]
        out.append(d)
    return out
