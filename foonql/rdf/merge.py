"""Merging subgraphs into the universal FOON: the paper's Algorithm 1, as SPARQL.

For a load (files read one by one, in chunks), foonql

1. reads each file's units as they stand in it: a unit's *reading* in a
   source is its motion node and its occurrences there, with the unit's
   place among the distinct units of the source (``foon:sequence``);
2. asks the store, in SELECTs of a few thousand IRIs each, which units,
   readings, object nodes and sources it already holds (their IRIs derive
   from identity: a reading's from its unit's and its source's, a source's
   from its path and content);
3. streams, as Turtle made while the store reads it, the readings the store
   lacks with their units' identity triples (class, input and output nodes,
   ``prov:wasDerivedFrom`` each source), every object node and label of the
   load with the index numbers its files give, and the new sources
   (:meth:`KnowledgeBase.add_statements`: Oxigraph's parser and bulk loader,
   or one ``INSERT DATA`` remotely).

No statement depends on what the store holds or on the order of loads (the
store only says what need not be sent again), so the store after several
loads is the union of what each would write alone: loads one after the
other in any order, or at once into one remote endpoint, give the same
triples. Reading back takes each unit's first reading (the source whose name
sorts first, then the first place in it), each state at its smallest
position, each label at the smallest number it was given
(:mod:`foonql.rdf.convert`). A load lands whole or not at all (a transaction
in memory, a checkpoint on disk, one ``INSERT DATA`` remotely), and loading
the same files again changes nothing.

References
----------
Paulius et al., "Functional Object-Oriented Network for Manipulation
Learning", IROS 2016, Algorithm 1.
"""

from __future__ import annotations

import gc
from collections.abc import Callable, Iterable, Iterator, Mapping, Sequence
from dataclasses import dataclass

from foonql.errors import MergeError, StoreError
from foonql.model import FunctionalUnit, ObjectNode, Subgraph
from foonql.rdf.convert import node_lines, reading_lines, source_lines, type_lines, unit_lines
from foonql.rdf.iris import (
    motion_type_iri,
    reading_iri,
    node_iri,
    object_type_iri,
    source_iri,
    state_type_iri,
    unit_iri,
)
from foonql.rdf.store import VALUES_BATCH, KnowledgeBase

__all__ = ["MergeReport", "Readings", "SourceInfo", "existing_iris", "merge_stream", "merge_subgraphs", "source_namer"]

_EXISTING = """SELECT DISTINCT ?iri WHERE {{ VALUES ?iri {{ {values} }} ?iri ?p ?o }}"""


@dataclass(frozen=True, slots=True)
class SourceInfo:
    """What the store keeps of a source file: the videos it annotates, its unit count and its identity.

    A file is identified by its path relative to what was loaded and the
    ``digest`` of its content, which make its ``iri``
    (:func:`~foonql.rdf.iris.source_iri`): the same file loaded again is the
    same source, two files of one name are two. Without an ``iri`` the
    source is identified by its name alone.
    """

    videos: tuple[str, ...] = ()
    units_read: int | None = None
    digest: str | None = None
    iri: str | None = None

    def iri_for(self, name: str) -> str:
        return self.iri or str(source_iri(name))


@dataclass(frozen=True, slots=True)
class MergeReport:
    """What one merge did."""

    units_read: int
    units_added: int
    units_known: int
    nodes_added: int
    triples_added: int
    sources: int


_KINDS = ("object", "state", "motion")
_TYPE_IRIS = {"object": object_type_iri, "state": state_type_iri, "motion": motion_type_iri}

Readings = Mapping[str, tuple[SourceInfo, Sequence[FunctionalUnit]]]
"""One chunk of a load: each source's name with what is known of it and its units in the source's order."""


