"""``EXPORT PDDL FOR MAKE goal GIVEN kitchen [AT LEVEL n] TO "name.pddl" ;``: a planning task in PDDL.

The goal and the kitchen are resolved as ``MAKE`` resolves them (its compile
rule, so the same names, notation and errors); running writes the domain and
the problem of :func:`foonql.formats.pddl.pddl_for_goal` over the retrieval
index at the statement's level: ``name.pddl`` gives ``name_domain.pddl`` and
``name_problem.pddl``, another path a folder holding ``domain.pddl`` and
``problem.pddl``. It is the worked example of adding a statement in
``docs/foonql.md``.
"""

from __future__ import annotations

from dataclasses import dataclass
from pathlib import Path

from foonql.formats.pddl import pddl_for_goal, write_pddl
from foonql.query import ast
from foonql.query.context import QueryContext, Runtime
from foonql.query.results import StatementResult
from foonql.query.statements._base import Operation, StatementKind
from foonql.query.statements.make import MakeOp, compile_make
from foonql.wording import counted

__all__ = ["ExportPddlOp", "ExportPddlResult", "EXPORT_PDDL"]


@dataclass(frozen=True, slots=True)
class ExportPddlOp(Operation):
    """Write the planning task of ``make`` (its goal, kitchen and level) to ``path``."""

    kind = "export"
    make: MakeOp | None = None
    path: Path | None = None


@dataclass(frozen=True, slots=True)
class ExportPddlResult(StatementResult):
    """The files written, with how many operators (units) and kitchen objects the task has."""

    kind = "export"
    files: tuple[str, ...] = ()
    operators: int = 0
    kitchen_objects: int = 0
    solvable: bool = True

    def _fields(self) -> dict:
        return {"format": "pddl", "path": self.files[0], "files": list(self.files),
                "operators": self.operators, "kitchen_objects": self.kitchen_objects,
                "solvable": self.solvable}

    def to_text(self) -> str:
        text = (f"EXPORT pddl: wrote {' and '.join(self.files)} ({counted(self.operators, 'operator')}, "
                f"{counted(self.kitchen_objects, 'kitchen object')})")
        return text if self.solvable else f"{text}\n  note: the kitchen cannot make the goal: the problem has no plan"


def compile_export_pddl(node: ast.ExportPddl, ctx: QueryContext) -> ExportPddlOp:
    return ExportPddlOp(node, compile_make(node.make, ctx), ctx.output_path(node.path))


def run_export_pddl(op: ExportPddlOp, runtime: Runtime) -> ExportPddlResult:
    make = op.make
    task = pddl_for_goal(runtime.views.index(make.level), make.goal, make.kitchen.nodes, make.goal.label)
    domain, problem = write_pddl(task, op.path)  # its folder made
    solvable = bool(task.actions) or task.goal in task.init
    return ExportPddlResult(op.statement, (str(domain), str(problem)), len(task.actions), len(task.init),
                            solvable)


EXPORT_PDDL = StatementKind((ast.ExportPddl,), ExportPddlOp, compile_export_pddl, run_export_pddl,
                            ExportPddlResult)
