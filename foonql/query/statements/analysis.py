"""``CENTRALITY``, ``FREQUENCY`` and ``PROJECTION``: the network analysis of the knowledge base.

The options and their defaults are those of :mod:`foonql.choices`
(``ANALYSIS_LEVEL``, ``ANALYSIS_TOP``, ``CENTRALITY_BOTTOM``), which
:mod:`foonql.analysis`, the CLI and the TUI use too. Centrality and the
projection (numpy, scipy, networkx) and the charts (matplotlib) are imported
when a statement runs, not when a script starts.
"""

from __future__ import annotations

from dataclasses import dataclass, field
from pathlib import Path
from typing import TYPE_CHECKING

from foonql.analysis import check_figure_path, frequency, plot_centrality, plot_frequency
from foonql.choices import ANALYSIS_LEVEL as DEFAULT_LEVEL
from foonql.choices import ANALYSIS_TOP as DEFAULT_TOP
from foonql.choices import CENTRALITY_BOTTOM as DEFAULT_BOTTOM
from foonql.errors import FoonValueError
from foonql.query import ast
from foonql.query.context import QueryContext, Runtime
from foonql.query.render import number_text, table_lines
from foonql.query.results import StatementResult
from foonql.query.statements._base import Operation, StatementKind

if TYPE_CHECKING:
    from foonql.analysis import CentralityRow

__all__ = ["CentralityOp", "FrequencyOp", "ProjectionOp", "CentralityResult", "FrequencyResult",
           "ProjectionResult", "figure_path", "CENTRALITY", "FREQUENCY", "PROJECTION"]


def figure_path(written: str | None, node: ast.Node, ctx: QueryContext) -> Path | None:
    """The figure file ``PLOT "file"`` names (``.png`` or ``.svg``), None when not written."""
    if written is None:
        return None
    path = ctx.output_path(written, node)  # its errors are at the statement already
    try:
        return check_figure_path(path)
    except FoonValueError as error:
        raise ctx.error(str(error), node) from None


@dataclass(frozen=True, slots=True)
class CentralityOp(Operation):
    """Rank objects by ``measure`` on the one-mode projection at ``level``."""

    kind = "centrality"
    measure: str = "degree"
    level: int = DEFAULT_LEVEL
    top: int = DEFAULT_TOP
    bottom: int = DEFAULT_BOTTOM
    plot: Path | None = None


@dataclass(frozen=True, slots=True)
class FrequencyOp(Operation):
    """Count motions, objects or states; the ``top`` first and ``bottom`` last."""

    kind = "frequency"
    of: str = "motions"
    top: int = DEFAULT_TOP
    bottom: int = DEFAULT_BOTTOM
    plot: Path | None = None


@dataclass(frozen=True, slots=True)
class ProjectionOp(Operation):
    """Describe the one-mode projection at ``level``; write it when ``path`` is given."""

    kind = "projection"
    level: int = DEFAULT_LEVEL
    path: Path | None = None


@dataclass(frozen=True, slots=True)
class CentralityResult(StatementResult):
    kind = "centrality"
    measure: str = ""
    level: int = DEFAULT_LEVEL
    rows: tuple[CentralityRow, ...] = ()
    plot: str | None = None

    @property
    def count(self) -> int:
        return len(self.rows)

    def _fields(self) -> dict:
        return {"measure": self.measure, "level": self.level, "count": self.count, "plot": self.plot,
                "rows": [{"rank": r.rank, "name": r.name, "object": r.object, "kind": r.kind,
                          "score": r.score} for r in self.rows]}

    def to_text(self) -> str:
        header = f"CENTRALITY {self.measure} OF objects AT LEVEL {self.level}"
        rows = [(r.rank, f"{r.score:.6f}", r.kind, r.name) for r in self.rows]
        return "\n".join((header, *("  " + line for line in table_lines(("rank", "score", "kind", "object"), rows)),
                          *([f"  plot: {self.plot}"] if self.plot else [])))


