"""The FoonQL editor: a TextArea with keyword, string, number and comment highlighting, and a history."""

from __future__ import annotations

import re
from bisect import bisect_right

from textual.binding import Binding
from textual.message import Message
from textual.widgets import TextArea
from textual.widgets.text_area import Selection

from foonql import is_keyword, tokenize

__all__ = ["EXAMPLE_QUERY", "QueryEditor", "highlight_spans"]

_STYLES = {"comment": "comment", "raw": "string", "string": "string", "number": "number"}


def highlight_spans(text: str) -> list[tuple[int, int, int, str]]:
    """The highlighted spans of FoonQL ``text`` as (row, start column, end column, name), per line.

    Columns count characters; a raw string over several lines gives one span
    per line. Names are the TextArea theme's: keyword, string, number, comment.

    >>> highlight_spans('MAKE "tea" -- hot')
    [(0, 0, 4, 'keyword'), (0, 5, 10, 'string'), (0, 11, 17, 'comment')]
    """
    starts = [0] + [match.end() for match in re.finditer("\n", text)]
    spans = []
    for token in tokenize(text):
        name = "keyword" if token.kind == "word" and is_keyword(token.text) else _STYLES.get(token.kind)
        if name is None:
            continue
        start, end = token.start, token.end
        row = bisect_right(starts, start) - 1
        while start < end:
            line_end = starts[row + 1] - 1 if row + 1 < len(starts) else len(text)
            stop = min(end, line_end)
            if stop > start:
                spans.append((row, start - starts[row], stop - starts[row], name))
            row += 1
            start = line_end + 1
    return spans


EXAMPLE_QUERY = """-- FoonQL: statements end with ;  (ctrl+r or F5 runs them all)
MAKE "chopped tomato" GIVEN kitchen ;
"""
"""What ``f2`` puts in the editor: an example to start from."""


class QueryEditor(TextArea):
    """A multi-line FoonQL editor; ``ctrl+r`` or ``f5`` posts :class:`QueryEditor.Submitted`.

    It starts empty, so what is typed is all that runs; ``f2`` inserts
    :data:`EXAMPLE_QUERY` at the cursor and ``ctrl+a`` selects the whole text
    (``home`` goes to the start of the line).
    Every submitted text goes into :attr:`past`, which ``ctrl+up`` and
    ``ctrl+down`` walk through (the text being written is kept at its end).
    """

    BINDINGS = [
        Binding("ctrl+r,f5", "submit", "Run"),
        Binding("f2", "example", "Example"),
        Binding("ctrl+a", "select_all", "Select all", show=False),
        Binding("ctrl+up", "history(-1)", "Older"),
        Binding("ctrl+down", "history(1)", "Newer"),
    ]

    class Submitted(Message):
        """The user asked to run the editor's text."""

        def __init__(self, editor: QueryEditor, text: str) -> None:
            super().__init__()
            self.editor = editor
            self.text = text

        @property
        def control(self) -> QueryEditor:
            return self.editor

    def __init__(self, text: str = "", *, id: str | None = None) -> None:
        super().__init__(text, id=id, show_line_numbers=True, soft_wrap=False, theme="css")
        self.past: list[str] = []
        self._history_at = 0
        self._draft = text

    def _build_highlight_map(self) -> None:
        """Fill TextArea's highlight map from :func:`highlight_spans` (no tree-sitter grammar needed)."""
        self._line_cache.clear()
        highlights = self._highlights
        highlights.clear()
        lines = self.text.split("\n")
        for row, start, end, name in highlight_spans(self.text):
            line = lines[row]
            to_bytes = len(line[:start].encode()), len(line[:end].encode())
            highlights[row].append((*to_bytes, name))

    def action_example(self) -> None:
        """Insert :data:`EXAMPLE_QUERY` at the cursor."""
        self.insert(EXAMPLE_QUERY)

    def action_submit(self) -> None:
        text = self.text
        if text.strip() and (not self.past or self.past[-1] != text):
            self.past.append(text)
        self._history_at = len(self.past)
        self.post_message(self.Submitted(self, text))

    def action_history(self, step: int) -> None:
        """Show the older (-1) or newer (+1) text of the history."""
        if self._history_at == len(self.past):
            self._draft = self.text
        position = max(0, min(len(self.past), self._history_at + step))
        if position == self._history_at:
            return
        self._history_at = position
        self.load_text(self.past[position] if position < len(self.past) else self._draft)
        self.move_cursor(self.document.end)

    def point_at(self, line: int, col: int, end_col: int | None = None) -> None:
        """Put the cursor at 1-based ``line`` and ``col``, selecting up to ``end_col`` on that line."""
        row = max(0, min(line - 1, self.document.line_count - 1))
        start = (row, max(0, col - 1))
        self.selection = Selection(start, (row, max(start[1], (end_col or col) - 1)))
        self.focus()
