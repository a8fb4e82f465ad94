"""What a FoonQL statement gives back: one result object per statement.

Every result has ``statement`` (its syntax node), ``kind`` (the statement
family: ``"load"``, ``"kitchen"``, ``"costs"``, ``"make"``, ``"simulate"``,
``"show"``, ``"centrality"``, ``"frequency"``, ``"projection"``, ``"export"``,
``"stats"``, ``"sparql"``, ``"generate"``, ``"assert"``), ``to_json()`` (a
JSON-ready dict whose first keys are ``kind`` and ``line``) and
``to_text()`` (what ``foonql run`` prints). The JSON of each kind is
described in ``docs/foonql.md``.
"""

from __future__ import annotations

from dataclasses import dataclass, field
from typing import TYPE_CHECKING, ClassVar

from foonql.analysis import CentralityRow
from foonql.model import FunctionalUnit, ObjectNode, TaskTree
from foonql.motion import Trajectory
from foonql.query import ast, plan
from foonql.query.render import number_text, object_json, step_command, table_lines, unit_json
from foonql.rdf import MergeReport
from foonql.wording import counted

if TYPE_CHECKING:  # foonql.sim loads pybullet, which only SIMULATE needs
    from foonql.sim import SimulationRun

__all__ = [
    "StatementResult",
    "LoadResult",
    "KitchenResult",
    "CostsResult",
    "MakeResult",
    "SimulateResult",
    "ShowResult",
    "CentralityResult",
    "FrequencyResult",
    "ProjectionResult",
    "ExportResult",
    "StatsResult",
    "SparqlResult",
    "GenerateResult",
    "AssertResult",
]


@dataclass(frozen=True, slots=True)
class StatementResult:
    """The result of one statement; subclasses add what their statement found."""

    kind: ClassVar[str] = ""
    statement: ast.Statement = field(repr=False)

    def to_json(self) -> dict:
        """A JSON-ready dict: ``kind``, ``line`` (where the statement starts), then the fields."""
        return {"kind": self.kind, "line": self.statement.span.line, **self._fields()}

    def to_text(self) -> str:
        """The result as lines of text for a terminal."""
        raise NotImplementedError

    def _fields(self) -> dict:
        raise NotImplementedError


@dataclass(frozen=True, slots=True)
class LoadResult(StatementResult):
    kind: ClassVar[str] = "load"
    paths: tuple[str, ...] = ()
    report: MergeReport | None = None
    units: int = 0

    def _fields(self) -> dict:
        r = self.report
        return {"paths": list(self.paths), "units_read": r.units_read, "units_added": r.units_added,
                "units_known": r.units_known, "nodes_added": r.nodes_added, "sources": r.sources,
                "units": self.units}

    def to_text(self) -> str:
        r = self.report
        return (f"LOAD: {counted(r.units_read, 'unit')} read from {counted(r.sources, 'source')}: "
                f"{r.units_added} new, {r.units_known} already known; "
                f"{counted(r.nodes_added, 'new object node')}; {counted(self.units, 'unit')}")


@dataclass(frozen=True, slots=True)
class KitchenResult(StatementResult):
    kind: ClassVar[str] = "kitchen"
    name: str = ""
    nodes: frozenset[ObjectNode] = frozenset()
    unknown: tuple[ObjectNode, ...] = ()

    def _fields(self) -> dict:
        return {"name": self.name, "size": len(self.nodes),
                "objects": [object_json(node) for node in sorted(self.nodes, key=str)],
                "unknown": [object_json(node) for node in self.unknown]}

    def to_text(self) -> str:
        text = f"KITCHEN {self.name}: {counted(len(self.nodes), 'object node')}"
        if self.unknown:
            text += (f"; {len(self.unknown)} not in the knowledge base: "
                     + ", ".join(str(node) for node in self.unknown))
        return text


@dataclass(frozen=True, slots=True)
class CostsResult(StatementResult):
    """A named cost table; its JSON is :meth:`foonql.query.plan.CostTable.to_json`."""

    kind: ClassVar[str] = "costs"
    costs: plan.CostTable = plan.DEFAULT_COSTS

    def _fields(self) -> dict:
        return self.costs.to_json()

    def to_text(self) -> str:
        if self.costs.by_success_rate:
            return f"COSTS {self.costs.name}: 1 / success rate per unit (1 without one)"
        table = ", ".join(f"{motion} {number_text(cost)}" for motion, cost in self.costs.motions)
        return f"COSTS {self.costs.name}: {table or 'no motion type'}; other motions 1"