@dataclass(frozen=True, slots=True)
class FrequencyResult(StatementResult):
    kind = "frequency"
    of: str = "motions"
    rows: tuple[tuple[str, int], ...] = ()
    plot: str | None = None

    @property
    def count(self) -> int:
        return len(self.rows)

    def _fields(self) -> dict:
        return {"of": self.of, "count": self.count, "plot": self.plot,
                "rows": [{"label": label, "units": units} for label, units in self.rows]}

    def to_text(self) -> str:
        lines = [f"FREQUENCY OF {self.of} (functional units)",
                 *("  " + line for line in table_lines(("label", "units"), self.rows))]
        if self.plot:
            lines.append(f"  plot: {self.plot}")
        return "\n".join(lines)


@dataclass(frozen=True, slots=True)
class ProjectionResult(StatementResult):
    kind = "projection"
    summary: dict = field(default_factory=dict)
    files: tuple[str, ...] = ()

    def _fields(self) -> dict:
        return {**self.summary, "files": list(self.files)}

    def to_text(self) -> str:
        values = ", ".join(f"{name} {number_text(value) if isinstance(value, float) else value}"
                           for name, value in self.summary.items())
        written = f"\n  wrote {', '.join(self.files)}" if self.files else ""
        return f"PROJECTION: {values}{written}"


def _or(value: int | None, default: int) -> int:
    return default if value is None else value


def compile_centrality(node: ast.Centrality, ctx: QueryContext) -> CentralityOp:
    return CentralityOp(node, node.measure, _or(node.level, DEFAULT_LEVEL), _or(node.top, DEFAULT_TOP),
                        _or(node.bottom, DEFAULT_BOTTOM), figure_path(node.plot, node, ctx))


def run_centrality(op: CentralityOp, runtime: Runtime) -> CentralityResult:
    from foonql.analysis import centrality

    rows = tuple(centrality(runtime.kb, op.measure, op.level, op.top, op.bottom))
    plot = None
    if op.plot is not None:
        plot = str(plot_centrality(rows, runtime.output(op.plot),
                                   title=f"Object centrality ({op.measure}), level {op.level}"))
    return CentralityResult(op.statement, op.measure, op.level, rows, plot)


def compile_frequency(node: ast.Frequency, ctx: QueryContext) -> FrequencyOp:
    if node.level not in (None, DEFAULT_LEVEL):
        raise ctx.error(f"FREQUENCY counts labels (level {DEFAULT_LEVEL}); "
                        f"AT LEVEL {node.level} does not apply", node)
    return FrequencyOp(node, node.kind, _or(node.top, DEFAULT_TOP), _or(node.bottom, DEFAULT_BOTTOM),
                       figure_path(node.plot, node, ctx))


def run_frequency(op: FrequencyOp, runtime: Runtime) -> FrequencyResult:
    every = frequency(runtime.kb, op.of, None)
    chosen = every[:op.top] + every[max(op.top, len(every) - op.bottom):] if op.bottom else every[:op.top]
    plot = None
    if op.plot is not None:
        plot = str(plot_frequency(chosen, runtime.output(op.plot), title=f"Most frequent {op.of}"))
    return FrequencyResult(op.statement, op.of, tuple(chosen), plot)


def compile_projection(node: ast.Projection, ctx: QueryContext) -> ProjectionOp:
    return ProjectionOp(node, _or(node.level, DEFAULT_LEVEL), ctx.output_path(node.path, node))


def run_projection(op: ProjectionOp, runtime: Runtime) -> ProjectionResult:
    from foonql.analysis import projection_summary, sparse_projection, write_projection

    matrices = sparse_projection(runtime.kb, op.level)
    files = () if op.path is None else tuple(str(p) for p in write_projection(matrices, runtime.output(op.path)))
    return ProjectionResult(op.statement, projection_summary(matrices), files)


CENTRALITY = StatementKind((ast.Centrality,), CentralityOp, compile_centrality, run_centrality, CentralityResult)
FREQUENCY = StatementKind((ast.Frequency,), FrequencyOp, compile_frequency, run_frequency, FrequencyResult)
PROJECTION = StatementKind((ast.Projection,), ProjectionOp, compile_projection, run_projection, ProjectionResult)
