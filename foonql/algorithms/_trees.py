"""Putting a set of unit ids in execution order, and dropping the units a goal does not need."""

from __future__ import annotations

from collections.abc import Collection, Iterable, Mapping, Sequence

from foonql.algorithms._index import RetrievalIndex

__all__ = ["supported_order", "fire_units", "prune_order"]


def supported_order(
    index: RetrievalIndex, goal: int, supplier: Mapping[int, int], kitchen: Collection[int]
) -> list[int]:
    """Units in post order from ``goal`` along acyclic ``supplier`` pointers (object -> unit).

    Each unit comes after the suppliers of its inputs, the goal's supplier last.
    """
    order: list[int] = []
    placed: set[int] = set()
    stack: list[tuple[int, bool]] = [(goal, False)]
    while stack:
        item, expanded = stack.pop()
        if item in kitchen:
            continue
        unit = supplier[item]
        if expanded:
            if unit not in placed:
                placed.add(unit)
                order.append(unit)
            continue
        if unit in placed:
            continue
        stack.append((item, True))
        stack.extend((needed, False) for needed in index.inputs[unit])
    return order


def fire_units(
    index: RetrievalIndex, units: Iterable[int], kitchen: Collection[int], goal: int = -1
) -> tuple[list[int], set[int]]:
    """Fire ``units`` from ``kitchen`` as soon as their inputs are there (until ``goal`` is made, if given).

    Returns the units fired, in order, and the objects then available.
    """
    members = set(units)
    available = set(kitchen)
    missing = {unit: sum(item not in available for item in index.inputs[unit]) for unit in members}
    ready = [unit for unit, count in missing.items() if count == 0]
    order: list[int] = []
    while ready and goal not in available:
        unit = ready.pop()
        order.append(unit)
        for item in index.products[unit]:
            if item in available:
                continue
            available.add(item)
            for consumer in index.consumers[item]:
                if consumer in members:
                    missing[consumer] -= 1
                    if missing[consumer] == 0:
                        ready.append(consumer)
    return order, available


def prune_order(
    index: RetrievalIndex, goal: int, order: Sequence[int], kitchen: Collection[int]
) -> list[int]:
    """Keep only the units of an executable ``order`` that the goal needs.

    Scanning backwards from the goal, a unit is kept when it makes an object
    still needed; its inputs then become needed. The result is executable
    (every needed input is made by the last unit before its consumer that
    makes it) and its last unit makes the goal.
    """
    needed = {goal} - set(kitchen)
    kept: list[int] = []
    for unit in reversed(order):
        made = needed.intersection(index.products[unit])
        if not made:
            continue
        kept.append(unit)
        needed -= made
        needed.update(item for item in index.inputs[unit] if item not in kitchen)
    kept.reverse()
    return kept
