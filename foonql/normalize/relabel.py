"""Rewrite subgraphs with the labels of the alias file and the ids of the main index.

Every object, state and motion label is replaced by its canonical label
(:class:`~foonql.normalize.aliases.Aliases`) and given the id the
:class:`~foonql.normalize.index.LabelIndex` holds for it; ingredients and
related objects are object labels and are renamed too. Each difference is
a :class:`~foonql.normalize.records.Change`. Nothing else of a unit
changes: motion identifiers, goal marks, times, state order.
"""

from __future__ import annotations

import dataclasses

from foonql.model import FunctionalUnit, MotionNode, ObjectNode, ObjectRef, State, Subgraph
from foonql.normalize.aliases import Aliases
from foonql.normalize.index import MOTION, OBJECT, STATE, LabelIndex
from foonql.normalize.records import Change

__all__ = ["relabel_subgraph", "relabel_unit"]

_NO_ALIASES = Aliases()


def _states_text(node: ObjectNode | None) -> str:
    return "" if node is None else ", ".join(str(state) for state in node.states)


class _UnitRelabel:
    """Relabels one unit, noting ``(kind, object, old label, new label, old id, new id)`` of each field."""

    def __init__(self, index: LabelIndex, aliases: Aliases):
        self.index = index
        self.aliases = aliases
        self.found: list[tuple] = []

    def label(self, kind: str, owner: str, label: str, old_id: int | None, change_kind: str) -> tuple[str, int | None]:
        new = self.aliases.canonical(kind, label)
        new_id = self.index.id_of(kind, new) if change_kind in (OBJECT, STATE, MOTION) else None
        self.found.append((change_kind, owner, label, new, old_id, new_id))
        return new, new_id

    def ref(self, ref: ObjectRef) -> ObjectRef:
        node = ref.node
        owner = self.aliases.canonical(OBJECT, node.label)
        label, object_id = self.label(OBJECT, owner, node.label, node.object_id, OBJECT)
        states = []
        for state in node.states:
            state_label, state_id = self.label(STATE, owner, state.label, state.state_id, STATE)
            ingredients = frozenset(self.label(OBJECT, owner, item, None, "ingredient")[0]
                                    for item in sorted(state.ingredients))
            related = self.label(OBJECT, owner, state.related, None, "related")[0] if state.related else None
            states.append(State(state_label, ingredients, related, state_id))
        return ObjectRef(ObjectNode(label, tuple(states), object_id), ref.moving, ref.goal, ref.goal_field)


def relabel_unit(unit: FunctionalUnit, index: LabelIndex, aliases: Aliases | None = None,
                 file: str = "") -> tuple[FunctionalUnit, list[Change]]:
    """``unit`` with canonical labels and index ids, and its changes (each once, in unit order).

    Raises
    ------
    KeyError
        When the index lacks one of the unit's labels (after aliases).
    """
    relabel = _UnitRelabel(index, aliases or _NO_ALIASES)
    inputs = tuple(map(relabel.ref, unit.inputs))
    motion = unit.motion
    motion_type, motion_id = relabel.label(MOTION, "", motion.motion_type, motion.motion_id, MOTION)
    outputs = tuple(map(relabel.ref, unit.outputs))
    new_motion = MotionNode(motion_type, motion.start, motion.end, motion.composite, motion.executor,
                            motion.success_rate, motion_id, motion.intervals)
    new_unit = FunctionalUnit(inputs, new_motion, outputs, unit.sources, unit.line)
    initial = {}
    final = {}
    for refs, states in ((inputs, initial), (outputs, final)):
        for ref in refs:
            states.setdefault(ref.node.label, ref.node)
    changes = []
    for found in dict.fromkeys(relabel.found):
        kind, owner, old_label, new_label, old_id, new_id = found
        if old_label == new_label and old_id == new_id:
            continue
        changes.append(Change(kind, owner, old_label, new_label, old_id, new_id,
                              _states_text(initial.get(owner)) if owner else "",
                              _states_text(final.get(owner)) if owner else "",
                              file, unit.line, motion_type))
    return new_unit, changes


def relabel_subgraph(subgraph: Subgraph, index: LabelIndex, aliases: Aliases | None = None,
                     file: str | None = None) -> tuple[Subgraph, list[Change]]:
    """``subgraph`` with every unit relabelled (:func:`relabel_unit`), and all the changes.

    ``file`` names the file in the changes (default: the subgraph's name).

    Examples
    --------
    >>> from foonql.formats import parse_foon
    >>> from foonql.normalize import build_label_index, parse_aliases
    >>> sub = parse_foon("O\\ttomatoes\\t1\\nS\\twhole\\nM\\tslice\\nO\\ttomatoes\\t1\\nS\\tsliced\\n//", "a.txt")
    >>> aliases = parse_aliases("object\\ttomatoes\\ttomato")
    >>> new, changes = relabel_subgraph(sub, build_label_index([sub], aliases=aliases), aliases)
    >>> print(new.units[0])
    tomato (whole) -[slice]-> tomato (sliced)
    >>> [(c.kind, c.old_label, c.new_label, c.new_id, c.initial_state, c.final_state) for c in changes][:2]
    [('object', 'tomatoes', 'tomato', 0, 'whole', 'sliced'), ('state', 'whole', 'whole', 0, 'whole', 'sliced')]
    """
    units = []
    changes = []
    for unit in subgraph.units:
        new_unit, unit_changes = relabel_unit(unit, index, aliases, subgraph.name if file is None else file)
        units.append(new_unit)
        changes.extend(unit_changes)
    return dataclasses.replace(subgraph, units=tuple(units)), changes
