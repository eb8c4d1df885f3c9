"""Charts of the compliance report (matplotlib figures, embedded as inline SVG).

Every chart draws requirement boundaries from the catalogue record that was evaluated (the
same numbers, or the same formulas evaluated over the chart's axis) and the aircraft's
values from the results document; nothing here recomputes a metric. Level regions use
one colour per Level across the whole report (:data:`LEVEL_COLOURS`). Each boundary line
carries a ``gid`` naming what it is, so tests can read the plotted numbers back.
"""

from __future__ import annotations

import io
import math
from typing import Any

import matplotlib

matplotlib.use("Agg")
import matplotlib.pyplot as plt  # noqa: E402
import numpy as np  # noqa: E402
from matplotlib.figure import Figure  # noqa: E402
from matplotlib.patches import Patch  # noqa: E402
from matplotlib.ticker import FixedLocator, FuncFormatter, NullLocator  # noqa: E402
from matplotlib.transforms import Bbox, offset_copy  # noqa: E402

from workbench.catalogue.records import Case  # noqa: E402

__all__ = [
    "LEVEL_COLOURS",
    "to_svg",
    "to_svg_png",
    "cap_chart",
    "range_chart",
    "dutch_roll_chart",
    "roll_history_chart",
    "pole_map",
    "root_locus_chart",
    "bode_chart",
    "step_chart",
    "outer_locus_chart",
    "mode_step_chart",
    "plane_chart",
    "fit_chart",
    "pilot_bode_chart",
    "critical_qbar_chart",
    "effectiveness_chart",
    "digital_step_chart",
    "w_plane_bode_chart",
]

LEVEL_COLOURS = {1: "#cfe8cf", 2: "#fff3b0", 3: "#ffd8a8", None: "#f4c7c3"}
LEVEL_NAMES = {1: "Level 1", 2: "Level 2", 3: "Level 3", None: "worse than Level 3"}
POINT: dict[str, Any] = {"color": "#1f3a93", "marker": "o", "markersize": 7, "markeredgecolor": "white", "zorder": 5}

plt.rcParams.update(
    {
        "svg.fonttype": "none",
        "font.size": 9,
        "axes.titlesize": 10,
        "axes.labelsize": 9,
        "legend.fontsize": 8,
        "figure.dpi": 100,
        "svg.hashsalt": "workbench",  # deterministic ids
        "text.parse_math": False,  # labels carry user text (loop names, condition ids): a `$` is a dollar
    }
)


def to_svg(fig: Figure) -> str:
    """The figure as inline SVG text; the figure is closed."""
    svg = _svg(fig, _tight(fig))
    plt.close(fig)
    return svg


def to_svg_png(fig: Figure) -> tuple[str, str]:
    """The figure as inline SVG text and as a base64 PNG (for print); the figure is closed."""
    import base64

    box = _tight(fig)
    svg = _svg(fig, box)
    raw = io.BytesIO()
    fig.savefig(raw, format="png", dpi=110, bbox_inches=box)
    plt.close(fig)
    return svg, base64.b64encode(raw.getvalue()).decode("ascii")


def _tight(fig: Figure) -> Bbox:
    """The figure's tight bounding box [in], measured once for every format it is saved in
    (``bbox_inches="tight"`` would draw the figure an extra time per format)."""
    return fig.get_tightbbox(fig.canvas.get_renderer()).padded(0.1)  # type: ignore[attr-defined]


def _svg(fig: Figure, box: Bbox) -> str:
    buf = io.StringIO()
    fig.savefig(buf, format="svg", bbox_inches=box, metadata={"Date": None})
    text = buf.getvalue()
    return text[text.index("<svg") :]


def _decades(values: list[float]) -> list[float]:
    """The powers of ten spanning positive ``values`` (plain tick labels for a log axis)."""
    lo, hi = math.floor(math.log10(min(values))), math.ceil(math.log10(max(values)))
    return [10.0**k for k in range(lo, hi + 1)]


def _plain_log(axis, ticks: list[float]) -> None:
    """Log axis with a few plain-number ticks (mathtext tick labels are slow to lay out)."""
    axis.set_major_locator(FixedLocator(ticks))
    axis.set_minor_locator(NullLocator())
    axis.set_major_formatter(FuncFormatter(lambda x, _pos: f"{x:g}"))


def _legend_levels(ax, levels=(1, 2, 3, None), below: bool = False, loc: str = "best") -> None:
    handles = [Patch(facecolor=LEVEL_COLOURS[lv], edgecolor="#999", label=LEVEL_NAMES[lv]) for lv in levels]
    handles += ax.get_legend_handles_labels()[0]
    if below:
        # anchored a fixed distance in points below the axes, clear of the tick labels and
        # the axis label whatever the figure's height
        anchor = offset_copy(ax.transAxes, fig=ax.figure, y=-34, units="points")
        ax.legend(
            handles=handles,
            loc="upper center",
            bbox_to_anchor=(0.5, 0.0),
            bbox_transform=anchor,
            ncol=min(len(handles), 5),
            framealpha=0.9,
            fontsize=7,
        )
    else:
        ax.legend(handles=handles, loc=loc, framealpha=0.9)


def _bounds(case: Case, level: str, metric: str) -> tuple[float | None, float | None]:
    lo = hi = None
    for c in case.levels.get(level, []):
        if c.metric != metric:
            continue
        if isinstance(c.min, float):
            lo = c.min if lo is None else max(lo, c.min)
        if isinstance(c.max, float):
            hi = c.max if hi is None else min(hi, c.max)
    return lo, hi


# --------------------------------------------------------------------------- CAP


