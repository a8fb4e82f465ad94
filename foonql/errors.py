"""The one error tree of foonql, and the text spans errors point at.

Every error raised from user text (a FOON file, a FoonQL script) carries a
:class:`Span` and renders as ``source:line:col: message`` followed by the
offending line and a caret under the column. A value longer than 80
characters that a message quotes (a label, an id, a path) is shortened to its
ends around ``...`` with its length (:func:`shorten_values`), so that no message
prints a huge value in full.
"""

from __future__ import annotations

import re
from dataclasses import dataclass

__all__ = [
    "Span",
    "render_snippet",
    "LONGEST_VALUE",
    "shorten",
    "shorten_values",
    "FoonqlError",
    "FoonValueError",
    "FoonFormatError",
    "StoreError",
    "MergeError",
    "QuerySyntaxError",
    "TokenError",
    "CompileError",
    "ExecuteError",
    "RetrievalError",
    "NoTaskTreeError",
    "UnknownObjectError",
    "AnalysisError",
    "MotionError",
    "SimulationError",
]


@dataclass(frozen=True, slots=True)
class Span:
    """A place in a text: 1-based line and column, 0-based character offsets.

    ``start`` and ``end`` are offsets into the whole text (``end`` exclusive);
    ``line`` and ``col`` describe ``start``. ``source`` names the file or
    ``<string>``.
    """

    start: int
    end: int
    line: int
    col: int
    source: str = "<string>"

    @classmethod
    def at(cls, text: str, start: int, end: int | None = None, source: str = "<string>") -> Span:
        """Build the span of ``text[start:end]``, computing line and column."""
        line = text.count("\n", 0, start) + 1
        col = start - (text.rfind("\n", 0, start) + 1) + 1
        return cls(start, start if end is None else end, line, col, source)

    def __str__(self) -> str:
        return f"{self.source}:{self.line}:{self.col}"


_SNIPPET_WIDTH = 100


