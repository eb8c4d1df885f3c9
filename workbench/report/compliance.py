"""Rendering: results documents -> HTML and PDF compliance reports, handouts and an index.

The renderer reads the results document (the public contract) and the catalogue (for the
requirement boundaries the charts draw); it never recomputes a metric. Jinja2 templates
and CSS live in ``templates/`` with autoescaping on everywhere, so text from an input
file (an aircraft called ``<script>``) shows as text. PDFs are printed from the same HTML
by WeasyPrint; when its system libraries are missing the HTML is still written and the
message names the packages to install.
"""

from __future__ import annotations

import datetime as _dt
import math
import os
from dataclasses import dataclass, field
from pathlib import Path
from typing import Any

import jinja2
import numpy as np
from markupsafe import Markup, escape

from workbench import __version__
from workbench.aircraft.database import data_dir
from workbench.catalogue.grading import Context, level_map, limit_curve, matching_case
from workbench.catalogue.records import Catalogue, Record
from workbench.errors import WorkbenchError
from workbench.files import write_atomic
from workbench.metrics.registry import DECLARED, Metric
from workbench.report import charts
from workbench.report.pilot import pilot_view
from workbench.report.typeset import num_text, quantity_text, unit_text

__all__ = [
    "engine_out_view",
    "render_html",
    "render_pdf",
    "write_report",
    "write_index",
    "ReportFiles",
    "report_date",
    "PdfUnavailableError",
]

STATUS_ORDER = {"fail": 0, "not-evaluated": 1, "pass": 2, "not-applicable": 3}


class PdfUnavailableError(WorkbenchError):
    """WeasyPrint (or its system libraries) cannot be loaded."""


def report_date() -> str:
    """Today, or SOURCE_DATE_EPOCH when set (reproducible builds)."""
    epoch = os.environ.get("SOURCE_DATE_EPOCH")
    when = _dt.datetime.fromtimestamp(int(epoch), _dt.UTC) if epoch else _dt.datetime.now(_dt.UTC)
    return when.strftime("%Y-%m-%d")


def _env() -> jinja2.Environment:
    env = jinja2.Environment(
        loader=jinja2.FileSystemLoader(str(data_dir("templates"))),
        autoescape=True,  # everywhere, whatever the template's extension
        undefined=jinja2.StrictUndefined,
        trim_blocks=True,
        lstrip_blocks=True,
    )
    env.filters["num"] = _num
    env.filters["unit"] = unit_text
    env.filters["qty"] = quantity_text
    env.filters["level"] = _level_text
    env.filters["ident"] = _ident
    return env


def _ident(name: Any) -> Markup:
    """An identifier that may wrap only after its dots and underscores (never mid-word:
    ``dutch_roll.<wbr>zeta``), escaped."""
    text = str(escape(name))
    return Markup(text.replace(".", ".<wbr>").replace("_", "_<wbr>"))


def _num(x: Any, digits: int = 4) -> str:
    return num_text(x, digits)


def _level_text(level: Any) -> str:
    return "worse than 3" if level is None else str(level)


# --------------------------------------------------------------------- context


def _context(doc: dict[str, Any], cond: dict[str, Any]) -> Context:
    """The evaluation context of a condition, rebuilt from the results document."""
    metrics = {}
    for name, m in cond["metrics"].items():
        inf = bool(m.get("infinite"))  # the value is then +inf ("inf" in the JSON)
        metrics[name] = Metric(None if inf else m["value"], m["unit"], m.get("reason") or m.get("note"), inf)
    ctx = cond.get("context", {})
    fc = cond["flight_condition"]
    return Context(
        aircraft_class=doc["class"],
        category=fc["category"],
        phase=fc["phase"],
        metrics=metrics,
        altitude=fc["altitude"]["value"],
        weight=fc["weight"]["value"],
        required_level=cond.get("required_level", 1),
        modes=frozenset(cond["modes"]),
        controller=ctx.get("controller"),
        engines=ctx.get("engines"),
        n_L=ctx.get("n_L"),
        speed_range=ctx.get("speed_range"),
        part23_category=ctx.get("part23_category"),
        propulsion=ctx.get("propulsion"),
    )


def _finding(cond: dict[str, Any], rid: str) -> dict[str, Any] | None:
    return next((f for f in cond["findings"] if f["requirement"] == rid), None)


def _first_record(cat: Catalogue, ids: tuple[str, ...]) -> Record | None:
    for rid in ids:
        try:
            return cat.record(rid)
        except WorkbenchError:
            continue
    return None


# ----------------------------------------------------------------------- charts


@dataclass
class Chart:
    title: str
    svg: str
    caption: str
    png: str = ""  # base64, for the printed (PDF) version


def _chart(title: str, fig, caption: str, png: bool) -> Chart:
    """A chart as inline SVG, plus a PNG when it will also be printed (WeasyPrint lays
    out PNGs much faster than SVGs)."""
    if png:
        svg, data = charts.to_svg_png(fig)
        return Chart(title, svg, caption, data)
    return Chart(title, charts.to_svg(fig), caption)


def _cap(cat: Catalogue, doc: dict, cond: dict, ctx: Context, png: bool = False) -> Chart | None:
    f = _finding(cond, "MIL-F-8785C 3.2.2.1.1")
    m = cond["metrics"]
    if f is None or f["status"] not in ("pass", "fail") or m["n_alpha"]["value"] is None:
        return None
    rec = cat.record("MIL-F-8785C 3.2.2.1.1")
    case = matching_case(rec, ctx)
    if case is None:
        return None
    fig = charts.cap_chart(
        case,
        [(m["n_alpha"]["value"], m["short_period.wn"]["value"], cond["id"])],
        f"Short period, Category {ctx.category}, Class {ctx.aircraft_class}",
    )
    return _chart(
        "Short-period frequency and CAP",
        fig,
        f"MIL-F-8785C 3.2.2.1.1 (Figures 1-3): ω_sp = {_num(m['short_period.wn']['value'])} rad/s, "
        f"n/α = {_num(m['n_alpha']['value'])} g/rad, CAP = {_num(m['cap']['value'])} s⁻² — {_verdict(f)}.",
        png,
    )


def _verdict(f: dict) -> str:
    if f["grading"] == "pass-fail":
        return f["status"]
    return f"Level {_level_text(f['level'])} (required {f['required_level']}), {f['status']}"


