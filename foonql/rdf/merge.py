"""Merging subgraphs into the universal FOON: the paper's Algorithm 1, as SPARQL.

For a batch of subgraphs (all files of one load), foonql

1. merges the batch's own duplicates in memory (a unit seen twice keeps its
   first annotation and gathers both sources);
2. asks the store, in SELECTs of a few thousand IRIs each, which of the
   batch's units, object nodes and labels it already holds (their IRIs derive
   from identity);
3. streams, as Turtle made while the store reads it, the new units with their
   motion nodes and occurrences, the new object nodes and labels, the
   sources, and a ``prov:wasDerivedFrom`` for every unit already present
   (:meth:`KnowledgeBase.add_statements`: Oxigraph's parser and bulk loader).

A load lands whole or not at all (a transaction in memory, a checkpoint on
disk, one ``INSERT DATA`` remotely), and loading the same files again changes
nothing.

References
----------
Paulius et al., "Functional Object-Oriented Network for Manipulation
Learning", IROS 2016, Algorithm 1.
"""

from __future__ import annotations

from collections.abc import Iterable, Iterator, Mapping
from dataclasses import dataclass

from foonql.errors import MergeError, StoreError
from foonql.model import FoonNetwork, Subgraph
from foonql.rdf.convert import BASE, node_lines, provenance_line, source_lines, type_lines, unit_lines
from foonql.rdf.iris import (
    motion_type_iri,
    node_iri,
    object_type_iri,
    source_iri,
    state_type_iri,
    unit_iri,
)
from foonql.rdf.store import KnowledgeBase

__all__ = ["MergeReport", "SourceInfo", "merge_subgraphs", "merge_units", "source_names"]

_EXISTING = """SELECT ?iri WHERE {{ VALUES ?iri {{ {values} }} ?iri a ?class }}"""
_EXISTING_BATCH = 4096
"""IRIs asked about per query: a load of a million units asks in pieces the server accepts."""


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


def _labels(network: FoonNetwork) -> dict[str, dict[str, int | None]]:
    """Every object, state and motion label of the batch with its first index number.

    A label seen only as an ingredient or related object (which carry no
    number) takes the number of its own object line wherever that comes.
    """
    labels: dict[str, dict[str, int | None]] = {kind: {} for kind in _KINDS}
    items: list[str] = []

    def note(kind: str, label: str, number: int | None) -> None:
        if labels[kind].get(label) is None:
            labels[kind][label] = number

    for unit in network:
        note("motion", unit.motion.motion_type, unit.motion.motion_id)
        for node in (*unit.input_nodes, *unit.output_nodes):
            note("object", node.label, node.object_id)
            for state in node.states:
                note("state", state.label, state.state_id)
                items += state.ingredients
                if state.related:
                    items.append(state.related)
    for item in items:
        labels["object"].setdefault(item, None)
    return labels


def _numbered(labels: dict[str, int | None], new: list[str], used: set[int]) -> dict[str, int]:
    """Index numbers for the ``new`` labels: their own where no other label has it, else fresh ones.

    ``used`` holds the numbers of the labels already stored; fresh numbers
    count up from the largest number in use, so they clash with none.
    """
    taken = set(used)
    numbers: dict[str, int] = {}
    for label in new:
        number = labels[label]
        if number is not None and number not in taken:
            numbers[label] = number
            taken.add(number)
    fresh = max(taken, default=0) + 1
    for label in new:
        if label not in numbers:
            numbers[label] = fresh
            fresh += 1
    return numbers


def _used_numbers(kb: KnowledgeBase) -> dict[str, set[int]]:
    """The index numbers the store's object, state and motion types already hold."""
    used: dict[str, set[int]] = {kind: set() for kind in _KINDS}
    for cls, number in kb.named_select("label_ids"):
        used[cls.rsplit("#", 1)[-1].removesuffix("Type").lower()].add(int(number))
    return used


