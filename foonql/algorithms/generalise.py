"""FOON-GEN retrieval: a task tree found over the compressed network, mapped back to the kitchen's objects.

The goal and the kitchen are written with their categories
(:func:`~foonql.algorithms._compress.generalise_node`); a task tree is
retrieved over the compressed network (:class:`TaskTreeRetriever`, any
strategy); then each generic step is made concrete again, in order:

1. an input an earlier step made is that step's concrete output; an input
   the kitchen holds is the kitchen object it generalises from: the
   recipe's own object when the kitchen has it, else the one sharing the
   most labels with the recipe's inputs and the step's other inputs;
2. among the concrete units the generic unit stands for, the one sharing
   the most object labels with those inputs gives the motion and the
   outputs' shape;
3. in its outputs, a label of a category the inputs bind (``vegetable`` ->
   ``zucchini``) becomes the inputs' label: the object's own label by the
   input that carries the same category, ingredients by all the inputs'
   labels of that category.

The concrete tree is replayed from the kitchen (:func:`validate_task_tree`)
before it is returned; each step lists which category each of its
generalised objects stood for. Compression merges what it cannot tell apart:
a bowl holding two vegetables is ``bowl (contains {vegetable})`` like a bowl
holding one, so the tree made from one vegetable may put fewer ingredients in
the goal than were asked; the result keeps the goal asked beside the goal
made.

References
----------
D. Paulius, A. B. Jelodar and Y. Sun, "Functional Object-Oriented Network:
Construction & Expansion", ICRA 2018 (section on generalisation by
compression).
"""

from __future__ import annotations

from collections.abc import Iterable, Mapping, Sequence
from dataclasses import dataclass
from functools import lru_cache

from foonql.algorithms._compress import CompressedNetwork
from foonql.algorithms._index import CostSpec, RetrievalIndex, build_index
from foonql.algorithms.retrieval import TaskTreeRetriever
from foonql.errors import FoonValueError, NoTaskTreeError, RetrievalError
from foonql.model import FunctionalUnit, ObjectNode, ObjectRef, State, TaskTree, validate_task_tree

__all__ = ["StoodFor", "GeneralisedTree", "GeneralisedRetriever"]


@dataclass(frozen=True, slots=True, order=True)
class StoodFor:
    """A concrete object label of a step and the category it stood for in the generic tree.

    ``replaces`` are the labels of that category in the annotated unit the
    step was mapped from that the step does not use: what ``label`` was
    substituted for (empty when the annotated unit has ``label`` itself).
    """

    label: str
    category: str
    replaces: tuple[str, ...] = ()

    def __str__(self) -> str:
        instead = f" (for {', '.join(self.replaces)})" if self.replaces else ""
        return f"{self.label} as {self.category}{instead}"


@dataclass(frozen=True, slots=True)
class GeneralisedTree:
    """A task tree found by generalisation: concrete, with the generic tree it was mapped from.

    ``tree`` is in the kitchen's own objects (replayed from the kitchen);
    ``generic`` is the tree over the compressed network (its cost and
    optimality are those of the compressed network); ``asked`` is the goal
    as asked, ``tree.goal`` the goal made; ``step_categories[i]`` the
    categories the objects of step ``i + 1`` stood for, ``step_sources[i]``
    the annotated unit it was mapped from (the step itself when it uses that
    unit's own objects).
    """

    tree: TaskTree
    generic: TaskTree
    asked: ObjectNode
    step_categories: tuple[tuple[StoodFor, ...], ...]
    step_sources: tuple[FunctionalUnit, ...] = ()

    def mapped_from(self, unit: FunctionalUnit) -> FunctionalUnit | None:
        """The annotated unit a step of the tree was mapped from, when it differs from the step; else None."""
        for step, source in zip(self.tree.units, self.step_sources):
            if step is unit:
                return None if source == unit else source
        return None

    @property
    def stood_for(self) -> tuple[StoodFor, ...]:
        """Every generalised label of the tree with its category and all it replaced in any step, sorted."""
        replaced: dict[tuple[str, str], set[str]] = {}
        for step in self.step_categories:
            for item in step:
                replaced.setdefault((item.label, item.category), set()).update(item.replaces)
        return tuple(StoodFor(label, category, tuple(sorted(others)))
                     for (label, category), others in sorted(replaced.items()))

    @property
    def substitutions(self) -> tuple[StoodFor, ...]:
        """The labels of :attr:`stood_for` that replaced another of their category."""
        return tuple(item for item in self.stood_for if item.replaces)

    @property
    def same_goal(self) -> bool:
        """Whether the goal made is the goal asked (at the tree's level)."""
        return self.tree.goal.key(self.tree.level) == self.asked.key(self.tree.level)


