"""``SHOW UNITS|OBJECTS|MOTIONS|STATES [WHERE condition] [LIMIT n] ;``: list what the knowledge base holds.

The conditions compile to Python predicates over the knowledge base's cached
network, not to SPARQL: a condition nests ``AND``/``OR``/``NOT``, ``LIKE``
patterns and object literals that compare states as sets, which would need
SPARQL text built per query, and testing the 2,212 units of FOON-111 in
Python takes about a millisecond. No user string reaches SPARQL text.

A test ``field = "value"`` names a motion type, a state, a source file or a
label; a value the knowledge base does not hold is an error that suggests
the nearest known one (``LIKE`` patterns are not checked: matching nothing is
an answer), and so is an object of ``HAS`` whose label no node has.
"""

from __future__ import annotations

import re
from collections.abc import Callable
from dataclasses import dataclass
from typing import TypeAlias

from foonql.model import FunctionalUnit, normalize_label
from foonql.query import ast
from foonql.query.context import QueryContext, Runtime, did_you_mean
from foonql.query.render import step_command, unit_json
from foonql.query.resolve import matches, object_node
from foonql.query.results import StatementResult
from foonql.query.statements._base import Operation, StatementKind

__all__ = ["UnitTest", "LabelTest", "ShowUnitsOp", "ShowLabelsOp", "ShowResult", "SHOW_UNITS", "SHOW_LABELS"]

UnitTest: TypeAlias = Callable[[FunctionalUnit], bool]
"""A compiled ``SHOW UNITS`` condition: does the unit pass?"""

LabelTest: TypeAlias = Callable[[str], bool]
"""A compiled ``SHOW OBJECTS|MOTIONS|STATES`` condition: does the label pass?"""

_FIELD_NAMES = {"motion": "motion type", "state": "state", "source": "source file",
                "objects": "object", "motions": "motion type", "states": "state"}


@dataclass(frozen=True, slots=True)
class ShowUnitsOp(Operation):
    """List the units that pass ``test`` (all when None), at most ``limit``."""

    kind = "show"
    test: UnitTest | None = None
    limit: int | None = None


@dataclass(frozen=True, slots=True)
class ShowLabelsOp(Operation):
    """List the object, motion or state labels that pass ``test``, at most ``limit``."""

    kind = "show"
    what: str = "objects"
    test: LabelTest | None = None
    limit: int | None = None


@dataclass(frozen=True, slots=True)
class ShowResult(StatementResult):
    """Rows of ``SHOW``: units (``what == "units"``) or labels; ``matched`` before ``LIMIT``."""

    kind = "show"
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


def _condition(node: ast.Condition, leaf: Callable[[ast.Node], Callable]) -> Callable:
    if isinstance(node, ast.Not):
        operand = _condition(node.operand, leaf)
        return lambda value: not operand(value)
    if isinstance(node, (ast.And, ast.Or)):
        operands = tuple(_condition(operand, leaf) for operand in node.operands)
        combine = all if isinstance(node, ast.And) else any
        return lambda value: combine(operand(value) for operand in operands)
    return leaf(node)


def _matcher(operator: str, value: str) -> Callable[[str], bool]:
    """``= value`` (labels compared normalised) or ``LIKE pattern`` (``%``, ``_``; any case)."""
    if operator == "=":
        wanted = normalize_label(value)
        return lambda text: normalize_label(text) == wanted
    pattern = "".join(".*" if char == "%" else "." if char == "_" else re.escape(char) for char in value)
    compiled = re.compile(pattern, re.IGNORECASE | re.DOTALL)
    return lambda text: compiled.fullmatch(text) is not None


def _known(field: str, ctx: QueryContext) -> frozenset[str]:
    views = ctx.views
    return {"motion": views.motion_types, "motions": views.motion_types, "state": views.state_labels,
            "states": views.state_labels, "objects": views.object_labels, "source": views.sources}[field]()


def _check_value(node: ast.FieldTest, field: str, ctx: QueryContext) -> None:
    """An ``=`` test on a value the knowledge base does not hold: an error with the nearest one."""
    if node.operator != "=":
        return
    known = _known(field, ctx)
    value = normalize_label(node.value) if field != "source" else node.value
    if value not in known:
        what = _FIELD_NAMES[field]
        listing = "SHOW UNITS lists the sources" if field == "source" else f"SHOW {what.split()[0].upper()}S lists them"
        hint = did_you_mean(value, known, what) or f"; none is close ({listing})"
        raise ctx.error(f"no {what} of the knowledge base is `{node.value}`{hint}", node)


def _unit_test(node: ast.FieldTest | ast.HasTest, ctx: QueryContext) -> UnitTest:
    if isinstance(node, ast.HasTest):
        pattern = object_node(node.item)
        if pattern.label not in ctx.views.object_labels():
            hint = did_you_mean(pattern.label, ctx.views.object_labels(), "object")
            raise ctx.error(f"no object of the knowledge base is labelled `{node.item.label}`{hint}", node.item)
        if node.side == "input":
            return lambda unit: any(matches(pattern, item) for item in unit.input_nodes)
        return lambda unit: any(matches(pattern, item) for item in unit.output_nodes)
    _check_value(node, node.field, ctx)
    match = _matcher(node.operator, node.value)
    if node.field == "motion":
        return lambda unit: match(unit.motion.motion_type)
    if node.field == "source":
        return lambda unit: any(match(source) for source in unit.sources)
    return lambda unit: any(match(state.label) for item in (*unit.input_nodes, *unit.output_nodes)
                            for state in item.states)


def compile_show_units(node: ast.ShowUnits, ctx: QueryContext) -> ShowUnitsOp:
    test = None if node.where is None else _condition(node.where, lambda leaf: _unit_test(leaf, ctx))
    return ShowUnitsOp(node, test, node.limit)


def compile_show_labels(node: ast.ShowLabels, ctx: QueryContext) -> ShowLabelsOp:
    def leaf(test: ast.FieldTest) -> LabelTest:
        _check_value(test, node.kind, ctx)
        return _matcher(test.operator, test.value)
    return ShowLabelsOp(node, node.kind, None if node.where is None else _condition(node.where, leaf), node.limit)


def run_show_units(op: ShowUnitsOp, runtime: Runtime) -> ShowResult:
    units = [unit for unit in runtime.views.network() if op.test is None or op.test(unit)]
    return ShowResult(op.statement, "units", tuple(units[:op.limit]), len(units))


def run_show_labels(op: ShowLabelsOp, runtime: Runtime) -> ShowResult:
    views = runtime.views
    labels = {"motions": views.motion_types, "objects": views.object_labels, "states": views.state_labels}[op.what]()
    chosen = sorted(label for label in labels if op.test is None or op.test(label))
    return ShowResult(op.statement, op.what, tuple(chosen[:op.limit]), len(chosen))


SHOW_UNITS = StatementKind((ast.ShowUnits,), ShowUnitsOp, compile_show_units, run_show_units, ShowResult)
SHOW_LABELS = StatementKind((ast.ShowLabels,), ShowLabelsOp, compile_show_labels, run_show_labels, ShowResult)
