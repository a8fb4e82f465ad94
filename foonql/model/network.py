"""Subgraphs (one annotated video) and networks (a set of unique functional units)."""

from __future__ import annotations

from collections.abc import Iterable, Iterator
from dataclasses import dataclass, field

from foonql.model.nodes import MotionNode, ObjectNode
from foonql.model.unit import FunctionalUnit

__all__ = ["SourceFile", "Subgraph", "FoonNetwork"]


@dataclass(frozen=True, slots=True)
class SourceFile:
    """A file units were read from, as an export of a whole network names it.

    ``name`` is what the units' ``sources`` call it, ``videos`` the videos it
    annotates, ``units_read`` how many units it held and ``digest`` the hash
    of its content that identifies it in a store (None when not known).
    """

    name: str
    videos: tuple[str, ...] = ()
    units_read: int | None = None
    digest: str | None = None


@dataclass(frozen=True, slots=True)
class Subgraph:
    """The functional units of one file, in file order, with where they came from.

    ``name`` is the file's name (its provenance id), ``videos`` the source
    videos named by its ``# Source:`` comments, ``comments`` its other
    comment lines. A file exported from a knowledge base names the files its
    units were read from in ``source_files``, and each unit's ``sources``
    are theirs rather than ``{name}``.
    """

    name: str
    units: tuple[FunctionalUnit, ...]
    videos: tuple[str, ...] = ()
    comments: tuple[str, ...] = ()
    warnings: tuple[str, ...] = field(default=(), compare=False)
    source_files: tuple[SourceFile, ...] = ()


class FoonNetwork:
    """A FOON: unique functional units (at level 3) with their object and motion nodes.

    Adding a unit already present only grows its provenance. Units keep the
    order in which they were first added.

    >>> from foonql.model import ObjectRef, State
    >>> egg = ObjectNode("egg", (State("whole"),))
    >>> cracked = ObjectNode("egg", (State("cracked"),))
    >>> unit = FunctionalUnit((ObjectRef(egg),), MotionNode("crack"), (ObjectRef(cracked),))
    >>> net = FoonNetwork([unit, unit.with_sources(frozenset({"b.txt"}))])
    >>> len(net), net.units[0].sources
    (1, frozenset({'b.txt'}))
    """

    def __init__(self, units: Iterable[FunctionalUnit] = ()):
        self._units: dict[FunctionalUnit, FunctionalUnit] = {}
        self.units_read = 0
        self.add_all(units)

    def add(self, unit: FunctionalUnit) -> bool:
        """Add ``unit``; return True when it was new, False when only its sources grew."""
        self.units_read += 1
        present = self._units.get(unit)
        if present is None:
            self._units[unit] = unit
            return True
        if not unit.sources <= present.sources:
            self._units[unit] = present.with_sources(present.sources | unit.sources)
        return False

    def add_all(self, units: Iterable[FunctionalUnit]) -> int:
        """Add every unit; return how many were new."""
        return sum(self.add(unit) for unit in units)

    @property
    def units(self) -> list[FunctionalUnit]:
        return list(self._units.values())

    def __len__(self) -> int:
        return len(self._units)

    def __iter__(self) -> Iterator[FunctionalUnit]:
        return iter(self._units.values())

    def __contains__(self, unit: object) -> bool:
        return unit in self._units

    def object_nodes(self, level: int = 3) -> dict[tuple, ObjectNode]:
        """Every object node by its key at ``level``, the first one seen standing for the key."""
        nodes: dict[tuple, ObjectNode] = {}
        for unit in self._units.values():
            for node in (*unit.input_nodes, *unit.output_nodes):
                nodes.setdefault(node.key(level), node)
        return nodes

    def motion_types(self) -> set[str]:
        return {unit.motion.motion_type for unit in self._units.values()}

    def sources(self) -> set[str]:
        return set().union(*(unit.sources for unit in self._units.values()))

    def edge_count(self) -> int:
        """Edges of the bipartite graph: one per input and per output of each unit."""
        return sum(len(unit.inputs) + len(unit.outputs) for unit in self._units.values())

    def motion_nodes(self) -> list[MotionNode]:
        """One motion node per unit, as FOON draws them."""
        return [unit.motion for unit in self._units.values()]