def render_snippet(text: str, span: Span) -> str:
    """Return the line of ``text`` that ``span`` starts on, with a caret under its column.

    The line is found from the span's offset, at ``\\n`` only, as :meth:`Span.at`
    counts lines (a form feed or U+2028 inside a line stays in it), in time of
    its own length; a line longer than 100 characters is shown as the 100
    around the column, cut ends marked ``...``.
    """
    start = min(span.start, len(text))
    first = text.rfind("\n", 0, start) + 1
    last = text.find("\n", start)
    line = text[first:last if last != -1 else len(text)].rstrip("\r")
    width = max(1, min(span.end, len(text)) - span.start) if span.end > span.start else 1
    col = span.col
    if len(line) > _SNIPPET_WIDTH:
        first = max(0, min(col - 1 - _SNIPPET_WIDTH // 2, len(line) - _SNIPPET_WIDTH))
        head, tail = ("..." if first else ""), ("..." if first + _SNIPPET_WIDTH < len(line) else "")
        line = head + line[first:first + _SNIPPET_WIDTH] + tail
        col = col - first + len(head)
    width = min(width, max(1, len(line) - col + 1))
    pad = "".join(char if char == "\t" else " " for char in line[: col - 1])
    line = "".join(char if char.isprintable() or char == "\t" else " " for char in line)
    return f"  {line}\n  {pad}{'^' * width}"


LONGEST_VALUE = 80
"""The most characters of one value a message shows; a longer one is shortened."""


def _cut(value: str, limit: int) -> str:
    head = (limit - 3) * 2 // 3
    return f"{value[:head]}...{value[len(value) - (limit - 3 - head):]}"


def shorten(value: str, limit: int = LONGEST_VALUE) -> str:
    """``value``, or when longer than ``limit``, its ends around ``...`` followed by its length.

    >>> shorten("tomato"), shorten("9" * 5000, 20)
    ('tomato', '99999999999...999999 (5,000 characters)')
    """
    return value if len(value) <= limit else f"{_cut(value, limit)} ({len(value):,} characters)"


_VALUE = re.compile(r"`[^`\n]*`|\"[^\"\n]*\"|(?<!\w)'[^'\n]*'(?!\w)|(?P<bare>\S+?)(?P<tail>(?::\d+)*[:;,.)]*)(?=\s|$)")
"""A value of a message: quoted (backticks, double quotes, single quotes not inside a word), or a run
without spaces, less what ends it (``:line:col:`` after a path, punctuation)."""


def shorten_values(message: str, limit: int = LONGEST_VALUE) -> str:
    """``message`` with each value longer than ``limit`` shortened, quotes kept, its length after it.

    >>> shorten_values(f"no such file or folder: /data/{'x' * 5000}.txt", 30)
    'no such file or folder: /data/xxxxxxxxxxxx...xxxxx.txt (5,010 characters)'
    >>> shorten_values(f"unknown object `{'a b ' * 1000}`; did you mean `egg`?", 30)
    'unknown object `a b a b a b a b a ... a b a b ` (4,000 characters); did you mean `egg`?'
    """
    if len(message) <= limit:
        return message

    def one(match: re.Match) -> str:
        if match["bare"] is None:
            quote, value = match[0][0], match[0][1:-1]
            return match[0] if len(value) <= limit else f"{quote}{_cut(value, limit)}{quote} ({len(value):,} characters)"
        value = match["bare"]
        return match[0] if len(value) <= limit else f"{shorten(value, limit)}{match['tail']}"

    return _VALUE.sub(one, message)


class FoonqlError(Exception):
    """Root of every error foonql raises on purpose; its message's long values are shortened."""

    def __init__(self, *args: object):
        super().__init__(*(shorten_values(arg) if isinstance(arg, str) else arg for arg in args))


class FoonValueError(FoonqlError, ValueError):
    """A value that foonql cannot accept (an argument, a setting)."""


class _TextError(FoonqlError):
    """An error located in a text; ``str()`` gives ``source:line:col: message``.

    Parameters
    ----------
    message : str
        What is wrong, as a short statement of fact.
    span : Span, optional
        Where it is wrong.
    text : str, optional
        The whole text, so that the offending line can be quoted.
    """

    def __init__(self, message: str, span: Span | None = None, text: str | None = None):
        self.message = shorten_values(message)
        self.span = span
        self.text = text
        Exception.__init__(self, self._format())  # shortened here: the snippet is windowed already

    def _format(self) -> str:
        if self.span is None:
            return self.message
        head = shorten_values(f"{self.span}: {self.message}")
        if self.text is None:
            return head
        return f"{head}\n{render_snippet(self.text, self.span)}"


class FoonFormatError(_TextError, ValueError):
    """A FOON file (text or JSON) that cannot be read."""


class StoreError(FoonqlError):
    """The knowledge base's store failed or refused an operation."""


class MergeError(StoreError):
    """A merge that could not be completed; the store is left as it was."""


class QuerySyntaxError(_TextError, ValueError):
    """FoonQL text that does not follow the grammar."""


class TokenError(FoonqlError, ValueError):
    """One FoonQL token that cannot be read (a string not closed, a bad escape).

    ``offset`` is where in the token; the grammar turns it into a
    :class:`QuerySyntaxError` at that place of the text.
    """

    def __init__(self, message: str, offset: int = 0):
        self.message = message
        self.offset = offset
        super().__init__(message)


class CompileError(_TextError):
    """A FoonQL statement that parses but cannot be compiled (unknown names, bad options)."""


class ExecuteError(_TextError):
    """A compiled FoonQL statement that failed while running."""


class UnknownObjectError(CompileError, LookupError):
    """An object or state that the knowledge base does not know; lists the nearest known ones."""

    def __init__(self, message: str, span: Span | None = None, text: str | None = None,
                 suggestions: tuple[str, ...] = ()):
        self.suggestions = tuple(suggestions)
        if suggestions:
            message = f"{message}; nearest known: " + ", ".join(suggestions)
        super().__init__(message, span, text)


class RetrievalError(FoonqlError):
    """Task-tree retrieval failed."""


class NoTaskTreeError(RetrievalError):
    """No task tree makes the goal from the kitchen.

    ``missing`` holds the base items that block the goal and ``additions``
    the smallest set of kitchen additions that would make it reachable.
    """

    def __init__(self, message: str, missing: tuple = (), additions: tuple = ()):
        self.missing = tuple(missing)
        self.additions = tuple(additions)
        super().__init__(message)


class AnalysisError(FoonqlError):
    """A network analysis that cannot be computed."""


class MotionError(FoonqlError, ValueError):
    """Bad demonstrations, constraints or models for motion harmonics."""


class SimulationError(FoonqlError):
    """The simulation could not be set up or run."""
