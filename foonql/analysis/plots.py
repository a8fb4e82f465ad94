"""Charts of the analysis: motion (object, state) frequencies and centrality, as PNG or SVG.

Drawn with matplotlib on a bare :class:`matplotlib.figure.Figure`, which
renders with the Agg canvas (PNG) or the SVG one, so no pyplot state and no
GUI backend is touched. The format follows the file's suffix; SVG keeps its
text as text.
"""

from __future__ import annotations

import os
from collections.abc import Sequence
from pathlib import Path

from typing import TYPE_CHECKING

from foonql.errors import FoonValueError

if TYPE_CHECKING:
    from matplotlib.figure import Figure

    from foonql.analysis._centrality import CentralityRow

__all__ = ["FIGURE_FORMATS", "KIND_COLOURS", "check_figure_path", "save_figure", "plot_frequency",
           "plot_centrality"]

FIGURE_FORMATS = (".png", ".svg")
KIND_COLOURS = {"utensil": "#4c72b0", "ingredient": "#dd8452"}
_LABEL_WIDTH = 42


def check_figure_path(path: str | os.PathLike) -> Path:
    """``path`` as a Path if it ends in .png or .svg, else raise FoonValueError."""
    path = Path(path)
    if path.suffix.lower() not in FIGURE_FORMATS:
        raise FoonValueError(f"Expected a figure file ending in .png or .svg, got {str(path)!r}.")
    return path


def new_figure(width: float, height: float) -> Figure:
    """A bare matplotlib figure of ``width`` x ``height`` inches (matplotlib is imported here, when first drawn)."""
    from matplotlib.figure import Figure

    return Figure(figsize=(width, height))


def save_figure(figure: Figure, path: str | os.PathLike, dpi: int = 110) -> Path:
    """Write ``figure`` to ``path`` as PNG or SVG, by its suffix; return the path."""
    from matplotlib import rc_context

    path = check_figure_path(path)
    with rc_context({"svg.fonttype": "none"}):  # SVG text stays text: searchable and editable
        figure.savefig(path, dpi=dpi, format=path.suffix[1:].lower(), bbox_inches="tight")
    return path


def _short(label: str) -> str:
    return label if len(label) <= _LABEL_WIDTH else label[: _LABEL_WIDTH - 1] + "…"


def plot_frequency(rows: Sequence[tuple[str, int]], path: str | os.PathLike, *,
                   title: str = "Most frequent motions", counted: str = "functional units") -> Path:
    """A horizontal bar chart of ``(label, count)`` rows, the first at the top, counts written on the bars."""
    if not rows:
        raise FoonValueError("nothing to plot: no frequencies")
    labels = [_short(label) for label, _ in rows]
    counts = [value for _, value in rows]
    figure = new_figure(7.5, 1.2 + 0.38 * len(rows))
    axis = figure.subplots()
    bars = axis.barh(range(len(rows)), counts, color="#55a868")
    axis.bar_label(bars, padding=3, fontsize="small")
    axis.set_yticks(range(len(rows)), labels)
    axis.invert_yaxis()
    axis.set_xlabel(counted)
    axis.set_title(title)
    axis.margins(x=0.12)
    axis.spines[["top", "right"]].set_visible(False)
    return save_figure(figure, path)


def plot_centrality(rows: Sequence[CentralityRow], path: str | os.PathLike, *, title: str | None = None) -> Path:
    """One panel per measure: the rows' scores as bars, bars and names coloured by utensil or ingredient.

    Rows keep their order within a measure (the top ones, then the bottom
    ones); a dotted line separates ranks that do not follow each other.
    """
    if not rows:
        raise FoonValueError("nothing to plot: no centrality rows")
    measures = list(dict.fromkeys(row.measure for row in rows))
    panels = [[row for row in rows if row.measure == measure] for measure in measures]
    height = 1.4 + 0.3 * max(len(panel) for panel in panels)
    figure = new_figure(6.2 * len(panels), height)
    axes = figure.subplots(1, len(panels), squeeze=False)[0]
    for axis, measure, panel in zip(axes, measures, panels):
        positions = range(len(panel))
        axis.barh(positions, [row.score for row in panel], color=[KIND_COLOURS[row.kind] for row in panel])
        axis.set_yticks(positions, [f"{row.rank}. {_short(row.name)}" for row in panel], fontsize="small")
        for label, row in zip(axis.get_yticklabels(), panel):  # the tag shows on zero-length bars too
            label.set_color(KIND_COLOURS[row.kind])
        for index in range(1, len(panel)):
            if panel[index].rank != panel[index - 1].rank + 1:
                axis.axhline(index - 0.5, color="0.4", linestyle=":", linewidth=1)
        axis.invert_yaxis()
        axis.set_xlabel(f"{measure} centrality")
        axis.spines[["top", "right"]].set_visible(False)
    from matplotlib.patches import Patch

    handles = [Patch(color=colour, label=kind) for kind, colour in KIND_COLOURS.items()]
    figure.legend(handles=handles, loc="lower center", ncol=2, frameon=False, bbox_to_anchor=(0.5, -0.02))
    figure.suptitle(title or "Object centrality, top and bottom")
    figure.tight_layout(rect=(0, 0.05, 1, 1))
    return save_figure(figure, path)
