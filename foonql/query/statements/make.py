"""``MAKE goal GIVEN kitchen [USING strategy] [WITH EXPANSION|GENERALISATION] [ALLOW SUBSTITUTES [ABOVE t]]
[COSTS table] [AT LEVEL n] ;``: retrieve a task tree.

The goal resolves against the knowledge base's object nodes
(:mod:`foonql.query.resolve`), the kitchen by the rule of
:mod:`foonql.query.statements.kitchen`. ``WITH EXPANSION`` lets the tree use
the units derived by ``EXPAND`` when the annotated units cannot make the goal
(by default only annotated units are used);
``ALLOW SUBSTITUTES`` lets a kitchen item stand for a similar item the
kitchen lacks (:mod:`foonql.algorithms.substitutes`), and the result lists
every substitution with its score. When no task tree exists, the result
says which base items are missing and which additions would make the goal;
an addition that the kitchen lacks although some unit of the knowledge base
makes it (the default kitchen holds only what no unit makes) is named with
the files of those units, and the result shows the ``MAKE`` that adds them.

``WITH GENERALISATION`` (FOON-GEN, Paulius et al., ICRA 2018): when the
annotated network has no tree, one is sought over the network compressed by
object categories and mapped back to the kitchen's own objects
(:mod:`foonql.algorithms.generalise`); the result lists, per step, which
category each of its objects stood for, and the goal made beside the goal
asked.
"""

from __future__ import annotations

from dataclasses import dataclass

from foonql.algorithms import GeneralisedTree, SubstitutedTree, retrieve_with_substitutes
from foonql.errors import NoTaskTreeError
from foonql.model import DerivedUnit, FunctionalUnit, ItemSubstitution, ObjectNode, TaskTree
from foonql.query import ast
from foonql.query.context import QueryContext, Runtime
from foonql.query.render import number_text, object_json, render_object, render_objects, step_command, unit_json
from foonql.query.resolve import object_node, phrase_labels
from foonql.query.results import StatementResult
from foonql.query.statements._base import Operation, StatementKind
from foonql.query.statements.costs import DEFAULT_COSTS, CostFileTable, CostTable, cost_table_of, costs_to_run
from foonql.query.statements.kitchen import Kitchen, kitchen_of
from foonql.query.views import ANNOTATED
from foonql.wording import counted

__all__ = ["DEFAULT_STRATEGY", "DEFAULT_LEVEL", "DEFAULT_SUBSTITUTE_THRESHOLD", "MakeOp", "MakeResult",
           "compile_make", "check_threshold", "GENERALISATION", "substitution_json", "derivation_json", "run_make", "MAKE"]

DEFAULT_STRATEGY = "optimal"
DEFAULT_LEVEL = 3
DEFAULT_SUBSTITUTE_THRESHOLD = 0.8
"""The least Wu-Palmer similarity of a substitute when ``ALLOW SUBSTITUTES`` gives no ``ABOVE``."""
GENERALISATION = "generalisation"
"""``WITH GENERALISATION`` (either spelling): FOON-GEN's network compressed by object categories."""


@dataclass(frozen=True, slots=True)
class MakeOp(Operation):
    """Retrieve the task tree that makes ``goal`` from ``kitchen``, at the unit ``costs``.

    ``written`` is the goal as the script wrote it (a phrase or a literal).
    """

    kind = "make"
    goal: ObjectNode | None = None
    written: str = ""
    kitchen: Kitchen | None = None
    strategy: str = DEFAULT_STRATEGY
    level: int = DEFAULT_LEVEL
    costs: CostTable | CostFileTable = DEFAULT_COSTS
    network: str | None = ANNOTATED
    substitutes: float | None = None


def substitution_json(item: ItemSubstitution) -> dict:
    """The JSON of one kitchen substitution: what was needed, what stands for it, how similar."""
    return {"needed": object_json(item.needed), "used": object_json(item.used),
            "score": round(item.score, 4), "measure": item.measure}