@dataclass(frozen=True, slots=True)
class MakeResult(StatementResult):
    """A retrieval: the task tree, or (``found`` False) what blocks the goal.

    ``missing`` are the base items that block the goal, ``additions`` the
    smallest set of kitchen additions that would make it reachable.
    """

    kind: ClassVar[str] = "make"
    goal: ObjectNode | None = None
    written: str = ""
    kitchen: str = ""
    strategy: str = ""
    level: int = 3
    costs: plan.CostTable = plan.DEFAULT_COSTS
    task_tree: TaskTree | None = None
    missing: tuple[ObjectNode, ...] = ()
    additions: tuple[ObjectNode, ...] = ()
    reason: str | None = None

    @property
    def found(self) -> bool:
        return self.task_tree is not None

    @property
    def units(self) -> tuple[FunctionalUnit, ...]:
        return () if self.task_tree is None else self.task_tree.units

    def _fields(self) -> dict:
        tree = self.task_tree
        data = {"goal": object_json(self.goal), "written": self.written, "kitchen": self.kitchen,
                "found": self.found, "strategy": self.strategy, "level": self.level,
                "cost": None if tree is None else tree.cost, "costs": self.costs.to_json(),
                "steps": len(self.units),
                "proven_optimal": None if tree is None else tree.proven_optimal,
                "units": [unit_json(unit) for unit in self.units]}
        if not self.found:
            data["missing"] = [object_json(node) for node in self.missing]
            data["additions"] = [object_json(node) for node in self.additions]
            data["reason"] = self.reason
        return data

    def to_text(self) -> str:
        head = f"MAKE {self.goal} GIVEN {self.kitchen} USING {self.strategy}"
        if self.costs.name is not None:
            head += f" COSTS {self.costs.name}"
        tree = self.task_tree
        if tree is None:
            return "\n".join((
                f"{head}: not found",
                f"  missing: {', '.join(map(str, self.missing)) or 'nothing'}",
                f"  adding {', '.join(map(str, self.additions))} to the kitchen would make it",
            ))
        proof = ", proven optimal" if tree.proven_optimal else ""
        if not tree.units:
            return f"{head}: found, 0 steps (the goal is in the kitchen)"
        lines = [f"{head}: found, {counted(len(tree), 'step')}, cost {number_text(tree.cost)}{proof}"]
        lines.extend(f"  {number}. {step_command(unit, self.level)}"
                     for number, unit in enumerate(tree.units, 1))
        return "\n".join(lines)


@dataclass(frozen=True, slots=True)
class SimulateResult(StatementResult):
    """A retrieval run in simulation: ``make`` is the retrieval, ``run`` the simulation (None if not found)."""

    kind: ClassVar[str] = "simulate"
    make: MakeResult | None = None
    run: SimulationRun | None = None

    @property
    def task_tree(self) -> TaskTree | None:
        return self.make.task_tree

    @property
    def found(self) -> bool:
        return self.make.found

    @property
    def missing(self) -> tuple[ObjectNode, ...]:
        return self.make.missing

    @property
    def additions(self) -> tuple[ObjectNode, ...]:
        return self.make.additions

    def _fields(self) -> dict:
        return {**self.make._fields(), "simulation": None if self.run is None else self.run.to_dict()}

    def to_text(self) -> str:
        from foonql.sim import format_run

        text = self.make.to_text()
        return text if self.run is None else f"{text}\n{format_run(self.run)}"