def cap_chart(case: Case, points: list[tuple[float, float, str]], title: str) -> Figure:
    """omega_sp against n/alpha (log-log) with the CAP lines and floors of ``case`` per Level.

    ``points``: (n_alpha [g/rad], omega_sp [rad/s], label).
    """
    fig, ax = plt.subplots(figsize=(5.6, 4.2))
    na = np.logspace(0, 2, 60)  # 1 .. 100 g/rad (boundaries are straight in log-log)
    y_lo, y_hi = 0.1, 100.0
    # shade from the outside in: worse than Level 3, then 3, 2, 1
    ax.fill_between(na, y_lo, y_hi, color=LEVEL_COLOURS[None], lw=0)
    labelled: set[float] = set()
    for level in ("3", "2", "1"):
        cmin, cmax = _bounds(case, level, "cap")
        wmin, _ = _bounds(case, level, "short_period.wn")
        nmin, _ = _bounds(case, level, "n_alpha")
        lower = np.sqrt((cmin or 0.0) * na)
        if wmin is not None:
            lower = np.maximum(lower, wmin)
        upper = np.sqrt(cmax * na) if cmax is not None else np.full_like(na, y_hi)
        mask = na >= (nmin or 0.0)
        ax.fill_between(
            na, np.maximum(lower, y_lo), upper, where=mask & (upper > lower), color=LEVEL_COLOURS[int(level)], lw=0
        )
        style: dict[str, Any] = {"color": "#555", "lw": 0.9}
        for value, ls, kind in ((cmin, "--", "min"), (cmax, "-", "max")):
            if not value:
                continue
            ax.plot(na, np.sqrt(value * na), ls=ls, gid=f"L{level}-cap-{kind}={value:g}", **style)
            if value not in labelled:
                labelled.add(value)
                # inside the axes, where the line leaves them (right edge, or the top):
                # a label past the edge is cut off in the saved figure
                x_end = min(100.0, 0.8 * y_hi**2 / value)
                ax.annotate(
                    f"{value:g}", (x_end, math.sqrt(value * x_end)), fontsize=7, ha="right", va="bottom",
                    xytext=(-2, 2), textcoords="offset points", gid=f"cap-label={value:g}",
                )
        if wmin is not None:
            ax.plot([max(nmin or 1.0, 1.0), 100], [wmin, wmin], ls=":", gid=f"L{level}-wsp-min={wmin:g}", **style)
        if nmin is not None:
            ax.plot(
                [nmin, nmin],
                [max(wmin or y_lo, y_lo), math.sqrt((cmax or 1e9) * nmin)],
                ls=":",
                gid=f"L{level}-nalpha-min={nmin:g}",
                **style,
            )
    for n_alpha, wsp, label in points:
        ax.plot([n_alpha], [wsp], ls="none", label=label, **POINT)
    ax.set_xscale("log")
    ax.set_yscale("log")
    ax.set_xlim(1, 100)
    ax.set_ylim(0.1, 100)
    _plain_log(ax.xaxis, [1, 2, 5, 10, 20, 50, 100])
    _plain_log(ax.yaxis, [0.1, 0.2, 0.5, 1, 2, 5, 10, 20, 50, 100])
    ax.set_xlabel("n/α  [g/rad]")
    ax.set_ylabel("ω_sp  [rad/s]")
    ax.set_title(title)
    ax.grid(True, which="major", color="#ddd", lw=0.5)
    ax.text(1.05, 70, "lines: CAP = ω_sp²/(n/α)  [s⁻²]", fontsize=7, color="#444", gid="cap-note")
    _legend_levels(ax, below=True)  # the upper left holds the CAP note, the lines run to the upper right
    return fig


# --------------------------------------------------------------------- 1-D ranges


def _segments(case: Case, metric: str, x_min: float, x_max: float, log: bool) -> list[tuple[float, float, int | None]]:
    """The axis cut at every finite limit on ``metric``; each piece with the best Level
    whose limits on this metric it meets (None: none). A Level that puts no limit on the
    metric (MIL-F-8785C 3.2.1.2 grades Levels 1-2 on the phugoid damping, only Level 3 on
    its time to double) does not colour the axis: the time alone cannot earn it."""
    limits: dict[int, tuple[float | None, float | None]] = {}
    for name in ("1", "2", "3"):
        if name in case.levels and any(c.metric == metric for c in case.levels[name]):
            limits[int(name)] = _bounds(case, name, metric)
    cuts = sorted({x for lo_hi in limits.values() for x in lo_hi if x is not None and x_min < x < x_max})
    edges = [x_min, *cuts, x_max]

    def meets(lv: int, x: float) -> bool:
        lo, hi = limits[lv]
        return (lo is None or x >= lo) and (hi is None or x <= hi)

    out: list[tuple[float, float, int | None]] = []
    for a, b in zip(edges[:-1], edges[1:]):
        mid = math.sqrt(a * b) if log else 0.5 * (a + b)
        out.append((a, b, next((lv for lv in sorted(limits) if meets(lv, mid)), None)))
    return out


def range_chart(
    rows: list[dict[str, Any]],
    title: str,
    xlabel: str,
    log: bool = False,
) -> Figure:
    """Horizontal Level bands per row: ``{"label", "case", "metric", "value", "x_max"}``.

    Bands come from the case's numeric limits per Level (min/max on the row's metric).
    """
    fig, ax = plt.subplots(figsize=(5.6, 1.1 + 0.5 * len(rows)))
    for i, row in enumerate(rows):
        case: Case = row["case"]
        metric = row["metric"]
        x_max = row["x_max"]
        x_min = 1e-3 if log else 0.0
        value = row["value"]
        at = x_max if value is None or (isinstance(value, float) and math.isinf(value)) else min(value, x_max)
        for a, b, seg_level in _segments(case, metric, x_min, x_max, log):
            mine = a <= at <= b
            if mine and "level" in row:  # the finding's own Level: the metric may share it with others
                seg_level = row["level"]
            ax.barh(i, b - a, left=a, height=0.6, color=LEVEL_COLOURS[seg_level], lw=0,
                    gid=f"{row['label']}-band-{'value' if mine else 'other'}-L{seg_level}-{a:g}-{b:g}")
        for level in ("3", "2", "1"):
            lo, hi = _bounds(case, level, metric) if level in case.levels else (None, None)
            for v, kind in ((lo, "min"), (hi, "max")):
                if v is not None and not math.isinf(v) and v <= x_max:
                    ax.plot(
                        [v, v], [i - 0.3, i + 0.3], color="#555", lw=0.9, gid=f"{row['label']}-L{level}-{kind}={v:g}"
                    )
        if value is None or (isinstance(value, float) and math.isinf(value)):
            ax.annotate("∞ →", (x_max, i), ha="right", va="center", fontsize=8, color=POINT["color"])
        else:
            ax.plot([min(value, x_max)], [i], ls="none", **POINT)
            ax.annotate(f" {value:.3g}", (min(value, x_max), i), va="bottom", fontsize=7, color=POINT["color"])
    ax.set_yticks(range(len(rows)), [r["label"] for r in rows])
    ax.set_ylim(-0.6, len(rows) - 0.4)
    if log:
        ax.set_xscale("log")
        _plain_log(ax.xaxis, [0.01, 0.1, 1, 10, 100, 1000])
    ax.set_xlabel(xlabel)
    ax.set_title(title)
    ax.grid(True, axis="x", color="#ddd", lw=0.5)
    _legend_levels(ax, below=True)
    return fig


