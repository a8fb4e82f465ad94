"""Compile one FoonQL statement into an operation of :mod:`foonql.query.plan`.

Compiling resolves every name against the session's state just before the
statement runs (a ``LOAD`` or ``KITCHEN`` earlier in the script is already
done): kitchens become sets of object nodes, object literals
:class:`~foonql.model.ObjectNode` values, goals the knowledge base's nodes
(:mod:`foonql.query.resolve`), paths are taken relative to the script's
folder, and options are checked. Errors are
:class:`~foonql.errors.CompileError` (or its
:class:`~foonql.errors.UnknownObjectError`) at the span of what is wrong, so
they read ``file:line:col: message`` with the line quoted under a caret.

The ``SHOW`` conditions compile to Python predicates over the knowledge base's
cached network (``kb.network()``, read once per store change), not to SPARQL:
a condition nests ``AND``/``OR``/``NOT``, ``LIKE`` patterns and object
literals that compare states as sets, which would need SPARQL text built per
query, and testing the 2,212 units of FOON-111 in Python takes about a
millisecond. No user string reaches SPARQL text on either path.
"""

from __future__ import annotations

import dataclasses
import difflib
import json
import math
import re
from collections.abc import Callable
from pathlib import Path
from typing import TYPE_CHECKING

from foonql import kb as knowledge
from foonql.analysis.plots import check_figure_path
from foonql.errors import CompileError, FoonFormatError, FoonqlError, MotionError, Span
from foonql.formats import parse_foon, parse_foon_json
from foonql.model import FunctionalUnit, ObjectNode, State, normalize_label
from foonql.motion import DEGREES, default_library
from foonql.motion.generate import check_constraints
from foonql.query import ast, plan
from foonql.query.grammar import quote_string
from foonql.query.resolve import matches
from foonql.rdf.sparql_kind import sparql_is_update

if TYPE_CHECKING:
    from foonql.query.execute import Workspace

__all__ = ["DEFAULT_STRATEGY", "DEFAULT_LEVEL", "compile_statement", "object_node", "read_kitchen_file",
           "read_cost_file"]

DEFAULT_STRATEGY = "optimal"
DEFAULT_LEVEL = 3
_ANALYSIS_LEVEL = 1
_TOP = 10
_LAMBDA = 1e-6
_TREE_CHECKS = (ast.AssertFound, ast.AssertUsesMotion, ast.AssertUsesObject)
_ROWS = ("show", "centrality", "frequency", "sparql")


def object_node(literal: ast.ObjectLiteral) -> ObjectNode:
    """The object node an object literal writes (labels normalised, states as a set)."""
    return ObjectNode(literal.label, tuple(State(state.label, frozenset(state.ingredients), state.related)
                                           for state in literal.states))


