"""The network's structure as integer arrays, read from an Oxigraph store and kept in its folder.

Retrieval needs, for each unit, its input and output objects, and for each
object who makes it and who needs it (:class:`foonql.algorithms.RetrievalIndex`).
At a million units the Python model (:meth:`KnowledgeBase.network`) holds
millions of objects; :func:`stored_index` builds the same structure at
level 3 straight from the store into numpy arrays instead:

- one scan per predicate (``foon:sequence``, ``foon:position``,
  ``foon:motionType``, ``foon:objectType``, ``foon:stateType``,
  ``foon:ingredient``, ``foon:relatedObject``), reading identities from the
  IRIs themselves (an occurrence's IRI holds its unit's and its node's hash
  and its reading's key, a type's IRI its label), so no term becomes a Python
  value twice; a unit read in several sources is indexed as its first reading,
  as :func:`~foonql.rdf.convert.network_from_rows` reads it;
- units in network order, objects numbered in order of first appearance, as
  :func:`~foonql.algorithms.build_index` numbers them, so the two are equal;
- kept in ``<store>/.foonql-index.npz`` with a fingerprint of the store's
  files, and read again in a fraction of a second while the store is
  unchanged (foonql's own writes drop it; a write by another tool changes the
  fingerprint).

Units and nodes are made as model objects only when asked for
(:attr:`StoredIndex.units`, :attr:`StoredIndex.nodes`): a unit so made has its
identity (inputs, motion type, outputs), not its times, flags or sources.
"""

from __future__ import annotations

import os
from array import array
from collections.abc import Callable, Iterator, Mapping, Sequence
from dataclasses import dataclass
from pathlib import Path
from urllib.parse import unquote

import numpy as np
import pyoxigraph as ox

from foonql.model import FunctionalUnit, MotionNode, ObjectNode, ObjectRef, State
from foonql.rdf.index_file import INDEX_FILE, drop_stored_index, fingerprint
from foonql.rdf.iris import _node_hash
from foonql.rdf.namespace import FOON, FOONID

__all__ = ["StoredIndex", "stored_index", "build_stored_index", "drop_stored_index", "fingerprint", "INDEX_FILE"]

_VERSION = 2
_BASE = str(FOONID)
_UNIT, _NODE = f"{_BASE}unit/", f"{_BASE}node/"
RDFS_LABEL = "http://www.w3.org/2000/01/rdf-schema#label"
_HASH = 20  # hex digits of a node or unit hash (iris._digest)


class Rows(Sequence):
    """Rows of small integers kept as one flat array and row offsets (CSR); a row reads as a tuple."""

    def __init__(self, offsets: np.ndarray, values: np.ndarray):
        self.offsets_array, self.values_array = offsets, values
        self._offsets = array("q", offsets.astype(np.int64).tobytes())
        self._values = array("i", values.astype(np.int32).tobytes())

    def __len__(self) -> int:
        return len(self._offsets) - 1

    def __getitem__(self, row: int) -> tuple[int, ...]:
        if row < 0:
            row += len(self)
        return tuple(self._values[self._offsets[row]:self._offsets[row + 1]])

    def __iter__(self) -> Iterator[tuple[int, ...]]:
        values, offsets = self._values, self._offsets
        for row in range(len(offsets) - 1):
            yield tuple(values[offsets[row]:offsets[row + 1]])


def _rows(keys: np.ndarray, values: np.ndarray, count: int) -> Rows:
    """Rows ``0..count-1`` holding ``values[i]`` in row ``keys[i]``, in the given order within a row."""
    order = np.argsort(keys, kind="stable")
    offsets = np.zeros(count + 1, np.int64)
    np.cumsum(np.bincount(keys, minlength=count), out=offsets[1:])
    return Rows(offsets, values[order])


class _NodeIds(Mapping):
    """Node key at level 3 -> node id, through the node's hash (sorted hashes, binary search)."""

    def __init__(self, hashes: np.ndarray):
        self._order = np.argsort(hashes, kind="stable")
        self._sorted = hashes[self._order]

    def get(self, key, default=None):
        digest = _node_hash(key).encode("ascii")
        at = int(np.searchsorted(self._sorted, digest))
        if at < len(self._sorted) and self._sorted[at] == digest:
            return int(self._order[at])
        return default

    def __getitem__(self, key) -> int:
        found = self.get(key)
        if found is None:
            raise KeyError(key)
        return found

    def __contains__(self, key) -> bool:
        return self.get(key) is not None

    def __len__(self) -> int:
        return len(self._sorted)

    def __iter__(self):
        raise TypeError("the node ids of a stored index are looked up by key, not listed")


