"""Level maps of a sweep (carpet plots): the achieved Level of one requirement over a pair
of varied quantities, the worst Level over the other varied quantities, regions shaded in
the report's Level colours, boundary lines where the Level changes. Drawn from the
per-point grades the evaluation produced; nothing is recomputed here."""

from __future__ import annotations

from typing import Any

import matplotlib.pyplot as plt
import numpy as np
from matplotlib.colors import ListedColormap
from matplotlib.figure import Figure
from matplotlib.patches import Patch

from workbench.report.charts import LEVEL_COLOURS, LEVEL_NAMES  # (sets the Agg backend)
from workbench.sweep.grid import Grid

__all__ = ["level_map", "collapse", "AXIS_LABELS"]

AXIS_LABELS = {"speed": "true airspeed", "altitude": "pressure altitude", "weight": "weight", "cg": "centre of gravity"}
_UNIT_TEXT = {"ft/s": "ft/s", "ft": "ft", "lbf": "lbf", "dimensionless": "fraction of c̄"}
_NOT_GRADED = "#e6e8eb"


def collapse(g: np.ndarray, grid: Grid, keep: tuple[int, int]) -> np.ndarray:
    """Grades on the axes ``keep`` (in that order): the worst graded value over the other
    axes (0 where no point of the line is graded)."""
    G = g.reshape(grid.shape)
    others = tuple(i for i in range(G.ndim) if i not in keep)
    worst = G.max(axis=others) if others else G
    order = sorted(keep)
    return worst if list(keep) == order else worst.T


def _palette(grading: str) -> tuple[list[str], list[str]]:
    if grading == "pass-fail":
        return [_NOT_GRADED, LEVEL_COLOURS[1], LEVEL_COLOURS[None]], ["not evaluated / not applicable", "pass", "fail"]
    colours = [_NOT_GRADED, LEVEL_COLOURS[1], LEVEL_COLOURS[2], LEVEL_COLOURS[3], LEVEL_COLOURS[None]]
    names = ["not evaluated / not applicable", LEVEL_NAMES[1], LEVEL_NAMES[2], LEVEL_NAMES[3], LEVEL_NAMES[None]]
    return colours, names


def _label(grid: Grid, i: int) -> str:
    v = grid.varies[i]
    return f"{AXIS_LABELS[v.name]} ({_UNIT_TEXT.get(v.unit, v.unit)})"


def level_map(g: np.ndarray, grid: Grid, axes: tuple[int, int], grading: str, title: str) -> Figure:
    """The carpet plot of grades ``g`` (per point, see sweep_results.grade_grid) over
    ``axes`` = (x axis, y axis) indices of the grid."""
    Z = collapse(g, grid, axes).T  # rows: y, columns: x
    xv, yv = grid.varies[axes[0]].values(), grid.varies[axes[1]].values()
    colours, names = _palette(grading)
    fig, ax = plt.subplots(figsize=(5.2, 3.9))
    extent = (_edges(xv)[0], _edges(xv)[-1], _edges(yv)[0], _edges(yv)[-1])
    ax.imshow(Z, origin="lower", extent=extent, aspect="auto", interpolation="nearest",
              cmap=ListedColormap(colours), vmin=-0.5, vmax=len(colours) - 0.5)
    drawn = _boundaries(ax, Z, xv, yv)
    ax.set_xlabel(_label(grid, axes[0]))
    ax.set_ylabel(_label(grid, axes[1]))
    ax.set_title(title)
    present = sorted({int(z) for z in np.unique(Z)})
    handles = [Patch(facecolor=colours[k], edgecolor="#999", label=names[k]) for k in present]
    if drawn:
        handles.append(_line_handle())
    ax.legend(handles=handles, loc="upper center", bbox_to_anchor=(0.5, -0.18), ncol=3, fontsize=7, framealpha=0.9)
    return fig


def _edges(v: np.ndarray) -> np.ndarray:
    if v.size == 1:
        return np.array([v[0] - 0.5, v[0] + 0.5])
    mid = 0.5 * (v[1:] + v[:-1])
    return np.concatenate([[2 * v[0] - mid[0]], mid, [2 * v[-1] - mid[-1]]])


def _boundaries(ax: Any, Z: np.ndarray, xv: np.ndarray, yv: np.ndarray) -> bool:
    """Cell edges between two graded neighbours of different grade (gid: boundary)."""
    xe, ye = _edges(xv), _edges(yv)
    segs = []
    diff_x = (Z[:, 1:] != Z[:, :-1]) & (Z[:, 1:] > 0) & (Z[:, :-1] > 0)
    for r, c in zip(*np.nonzero(diff_x)):
        segs.append(((xe[c + 1], ye[r]), (xe[c + 1], ye[r + 1])))
    diff_y = (Z[1:, :] != Z[:-1, :]) & (Z[1:, :] > 0) & (Z[:-1, :] > 0)
    for r, c in zip(*np.nonzero(diff_y)):
        segs.append(((xe[c], ye[r + 1]), (xe[c + 1], ye[r + 1])))
    if segs:
        from matplotlib.collections import LineCollection

        ax.add_collection(LineCollection(segs, colors="#333", linewidths=1.2, gid="boundary"))
    return bool(segs)


def _line_handle() -> Any:
    from matplotlib.lines import Line2D

    return Line2D([], [], color="#333", linewidth=1.2, label="Level boundary")
