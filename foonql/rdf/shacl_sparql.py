"""SHACL Core shapes checked by SPARQL queries run in the store.

pyshacl checks a whole rdflib copy of the graph in Python (38 s on FOON-111);
the shapes of ``ontology/foon-shapes.ttl`` use a small part of SHACL Core,
each constraint of which is one SELECT of the focus nodes that break it, run
by the store's own engine (Oxigraph, or the remote endpoint):

- targets ``sh:targetClass`` (with ``rdfs:subClassOf*``), ``sh:targetSubjectsOf``,
  ``sh:targetObjectsOf``;
- property shapes of a single predicate path with ``sh:minCount``,
  ``sh:maxCount``, ``sh:class``, ``sh:datatype``, ``sh:in``, ``sh:pattern``
  (with ``sh:flags``), ``sh:minInclusive``, ``sh:maxInclusive``, and their
  ``sh:severity`` and ``sh:message``.

A shape using anything else is refused (:class:`ValueError`), so the check
never passes by ignoring a constraint; ``foonql.rdf.validate`` then runs
pyshacl. Terms from the shapes file enter the queries as rdflib's escaped
N3, never as raw text.

References
----------
W3C, "Shapes Constraint Language (SHACL)", 2017, sections 2.1, 4.
"""

from __future__ import annotations

from collections.abc import Iterator
from dataclasses import dataclass

import rdflib
from rdflib.collection import Collection
from rdflib.namespace import RDF, SH

__all__ = ["Check", "compile_shapes"]

_SUPPORTED = {SH.path, SH.minCount, SH.maxCount, SH["class"], SH.datatype, SH["in"], SH.pattern, SH.flags,
              SH.minInclusive, SH.maxInclusive, SH.severity, SH.message}
_SHAPE_KEYS = {RDF.type, SH.targetClass, SH.targetSubjectsOf, SH.targetObjectsOf, SH.property}


@dataclass(frozen=True, slots=True)
class Check:
    """One constraint as a SELECT of ``?focus`` nodes breaking it, with its severity and message."""

    query: str
    severity: str
    message: str


def _target(shape: rdflib.term.Node, shapes: rdflib.Graph) -> str:
    patterns = [f"{{ ?focus a/<http://www.w3.org/2000/01/rdf-schema#subClassOf>* {cls.n3()} }}"
                for cls in shapes.objects(shape, SH.targetClass)]
    patterns += [f"{{ ?focus {p.n3()} ?any_ }}" for p in shapes.objects(shape, SH.targetSubjectsOf)]
    patterns += [f"{{ ?any_ {p.n3()} ?focus }}" for p in shapes.objects(shape, SH.targetObjectsOf)]
    if not patterns:
        raise ValueError(f"the shape {shape} has no target foonql can check by SPARQL")
    return "SELECT DISTINCT ?focus WHERE { " + " UNION ".join(patterns) + " }"


def _value_filters(prop: rdflib.term.Node, shapes: rdflib.Graph) -> Iterator[str]:
    """A FILTER on ``?v`` true when the value breaks the constraint, one per value constraint."""
    for cls in shapes.objects(prop, SH["class"]):
        yield f"FILTER NOT EXISTS {{ ?v a/<http://www.w3.org/2000/01/rdf-schema#subClassOf>* {cls.n3()} }}"
    for datatype in shapes.objects(prop, SH.datatype):
        yield f"FILTER(!isLiteral(?v) || datatype(?v) != {datatype.n3()})"
    for members in shapes.objects(prop, SH["in"]):
        allowed = " || ".join(f"sameTerm(?v, {term.n3()})" for term in Collection(shapes, members))
        yield f"FILTER(!({allowed or 'false'}))"
    for pattern in shapes.objects(prop, SH.pattern):
        flags = shapes.value(prop, SH.flags)
        extra = f", {flags.n3()}" if flags is not None else ""
        yield f"FILTER(isBlank(?v) || !regex(str(?v), {pattern.n3()}{extra}))"
    for bound in shapes.objects(prop, SH.minInclusive):
        yield f"FILTER(!COALESCE(?v >= {bound.n3()}, false))"
    for bound in shapes.objects(prop, SH.maxInclusive):
        yield f"FILTER(!COALESCE(?v <= {bound.n3()}, false))"


def _property_checks(target: str, prop: rdflib.term.Node, shapes: rdflib.Graph) -> Iterator[str]:
    unknown = {p for p in shapes.predicates(prop)} - _SUPPORTED
    if unknown:
        raise ValueError(f"SHACL constraints foonql cannot check by SPARQL: {', '.join(sorted(map(str, unknown)))}")
    path = shapes.value(prop, SH.path)
    if not isinstance(path, rdflib.URIRef):
        raise ValueError("foonql checks by SPARQL only property shapes of a single predicate path")
    step = path.n3()
    for least in shapes.objects(prop, SH.minCount):
        yield (f"SELECT ?focus WHERE {{ {{ SELECT ?focus (COUNT(DISTINCT ?v) AS ?n) WHERE {{ {{ {target} }} "
               f"OPTIONAL {{ ?focus {step} ?v }} }} GROUP BY ?focus }} FILTER(?n < {int(least)}) }}")
    for most in shapes.objects(prop, SH.maxCount):
        yield (f"SELECT ?focus WHERE {{ {{ SELECT ?focus (COUNT(DISTINCT ?v) AS ?n) WHERE {{ {{ {target} }} "
               f"?focus {step} ?v }} GROUP BY ?focus }} FILTER(?n > {int(most)}) }}")
    for condition in _value_filters(prop, shapes):
        yield f"SELECT ?focus WHERE {{ {{ {target} }} ?focus {step} ?v . {condition} }}"


def compile_shapes(shapes: rdflib.Graph) -> list[Check]:
    """Every constraint of every node shape in ``shapes`` as a :class:`Check`."""
    checks = []
    for shape in sorted(shapes.subjects(RDF.type, SH.NodeShape)):
        unknown = set(shapes.predicates(shape)) - _SHAPE_KEYS
        if unknown:
            raise ValueError(f"SHACL shape features foonql cannot check by SPARQL: "
                             f"{', '.join(sorted(map(str, unknown)))}")
        target = _target(shape, shapes)
        for prop in shapes.objects(shape, SH.property):
            severity = str(shapes.value(prop, SH.severity) or SH.Violation).rsplit("#", 1)[1]
            message = str(shapes.value(prop, SH.message) or "")
            checks += (Check(query, severity, message) for query in _property_checks(target, prop, shapes))
    return checks
