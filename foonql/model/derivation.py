"""Units derived by expansion, and objects substituted in retrieval: what replaced what, and how similar.

Expansion (FOON-EXP, Paulius et al., ICRA 2018) makes a new unit from an
annotated one by substituting one object label with a similar label
throughout the unit; retrieval with substitutes uses a kitchen item in
place of a similar item the kitchen lacks. Both record the pair and the
similarity score that allowed it.
"""

from __future__ import annotations

from dataclasses import dataclass
from functools import lru_cache

from foonql.model.nodes import ObjectNode, State
from foonql.model.unit import FunctionalUnit, ObjectRef

__all__ = ["Substitution", "DerivedUnit", "ItemSubstitution", "relabel_node", "relabel_unit", "unit_labels"]


@dataclass(frozen=True, slots=True)
class Substitution:
    """The object label ``original`` replaced by ``substitute``, ``score`` similar by ``measure``."""

    original: str
    substitute: str
    score: float
    measure: str = "wup"

    def __str__(self) -> str:
        return f"{self.original} -> {self.substitute} ({self.measure} {self.score:.2f})"


@dataclass(frozen=True, slots=True)
class DerivedUnit:
    """A unit made by expansion: ``unit`` is ``original`` with ``substitution`` applied throughout."""

    unit: FunctionalUnit
    original: FunctionalUnit
    substitution: Substitution


@dataclass(frozen=True, slots=True)
class ItemSubstitution:
    """In a task tree, the kitchen item ``used`` stands for the ``needed`` item the kitchen lacks."""

    needed: ObjectNode
    used: ObjectNode
    score: float
    measure: str = "wup"

    def __str__(self) -> str:
        return f"{self.needed} <- {self.used} ({self.measure} {self.score:.2f})"


def _relabel_state(state: State, old: str, new: str) -> State:
    if old not in state.ingredients and state.related != old:
        return state
    ingredients = frozenset(new if item == old else item for item in state.ingredients)
    related = new if state.related == old else state.related
    return State(state.label, ingredients, related, state.state_id)


@lru_cache(maxsize=65536)
def _node_labels(node: ObjectNode) -> frozenset[str]:
    """The object labels a node mentions: its own, its ingredients and related objects."""
    labels = {node.label}
    for state in node.states:
        labels.update(state.ingredients)
        if state.related:
            labels.add(state.related)
    return frozenset(labels)


@lru_cache(maxsize=65536)
def relabel_node(node: ObjectNode, old: str, new: str) -> ObjectNode:
    """``node`` with the label ``old`` replaced by ``new``: its own label, ingredients, related objects.

    >>> str(relabel_node(ObjectNode("bowl", (State("contains", {"salt", "rice"}),)), "salt", "sugar"))
    'bowl (contains {rice,sugar})'
    """
    if old not in _node_labels(node):
        return node
    states = tuple(_relabel_state(state, old, new) for state in node.states)
    return ObjectNode(new if node.label == old else node.label, states,
                      None if node.label == old else node.object_id)


def relabel_unit(unit: FunctionalUnit, old: str, new: str) -> FunctionalUnit:
    """``unit`` with ``old`` replaced by ``new`` in every object; no sources (it was never annotated)."""
    def refs(side: tuple[ObjectRef, ...]) -> tuple[ObjectRef, ...]:
        return tuple(ref if old not in _node_labels(ref.node) else
                     ObjectRef(relabel_node(ref.node, old, new), ref.moving, ref.goal, ref.goal_field)
                     for ref in side)

    return FunctionalUnit(refs(unit.inputs), unit.motion, refs(unit.outputs))


def unit_labels(unit: FunctionalUnit) -> frozenset[str]:
    """Every object label a unit mentions: its objects, their ingredients and related objects."""
    return frozenset().union(*map(_node_labels, (*unit.input_nodes, *unit.output_nodes)))