def derivation_json(item: DerivedUnit) -> dict:
    """The JSON of what a derived unit came from: the annotated unit and the substitution."""
    substitution = item.substitution
    return {"original": unit_json(item.original, sources=True),
            "substitution": {"original": substitution.original, "substitute": substitution.substitute,
                             "score": round(substitution.score, 4), "measure": substitution.measure}}


@dataclass(frozen=True, slots=True)
class MakeResult(StatementResult):
    """A retrieval: the task tree, or (``found`` False) what blocks the goal.

    ``missing`` are the base items that block the goal, ``additions`` the
    smallest set of kitchen additions that would make it reachable, and
    ``made_elsewhere`` those additions that some unit makes, with the files
    of those units. ``substitutions`` are the kitchen items standing for
    missing ones (``ALLOW SUBSTITUTES``), ``derivations`` the derivation of
    each derived unit of the tree (``WITH EXPANSION``). With ``WITH
    GENERALISATION``, a tree found over the compressed network keeps its
    mapping in ``generalisation`` (None when the annotated network had a
    tree), and ``categories`` says where the categories came from.
    """

    kind = "make"
    goal: ObjectNode | None = None
    written: str = ""
    kitchen: str = ""
    strategy: str = ""
    level: int = 3
    costs: CostTable = DEFAULT_COSTS
    task_tree: TaskTree | None = None
    missing: tuple[ObjectNode, ...] = ()
    additions: tuple[ObjectNode, ...] = ()
    made_elsewhere: tuple[tuple[ObjectNode, tuple[str, ...]], ...] = ()
    reason: str | None = None
    network: str | None = ANNOTATED
    substitutes: float | None = None
    substitutions: tuple[ItemSubstitution, ...] = ()
    derivations: tuple[DerivedUnit, ...] = ()
    generalisation: GeneralisedTree | None = None
    categories: str = ""

    @property
    def found(self) -> bool:
        return self.task_tree is not None

    @property
    def units(self) -> tuple[FunctionalUnit, ...]:
        return () if self.task_tree is None else self.task_tree.units

    def retry(self) -> str:
        """The ``MAKE`` statement that adds :attr:`additions` to the kitchen."""
        kitchen = self.kitchen if " " not in self.kitchen else f"({self.kitchen})"
        return f"MAKE {render_object(self.goal)} GIVEN {kitchen} + {{ {render_objects(self.additions)} }} ;"

    def derivation(self, unit: FunctionalUnit) -> DerivedUnit | None:
        """The derivation of ``unit`` when it is a derived unit of the tree, else None."""
        return next((item for item in self.derivations if item.unit is unit), None)

    def _unit_json(self, unit: FunctionalUnit) -> dict:
        derived = self.derivation(unit)
        return unit_json(unit) if derived is None else {**unit_json(unit), "derived": derivation_json(derived)}

    def _options(self) -> str:
        """The clauses that changed what the retrieval may use, as written back."""
        text = f" WITH {self.network}" if self.network else ""
        if self.substitutes is not None:
            text += f" ALLOW SUBSTITUTES ABOVE {number_text(self.substitutes)}"
        return text

    def _fields(self) -> dict:
        tree = self.task_tree
        data = {"goal": object_json(self.goal), "written": self.written, "kitchen": self.kitchen,
                "found": self.found, "strategy": self.strategy, "level": self.level,
                "network": self.network or "annotated", "substitutes_above": self.substitutes,
                "cost": None if tree is None else tree.cost, "costs": self.costs.to_json(),
                "steps": len(self.units),
                "proven_optimal": None if tree is None else tree.proven_optimal,
                "units": [self._unit_json(unit) for unit in self.units],
                "substitutions": [substitution_json(item) for item in self.substitutions],
                "derived_steps": len(self.derivations)}
        if not self.found:
            data["missing"] = [object_json(node) for node in self.missing]
            data["additions"] = [object_json(node) for node in self.additions]
            data["made_elsewhere"] = [{"object": object_json(node), "sources": list(sources)}
                                      for node, sources in self.made_elsewhere]
            data["retry"] = self.retry() if self.additions else None
            data["reason"] = self.reason
        if self.network == GENERALISATION:
            data["generalisation"] = self._generalisation_json()
        return data

    def _generalisation_json(self) -> dict | None:
        found = self.generalisation
        if found is None:
            return None

        def pairs(items) -> list[dict]:
            return [{"label": item.label, "category": item.category, "replaces": list(item.replaces)}
                    for item in items]

        return {"categories": self.categories, "goal_asked": object_json(found.asked),
                "goal_made": object_json(found.tree.goal), "same_goal": found.same_goal,
                "stood_for": pairs(found.stood_for), "steps": [pairs(step) for step in found.step_categories],
                "generic_units": [unit_json(unit) for unit in found.generic.units]}

    def to_text(self) -> str:
        head = f"MAKE {render_object(self.goal)} GIVEN {self.kitchen} USING {self.strategy}{self._options()}"
        if self.costs.name is not None:
            head += f" COSTS {self.costs.name}"
        tree = self.task_tree
        if tree is None:
            lines = [f"{head}: not found",
                     f"  missing: {render_objects(self.missing) or 'nothing'}"]
            why = " (the default kitchen holds only what no unit makes)" if self.kitchen == "kitchen" else ""
            for node, sources in self.made_elsewhere:
                lines.append(f"  the kitchen lacks {render_object(node)}, which a unit of "
                             f"{', '.join(sources)} makes{why}")
            if self.additions:
                lines.append(f"  adding {render_objects(self.additions)} to the kitchen would make it:")
                lines.append(f"    {self.retry()}")
            if self.network == GENERALISATION:
                lines.append("  nor over the network compressed by object categories (WITH GENERALISATION)")
            return "\n".join(lines)
        proof = ", proven optimal" if tree.proven_optimal else ""
        found = self.generalisation
        how = "found" if found is None else "found by generalisation"
        if not tree.units:
            what = "the goal" if found is None else f"{render_object(tree.goal)}, standing for the goal,"
            return f"{head}: {how}, 0 steps ({what} is in the kitchen)"
        lines = [f"{head}: {how}, {counted(len(tree), 'step')}, cost {number_text(tree.cost)}{proof}"]
        if found is not None:
            made = "the goal asked" if found.same_goal else f"{render_object(tree.goal)} for the goal asked"
            swaps = ", ".join(map(str, found.substitutions)) or "none (other annotated units, same objects)"
            lines.append(f"  makes {made}; categories from {self.categories}; substituted: {swaps}")
        for number, unit in enumerate(tree.units, 1):
            derived = self.derivation(unit)
            mark = "" if derived is None else f"  [derived: {derived.substitution}]"
            if found is not None and found.step_categories[number - 1]:
                mark += f"   [{', '.join(map(str, found.step_categories[number - 1]))}]"
            lines.append(f"  {number}. {step_command(unit, self.level)}{mark}")
        if self.substitutions:
            lines.append(f"  {counted(len(self.substitutions), 'substitution')} (the kitchen lacks these items):")
            lines.extend(f"    {render_object(item.used)} for {render_object(item.needed)} "
                         f"({item.measure} {item.score:.2f})" for item in self.substitutions)
        return "\n".join(lines)


