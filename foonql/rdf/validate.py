"""Check a knowledge base against the SHACL shapes of ``ontology/foon-shapes.ttl``.

By SPARQL queries run in the store (:mod:`foonql.rdf.shacl_sparql`) when the
shapes use only what those cover, as foonql's own do; by pyshacl over an
rdflib copy of the graph otherwise, or when asked (``engine="pyshacl"``).
"""

from __future__ import annotations

from dataclasses import dataclass
from pathlib import Path

import rdflib
from rdflib.namespace import SH

from foonql.data import ONTOLOGY, data_path
from foonql.rdf.shacl_sparql import compile_shapes
from foonql.rdf.store import KnowledgeBase

__all__ = ["ENGINES", "SHAPES", "ShapeResult", "validate_kb"]

ENGINES = ("auto", "sparql", "pyshacl")

SHAPES = data_path(ONTOLOGY, "foon-shapes.ttl")


@dataclass(frozen=True, slots=True)
class ShapeResult:
    """One SHACL result: its severity (Violation or Warning), focus node and message."""

    severity: str
    focus: str
    message: str


def validate_kb(kb: KnowledgeBase, shapes: str | Path = SHAPES, engine: str = "auto") -> list[ShapeResult]:
    """Every SHACL result of the knowledge base, violations first; empty when it conforms fully.

    ``engine`` is ``"sparql"`` (queries in the store), ``"pyshacl"``, or
    ``"auto"``: SPARQL when the shapes allow it, else pyshacl.
    """
    shapes_graph = rdflib.Graph().parse(str(shapes), format="turtle")
    if engine != "pyshacl":
        try:
            checks = compile_shapes(shapes_graph)
        except ValueError:
            if engine == "sparql":
                raise
        else:
            results = [ShapeResult(check.severity, focus, check.message)
                       for check in checks for (focus,) in kb.select(check.query)]
            return sorted(results, key=_order)
    return _pyshacl(kb, shapes_graph)


def _order(result: ShapeResult) -> tuple:
    return result.severity != "Violation", result.focus, result.message


def _pyshacl(kb: KnowledgeBase, shapes_graph: rdflib.Graph) -> list[ShapeResult]:
    from pyshacl import validate as shacl_validate

    data = rdflib.Graph()
    for triple in kb.rdf_graph().triples((None, None, None)):
        data.add(triple)
    _, report, _ = shacl_validate(data, shacl_graph=shapes_graph, inference="none", advanced=False)
    results = [
        ShapeResult(
            str(report.value(result, SH.resultSeverity)).rsplit("#", 1)[1],
            str(report.value(result, SH.focusNode)),
            str(report.value(result, SH.resultMessage)),
        )
        for result in report.subjects(rdflib.RDF.type, SH.ValidationResult)
    ]
    return sorted(results, key=_order)
