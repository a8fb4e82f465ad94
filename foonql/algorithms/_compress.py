"""FOON-GEN's compressed network: object labels replaced by their categories, equal units merged.

Paulius, Jelodar and Sun (ICRA 2018) compress a FOON by object categories:
every object of a category (``carrot`` and ``zucchini`` are vegetables) is
written as the category, in its own label, in the ingredient lists of its
states and as a related object (``in [vessel]``); units that become equal are
kept once. A label with no category stays as it is; motions and states are
untouched. The compressed units remember the concrete units they came from,
so that a generic task tree can be mapped back (:mod:`foonql.algorithms.generalise`).
"""

from __future__ import annotations

from collections.abc import Iterable, Mapping
from dataclasses import dataclass, field

from foonql.model import FunctionalUnit, ObjectNode, ObjectRef, State, check_level

__all__ = ["CompressedNetwork", "compress_network", "generalise_node"]


def generalise_node(node: ObjectNode, categories: Mapping[str, str]) -> ObjectNode:
    """``node`` with every object label (its own, its ingredients, its related objects) as its category.

    A node whose label became a category loses the file's index number.

    >>> tomato = ObjectNode("tomato", (State("in", related="bowl"),))
    >>> str(generalise_node(tomato, {"tomato": "vegetable", "bowl": "vessel"}))
    'vegetable (in [vessel])'
    """
    states = tuple(
        State(state.label, frozenset(categories.get(item, item) for item in state.ingredients),
              categories.get(state.related, state.related) if state.related else None, state.state_id)
        for state in node.states)
    label = categories.get(node.label, node.label)
    # a category has no index number of its own (its members' differ)
    return ObjectNode(label, states, node.object_id if label == node.label else None)


@dataclass(frozen=True, slots=True, eq=False)
class CompressedNetwork:
    """The generic units of a network and, for each, the concrete units it stands for.

    ``units[i]`` is a generic unit (first seen order); ``sources[i]`` the
    concrete units that compress to it, in network order. Units are compared
    at ``level`` (3: label, states and ingredients).
    """

    units: tuple[FunctionalUnit, ...]
    sources: tuple[tuple[FunctionalUnit, ...], ...]
    categories: Mapping[str, str]
    level: int
    concrete_units: int
    concrete_objects: int
    generic_objects: int
    _generic: dict[ObjectNode, ObjectNode] = field(default_factory=dict, repr=False)

    def generalise(self, node: ObjectNode) -> ObjectNode:
        """``node`` written with the categories of this network (remembered: nodes are met many times)."""
        found = self._generic.get(node)
        if found is None:
            found = self._generic[node] = generalise_node(node, self.categories)
        return found

    def summary(self) -> dict[str, int | float]:
        """The sizes before and after compression, and the share of units kept."""
        return {"units": self.concrete_units, "generic_units": len(self.units),
                "objects": self.concrete_objects, "generic_objects": self.generic_objects,
                "categories": len(set(self.categories.values())), "categorised_labels": len(self.categories),
                "units_kept": len(self.units) / self.concrete_units if self.concrete_units else 1.0}

    def __len__(self) -> int:
        return len(self.units)


def compress_network(units: Iterable[FunctionalUnit], categories: Mapping[str, str],
                     level: int = 3) -> CompressedNetwork:
    """Compress ``units`` by ``categories`` (object label -> category), merging units equal at ``level``.

    Examples
    --------
    >>> from foonql.model import MotionNode
    >>> def chop(label):
    ...     whole, sliced = ObjectNode(label, (State("whole"),)), ObjectNode(label, (State("sliced"),))
    ...     return FunctionalUnit((ObjectRef(whole),), MotionNode("slice"), (ObjectRef(sliced),))
    >>> compressed = compress_network([chop("carrot"), chop("zucchini")], {"carrot": "vegetable",
    ...                                                                      "zucchini": "vegetable"})
    >>> len(compressed), [str(unit) for unit in compressed.units]
    (1, ['vegetable (whole) -[slice]-> vegetable (sliced)'])
    >>> len(compressed.sources[0])
    2
    """
    check_level(level)
    memo: dict[ObjectNode, ObjectNode] = {}
    concrete_objects: set[tuple] = set()

    def generic(ref: ObjectRef) -> ObjectRef:
        node = memo.get(ref.node)
        if node is None:
            node = memo[ref.node] = generalise_node(ref.node, categories)
        concrete_objects.add(ref.node.key(level))
        return ObjectRef(node, ref.moving, ref.goal, ref.goal_field)

    kept: dict[tuple, int] = {}
    generic_units: list[FunctionalUnit] = []
    sources: list[list[FunctionalUnit]] = []
    count = 0
    for unit in units:
        count += 1
        compressed = FunctionalUnit(tuple(map(generic, unit.inputs)), unit.motion,
                                    tuple(map(generic, unit.outputs)), unit.sources, unit.line)
        key = compressed.key(level)
        position = kept.get(key)
        if position is None:
            kept[key] = len(generic_units)
            generic_units.append(compressed)
            sources.append([unit])
        else:
            sources[position].append(unit)
    generic_objects = {ref.node.key(level) for unit in generic_units for ref in (*unit.inputs, *unit.outputs)}
    return CompressedNetwork(tuple(generic_units), tuple(map(tuple, sources)), dict(categories), level,
                             count, len(concrete_objects), len(generic_objects), memo)
