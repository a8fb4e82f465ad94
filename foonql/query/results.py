"""What a FoonQL statement gives back: one result object per statement.

Every result has ``statement`` (its syntax node), ``kind`` (the statement
family: ``"load"``, ``"kitchen"``, ``"costs"``, ``"make"``, ``"simulate"``,
``"show"``, ``"centrality"``, ``"frequency"``, ``"projection"``, ``"export"``,
``"stats"``, ``"sparql"``, ``"generate"``, ``"assert"``), ``notes`` (lines
worth telling the user once, such as a LOAD into the embedded recipes),
``to_json()`` (a JSON-ready dict whose first keys are ``kind`` and ``line``)
and ``to_text()`` (what ``foonql run`` prints). Each statement's result class
is declared with the statement, in :mod:`foonql.query.statements`; the JSON
of each kind is described in ``docs/foonql.md``.
"""

from __future__ import annotations

from dataclasses import dataclass, field
from typing import ClassVar

from foonql.query import ast

__all__ = ["StatementResult"]


@dataclass(frozen=True, slots=True)
class StatementResult:
    """The result of one statement; subclasses add what their statement found."""

    kind: ClassVar[str] = ""
    statement: ast.Node = field(repr=False)

    @property
    def notes(self) -> tuple[str, ...]:
        """Lines to tell the user besides the result (none by default)."""
        return ()

    def to_json(self) -> dict:
        """A JSON-ready dict: ``kind``, ``line`` (where the statement starts), then the fields."""
        data = {"kind": self.kind, "line": self.statement.span.line, **self._fields()}
        if self.notes:
            data["notes"] = list(self.notes)
        return data

    def to_text(self) -> str:
        """The result as lines of text for a terminal."""
        raise NotImplementedError

    def _fields(self) -> dict:
        raise NotImplementedError