class _Compiler:
    """Compiles the statements of one script text against a workspace."""

    def __init__(self, workspace: Workspace, text: str):
        self.workspace = workspace
        self.text = text

    def error(self, message: str, node: ast.Node) -> CompileError:
        return CompileError(message, node.span, self.text)

    def source(self, node: ast.Node) -> str:
        """What the script wrote for ``node``, on one line."""
        return " ".join(self.text[node.span.start:node.span.end].split())

    def path(self, written: str, node: ast.Node, must_exist: bool = False) -> Path:
        path = Path(written)
        path = path if path.is_absolute() else self.workspace.base_dir / path
        if must_exist and not path.exists():
            raise self.error(f"no such file or folder: {written}", node)
        return path

    def read(self, written: str, node: ast.Node, reader: Callable[[Path], object], what: str):
        """What ``reader`` reads from the file at ``written``; its failure at ``node``."""
        path = self.path(written, node, must_exist=True)
        try:
            return reader(path)
        except (FoonqlError, OSError) as error:
            raise self.error(f"cannot read the {what} file: {str(error).splitlines()[0]}", node) from None

    def unknown(self, what: str, ref: ast.KitchenRef | ast.CostRef, known: list[str]) -> CompileError:
        """The error of a name that ``known`` (the names defined) does not hold."""
        near = difflib.get_close_matches(ref.name, known, n=1)
        hint = f"did you mean `{near[0]}`?" if near else f"known: {', '.join(known) or 'none'}"
        return self.error(f"unknown {what} `{ref.name}`; {hint}", ref)

    def figure(self, written: str | None, node: ast.Node) -> Path | None:
        if written is None:
            return None
        try:
            return check_figure_path(self.path(written, node))
        except FoonqlError as error:
            raise self.error(str(error), node) from None

    # -- kitchens -------------------------------------------------------------

    def kitchen(self, expr: ast.KitchenExpr) -> plan.Kitchen:
        if isinstance(expr, ast.KitchenRef):
            return self.named_kitchen(expr)
        return self.new_kitchen(self.source(expr), self.kitchen_nodes(expr))

    def new_kitchen(self, name: str, nodes: frozenset[ObjectNode]) -> plan.Kitchen:
        unknown = nodes - self.workspace.vocabulary().node_set  # set operations reuse stored hashes
        return plan.Kitchen(name, nodes, tuple(sorted(unknown, key=str)))

    def named_kitchen(self, ref: ast.KitchenRef) -> plan.Kitchen:
        if ref.name == ast.DEFAULT_KITCHEN:
            return plan.Kitchen(ref.name, self.workspace.default_kitchen())
        kitchens = self.workspace.kitchens
        if ref.name not in kitchens:
            raise self.unknown("kitchen", ref, [ast.DEFAULT_KITCHEN, *sorted(kitchens)])
        return kitchens[ref.name]

    def kitchen_nodes(self, expr: ast.KitchenExpr) -> frozenset[ObjectNode]:
        if isinstance(expr, ast.KitchenLiteral):
            return frozenset(object_node(item) for item in expr.items)
        if isinstance(expr, ast.KitchenRef):
            return self.named_kitchen(expr).nodes
        left = self.kitchen_nodes(expr.left)
        if expr.operator == "+":
            return left | self.kitchen_nodes(expr.right)
        if isinstance(expr.right, ast.KitchenLiteral):
            patterns = [object_node(item) for item in expr.right.items]
            return left - frozenset(node for node in left if any(matches(p, node) for p in patterns))
        return left - self.kitchen_nodes(expr.right)

    # -- cost tables --------------------------------------------------------------

    def costs(self, node: ast.Costs | None, name: str | None = None) -> plan.CostTable:
        """The cost table ``node`` writes, named ``name`` (by default, as written)."""
        if node is None:
            return plan.DEFAULT_COSTS
        if isinstance(node, ast.CostRef):
            tables = self.workspace.cost_tables
            if node.name not in tables:
                raise self.unknown("cost table", node, sorted(tables))
            table = tables[node.name]
            if table.by_success_rate:
                self.check_success_rates(node)  # a LOAD since the table was named may have brought new rates
            return table if name is None else dataclasses.replace(table, name=name)
        name = self.source(node) if name is None else name
        if isinstance(node, ast.CostsBySuccessRate):
            self.check_success_rates(node)
            return plan.CostTable(name, by_success_rate=True)
        if isinstance(node, ast.CostFile):
            table = self.read(node.path, node, read_cost_file, "cost")
            entries = [(motion, value, node, f"{node.path}: ") for motion, value in table.items()]
        else:
            entries = [(entry.motion, entry.cost, entry, "") for entry in node.entries]
        known = self.workspace.motion_types()
        motions: dict[str, float] = {}
        for motion, value, where, prefix in entries:
            label = normalize_label(motion)
            if isinstance(value, bool) or not isinstance(value, (int, float)) or not 0 <= value < math.inf:
                raise self.error(f"{prefix}the cost of `{motion}` must be a number >= 0, got {json.dumps(value)}",
                                 where)
            if label in motions:
                raise self.error(f"{prefix}`{motion}` is given twice", where)
            if label not in known:
                near = difflib.get_close_matches(label, sorted(known), n=3)
                hint = f"nearest known: {', '.join(near)}" if near else "none is close (SHOW MOTIONS lists them)"
                raise self.error(f"{prefix}unknown motion type `{motion}`; {hint}", where)
            motions[label] = float(value)
        return plan.CostTable(name, tuple(sorted(motions.items())))

    def check_success_rates(self, node: ast.CostsBySuccessRate | ast.CostRef) -> None:
        """Every success rate of the knowledge base is a probability that is not 0; else an error at ``node``."""
        unit = self.workspace.improbable_unit()
        if unit is not None:
            raise self.error(f"BY SUCCESS RATE needs success rates in (0, 1]; the {unit.motion} unit of "
                             f"{', '.join(sorted(unit.sources))} has {unit.motion.success_rate:g}", node)

    # -- statements -------------------------------------------------------------

    def load(self, node: ast.Load) -> plan.LoadOp:
        if not node.dataset:
            return plan.LoadOp(node, tuple(self.path(path, node, must_exist=True) for path in node.paths))
        unknown = [name for name in node.paths if name not in knowledge.DATASET_NAMES]
        if unknown:
            raise self.error(f"no dataset named {quote_string(unknown[0])}; foonql ships "
                             f"{', '.join(map(quote_string, knowledge.DATASET_NAMES))}", node)
        return plan.LoadOp(node, tuple(knowledge.dataset_dir(name) for name in node.paths))

    def define_kitchen(self, node: ast.DefineKitchen) -> plan.KitchenOp:
        return plan.KitchenOp(node, node.name, self.new_kitchen(node.name, self.kitchen_nodes(node.value)))

    def read_kitchen(self, node: ast.ReadKitchen) -> plan.KitchenOp:
        nodes = self.read(node.path, node, read_kitchen_file, "kitchen")
        return plan.KitchenOp(node, node.name, self.new_kitchen(node.name, nodes))

    def define_costs(self, node: ast.DefineCosts) -> plan.CostsOp:
        return plan.CostsOp(node, node.name, self.costs(node.value, node.name))

    def make(self, node: ast.Make) -> plan.MakeOp:
        level = DEFAULT_LEVEL if node.level is None else node.level
        vocabulary = self.workspace.vocabulary()
        goal = node.goal
        if isinstance(goal, ast.Phrase):
            resolved = vocabulary.resolve_phrase(goal.text, span=goal.span, text=self.text)
        else:
            resolved = vocabulary.resolve_object(object_node(goal), level, written=self.source(goal),
                                                 span=goal.span, text=self.text)
        return plan.MakeOp(node, resolved, self.source(goal), self.kitchen(node.kitchen),
                           node.strategy or DEFAULT_STRATEGY, level, self.costs(node.costs))

    def simulate(self, node: ast.Simulate) -> plan.SimulateOp:
        if node.frames is not None:
            frames = self.path(node.frames, node)
        elif self.workspace.frames_dir is not None:
            frames = self.workspace.frames_dir / f"line-{node.span.line}"
        else:
            frames = None
        return plan.SimulateOp(node, self.make(node.make), node.seed or 0, frames)

    def show_units(self, node: ast.ShowUnits) -> plan.ShowUnitsOp:
        return plan.ShowUnitsOp(node, None if node.where is None else self.condition(node.where, _unit_test),
                                node.limit)

    def show_labels(self, node: ast.ShowLabels) -> plan.ShowLabelsOp:
        test = None if node.where is None else self.condition(node.where, _label_test)
        return plan.ShowLabelsOp(node, node.kind, test, node.limit)

    def condition(self, node: ast.Condition, leaf: Callable[[ast.Node], Callable]) -> Callable:
        if isinstance(node, ast.Not):
            operand = self.condition(node.operand, leaf)
            return lambda value: not operand(value)
        if isinstance(node, (ast.And, ast.Or)):
            operands = tuple(self.condition(operand, leaf) for operand in node.operands)
            combine = all if isinstance(node, ast.And) else any
            return lambda value: combine(operand(value) for operand in operands)
        return leaf(node)

    def centrality(self, node: ast.Centrality) -> plan.CentralityOp:
        return plan.CentralityOp(node, node.measure, node.level or _ANALYSIS_LEVEL,
                                 _TOP if node.top is None else node.top, node.bottom or 0,
                                 self.figure(node.plot, node))

    def frequency(self, node: ast.Frequency) -> plan.FrequencyOp:
        if node.level not in (None, _ANALYSIS_LEVEL):
            raise self.error(f"FREQUENCY counts labels (level {_ANALYSIS_LEVEL}); "
                             f"AT LEVEL {node.level} does not apply", node)
        return plan.FrequencyOp(node, node.kind, _TOP if node.top is None else node.top, node.bottom or 0,
                                self.figure(node.plot, node))

    def projection(self, node: ast.Projection) -> plan.ProjectionOp:
        path = None if node.path is None else self.path(node.path, node)
        return plan.ProjectionOp(node, node.level or _ANALYSIS_LEVEL, path)

    def export(self, node: ast.Export) -> plan.ExportOp:
        return plan.ExportOp(node, node.format, self.path(node.path, node))

    def stats(self, node: ast.Stats) -> plan.StatsOp:
        return plan.StatsOp(node)

    def sparql(self, node: ast.Sparql) -> plan.SparqlOp:
        update = sparql_is_update(node.query)
        if update is None:
            raise self.error("the text is neither a SPARQL query nor a SPARQL update", node)
        if update and not self.workspace.writable:
            raise self.error("this SPARQL text is an update, and the session is read-only "
                             "(open it writable: `foonql run --writable`)", node)
        return plan.SparqlOp(node, node.query, update)

    def generate(self, node: ast.GenerateMotion) -> plan.GenerateOp:
        library = default_library()
        model = library.get(node.motion)
        if model is None:
            raise self.error(library.missing_reason(node.motion), node)
        constraints: dict[int, dict[str, float]] = {}
        for constraint in node.constraints:
            if not 1 <= constraint.time <= model.length:
                raise self.error(f"time step {constraint.time} is outside 1..{model.length} "
                                 f"(the {model.motion_type} model's length)", constraint)
            pose = constraints.setdefault(constraint.time, {})
            for value in constraint.values:
                if value.degree not in DEGREES:
                    near = difflib.get_close_matches(value.degree, DEGREES, n=1)
                    hint = f"; did you mean `{near[0]}`?" if near else ""
                    raise self.error(f"unknown degree `{value.degree}`; the degrees are "
                                     f"{', '.join(DEGREES)}{hint}", value)
                if value.degree in pose:
                    raise self.error(f"`{value.degree}` is given twice at time step {constraint.time}", value)
                pose[value.degree] = value.value
        lam = _LAMBDA if node.regularization is None else node.regularization
        if not lam > 0:
            raise self.error(f"LAMBDA must be greater than 0, got {lam:g}", node)
        try:
            check_constraints(constraints, model.length)
        except MotionError as error:
            raise self.error(str(error), node) from None
        path = None if node.path is None else self.path(node.path, node)
        return plan.GenerateOp(node, model.motion_type, constraints, lam, path, self.figure(node.plot, node))

    def check(self, node: ast.Check) -> plan.AssertOp:
        subject = self.workspace.last
        if subject is None:
            raise self.error("ASSERT checks the result of the statement before it, and there is none", node)
        if isinstance(node, _TREE_CHECKS) or (isinstance(node, ast.AssertMeasure) and node.measure != "count"):
            if subject.kind not in ("make", "simulate"):
                raise self.error(f"this ASSERT checks a task tree, but the statement before is {subject.kind}",
                                 node)
        elif subject.kind not in _ROWS:
            raise self.error(f"ASSERT COUNT checks the rows of {', '.join(_ROWS)}, "
                             f"but the statement before is {subject.kind}", node)
        item = object_node(node.item) if isinstance(node, ast.AssertUsesObject) else None
        return plan.AssertOp(node, subject, item)


