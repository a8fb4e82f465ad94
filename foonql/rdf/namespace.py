"""The FOON vocabulary as an rdflib namespace, and the namespace of foonql's instances.

The terms mirror ``ontology/foon.ttl``; a test checks that the two agree.
"""

from __future__ import annotations

from rdflib import Namespace, URIRef
from rdflib.namespace import DefinedNamespace

__all__ = ["FOON", "FOONID", "PROV", "PREFIXES"]


class FOON(DefinedNamespace):
    """Terms of the FOON ontology (``https://w3id.org/foonql/ontology#``)."""

    _NS = Namespace("https://w3id.org/foonql/ontology#")

    FunctionalUnit: URIRef
    ObjectNode: URIRef
    MotionNode: URIRef
    ObjectOccurrence: URIRef
    ObjectType: URIRef
    State: URIRef
    StateType: URIRef
    MotionType: URIRef
    Source: URIRef
    DerivedUnit: URIRef
    Substitution: URIRef
    Expansion: URIRef

    motion: URIRef
    hasInput: URIRef
    hasOutput: URIRef
    object: URIRef
    input: URIRef
    output: URIRef
    motionIdentifier: URIRef
    goal: URIRef
    goalField: URIRef
    objectType: URIRef
    state: URIRef
    stateType: URIRef
    position: URIRef
    sequence: URIRef
    ingredient: URIRef
    relatedObject: URIRef
    labelId: URIRef
    motionType: URIRef
    startTime: URIRef
    endTime: URIRef
    intervals: URIRef
    composite: URIRef
    executor: URIRef
    successRate: URIRef
    contentHash: URIRef
    unitsRead: URIRef
    substitution: URIRef
    original: URIRef
    substitute: URIRef
    similarity: URIRef
    similarityMeasure: URIRef
    threshold: URIRef


FOONID = Namespace("https://w3id.org/foonql/id/")
PROV = Namespace("http://www.w3.org/ns/prov#")

PREFIXES = {
    "foon": URIRef(str(FOON._NS)),
    "fid": URIRef(str(FOONID)),
    "prov": URIRef(str(PROV)),
    "rdf": URIRef("http://www.w3.org/1999/02/22-rdf-syntax-ns#"),
    "rdfs": URIRef("http://www.w3.org/2000/01/rdf-schema#"),
    "xsd": URIRef("http://www.w3.org/2001/XMLSchema#"),
}