class _Lazy(Sequence):
    """Model objects made from the arrays on first use, then kept."""

    def __init__(self, count: int, make):
        self._made: dict[int, object] = {}
        self._count, self._make = count, make

    def __len__(self) -> int:
        return self._count

    def __getitem__(self, item: int):
        if item < 0:
            item += self._count
        if not 0 <= item < self._count:
            raise IndexError(item)
        made = self._made.get(item)
        if made is None:
            made = self._made[item] = self._make(item)
        return made


@dataclass(eq=False)
class StoredIndex:
    """The structure of the store's network at level 3 (see the module's docstring); arrays by unit or node id."""

    arrays: dict[str, np.ndarray]

    def __post_init__(self) -> None:
        a = self.arrays
        self.unit_count, self.node_count = len(a["unit_hash"]), len(a["node_hash"])
        self.inputs = Rows(a["in_offsets"], a["in_values"])
        self.outputs = Rows(a["out_offsets"], a["out_values"])
        ins, outs = self._entries("in"), self._entries("out")
        made = ~np.isin(outs[0] * self.node_count + outs[1], ins[0] * self.node_count + ins[1])
        self.products = _rows(outs[0][made], outs[1][made], self.unit_count)
        self.producers = _rows(outs[1][made], outs[0][made], self.node_count)
        self.consumers = _rows(ins[1], ins[0], self.node_count)
        self.ids = _NodeIds(a["node_hash"])
        self.labels = a["labels"].tolist()
        self.motions = [self.labels[item] for item in a["unit_motion"].tolist()]
        self.nodes = _Lazy(self.node_count, self._node)
        self.units = _Lazy(self.unit_count, self._unit)

    def _entries(self, side: str) -> tuple[np.ndarray, np.ndarray]:
        """(unit id, node id) of every distinct input or output."""
        offsets = self.arrays[f"{side}_offsets"]
        units = np.repeat(np.arange(self.unit_count, dtype=np.int64), np.diff(offsets))
        return units, self.arrays[f"{side}_values"].astype(np.int64)

    def unit_iri(self, unit: int) -> str:
        """The IRI of unit ``unit``."""
        return f"{_UNIT}{self.arrays['unit_hash'][unit].decode('ascii')}"

    def store_units(self, read: Callable[[str], FunctionalUnit]) -> Sequence[FunctionalUnit]:
        """The units as ``read(IRI)`` gives them (the store's own: times, ids, sources), each made on first use.

        For a :class:`~foonql.algorithms.RetrievalIndex` over the arrays whose
        task trees hold the units as the network reads them, not only their structure.
        """
        return _Lazy(self.unit_count, lambda unit: read(self.unit_iri(unit)))

    def raw_ids(self) -> np.ndarray:
        """The ids of objects no unit makes (the default kitchen)."""
        return np.flatnonzero(np.diff(self.producers.offsets_array) == 0)

    def _node(self, node: int) -> ObjectNode:
        a, labels = self.arrays, self.labels
        states = []
        for state in range(a["state_offsets"][node], a["state_offsets"][node + 1]):
            start, end = a["ingredient_offsets"][state], a["ingredient_offsets"][state + 1]
            related = int(a["state_related"][state])
            states.append(State(labels[a["state_label"][state]],
                                frozenset(labels[item] for item in a["ingredients"][start:end]),
                                labels[related] if related >= 0 else None))
        return ObjectNode(labels[a["node_label"][node]], tuple(states))

    def _unit(self, unit: int) -> FunctionalUnit:
        nodes = self.nodes
        return FunctionalUnit(tuple(ObjectRef(nodes[item]) for item in self.inputs[unit]),
                              MotionNode(self.motions[unit]),
                              tuple(ObjectRef(nodes[item]) for item in self.outputs[unit]))


# ---------------------------------------------------------------- building


def _values(store: ox.Store, predicate: str) -> Iterator[tuple[str, str]]:
    """(subject, object) values of every ``predicate`` triple of the default graph."""
    for quad in store.quads_for_pattern(None, ox.NamedNode(predicate), None, ox.DefaultGraph()):
        yield quad.subject.value, quad.object.value


def _label(iri: str) -> str:
    return unquote(iri.rsplit("/", 1)[1])


class _Interned(dict):
    def id(self, key) -> int:
        found = self.get(key)
        if found is None:
            found = self[key] = len(self)
        return found