@lru_cache(maxsize=65536)
def _labels(node: ObjectNode) -> tuple[str, ...]:
    """The object labels of ``node``: its own, then its ingredients and related objects."""
    found = [node.label]
    for state in node.states:
        found.extend(sorted(state.ingredients))
        if state.related:
            found.append(state.related)
    return tuple(found)


class GeneralisedRetriever:
    """Retrieves over a compressed network from a concrete kitchen, and maps the trees back.

    Parameters
    ----------
    compressed : CompressedNetwork
    kitchen : iterable of ObjectNode
        The concrete kitchen; each object takes part as its generalisation.
    cost, node_limit
        As for :class:`TaskTreeRetriever` (costs by motion type apply to the generic units).
    index : RetrievalIndex, optional
        The index of ``compressed.units`` at ``compressed.level``, when already built.
    """

    def __init__(self, compressed: CompressedNetwork, kitchen: Iterable[ObjectNode], *,
                 cost: CostSpec = None, node_limit: int = 20_000, index: RetrievalIndex | None = None):
        self.compressed = compressed
        self.index = build_index(compressed.units, compressed.level) if index is None else index
        if self.index.level != compressed.level:
            raise FoonValueError(f"the index is at level {self.index.level}, not {compressed.level}")
        self.kitchen = frozenset(kitchen)
        level = self.index.level
        self._stands_for: dict[tuple, list[ObjectNode]] = {}
        for node in sorted(self.kitchen, key=str):
            self._stands_for.setdefault(compressed.generalise(node).key(level), []).append(node)
        generic_kitchen = [compressed.generalise(nodes[0]) for nodes in self._stands_for.values()]
        self.retriever = TaskTreeRetriever(self.index, generic_kitchen, cost=cost, node_limit=node_limit)
        self._sources = {unit.key(level): sources for unit, sources in zip(compressed.units, compressed.sources)}
        self._inputs_of: dict[tuple, tuple[set[tuple], set[str]]] = {}

    def reachable(self, goal: ObjectNode) -> bool:
        """Whether a generic task tree makes ``goal`` (written with its categories) from the kitchen."""
        generic = self.compressed.generalise(goal)
        if generic.key(self.index.level) in self._stands_for:
            return True
        found = self.index.object_id(generic)
        return found is not None and found in self.retriever.reachability.available

    def retrieve(self, goal: ObjectNode, strategy: str = "optimal") -> GeneralisedTree:
        """The generic task tree of ``goal`` over the compressed network, made concrete.

        Raises
        ------
        NoTaskTreeError
            When even the compressed network has no tree; its missing items
            and additions are generic (``vegetable (whole)``: any vegetable).
        RetrievalError
            When the tree mapped back does not replay from the kitchen (a bug).
        """
        generic_goal = self.compressed.generalise(goal)
        try:
            generic = self.retriever.retrieve(generic_goal, strategy)
        except NoTaskTreeError as error:
            raise NoTaskTreeError(f"over the compressed network (objects as their categories): {error}",
                                  error.missing, error.additions) from None
        return self._realise(goal, generic_goal, generic)

    def _realise(self, asked: ObjectNode, generic_goal: ObjectNode, generic: TaskTree) -> GeneralisedTree:
        level = self.index.level
        categories = self.compressed.categories
        realised: dict[tuple, ObjectNode] = {}
        units: list[FunctionalUnit] = []
        steps: list[tuple[StoodFor, ...]] = []
        sources_used: list[FunctionalUnit] = []
        for generic_unit in generic.units:
            sources = self._sources[generic_unit.key(level)]
            inputs = self._inputs(generic_unit, realised, sources)
            concrete_inputs = [ref.node for ref in inputs]
            source = _closest_source(sources, concrete_inputs)
            binding = _Binding(generic_unit.input_nodes, concrete_inputs, categories)
            consumed = {ref.node.key(level): ref.node for ref in inputs}
            outputs = []
            for ref in generic_unit.outputs:
                key = ref.node.key(level)
                node = consumed.get(key)
                if node is None:
                    node = realised[key] = binding.relabel(self._source_output(source, key))
                outputs.append(ObjectRef(node, ref.moving, ref.goal, ref.goal_field))
            unit = FunctionalUnit(inputs, source.motion, tuple(outputs), source.sources, source.line)
            units.append(unit)
            sources_used.append(source)
            steps.append(self._stood_for(unit, source))
        goal = realised.get(generic_goal.key(level))
        if goal is None:
            goal = self._stands_for[generic_goal.key(level)][0]
        tree = TaskTree(tuple(units), goal, self.kitchen, generic.strategy, generic.cost, level,
                        generic.proven_optimal, generic.lower_bound)
        used = {node for unit in units for node in unit.input_nodes if node in self.kitchen} | {goal}
        try:  # replayed from the kitchen items it uses (the whole kitchen answers the same, slower)
            validate_task_tree(tree, kitchen=used & self.kitchen)
        except FoonValueError as error:
            raise RetrievalError(f"the generic tree of {asked} did not map back to the kitchen: {error}") from None
        return GeneralisedTree(tree, generic, asked, tuple(steps), tuple(sources_used))

    def _inputs(self, generic_unit: FunctionalUnit, realised: dict[tuple, ObjectNode],
                sources: Sequence[FunctionalUnit]) -> tuple[ObjectRef, ...]:
        """The concrete inputs of a generic unit: made earlier, else from the kitchen.

        A kitchen object the recipe itself uses is taken first; the other
        generic inputs then take the kitchen object sharing the most labels
        with the recipe's inputs and the inputs chosen so far (``peanut
        butter (in [bowl])`` beside ``jar (contains {peanut butter})``), the
        first by name of equals.
        """
        level = self.index.level
        wanted, known = self._recipe_inputs(generic_unit.key(level), sources)
        labels = set(known)
        chosen: dict[int, ObjectNode] = {}
        open_inputs = []
        for position, ref in enumerate(generic_unit.inputs):
            key = ref.node.key(level)
            node = realised.get(key)
            if node is None:
                candidates = self._stands_for.get(key)
                if not candidates:
                    raise RetrievalError(f"the generic input {ref.node} is neither in the kitchen nor made earlier")
                node = next((each for each in candidates if each.key(level) in wanted), None)
            if node is None:
                open_inputs.append((position, key))
            else:
                chosen[position] = realised[key] = node
        for node in chosen.values():
            labels.update(_labels(node))
        for position, key in open_inputs:
            candidates = self._stands_for[key]
            node = realised.get(key) or max(candidates, key=lambda each: len(labels.intersection(_labels(each))))
            chosen[position] = realised[key] = node
            labels.update(_labels(node))
        return tuple(ObjectRef(chosen[position], ref.moving, ref.goal, ref.goal_field)
                     for position, ref in enumerate(generic_unit.inputs))

    def _recipe_inputs(self, key: tuple, sources: Sequence[FunctionalUnit]) -> tuple[set[tuple], set[str]]:
        """The keys and the labels of the inputs of the annotated units a generic unit stands for (kept)."""
        found = self._inputs_of.get(key)
        if found is None:
            level = self.index.level
            found = self._inputs_of[key] = (
                {ref.node.key(level) for unit in sources for ref in unit.inputs},
                {label for unit in sources for node in unit.input_nodes for label in _labels(node)})
        return found

    def _stood_for(self, unit: FunctionalUnit, source: FunctionalUnit) -> tuple[StoodFor, ...]:
        """The categorised labels of a concrete step, each with the labels of ``source`` it replaced.

        Each object of the step is compared with the object of ``source``, on
        the same side, it maps from: of those with the same generic object,
        the one sharing the most labels with it. A label of the step's object
        that ``source``'s lacks replaced ``source``'s labels of its category
        that the step's object lacks.
        """
        categories = self.compressed.categories
        if unit == source:
            return tuple(sorted({StoodFor(label, categories[label]) for node in (*unit.input_nodes, *unit.output_nodes)
                                 for label in _labels(node) if categories.get(label, label) != label}))
        replaces: dict[str, set[str]] = {}
        for mine_side, their_side in ((unit.input_nodes, source.input_nodes), (unit.output_nodes, source.output_nodes)):
            for node in mine_side:
                mine = _labels(node)
                theirs = _labels(self._counterpart(node, their_side))
                for label in mine:
                    category = categories.get(label, label)
                    if category == label:
                        continue
                    found = replaces.setdefault(label, set())
                    if label not in theirs:
                        found.update(other for other in theirs
                                     if other not in mine and categories.get(other) == category)
        return tuple(sorted(StoodFor(label, categories[label], tuple(sorted(others)))
                            for label, others in replaces.items()))

    def _counterpart(self, node: ObjectNode, annotated: Sequence[ObjectNode]) -> ObjectNode:
        """Of ``annotated``, the object with ``node``'s generic object sharing the most labels with it."""
        level = self.index.level
        key = self.compressed.generalise(node).key(level)
        same = [each for each in annotated if self.compressed.generalise(each).key(level) == key]
        if not same:
            return node
        mine = set(_labels(node))
        return max(same, key=lambda each: len(mine.intersection(_labels(each))))

    def _source_output(self, source: FunctionalUnit, key: tuple) -> ObjectNode:
        for node in source.output_nodes:
            if self.compressed.generalise(node).key(self.index.level) == key:
                return node
        raise RetrievalError(f"no output of {source} compresses to the generic output")


