"""Model <-> RDF: the triples of units, nodes and sources, and the network back from rows.

Writing produces SPARQL statements (one ``s p o ; p o .`` string each) whose
literals are escaped (quotes, backslashes, line breaks), ready for one ``INSERT DATA`` that declares
:data:`BASE` (instance IRIs are written relative to it) and the ``foon:``,
``prov:``, ``rdf:`` and ``rdfs:`` prefixes; reading rebuilds
:class:`~foonql.model.FoonNetwork` from the rows of the queries in
``queries/read_*.rq``.
"""

from __future__ import annotations

import re
from collections import defaultdict
from collections.abc import Iterable, Iterator, Mapping
from functools import lru_cache

import pyoxigraph

from foonql.model import DerivedUnit, FoonNetwork, FunctionalUnit, MotionNode, ObjectNode, ObjectRef, State
from foonql.rdf.iris import (
    motion_type_iri,
    reading_key,
    node_hash,
    node_iri,
    object_type_iri,
    state_type_iri,
)
from foonql.rdf.namespace import FOON, FOONID, PROV

__all__ = [
    "BASE",
    "unit_lines",
    "derived_unit_lines",
    "expansion_lines",
    "node_lines",
    "type_lines",
    "source_lines",
    "reading_lines",
    "label_numbers",
    "nodes_from_rows",
    "network_from_rows",
    "readings_from_rows",
    "network_from_triples",
    "rows_from_triples",
    "NETWORK_PREDICATES",
    "NETWORK_CLASSES",
]

BASE = f"BASE <{FOONID}>\n"
_BASE_IRI = str(FOONID)
_BASE_LENGTH = len(_BASE_IRI)
_URL = re.compile(r"https?://[^\s<>\"{}|\\^`]+")


def _is_iri(video: str) -> bool:
    """Whether a video line is a web address the stores take as an IRI (``http://[x`` is not: a comment)."""
    if not _URL.fullmatch(video):
        return False
    try:
        pyoxigraph.NamedNode(video)
    except ValueError:
        return False
    return True


_RDFS = "http://www.w3.org/2000/01/rdf-schema#"
_DOUBLE = "<http://www.w3.org/2001/XMLSchema#double>"
_SHORT = ((FOON._NS, "foon:"), (PROV._NS, "prov:"), (_RDFS, "rdfs:"))


@lru_cache(maxsize=4096)  # bounded: the IRIs outside foonql's base include every video a file names
def _vocabulary(iri: str) -> str:
    for namespace, prefix in _SHORT:
        if iri.startswith(namespace):
            return prefix + iri[len(namespace):]
    return f"<{iri}>"


def _i(iri: str) -> str:
    """An IRI as written in the update: relative to BASE, prefixed, or whole."""
    if iri.startswith(_BASE_IRI):
        return f"<{iri[_BASE_LENGTH:]}>"
    return _vocabulary(iri)


_ESCAPES = str.maketrans({"\\": "\\\\", '"': '\\"', "\n": "\\n", "\r": "\\r"})


@lru_cache(maxsize=65536)
def _lit(value: str) -> str:
    """A string as a SPARQL literal: its quotes, backslashes and line breaks escaped, so no text ends it."""
    return f'"{value.translate(_ESCAPES)}"'


def _double(value: float) -> str:
    """A number as an ``xsd:double`` literal (its shortest decimal form, as rdflib writes it)."""
    return f'"{float(value)!r}"^^{_DOUBLE}'


def type_lines(kind: str, label: str, label_id: int | None) -> list[str]:
    """Triples of an object, state or motion type: its class, label and index number."""
    iri, cls = {
        "object": (object_type_iri, FOON.ObjectType),
        "state": (state_type_iri, FOON.StateType),
        "motion": (motion_type_iri, FOON.MotionType),
    }[kind]
    statement = f"{_i(iri(label))} a {_i(cls)} ; rdfs:label {_lit(label)}"
    if label_id is not None:
        statement += f" ; foon:labelId {int(label_id)}"
    return [statement + " ."]


def _canonical_order(node: ObjectNode) -> list[int]:
    """The place of each of ``node``'s states in the order of its identity (:func:`~foonql.rdf.iris.node_hash`)."""
    ranked = sorted(range(len(node.states)), key=lambda i: _state_key(node.states[i]))
    places = [0] * len(ranked)
    for place, index in enumerate(ranked):
        places[index] = place
    return places


