"""The backward cone of goals: the units that can take part in making them, fetched from the store.

A knowledge base in a SPARQL server may be far bigger than the client; MAKE
needs only the units whose outputs can lead to its goal. From the goal
nodes, each round asks for the units that output a node of the frontier and
for their inputs (SELECTs with ``VALUES`` of at most :data:`VALUES_BATCH` IRIs), the
inputs not seen before being the next frontier, until none is left; then the
units found are read with the ``read_*`` queries restricted to them (and to
their nodes), and rebuilt by :func:`~foonql.rdf.convert.network_from_rows`.
At hierarchy level 3 the frontier is of object nodes; at levels 1 and 2 (which
match nodes by label) it is of object types, a larger cone.

The cone is closed under producers: every unit that makes a node of it is
in it (at level 3 a unit makes the outputs it does not also take as inputs,
as retrieval counts them: a knife passing through a cut does not pull in
every unit that cuts). So retrieval in the cone finds what it finds in the whole network, and
the cone's input-only nodes are the whole network's among its nodes.
Standard SPARQL 1.1 only (tested against Oxigraph and Virtuoso).
"""

from __future__ import annotations

from collections.abc import Iterable, Iterator
from dataclasses import dataclass

from foonql.model import FoonNetwork, ObjectNode
from foonql.rdf.convert import label_numbers, network_from_rows, nodes_from_rows
from foonql.rdf.iris import object_type_iri
from foonql.rdf.store import VALUES_BATCH, KnowledgeBase, load_query

__all__ = ["Cone", "backward_cone", "goal_producers", "read_units", "cone_network", "cone_nodes", "nodes_labelled"]

_PRODUCERS = {
    3: "SELECT DISTINCT ?unit ?next WHERE {{ VALUES ?node {{ {values} }} ?unit foon:output ?node ; foon:input ?next "
       "FILTER NOT EXISTS {{ ?unit foon:input ?node }} }}",
    1: "SELECT DISTINCT ?unit ?next WHERE {{ VALUES ?type {{ {values} }} ?node foon:objectType ?type . "
       "?unit foon:output ?node ; foon:input/foon:objectType ?next }}",
}
_OUTPUT_OF = ("SELECT DISTINCT ?unit WHERE {{ VALUES ?node {{ {values} }} ?unit foon:output ?node "
              "FILTER NOT EXISTS {{ ?unit foon:input ?node }} }}")
_NODES_OF_UNITS = "SELECT DISTINCT ?node WHERE {{ VALUES ?unit {{ {values} }} ?unit foon:input|foon:output ?node }}"
_LABELLED = "SELECT ?node WHERE {{ VALUES ?type {{ {values} }} ?node foon:objectType ?type }}"
_BY_UNIT = ("units", "occurrences", "sources")
_BY_NODE = ("nodes", "states", "ingredients")


@dataclass(frozen=True, slots=True)
class Cone:
    """A backward cone: the rows of the ``read_*`` queries for its units and nodes (by query name), the
    SPARQL ``requests`` it took and the result rows they sent (``fetched``)."""

    rows: dict[str, set[tuple]]
    requests: int
    fetched: int

    @property
    def network(self) -> FoonNetwork:
        return cone_network([self])


def _union(cones: Iterable[Cone]) -> dict[str, list[tuple]]:
    rows: dict[str, set[tuple]] = {name: set() for name in (*_BY_UNIT, *_BY_NODE, "labels")}
    for cone in cones:
        for name, part in cone.rows.items():
            rows[name] |= part
    return {name: list(part) for name, part in rows.items()}


def cone_network(cones: Iterable[Cone]) -> FoonNetwork:
    """The network of the units of ``cones`` together, in the order of the whole network."""
    return network_from_rows(**_union(cones))


def cone_nodes(cones: Iterable[Cone]) -> list[ObjectNode]:
    """Every object node of ``cones``: their units' and their goals' (which no unit may hold)."""
    rows = _union(cones)
    numbers = label_numbers(rows["labels"])
    return list(nodes_from_rows(rows["nodes"], rows["states"], rows["ingredients"], numbers).values())