def read_kitchen_file(path: Path) -> frozenset[ObjectNode]:
    """The object nodes of a kitchen file: FOON text object lines, or JSON.

    A text file holds ``O`` lines, each followed by its ``S`` lines, as in a
    FOON file (``//`` lines and ``#`` comments may come between them, motion
    lines may not). A ``.json`` file holds a list of objects in the FOON JSON
    notation (``{"label": "salt", "states": [{"label": "in", "related":
    "shaker"}]}``), or ``{"objects": [...]}``.

    Raises
    ------
    FoonFormatError
        Naming the file, line and column (text) or the JSON path of the bad value.
    """
    text = path.read_text(encoding="utf-8-sig")
    if path.suffix.lower() == ".json":
        document = _json_document(text, path)
        objects = document.get("objects") if isinstance(document, dict) else document
        unit = {"inputs": objects, "motion": {"type": "kitchen"}, "outputs": []}
        units = parse_foon_json({"format": "foon", "version": 1, "units": [unit]}, path.name).units
    else:
        lines = text.splitlines()
        for number, line in enumerate(lines, 1):
            if line.lstrip().startswith("M"):
                offset = sum(len(row) + 1 for row in lines[:number - 1])
                raise FoonFormatError("a kitchen file holds object lines (O, S), not motion lines",
                                      Span.at(text, offset, offset + 1, path.name), text)
        blanked = "\n".join("" if line.strip() == "//" else line for line in lines)
        units = parse_foon(f"{blanked}\nM\tkitchen\n", path.name, strict=True).units
    return frozenset(units[0].input_nodes) if units else frozenset()