# ----------------------------------------------------------------- Dutch roll plane


def dutch_roll_chart(
    curves: dict[int, tuple[np.ndarray, np.ndarray, float | None]],
    point: tuple[float, float],
    phi_beta: float | None,
    title: str,
) -> Figure:
    """zeta_d against omega_nd with the Level regions: per Level, the minimum zeta_d as a
    function of omega_nd (``curves[level] = (wn, zeta_min(wn), wn_min)``), as the record's
    formulas give it at the aircraft's |phi/beta|."""
    fig, ax = plt.subplots(figsize=(5.6, 4.2))
    top = 1.0
    wn_all = next(iter(curves.values()))[0] if curves else np.linspace(0.05, 4, 100)
    ax.fill_between(wn_all, -0.1, top, color=LEVEL_COLOURS[None], lw=0)
    for level in (3, 2, 1):
        if level not in curves:
            continue
        wn, zmin, wmin = curves[level]
        mask = wn >= (wmin or 0.0)
        ax.fill_between(wn, np.clip(zmin, -0.1, top), top, where=mask, color=LEVEL_COLOURS[level], lw=0)
        ax.plot(wn[mask], np.clip(zmin[mask], -0.1, top), color="#555", lw=0.9, gid=f"L{level}-zeta-min")
        if wmin is not None:
            ax.axvline(wmin, color="#555", lw=0.9, ls=":", gid=f"L{level}-wn-min={wmin:g}")
    ax.plot([point[0]], [point[1]], ls="none", label="this condition", **POINT)
    ax.set_xlim(wn_all[0], wn_all[-1])
    ax.set_ylim(-0.1, top)
    ax.set_xlabel("ω_nd  [rad/s]")
    ax.set_ylabel("ζ_d")
    ax.set_title(title)
    if phi_beta is not None:
        ax.text(0.45, 0.93, f"boundaries at |φ/β| = {phi_beta:.3g}", fontsize=7, color="#444", transform=ax.transAxes)
    ax.grid(True, color="#ddd", lw=0.5)
    _legend_levels(ax)
    return fig


# ----------------------------------------------------------------- roll response


def roll_history_chart(history: dict[str, Any], marks: list[tuple[float, float, int | None]], title: str) -> Figure:
    """Bank angle after full aileron, with the required (time, bank) per Level marked."""
    fig, ax = plt.subplots(figsize=(5.6, 3.4))
    t = history["t"]["value"]
    phi = [abs(x) for x in history["phi"]["value"]]
    ax.plot(t, phi, color=POINT["color"], lw=1.6, label="|φ| (linear model)")
    nl = history.get("nonlinear")
    if nl:
        ax.plot(
            nl["t"]["value"], [abs(x) for x in nl["phi"]["value"]], color="#333", lw=1.2, ls="--",
            label="|φ| (nonlinear simulation)", gid="nonlinear",
        )
    for k, (time, bank, level) in enumerate(marks):
        ax.plot(
            [time],
            [bank],
            marker="v",
            ls="none",
            color="#555",
            markerfacecolor=LEVEL_COLOURS[level],
            markersize=9,
            gid=f"L{level}-t={time:g}-phi={bank:g}",
        )
        ax.annotate(
            # staggered: the Levels' marks often sit at one bank angle, close in time
            f"L{level}: {bank:g}° in {time:g} s", (time, bank), xytext=(4, 4 + 11 * k), textcoords="offset points",
            fontsize=7,
        )
    ax.set_xlabel("time  [s]")
    ax.set_ylabel("bank angle change  [deg]")
    ax.set_title(title)
    t_end = max([t[-1] if not marks else min(t[-1], 1.3 * max(m[0] for m in marks))] + [1.0])
    ax.set_xlim(0, t_end)
    shown = [p for ti, p in zip(t, phi) if ti <= t_end]
    ax.set_ylim(0, max(max(shown), max((b for _, b, _ in marks), default=0)) * 1.15 or 1)
    ax.grid(True, color="#ddd", lw=0.5)
    ax.legend(loc="lower right")
    return fig


# ------------------------------------------------------------------------ poles