def _damping(cat: Catalogue, cond: dict, ctx: Context, png: bool = False) -> Chart | None:
    rows = []
    for rid, metric, label, xmax in (("MIL-F-8785C 3.2.2.1.2", "short_period.zeta", "ζ_sp", 2.2),):
        f = _finding(cond, rid)
        if f is None or f["status"] not in ("pass", "fail"):
            continue
        case = matching_case(cat.record(rid), ctx)
        if case is None:
            continue
        rows.append(
            {"label": label, "case": case, "metric": metric, "value": cond["metrics"][metric]["value"], "x_max": xmax,
             "level": f["level"]}
        )
    if not rows:
        return None
    fig = charts.range_chart(rows, "Short-period damping (Table IV)", "damping ratio ζ_sp  [–]")
    return _chart(
        "Short-period damping", fig, "MIL-F-8785C 3.2.2.1.2, Table IV: Level bands and the condition's ζ_sp.", png
    )


def _times(cat: Catalogue, cond: dict, ctx: Context, png: bool = False) -> Chart | None:
    rows = []
    for rid, metric, label in (
        ("MIL-F-8785C 3.3.1.2", "roll.tau", "roll τ_R"),
        ("MIL-F-8785C 3.3.1.3", "spiral.time_to_double", "spiral T2"),
        ("MIL-F-8785C 3.2.1.2", "phugoid.time_to_double", "phugoid T2"),
    ):
        f = _finding(cond, rid)
        if f is None or f["status"] not in ("pass", "fail"):
            continue
        case = matching_case(cat.record(rid), ctx)
        m = cond["metrics"][metric]
        if case is None or not (m["value"] is not None or m.get("infinite")):
            continue
        value = math.inf if m["value"] is None else m["value"]
        row = {"label": label, "case": case, "metric": metric, "value": value, "x_max": 1000.0}
        if f["grading"] == "levels":
            row["level"] = f["level"]  # the bar under the value: the Level the finding achieves
        rows.append(row)
    if not rows:
        return None
    fig = charts.range_chart(
        rows, "Roll mode and times to double (Tables VII, VIII; 3.2.1.2)", "time  [s]  (log scale)", log=True
    )
    return _chart(
        "Roll-mode time constant and times to double",
        fig,
        "MIL-F-8785C Table VII (τ_R, maximum), Table VIII (spiral time to double, minimum) and 3.2.1.2 "
        "Level 3 (phugoid time to double, minimum); ∞ marks a convergent mode. The bar under each value has the "
        "colour of the Level its finding achieves; elsewhere the Level a value there would earn on that time alone.",
        png,
    )


def _dutch_roll(cat: Catalogue, cond: dict, ctx: Context, png: bool = False) -> Chart | None:
    rid = "MIL-F-8785C 3.3.1.1"
    f = _finding(cond, rid)
    m = cond["metrics"]
    if f is None or f["status"] not in ("pass", "fail"):
        return None
    rec = cat.record(rid)
    case = matching_case(rec, ctx)
    if case is None:
        return None
    wn = m["dutch_roll.wn"]["value"]
    # the aircraft's own frequency is a grid point, so the drawn boundary passes through the
    # limit the finding was judged against
    grid = sorted({*np.linspace(0.05, max(4.0, 1.3 * wn), 120).tolist(), wn})
    curves = {}
    for level in ("1", "2", "3"):
        zmin = limit_curve(rec, case, level, "dutch_roll.zeta", "min", ctx, "dutch_roll.wn", grid)
        wmin = next(
            (c.min for c in case.levels[level] if c.metric == "dutch_roll.wn" and isinstance(c.min, float)), None
        )
        curves[int(level)] = (np.array(grid), np.array([np.nan if z is None else z for z in zmin]), wmin)
    fig = charts.dutch_roll_chart(
        curves,
        (m["dutch_roll.wn"]["value"], m["dutch_roll.zeta"]["value"]),
        m["dutch_roll.phi_beta"]["value"],
        f"Dutch roll, Category {ctx.category}, Class {ctx.aircraft_class}",
    )
    return _chart(
        "Dutch roll",
        fig,
        "MIL-F-8785C 3.3.1.1, Table VI with the ζ_d·ω_nd minimum and the |φ/β| increase at this "
        f"condition's |φ/β|: {_verdict(f)}.",
        png,
    )


def _roll(cat: Catalogue, cond: dict, ctx: Context, png: bool = False) -> Chart | None:
    hist = cond.get("roll_response")
    if not hist:
        return None
    marks = []
    for f in cond["findings"]:
        if f["status"] not in ("pass", "fail") or not str(f["metric"] or "").startswith(
            "roll_performance.time_to_bank_"
        ):
            continue
        for level, conds in f["limits"].items():
            for c in conds:
                if c["metric"].startswith("roll_performance.time_to_bank_") and c.get("max") is not None:
                    bank = float(c["metric"].rsplit("_", 1)[1])
                    marks.append((c["max"], bank, None if level == "pass" else int(level)))
        break
    fig = charts.roll_history_chart(
        hist, sorted(set(marks)), f"Full aileron ({_num(hist['aileron']['value'], 3)} deg), rudder fixed"
    )
    return _chart(
        "Roll performance",
        fig,
        "Bank angle after an abrupt full roll-control input from wings level (linear model"
        + ("; dashed: " + hist["nonlinear"]["source"] if hist.get("nonlinear") else "")
        + "); triangles: the time allowed per Level for the bank change the applicable table requires.",
        png,
    )


def _poles(cond: dict, png: bool = False) -> Chart | None:
    if not cond["modes"]:
        return None
    fig = charts.pole_map(cond["modes"], "Poles of the identified modes")
    return _chart(
        "Pole map",
        fig,
        "Eigenvalues of the longitudinal and lateral-directional models; grey lines of constant damping ratio.",
        png,
    )


def _sas_charts(cond: dict, png: bool = False) -> list[Chart]:
    """Root locus and Bode plot of every loop (the numbers of the results' sas section)."""
    out = []
    for lp in cond.get("sas", []):
        st = lp["study"]
        graded = f" graded by {st['requirement']} on {st['metric']}" if st else ""
        out.append(
            _chart(
                f"Root locus: {lp['name']}",
                charts.root_locus_chart(lp, f"Root locus of the {lp['name']} ({lp['input']} → {lp['surface']})"),
                f"Closed-loop roots as the {lp['name']} gain is swept{graded}; shading: the Level that a "
                f"{lp['mode'].replace('_', ' ')} root at that point would achieve (the record's ζ, ω_n and ζω_n "
                "limits of this condition); green points: gains inside the Level-1 range; × the chosen gain.",
                png,
            )
        )
        out.append(
            _chart(
                f"Bode plot: {lp['name']}",
                charts.bode_chart(lp, f"Loop transfer function of the {lp['name']} at the chosen gain"),
                "L(jω) = −gain·H·actuator·(input/surface), the other loops closed; gain and phase margins marked.",
                png,
            )
        )
        if lp.get("step", {}).get("evaluated") and not lp["step"].get("sampled"):  # sampled: _digital_charts
            out.append(
                _chart(
                    f"Step response: {lp['name']}",
                    charts.step_chart(lp, f"Closed-loop step response of the {lp['name']}"),
                    f"{lp['input']} after a unit step of its reference, injected at the loop's summing point "
                    "(surface = gain·(H·y − y_ref)), the other loops closed (control.step_response); dashed: the "
                    "steady state by the final-value theorem, shaded ±2 %.",
                    png,
                )
            )
    return out


