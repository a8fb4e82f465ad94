"""``COSTS name = table ;``, ``COSTS name FROM "file" ;``, and the cost tables ``MAKE ... COSTS`` uses.

A cost table prices each functional unit a retrieval may use: by motion type
(``{ "pour" = 2, chop = 0.5 }``, other motions 1), or ``BY SUCCESS RATE``
(the inverse of each unit's success rate). A table read from a file is read
when the statement runs (compiling opens no file) and checked as a written
one is.
"""

from __future__ import annotations

import dataclasses
import difflib
import json
import math
from dataclasses import dataclass, field
from pathlib import Path

from foonql.algorithms import CostSpec
from foonql.errors import ExecuteError, FoonqlError
from foonql.formats import read_cost_table
from foonql.model import FunctionalUnit, normalize_label
from foonql.query import ast
from foonql.query.context import QueryContext, Runtime
from foonql.query.render import number_text
from foonql.query.results import StatementResult
from foonql.query.statements._base import Operation, StatementKind

__all__ = ["CostTable", "DEFAULT_COSTS", "CostFileTable", "success_rate_cost", "cost_table_of",
           "costs_to_run", "CostsOp", "CostsResult", "COSTS"]


def success_rate_cost(unit: FunctionalUnit) -> float:
    """``1 / success_rate`` of the unit's motion, 1 without one (``COSTS BY SUCCESS RATE``).

    With each failed motion tried again until it succeeds, a motion that
    succeeds with probability ``p`` runs ``1 / p`` times on average, so the
    cost of a tree is the expected number of motions it runs.

    >>> from foonql.model import MotionNode
    >>> success_rate_cost(FunctionalUnit((), MotionNode("pour", success_rate=0.8), ()))
    1.25
    """
    rate = unit.motion.success_rate
    return 1.0 if rate is None else 1.0 / rate


@dataclass(frozen=True, slots=True)
class CostTable:
    """The unit costs a retrieval minimises: by motion type, or by success rate.

    ``name`` is the table's name, or the text written after ``COSTS`` (None:
    no ``COSTS``); it takes no part in equality, so equal tables share a
    retriever. ``motions`` are (motion type, cost) pairs sorted by motion
    type; other motions cost 1. ``by_success_rate`` prices each unit with
    :func:`success_rate_cost` instead.
    """

    name: str | None = field(default=None, compare=False)
    motions: tuple[tuple[str, float], ...] = ()
    by_success_rate: bool = False

    def spec(self) -> CostSpec:
        """The ``cost=`` of :class:`~foonql.algorithms.TaskTreeRetriever` (None: 1 per unit)."""
        return success_rate_cost if self.by_success_rate else dict(self.motions) or None

    def to_json(self) -> dict:
        """``{"name", "by": "motion" | "success rate", "table": {motion: cost}}``."""
        return {"name": self.name, "by": "success rate" if self.by_success_rate else "motion",
                "table": dict(self.motions)}


DEFAULT_COSTS = CostTable()
"""Every unit costs 1."""


@dataclass(frozen=True, slots=True)
class CostFileTable:
    """A cost table still to be read from ``path`` when the statement runs (``COSTS FROM "file"``)."""

    name: str
    path: Path
    node: ast.CostFile = field(repr=False)


def cost_table_of(node: ast.Costs | None, ctx: QueryContext, name: str | None = None) -> CostTable | CostFileTable:
    """The cost table ``node`` writes, named ``name`` (by default, as written)."""
    if node is None:
        return DEFAULT_COSTS
    if isinstance(node, ast.CostRef):
        tables = ctx.bindings.cost_tables
        if node.name not in tables:
            raise ctx.unknown_name("cost table", node, sorted(tables))
        table = tables[node.name]
        if table.by_success_rate:
            _check_success_rates(node, ctx)  # a LOAD since the table was named may have brought new rates
        return table if name is None else dataclasses.replace(table, name=name)
    name = ctx.source(node) if name is None else name
    if isinstance(node, ast.CostsBySuccessRate):
        _check_success_rates(node, ctx)
        return CostTable(name, by_success_rate=True)
    if isinstance(node, ast.CostFile):
        return CostFileTable(name, ctx.input_path(node.path, node), node)
    entries = [(entry.motion, entry.cost, entry) for entry in node.entries]
    motions = _checked(entries, ctx.views.motion_types(), "", lambda message, where: ctx.error(message, where))
    return CostTable(name, motions)


