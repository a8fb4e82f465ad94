"""What the Browse tab lists: a knowledge base's objects, states, motions and units, searchable.

A plain data view over :meth:`KnowledgeBase.network` and the retrieval index
(:func:`foonql.algorithms.build_index`), which already knows the units that
make and use each object; the widgets only display it.
"""

from __future__ import annotations

from dataclasses import dataclass

from foonql import (
    FoonNetwork,
    FunctionalUnit,
    KnowledgeBase,
    ObjectNode,
    RetrievalIndex,
    build_index,
    normalize_label,
)

__all__ = ["CATEGORIES", "Catalog", "unit_title"]

CATEGORIES = ("objects", "states", "motions", "units")
"""The kinds of items the catalog lists, in display order."""


def unit_title(unit: FunctionalUnit) -> str:
    """A unit on one line: ``chop: tomato (whole), knife (clean) -> tomato (chopped), knife (clean)``."""
    ins = ", ".join(str(node) for node in unit.input_nodes)
    outs = ", ".join(str(node) for node in unit.output_nodes)
    return f"{unit.motion.motion_type}: {ins} -> {outs}"


@dataclass(frozen=True, slots=True, eq=False)
class Catalog:
    """The items of one network (level-3 object nodes, state labels, motion types, units).

    ``videos`` maps a source file name to the videos it annotates.
    """

    index: RetrievalIndex
    states: tuple[str, ...]
    motions: tuple[str, ...]
    videos: dict[str, tuple[str, ...]]

    @classmethod
    def of_network(cls, network: FoonNetwork, videos: dict[str, tuple[str, ...]] | None = None) -> Catalog:
        """The catalog of ``network``; ``videos`` as :meth:`KnowledgeBase.source_files` gives them."""
        index = build_index(network.units, 3)
        states = sorted({str(state) for node in index.nodes for state in node.states})
        return cls(index, tuple(states), tuple(sorted(network.motion_types())), dict(videos or {}))

    @classmethod
    def of_kb(cls, kb: KnowledgeBase) -> Catalog:
        """The catalog of what ``kb`` holds now."""
        files = kb.source_files()
        return cls.of_network(kb.network(), {name: videos for name, (_, videos) in files.items()})

    @property
    def objects(self) -> tuple[ObjectNode, ...]:
        return self.index.nodes

    @property
    def units(self) -> tuple[FunctionalUnit, ...]:
        return self.index.units

    def search(self, text: str = "") -> dict[str, list]:
        """The items of each category whose text holds every word of ``text``, in any order."""
        words = normalize_label(text).split()

        def hit(shown: str) -> bool:
            return all(word in shown for word in words)

        return {
            "objects": [node for node in self.objects if hit(str(node))],
            "states": [state for state in self.states if hit(state)],
            "motions": [motion for motion in self.motions if hit(motion)],
            "units": [unit for unit in self.units if hit(unit_title(unit))],
        }

    def makers(self, node: ObjectNode) -> list[FunctionalUnit]:
        """The units whose products include ``node`` (an output that is also an input is not made)."""
        object_id = self.index.object_id(node)
        return [] if object_id is None else [self.units[u] for u in self.index.producers[object_id]]

    def users(self, node: ObjectNode) -> list[FunctionalUnit]:
        """The units that take ``node`` as an input."""
        object_id = self.index.object_id(node)
        return [] if object_id is None else [self.units[u] for u in self.index.consumers[object_id]]

    def units_with_motion(self, motion: str) -> list[FunctionalUnit]:
        return [unit for unit in self.units if unit.motion.motion_type == motion]

    def objects_in_state(self, state: str) -> list[ObjectNode]:
        """The object nodes with the state written ``state`` (as ``str(State)`` gives it)."""
        return [node for node in self.objects if any(str(s) == state for s in node.states)]

    def unit_videos(self, unit: FunctionalUnit) -> list[str]:
        """The videos of the files ``unit`` was read from."""
        return sorted({video for source in unit.sources for video in self.videos.get(source, ())})