def _state_key(state: State) -> tuple:
    return state.label, sorted(state.ingredients), state.related or ""


def node_lines(node: ObjectNode) -> list[str]:
    """Statements of one object node and its states.

    A state's IRI comes from its place in the node's identity, so every load
    writes the same triples for it; its ``foon:position`` is its place in the
    file (two files listing the states in two orders give a state two
    positions, and it reads back at the smaller).
    """
    subject = _i(node_iri(node))
    state_refs = [f"{subject[:-1]}/s{place}>" for place in _canonical_order(node)]
    head = f"{subject} a foon:ObjectNode ; rdfs:label {_lit(str(node))} ; " \
           f"foon:objectType {_i(object_type_iri(node.label))}"
    lines = [head + "".join(f" ; foon:state {ref}" for ref in state_refs) + " ."]
    for position, (ref, state) in enumerate(zip(state_refs, node.states)):
        parts = [f"{ref} foon:position {position} ; foon:stateType {_i(state_type_iri(state.label))}"]
        parts += (f"foon:ingredient {_i(object_type_iri(item))}" for item in sorted(state.ingredients))
        if state.related:
            parts.append(f"foon:relatedObject {_i(object_type_iri(state.related))}")
        lines.append(" ; ".join(parts) + " .")
    return lines


def _occurrence_lines(unit_ref: str, side: str, refs: tuple[ObjectRef, ...], source: str, key: str) -> Iterator[str]:
    link = "foon:hasInput" if side == "in" else "foon:hasOutput"
    for position, ref in enumerate(refs):
        node_hash_ = node_hash(ref.node)
        occurrence = f"{unit_ref[:-1]}/{side}/{node_hash_}/{key}>"
        yield f"{unit_ref} {link} {occurrence} ."
        parts = [f"{occurrence} foon:object <node/{node_hash_}> ; foon:position {position} ; "
                 f"prov:wasDerivedFrom {source}"]
        if ref.moving is not None:
            parts.append(f"foon:motionIdentifier {int(ref.moving)}")
        if ref.goal:
            parts.append("foon:goal true")
        if ref.goal_field is not None:
            parts.append(f"foon:goalField {_lit(ref.goal_field)}")
        yield " ; ".join(parts) + " ."


def unit_lines(unit: FunctionalUnit, iri: str, source_iris: Iterable[str]) -> list[str]:
    """Statements of one unit's identity: its class, input and output nodes and the sources it was read from."""
    shortcuts = [f"foon:input {_i(node_iri(node))}" for node in dict.fromkeys(unit.input_nodes)]
    shortcuts += (f"foon:output {_i(node_iri(node))}" for node in dict.fromkeys(unit.output_nodes))
    shortcuts += (f"prov:wasDerivedFrom {_i(source)}" for source in source_iris)
    return [" ; ".join([f"{_i(iri)} a foon:FunctionalUnit", *shortcuts]) + " ."]


def reading_lines(unit: FunctionalUnit, iri: str, source_iri: str, sequence: int) -> list[str]:
    """Statements of ``unit`` as read in one source: its motion node and occurrences, all marked with it.

    ``sequence`` is the unit's place among the units of that source. Every
    IRI derives from the unit's identity and the source's, so loading a file
    again, or two loads at once, write the same triples.
    """
    unit_ref, source = _i(iri), _i(source_iri)
    key = reading_key(source_iri)
    motion = unit.motion
    motion_ref = f"{unit_ref[:-1]}/motion/{key}>"
    parts = [f"{motion_ref} a foon:MotionNode ; foon:motionType {_i(motion_type_iri(motion.motion_type))} ; "
             f"foon:sequence {int(sequence)} ; prov:wasDerivedFrom {source}"]
    for prop, value in (("startTime", motion.start), ("endTime", motion.end), ("executor", motion.executor)):
        if value is not None:
            parts.append(f"foon:{prop} {_lit(value)}")
    if motion.intervals:
        parts.append(f"foon:intervals {_lit(_intervals_text(motion.intervals))}")
    if motion.composite:
        parts.append("foon:composite true")
    if motion.success_rate is not None:
        parts.append(f"foon:successRate {_double(motion.success_rate)}")
    lines = [f"{unit_ref} foon:motion {motion_ref} .", " ; ".join(parts) + " ."]
    lines += _occurrence_lines(unit_ref, "in", unit.inputs, source, key)
    lines += _occurrence_lines(unit_ref, "out", unit.outputs, source, key)
    return lines