def autopilot_view(cond: dict, png: bool = False, with_charts: bool = True) -> list[dict[str, Any]]:
    """The results' ``autopilot_modes`` section with each study's charts (the outer gain's root
    locus, the outer loop's step response with its limits) for templates/autopilot_modes.html.j2."""
    out = []
    for m in cond.get("autopilot_modes") or []:
        label = m["mode"] + (f" ({m['annunciator']})" if m["annunciator"] else "")
        studies = []
        for st in m["studies"]:
            ch: list[Chart] = []
            if with_charts and st["root_locus"]["evaluated"]:
                ch.append(_chart(
                    f"Outer-gain root locus: {label}, {st['outer']}",
                    charts.outer_locus_chart(st, f"{label}: gain of the {st['outer']}, other loops closed"),
                    f"Closed-loop roots as the gain of the {st['outer']} goes from 0 to 4x its value, every other "
                    "loop of the axis closed at its gain (" + " → ".join(st["chain"]) + "); × black the open-loop "
                    "poles, ○ the zeros, × red the chosen gain's roots.",
                    png,
                ))
            if with_charts and st["step"].get("evaluated"):
                lim = st["step_limits"]
                given = (f"; dash-dot: the loop's step limits (source: {lim['source']}"
                         + (")" if lim["verified"] else "; not verified)")
                         if lim["given"] else "; the loop gives no step limits (no requirement or book value)")
                ch.append(_chart(
                    f"Mode step response: {label}, {st['outer']}",
                    charts.mode_step_chart(st, f"{label}: unit step of the {st['outer']} reference"),
                    f"{st['step']['output']} after a unit step of the outer loop's reference, all loops closed; dashed "
                    f"the steady state (final-value theorem), shaded ±2 %{given}.",
                    png,
                ))
            checks = {r["metric"]: r for r in st["step_limits"].get("checks", [])}
            studies.append({**st, "charts": ch, "checks": checks})
        out.append({**m, "label": label, "studies": studies})
    return out


_AXIS_TITLE = {"pitch": ("pitch", "q/F"), "roll": ("roll", "φ/F"), "yaw": ("Dutch roll", "β/F_r")}
#: the plane criteria and the window of their chart (x range, y range)
_PLANES = {
    "MIL-STD-1797A 4.2.1.2 (bandwidth)": ((0.0, 12.0), (0.0, 0.25), "ω_BW,θ  [rad/s]", "τ_p  [s]"),
    "MIL-STD-1797A 4.2.1.2 (Neal-Smith)": ((-40.0, 100.0), (-12.0, 20.0), "pilot compensation  [deg]",
                                           "closed-loop resonance  [dB]"),
    "MIL-STD-1797A 4.2.1.2 (dropback)": ((-1.0, 1.5), (0.5, 4.5), "DB/q_ss  [s]", "q_pk/q_ss  [–]"),
}


def _fit_charts(cond: dict, png: bool) -> list[Chart]:
    """The equivalent-system fits of the augmented axes: high- and low-order Bode over the
    fitted range, the mismatch."""
    out = []
    for axis, pr in (cond.get("pilot_responses") or {}).items():
        if axis == "missing" or not pr.get("augmented") or pr.get("equivalent_system") is None:
            continue
        fit = pr["equivalent_system"]
        name, tf = _AXIS_TITLE[axis]
        delay = pr["delay"]["value"]
        out.append(_chart(
            f"Pilot's responses, {axis}",
            charts.pilot_bode_chart(pr, f"Responses to the pilot's {pr['input']['name']} [{pr['input']['unit']}]"),
            f"From the pilot's input ({pr['input']['name']}, per {pr['input']['unit']}) through the command path and "
            f"loops; the transport delay ({_num(delay)} s) exact (e^(−jωτ)). " + " ".join(pr["notes"]),
            png,
        ))
        held = [k for k, p in fit["parameters"].items() if p["held"]]
        free = {k: p for k, p in fit["parameters"].items() if not p["held"] and not k.startswith("inv_")}
        values = ", ".join(f"{k} {_num(p['value'])} {p['unit']}" for k, p in free.items())
        muad = fit.get("muad")
        muad_text = ""
        if muad:
            where = "inside" if muad["within"] else "OUTSIDE"
            muad_text = f" The added dynamics are {where} the maximum-unnoticeable envelopes (⚠ unverified)."
        out.append(_chart(
            f"Equivalent system, {name}",
            charts.fit_chart(fit, f"{name.capitalize()} {tf}: high-order system and its equivalent system"),
            f"MIL-STD-1797A Appendix A: LOES fit of {tf} ({fit['form']} form) over {fit['fit_points']} "
            f"frequencies from 0.1 to 10 rad/s, mismatch {_num(fit['mismatch']['value'])}; fitted: {values}"
            + (f"; held at the high-order system's own: {', '.join(held)}" if held else "") + "." + muad_text
            + (" The classical criteria of this axis grade these equivalent parameters." if muad and muad["within"]
               else " The fit does not stand for the high-order system: the classical criteria keep the closed-loop"
               " roots' values."),
            png,
        ))
    return out


