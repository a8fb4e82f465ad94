"""``LOAD "path", ... ;``: merge FOON files, folders or RDF exports into the knowledge base."""

from __future__ import annotations

from dataclasses import dataclass
from pathlib import Path

from foonql import kb as knowledge
from foonql.errors import ExecuteError
from foonql.query import ast
from foonql.query.context import QueryContext, Runtime
from foonql.query.results import StatementResult
from foonql.query.statements._base import Operation, StatementKind
from foonql.rdf import MergeReport

__all__ = ["LoadOp", "LoadResult", "LOAD"]

EMBEDDED_NOTE = ("LOAD merged into the embedded recipes ({units} units before it); "
                 "`--kb memory` starts from an empty knowledge base")
"""What a session on the embedded recipes says, once, at its first LOAD."""


@dataclass(frozen=True, slots=True)
class LoadOp(Operation):
    """Merge these files or folders into the knowledge base."""

    kind = "load"
    paths: tuple[Path, ...] = ()


@dataclass(frozen=True, slots=True)
class LoadResult(StatementResult):
    kind = "load"
    paths: tuple[str, ...] = ()
    report: MergeReport | None = None
    units: int = 0
    note: str | None = None

    @property
    def notes(self) -> tuple[str, ...]:
        return () if self.note is None else (self.note,)

    def _fields(self) -> dict:
        r = self.report
        return {"paths": list(self.paths), "units_read": r.units_read, "units_added": r.units_added,
                "units_known": r.units_known, "nodes_added": r.nodes_added, "sources": r.sources,
                "units": self.units}

    def to_text(self) -> str:
        r = self.report
        text = (f"LOAD: {r.units_read} units read from {r.sources} sources: {r.units_added} new, "
                f"{r.units_known} already known; {r.nodes_added} new object nodes; {self.units} units")
        return text if self.note is None else f"{text}\n  note: {self.note}"


def compile_load(node: ast.Load, ctx: QueryContext) -> LoadOp:
    if ctx.guarded and not ctx.writable:
        raise ctx.error("LOAD would change a persistent knowledge base, and the session is read-only "
                        "(open it writable: `--writable`)", node)
    return LoadOp(node, tuple(ctx.input_path(path) for path in node.paths))


def run_load(op: LoadOp, runtime: Runtime) -> LoadResult:
    for written, path in zip(op.statement.paths, op.paths):
        if not path.exists():
            raise ExecuteError(f"no such file or folder: {written}", op.statement.span)
    before = runtime.kb.unit_count()
    report = knowledge.load(runtime.kb, op.paths, show_progress=False)
    note = None
    if runtime.embedded and runtime.once("load-embedded"):
        note = EMBEDDED_NOTE.format(units=before)
    return LoadResult(op.statement, op.statement.paths, report, runtime.kb.unit_count(), note)


LOAD = StatementKind((ast.Load,), LoadOp, compile_load, run_load, LoadResult)
