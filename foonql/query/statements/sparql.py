"""``SPARQL \"\"\"...\"\"\" ;``: a query passed through to the store; an update only in a writable session."""

from __future__ import annotations

from dataclasses import dataclass

from foonql.query import ast
from foonql.query.context import QueryContext, Runtime
from foonql.query.render import table_lines
from foonql.query.results import StatementResult
from foonql.query.statements._base import Operation, StatementKind
from foonql.rdf.sparql_kind import sparql_is_update
from foonql.wording import counted

__all__ = ["SparqlOp", "SparqlResult", "SPARQL"]


@dataclass(frozen=True, slots=True)
class SparqlOp(Operation):
    """Pass ``query`` to the store: a query, or (``update``, writable sessions only) an update."""

    kind = "sparql"
    query: str = ""
    update: bool = False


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
    update = sparql_is_update(node.query)
    if update is None:
        raise ctx.error("the text is neither a SPARQL query nor a SPARQL update", node)
    if update and not ctx.writable:
        raise ctx.error("this SPARQL text is an update, and the session is read-only "
                        "(open it writable: `foonql run --writable`)", node)
    return SparqlOp(node, node.query, update)


def _plain(term: object) -> object:
    """An rdflib term as a JSON value: numbers and booleans as such, everything else as text."""
    if term is None:
        return None
    value = term.toPython() if hasattr(term, "toPython") else term
    return value if isinstance(value, (bool, int, float)) else str(term)


def run_sparql(op: SparqlOp, runtime: Runtime) -> SparqlResult:
    kb = runtime.kb
    if op.update:
        kb.update(op.query)
        return SparqlResult(op.statement, update=True)
    answer = kb.query(op.query)
    if answer.type == "ASK":
        return SparqlResult(op.statement, boolean=bool(answer.askAnswer))
    if answer.type == "SELECT":
        columns = tuple(str(name) for name in answer.vars)
        rows = tuple(tuple(_plain(term) for term in row) for row in answer)
    else:
        columns = ("subject", "predicate", "object")
        rows = tuple(tuple(_plain(term) for term in triple) for triple in answer)
    return SparqlResult(op.statement, columns, rows)


SPARQL = StatementKind((ast.Sparql,), SparqlOp, compile_sparql, run_sparql, SparqlResult)