def _plane_charts(cat: Catalogue, cond: dict, ctx: Context, png: bool) -> list[Chart]:
    """The criterion planes (bandwidth, Neal-Smith, dropback) of an augmented condition: the
    Level regions as the record grades them, the condition's point."""
    out = []
    for rid, (xr, yr, xl, yl) in _PLANES.items():
        f = _finding(cond, rid)
        if f is None or f["status"] not in ("pass", "fail"):
            continue
        rec = cat.record(rid)
        hint = rec.chart or {}
        x, y = hint.get("x"), hint.get("y")
        if x is None or y is None:
            continue
        xs, ys = np.linspace(*xr, 241), np.linspace(*yr, 201)
        levels = level_map(rec, f["grading"], ctx, x, xs, y, ys)
        point = (cond["metrics"][x]["value"], cond["metrics"][y]["value"])
        out.append(_chart(
            rec.title.split(",")[-1].strip().capitalize() if "," in rec.title else rec.title,
            charts.plane_chart(levels, xs, ys, point, (xl, yl), f"{rid}, Category {ctx.category}"),
            f"{rid}: {xl.split('  ')[0]} {_num(point[0])}, {yl.split('  ')[0]} {_num(point[1])} — {_verdict(f)}. "
            "Regions as the catalogue record grades each point of the plane"
            + (" (⚠ boundaries not verified on the source page)." if not rec.verified else "."),
            png,
        ))
    return out


def _aeroelastic_charts(cond: dict, png: bool) -> list[Chart]:
    """The critical-q̄ chart and the elastic/rigid ratios against q̄ of a flexible airplane."""
    sec = cond.get("aeroelastic")
    if not sec:
        return []
    q = cond["flight_condition"]["qbar"]["value"]
    return [
        _chart(
            "Divergence and control reversal",
            charts.critical_qbar_chart(sec, q, "Critical dynamic pressures and the 25.629 envelope"),
            "Divergence q̄ (the smallest positive q̄ at which [I − q̄AC] is singular) and the q̄ at which each "
            "control's elastic derivative changes sign, against the V_D/M_D envelope and that envelope enlarged by "
            "15 % in equivalent airspeed (14 CFR / CS 25.629(b)(1); limited to Mach 1.0 when M_D < 1).",
            png,
        ),
        _chart(
            "Elastic effectiveness",
            charts.effectiveness_chart(sec, q, "Elastic over rigid against dynamic pressure"),
            "Zero-mass elastic over rigid lift-curve slope and control derivatives of the panel model at the "
            "condition's Mach, from q̄ = 0 (rigid) to short of divergence.",
            png,
        ),
    ]


def _digital_charts(cond: dict, png: bool = False) -> list[Chart]:
    """A sampled loop's step response beside the continuous one, and its w′-plane Bode plot."""
    out = []
    for lp in cond.get("sas", []):
        st = lp.get("step", {})
        if not st.get("sampled"):
            continue
        T = st["sample_period"]["value"]
        if st.get("evaluated"):
            out.append(
                _chart(
                    f"Sampled step response: {lp['name']}",
                    charts.digital_step_chart(lp, f"Step response of the {lp['name']}, sampled and analog"),
                    f"{lp['input']} after a unit step of its reference: the loop sampled every {T:g} s with a "
                    "zero-order hold (markers: the samples t = nT; line: the continuous output between them) and the "
                    "same loop analog (grey); dashed: the sampled loop's steady state (z = 1).",
                    png,
                )
            )
        if lp.get("w_plane_bode", {}).get("evaluated"):
            out.append(
                _chart(
                    f"w′ Bode plot: {lp['name']}",
                    charts.w_plane_bode_chart(lp, f"w′-plane loop transfer function of the {lp['name']}"),
                    "L(jν) with z = (1 + Tw′/2)/(1 − Tw′/2) (Roskam eqn 12.155), the other loops closed; "
                    "ν = (2/T)·tan(ωT/2) is the warped frequency (ν → ∞ as ω → π/T); margins marked.",
                    png,
                )
            )
    return out


def condition_charts(cat: Catalogue, doc: dict, cond: dict, png: bool = False) -> list[Chart]:
    ctx = _context(doc, cond)
    out = [  # in pairs of like height: the print layout puts two to a row
        _cap(cat, doc, cond, ctx, png),
        _dutch_roll(cat, cond, ctx, png),
        _damping(cat, cond, ctx, png),
        _times(cat, cond, ctx, png),
        _roll(cat, cond, ctx, png),
        _poles(cond, png),
        *_sas_charts(cond, png),
        *_digital_charts(cond, png),
        *_aeroelastic_charts(cond, png),
    ]
    if any(isinstance(pr, dict) and pr.get("augmented") for pr in (cond.get("pilot_responses") or {}).values()):
        out += [*_fit_charts(cond, png), *_plane_charts(cat, cond, ctx, png)]
    return [c for c in out if c is not None]


# -------------------------------------------------------------------- view model


#: how a metric's last name reads in a limit ("dutch_roll.zeta" -> "ζ")
_SYMBOL = {
    "zeta": "ζ", "wn": "ω_n", "zeta_wn": "ζω_n", "phi_beta": "|φ/β|", "time_to_double": "T2",
    "tau": "τ", "cap": "CAP", "n_alpha": "n/α", "period": "period",
}


def _metric_symbol(metric: str) -> str:
    tail = metric.split(".")[-1]
    return _SYMBOL.get(tail, tail)


def _bound_text(x: Any, unit: str | None) -> str:
    return quantity_text(x, unit)


def _limit_bits(c: dict, name: str, with_label: bool = False) -> str:
    """One limit as text with its unit; the record's label only when asked for, or when the
    limit is infinite (the label then says what "= ∞" means)."""
    if not with_label and (c.get("min") in ("inf", math.inf, None) and "min" in c
                           or c.get("max") in ("-inf", -math.inf, None) and "max" in c):
        with_label = True
    lo, hi = c.get("min"), c.get("max")
    unit = c.get("unit")
    op_lo, op_hi = (">", "<") if c.get("strict") else ("≥", "≤")
    label = f" ({c['label']})" if c.get("label") and with_label else ""
    inf = ("inf", math.inf)
    if lo in inf or ("min" in c and lo is None):  # min: inf, "no divergence at all"
        return f"{name or 'value'} = ∞{label}".strip()
    if hi in ("-inf", -math.inf) or ("max" in c and hi is None):
        return f"{name or 'value'} = -∞{label}".strip()
    if lo is not None and hi is not None:
        return f"{name} {num_text(lo)} to {_bound_text(hi, unit)}{label}".strip()
    if lo is not None:
        return f"{name} {op_lo} {_bound_text(lo, unit)}{label}".strip()
    if hi is not None:
        return f"{name} {op_hi} {_bound_text(hi, unit)}{label}".strip()
    return ""