def _closest_source(sources: Sequence[FunctionalUnit], inputs: Sequence[ObjectNode]) -> FunctionalUnit:
    """The concrete unit that shares the most object labels with ``inputs`` (the first of equals)."""
    have = {label for node in inputs for label in _labels(node)}
    return max(sources, key=lambda unit: len(have.intersection(
        label for node in unit.input_nodes for label in _labels(node))))


class _Binding:
    """What the concrete inputs of a step make of each category: the labels standing for it."""

    def __init__(self, generic: Sequence[ObjectNode], concrete: Sequence[ObjectNode], categories: Mapping[str, str]):
        self.categories = categories
        self.labels: dict[str, dict[str, None]] = {}
        self.objects: dict[str, str] = {}
        for generic_node, node in zip(generic, concrete):
            if generic_node.label != node.label:
                self.objects.setdefault(generic_node.label, node.label)
            for label in _labels(node):
                category = categories.get(label, label)
                if category != label:
                    self.labels.setdefault(category, {})[label] = None

    def _one(self, label: str) -> str:
        category = self.categories.get(label)
        bound = self.labels.get(category) if category else None
        if not bound or label in bound:
            return label
        return self.objects.get(category) or next(iter(bound))

    def _many(self, labels: frozenset[str]) -> frozenset[str]:
        found: set[str] = set()
        for label in labels:
            category = self.categories.get(label)
            bound = self.labels.get(category) if category else None
            found.update((label,) if not bound or label in bound else bound)
        return frozenset(found)

    def relabel(self, node: ObjectNode) -> ObjectNode:
        """``node`` (a concrete output of the source unit) in the labels the inputs bind."""
        states = tuple(State(state.label, self._many(state.ingredients),
                             self._one(state.related) if state.related else None, state.state_id)
                       for state in node.states)
        return ObjectNode(self._one(node.label), states, node.object_id)
