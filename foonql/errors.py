"""The one error tree of foonql, and the text spans errors point at.

Every error raised from user text (a FOON file, a FoonQL script) carries a
:class:`Span` and renders as ``source:line:col: message`` followed by the
offending line and a caret under the column.
"""

from __future__ import annotations

from dataclasses import dataclass

__all__ = [
    "Span",
    "render_snippet",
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


def render_snippet(text: str, span: Span) -> str:
    """Return the line of ``text`` that ``span`` starts on, with a caret under its column."""
    lines = text.splitlines() or [""]
    line = lines[min(span.line, len(lines)) - 1].rstrip("\r")
    width = max(1, min(span.end, len(text)) - span.start) if span.end > span.start else 1
    width = min(width, max(1, len(line) - span.col + 1))
    pad = "".join(char if char == "\t" else " " for char in line[: span.col - 1])
    return f"  {line}\n  {pad}{'^' * width}"


class FoonqlError(Exception):
    """Root of every error foonql raises on purpose."""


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
        self.message = message
        self.span = span
        self.text = text
        super().__init__(self._format())

    def _format(self) -> str:
        if self.span is None:
            return self.message
        head = f"{self.span}: {self.message}"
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