def pole_map(modes: dict[str, dict[str, Any]], title: str) -> Figure:
    """s-plane poles of the identified modes, with lines of constant damping."""
    fig, ax = plt.subplots(figsize=(5.6, 3.8))
    pts = [(e[0], e[1], name) for name, m in modes.items() for e in m["eigenvalues"]]
    xs = [p[0] for p in pts] or [0.0]
    ys = [abs(p[1]) for p in pts] or [1.0]
    r = max(max(abs(x) for x in xs), max(ys), 0.5) * 1.15
    for z in (0.1, 0.2, 0.35, 0.5, 0.7):
        th = math.acos(z)
        ax.plot([0, -r * z], [0, r * math.sin(th)], color="#ccc", lw=0.7)
        ax.plot([0, -r * z], [0, -r * math.sin(th)], color="#ccc", lw=0.7)
        # at 85 % of the radius: a label at the rim runs past the top of the axes
        ax.annotate(f"ζ={z:g}", (-0.85 * r * z, 0.85 * r * math.sin(th)), fontsize=6, color="#888", ha="right")
    markers = {"short_period": "o", "phugoid": "s", "dutch_roll": "D", "roll": ">", "spiral": "<", "roll_spiral": "h"}
    for name in modes:
        xy = [(p[0], p[1]) for p in pts if p[2] == name]
        ax.plot(
            [p[0] for p in xy],
            [p[1] for p in xy],
            ls="none",
            marker=markers.get(name, "x"),
            label=name.replace("_", " "),
            markersize=6,
        )
    ax.axvline(0, color="#999", lw=0.8)
    ax.axhline(0, color="#999", lw=0.8)
    ax.set_xlabel("real part  [1/s]")
    ax.set_ylabel("imaginary part  [rad/s]")
    ax.set_title(title)
    ax.set_xlim(-r, max(0.1 * r, max(xs) * 1.2))
    ax.set_ylim(-r, r)
    ax.legend(loc="upper left", fontsize=7)
    ax.grid(True, color="#eee", lw=0.5)
    return fig


# ------------------------------------------------------------- augmentation loops


def _mode_level_grid(limits: dict[str, list[dict[str, Any]]], mode: str, X: np.ndarray, Y: np.ndarray) -> np.ndarray:
    """Achieved Level (1, 2, 3; 4 worse) of a root at X + jY against the mode's zeta, wn and
    zeta*wn limits of each Level (other conditions of the record are not s-plane ones)."""
    wn = np.hypot(X, Y)
    with np.errstate(all="ignore"):
        values = {f"{mode}.zeta": -X / wn, f"{mode}.wn": wn, f"{mode}.zeta_wn": -X}
    out = np.full(X.shape, 4.0)
    for level in ("3", "2", "1"):
        ok = np.ones(X.shape, dtype=bool)
        for c in limits.get(level, []):
            v = values.get(c["metric"])
            if v is None:
                continue
            if c.get("min") is not None:
                ok &= v >= c["min"]
            if c.get("max") is not None:
                ok &= v <= c["max"]
        out[ok] = float(level)
    return out


def root_locus_chart(loop: dict[str, Any], title: str) -> Figure:
    """Closed-loop roots along the gain sweep, the asymptotes, the chosen gain's roots, the
    gains that reach Level 1 highlighted, and the graded mode's Level regions shaded."""
    fig, ax = plt.subplots(figsize=(5.6, 4.6))
    study = loop["study"] or {}
    gains = study.get("gain", {}).get("value", [])
    poles = study.get("poles", {}).get("value", [])
    nominal = loop["nominal_poles"]["value"]
    pts = [p for row in poles for p in row] + nominal
    xs = [p[0] for p in pts] or [-1.0]
    focus = [p for p in nominal if abs(p[0]) < 3 * max(1.0, max(abs(q[1]) for q in nominal))]
    r = 1.3 * max([abs(p[0]) for p in focus] + [abs(p[1]) for p in focus] + [0.5])
    x0, x1 = -r, max(0.15 * r, max(xs) * 1.1 if max(xs) > 0 else 0.15 * r)
    if study:
        X, Y = np.meshgrid(np.linspace(x0, x1, 240), np.linspace(-r, r, 240))
        grid = _mode_level_grid(study.get("limits", {}), loop["mode"], X, Y)
        colours = [LEVEL_COLOURS[1], LEVEL_COLOURS[2], LEVEL_COLOURS[3], LEVEL_COLOURS[None]]
        ax.contourf(X, Y, grid, levels=[0.5, 1.5, 2.5, 3.5, 4.5], colors=colours, alpha=0.55, zorder=0)
    l1 = study.get("ranges", {}).get("1", [])
    for g, row in zip(gains, poles):
        inside = any(lo <= g <= hi for lo, hi in l1)
        ax.plot([p[0] for p in row], [p[1] for p in row], ls="none", marker=".", markersize=3.5 if inside else 2,
                color="#1a7f37" if inside else "#555", zorder=2)
    asy = loop["asymptotes"]
    if asy.get("centroid"):
        c = asy["centroid"]["value"]
        for a in asy["angles"]["value"]:
            t = math.radians(a)
            ax.plot([c, c + 3 * r * math.cos(t)], [0, 3 * r * math.sin(t)], ls="--", lw=0.8, color="#8e44ad", zorder=1)
        ax.plot([c], [0], marker="+", color="#8e44ad", markersize=9, label=f"asymptotes (centroid {c:.3g} 1/s)")
    ax.plot([p[0] for p in nominal], [p[1] for p in nominal], ls="none", marker="x", color="#c0392b", markersize=8,
            mew=2, zorder=4, label=f"chosen gain {loop['gain']['value']:.4g} {loop['gain']['unit']}")
    ax.plot([], [], ls="none", marker=".", color="#1a7f37", label="gains reaching Level 1" + _ranges_text(l1, loop))
    ax.axvline(0, color="#999", lw=0.8)
    ax.axhline(0, color="#999", lw=0.8)
    ax.set_xlim(x0, x1)
    ax.set_ylim(-r, r)
    ax.set_xlabel("real part  [1/s]")
    ax.set_ylabel("imaginary part  [rad/s]")
    ax.set_title(title)
    levels = (1, 2, 3, None)
    handles: list[Any] = [Patch(facecolor=LEVEL_COLOURS[lv], edgecolor="#999", label=LEVEL_NAMES[lv]) for lv in levels]
    handles += ax.get_legend_handles_labels()[0]
    ax.legend(handles=handles, loc="upper center", bbox_to_anchor=(0.5, -0.14), ncol=2, fontsize=7, framealpha=0.9)
    ax.grid(True, color="#eee", lw=0.5)
    return fig


def _ranges_text(runs: list[list[float]], loop: dict[str, Any]) -> str:
    if not runs:
        return " (none in the sweep)"
    return " (" + ", ".join(f"{a:.3g}–{b:.3g}" for a, b in runs) + f" {loop['gain']['unit']})"