class _Fetcher:
    def __init__(self, kb: KnowledgeBase):
        self.kb = kb
        self.requests = self.rows = 0

    def select(self, sparql: str) -> list[tuple]:
        rows = self.kb.select(sparql)
        self.requests += 1
        self.rows += len(rows)
        return rows

    def batched(self, template: str, iris: Iterable[str]) -> Iterator[tuple]:
        """The rows of ``template`` with its ``{values}`` filled by ``iris`` (foonql's own IRIs), batch by batch."""
        iris = sorted(iris)
        for start in range(0, len(iris), VALUES_BATCH):
            values = " ".join(f"<{iri}>" for iri in iris[start:start + VALUES_BATCH])
            yield from self.select(template.format(values=values))

    def restricted(self, name: str, variable: str, iris: Iterable[str]) -> list[tuple]:
        """The rows of ``queries/<name>.rq`` for the ``iris`` of ``?variable`` only."""
        text = load_query(name)
        head, where, body = text.partition("WHERE {")
        template = (head + where).replace("{", "{{").replace("}", "}}") + \
            f"\n  VALUES ?{variable} {{{{ {{values}} }}}}" + body.replace("{", "{{").replace("}", "}}")
        return list(self.batched(template, iris))


def backward_cone(kb: KnowledgeBase, goals: Iterable[str], level: int = 3) -> Cone:
    """The units that can take part in making the object nodes ``goals`` (IRIs) at hierarchy ``level``."""
    fetch = _Fetcher(kb)
    goals = set(goals)
    frontier = set(goals)
    if level < 3:
        frontier = {row[0] for row in fetch.batched(
            "SELECT DISTINCT ?type WHERE {{ VALUES ?node {{ {values} }} ?node foon:objectType ?type }}", frontier)}
    template = _PRODUCERS[3 if level == 3 else 1]
    seen, units = set(frontier), set()
    while frontier:
        found = list(fetch.batched(template, frontier))
        units.update(unit for unit, _ in found)
        frontier = {item for _, item in found} - seen
        seen |= frontier
    return _read(fetch, units, goals)


def goal_producers(kb: KnowledgeBase, goals: Iterable[str]) -> Cone:
    """The object nodes ``goals`` (IRIs) and the units that output them: what resolving a goal needs, not its cone."""
    fetch = _Fetcher(kb)
    goals = set(goals)
    return _read(fetch, {row[0] for row in fetch.batched(_OUTPUT_OF, goals)}, goals)


def read_units(kb: KnowledgeBase, units: Iterable[str], labels: set[tuple] | None = None) -> FoonNetwork:
    """The units of IRIs ``units`` as the whole network reads them (first reading, every source).

    ``labels`` are the rows of ``read_labels`` when already at hand (the numbering needs every label).
    """
    return cone_network([_read(_Fetcher(kb), set(units), (), labels)])


def _read(fetch: _Fetcher, units: set[str], goals: Iterable[str], labels: set[tuple] | None = None) -> Cone:
    """The rows of the ``read_*`` queries for ``units``, their nodes and the nodes ``goals``."""
    nodes = {row[0] for row in fetch.batched(_NODES_OF_UNITS, units)} | set(goals)
    rows = {name: set(fetch.restricted(f"read_{name}", "unit", units)) for name in _BY_UNIT}
    rows.update({name: set(fetch.restricted(f"read_{name}", "node", nodes)) for name in _BY_NODE})
    rows["labels"] = set(fetch.select(load_query("read_labels"))) if labels is None else labels
    return Cone(rows, fetch.requests, fetch.rows)


def nodes_labelled(kb: KnowledgeBase, labels: Iterable[str]) -> set[str]:
    """The IRIs of the object nodes whose object label is one of ``labels``."""
    return {row[0] for row in _Fetcher(kb).batched(_LABELLED, {str(object_type_iri(label)) for label in labels})}