def check_threshold(value: float, node: ast.Node, ctx: QueryContext) -> float:
    """``value`` if it is a similarity threshold (above 0, at most 1), else the error at ``node``."""
    if not 0 < value <= 1:
        raise ctx.error(f"a similarity threshold is above 0 and at most 1, not {number_text(value)}", node)
    return value


def compile_make(node: ast.Make, ctx: QueryContext) -> MakeOp:
    level = DEFAULT_LEVEL if node.level is None else node.level
    goal = node.goal
    ctx.views.fetch_goals(phrase_labels(goal.text) if isinstance(goal, ast.Phrase) else
                          {object_node(goal).label}, level)  # a remote endpoint's cones of the candidates
    vocabulary = ctx.views.vocabulary()
    if isinstance(goal, ast.Phrase):
        resolved = vocabulary.resolve_phrase(goal.text, span=goal.span, text=ctx.text)
    else:
        resolved = vocabulary.resolve_object(object_node(goal), level, written=ctx.source(goal),
                                             span=goal.span, text=ctx.text)
    substitutes = None
    if node.substitutes is not None:
        written = node.substitutes.threshold
        substitutes = check_threshold(DEFAULT_SUBSTITUTE_THRESHOLD if written is None else written,
                                      node.substitutes, ctx)
    network = GENERALISATION if node.network in ("generalisation", "generalization") else node.network
    return MakeOp(node, resolved, ctx.source(goal), kitchen_of(node.kitchen, ctx),
                  node.strategy or DEFAULT_STRATEGY, level, cost_table_of(node.costs, ctx),
                  network, substitutes)