def bode_chart(loop: dict[str, Any], title: str) -> Figure:
    """Magnitude and phase of the loop transfer function with the margins marked."""
    b, m = loop["bode"], loop["margins"]
    w = b["frequency"]["value"]
    fig, (am, ap) = plt.subplots(2, 1, figsize=(5.6, 4.4), sharex=True)
    am.semilogx(w, b["magnitude"]["value"], color="#1f3a93")
    ap.semilogx(w, b["phase"]["value"], color="#1f3a93")
    am.axhline(0, color="#999", lw=0.8)
    phase = b["phase"]["value"]
    wgc0 = m["gain_crossover"]["value"]
    at = phase[int(np.argmin(np.abs(np.log(np.asarray(w) / wgc0))))] if wgc0 else float(np.mean(phase))
    ref = -180.0 + 360.0 * round((at + 180.0) / 360.0)  # the odd multiple of 180 deg nearest the crossover phase
    ap.axhline(ref, color="#999", lw=0.8)
    gm, wpc = m["gain_margin"]["value"], m["phase_crossover"]["value"]
    if gm is not None and wpc:
        am.plot([wpc, wpc], [-gm, 0], color="#c0392b", lw=2, label=f"GM {gm:.3g} dB at {wpc:.3g} rad/s")
    elif gm is not None:
        am.plot([], [], color="#c0392b", label=f"GM {gm:.3g} dB at 0 rad/s (a real root crosses s = 0)")
    else:
        am.plot([], [], color="#c0392b", label="GM infinite (no phase crossover)")
    pm, wgc = m["phase_margin"]["value"], m["gain_crossover"]["value"]
    if pm is not None and wgc:
        i = int(np.argmin(np.abs(np.log(np.asarray(w) / wgc))))
        ap.plot([wgc, wgc], [phase[i], ref], color="#1a7f37", lw=2, label=f"PM {pm:.3g} deg at {wgc:.3g} rad/s")
        am.axvline(wgc, color="#1a7f37", lw=0.6, ls=":")
    else:
        ap.plot([], [], color="#1a7f37", label="PM: no gain crossover")
    _finish_bode(am, ap, w, "frequency  [rad/s]", title)
    return fig


def _finish_bode(am: Any, ap: Any, freqs: Any, xlabel: str, title: str) -> None:
    """Labels, decade ticks, limits, legends and grid of a Bode figure's magnitude and phase axes."""
    am.set_ylabel("magnitude  [dB]")
    ap.set_ylabel("phase  [deg]")
    ap.set_xlabel(xlabel)
    _plain_log(ap.xaxis, _decades(freqs))
    ap.set_xlim(freqs[0], freqs[-1])
    am.set_title(title)
    am.legend(loc="best", fontsize=7)
    ap.legend(loc="best", fontsize=7)
    for a in (am, ap):
        a.grid(True, color="#eee", lw=0.5, which="both")


def step_chart(loop: dict[str, Any], title: str) -> Figure:
    """The loop's closed-loop unit-step response with its steady-state value (final-value
    theorem), the 2 % settling band and the settling time marked."""
    st = loop["step"]
    unit = st["response"]["unit"]
    t, y = st["time"]["value"], st["response"]["value"]
    yss = st["steady_state_value"]["value"]
    fig, ax = plt.subplots(figsize=(5.6, 3.4))
    ax.plot(t, y, color="#1f3a93", lw=1.6, label=f"{st['output']} after a unit step of its reference (1 {unit})")
    ax.axhline(1.0, color="#999", lw=0.8, ls=":", label=f"reference 1 {unit}")
    ax.axhline(yss, color="#c0392b", lw=1.0, ls="--", label=f"steady state {yss:.4g} {unit} (final-value theorem)")
    band = 0.02 * abs(yss)
    ax.axhspan(yss - band, yss + band, color="#c0392b", alpha=0.08, lw=0)
    ts = st["settling_time"]["value"]
    if ts is not None:
        ax.axvline(ts, color="#1a7f37", lw=0.8, ls=":", label=f"settling time (2 %) {ts:.3g} s")
    ax.set_xlabel("time  [s]")
    ax.set_ylabel(f"{st['output']}  [{unit}]")
    ax.set_title(title)
    ax.set_xlim(0, t[-1])
    ax.grid(True, color="#ddd", lw=0.5)
    ax.legend(loc="best", fontsize=7)
    return fig


# ------------------------------------------------------------ autopilot modes