def read_cost_file(path: Path) -> dict[str, object]:
    """The JSON object of a cost file, motion type -> cost (the compiler checks the costs).

    Raises
    ------
    FoonFormatError
        When the file is not JSON, or not a JSON object.
    """
    text = path.read_text(encoding="utf-8-sig")
    table = _json_document(text, path)
    if not isinstance(table, dict):
        raise FoonFormatError("a cost file holds a JSON object of motion type -> cost",
                              Span.at(text, 0, 1, path.name), text)
    return table


def _json_document(text: str, path: Path) -> object:
    try:
        return json.loads(text)
    except json.JSONDecodeError as error:
        raise FoonFormatError(f"invalid JSON: {error.msg}",
                              Span.at(text, error.pos, error.pos + 1, path.name), text) from None


def _matcher(operator: str, value: str) -> Callable[[str], bool]:
    """``= value`` (labels compared normalised) or ``LIKE pattern`` (``%``, ``_``; any case)."""
    if operator == "=":
        wanted = normalize_label(value)
        return lambda text: normalize_label(text) == wanted
    pattern = "".join(".*" if char == "%" else "." if char == "_" else re.escape(char) for char in value)
    compiled = re.compile(pattern, re.IGNORECASE | re.DOTALL)
    return lambda text: compiled.fullmatch(text) is not None