def _limits_text(f: dict) -> str:
    """Limits per Level, each with its unit: ``L1: ζ ≥ 0.136, ω_n ≥ 0.4 rad/s; L2: …``."""
    parts = []
    for level, conds in f["limits"].items():
        bits = []
        for c in conds:
            # name the metric when the Level has several, or when it is not the finding's own
            # (MIL-F-8785C 3.2.1.2: Levels 1-2 on the phugoid damping, Level 3 on its T2)
            name = _metric_symbol(c["metric"]) if len(conds) > 1 else ""
            if c["metric"] != f.get("metric") and len(conds) == 1:
                name = c["metric"]
            bits.append(_limit_bits(c, name))
        parts.append(("pass" if level == "pass" else f"L{level}") + ": " + ", ".join(b for b in bits if b))
    return "; ".join(parts)


def _provenance(cat: Catalogue, rid: str) -> dict[str, Any]:
    """Where the limits of a record come from: document, paragraph, table or figure, page,
    and whether the record was checked against that page."""
    try:
        rec = cat.record(rid)
    except WorkbenchError:
        return {"text": "record not in the catalogue", "verified": False, "url": None}
    src = rec.source
    doc = src.document or rid.split(" ")[0]
    paragraph = rid[len(doc) :].strip() if rid.startswith(doc) else rid
    bits = [f"{doc} {paragraph}".strip()]
    if src.amendment:
        bits.append(src.amendment)
    if src.table:
        bits.append(f"table {src.table}")
    if src.figure:
        bits.append(f"figure {src.figure}")
    if src.page is not None:
        bits.append(f"page {src.page}")
    where = [b.replace("page ", "p. ") for b in bits[1:] if b != src.amendment]
    return {
        "text": ", ".join(bits),
        "short": doc.replace("MIL-F-", "").replace("MIL-STD-", ""),
        "where_short": ", ".join(where) or "–",
        "where": ", ".join(b for b in bits[1:]) or "no table, figure or page",
        "verified": rec.verified,
        "url": src.url,
        "note": src.note,
    }


def _shortfall(cond: dict, f: dict) -> list[dict[str, Any]]:
    """Each limit of the required Level a failed finding misses, and by how much, in the
    limit's metric and unit (value minus limit: negative is the shortfall)."""
    out = []
    for c in f.get("conditions") or []:
        if c.get("satisfied", True):
            continue
        m = cond["metrics"].get(c["metric"], {})
        value = f["value"] if c["metric"] == f.get("metric") else m.get("value")
        unit = c.get("unit") or m.get("unit")
        lo, hi = c.get("min"), c.get("max")
        by = None
        if isinstance(value, (int, float)):
            if isinstance(lo, (int, float)) and math.isfinite(lo) and value < lo:
                by = value - lo
            elif isinstance(hi, (int, float)) and math.isfinite(hi) and value > hi:
                by = hi - value
        out.append(
            {
                "metric": c["metric"],
                "value": quantity_text(value, unit) if value is not None else ("∞" if m.get("infinite") else "–"),
                "limit": _limit_bits(c, _metric_symbol(c["metric"])),
                "by": None if by is None else quantity_text(by, unit, 3),
            }
        )
    return out


#: loops the workbench can close and study (sas.py, gain_study.py), by the mode a failed metric is of
_LOOP_FOR = {
    "dutch_roll": ("yaw damper", "r", "rudder"),
    "short_period": ("pitch damper", "q", "elevator"),
    "roll": ("roll damper", "p", "aileron"),
    "spiral": ("roll-attitude loop", "phi", "aileron"),
}


def _remedy(doc: dict, cond: dict, f: dict) -> str:
    """What the workbench knows would fix a failed finding: the Level-1 gains of a loop the
    condition closes (its gain study), else the loop that acts on the mode and how to study it."""
    rids = set(f.get("requirements") or [f["requirement"]])
    for lp in cond.get("sas", []):
        st = lp.get("study")
        if not st or st.get("requirement") not in rids:
            continue
        ranges = st["ranges"].get(str(f["required_level"]), [])
        unit = lp["gain"]["unit"]
        if ranges:
            shown = ", ".join(f"{num_text(a)} to {num_text(b)}" for a, b in ranges)
            return f"{lp['name']}: a gain in {shown} {unit_text(unit)} meets Level {f['required_level']} (gain study)"
        return (
            f"{lp['name']}: no gain in the studied range meets Level {f['required_level']}; "
            "the loop alone does not fix it"
        )
    mode = str(f.get("metric") or "").split(".")[0]
    if mode in _LOOP_FOR and not f["metric"].endswith("phi_beta"):
        name, inp, surf = _LOOP_FOR[mode]
        return (
            f"a {name} ({inp} → {surf}): add it as a sas loop and run `workbench gain {doc['aircraft']} "
            f"-c {cond['id']} --loop '{name}' -r '{f['requirement']}'` for its Level-1 gains"
        )
    return ""


def _limits_key(f: dict) -> tuple:
    return tuple(
        (lv, c["metric"], str(c.get("min")), str(c.get("max")), bool(c.get("strict")))
        for lv, conds in sorted(f["limits"].items())
        for c in conds
    )


def merge_twins(findings: list[dict]) -> list[dict]:
    """Findings of one condition, with those that grade the same metric against the same
    limits with the same outcome under two documents (a MIL-F-8785C paragraph and its
    MIL-STD-1797A twin) merged into one row that names both ids (``requirements``)."""
    out: list[dict] = []
    seen: dict[tuple, dict] = {}
    for f in findings:
        if f["status"] not in ("pass", "fail") or not f.get("metric"):
            out.append({**f, "requirements": [f["requirement"]]})
            continue
        key = (f["metric"], str(f["value"]), f["status"], f.get("level"), f.get("required_level"), _limits_key(f))
        first = seen.get(key)
        if first is not None and f["document"] not in first["documents"]:
            first["requirements"].append(f["requirement"])
            first["documents"].append(f["document"])
            first["titles"].append(f["title"])
            first["verified"] = first["verified"] and f["verified"]
            continue
        row = {**f, "requirements": [f["requirement"]], "documents": [f["document"]], "titles": [f["title"]]}
        seen[key] = row
        out.append(row)
    return out


def _cell(f: dict | None) -> dict[str, str]:
    if f is None:
        return {"cls": "none", "text": "", "status": ""}
    return {**_cell_look(f), "status": f["status"]}


def _cell_look(f: dict) -> dict[str, str]:
    s = f["status"]
    if s == "not-applicable":
        return {"cls": "na", "text": "n/a"}
    if s == "not-evaluated":
        return {"cls": "ne", "text": "n/e"}
    if f["grading"] == "pass-fail":
        return {"cls": "pass" if s == "pass" else "fail", "text": "pass" if s == "pass" else "FAIL"}
    lv = f["level"]
    cls = f"l{lv}" if lv is not None else "l4"
    text = str(lv) if lv is not None else ">3"
    return {"cls": cls + (" failed" if s == "fail" else ""), "text": text + ("✗" if s == "fail" else "")}