def outer_locus_chart(study: dict[str, Any], title: str) -> Figure:
    """Root locus of an autopilot mode's outer gain with its inner loops closed (the results'
    ``autopilot_modes`` study): roots along the gain sweep shaded from light (gain 0) to dark
    (4x nominal), the open-loop poles and zeros, the nominal gain's roots; gains inside the
    Level-1 ranges of the loop's gain study, when it has one, in green."""
    loc = study["root_locus"]
    fig, ax = plt.subplots(figsize=(5.6, 4.6))
    gains, poles = loc["gain"]["value"], loc["poles"]["value"]
    nominal = loc["nominal_poles"]["value"]
    unit = loc["gain"]["unit"]
    l1 = (study.get("level1_gains") or {}).get("ranges", {}).get("value", [])
    focus = [p for p in nominal if abs(p[0]) < 3 * max(1.0, max(abs(q[1]) for q in nominal))] or nominal
    r = 1.3 * max([abs(p[0]) for p in focus] + [abs(p[1]) for p in focus] + [0.5])
    xs = [p[0] for row in poles for p in row]
    x1 = max(0.15 * r, max(xs) * 1.1 if xs and max(xs) > 0 else 0.15 * r)
    top = max(abs(g) for g in gains) or 1.0
    cmap = plt.get_cmap("Blues")
    for g, row in zip(gains, poles):
        inside = any(lo <= g <= hi for lo, hi in l1)
        ax.plot([p[0] for p in row], [p[1] for p in row], ls="none", marker=".", markersize=3.5 if inside else 2.5,
                color="#1a7f37" if inside else cmap(0.3 + 0.7 * abs(g) / top), zorder=2)
    ol = loc["open_loop"]
    ax.plot([p[0] for p in ol["poles"]["value"]], [p[1] for p in ol["poles"]["value"]], ls="none", marker="x",
            color="#222", markersize=7, label="open-loop poles (outer gain 0)", zorder=3)
    if ol["zeros"]["value"]:
        ax.plot([p[0] for p in ol["zeros"]["value"]], [p[1] for p in ol["zeros"]["value"]], ls="none", marker="o",
                mfc="none", color="#222", markersize=7, label="open-loop zeros", zorder=3)
    ax.plot([p[0] for p in nominal], [p[1] for p in nominal], ls="none", marker="x", color="#c0392b", markersize=9,
            mew=2, zorder=4, label=f"chosen gain {loc['nominal_gain']['value']:.4g} {unit}")
    ax.plot([], [], ls="none", marker=".", color=cmap(0.65),
            label=f"gain {loc['range']['value'][0]:.3g} to {loc['range']['value'][1]:.3g} {unit} (darker: larger)")
    if study.get("level1_gains"):
        lv = study["level1_gains"]
        ax.plot([], [], ls="none", marker=".", color="#1a7f37",
                label=f"Level 1 by {lv['requirement']}" + _ranges_text(l1, {"gain": {"unit": unit}}))
    ax.axvline(0, color="#999", lw=0.8)
    ax.axhline(0, color="#999", lw=0.8)
    ax.set_xlim(-r, x1)
    ax.set_ylim(-r, r)
    ax.set_xlabel("real part  [1/s]")
    ax.set_ylabel("imaginary part  [rad/s]")
    ax.set_title(title)
    ax.legend(loc="upper center", bbox_to_anchor=(0.5, -0.14), ncol=2, fontsize=7, framealpha=0.9)
    ax.grid(True, color="#eee", lw=0.5)
    return fig


def mode_step_chart(study: dict[str, Any], title: str) -> Figure:
    """The outer loop's step response (:func:`step_chart`) with the loop's ``step_limits``
    marked: rise- and settling-time limits as vertical lines, the overshoot limit as the
    horizontal line it allows above the steady state."""
    fig = step_chart({"step": study["step"]}, title)
    ax = fig.axes[0]
    lim = study.get("step_limits") or {}
    yss = study["step"]["steady_state_value"]["value"]
    colours = {"pass": "#1a7f37", "fail": "#c0392b", "not-evaluated": "#888"}
    for row in lim.get("checks", []):
        v, c = row["limit"]["value"], colours[row["status"]]
        text = f"{row['metric'].replace('_', ' ')} limit {v:.3g} {row['limit']['unit']} ({row['status']})"
        if row["metric"] == "overshoot":
            ax.axhline(yss * (1.0 + v / 100.0), color=c, lw=1.2, ls="-.", label=text, gid="limit-overshoot")
        else:
            ax.axvline(v, color=c, lw=1.2, ls="-.", label=text, gid=f"limit-{row['metric']}")
    if lim.get("checks"):
        ax.set_xlim(0, max([ax.get_xlim()[1]] + [r["limit"]["value"] * 1.05 for r in lim["checks"]
                                                  if r["metric"] != "overshoot"]))
        ax.legend(loc="best", fontsize=7)
    return fig


# ------------------------------------------------------------ criterion planes


def plane_chart(
    levels: np.ndarray,
    xs: np.ndarray,
    ys: np.ndarray,
    point: tuple[float, float] | None,
    labels: tuple[str, str],
    title: str,
    log: tuple[bool, bool] = (False, False),
    note: str = "",
) -> Figure:
    """A criterion plane (bandwidth against phase delay, Neal-Smith): the Level regions as
    the record grades each point of the grid (``levels`` from
    :func:`workbench.catalogue.grading.level_map`: 1-3, 4 worse, 0 not graded), and the
    condition's point."""
    fig, ax = plt.subplots(figsize=(5.6, 4.2))
    colours = [LEVEL_COLOURS[1], LEVEL_COLOURS[2], LEVEL_COLOURS[3], LEVEL_COLOURS[None]]
    from matplotlib.colors import ListedColormap

    shown = np.where(levels == 0, np.nan, levels).astype(float)
    ax.pcolormesh(xs, ys, shown, cmap=ListedColormap(colours), vmin=0.5, vmax=4.5, shading="nearest",
                  rasterized=True, gid="level-regions")
    # the boundaries: where the granted Level changes between neighbouring grid points
    for lv in (1, 2, 3):
        if (levels == lv).any():
            ax.contour(xs, ys, (levels <= lv) & (levels > 0), levels=[0.5], colors="#555", linewidths=0.9)
    if point is not None and all(v is not None and math.isfinite(v) for v in point):
        px = min(max(point[0], xs[0]), xs[-1])
        py = min(max(point[1], ys[0]), ys[-1])
        clipped = (px, py) != (point[0], point[1])
        ax.plot([px], [py], ls="none", label="this condition" + (" (off the chart: at its edge)" if clipped else ""),
                **POINT)
    if log[0]:
        ax.set_xscale("log")
    if log[1]:
        ax.set_yscale("log")
    ax.set_xlim(xs[0], xs[-1])
    ax.set_ylim(ys[0], ys[-1])
    ax.set_xlabel(labels[0])
    ax.set_ylabel(labels[1])
    ax.set_title(title)
    if note:
        ax.text(0.02, 0.97, note, fontsize=7, color="#444", transform=ax.transAxes, va="top")
    ax.grid(True, color="#ddd", lw=0.5)
    _legend_levels(ax, below=True)
    return fig


