"""Check a knowledge base against the SHACL shapes of ``ontology/foon-shapes.ttl`` (pyshacl)."""

from __future__ import annotations

from dataclasses import dataclass
from pathlib import Path

import rdflib
from pyshacl import validate as shacl_validate
from rdflib.namespace import SH

from foonql.data import ONTOLOGY, data_path
from foonql.rdf.store import KnowledgeBase

__all__ = ["SHAPES", "ShapeResult", "validate_kb"]

SHAPES = data_path(ONTOLOGY, "foon-shapes.ttl")


@dataclass(frozen=True, slots=True)
class ShapeResult:
    """One SHACL result: its severity (Violation or Warning), focus node and message."""

    severity: str
    focus: str
    message: str


def validate_kb(kb: KnowledgeBase, shapes: str | Path = SHAPES) -> list[ShapeResult]:
    """Every SHACL result of the knowledge base, violations first; empty when it conforms fully."""
    data = rdflib.Graph()
    for triple in kb.rdf_graph().triples((None, None, None)):
        data.add(triple)
    shapes_graph = rdflib.Graph().parse(str(shapes), format="turtle")
    _, report, _ = shacl_validate(data, shacl_graph=shapes_graph, inference="none", advanced=False)
    results = [
        ShapeResult(
            str(report.value(result, SH.resultSeverity)).rsplit("#", 1)[1],
            str(report.value(result, SH.focusNode)),
            str(report.value(result, SH.resultMessage)),
        )
        for result in report.subjects(rdflib.RDF.type, SH.ValidationResult)
    ]
    return sorted(results, key=lambda r: (r.severity != "Violation", r.focus, r.message))