def _cause(reason: str | None) -> str:
    """The cause of a not-evaluated finding, without the per-record detail: qualitative
    records are one group; 'metric: needs X' groups by X."""
    if not reason:
        return "no reason given"
    if reason.startswith("qualitative requirement"):
        return "qualitative requirement: no number to check (the record's notes give the rule)"
    causes = []
    for part in reason.split("; "):
        head, sep, tail = part.partition(": ")
        causes.append(tail if sep and (head in DECLARED or head in ("n_L", "altitude", "weight")) else part)
    return "; ".join(dict.fromkeys(causes))


def _groups(findings) -> list[tuple[str, list[str]]]:
    """Not-evaluated findings grouped by cause (in first-seen order)."""
    groups: dict[str, list[str]] = {}
    for f in findings:
        groups.setdefault(_cause(f["reason"]), []).append(f["requirement"] + ("" if f["verified"] else " ⚠"))
    return list(groups.items())


def _severity(f: dict) -> tuple:
    lv = f["level"]
    worst = 4 if lv is None else lv
    return (STATUS_ORDER[f["status"]], -worst, f["margin"] if f["margin"] is not None else 0.0)


@dataclass
class View:
    doc: dict[str, Any]
    date: str
    input_path: str
    conditions: list[dict[str, Any]] = field(default_factory=list)
    requirements: list[dict[str, Any]] = field(default_factory=list)
    matrix: list[dict[str, Any]] = field(default_factory=list)
    collapsed: int = 0  # requirements not evaluated or not applicable at every condition
    counts: dict[str, int] = field(default_factory=dict)
    by_document: list[dict[str, Any]] = field(default_factory=list)
    level_counts: dict[str, int] = field(default_factory=dict)
    worst: list[dict[str, Any]] = field(default_factory=list)
    verdicts: list[dict[str, Any]] = field(default_factory=list)
    deficiencies: list[dict[str, Any]] = field(default_factory=list)
    missing: list[tuple[str, int]] = field(default_factory=list)
    missing_groups: list[tuple[str, list[tuple[str, list[str]]]]] = field(default_factory=list)
    inapplicable: list[tuple[str, str, list[str]]] = field(default_factory=list)
    estimated: bool = False
    unverified: int = 0
    control: dict[str, Any] = field(default_factory=dict)  # document control (title page)
    interpretations: list[tuple[str, str]] = field(default_factory=list)  # once per record, not per condition


def _phase_text(cond: dict) -> str:
    fc = cond["flight_condition"]
    return f"{fc['phase']} ({fc['category']})"


def _verdicts(doc: dict, merged: dict[str, list[dict]]) -> list[dict[str, Any]]:
    """One paragraph per document and required Level: in how many conditions every
    evaluated requirement meets the Level, what fails where, and how much was not graded."""
    out = []
    documents = list(dict.fromkeys(f["document"] for c in doc["conditions"] for f in c["findings"]))
    levels = sorted({c.get("required_level", 1) for c in doc["conditions"]})
    for document in documents:
        for level in levels:
            conds = [c for c in doc["conditions"] if c.get("required_level", 1) == level]
            graded, clean = 0, []
            failing: dict[tuple[str, str], list[str]] = {}
            n_eval = n_ne = n_fail = 0
            for c in conds:
                fs = [f for f in c["findings"] if f["document"] == document]
                ev = [f for f in fs if f["status"] in ("pass", "fail")]
                n_eval += len(ev)
                n_ne += sum(1 for f in fs if f["status"] == "not-evaluated")
                if not ev:
                    continue
                graded += 1
                bad = [f for f in ev if f["status"] == "fail"]
                n_fail += len(bad)
                if not bad:
                    clean.append(c["id"])
                for f in bad:
                    what = f["title"].split(" (")[0]
                    got = "fails" if f["grading"] == "pass-fail" else f"Level {_level_text(f['level'])}"
                    failing.setdefault((what, got), []).append(f"{c['id']} {c['flight_condition']['phase']}")
            if not n_eval and not n_ne:
                continue
            head = f"{document}, Level {level} required in {len(conds)} condition{'s' if len(conds) != 1 else ''}"
            if not graded:
                text = f"nothing graded: all {n_ne} applicable findings lack data (see “Not evaluated”)."
                out.append({"document": document, "level": level, "verdict": "not assessed", "text": text,
                            "head": head})
                continue
            if failing:
                verdict = "does not meet"
            else:  # a requirement not evaluated is not met: "meets" only when everything was graded
                verdict = "meets" if graded == len(conds) and not n_ne else "meets where graded"
            text = (
                f"meets Level {level} in {len(clean)} of {len(conds)} conditions"
                + (f" ({len(conds) - graded} with nothing graded)" if graded < len(conds) else "")
                + "."
            )
            if failing:
                items = sorted(failing.items(), key=lambda kv: -len(kv[1]))
                text += f" Below Level {level}: " + "; ".join(
                    f"{what} ({got}) in "
                    + ", ".join(where)
                    for (what, got), where in items
                ) + "."
            text += (
                f" {n_eval} findings graded ({n_fail} fail), {n_ne} not evaluated for missing data: the verdict "
                "covers only what was graded."
                if n_ne
                else f" {n_eval} findings graded ({n_fail} fail)."
            )
            out.append({"document": document, "level": level, "verdict": verdict, "text": text, "head": head})
    return out


