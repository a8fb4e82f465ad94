"""``SPARQL \"\"\"...\"\"\" ;``: a query passed through to the store; an update only in a writable session,
``SERVICE`` only in a session that allows it, and then within the remote time-out.

The query runs in Oxigraph (or the remote endpoint) and its answer comes as
plain values (:meth:`~foonql.rdf.store.KnowledgeBase.answer`); rdflib's parser
only tells a query from an update and finds its ``SERVICE`` calls.
"""

from __future__ import annotations

import threading
from dataclasses import dataclass

from foonql.errors import StoreError

from foonql.query import ast
from foonql.query.context import QueryContext, Runtime
from foonql.query.render import table_lines
from foonql.query.results import StatementResult
from foonql.query.statements._base import Operation, StatementKind
from foonql.rdf.sparql_kind import sparql_is_update, sparql_services
from foonql.wording import counted

__all__ = ["SparqlOp", "SparqlResult", "SPARQL"]


@dataclass(frozen=True, slots=True)
class SparqlOp(Operation):
    """Pass ``query`` to the store: a query, or (``update``, writable sessions only) an update."""

    kind = "sparql"
    query: str = ""
    update: bool = False
    services: tuple[str, ...] = ()


@dataclass(frozen=True, slots=True)
class SparqlResult(StatementResult):
    """A SPARQL query's answer: ``columns`` and ``rows`` (SELECT, or s/p/o of a CONSTRUCT),
    ``boolean`` (ASK), or an update run (``update`` True, no rows)."""

    kind = "sparql"
    columns: tuple[str, ...] = ()
    rows: tuple[tuple, ...] = ()
    boolean: bool | None = None
    update: bool = False

    @property
    def count(self) -> int:
        return len(self.rows)

    def _fields(self) -> dict:
        if self.update:
            return {"update": True}
        if self.boolean is not None:
            return {"boolean": self.boolean}
        return {"columns": list(self.columns), "count": self.count,
                "rows": [dict(zip(self.columns, row)) for row in self.rows]}

    def to_text(self) -> str:
        if self.update:
            return "SPARQL: update done"
        if self.boolean is not None:
            return f"SPARQL: {'true' if self.boolean else 'false'}"
        cells = [["" if value is None else value for value in row] for row in self.rows]
        return "\n".join((f"SPARQL: {counted(self.count, 'row')}",
                          *("  " + line for line in table_lines(self.columns, cells))))


def compile_sparql(node: ast.Sparql, ctx: QueryContext) -> SparqlOp:
    try:
        update = sparql_is_update(node.query)
        services = sparql_services(node.query) if update is not None else []
    except RecursionError:  # rdflib's recursive SPARQL grammar
        raise ctx.error("the SPARQL text is nested too deeply to read", node) from None
    if update is None:
        raise ctx.error("the text is neither a SPARQL query nor a SPARQL update", node)
    if services and not ctx.allow_service:
        raise ctx.error(f"this SPARQL text calls SERVICE {services[0]}, which makes the store send requests "
                        "to other servers; refused unless allowed (`foonql run --allow-service`)", node)
    if update and not ctx.writable:
        raise ctx.error("this SPARQL text is an update, and the session is read-only "
                        "(open it writable: `foonql run --writable`)", node)
    return SparqlOp(node, node.query, update, tuple(services))


def _answered(call, services: tuple[str, ...]):
    """``call()``; with ``SERVICE`` calls, given up after the remote time-out (for the whole statement),
    which the store's own calls lack (a server that accepts and never answers held the statement
    forever). An abandoned call ends with the process; an abandoned update that the server answers
    later, while the process lives on (the TUI), still applies."""
    if not services:
        return call()
    from foonql.rdf.remote import TIMEOUT_ENV, timeout_from_environment

    seconds = timeout_from_environment()
    outcome: list = []

    def run() -> None:
        try:
            outcome.append((True, call()))
        except BaseException as error:  # handed to the caller's thread without this thread's frames, which
            cause: BaseException | None = error  # hold Oxigraph's answer, which may only be dropped here
            while cause is not None:
                cause.__traceback__ = None
                cause = cause.__cause__ or cause.__context__
            outcome.append((False, error))

    worker = threading.Thread(target=run, name="foonql-sparql-service", daemon=True)
    worker.start()
    worker.join(seconds)
    if not outcome:
        raise StoreError(f"SERVICE {' or '.join(services)} did not answer within {seconds:g} s "
                         f"(set {TIMEOUT_ENV} to wait longer)")
    done, value = outcome[0]
    if not done:
        raise value
    return value


def run_sparql(op: SparqlOp, runtime: Runtime) -> SparqlResult:
    kb = runtime.kb
    if op.update:
        _answered(lambda: kb.update(op.query), op.services)
        return SparqlResult(op.statement, update=True)
    answer = _answered(lambda: kb.answer(op.query), op.services)
    if answer.kind == "ASK":
        return SparqlResult(op.statement, boolean=answer.boolean)
    return SparqlResult(op.statement, answer.columns, answer.rows)


SPARQL = StatementKind((ast.Sparql,), SparqlOp, compile_sparql, run_sparql, SparqlResult)
