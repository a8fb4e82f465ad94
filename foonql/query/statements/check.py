"""``ASSERT check ;``: a check of the result of the statement before it.

A failed assertion is a result (``passed`` False), not an error, so that
``foonql test`` can report every one.
"""

from __future__ import annotations

from collections.abc import Callable
from dataclasses import dataclass, field

from foonql.model import ObjectNode, normalize_label
from foonql.query import ast
from foonql.query.context import QueryContext, Runtime
from foonql.query.render import render_object
from foonql.query.resolve import matches, object_node
from foonql.query.results import StatementResult
from foonql.query.statements._base import Operation, StatementKind
from foonql.query.tokens import quote_string
from foonql.wording import counted

__all__ = ["AssertOp", "AssertResult", "ASSERT"]

_TREE_CHECKS = (ast.AssertFound, ast.AssertUsesMotion, ast.AssertUsesObject)
_ROWS = ("show", "centrality", "frequency", "sparql")
_OPERATORS: dict[str, Callable[[float, float], bool]] = {
    "=": lambda a, b: a == b, "!=": lambda a, b: a != b, "<": lambda a, b: a < b,
    "<=": lambda a, b: a <= b, ">": lambda a, b: a > b, ">=": lambda a, b: a >= b,
}


@dataclass(frozen=True, slots=True)
class AssertOp(Operation):
    """Check the result of the statement before (``subject``).

    ``item`` is the object pattern of ``USES OBJECT`` (None otherwise).
    """

    kind = "assert"
    subject: StatementResult | None = field(default=None, repr=False)
    item: ObjectNode | None = None


@dataclass(frozen=True, slots=True)
class AssertResult(StatementResult):
    """A check of the result before: ``passed``, what was expected and what was ``found``."""

    kind = "assert"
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


def compile_assert(node: ast.Check, ctx: QueryContext) -> AssertOp:
    subject = ctx.bindings.last
    if subject is None:
        raise ctx.error("ASSERT checks the result of the statement before it, and there is none", node)
    if isinstance(node, _TREE_CHECKS) or (isinstance(node, ast.AssertMeasure) and node.measure != "count"):
        if subject.kind not in ("make", "simulate"):
            raise ctx.error(f"this ASSERT checks a task tree, but the statement before is {subject.kind}", node)
    elif subject.kind not in _ROWS:
        raise ctx.error(f"ASSERT COUNT checks the rows of {', '.join(_ROWS)}, "
                        f"but the statement before is {subject.kind}", node)
    item = object_node(node.item) if isinstance(node, ast.AssertUsesObject) else None
    return AssertOp(node, subject, item)


def _uses(subject, check: ast.Check, item: ObjectNode | None) -> bool:
    units = () if subject.task_tree is None else subject.task_tree.units
    if isinstance(check, ast.AssertUsesMotion):
        wanted = normalize_label(check.motion)
        return any(unit.motion.motion_type == wanted for unit in units)
    return any(matches(item, node) for unit in units for node in (*unit.input_nodes, *unit.output_nodes))


def _expectation(check: ast.Check, item: ObjectNode | None) -> str:
    """What an ASSERT expects, as FoonQL would write it."""
    if isinstance(check, ast.AssertFound):
        return "FOUND" if check.found else "NOT FOUND"
    if isinstance(check, ast.AssertMeasure):
        return f"{check.measure.upper()} {check.operator} {check.value:g}"
    uses = "USES" if check.present else "NOT USES"
    if isinstance(check, ast.AssertUsesMotion):
        return f"{uses} MOTION {quote_string(check.motion)}"
    return f"{uses} OBJECT {render_object(item)}"


def _tree_found(subject) -> str:
    tree = subject.task_tree
    if tree is None:
        return "no task tree (missing: " + ", ".join(map(render_object, subject.missing)) + ")"
    return f"a task tree of {counted(len(tree), 'step')}"


def run_assert(op: AssertOp, runtime: Runtime) -> AssertResult:
    check, subject = op.statement, op.subject
    if isinstance(check, ast.AssertFound):
        passed = subject.found == check.found
        found = _tree_found(subject)
    elif isinstance(check, ast.AssertMeasure):
        value: float | None = None
        if check.measure == "count":
            value = subject.count
            found = counted(value, "row")
        elif subject.task_tree is None:
            found = _tree_found(subject)
        elif check.measure == "steps":
            value = len(subject.task_tree)
            found = counted(value, "step")
        else:
            value = subject.task_tree.cost
            found = f"cost {value:g}"
        passed = value is not None and _OPERATORS[check.operator](value, check.value)
    else:
        used = _uses(subject, check, op.item)
        passed = subject.found and used == check.present
        what = (f"motion {quote_string(check.motion)}" if isinstance(check, ast.AssertUsesMotion)
                else render_object(op.item))
        found = (_tree_found(subject) if not subject.found
                 else f"the task tree {'uses' if used else 'does not use'} {what}")
    return AssertResult(op.statement, passed, _expectation(check, op.item), found)


ASSERT = StatementKind((ast.AssertFound, ast.AssertMeasure, ast.AssertUsesMotion, ast.AssertUsesObject),
                       AssertOp, compile_assert, run_assert, AssertResult)