@dataclass(frozen=True, slots=True)
class ShowResult(StatementResult):
    """Rows of ``SHOW``: units (``what == "units"``) or labels; ``matched`` before ``LIMIT``."""

    kind: ClassVar[str] = "show"
    what: str = "units"
    rows: tuple = ()
    matched: int = 0

    @property
    def count(self) -> int:
        return len(self.rows)

    def _fields(self) -> dict:
        rows = ([unit_json(unit, sources=True) for unit in self.rows] if self.what == "units"
                else list(self.rows))
        return {"what": self.what, "count": self.count, "matched": self.matched, "rows": rows}

    def to_text(self) -> str:
        lines = [f"SHOW {self.what.upper()}: {self.count} of {self.matched}"]
        if self.what == "units":
            lines.extend(f"  {number}. {step_command(unit)}  [{', '.join(sorted(unit.sources))}]"
                         for number, unit in enumerate(self.rows, 1))
        else:
            lines.extend(f"  {label}" for label in self.rows)
        return "\n".join(lines)


@dataclass(frozen=True, slots=True)
class CentralityResult(StatementResult):
    kind: ClassVar[str] = "centrality"
    measure: str = ""
    level: int = 1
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
    kind: ClassVar[str] = "frequency"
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
    kind: ClassVar[str] = "projection"
    summary: dict = field(default_factory=dict)
    files: tuple[str, ...] = ()

    def _fields(self) -> dict:
        return {**self.summary, "files": list(self.files)}

    def to_text(self) -> str:
        values = ", ".join(f"{name} {number_text(value) if isinstance(value, float) else value}"
                           for name, value in self.summary.items())
        written = f"\n  wrote {', '.join(self.files)}" if self.files else ""
        return f"PROJECTION: {values}{written}"


@dataclass(frozen=True, slots=True)
class ExportResult(StatementResult):
    kind: ClassVar[str] = "export"
    format: str = ""
    path: str = ""

    def _fields(self) -> dict:
        return {"format": self.format, "path": self.path}

    def to_text(self) -> str:
        return f"EXPORT {self.format}: wrote {self.path}"


@dataclass(frozen=True, slots=True)
class StatsResult(StatementResult):
    kind: ClassVar[str] = "stats"
    counts: dict = field(default_factory=dict)

    def _fields(self) -> dict:
        return dict(self.counts)

    def to_text(self) -> str:
        return "\n".join(("STATS", *("  " + line for line in table_lines(("count", "value"),
                                                                        self.counts.items()))))


@dataclass(frozen=True, slots=True)
class SparqlResult(StatementResult):
    """A SPARQL query's answer: ``columns`` and ``rows`` (SELECT, or s/p/o of a CONSTRUCT),
    ``boolean`` (ASK), or an update run (``update`` True, no rows)."""

    kind: ClassVar[str] = "sparql"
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


@dataclass(frozen=True, slots=True)
class GenerateResult(StatementResult):
    """A generated trajectory (``trajectory`` holds every pose; the JSON a summary)."""

    kind: ClassVar[str] = "generate"
    trajectory: Trajectory | None = field(default=None, repr=False)
    path: str | None = None
    plot: str | None = None

    def _fields(self) -> dict:
        path = self.trajectory
        return {"motion": path.motion_type, "length": len(path), "lambda": path.lam,
                "constraints": {str(t): dict(pose) for t, pose in path.constraints.items()},
                "constraint_error": path.constraint_error(),
                "start": path.pose(1), "end": path.pose(len(path)), "csv": self.path, "plot": self.plot}

    def to_text(self) -> str:
        path = self.trajectory
        pose = ", ".join(f"{name}={value:.3f}" for name, value in path.pose(len(path)).items())
        lines = [f"GENERATE MOTION {path.motion_type}: {counted(len(path), 'step')}, largest constraint error "
                 f"{path.constraint_error():.2e}", f"  end pose: {pose}"]
        lines.extend(f"  wrote {written}" for written in (self.path, self.plot) if written)
        return "\n".join(lines)


@dataclass(frozen=True, slots=True)
class AssertResult(StatementResult):
    """A check of the result before: ``passed``, what was expected and what was ``found``."""

    kind: ClassVar[str] = "assert"
    passed: bool = False
    expected: str = ""
    found: str = ""

    def _fields(self) -> dict:
        return {"passed": self.passed, "expected": self.expected, "found": self.found}

    def to_text(self) -> str:
        return f"ASSERT {self.expected}: {'passed' if self.passed else 'FAILED'} ({self.found})"

    def failure(self) -> str:
        """``file:line:col: assertion failed: expected ..., found ...``."""
        return f"{self.statement.span}: assertion failed: expected {self.expected}, found {self.found}"