def fit_chart(fit: dict[str, Any], title: str) -> Figure:
    """Bode plot of a high-order response and its low-order equivalent system over the
    fitted range, with the mismatch (``fit``: the results document's equivalent-system entry)."""
    w = np.asarray(fit["frequency"]["value"], dtype=float)
    fig, (am, ap) = plt.subplots(2, 1, figsize=(5.6, 4.4), sharex=True)
    hi, lo = fit["high_order"], fit["low_order"]
    am.semilogx(w, hi["magnitude"]["value"], color="#1f3a93", lw=1.6, label="high-order system")
    am.semilogx(w, lo["magnitude"]["value"], color="#c0392b", lw=1.0, ls="--", label="equivalent system")
    ap.semilogx(w, hi["phase"]["value"], color="#1f3a93", lw=1.6)
    ap.semilogx(w, lo["phase"]["value"], color="#c0392b", lw=1.0, ls="--")
    band = fit.get("fit_range", {}).get("value")
    if band:
        for a in (am, ap):
            a.axvspan(band[0], band[1], color="#eef", lw=0, zorder=0)
    am.set_ylabel(f"magnitude  [{hi['magnitude']['unit']}]")
    ap.set_ylabel("phase  [deg]")
    ap.set_xlabel("frequency  [rad/s]")
    ap.set_xlim(w[0], w[-1])
    _plain_log(ap.xaxis, [0.1, 0.2, 0.5, 1, 2, 5, 10])
    am.set_title(title)
    mismatch = fit.get("mismatch", {}).get("value")
    if mismatch is not None:
        am.plot([], [], ls="none", label=f"mismatch {mismatch:.3g}")
    am.legend(loc="best", fontsize=7)
    for a in (am, ap):
        a.grid(True, color="#eee", lw=0.5, which="both")
    return fig


def pilot_bode_chart(axis: dict[str, Any], title: str) -> Figure:
    """Bode plot of the responses from the pilot's input (the results document's
    ``pilot_responses.<axis>.bode``): every output, delays exact."""
    b = axis["bode"]
    w = np.asarray(b["frequency"]["value"], dtype=float)
    fig, (am, ap) = plt.subplots(2, 1, figsize=(5.6, 4.4), sharex=True)
    colours = ("#1f3a93", "#c0392b", "#1a7f37")
    for (name, out), colour in zip(b["outputs"].items(), colours):
        am.semilogx(w, out["magnitude"]["value"], color=colour, lw=1.3, label=f"{name}  [{out['unit']}]")
        ap.semilogx(w, out["phase"]["value"], color=colour, lw=1.3)
    for ref in (-90.0, -180.0):
        ap.axhline(ref, color="#999", lw=0.6, ls=":")
    am.set_ylabel("magnitude  [dB]")
    ap.set_ylabel("phase  [deg]")
    ap.set_xlabel("frequency  [rad/s]")
    ap.set_xlim(w[0], w[-1])
    _plain_log(ap.xaxis, [0.01, 0.1, 1, 10, 100])
    am.set_title(title)
    am.legend(loc="best", fontsize=7)
    for a in (am, ap):
        a.grid(True, color="#eee", lw=0.5, which="both")
    return fig


_CRITICAL_COLOURS = {"divergence": "#c0392b", "aileron": "#d35400", "elevator": "#8e44ad", "rudder": "#16a085"}


def _critical_lines(ax, section: dict[str, Any], top: float) -> list[tuple[str, float]]:
    """The finite critical q̄ of the results' ``aeroelastic`` section as vertical lines; one
    beyond the chart's q̄ axis (``top``) is named in the legend with its value and marked by
    an arrow at the right edge."""
    found = [("divergence", section["divergence"]["qbar"]["value"])]
    found += [(c, q["value"]) for c, q in section["reversal"].items()]
    drawn: list[tuple[str, float]] = []
    for name, q in found:
        if q is None or not math.isfinite(q):
            continue
        label = "divergence" if name == "divergence" else f"{name} reversal"
        colour = _CRITICAL_COLOURS[name]
        if q <= top:
            ax.axvline(q, color=colour, lw=1.4, gid=f"critical-{name}", label=f"{label} {q:.4g}")
        else:
            ax.plot([0.985], [0.9 - 0.07 * len(drawn)], marker=">", color=colour, transform=ax.transAxes,
                    ls="none", gid=f"critical-{name}-beyond", label=f"{label} {q:.4g} (beyond the axis)")
        drawn.append((name, q))
    return drawn


def critical_qbar_chart(section: dict[str, Any], condition_qbar: float, title: str) -> Figure:
    """The critical dynamic pressures (divergence, control reversal) against the V_D/M_D
    envelope and the envelope enlarged by 15 % in equivalent airspeed (14 CFR / CS
    25.629(b)(1)), altitude upward (``section``: the results document's ``aeroelastic``)."""
    fig, ax = plt.subplots(figsize=(5.6, 4.0))
    env = section.get("envelope")
    if env is not None:
        h = np.asarray(env["altitude"]["value"], dtype=float)
        qd = np.asarray(env["qbar_D"]["value"], dtype=float)
        qe = np.asarray(env["qbar_enlarged"]["value"], dtype=float)
        ax.plot(qd, h, color="#555", lw=1.2, gid="envelope-VD", label="V_D/M_D envelope")
        ax.plot(qe, h, color="#555", lw=1.2, ls="--", gid="envelope-1.15VD", label="1.15 V_D (EAS), 25.629(b)(1)")
        ax.fill_betweenx(h, qe, qe.max() * 10, color="#f6f6f6", lw=0, zorder=0)
        cond_h = env["condition_altitude"]["value"]
    else:
        cond_h = None
    top = float(section["curves"]["qbar"]["value"][-1])  # the results' q̄ window
    drawn = _critical_lines(ax, section, top)
    if cond_h is not None:
        ax.plot([condition_qbar], [cond_h], **POINT, label="this condition")
    ax.set_xlim(0, top)
    ax.set_xlabel("dynamic pressure q̄  [lbf/ft²]")
    ax.set_ylabel("altitude  [ft]")
    if not drawn:
        ax.text(0.98, 0.5, "no divergence or reversal below ∞", transform=ax.transAxes, ha="right", fontsize=8)
    ax.set_title(title)
    ax.legend(loc="best", fontsize=7)
    ax.grid(True, color="#eee", lw=0.5)
    return fig