def derived_unit_lines(derived: DerivedUnit, iri: str, original_iri: str, activity: str) -> list[str]:
    """Statements of one derived unit: its class, what it came from, its substitution."""
    substitution = derived.substitution
    ref = _i(iri)
    node = f"{ref[:-1]}/substitution>"
    return [f"{ref} a foon:DerivedUnit ; prov:wasDerivedFrom {_i(original_iri)} ; "
            f"prov:wasGeneratedBy {_i(activity)} ; foon:substitution {node} .",
            f"{node} a foon:Substitution ; foon:original {_i(object_type_iri(substitution.original))} ; "
            f"foon:substitute {_i(object_type_iri(substitution.substitute))} ; "
            f"foon:similarity {_double(substitution.score)} ; "
            f"foon:similarityMeasure {_lit(substitution.measure)} ."]


def expansion_lines(iri: str, measure: str, threshold: float) -> list[str]:
    """The statement of one expansion activity: its similarity measure and threshold."""
    return [f"{_i(iri)} a foon:Expansion ; foon:threshold {_double(threshold)} ; "
            f"foon:similarityMeasure {_lit(measure)} ."]


def _intervals_text(intervals: tuple) -> str:
    return ",".join(f"{start or ''}-{end or ''}" for start, end in intervals)


def _intervals(text: str | None) -> tuple:
    if not text:
        return ()
    return tuple(tuple(part.partition("-")[::2]) for part in text.split(","))


def source_lines(iri: str, name: str, videos: Iterable[str], units_read: int | None,
                 digest: str | None = None) -> list[str]:
    """Triples of one source file: its class, name, hash, units read and the videos it was derived from."""
    parts = [f"{_i(iri)} a foon:Source ; rdfs:label {_lit(name)}"]
    if digest is not None:
        parts.append(f"foon:contentHash {_lit(digest)}")
    if units_read is not None:
        parts.append(f"foon:unitsRead {int(units_read)}")
    parts += (f"prov:wasDerivedFrom <{video}>" if _is_iri(video) else f"rdfs:comment {_lit(video)}"
              for video in videos)
    return [" ; ".join(parts) + " ."]


_KIND_OF_CLASS = {str(FOON.ObjectType): "object", str(FOON.StateType): "state", str(FOON.MotionType): "motion"}


def label_numbers(labels: Iterable[tuple]) -> dict[tuple[str, str], int]:
    """The index number of every label, from the rows ``(type class IRI, label, number or None)``.

    A label keeps the smallest number its files gave it, unless a label
    sorting before it (by that number, then by text) holds it already; such
    labels, and labels no file numbered (seen only as ingredients), take fresh
    numbers above every given one, in the order of their text. The numbering
    depends only on what the store holds, not on the order it was loaded in.
    """
    given: dict[str, dict[str, set[int]]] = defaultdict(lambda: defaultdict(set))
    for cls, label, number in labels:
        numbers = given[_KIND_OF_CLASS.get(cls, cls)][label]
        if number is not None:
            numbers.add(int(number))
    result: dict[tuple[str, str], int] = {}
    for kind, table in given.items():
        fresh = max((max(numbers) for numbers in table.values() if numbers), default=0) + 1
        taken: set[int] = set()
        for label in sorted(table, key=lambda text: (min(table[text], default=fresh), text)):
            number = min(table[label], default=None)
            if number is None or number in taken:
                number, fresh = fresh, fresh + 1
            taken.add(number)
            result[(kind, label)] = number
    return result


