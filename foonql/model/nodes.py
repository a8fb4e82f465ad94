"""Object-state nodes and motion nodes of a FOON.

An object node is an object in a set of states (``tomato (chopped, in
[bowl])``); a motion node is the manipulation that changes them. Labels are
compared trimmed, with inner white space folded, and case-folded; states and
ingredients compare as sets.

Identity comes at the three hierarchy levels of the reference FOON tools:

1. the object label;
2. the label and its states with their related objects, without ingredients
   (``bowl (contains, on [stove])``), as the reference tools' level 2 does;
3. the label, the states with their ingredients and related objects.
"""

from __future__ import annotations

import re
from dataclasses import dataclass, field
from functools import lru_cache

__all__ = ["normalize_label", "State", "ObjectNode", "MotionNode", "LEVELS", "check_level"]

LEVELS = (1, 2, 3)
_SPACES = re.compile(r"\s+")


@lru_cache(maxsize=65536)
def normalize_label(text: str) -> str:
    """Return ``text`` trimmed, with inner white space folded to one space, case-folded.

    >>> normalize_label("  Peanut   Butter ")
    'peanut butter'
    """
    return _SPACES.sub(" ", text).strip().casefold()


def check_level(level: int) -> int:
    """Return ``level`` if it is a hierarchy level (1, 2 or 3), else raise ValueError."""
    if level not in LEVELS:
        raise ValueError(f"Expected a hierarchy level 1, 2 or 3, got {level!r}.")
    return level


@dataclass(frozen=True, slots=True)
class State:
    """One state of an object: a label, optional ingredients and an optional related object.

    ``contains {salt, pepper}`` has ingredients; ``in [bowl]`` has a related
    object (a container, or what the object is attached to or on). ``state_id``
    is the index number the file gave the label; it is not part of identity.

    >>> str(State("contains", ["Salt", " pepper", ""]))
    'contains {pepper,salt}'
    """

    label: str
    ingredients: frozenset[str] = frozenset()
    related: str | None = None
    state_id: int | None = field(default=None, compare=False)

    def __post_init__(self) -> None:
        object.__setattr__(self, "label", normalize_label(self.label))
        cleaned = (normalize_label(item) for item in self.ingredients)
        object.__setattr__(self, "ingredients", frozenset(item for item in cleaned if item))
        if self.related is not None:
            object.__setattr__(self, "related", normalize_label(self.related) or None)

    def __str__(self) -> str:
        if self.ingredients:
            return f"{self.label} {{{','.join(sorted(self.ingredients))}}}"
        if self.related:
            return f"{self.label} [{self.related}]"
        return self.label


@dataclass(frozen=True, slots=True, eq=False)
class ObjectNode:
    """An object in a set of states; equal when label and states are equal as sets.

    ``object_id`` is the index number the file gave the label; it is not part
    of identity. States keep their first-seen order for display; duplicates
    are dropped.

    >>> a = ObjectNode("Tomato", (State("chopped"), State("in", related="bowl")))
    >>> b = ObjectNode("tomato", (State("in", related="bowl"), State("chopped")))
    >>> a == b, str(a)
    (True, 'tomato (chopped, in [bowl])')
    """

    label: str
    states: tuple[State, ...] = ()
    object_id: int | None = None
    _key: tuple = field(init=False, repr=False)
    _hash: int = field(init=False, repr=False)

    def __post_init__(self) -> None:
        object.__setattr__(self, "label", normalize_label(self.label))
        object.__setattr__(self, "states", tuple(dict.fromkeys(self.states)))
        object.__setattr__(self, "_key", (self.label, frozenset(self.states)))
        object.__setattr__(self, "_hash", hash(self._key))

    def key(self, level: int = 3) -> tuple:
        """The identity of this node at hierarchy ``level`` (1, 2 or 3), hashable."""
        if level == 3:
            return self._key
        if level == 2:
            return (self.label, frozenset((state.label, state.related) for state in self.states))
        check_level(level)
        return (self.label,)

    @property
    def ingredients(self) -> frozenset[str]:
        """The ingredients of all its states, as one set."""
        return frozenset().union(*(state.ingredients for state in self.states))

    def __eq__(self, other: object) -> bool:
        if not isinstance(other, ObjectNode):
            return NotImplemented
        return self._hash == other._hash and self._key == other._key

    def __hash__(self) -> int:
        return self._hash

    def __str__(self) -> str:
        if not self.states:
            return self.label
        return f"{self.label} ({', '.join(str(state) for state in self.states)})"

    def __repr__(self) -> str:
        return f"ObjectNode({str(self)!r})"


@dataclass(frozen=True, slots=True)
class MotionNode:
    """A manipulation: its motion type and, as annotated, when it happened.

    ``start`` and ``end`` keep the annotation's time text (``1:10``,
    ``1:10:25``, ``Assumed``) or None when absent. ``intervals`` keeps every
    ``(start, end)`` of an annotation written as intervals
    (``<0:58-1:03,1:40-1:50>``), in order; ``start`` and ``end`` are then
    the first start and the last end. ``composite`` marks a
    label written with a trailing ``*``; ``executor`` and ``success_rate``
    are the weighted FOON's Robot/Human field and success rate. Only
    ``motion_type`` takes part in a functional unit's identity.
    """

    motion_type: str
    start: str | None = None
    end: str | None = None
    composite: bool = False
    executor: str | None = None
    success_rate: float | None = None
    motion_id: int | None = field(default=None, compare=False)
    intervals: tuple[tuple[str | None, str | None], ...] = ()

    def __post_init__(self) -> None:
        object.__setattr__(self, "motion_type", normalize_label(self.motion_type))
        if self.intervals:
            object.__setattr__(self, "intervals", tuple(map(tuple, self.intervals)))

    def __str__(self) -> str:
        return self.motion_type