def run_make(op: MakeOp, runtime: Runtime) -> MakeResult:
    costs = costs_to_run(op.costs, runtime)
    views = runtime.views
    kitchen = op.kitchen.nodes
    found = dict(goal=op.goal, written=op.written, kitchen=op.kitchen.name, strategy=op.strategy,
                 level=op.level, costs=costs, network=op.network, substitutes=op.substitutes)
    # WITH GENERALISATION first retrieves over the annotated units, as MAKE without WITH does
    network = ANNOTATED if op.network == GENERALISATION else op.network

    def retriever(nodes: frozenset[ObjectNode], network: str | None = network):
        return views.retriever(op.level, nodes, costs, costs.spec(), network)

    try:
        result = _retrieve(op, network, views, kitchen, retriever)
    except NoTaskTreeError as error:
        if op.network == GENERALISATION:
            generalised = _generalised(op, runtime, costs)
            if generalised is not None:
                return MakeResult(op.statement, **found, task_tree=generalised.tree, generalisation=generalised,
                                  categories=views.categories().origin)
        producers = views.producers_of(error.additions)
        made = tuple((node, tuple(sorted({source for unit in producers[node.key()] for source in unit.sources})))
                     for node in error.additions if node.key() in producers)
        return MakeResult(op.statement, **found, missing=error.missing, additions=error.additions,
                          made_elsewhere=made, reason=str(error))
    derivations = views.derivations() if network else {}
    derived = tuple(item for unit in result.tree.units
                    if (item := derivations.get(unit)) is not None and item.unit is unit)
    return MakeResult(op.statement, **found, task_tree=result.tree, substitutions=result.substitutions,
                      derivations=derived)


def _retrieve(op: MakeOp, network: str | None, views, kitchen: frozenset[ObjectNode], retriever) -> SubstitutedTree:
    """The tree from annotated units if they make the goal, else with derived ones (``WITH``), else with substitutes.

    Raises the :class:`NoTaskTreeError` of the widest network tried.
    """
    if network is not ANNOTATED:
        try:
            return SubstitutedTree(retriever(kitchen, ANNOTATED).retrieve(op.goal, op.strategy))
        except NoTaskTreeError:
            pass
    offered = {} if op.substitutes is None else views.substitutes(op.level, network, kitchen, op.substitutes)
    return retrieve_with_substitutes(op.goal, kitchen, op.strategy, retriever, offered)


def _generalised(op: MakeOp, runtime: Runtime, costs: CostTable) -> GeneralisedTree | None:
    """The tree over the compressed network, mapped back to the kitchen; None when there is none either."""
    retriever = runtime.views.generalised_retriever(op.level, op.kitchen.nodes, costs, costs.spec())
    try:
        return retriever.retrieve(op.goal, op.strategy)
    except NoTaskTreeError:
        return None


MAKE = StatementKind((ast.Make,), MakeOp, compile_make, run_make, MakeResult)
