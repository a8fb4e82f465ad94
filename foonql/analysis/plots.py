"""Charts of the analysis: motion (object, state) frequencies and centrality, as PNG or SVG.

Drawn with matplotlib on a bare :class:`matplotlib.figure.Figure`, which
renders with the Agg canvas (PNG) or the SVG one, so no pyplot state and no
GUI backend is touched. The format follows the file's suffix; SVG keeps its
text as text.

A panel draws at most :data:`~foonql.choices.MAX_CHART_BARS` bars: of more
rows (``TOP 500``) the first and the last halves, a dotted line where rows
are left out and the count drawn in the axis label, so that a chart's cost is
bounded (500 bars took 4 s and made a 150-inch image no one reads).
"""

from __future__ import annotations

import os
from collections.abc import Sequence
from pathlib import Path

from typing import TYPE_CHECKING, TypeVar

from foonql.choices import MAX_CHART_BARS
from foonql.errors import FoonValueError

if TYPE_CHECKING:
    from matplotlib.figure import Figure

    from foonql.analysis._centrality import CentralityRow

__all__ = ["FIGURE_FORMATS", "KIND_COLOURS", "check_figure_path", "save_figure", "drawn_rows", "plot_frequency",
           "plot_centrality"]

FIGURE_FORMATS = (".png", ".svg")
KIND_COLOURS = {"utensil": "#4c72b0", "ingredient": "#dd8452"}
_LABEL_WIDTH = 42
_Row = TypeVar("_Row")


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


def drawn_rows(rows: Sequence[_Row]) -> tuple[list[_Row], int | None]:
    """The rows one panel draws, and the index where left-out rows were (None when all are drawn).

    >>> drawn_rows(list(range(100)))[1], len(drawn_rows(list(range(100)))[0])
    (20, 40)
    """
    if len(rows) <= MAX_CHART_BARS:
        return list(rows), None
    half = MAX_CHART_BARS // 2
    return [*rows[:half], *rows[-half:]], half


def _drawn_note(drawn: int, rows: int) -> str:
    return "" if drawn == rows else f" ({drawn} of {rows} rows drawn)"


def plot_frequency(rows: Sequence[tuple[str, int]], path: str | os.PathLike, *,
                   title: str = "Most frequent motions", counted: str = "functional units") -> Path:
    """A horizontal bar chart of ``(label, count)`` rows, the first at the top, counts written on the bars."""
    if not rows:
        raise FoonValueError("nothing to plot: no frequencies")
    drawn, cut = drawn_rows(rows)
    labels = [_short(label) for label, _ in drawn]
    counts = [value for _, value in drawn]
    figure = new_figure(7.5, 1.2 + 0.38 * len(drawn))
    axis = figure.subplots()
    bars = axis.barh(range(len(drawn)), counts, color="#55a868")
    axis.bar_label(bars, padding=3, fontsize="small")
    axis.set_yticks(range(len(drawn)), labels)
    if cut is not None:
        axis.axhline(cut - 0.5, color="0.4", linestyle=":", linewidth=1)
    axis.invert_yaxis()
    axis.set_xlabel(counted + _drawn_note(len(drawn), len(rows)))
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
    every = [[row for row in rows if row.measure == measure] for measure in measures]
    panels = [drawn_rows(panel)[0] for panel in every]
    height = 1.4 + 0.3 * max(len(panel) for panel in panels)
    figure = new_figure(6.2 * len(panels), height)
    axes = figure.subplots(1, len(panels), squeeze=False)[0]
    for axis, measure, panel, all_rows in zip(axes, measures, panels, every):
        positions = range(len(panel))
        axis.barh(positions, [row.score for row in panel], color=[KIND_COLOURS[row.kind] for row in panel])
        axis.set_yticks(positions, [f"{row.rank}. {_short(row.name)}" for row in panel], fontsize="small")
        for label, row in zip(axis.get_yticklabels(), panel):  # the tag shows on zero-length bars too
            label.set_color(KIND_COLOURS[row.kind])
        for index in range(1, len(panel)):
            if panel[index].rank != panel[index - 1].rank + 1:
                axis.axhline(index - 0.5, color="0.4", linestyle=":", linewidth=1)
        axis.invert_yaxis()
        axis.set_xlabel(f"{measure} centrality" + _drawn_note(len(panel), len(all_rows)))
        axis.spines[["top", "right"]].set_visible(False)
    from matplotlib.patches import Patch

    handles = [Patch(color=colour, label=kind) for kind, colour in KIND_COLOURS.items()]
    figure.legend(handles=handles, loc="lower center", ncol=2, frameon=False, bbox_to_anchor=(0.5, -0.02))
    figure.suptitle(title or "Object centrality, top and bottom")
    figure.tight_layout(rect=(0, 0.05, 1, 1))
    return save_figure(figure, path)