def _labels(units: Iterable[FunctionalUnit]) -> dict[str, dict[str, set[int]]]:
    """Every object, state and motion label of ``units`` with the index numbers they are given.

    A label seen only as an ingredient or related object (which carry no
    number) has none, unless its own object line gives it one.
    """
    labels: dict[str, dict[str, set[int]]] = {kind: {} for kind in _KINDS}

    def note(kind: str, label: str, number: int | None) -> None:
        numbers = labels[kind].setdefault(label, set())
        if number is not None:
            numbers.add(number)

    for unit in units:
        note("motion", unit.motion.motion_type, unit.motion.motion_id)
        for node in (*unit.input_nodes, *unit.output_nodes):
            note("object", node.label, node.object_id)
            for state in node.states:
                note("state", state.label, state.state_id)
                for item in (*state.ingredients, *([state.related] if state.related else [])):
                    note("object", item, None)
    return labels


def existing_iris(kb: KnowledgeBase, iris: Iterable[str]) -> set[str]:
    """Which of ``iris`` (generated by foonql, never user text) the store holds as subjects."""
    iris = list(iris)
    found: set[str] = set()
    for start in range(0, len(iris), VALUES_BATCH):
        values = " ".join(f"<{iri}>" for iri in iris[start:start + VALUES_BATCH])
        found.update(row[0] for row in kb.select(_EXISTING.format(values=values)))
    return found


def source_namer(kb: KnowledgeBase) -> Callable[[str, str], str]:
    """A function giving the name each file ``(relative path, content digest)`` goes by in ``kb``.

    A file the store already holds keeps its stored name; otherwise its name
    is its path, followed by the start of its digest when another source
    (stored, or named earlier by the same function) already has that name.
    """
    try:
        stored = dict(kb.named_select("read_source_names"))
    except StoreError as error:
        raise MergeError(f"merge aborted, nothing changed: {error}") from error
    taken = set(stored.values())

    def name_of(path: str, digest: str) -> str:
        iri = str(source_iri(path, digest))
        name = stored.get(iri)
        if name is None:
            name = path if path not in taken else f"{path} [{digest[:8]}]"
            stored[iri] = name
            taken.add(name)
        return name

    return name_of


def merge_subgraphs(kb: KnowledgeBase, subgraphs: Iterable[Subgraph]) -> MergeReport:
    """Merge the units of ``subgraphs`` into ``kb`` as one transaction; return what changed.

    Raises
    ------
    MergeError
        When the store refuses the update; it then holds what it held before.
    """
    readings = {sg.name: (SourceInfo(sg.videos, len(sg.units)), [unit.with_sources(frozenset({sg.name}))
                                                                 for unit in sg.units])
                for sg in subgraphs}
    return merge_stream(kb, [readings])