def _unit_test(node: ast.FieldTest | ast.HasTest) -> plan.UnitTest:
    if isinstance(node, ast.HasTest):
        pattern = object_node(node.item)
        if node.side == "input":
            return lambda unit: any(matches(pattern, item) for item in unit.input_nodes)
        return lambda unit: any(matches(pattern, item) for item in unit.output_nodes)
    match = _matcher(node.operator, node.value)
    if node.field == "motion":
        return lambda unit: match(unit.motion.motion_type)
    if node.field == "source":
        return lambda unit: any(match(source) for source in unit.sources)
    return lambda unit: any(match(state.label) for state in _states(unit))


def _states(unit: FunctionalUnit):
    return (state for item in (*unit.input_nodes, *unit.output_nodes) for state in item.states)


def _label_test(node: ast.FieldTest) -> plan.LabelTest:
    return _matcher(node.operator, node.value)


_RULES: dict[type, Callable] = {
    ast.Load: _Compiler.load,
    ast.DefineKitchen: _Compiler.define_kitchen,
    ast.ReadKitchen: _Compiler.read_kitchen,
    ast.DefineCosts: _Compiler.define_costs,
    ast.Make: _Compiler.make,
    ast.Simulate: _Compiler.simulate,
    ast.ShowUnits: _Compiler.show_units,
    ast.ShowLabels: _Compiler.show_labels,
    ast.Centrality: _Compiler.centrality,
    ast.Frequency: _Compiler.frequency,
    ast.Projection: _Compiler.projection,
    ast.Export: _Compiler.export,
    ast.Stats: _Compiler.stats,
    ast.Sparql: _Compiler.sparql,
    ast.GenerateMotion: _Compiler.generate,
    ast.AssertFound: _Compiler.check,
    ast.AssertMeasure: _Compiler.check,
    ast.AssertUsesMotion: _Compiler.check,
    ast.AssertUsesObject: _Compiler.check,
}


def compile_statement(statement: ast.Statement, workspace: Workspace, text: str = "") -> plan.Operation:
    """Compile one statement against the session's current state.

    Parameters
    ----------
    statement : ast.Statement
        A node of :func:`foonql.query.parse_query`'s script.
    workspace : Workspace
        The session's knowledge base, kitchens and previous result.
    text : str
        The script text, quoted by errors.

    Raises
    ------
    CompileError
        Unknown kitchens, cost tables, motions or degrees, bad costs or options, a SPARQL update in
        a read-only session, a file that is missing or cannot be read.
    UnknownObjectError
        A goal that names no object node, or several.
    """
    return _RULES[type(statement)](_Compiler(workspace, text), statement)
