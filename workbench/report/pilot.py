"""The report's pilot-in-the-loop part (templates/pilot.html.j2): per pilot loop of a condition,
the table rows and the root locus against the pilot gain with the target-damping gain range
marked. Renders the results' ``pilot`` section (workbench/results/pilot_summary.py) and
computes nothing: every number drawn or printed is the document's."""

from __future__ import annotations

import math
from typing import Any

import matplotlib.pyplot as plt
from matplotlib.figure import Figure

from workbench.report import charts  # the Agg backend and the report's rcParams (set on import)

__all__ = ["pilot_view", "pilot_locus_chart"]

IN_RANGE, OUT_RANGE, NOMINAL = "#1a7f37", "#c0392b", "#1f3a93"


def _inside(g: float, ranges: list[list[float]]) -> bool:
    return any(lo <= g <= hi for lo, hi in ranges)


def pilot_locus_chart(p: dict[str, Any], title: str) -> Figure:
    """Closed-loop roots (grey) as the pilot gain runs over the sweep; the dominant branch
    green where its damping is at least the target and red elsewhere; the rays of the target
    damping ratio; × the roots at the pilot's gain, ○ the dominant one."""
    fig, ax = plt.subplots(figsize=(5.6, 4.6))
    loc = p["locus"]
    gains, roots, branch = loc["gain"]["value"], loc["roots"]["value"], loc["dominant"]["value"]
    ranges = p["gain_ranges"]["value"]
    dom = p["dominant_root"]["value"]
    near = abs(complex(*dom))
    r = 1.4 * max([abs(complex(*z)) for z in branch if abs(complex(*z)) <= 3.0 * near] + [near, 0.5])
    for row in roots:
        ax.plot([z[0] for z in row], [z[1] for z in row], ls="none", marker=".", markersize=2.5, color="#888", zorder=1)
    for inside, colour, label in ((True, IN_RANGE, "dominant root, ζ ≥ target"),
                                  (False, OUT_RANGE, "dominant root, ζ < target")):
        pts = [(z, g) for z, g in zip(branch, gains) if _inside(g, ranges) == inside]
        ax.plot([z[0] for z, _ in pts], [z[1] for z, _ in pts], ls="none", marker=".", markersize=4, color=colour,
                zorder=3, label=label)
    zt = p["target_damping"]["value"]
    t = math.acos(zt)
    for sgn in (1, -1):
        ax.plot([0, -3 * r * math.cos(t)], [0, sgn * 3 * r * math.sin(t)], ls="--", lw=0.8, color="#8e44ad", zorder=2,
                gid=f"target-damping-{sgn:+d}", label=f"ζ = {zt:g}" if sgn > 0 else None)
    nominal = p["roots"]["value"]
    ax.plot([z[0] for z in nominal], [z[1] for z in nominal], ls="none", marker="x", color=NOMINAL, markersize=8,
            mew=2, zorder=4, label=f"pilot gain {p['gain']['value']:.4g} {p['gain']['unit']}")
    ax.plot([dom[0]], [dom[1]], ls="none", marker="o", mfc="none", color=NOMINAL, markersize=11, zorder=4,
            label=f"dominant root: ω_n {p['wn']['value']:.3g} rad/s, ζ {p['zeta']['value']:.3g}")
    ax.axvline(0, color="#999", lw=0.8)
    ax.axhline(0, color="#999", lw=0.8)
    ax.set_xlim(-r, 0.35 * r)
    ax.set_ylim(-0.2 * r, r)
    ax.set_xlabel("real part  [1/s]")
    ax.set_ylabel("imaginary part  [rad/s]")
    ax.set_title(title)
    ax.legend(loc="upper center", bbox_to_anchor=(0.5, -0.14), ncol=2, fontsize=7, framealpha=0.9)
    ax.grid(True, color="#eee", lw=0.5)
    return fig


def _ranges_text(p: dict[str, Any]) -> str:
    unit = p["gain"]["unit"]
    runs = p["gain_ranges"]["value"]
    if not runs:
        return "none in the sweep"
    return ", ".join(f"{lo:.4g} to {hi:.4g}" for lo, hi in runs) + f" {unit}"


def pilot_view(cond: dict[str, Any], png: bool = False, with_charts: bool = True) -> list[dict[str, Any]]:
    """The pilot loops of a condition for templates/pilot.html.j2 (empty without any)."""
    out = []
    for p in cond.get("pilot", []):
        row: dict[str, Any] = {**p, "chart": None}
        if p["evaluated"]:
            row["ranges_text"] = _ranges_text(p)
            if with_charts:
                fig = pilot_locus_chart(p, f"Pilot gain root locus: {p['name']} ({p['input']} → {p['surface']})")
                if png:
                    svg, data = charts.to_svg_png(fig)
                else:
                    svg, data = charts.to_svg(fig), ""
                row["chart"] = {"svg": svg, "png": data}
        out.append(row)
    return out