def _existing(kb: KnowledgeBase, iris: Iterable[str]) -> set[str]:
    """Which of ``iris`` (generated by foonql, never user text) the store holds."""
    iris = list(iris)
    found: set[str] = set()
    for start in range(0, len(iris), _EXISTING_BATCH):
        values = " ".join(f"<{iri}>" for iri in iris[start:start + _EXISTING_BATCH])
        found.update(row[0] for row in kb.select(_EXISTING.format(values=values)))
    return found


def source_names(kb: KnowledgeBase, files: Iterable[tuple[str, str]]) -> list[str]:
    """The name each file ``(relative path, content digest)`` goes by in ``kb``.

    A file the store already holds keeps its stored name; otherwise its name
    is its path, followed by the start of its digest when another source
    (stored, or earlier in ``files``) already has that name.
    """
    try:
        stored = dict(kb.named_select("read_source_names"))
    except StoreError as error:
        raise MergeError(f"merge aborted, nothing changed: {error}") from error
    taken = set(stored.values())
    names = []
    for path, digest in files:
        iri = str(source_iri(path, digest))
        name = stored.get(iri)
        if name is None:
            name = path if path not in taken else f"{path} [{digest[:8]}]"
            stored[iri] = name
            taken.add(name)
        names.append(name)
    return names


def merge_subgraphs(kb: KnowledgeBase, subgraphs: Iterable[Subgraph]) -> MergeReport:
    """Merge the units of ``subgraphs`` into ``kb`` as one transaction; return what changed.

    Raises
    ------
    MergeError
        When the store refuses the update; it then holds what it held before.
    """
    subgraphs = list(subgraphs)
    batch = FoonNetwork()
    for subgraph in subgraphs:
        batch.add_all(subgraph.units)
    sources = {sg.name: SourceInfo(sg.videos, len(sg.units)) for sg in subgraphs}
    return merge_units(kb, batch, sources)


def merge_units(kb: KnowledgeBase, batch: FoonNetwork, sources: Mapping[str, SourceInfo]) -> MergeReport:
    """Merge the unique units of ``batch``, read from ``sources``, into ``kb`` in one update."""
    units = {str(unit_iri(unit)): unit for unit in batch}
    source_iris = {name: info.iri_for(name) for name, info in sources.items()}
    for name in batch.sources() - source_iris.keys():
        source_iris[name] = str(source_iri(name))
    nodes = {str(node_iri(node)): node for node in batch.object_nodes(3).values()}
    labels = _labels(batch)
    type_iris = {
        (kind, label): str(iri_of(label))
        for kind, iri_of in (("object", object_type_iri), ("state", state_type_iri), ("motion", motion_type_iri))
        for label in labels[kind]
    }
    try:
        known = _existing(kb, [*units, *nodes, *type_iris.values(), *source_iris.values()])
        used = _used_numbers(kb)
        sequence = kb.unit_count()
        triples_before = kb.triple_count()
    except StoreError as error:
        raise MergeError(f"merge aborted, nothing changed: {error}") from error

    new_units = [iri for iri in units if iri not in known]
    new_nodes = [node for iri, node in nodes.items() if iri not in known]

    def statements() -> Iterator[str]:
        for name, info in sources.items():
            if source_iris[name] not in known:
                yield from source_lines(source_iris[name], name, info.videos, info.units_read, info.digest)
        for kind in _KINDS:
            new = [label for label in labels[kind] if type_iris[(kind, label)] not in known]
            for label, number in _numbered(labels[kind], new, used[kind]).items():
                yield from type_lines(kind, label, number)
        for node in new_nodes:
            yield from node_lines(node)
        added = 0
        for iri, unit in units.items():
            if iri in known:
                yield from (provenance_line(iri, source_iris[name]) for name in sorted(unit.sources))
            else:
                yield from unit_lines(unit, iri, sequence + added, source_iris)
                added += 1

    try:
        kb.add_statements(statements())
    except StoreError as error:
        raise MergeError(f"merge aborted, nothing changed: {error}") from error
    added = len(new_units)
    return MergeReport(
        units_read=batch.units_read,
        units_added=added,
        units_known=len(units) - added,
        nodes_added=len(new_nodes),
        triples_added=kb.triple_count() - triples_before,
        sources=len(sources),
    )
