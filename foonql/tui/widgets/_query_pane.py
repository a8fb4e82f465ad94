"""The Query tab: the FoonQL editor, where an error is, and the results."""

from __future__ import annotations

from collections.abc import Sequence

from rich.text import Text
from textual.app import ComposeResult
from textual.containers import Vertical
from textual.timer import Timer
from textual.widgets import Static

from foonql import MakeResult, StatementResult
from foonql.errors import FoonqlError
from foonql.tui.widgets._query_editor import QueryEditor
from foonql.tui.widgets._results import ResultsView

__all__ = ["QueryPane", "LOADING_AFTER"]

LOADING_AFTER = 0.15
"""Seconds a run may take before the results give way to a loading indicator (no flicker before)."""

class QueryPane(Vertical):
    """The editor above its results; the app runs what :class:`QueryEditor.Submitted` carries."""

    def __init__(self, *, id: str | None = None) -> None:
        super().__init__(id=id)
        self.ran = ""
        self._loading: Timer | None = None

    def compose(self) -> ComposeResult:
        yield QueryEditor(id="query-editor")
        yield Static("", id="query-error")
        yield ResultsView(id="query-results")

    def running(self, text: str) -> None:
        """A run of ``text`` started: past :data:`LOADING_AFTER` seconds, a loading indicator shows."""
        self.ran = text
        self.query_one("#query-error", Static).update("")
        view = self.query_one(ResultsView)
        self._loading = self.set_timer(LOADING_AFTER, lambda: setattr(view, "loading", True))

    def show_results(self, results: Sequence[StatementResult], error: Exception | None = None) -> None:
        """Show what the statements gave; an error is shown and the cursor put where it is.

        A :class:`~foonql.errors.FoonqlError` reads as its message; anything
        else (a bug below) as its ``repr``, so that it can be reported.
        """
        if self._loading is not None:
            self._loading.stop()
        view = self.query_one(ResultsView)
        view.loading = False
        with self.app.batch_update():
            view.show(results, "" if error is None else "stopped at an error")
        if error is None:
            count = len(results)
            self.query_one("#query-error", Static).update(
                Text(f"{count} statement{'s' * (count != 1)} run", style="dim"))
            return
        span = getattr(error, "span", None)
        message = getattr(error, "message", str(error)) if isinstance(error, FoonqlError) else repr(error)
        where = f"line {span.line}, column {span.col}: " if span is not None else ""
        self.query_one("#query-error", Static).update(Text(f"{where}{message}", style="bold red"))
        if span is not None:
            end = span.col + max(1, span.end - span.start) if span.end > span.start else None
            self.query_one(QueryEditor).point_at(span.line, span.col, end)

    def current_make_text(self) -> str | None:
        """The text of the MAKE statement whose result is shown, or None."""
        result = self.query_one(ResultsView).current
        if not isinstance(result, MakeResult):
            return None
        span = result.statement.span
        return self.ran[span.start:span.end].strip()
