"""The results of a FoonQL run: one line per statement, and the chosen one as a tree, a table or text."""

from __future__ import annotations

from collections.abc import Sequence

from rich.text import Text
from textual.app import ComposeResult
from textual.containers import Vertical, VerticalScroll
from textual.widgets import ContentSwitcher, DataTable, OptionList, Static

from foonql import FunctionalUnit, MakeResult, SimulateResult, StatementResult, StatsResult
from foonql.tui.widgets._task_tree_view import TaskTreeView

__all__ = ["ResultsView", "result_table"]


def _cell(value: object) -> str:
    if isinstance(value, dict) and "label" in value:  # an object's JSON
        states = ", ".join(value.get("states", ()))
        return f"{value['label']} ({states})" if states else value["label"]
    if isinstance(value, (list, tuple)):
        return ", ".join(_cell(item) for item in value)
    if isinstance(value, float):
        return f"{value:.6g}"
    return "" if value is None else str(value)


def result_table(result: StatementResult) -> tuple[tuple[str, ...], list[tuple[str, ...]]] | None:
    """The rows of ``result`` as (columns, rows of cell texts), or None when it has none.

    Units (``SHOW UNITS``) read as motion, inputs, outputs and sources; other
    rows are the JSON rows of the result, one column per key.
    """
    if isinstance(result, StatsResult):
        return ("count", "value"), [(name, _cell(value)) for name, value in result.counts.items()]
    rows = getattr(result, "rows", None)
    if not rows:
        return None
    if rows and all(isinstance(row, FunctionalUnit) for row in rows):
        return ("#", "motion", "inputs", "outputs", "sources"), [
            (str(number), unit.motion.motion_type, _cell([str(n) for n in unit.input_nodes]),
             _cell([str(n) for n in unit.output_nodes]), _cell(sorted(unit.sources)))
            for number, unit in enumerate(rows, 1)]
    rows = result.to_json().get("rows", [])
    if rows and isinstance(rows[0], dict):
        columns = tuple(rows[0])
        return columns, [tuple(_cell(row.get(column)) for column in columns) for row in rows]
    return ("value",), [(_cell(row),) for row in rows]


class ResultsView(Vertical):
    """The statements run (top, when there are several) and the chosen one's result: the last one first.

    A MAKE or SIMULATE shows its task tree beside the numbered steps; a
    result with rows a table; any other its text.
    """

    def __init__(self, *, id: str | None = None) -> None:
        super().__init__(id=id)
        self.results: list[StatementResult] = []
        self.current: StatementResult | None = None
        self._texts: list[str] = []

    def compose(self) -> ComposeResult:
        yield OptionList(id="result-list")
        yield Static("", id="result-summary")
        with ContentSwitcher(initial="result-text", id="result-switcher"):
            yield TaskTreeView(id="result-tree")
            yield DataTable(id="result-table", zebra_stripes=True, cursor_type="row")
            with VerticalScroll(id="result-text"):
                yield Static("", id="result-text-body")

    def show(self, results: Sequence[StatementResult], note: str = "") -> None:
        """List ``results`` and show the last one; ``note`` (timing, error) follows the list."""
        self.results = list(results)
        self._texts = [result.to_text() for result in self.results]
        options = self.query_one("#result-list", OptionList)
        options.clear_options()
        options.add_options([Text(f"{result.statement.span.line}: {text.splitlines()[0]}")
                             for result, text in zip(self.results, self._texts)])
        if note:
            options.add_option(Text(note, style="bold red"))
        options.set_class(options.option_count > 1, "-several")
        self.current = None
        if self.results:
            options.highlighted = len(self.results) - 1
            self.show_result(len(self.results) - 1)
        else:
            self.query_one("#result-summary", Static).update(Text(note))
            self.query_one("#result-switcher", ContentSwitcher).current = "result-text"
            self.query_one("#result-text-body", Static).update("")

    def on_option_list_option_highlighted(self, event: OptionList.OptionHighlighted) -> None:
        if event.option_list.id == "result-list" and event.option_index < len(self.results):
            event.stop()
            if self.results[event.option_index] is not self.current:
                self.show_result(event.option_index)

    def show_result(self, index: int) -> None:
        """Show result ``index`` in the view that suits it."""
        result = self.current = self.results[index]
        switcher = self.query_one("#result-switcher", ContentSwitcher)
        text = self._texts[index]
        self.query_one("#result-summary", Static).update(Text(text.splitlines()[0]))
        if isinstance(result, (MakeResult, SimulateResult)):
            make = result if isinstance(result, MakeResult) else result.make
            self.query_one(TaskTreeView).show(make.task_tree, str(make.goal), make.missing, make.additions,
                                              make.substitutions, make.derivations, make.generalisation)
            switcher.current = "result-tree"
            return
        table = result_table(result)
        if table is not None:
            widget = self.query_one("#result-table", DataTable)
            widget.clear(columns=True)
            widget.add_columns(*table[0])
            widget.add_rows(table[1])
            switcher.current = "result-table"
            return
        self.query_one("#result-text-body", Static).update(Text(text))
        switcher.current = "result-text"
