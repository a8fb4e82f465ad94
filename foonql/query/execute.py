"""Run one compiled FoonQL operation: ``execute(op, runtime) -> StatementResult``.

Executing does all the input and output of a statement: it reads files,
queries and updates the store, retrieves task trees, writes outputs, runs
simulations. Each operation's runner is declared with its statement in
:mod:`foonql.query.statements`. Errors of the layers below (a broken FOON
file, a store that refuses, a file that cannot be written) leave as
:class:`~foonql.errors.ExecuteError` at the statement's span.
"""

from __future__ import annotations

from foonql.errors import CompileError, ExecuteError, FoonqlError
from foonql.query import ast
from foonql.query.context import Runtime
from foonql.query.results import StatementResult
from foonql.query.statements import BY_OPERATION, Operation

__all__ = ["execute"]


def execute(op: Operation, runtime: Runtime, text: str = "") -> StatementResult:
    """Run one compiled operation and return its result.

    The result becomes ``runtime.bindings.last`` (what the next ``ASSERT``
    checks), unless it is itself an assertion.

    Raises
    ------
    ExecuteError
        When a file is missing or cannot be read, or the layer below fails (a
        FOON file that cannot be read, a store that refuses, a file that
        cannot be written, ...), at the statement's span of ``text``.
    """
    try:
        result = BY_OPERATION[type(op)].run(op, runtime)
    except (CompileError, ExecuteError) as error:
        if error.text is None and text:
            raise type(error)(error.message, error.span, text) from None
        raise
    except (FoonqlError, OSError) as error:
        first = str(error).splitlines()[0] if str(error) else type(error).__name__
        raise ExecuteError(f"{_verb(op.statement, text)} failed: {first}", op.statement.span, text) from error
    if op.kind != "assert":
        runtime.bindings.last = result
    return result


def _verb(statement: ast.Node, text: str) -> str:
    """The statement's first keyword (``LOAD``, ``EXPORT``), to name what failed."""
    words = text[statement.span.start:statement.span.end].split(maxsplit=1)
    return words[0].upper() if words else type(statement).__name__.upper()