def nodes_from_rows(nodes, states, ingredients, numbers: Mapping[tuple[str, str], int]) -> dict[str, ObjectNode]:
    """Each object node's IRI with its node, from the rows of ``read_nodes``, ``read_states`` and
    ``read_ingredients``; ``numbers`` are :func:`label_numbers`. A state reads back at its smallest position."""
    ingredient_sets: dict[str, set[str]] = defaultdict(set)
    for state, item in ingredients:
        ingredient_sets[state].add(item)
    node_states: dict[str, dict[str, tuple[int, State]]] = defaultdict(dict)
    for node, state, position, label, related in states:
        held = node_states[node].get(state)
        if held is None:
            held = (position, State(label, frozenset(ingredient_sets.get(state, ())), related,
                                    numbers.get(("state", label))))
        node_states[node][state] = (min(position, held[0]), held[1])
    object_nodes = {}
    for node, label in nodes:
        ordered = sorted((position, iri, state) for iri, (position, state) in node_states.get(node, {}).items())
        object_nodes[node] = ObjectNode(label, tuple(state for _, _, state in ordered), numbers.get(("object", label)))
    return object_nodes


def network_from_rows(units, occurrences, nodes, states, ingredients, sources, labels) -> FoonNetwork:
    """Rebuild the network from the rows of the ``read_*`` queries (see ``queries/``).

    Each argument is a list of rows of plain values (see
    :meth:`KnowledgeBase.select`) in the variable order of its query. A unit
    read from several sources reads back as its first reading: the one of the
    source whose name sorts first (then by place in that source); units come
    in that order too, so the network is the same whatever order its files
    were loaded in.
    """
    first: dict[str, tuple] = {}
    for row in units:
        unit, source, name, sequence = row[:4]
        order = (name or "", sequence, source)
        if unit not in first or order < first[unit][0]:
            first[unit] = (order, row)
    unit_sources: dict[str, set[str]] = defaultdict(set)
    for unit, name in sources:
        unit_sources[unit].add(name)
    rows = [row for _, (_, row) in sorted(first.items(), key=lambda item: (item[1][0], item[0]))]
    network = FoonNetwork()
    network.add_all(_units_from_rows(rows, occurrences, nodes, states, ingredients, labels,
                                     lambda row: frozenset(unit_sources.get(row[0], ()))))
    return network


def readings_from_rows(units, occurrences, nodes, states, ingredients, sources, labels) -> list[FunctionalUnit]:
    """Every reading of every unit, from the rows :func:`network_from_rows` takes: the unit as read in one source.

    Each reading's unit names that source alone (none when the source has
    no name); they come by source name, then by place in the source, so that
    a FOON file listing them gives every reading back at its place.
    """
    rows = sorted(units, key=lambda row: (row[2] or "", row[3], row[1], row[0]))
    return _units_from_rows(rows, occurrences, nodes, states, ingredients, labels,
                            lambda row: frozenset({row[2]} if row[2] else ()))


def _units_from_rows(rows, occurrences, nodes, states, ingredients, labels, sources_of) -> list[FunctionalUnit]:
    """The units of the reading ``rows`` (``read_units`` rows), in their order, each with ``sources_of(row)``."""
    numbers = label_numbers(labels)
    object_nodes = nodes_from_rows(nodes, states, ingredients, numbers)
    wanted = {(row[0], row[1]) for row in rows}
    refs: dict[tuple, list[tuple[int, ObjectRef]]] = defaultdict(list)
    for unit, source, side, node, position, moving, goal, goal_field in occurrences:
        if (unit, source) in wanted:
            ref = ObjectRef(object_nodes[node], None if moving is None else bool(moving), bool(goal), goal_field)
            refs[(unit, source, side)].append((position, ref))
    found = []
    for row in rows:
        unit, source = row[:2]
        motion_type, start, end, composite, executor, rate, intervals = row[4:]
        motion = MotionNode(motion_type, start, end, bool(composite), executor, rate,
                            numbers.get(("motion", motion_type)), _intervals(intervals))
        inputs = tuple(ref for _, ref in sorted(refs.get((unit, source, "in"), ()), key=_first))
        outputs = tuple(ref for _, ref in sorted(refs.get((unit, source, "out"), ()), key=_first))
        found.append(FunctionalUnit(inputs, motion, outputs, sources_of(row)))
    return found


_RDF_TYPE = "http://www.w3.org/1999/02/22-rdf-syntax-ns#type"
_LABEL = _RDFS + "label"
_MANY = {str(FOON[name]) for name in ("hasInput", "hasOutput", "state", "ingredient", "position", "motion", "labelId")} | {
    str(PROV.wasDerivedFrom), _RDF_TYPE}


_ONE = ("sequence", "motionType", "startTime", "endTime", "composite", "executor", "successRate", "intervals",
        "object", "motionIdentifier", "goal", "goalField", "objectType", "stateType", "relatedObject")
