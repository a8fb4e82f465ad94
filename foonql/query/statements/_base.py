"""The declaration of a FoonQL statement: its syntax classes, operation, compile rule, runner and result.

Each module of :mod:`foonql.query.statements` declares its statements with
one :class:`StatementKind` each; ``compile`` and ``execute`` look them up by
syntax class and by operation class, so a new statement is one module (after
its rule in the grammar).
"""

from __future__ import annotations

from collections.abc import Callable
from dataclasses import dataclass, field
from typing import ClassVar

from foonql.query import ast
from foonql.query.context import QueryContext, Runtime
from foonql.query.results import StatementResult

__all__ = ["Operation", "StatementKind"]


@dataclass(frozen=True, slots=True)
class Operation:
    """A compiled statement: every name resolved, paths taken from the script's folder.

    ``statement`` is the syntax node (for spans and for the result); ``kind``
    names the statement family, as its result does.
    """

    kind: ClassVar[str] = ""
    statement: ast.Node = field(repr=False)


@dataclass(frozen=True, slots=True)
class StatementKind:
    """One statement family after parsing.

    Attributes
    ----------
    syntax : tuple of type
        The :mod:`foonql.query.ast` classes the grammar builds for it.
    operation : type
        The :class:`Operation` its rule compiles to.
    compile : callable
        ``compile(node, ctx) -> Operation``: pure, reads only the
        :class:`~foonql.query.context.QueryContext`.
    run : callable
        ``run(op, runtime) -> StatementResult``: all the input and output.
    result : type
        The :class:`~foonql.query.results.StatementResult` it gives.
    """

    syntax: tuple[type[ast.Node], ...]
    operation: type[Operation]
    compile: Callable[[ast.Node, QueryContext], Operation]
    run: Callable[[Operation, Runtime], StatementResult]
    result: type[StatementResult]