def effectiveness_chart(section: dict[str, Any], condition_qbar: float, title: str) -> Figure:
    """Elastic-over-rigid ratios (lift slope, control power) against q̄ (the results'
    ``aeroelastic.curves``), with the condition's q̄ and the critical q̄ marked."""
    fig, ax = plt.subplots(figsize=(5.6, 4.0))
    curves = section["curves"]
    q = np.asarray(curves["qbar"]["value"], dtype=float)
    colours = {"CL_alpha": "#1f3a93", "Cl_da": "#d35400", "Cm_de": "#8e44ad", "Cn_dr": "#16a085"}
    names = {"CL_alpha": "C_Lα", "Cl_da": "C_lδa", "Cm_de": "C_mδe", "Cn_dr": "C_nδr"}
    for name, r in curves["ratios"].items():
        label = f"{names.get(name, name)} elastic/rigid"
        ax.plot(q, r["value"], color=colours.get(name, "#333"), lw=1.5, gid=f"ratio-{name}", label=label)
    ax.axhline(0.0, color="#999", lw=0.7)
    ax.axhline(1.0, color="#ccc", lw=0.7, ls=":")
    here = f"this condition {condition_qbar:.4g}"
    ax.axvline(condition_qbar, color="#1f3a93", lw=0.9, ls=":", gid="condition-qbar", label=here)
    req = (section.get("required_qbar") or {}).get("value")
    if req is not None:
        label = f"1.15 V_D at this altitude {req:.4g}"
        ax.axvline(req, color="#555", lw=1.0, ls="--", gid="required-qbar", label=label)
    ax.set_xlim(0, q[-1])
    ax.set_xlabel("dynamic pressure q̄  [lbf/ft²]")
    ax.set_ylabel("elastic / rigid  [–]")
    ax.set_title(title)
    ax.legend(loc="best", fontsize=7)
    ax.grid(True, color="#eee", lw=0.5)
    return fig


# ------------------------------------------------------------ digital loops


def digital_step_chart(loop: dict[str, Any], title: str) -> Figure:
    """A sampled loop's unit-step response at the sample instants (markers on the held
    staircase) and between them, beside the same loop analog (``step_continuous``): the whole
    window (top) and the first samples, where the intersample output is drawn (bottom)."""
    st, sc = loop["step"], loop["step_continuous"]
    unit = st["response"]["unit"]
    T = st["sample_period"]["value"]
    fig, (ax, az) = plt.subplots(2, 1, figsize=(5.6, 4.6))
    inter = st.get("intersample")
    t_zoom = inter["time"]["value"][-1] if inter else min(st["time"]["value"][-1], 40 * T)
    for a, zoom in ((ax, False), (az, True)):
        if sc.get("evaluated"):
            a.plot(sc["time"]["value"], sc["response"]["value"], color="#888", lw=1.4,
                   label="continuous (analog) loop")
        ts, ys = st["time"]["value"], st["response"]["value"]
        if zoom:
            keep = [i for i, x in enumerate(ts) if x <= t_zoom + 1e-9]
            ts, ys = [ts[i] for i in keep], [ys[i] for i in keep]
            if inter:
                a.plot(inter["time"]["value"], inter["response"]["value"], color="#1f3a93", lw=1.0,
                       label="sampled loop, between the samples")
        if zoom:
            a.plot(ts, ys, color="#1f3a93", ls="none", marker="o", markersize=3.5,
                   label=f"sampled loop at t = nT (T = {T:g} s)")
        else:  # too many samples for markers: the held values as a staircase
            a.plot(ts, ys, color="#1f3a93", lw=1.0, drawstyle="steps-post", label="sampled loop (held samples)")
        yss = st["steady_state_value"]["value"]
        a.axhline(yss, color="#c0392b", lw=1.0, ls="--", label=f"steady state {yss:.4g} {unit}")
        a.grid(True, color="#ddd", lw=0.5)
        a.set_xlim(0, t_zoom if zoom else st["time"]["value"][-1])
        a.set_ylabel(f"{st['output']}  [{unit}]")
    ax.set_title(title)
    az.text(0.99, 0.04, f"first {t_zoom:g} s", transform=az.transAxes, ha="right", va="bottom", fontsize=7)
    az.legend(loc="best", fontsize=7)
    az.set_xlabel("time  [s]")
    fig.tight_layout()
    return fig


def w_plane_bode_chart(loop: dict[str, Any], title: str) -> Figure:
    """The w′-plane Bode plot of a sampled loop, L(jν), with its margins marked."""
    wb = loop["w_plane_bode"]
    nu = wb["frequency"]["value"]
    fig, (am, ap) = plt.subplots(2, 1, figsize=(5.6, 4.6), sharex=True)
    am.semilogx(nu, wb["magnitude"]["value"], color="#1f3a93", lw=1.4)
    ap.semilogx(nu, wb["phase"]["value"], color="#1f3a93", lw=1.4)
    am.axhline(0.0, color="#999", lw=0.8, ls=":")
    mg = wb["margins"]
    if mg["gain_crossover"]["value"] is not None:
        v = mg["gain_crossover"]["value"]
        am.axvline(v, color="#1a7f37", lw=0.8, ls="--",
                   label=f"PM {mg['phase_margin']['value']:.3g} deg at ν = {v:.3g} rad/s")
    else:
        am.plot([], [], color="#1a7f37", label="no gain crossover")
    if mg["phase_crossover"]["value"] is not None:
        v = mg["phase_crossover"]["value"]
        gm = mg["gain_margin"]["value"]
        ap.axvline(v, color="#c0392b", lw=0.8, ls="--", label=f"GM {gm:.3g} dB at ν = {v:.3g} rad/s")
    else:
        ap.plot([], [], color="#c0392b", label="GM: no phase crossover")
    T = wb["sample_period"]["value"]
    for a in (am, ap):
        a.axvline(2.0 / T, color="#999", lw=0.8, ls=":")
    _finish_bode(am, ap, nu, "w′ frequency ν  [rad/s]   (dotted: ν = 2/T)", title)
    return fig
