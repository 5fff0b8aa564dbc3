"""The report's plots (PNG, matplotlib's Agg canvas; no global pyplot state).

Every plot has one row of marks per group (scene, and variant where there is one), the runs
or comparisons of a group side by side within it, the first group on top. Each function
writes its file and returns True, or writes nothing and returns False when there is nothing
to plot.
"""

from __future__ import annotations

from collections.abc import Sequence
from pathlib import Path

import numpy as np
import pandas as pd
from matplotlib.backends.backend_agg import FigureCanvasAgg
from matplotlib.figure import Figure

COLOURS = {"nominal": "#7f7f7f", "none": "#7f7f7f", "noise": "#1f77b4", "ta4tp": "#d62728",
           "ta4tp - nominal": "#d62728", "ta4tp - noise": "#9467bd",
           "noise - nominal": "#1f77b4", "oracle": "#2ca02c", "oracle - nominal": "#2ca02c"}
OTHER = ("#ff7f0e", "#8c564b", "#e377c2", "#17becf", "#bcbd22")
DPI = 110


def group_label(scene: str, variant_label: str) -> str:
    """How a group is named on an axis: the scene, then each ``axis=value`` of its variant
    on a line of its own."""
    return "\n".join([scene, *variant_label.split("__")]) if variant_label else scene


def _colour(name: str, names: Sequence[str]) -> str:
    return COLOURS.get(name, OTHER[list(names).index(name) % len(OTHER)])


def _figure(labels: Sequence[str], panels: int = 1) -> tuple[Figure, list]:
    """A figure for one row per group label, sized so that the labels leave the panels
    their width (inches: about 0.075 per character at the tick font, 0.2 per line)."""
    lines = [label.split("\n") for label in labels] or [[""]]
    label_width = 0.075 * max(len(line) for label in lines for line in label)
    row_height = max(0.55, 0.2 * max(len(label) for label in lines) + 0.15)
    figure = Figure(figsize=(6.0 * panels + max(2.5, label_width + 1.5),
                             1.0 + row_height * len(lines)), dpi=DPI, layout="constrained")
    FigureCanvasAgg(figure)
    axes = figure.subplots(1, panels, sharey=True, squeeze=False)[0]
    return figure, list(axes)


def _save(figure: Figure, path: Path) -> bool:
    figure.savefig(path, format="png", metadata={"Software": None})
    return True


STEP = 0.8
"""Share of a group's row the marks of the group spread over."""


def _offsets(count: int) -> np.ndarray:
    """Offsets ``(count,)`` of the marks within a group's row (first mark on top)."""
    return (np.arange(count) - (count - 1) / 2) * STEP / count


def _group_axis(axis, labels: list[str]) -> None:
    axis.set_yticks(range(len(labels)), labels)
    axis.set_ylim(len(labels) - 0.5, -0.5)
    axis.grid(axis="x", alpha=0.3)


def interval_plot(table: pd.DataFrame, series: str, value: str, path: Path, title: str,
                  xlabel: str, xlim: tuple[float, float], zero_line: bool = False) -> bool:
    """Points with interval bars: one row per group, one mark per ``series`` value.

    Args:
        table: one row per group and series: ``scene``, ``variant_label``, ``series``, then
            ``value``, ``low``, ``high`` (NaN bounds: no bar; NaN value: no mark).
        series: the column whose values are the marks of a group (run, comparison).
        value: the column of the points.
    """
    table = table[table[value].notna()]
    if table.empty:
        return False
    groups = list(dict.fromkeys(zip(table["scene"], table["variant_label"], strict=True)))
    names = list(dict.fromkeys(table[series]))
    figure, (axis,) = _figure([group_label(*g) for g in groups])
    offsets = dict(zip(names, _offsets(len(names)), strict=True))
    for name in names:
        part = table[table[series] == name]
        y = [groups.index(g) + offsets[name]
             for g in zip(part["scene"], part["variant_label"], strict=True)]
        centre = part[value].to_numpy(float)
        # bars never negative: a bound computed a rounding error past its point
        low = np.maximum(np.nan_to_num(centre - part["low"].to_numpy(float)), 0.0)
        high = np.maximum(np.nan_to_num(part["high"].to_numpy(float) - centre), 0.0)
        axis.errorbar(centre, y, xerr=[low, high], fmt="o", capsize=3, label=name,
                      color=_colour(name, names), markersize=5)
    if zero_line:
        axis.axvline(0.0, color="black", linewidth=0.8)
    _group_axis(axis, [group_label(*g) for g in groups])
    axis.set_xlim(*xlim)
    axis.set_xlabel(xlabel)
    figure.suptitle(title)  # over the whole figure: long group labels push the axes right
    axis.legend(loc="center left", bbox_to_anchor=(1.0, 0.5), frameon=False)
    return _save(figure, path)


def distribution_plot(panels: Sequence[tuple[pd.DataFrame, str, str]], runs: Sequence[str],
                      path: Path, title: str) -> bool:
    """Box plots per group and run, one panel per ``(frame, column, xlabel)``.

    Args:
        panels: frames with ``scene``, ``variant_label``, ``run`` and the column plotted
            (NaN values are left out); the groups are those of all panels, sorted.
        runs: the runs shown, in this order (others are left out).
    """
    panels = [(frame[frame["run"].isin(runs) & frame[column].notna()], column, xlabel)
              for frame, column, xlabel in panels]
    panels = [panel for panel in panels if not panel[0].empty]
    if not panels:
        return False
    groups = sorted({g for frame, _, _ in panels
                     for g in zip(frame["scene"], frame["variant_label"], strict=True)})
    shown = [run for run in runs if any((frame["run"] == run).any() for frame, _, _ in panels)]
    offsets = dict(zip(shown, _offsets(len(shown)), strict=True))
    figure, axes = _figure([group_label(*g) for g in groups], len(panels))
    height = 0.8 * STEP / len(shown)
    for axis, (frame, column, xlabel) in zip(axes, panels, strict=True):
        for run in shown:
            part = frame[frame["run"] == run]
            data, where = [], []
            for index, (scene, label) in enumerate(groups):
                values = part.loc[(part["scene"] == scene) & (part["variant_label"] == label),
                                  column].to_numpy(float)
                if values.size:
                    data.append(values)
                    where.append(index + offsets[run])
            if not data:
                continue
            colour = _colour(run, shown)
            axis.boxplot(data, positions=where, orientation="horizontal", widths=height,
                         patch_artist=True, manage_ticks=False,
                         boxprops={"facecolor": colour, "alpha": 0.45, "edgecolor": colour},
                         medianprops={"color": colour, "linewidth": 2.0},
                         whiskerprops={"color": colour},
                         capprops={"color": colour},
                         flierprops={"marker": ".", "markersize": 3,
                                     "markeredgecolor": colour})
            axis.plot([], [], "s", color=colour, alpha=0.6, label=run)
        _group_axis(axis, [group_label(*g) for g in groups])
        axis.set_xlabel(xlabel)
    axes[-1].legend(loc="center left", bbox_to_anchor=(1.0, 0.5), frameon=False)
    figure.suptitle(title)
    return _save(figure, path)
