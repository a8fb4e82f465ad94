"""``EXPORT format TO "file" ;`` and ``STATS ;``: write the knowledge base out, or count it."""

from __future__ import annotations

from dataclasses import dataclass, field
from pathlib import Path

from foonql import kb as knowledge
from foonql.query import ast
from foonql.query.context import QueryContext, Runtime
from foonql.query.render import table_lines
from foonql.query.results import StatementResult
from foonql.query.statements._base import Operation, StatementKind

__all__ = ["ExportOp", "StatsOp", "ExportResult", "StatsResult", "EXPORT", "STATS"]


@dataclass(frozen=True, slots=True)
class ExportOp(Operation):
    """Write the knowledge base in ``format`` to ``path``."""

    kind = "export"
    format: str = "turtle"
    path: Path | None = None


@dataclass(frozen=True, slots=True)
class ExportResult(StatementResult):
    kind = "export"
    format: str = ""
    path: str = ""

    def _fields(self) -> dict:
        return {"format": self.format, "path": self.path}

    def to_text(self) -> str:
        return f"EXPORT {self.format}: wrote {self.path}"


def compile_export(node: ast.Export, ctx: QueryContext) -> ExportOp:
    return ExportOp(node, node.format, ctx.output_path(node.path))


def run_export(op: ExportOp, runtime: Runtime) -> ExportResult:
    knowledge.export(runtime.kb, op.format, runtime.output(op.path))
    return ExportResult(op.statement, op.format, str(op.path))


@dataclass(frozen=True, slots=True)
class StatsOp(Operation):
    """Count the knowledge base."""

    kind = "stats"


@dataclass(frozen=True, slots=True)
class StatsResult(StatementResult):
    kind = "stats"
    counts: dict = field(default_factory=dict)

    def _fields(self) -> dict:
        return dict(self.counts)

    def to_text(self) -> str:
        return "\n".join(("STATS", *("  " + line for line in table_lines(("count", "value"),
                                                                        self.counts.items()))))


def compile_stats(node: ast.Stats, ctx: QueryContext) -> StatsOp:
    return StatsOp(node)


def run_stats(op: StatsOp, runtime: Runtime) -> StatsResult:
    return StatsResult(op.statement, knowledge.stats(runtime.kb))


EXPORT = StatementKind((ast.Export,), ExportOp, compile_export, run_export, ExportResult)
STATS = StatementKind((ast.Stats,), StatsOp, compile_stats, run_stats, StatsResult)