def build_view(
    doc: dict[str, Any],
    cat: Catalogue,
    input_path: str = "",
    with_charts: bool = True,
    png: bool = False,
    inputs: dict[str, list[dict[str, Any]]] | None = None,
    control: dict[str, Any] | None = None,
) -> View:
    """The report's view model. ``inputs``: the input-data appendix per condition id
    (:func:`workbench.report.inputs.input_tables`); ``control``: the document-control
    block of the title page."""
    blank = dict.fromkeys(("number", "revision", "date", "prepared", "checked", "approved"))
    v = View(doc=doc, date=report_date(), input_path=input_path, control={**blank, "history": [], **(control or {})})
    req_order: dict[str, dict[str, Any]] = {}
    for cond in doc["conditions"]:
        for f in cond["findings"]:
            req_order.setdefault(
                f["requirement"],
                {"id": f["requirement"], "title": f["title"], "document": f["document"], "verified": f["verified"],
                 "source": _provenance(cat, f["requirement"])},
            )
    v.requirements = list(req_order.values())
    all_findings = [(c, f) for c in doc["conditions"] for f in c["findings"]]
    for _c, f in all_findings:
        v.counts[f["status"]] = v.counts.get(f["status"], 0) + 1
        if f["status"] in ("pass", "fail") and f["grading"] == "levels":
            key = _level_text(f["level"])
            v.level_counts[key] = v.level_counts.get(key, 0) + 1
    docs: dict[str, dict[str, int]] = {}
    for _c, f in all_findings:
        d = docs.setdefault(f["document"], {})
        d[f["status"]] = d.get(f["status"], 0) + 1
    v.by_document = [{"document": k, **vals} for k, vals in docs.items()]
    merged = {c["id"]: merge_twins(c["findings"]) for c in doc["conditions"]}
    by_id = {c["id"]: c for c in doc["conditions"]}
    ranked = sorted(
        ((by_id[cid], f) for cid, fs in merged.items() for f in fs if f["status"] == "fail"),
        key=lambda cf: _severity(cf[1]),
    )
    for c, f in ranked:
        row = {
            "condition": c["id"],
            "phase": _phase_text(c),
            **f,
            "limits_text": _limits_text(f),
            "source": _provenance(cat, f["requirement"]),
        }
        if len(v.worst) < 10:
            v.worst.append(row)
        v.deficiencies.append({**row, "shortfall": _shortfall(c, f), "remedy": _remedy(doc, c, f)})
    v.deficiencies.sort(key=lambda r: (r["requirement"], list(by_id).index(r["condition"])))
    v.verdicts = _verdicts(doc, merged)
    reasons: dict[str, int] = {}
    for _c, f in all_findings:
        if f["status"] == "not-evaluated":
            key = _cause(f.get("reason"))
            reasons[key] = reasons.get(key, 0) + 1
    v.missing = sorted(reasons.items(), key=lambda kv: (-kv[1], kv[0]))
    groups: dict[str, dict[str, list[str]]] = {}
    na: dict[str, tuple[str, list[str]]] = {}
    for c, f in all_findings:
        rid = f["requirement"] + ("" if f["verified"] else " ⚠")
        if f["status"] == "not-evaluated":
            groups.setdefault(_cause(f.get("reason")), {}).setdefault(rid, []).append(c["id"])
        elif f["status"] == "not-applicable":
            na.setdefault(rid, (f["reason"] or "", []))[1].append(c["id"])
    v.missing_groups = [
        (cause, list(reqs.items()))
        for cause, reqs in sorted(groups.items(), key=lambda kv: -sum(len(x) for x in kv[1].values()))
    ]
    v.inapplicable = [(rid, reason, conds) for rid, (reason, conds) in na.items()]
    interp: dict[str, str] = {}
    for _c, f in all_findings:
        if f.get("interpretation") and f["status"] in ("pass", "fail"):
            interp.setdefault(f["requirement"], f["interpretation"])
    v.interpretations = list(interp.items())
    v.estimated = any(c["estimated_inputs"] for c in doc["conditions"])
    v.unverified = sum(1 for r in v.requirements if not r["verified"])
    for req in v.requirements:
        cells = [_cell(_finding(c, req["id"])) for c in doc["conditions"]]
        if not any(x["status"] in ("pass", "fail") for x in cells):
            v.collapsed += 1  # listed, with the reason, under "Not evaluated" / "Not applicable"
            continue
        v.matrix.append({**req, "cells": cells})
    for cond in doc["conditions"]:
        findings = sorted(
            merged[cond["id"]], key=lambda f: (STATUS_ORDER[f["status"]], f["document"], f["requirement"])
        )
        cond_charts = condition_charts(cat, doc, cond, png) if with_charts else []
        v.conditions.append(
            {
                **cond,
                "phase_text": _phase_text(cond),
                "fc_rows": [
                    (k.replace("_", " "), q["value"], q["unit"])
                    for k, q in cond["flight_condition"].items()
                    if isinstance(q, dict)
                ],
                "mode_rows": [(name.replace("_", " "), m) for name, m in cond["modes"].items()],
                "findings_view": [
                    {**f, "limits_text": _limits_text(f), "cell": _cell(f),
                     "sources": [_provenance(cat, r) for r in f["requirements"]]}
                    for f in findings
                ],
                "unevaluated_groups": _groups(f for f in findings if f["status"] == "not-evaluated"),
                "charts": cond_charts,
                "chart_rows": _chart_rows(cond_charts),
                "roll_cross_check": (cond.get("roll_response") or {}).get("nonlinear"),
                "side_by_side": _side_by_side(cond),
                "engine_out_view": engine_out_view(cond),
                "pilot_view": pilot_view(cond, png, with_charts),
                "autopilot_view": autopilot_view(cond, png, with_charts),  # templates/autopilot_modes.html.j2
                "inputs": (inputs or {}).get(cond["id"], []),
            }
        )
    return v


def engine_out_view(cond: dict) -> dict | None:
    """The engine-out table of a condition (templates/engine_out.html.j2), from the results
    JSON's engine-out summary: speeds with the limiting control, trims at 0 and bank_max,
    surface fractions of travel, pedal forces; a value that is missing carries its reason."""
    eo = cond.get("engine_out")
    if not eo or "trims" not in eo:
        return None

    def cell(q: dict) -> dict:
        return {"value": q.get("value"), "unit": q.get("unit"), "reason": q.get("reason")}

    trims = [
        {"bank": t["bank"]["value"], **{k: cell(t[k]) for k in ("beta", "delta_r", "delta_a")},
         "rudder_fraction": t["rudder_fraction"]["value"], "aileron_fraction": t["aileron_fraction"]["value"],
         "pedal_force": cell(t["pedal_force"]) if "pedal_force" in t else None}
        for t in eo["trims"]
    ]
    return {
        "critical_engine": eo["critical_engine"],
        "second_critical_engine": eo.get("second_critical_engine"),
        "drag_yaw_factor": eo["drag_yaw_factor"],
        "rudder_travel": eo["rudder_travel"]["value"],
        "aileron_travel": eo["aileron_travel"]["value"],
        "speeds": [{**cell(r), "label": r["label"], "metric": r["metric"]} for r in eo["speeds"]],
        "trims": trims,
        "assumption": eo["assumption"],
    }


#: the short one-line range charts: two stack in one cell beside a tall chart
_SHORT_CHARTS = ("Short-period damping", "Roll-mode time constant and times to double")


