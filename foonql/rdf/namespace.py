"""The FOON vocabulary and the namespace of foonql's instances, as IRI strings.

The terms mirror ``ontology/foon.ttl``; a test checks that the two agree.
``FOON.FunctionalUnit`` is the IRI as a ``str`` (wrap it in ``rdflib.URIRef``
for an rdflib graph): opening a store and querying it import no rdflib.
"""

from __future__ import annotations

__all__ = ["FOON", "FOONID", "PROV", "PREFIXES"]


class _Vocabulary(type):
    """A class whose annotated names are terms: ``Class.name`` and ``Class["name"]`` give ``_NS + name``."""

    def __getattr__(cls, name: str) -> str:
        if name in cls.__dict__.get("__annotations__", {}):
            return cls._NS + name
        raise AttributeError(f"{cls.__name__} has no term {name!r}")

    def __getitem__(cls, name: str) -> str:
        return getattr(cls, name)


class FOON(metaclass=_Vocabulary):
    """Terms of the FOON ontology (``https://w3id.org/foonql/ontology#``)."""

    _NS = "https://w3id.org/foonql/ontology#"

    FunctionalUnit: str
    ObjectNode: str
    MotionNode: str
    ObjectOccurrence: str
    ObjectType: str
    State: str
    StateType: str
    MotionType: str
    Source: str
    DerivedUnit: str
    Substitution: str
    Expansion: str

    motion: str
    hasInput: str
    hasOutput: str
    object: str
    input: str
    output: str
    motionIdentifier: str
    goal: str
    goalField: str
    objectType: str
    state: str
    stateType: str
    position: str
    sequence: str
    ingredient: str
    relatedObject: str
    labelId: str
    motionType: str
    startTime: str
    endTime: str
    intervals: str
    composite: str
    executor: str
    successRate: str
    contentHash: str
    unitsRead: str
    substitution: str
    original: str
    substitute: str
    similarity: str
    similarityMeasure: str
    threshold: str


FOONID = "https://w3id.org/foonql/id/"
"""The namespace of foonql's instances (nodes, units, sources, types)."""


class PROV(metaclass=_Vocabulary):
    """The PROV-O terms foonql writes."""

    _NS = "http://www.w3.org/ns/prov#"

    wasDerivedFrom: str


PREFIXES = {
    "foon": FOON._NS,
    "fid": FOONID,
    "prov": PROV._NS,
    "rdf": "http://www.w3.org/1999/02/22-rdf-syntax-ns#",
    "rdfs": "http://www.w3.org/2000/01/rdf-schema#",
    "xsd": "http://www.w3.org/2001/XMLSchema#",
}