def _source_names(store: ox.Store) -> dict[str, str]:
    """Each source's reading key (the end of its IRI, :func:`~foonql.rdf.iris.reading_key`) with its name."""
    query = f"SELECT ?source ?name WHERE {{ ?source a <{FOON.Source}> ; <{RDFS_LABEL}> ?name }}"
    return {row["source"].value.rsplit("/", 1)[1]: row["name"].value for row in store.query(query)}


def _first_readings(store: ox.Store) -> tuple[dict[str, int], list[str]]:
    """Unit ids in network order, and the reading key of each unit's first reading.

    As :func:`~foonql.rdf.convert.network_from_rows` reads them: a unit
    reads as its reading in the source whose name sorts first, then by place
    there; units come in that order, then by IRI.
    """
    names = _source_names(store)
    start = len(_UNIT)
    first: dict[str, tuple[str, int, str]] = {}
    for subject, value in _values(store, str(FOON.sequence)):  # unit/<u>/motion/<key>
        if subject.startswith(_UNIT):
            unit, key = subject[start:start + _HASH], subject[start + _HASH + len("/motion/"):]
            order = (names.get(key, ""), int(value), key)
            if unit not in first or order < first[unit]:
                first[unit] = order
    ordered = sorted(first, key=lambda unit: (first[unit], unit))
    return {unit: number for number, unit in enumerate(ordered)}, [first[unit][2] for unit in ordered]


def build_stored_index(store: ox.Store) -> StoredIndex:
    """Build the index of the network in ``store`` (see the module's docstring)."""
    unit_ids, first_keys = _first_readings(store)
    occurrence_unit, occurrence_key, occurrence_node = array("i"), array("q"), array("i")
    state_node, state_position, state_iris = array("i"), array("i"), _Interned()
    temporary = _Interned()  # node hash -> id in order met; renumbered below
    start, node_start = len(_UNIT), len(_NODE)
    for subject, value in _values(store, str(FOON.position)):
        if subject.startswith(_UNIT):  # unit/<u>/in/<n>/<key> or unit/<u>/out/<n>/<key>
            unit = unit_ids.get(subject[start:start + _HASH])
            side = subject[start + _HASH + 1:start + _HASH + 3] == "ou"
            node_at = start + _HASH + (5 if side else 4)  # after "/out/" or "/in/"
            if unit is None or subject[node_at + _HASH + 1:] != first_keys[unit]:
                continue  # another reading of the unit
            occurrence_unit.append(unit)
            occurrence_key.append(side << 32 | int(value))
            occurrence_node.append(temporary.id(subject[node_at:node_at + _HASH]))
        elif subject.startswith(_NODE):  # node/<n>/s<place>, a position per file that listed it
            state = state_iris.id(subject)
            if state == len(state_node):
                state_node.append(temporary.id(subject[node_start:node_start + _HASH]))
                state_position.append(int(value))
            else:
                state_position[state] = min(state_position[state], int(value))  # it reads at its smallest
    del first_keys
    arrays = _structure(np.frombuffer(occurrence_unit, np.int32), np.frombuffer(occurrence_key, np.int64),
                        np.frombuffer(occurrence_node, np.int32), len(unit_ids))
    first_seen = arrays.pop("first_seen")  # final id -> temporary id
    hashes = np.array(list(temporary), dtype=f"S{_HASH}")
    arrays["node_hash"] = hashes[first_seen]
    arrays["unit_hash"] = np.array(sorted(unit_ids, key=unit_ids.get), dtype=f"S{_HASH}")
    labels = _Interned()
    final = np.full(len(temporary), -1, np.int64)
    final[first_seen] = np.arange(len(first_seen))
    _describe(store, arrays, labels, temporary, final, state_iris,
              np.frombuffer(state_node, np.int32), np.frombuffer(state_position, np.int32))
    motion = np.zeros(len(unit_ids), np.int32)
    for subject, value in _values(store, str(FOON.motionType)):  # on each reading's motion node
        unit = unit_ids.get(subject[start:start + _HASH]) if subject.startswith(_UNIT) else None
        if unit is not None:
            motion[unit] = labels.id(_label(value))  # every reading of a unit has its one motion type
    arrays["unit_motion"] = motion
    arrays["labels"] = np.array(list(labels) or [""], dtype=str)
    return StoredIndex(arrays)


