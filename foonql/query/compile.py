"""Compile one FoonQL statement into an operation: ``compile(statement, ctx) -> Operation``.

Compiling is pure. It resolves every name against what its
:class:`~foonql.query.context.QueryContext` gives (a ``LOAD`` or ``KITCHEN``
earlier in the script has already run and changed the bindings and views):
kitchens become sets of object nodes, object literals
:class:`~foonql.model.ObjectNode` values, goals the knowledge base's nodes
(:mod:`foonql.query.resolve`), paths are joined to the script's folder, and
options are checked. It opens no file, reads no global and sends nothing to
the store: files are read, and the store queried, by
:func:`foonql.query.execute.execute`. Errors are
:class:`~foonql.errors.CompileError` (or its
:class:`~foonql.errors.UnknownObjectError`) at the span of what is wrong, so
they read ``file:line:col: message`` with the line quoted under a caret.

Each statement's rule is declared with the statement, in
:mod:`foonql.query.statements`.
"""

from __future__ import annotations

from foonql.query import ast
from foonql.query.context import QueryContext
from foonql.query.statements import BY_SYNTAX, Operation

__all__ = ["compile"]


def compile(statement: ast.Node, ctx: QueryContext) -> Operation:  # noqa: A001 (the stage's name)
    """Compile one statement with what ``ctx`` gives.

    Parameters
    ----------
    statement : ast.Node
        A statement of :func:`foonql.query.parse_query`'s script.
    ctx : QueryContext
        The session's bindings, views of the knowledge base and motion library.

    Raises
    ------
    CompileError
        Unknown kitchens, cost tables, motions, states or degrees, bad costs or options, a
        SPARQL update (or a LOAD into a guarded persistent store) in a read-only session.
    UnknownObjectError
        A goal that names no object node, or several.
    """
    return BY_SYNTAX[type(statement)].compile(statement, ctx)
