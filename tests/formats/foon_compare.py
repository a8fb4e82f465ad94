"""Compare functional units field by field, beyond their level-3 identity."""

from __future__ import annotations

from foonql.model import FunctionalUnit, ObjectRef, Subgraph

__all__ = ["ref_fields", "unit_fields", "assert_same_subgraph"]


def ref_fields(ref: ObjectRef) -> tuple:
    """Every field of an object occurrence, its states in order with their ids."""
    node = ref.node
    states = tuple((state.state_id, state.label, state.ingredients, state.related) for state in node.states)
    return (node.object_id, node.label, states, ref.moving, ref.goal, ref.goal_field)


def unit_fields(unit: FunctionalUnit) -> tuple:
    """Every field of a unit but its line and sources."""
    motion = unit.motion
    return (
        tuple(map(ref_fields, unit.inputs)),
        (motion.motion_id, motion.motion_type, motion.start, motion.end, motion.composite,
         motion.executor, motion.success_rate, motion.intervals),
        tuple(map(ref_fields, unit.outputs)),
    )


def assert_same_subgraph(read: Subgraph, again: Subgraph, *, same_lines: bool = True) -> None:
    """Assert that two subgraphs hold the same units with the same fields, videos and comments."""
    assert (again.name, again.videos, again.comments) == (read.name, read.videos, read.comments)
    assert len(again.units) == len(read.units)
    for first, second in zip(read.units, again.units):
        assert second == first
        assert unit_fields(second) == unit_fields(first), first.line
        assert second.sources == first.sources
        if same_lines:
            assert second.line == first.line