def _checked(entries, known: frozenset[str], prefix: str, fail) -> tuple[tuple[str, float], ...]:
    """(motion type, cost) pairs of ``entries`` checked against the ``known`` motion types."""
    motions: dict[str, float] = {}
    for motion, value, where in entries:
        label = normalize_label(motion)
        if isinstance(value, bool) or not isinstance(value, (int, float)) or not 0 <= value < math.inf:
            raise fail(f"{prefix}the cost of `{motion}` must be a number >= 0, got {json.dumps(value)}", where)
        if label in motions:
            raise fail(f"{prefix}`{motion}` is given twice", where)
        if label not in known:
            near = difflib.get_close_matches(label, sorted(known), n=3)
            hint = f"nearest known: {', '.join(near)}" if near else "none is close (SHOW MOTIONS lists them)"
            raise fail(f"{prefix}unknown motion type `{motion}`; {hint}", where)
        motions[label] = float(value)
    return tuple(sorted(motions.items()))


def _check_success_rates(node: ast.CostsBySuccessRate | ast.CostRef, ctx: QueryContext) -> None:
    """Every success rate of the knowledge base is a probability that is not 0; else an error at ``node``."""
    unit = ctx.views.improbable_unit()
    if unit is not None:
        raise ctx.error(f"BY SUCCESS RATE needs success rates in (0, 1]; the {unit.motion} unit of "
                        f"{', '.join(sorted(unit.sources))} has {unit.motion.success_rate:g}", node)


def costs_to_run(costs: CostTable | CostFileTable, runtime: Runtime) -> CostTable:
    """``costs`` ready for a retrieval: a table from a file read and checked now."""
    if isinstance(costs, CostTable):
        return costs
    node = costs.node
    if not costs.path.exists():
        raise ExecuteError(f"no such file or folder: `{node.path}`", node.span)
    runtime.read_from(costs.path)
    try:
        table = read_cost_table(costs.path)
    except (FoonqlError, OSError) as error:
        raise ExecuteError(f"cannot read the cost file: {str(error).splitlines()[0]}", node.span) from None
    entries = [(motion, value, node) for motion, value in table.items()]
    motions = _checked(entries, runtime.views.motion_types(), f"{node.path}: ",
                       lambda message, where: ExecuteError(message, where.span))
    return CostTable(costs.name, motions)


@dataclass(frozen=True, slots=True)
class CostsOp(Operation):
    """Name a cost table (names are lower-case)."""

    kind = "costs"
    name: str = ""
    costs: CostTable | CostFileTable = DEFAULT_COSTS


@dataclass(frozen=True, slots=True)
class CostsResult(StatementResult):
    """A named cost table; its JSON is :meth:`CostTable.to_json`."""

    kind = "costs"
    costs: CostTable = DEFAULT_COSTS

    def _fields(self) -> dict:
        return self.costs.to_json()

    def to_text(self) -> str:
        if self.costs.by_success_rate:
            return f"COSTS {self.costs.name}: 1 / success rate per unit (1 without one)"
        table = ", ".join(f"{motion} {number_text(cost)}" for motion, cost in self.costs.motions)
        return f"COSTS {self.costs.name}: {table or 'no motion type'}; other motions 1"


def compile_costs(node: ast.DefineCosts, ctx: QueryContext) -> CostsOp:
    return CostsOp(node, node.name, cost_table_of(node.value, ctx, node.name))


def run_costs(op: CostsOp, runtime: Runtime) -> CostsResult:
    table = costs_to_run(op.costs, runtime)
    runtime.bindings.cost_tables[op.name] = table
    return CostsResult(op.statement, table)


COSTS = StatementKind((ast.DefineCosts,), CostsOp, compile_costs, run_costs, CostsResult)