def _structure(units: np.ndarray, keys: np.ndarray, nodes: np.ndarray, unit_count: int) -> dict[str, np.ndarray]:
    """Distinct inputs and outputs per unit, in position order, nodes renumbered by first appearance."""
    order = np.lexsort((keys, units))
    units, sides, nodes = units[order].astype(np.int64), keys[order] >> 32, nodes[order].astype(np.int64)
    span = int(nodes.max()) + 1 if len(nodes) else 1
    # a node twice on one side of a unit counts once (its first position)
    _, first = np.unique((units * 2 + sides) * span + nodes, return_index=True)
    keep = np.sort(first)
    units, sides, nodes = units[keep], sides[keep], nodes[keep]
    _, first_at = np.unique(nodes, return_index=True)  # numbering by first appearance over units in order
    first_seen = nodes[np.sort(first_at)]
    renumber = np.empty(span, np.int64)
    renumber[first_seen] = np.arange(len(first_seen))
    nodes = renumber[nodes]
    arrays = {"first_seen": first_seen}
    for name, side in (("in", 0), ("out", 1)):
        mask = sides == side
        rows = _rows(units[mask], nodes[mask], unit_count)
        arrays[f"{name}_offsets"], arrays[f"{name}_values"] = rows.offsets_array, rows.values_array.astype(np.int32)
    return arrays


def _describe(store: ox.Store, arrays: dict, labels: _Interned, temporary: _Interned, final: np.ndarray,
              state_iris: _Interned, state_node: np.ndarray, state_position: np.ndarray) -> None:
    """Labels and states of the indexed nodes, from their type IRIs."""
    node_prefix = _NODE
    count = int((final >= 0).sum())
    node_label = np.zeros(count, np.int32)
    for subject, value in _values(store, str(FOON.objectType)):
        if subject.startswith(node_prefix):
            node = temporary.get(subject[len(node_prefix):])
            if node is not None and final[node] >= 0:
                node_label[final[node]] = labels.id(_label(value))
    state_owner = final[state_node] if len(state_node) else np.zeros(0, np.int64)
    kept = np.flatnonzero(state_owner >= 0)
    order = kept[np.lexsort((state_position[kept], state_owner[kept]))]  # states by node, then position
    slot = np.full(len(state_iris), -1, np.int64)
    slot[order] = np.arange(len(order))
    state_label = np.zeros(len(order), np.int32)
    related = np.full(len(order), -1, np.int32)
    ingredient_state, ingredient_label = array("i"), array("i")
    for predicate in ("stateType", "relatedObject", "ingredient"):
        for subject, value in _values(store, str(FOON[predicate])):
            state = state_iris.get(subject)
            if state is None or slot[state] < 0:
                continue
            label = labels.id(_label(value))
            if predicate == "stateType":
                state_label[slot[state]] = label
            elif predicate == "relatedObject":
                related[slot[state]] = label
            else:
                ingredient_state.append(int(slot[state]))
                ingredient_label.append(label)
    ingredients = _rows(np.frombuffer(ingredient_state, np.int32).astype(np.int64),
                        np.frombuffer(ingredient_label, np.int32), len(order))
    states = _rows(state_owner[order], np.arange(len(order)), count)
    arrays.update(node_label=node_label, state_offsets=states.offsets_array, state_label=state_label,
                  state_related=related, ingredient_offsets=ingredients.offsets_array,
                  ingredients=ingredients.values_array)


# ---------------------------------------------------------------- persistence


def stored_index(store: ox.Store, folder: Path | None, seen: tuple[str, ...] | None = None) -> StoredIndex:
    """The index of ``store``: read from ``folder`` when kept there for the store as it is, else built (and kept).

    ``seen`` is the :func:`fingerprint` of the folder when ``store`` (a
    read-only handle, which sees the store as it was then) was opened; a
    writable handle sees the store as it is now. An index is kept only when
    the files still are as the handle saw them.
    """
    if folder is None:
        return build_stored_index(store)
    path = folder / INDEX_FILE
    now = fingerprint(folder)
    seen = now if seen is None else seen
    try:
        with np.load(path, allow_pickle=False) as saved:
            if int(saved["version"]) == _VERSION and tuple(saved["fingerprint"].tolist()) == seen:
                return StoredIndex({name: saved[name] for name in saved.files if name not in ("version", "fingerprint")})
    except (OSError, ValueError, KeyError):
        pass
    index = build_stored_index(store)
    if not (seen == now == fingerprint(folder)):
        return index  # another process wrote meanwhile: this index is of the store as this handle sees it
    partial = folder / f"{INDEX_FILE}.partial"
    try:
        with open(partial, "wb") as file:
            np.savez(file, version=_VERSION, fingerprint=np.array(seen, dtype=str), **index.arrays)
        os.replace(partial, path)
    except OSError:
        partial.unlink(missing_ok=True)  # a read-only folder: the index is only not kept
    return index