class _Merge:
    """What a streaming merge knows between chunks: what it has written or found, and its counts.

    Every statement it writes derives from the identity of what it states (a
    unit, a unit as read in one source, a node, a label, a source), never from
    what the store holds: the store only says what need not be written again.
    So two loads, one after the other in either order or both at once, leave
    the same triples.
    """

    def __init__(self, kb: KnowledgeBase, empty: bool):
        self.kb = kb
        self.empty = empty  # nothing to ask the store: all it will hold this load wrote
        self.seen: set[str] = set()  # unit, reading, node and source IRIs in the store or written by this load
        self.units: set[str] = set()  # the units of this load
        self.labels: set[tuple[str, str, int | None]] = set()
        self.units_read = self.units_added = self.units_known = self.nodes_added = 0
        self.sources: set[str] = set()

    def chunk(self, readings: Readings) -> Iterator[str]:
        """The statements of one chunk, what the store and the chunks before it do not hold, by entity.

        Each string holds whole entities (a source, a label, a node with its
        states, a unit with its new readings), and a unit comes after the
        nodes and sources it names: statements sent in several requests
        never leave half of an entity.
        """
        source_iris = {name: info.iri_for(name) for name, (info, _) in readings.items()}
        firsts: dict[str, dict[str, tuple[int, FunctionalUnit]]] = {}  # unit IRI -> source IRI -> (place, unit)
        nodes: dict[str, ObjectNode] = {}
        for name, (_, units) in readings.items():
            source, place = source_iris[name], 0
            for unit in units:
                seen = firsts.setdefault(str(unit_iri(unit)), {})
                if source not in seen:  # a unit twice in one source is read at its first place
                    seen[source] = (place, unit)
                    place += 1
                for node in (*unit.input_nodes, *unit.output_nodes):
                    nodes.setdefault(str(node_iri(node)), node)
            self.units_read += len(units)
        reading_iris = {(unit, source): reading_iri(unit, source) for unit, seen in firsts.items() for source in seen}
        asked = [*firsts, *reading_iris.values(), *nodes, *source_iris.values()]
        found = set() if self.empty else existing_iris(self.kb, [iri for iri in asked if iri not in self.seen])
        # found: held before this load (what it wrote is in self.seen, so an empty store is never asked)
        known = {iri for iri in asked if iri in self.seen or iri in found}
        self.sources.update(source_iris.values())
        for name, (info, _) in readings.items():
            if source_iris[name] not in known:
                yield "\n".join(source_lines(source_iris[name], name, info.videos, info.units_read, info.digest))
        for kind, labels in _labels(unit for _, units in readings.values() for unit in units).items():
            for label, numbers in labels.items():
                new = [number for number in sorted(numbers) or [None] if (kind, label, number) not in self.labels]
                self.labels.update((kind, label, number) for number in new)
                if new:
                    yield "\n".join(line for number in new for line in type_lines(kind, label, number))
        for iri, node in nodes.items():
            self.nodes_added += iri not in known
            if iri not in self.seen:
                yield "\n".join(node_lines(node))
        for iri, seen in firsts.items():
            if iri not in self.units:
                self.units.add(iri)
                self.units_known += iri in found
                self.units_added += iri not in found
            new = [source for source in seen if reading_iris[(iri, source)] not in known]
            if new:
                lines = unit_lines(next(iter(seen.values()))[1], iri, new)
                for source in new:
                    place, unit = seen[source]
                    lines += reading_lines(unit, iri, source, place)
                yield "\n".join(lines)
        self.seen.update(asked)


def merge_stream(kb: KnowledgeBase, chunks: Iterable[Readings]) -> MergeReport:
    """Merge ``chunks`` of sources with their units into ``kb``, all or nothing.

    The chunks are made while the store reads the statements, so a load of
    any size holds one chunk at a time (and the IRIs it has written). An
    exception raised while making them (a broken file) aborts the load and
    leaves the store as it was. Units read counts each unit of a chunk once
    per source it is read in.

    The counts of the report are those of the store as the load found it: two
    loads at once into a remote endpoint may both count a unit as added.
    """
    try:
        triples_before = kb.triple_count()
        merge = _Merge(kb, empty=triples_before == 0)
    except StoreError as error:
        raise MergeError(f"merge aborted, nothing changed: {error}") from error

    def statements() -> Iterator[str]:
        for readings in chunks:
            yield from merge.chunk(readings)
            gc.collect(1)  # the chunk's young objects only

    # A load makes no reference cycles (none in a load of 10,000 generated units): reference counting
    # frees what it drops, and the cycle collector would only walk, again and again, what it keeps (the
    # IRIs written, the caches), at a cost growing with the load (41% of making the statements of
    # 100,000 units, 12% at 10,000). So during a load it runs on each chunk's young objects only.
    collecting = gc.isenabled()
    gc.disable()
    try:
        kb.add_statements(statements())
    except StoreError as error:
        nothing = "" if kb.kind == "remote" else ", nothing changed"
        raise MergeError(f"merge aborted{nothing}: {error}") from error
    finally:
        if collecting:
            gc.enable()
    return MergeReport(
        units_read=merge.units_read,
        units_added=merge.units_added,
        units_known=merge.units_known,
        nodes_added=merge.nodes_added,
        triples_added=kb.triple_count() - triples_before,
        sources=len(merge.sources),
    )
