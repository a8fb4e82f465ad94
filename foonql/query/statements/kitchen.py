"""``KITCHEN name = kitchen-expression ;`` and ``KITCHEN name FROM "file" ;``, and kitchen expressions.

A kitchen is a set of object nodes. One rule says what an object written in a
kitchen set stands for, on either side of ``+`` and ``-``: written in full, as
a node of the knowledge base is, it names **that node**; written with fewer
states, or as a label alone, it names **every node it matches** (same label,
every state written present, a state's written ingredients among the
node's: :func:`~foonql.query.resolve.matches`). So ``kitchen + { "knife" }``
adds every knife the knowledge base knows, as ``kitchen - { "knife" }``
removes them all, and ``{ "tomato" (whole) }`` is the whole tomato, not also
the whole tomato already on the cutting board. An object that names no node
is kept as written, and the result lists it as ``unknown`` (it can never
match a unit). A named kitchen stands for exactly its nodes. An object of a
kitchen file follows the same rule.
"""

from __future__ import annotations

from dataclasses import dataclass
from pathlib import Path

from foonql.errors import ExecuteError, FoonqlError
from foonql.formats import read_kitchen
from foonql.model import ObjectNode
from foonql.query import ast
from foonql.query.context import QueryContext, Runtime
from foonql.query.render import object_json, render_objects
from foonql.query.resolve import matches, object_node
from foonql.query.results import StatementResult
from foonql.query.statements._base import Operation, StatementKind
from foonql.query.views import StoreViews
from foonql.wording import counted

__all__ = ["Kitchen", "kitchen_of", "named_nodes", "KitchenOp", "ReadKitchenOp", "KitchenResult",
           "KITCHEN", "KITCHEN_FROM"]


@dataclass(frozen=True, slots=True)
class Kitchen:
    """A kitchen: its name as written (or the text of its expression) and its object nodes.

    ``unknown`` are the objects written that name no node of the knowledge
    base (kept: a kitchen may hold what no recipe mentions).
    """

    name: str
    nodes: frozenset[ObjectNode]
    unknown: tuple[ObjectNode, ...] = ()


def named_nodes(patterns: list[ObjectNode], views: StoreViews) -> tuple[frozenset[ObjectNode], tuple[ObjectNode, ...]]:
    """The nodes ``patterns`` stand for by the module's rule, and the patterns that name none."""
    vocabulary = views.vocabulary()
    nodes: set[ObjectNode] = set()
    unknown = []
    for pattern in patterns:
        exact = vocabulary.nodes.get(pattern.key())
        found = [exact] if exact is not None else vocabulary.matching(pattern)
        if found:
            nodes.update(found)
        else:
            nodes.add(pattern)
            unknown.append(pattern)
    return frozenset(nodes), tuple(sorted(set(unknown), key=str))


def kitchen_of(expr: ast.KitchenExpr, ctx: QueryContext) -> Kitchen:
    """The kitchen a kitchen expression writes (named after its text, or its name)."""
    if isinstance(expr, ast.KitchenRef):
        return _named_kitchen(expr, ctx)
    unknown: list[ObjectNode] = []
    nodes = _nodes(expr, ctx, unknown)
    return Kitchen(ctx.source(expr), nodes, tuple(unknown))


def _named_kitchen(ref: ast.KitchenRef, ctx: QueryContext) -> Kitchen:
    if ref.name == ast.DEFAULT_KITCHEN:
        return Kitchen(ref.name, ctx.views.default_kitchen())
    kitchens = ctx.bindings.kitchens
    if ref.name not in kitchens:
        raise ctx.unknown_name("kitchen", ref, [ast.DEFAULT_KITCHEN, *sorted(kitchens)])
    return kitchens[ref.name]


def _nodes(expr: ast.KitchenExpr, ctx: QueryContext, unknown: list[ObjectNode]) -> frozenset[ObjectNode]:
    if isinstance(expr, ast.KitchenLiteral):
        nodes, missing = named_nodes([object_node(item) for item in expr.items], ctx.views)
        unknown.extend(node for node in missing if node not in unknown)
        return nodes
    if isinstance(expr, ast.KitchenRef):
        return _named_kitchen(expr, ctx).nodes
    left = _nodes(expr.left, ctx, unknown)
    if expr.operator == "+":
        return left | _nodes(expr.right, ctx, unknown)
    if isinstance(expr.right, ast.KitchenLiteral):
        exact = ctx.views.vocabulary().nodes
        patterns = [object_node(item) for item in expr.right.items]
        return left - frozenset(node for node in left for pattern in patterns
                                if (node == pattern if pattern.key() in exact else matches(pattern, node)))
    return left - _nodes(expr.right, ctx, unknown)


@dataclass(frozen=True, slots=True)
class KitchenOp(Operation):
    """Name a kitchen (names are lower-case)."""

    kind = "kitchen"
    name: str = ""
    kitchen: Kitchen | None = None


@dataclass(frozen=True, slots=True)
class ReadKitchenOp(Operation):
    """Read a kitchen file and name the kitchen it holds."""

    kind = "kitchen"
    name: str = ""
    path: Path | None = None


@dataclass(frozen=True, slots=True)
class KitchenResult(StatementResult):
    kind = "kitchen"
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
            text += f"; {len(self.unknown)} not in the knowledge base: {render_objects(self.unknown)}"
        return text


def compile_kitchen(node: ast.DefineKitchen, ctx: QueryContext) -> KitchenOp:
    kitchen = kitchen_of(node.value, ctx)
    return KitchenOp(node, node.name, Kitchen(node.name, kitchen.nodes, kitchen.unknown))


def run_kitchen(op: KitchenOp | ReadKitchenOp, runtime: Runtime) -> KitchenResult:
    kitchen = op.kitchen if isinstance(op, KitchenOp) else _read(op, runtime)
    runtime.bindings.kitchens[op.name] = kitchen
    return KitchenResult(op.statement, op.name, kitchen.nodes, kitchen.unknown)


def compile_read_kitchen(node: ast.ReadKitchen, ctx: QueryContext) -> ReadKitchenOp:
    return ReadKitchenOp(node, node.name, ctx.input_path(node.path, node))


def _read(op: ReadKitchenOp, runtime: Runtime) -> Kitchen:
    written = op.statement.path
    if not op.path.exists():
        raise ExecuteError(f"no such file or folder: `{written}`", op.statement.span)
    runtime.read_from(op.path)
    try:
        patterns = read_kitchen(op.path)
    except (FoonqlError, OSError) as error:
        raise ExecuteError(f"cannot read the kitchen file: {str(error).splitlines()[0]}",
                           op.statement.span) from None
    nodes, unknown = named_nodes(sorted(patterns, key=str), runtime.views)
    return Kitchen(op.name, nodes, unknown)


KITCHEN = StatementKind((ast.DefineKitchen,), KitchenOp, compile_kitchen, run_kitchen, KitchenResult)
KITCHEN_FROM = StatementKind((ast.ReadKitchen,), ReadKitchenOp, compile_read_kitchen, run_kitchen,
                             KitchenResult)
