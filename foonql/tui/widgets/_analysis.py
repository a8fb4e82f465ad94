"""The Analyse tab: centrality and frequency as tables and block-character bar charts."""

from __future__ import annotations

from collections.abc import Sequence

from rich.table import Table
from rich.text import Text
from textual.app import ComposeResult
from textual.binding import Binding
from textual.containers import Horizontal, Vertical, VerticalScroll
from textual.message import Message
from textual.reactive import reactive
from textual.widget import Widget
from textual.widgets import Button, DataTable, Input, Label, Select

from foonql import CentralityRow
from foonql.choices import (
    ANALYSIS_TOP,
    CENTRALITY_DIRECTION,
    CENTRALITY_DIRECTIONS,
    CENTRALITY_MEASURES,
    FREQUENCY_COUNT,
    FREQUENCY_COUNTS,
    FREQUENCY_KINDS,
    FREQUENCY_OF,
)

__all__ = ["BarChart", "AnalysisPanel", "bar"]

_EIGHTHS = " ▏▎▍▌▋▊▉"
_LABEL_WIDTH = 28


def bar(value: float, largest: float, width: int) -> str:
    """A horizontal bar of ``value`` out of ``largest`` in ``width`` cells, in eighths of a cell.

    >>> bar(3, 4, 4), bar(1, 8, 1), bar(0, 0, 3)
    ('███', '▏', '')
    """
    if largest <= 0 or value <= 0:
        return ""
    eighths = round(8 * width * min(value, largest) / largest)
    return "█" * (eighths // 8) + (_EIGHTHS[eighths % 8] if eighths % 8 else "")


class BarChart(Widget):
    """Labelled horizontal bars; ``data`` is a sequence of (label, value)."""

    COMPONENT_CLASSES = {"bar-chart--bar"}

    data: reactive[tuple[tuple[str, float], ...]] = reactive((), layout=True)
    """The bars, top to bottom."""

    def __init__(self, *, id: str | None = None, classes: str | None = None, value_format: str = "{:g}") -> None:
        super().__init__(id=id, classes=classes)
        self.value_format = value_format

    def render(self) -> Table:
        values = [self.value_format.format(value) for _, value in self.data]
        label_width = min(_LABEL_WIDTH, max((len(label) for label, _ in self.data), default=0))
        value_width = max(map(len, values), default=0)
        width = max(4, self.size.width - label_width - value_width - 2)
        largest = max((value for _, value in self.data), default=0)
        style = self.get_component_rich_style("bar-chart--bar")
        table = Table.grid(padding=(0, 1, 0, 0))
        table.add_column(no_wrap=True, width=label_width, overflow="ellipsis")
        table.add_column(no_wrap=True, justify="right", width=value_width)
        table.add_column(no_wrap=True, width=width)
        for (label, value), shown in zip(self.data, values):
            table.add_row(Text(label), shown, Text(bar(value, largest, width), style=style))
        return table

    def get_content_height(self, container, viewport, width: int) -> int:
        return len(self.data)


class AnalysisPanel(Horizontal):
    """Choose a centrality (measure, level, direction) and a frequency (of what, how counted) and see both.

    Pressing the buttons, ``ctrl+r`` or ``enter`` in the top box posts
    :class:`AnalysisPanel.Requested`; the app computes and calls
    :meth:`show_centrality` and :meth:`show_frequency`.
    """

    BINDINGS = [Binding("ctrl+r,f5", "recompute", "Recompute")]

    class Requested(Message):
        """``panel`` asks for analyses: ``centrality`` and ``frequency`` hold their options, or None."""

        def __init__(self, panel: AnalysisPanel, centrality: dict | None, frequency: dict | None) -> None:
            super().__init__()
            self.panel = panel
            self.centrality = centrality
            self.frequency = frequency

        @property
        def control(self) -> AnalysisPanel:
            return self.panel

    def compose(self) -> ComposeResult:
        with Vertical(classes="analysis-side"):
            with Horizontal(classes="analysis-controls"):
                yield _choice("measure", [(m, m) for m in CENTRALITY_MEASURES], "katz")
                yield _choice("level", [(f"level {n}", n) for n in (1, 2, 3)], 1)
                yield _choice("direction", [(d, d) for d in CENTRALITY_DIRECTIONS], CENTRALITY_DIRECTION)
                yield Button("Centrality", id="run-centrality", compact=True)
            with VerticalScroll():
                yield Label("Object centrality", classes="pane-title")
                yield BarChart(id="centrality-chart", value_format="{:.4f}")
                yield DataTable(id="centrality-table", zebra_stripes=True)
        with Vertical(classes="analysis-side"):
            with Horizontal(classes="analysis-controls"):
                yield _choice("of", [(k, k) for k in FREQUENCY_KINDS], FREQUENCY_OF)
                yield _choice("count", [(f"by {c}", c) for c in FREQUENCY_COUNTS], FREQUENCY_COUNT)
                yield Input(str(ANALYSIS_TOP), placeholder="top", id="top", type="integer", compact=True)
                yield Button("Frequency", id="run-frequency", compact=True)
            with VerticalScroll():
                yield Label("Frequency", classes="pane-title")
                yield BarChart(id="frequency-chart")
                yield DataTable(id="frequency-table", zebra_stripes=True)

    def _top(self) -> int:
        text = self.query_one("#top", Input).value
        return max(1, int(text)) if text.strip().isdigit() else ANALYSIS_TOP

    def centrality_options(self) -> dict:
        return {"measure": self.query_one("#measure", Select).value, "level": self.query_one("#level", Select).value,
                "direction": self.query_one("#direction", Select).value, "top": self._top()}

    def frequency_options(self) -> dict:
        return {"of": self.query_one("#of", Select).value, "count": self.query_one("#count", Select).value,
                "top": self._top()}

    def request(self, centrality: bool = True, frequency: bool = True) -> None:
        """Ask for the analyses with the options chosen."""
        self.post_message(self.Requested(self, self.centrality_options() if centrality else None,
                                         self.frequency_options() if frequency else None))

    def action_recompute(self) -> None:
        self.request()

    def on_button_pressed(self, event: Button.Pressed) -> None:
        event.stop()
        self.request(centrality=event.button.id == "run-centrality", frequency=event.button.id == "run-frequency")

    def on_input_submitted(self, event: Input.Submitted) -> None:
        event.stop()
        self.request()

    def on_select_changed(self, event: Select.Changed) -> None:
        event.stop()
        self.request(centrality=event.select.id in ("measure", "level", "direction"),
                     frequency=event.select.id in ("of", "count"))

    def show_centrality(self, rows: Sequence[CentralityRow], error: str | None = None) -> None:
        """Show the ranked objects (or the error that stopped the computation)."""
        self.query_one("#centrality-chart", BarChart).data = tuple((row.name, row.score) for row in rows)
        _fill_table(self.query_one("#centrality-table", DataTable), ("rank", "object", "kind", "score"),
                    [(row.rank, row.name, row.kind, f"{row.score:.6f}") for row in rows])
        title = self.query_one(".analysis-side .pane-title", Label)
        options = self.centrality_options()
        title.update(Text(error or f"{options['measure']} centrality of objects, level {options['level']}, "
                                   f"{options['direction']}"))

    def show_frequency(self, rows: Sequence[tuple[str, int]], error: str | None = None) -> None:
        """Show the most frequent labels with their counts."""
        self.query_one("#frequency-chart", BarChart).data = tuple(rows)
        _fill_table(self.query_one("#frequency-table", DataTable), ("label", "count"), rows)
        options = self.frequency_options()
        self.query(".analysis-side .pane-title").last(Label).update(
            Text(error or f"most frequent {options['of']}, counted by {options['count']}"))


def _choice(name: str, options: list[tuple[str, object]], value: object) -> Select:
    return Select(options, value=value, allow_blank=False, id=name, compact=True)


def _fill_table(table: DataTable, columns: Sequence[str], rows: Sequence[Sequence]) -> None:
    table.clear(columns=True)
    table.add_columns(*columns)
    table.add_rows(rows)