NETWORK_PREDICATES = tuple(sorted({*_MANY, *(str(FOON[name]) for name in _ONE), _LABEL} - {_RDF_TYPE}))
"""The predicates :func:`network_from_triples` reads, besides ``rdf:type``."""
NETWORK_CLASSES = (str(FOON.FunctionalUnit), str(FOON.ObjectNode), *_KIND_OF_CLASS)
"""The classes whose ``rdf:type`` triples it reads (what else a store holds, derived units, is skipped)."""


def network_from_triples(triples: Iterable[tuple[str, str, str]]) -> FoonNetwork:
    """Rebuild the network from every triple of the store, ``(subject, predicate, object)`` values, in one pass.

    The same network as :func:`network_from_rows` over the ``read_*``
    queries, without a query (:func:`rows_from_triples`). Only annotated
    units (``foon:FunctionalUnit``) are read; derived ones are rebuilt from
    their derivations (:func:`foonql.rdf.derived.read_derived_units`).
    """
    return network_from_rows(**rows_from_triples(triples))


def rows_from_triples(triples: Iterable[tuple[str, str, str]]) -> dict[str, list[tuple]]:
    """The rows of each ``read_*`` query, by name (``units``, ``occurrences``, ...), from the store's triples.

    Each predicate's pairs are gathered in one pass, then turned into those rows in Python.
    """
    one: dict[str, dict[str, str]] = defaultdict(dict)
    many: dict[str, dict[str, list[str]]] = defaultdict(lambda: defaultdict(list))
    for subject, predicate, value in triples:
        if predicate in _MANY:
            many[predicate][subject].append(value)
        else:
            one[predicate][subject] = value
    f = {name: one[str(FOON[name])] for name in _ONE}
    label = one[_LABEL]
    positions, derived = many[str(FOON.position)], many[str(PROV.wasDerivedFrom)]
    classes: dict[str, list[str]] = defaultdict(list)
    for subject, types in many[_RDF_TYPE].items():
        for cls in types:
            classes[cls].append(subject)
    unit_set = set(classes[str(FOON.FunctionalUnit)])
    units = []
    for unit in unit_set:
        for motion in many[str(FOON.motion)].get(unit, ()):
            source = derived[motion][0]
            rate = f["successRate"].get(motion)
            units.append((unit, source, label.get(source), int(f["sequence"][motion]), label[f["motionType"][motion]],
                          f["startTime"].get(motion), f["endTime"].get(motion), _boolean(f["composite"].get(motion)),
                          f["executor"].get(motion), None if rate is None else float(rate), f["intervals"].get(motion)))
    occurrences = [
        (unit, derived[occurrence][0], side, f["object"][occurrence], int(position),
         _integer(f["motionIdentifier"].get(occurrence)), _boolean(f["goal"].get(occurrence)),
         f["goalField"].get(occurrence))
        for side, link in (("in", "hasInput"), ("out", "hasOutput"))
        for unit, occurrence_list in many[str(FOON[link])].items()
        for occurrence in occurrence_list
        for position in positions[occurrence]
    ]
    nodes = [(node, label[f["objectType"][node]]) for node in classes[str(FOON.ObjectNode)]]
    states = []
    for node, state_list in many[str(FOON.state)].items():
        for state in state_list:
            related = f["relatedObject"].get(state)
            states += ((node, state, int(position), label[f["stateType"][state]],
                        None if related is None else label.get(related)) for position in positions[state])
    ingredients = [(state, label[item]) for state, items in many[str(FOON.ingredient)].items()
                   for item in items if item in label]
    sources = [(unit, label[source]) for unit in unit_set for source in derived.get(unit, ()) if source in label]
    label_ids = many[str(FOON.labelId)]
    labels = [(cls, label[kind], number) for cls in _KIND_OF_CLASS for kind in classes[cls]
              for number in label_ids.get(kind) or (None,)]
    return {"units": units, "occurrences": occurrences, "nodes": nodes, "states": states,
            "ingredients": ingredients, "sources": sources, "labels": labels}


def _boolean(value: str | None) -> bool | None:
    return None if value is None else value in ("true", "1")


def _integer(value: str | None) -> int | None:
    return None if value is None else int(value)


def _first(pair: tuple) -> object:
    return pair[0]
