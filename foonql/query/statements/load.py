"""``LOAD "path", ... ;``: merge FOON files, folders or RDF exports into the knowledge base.

``LOAD DATASET "foon-111" ;`` merges a dataset packaged with foonql, by name.
"""

from __future__ import annotations

from dataclasses import dataclass
from pathlib import Path

from foonql import kb as knowledge
from foonql.errors import ExecuteError
from foonql.query import ast
from foonql.query.context import QueryContext, Runtime
from foonql.query.results import StatementResult
from foonql.query.statements._base import Operation, StatementKind
from foonql.query.tokens import quote_string
from foonql.rdf import MergeReport
from foonql.wording import counted

__all__ = ["LoadOp", "LoadResult", "LOAD"]

EMBEDDED_NOTE = ("LOAD merged into the embedded recipes ({units} units before it); "
                 "`--kb memory` starts from an empty knowledge base")
"""What a session on the embedded recipes says, once, at its first LOAD."""


@dataclass(frozen=True, slots=True)
class LoadOp(Operation):
    """Merge these files or folders (or, with ``datasets``, the packaged datasets so named)."""

    kind = "load"
    paths: tuple[Path, ...] = ()
    datasets: tuple[str, ...] = ()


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
        text = (f"LOAD: {counted(r.units_read, 'unit')} read from {counted(r.sources, 'source')}: "
                f"{r.units_added} new, {r.units_known} already known; "
                f"{counted(r.nodes_added, 'new object node')}; {counted(self.units, 'unit')}")
        return text if self.note is None else f"{text}\n  note: {self.note}"


def compile_load(node: ast.Load, ctx: QueryContext) -> LoadOp:
    if ctx.guarded and not ctx.writable:
        raise ctx.error("LOAD would change a persistent knowledge base, and the session is read-only "
                        "(open it writable: `--writable`)", node)
    if not node.dataset:
        return LoadOp(node, tuple(ctx.input_path(path, node) for path in node.paths))
    unknown = [name for name in node.paths if name not in knowledge.DATASET_NAMES]
    if unknown:
        raise ctx.error(f"no dataset named {quote_string(unknown[0])}; foonql ships "
                        f"{', '.join(map(quote_string, knowledge.DATASET_NAMES))}", node)
    return LoadOp(node, datasets=node.paths)


def run_load(op: LoadOp, runtime: Runtime) -> LoadResult:
    for written, path in zip(op.statement.paths, op.paths):
        if not path.exists():
            raise ExecuteError(f"no such file or folder: `{written}`", op.statement.span)
    paths = op.paths or tuple(knowledge.dataset_dir(name) for name in op.datasets)
    runtime.read_from(*op.paths)
    before = runtime.kb.unit_count()
    report = knowledge.load(runtime.kb, paths, show_progress=False)
    note = None
    if runtime.embedded and runtime.once("load-embedded"):
        note = EMBEDDED_NOTE.format(units=before)
    return LoadResult(op.statement, op.statement.paths, report, runtime.kb.unit_count(), note)


LOAD = StatementKind((ast.Load,), LoadOp, compile_load, run_load, LoadResult)