def _chart_rows(charts_: list[Chart]) -> list[list[list[Chart]]]:
    """Charts laid out two cells to a row; the short range charts stacked in one cell, so
    that no row holds a short chart beside a tall one with half a row left empty."""
    tall = [[c] for c in charts_ if c.title not in _SHORT_CHARTS]
    short = [c for c in charts_ if c.title in _SHORT_CHARTS]
    cells = tall[:]
    if short:
        cells.insert(min(3, len(cells)), short)
    return [cells[k : k + 2] for k in range(0, len(cells), 2)]


def _side_by_side(cond: dict) -> list[dict]:
    """Bare and augmented findings of an augmented condition, graded in either."""
    if "bare_findings" not in cond:
        return []
    bare = {f["requirement"]: f for f in cond["bare_findings"]}
    rows = []
    for f in cond["findings"]:
        b = bare.get(f["requirement"])
        if b is None or (f["status"] not in ("pass", "fail") and b["status"] not in ("pass", "fail")):
            continue
        rows.append({"requirement": f["requirement"], "metric": f["metric"], "unit": f["unit"], "bare": b,
                     "bare_cell": _cell(b), "aug": f, "aug_cell": _cell(f)})
    return rows


# ------------------------------------------------------------------- rendering


def render_html(view: View, template: str = "report.html.j2", print_mode: bool = False) -> str:
    """The report as one self-contained HTML file (charts inline SVG); ``print_mode`` gives
    the same document with the charts as PNG, which WeasyPrint lays out much faster."""
    css = (data_dir("templates") / "report.css").read_text()
    return (
        _env()
        .get_template(template)
        .render(v=view, css=css, version=__version__, declared=DECLARED, print_mode=print_mode)
    )


def render_pdf(html: str, path: Path) -> None:
    try:
        import weasyprint
    except (ImportError, OSError) as exc:
        raise PdfUnavailableError(
            "PDF not written: WeasyPrint cannot load its system libraries "
            f"({exc.__class__.__name__}: {str(exc).splitlines()[0][:120]}). Install Pango, e.g. "
            "`apt-get install libpango-1.0-0 libpangoft2-1.0-0` (Debian/Ubuntu) or `brew install pango`; "
            "the HTML report was written."
        ) from None
    write_atomic(path, weasyprint.HTML(string=html, base_url=str(path.parent)).write_pdf())


@dataclass
class ReportFiles:
    aircraft: str
    html: Path | None
    pdf: Path | None
    handout: Path | None
    summary: dict[str, Any]
    pdf_error: str | None = None


def write_report(
    doc: dict,
    cat: Catalogue,
    out: Path,
    formats: tuple[str, ...],
    handout: bool,
    input_path: str = "",
    aircraft: Any = None,
    control: dict[str, Any] | None = None,
) -> ReportFiles:
    """Write the HTML/PDF report (and handout) of one results document. ``aircraft``: the
    validated input, for the input-data appendix; ``control``: the title page's document
    control (number, revision, prepared/checked/approved, revision history)."""
    out.mkdir(parents=True, exist_ok=True)
    inputs = None
    if aircraft is not None:
        from workbench.report.inputs import input_tables

        inputs = input_tables(aircraft)
    view = build_view(doc, cat, input_path, png="pdf" in formats or handout, inputs=inputs, control=control)
    stem = doc["aircraft"]
    html = render_html(view)
    files = ReportFiles(stem, None, None, None, summary_line(view))
    if "html" in formats:
        files.html = out / f"{stem}.html"
        write_atomic(files.html, html)
    try:
        if "pdf" in formats:
            files.pdf = out / f"{stem}.pdf"
            render_pdf(render_html(view, print_mode=True), files.pdf)
        if handout:
            files.handout = out / f"{stem}-handout.pdf"
            render_pdf(render_handout(view), files.handout)
    except PdfUnavailableError as exc:
        files.pdf = files.handout = None
        files.pdf_error = str(exc)
    return files


def render_handout(view: View) -> str:
    """The two-page design-review handout (HTML for WeasyPrint) of a built report view."""
    css = (data_dir("templates") / "report.css").read_text()
    return (
        _env()
        .get_template("handout.html.j2")
        .render(v=view, css=css, version=__version__, worst=view.worst[:5], worst_charts=_worst_charts(view),
                print_mode=True)
    )


def _worst_charts(view: View) -> list[Chart]:
    """The chart that shows each of the five worst findings, once each."""
    want = {
        "MIL-F-8785C 3.2.2.1.1": "Short-period frequency and CAP",
        "MIL-F-8785C 3.2.2.1.2": "Short-period damping",
        "MIL-F-8785C 3.3.1.1": "Dutch roll",
        "MIL-F-8785C 3.3.1.2": "Roll-mode time constant and times to double",
        "MIL-F-8785C 3.3.1.3": "Roll-mode time constant and times to double",
        "MIL-F-8785C 3.2.1.2": "Roll-mode time constant and times to double",
    }
    out: list[Chart] = []
    seen: set[str] = set()
    # one chart per kind (the Dutch-roll chart once, not once per failing condition), of
    # the worst condition that fails it, taken in order of severity
    for f in view.worst:
        title = want.get(f["requirement"]) or next((want[r] for r in f.get("requirements", []) if r in want), None)
        if title is None or title in seen:
            continue
        cond = next(c for c in view.conditions if c["id"] == f["condition"])
        chart = next((ch for ch in cond["charts"] if ch.title == title), None)
        if chart is not None:
            seen.add(title)
            out.append(Chart(f"{f['condition']}: {title}", chart.svg, chart.caption, chart.png))
    return out[:3]


def summary_line(view: View) -> dict[str, Any]:
    c = view.counts
    worst = view.worst[0] if view.worst else None
    ne = c.get("not-evaluated", 0)
    if worst is not None:
        ids = " = ".join(worst.get("requirements") or [worst["requirement"]])
        text = f"{worst['condition']} {ids}: {_verdict(worst)}"
    else:  # "none" would read as "all good" while most findings may not be graded at all
        text = "none failed" + (f"; {ne} not evaluated" if ne else "")
    return {
        "pass": c.get("pass", 0),
        "fail": c.get("fail", 0),
        "not-evaluated": ne,
        "not-applicable": c.get("not-applicable", 0),
        "worst": text,
        "verdicts": [f"{d['head']}: {d['verdict']}" for d in view.verdicts],
    }


def write_index(entries: list[tuple[dict, ReportFiles]], out: Path) -> Path:
    text = (
        _env()
        .get_template("index.html.j2")
        .render(
            entries=entries,
            css=(data_dir("templates") / "report.css").read_text(),
            version=__version__,
            date=report_date(),
        )
    )
    path = out / "index.html"
    write_atomic(path, text)
    return path
