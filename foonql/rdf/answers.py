"""SPARQL answers as plain Python values, from Oxigraph's terms or an endpoint's reply, without rdflib.

IRIs and strings come back as ``str``, typed literals as ``int``, ``float`` or
``bool``, unbound variables as None. Importing rdflib (0.09 s of CPU, and its SPARQL
machinery through oxrdflib another 0.09 s) is left to the RDF formats and to
:meth:`~foonql.rdf.store.KnowledgeBase.rdf_graph`.
"""

from __future__ import annotations

import json
from dataclasses import dataclass

import pyoxigraph as ox

from foonql.errors import StoreError
from foonql.rdf.remote import N_TRIPLES, SPARQL_JSON

__all__ = ["SparqlAnswer", "plain_value", "json_value", "answer_from_oxigraph", "answer_from_endpoint"]

_XSD = "http://www.w3.org/2001/XMLSchema#"
_INTEGERS = ("integer", "int", "long", "short", "byte", "nonNegativeInteger", "positiveInteger", "negativeInteger",
             "nonPositiveInteger", "unsignedLong", "unsignedInt", "unsignedShort", "unsignedByte")
_NUMBERS = {**{f"{_XSD}{name}": int for name in _INTEGERS},
            **{f"{_XSD}{name}": float for name in ("double", "decimal", "float")}}
TRIPLE_COLUMNS = ("subject", "predicate", "object")


@dataclass(frozen=True, slots=True)
class SparqlAnswer:
    """A query's answer: ``kind`` SELECT (``columns``, ``rows``), ASK (``boolean``) or CONSTRUCT
    (``rows`` of subject, predicate, object)."""

    kind: str
    columns: tuple[str, ...] = ()
    rows: tuple[tuple, ...] = ()
    boolean: bool | None = None


def _typed(value: str, datatype: str | None) -> str | int | float | bool:
    """A term's lexical ``value`` as a plain Python value: numbers and booleans by ``datatype``, else text."""
    if datatype in _NUMBERS:
        return _NUMBERS[datatype](value)
    if datatype == f"{_XSD}boolean":
        return value in ("true", "1")
    return value


def plain_value(term: ox.NamedNode | ox.BlankNode | ox.Literal | None) -> str | int | float | bool | None:
    """An Oxigraph term as a plain Python value."""
    if term is None:
        return None
    return _typed(term.value, term.datatype.value if isinstance(term, ox.Literal) else None)


def json_value(term: dict | None) -> str | int | float | bool | None:
    """A term of SPARQL JSON results as a plain Python value, as :func:`plain_value` gives it."""
    return None if term is None else _typed(term["value"], term.get("datatype"))


def answer_from_oxigraph(result: ox.QuerySolutions | ox.QueryBoolean | ox.QueryTriples) -> SparqlAnswer:
    """Oxigraph's answer, read to its end (a ``SERVICE`` call is made while it is read)."""
    if isinstance(result, ox.QueryBoolean):
        return SparqlAnswer("ASK", boolean=bool(result))
    if isinstance(result, ox.QuerySolutions):
        columns = tuple(variable.value for variable in result.variables)
        return SparqlAnswer("SELECT", columns, tuple(tuple(plain_value(term) for term in row) for row in result))
    rows = tuple((plain_value(t.subject), plain_value(t.predicate), plain_value(t.object)) for t in result)
    return SparqlAnswer("CONSTRUCT", TRIPLE_COLUMNS, rows)


def answer_from_endpoint(media: str, body: bytes, location: str) -> SparqlAnswer:
    """An endpoint's reply: SPARQL JSON results (SELECT, ASK) or N-Triples (CONSTRUCT, DESCRIBE)."""
    try:
        if media == SPARQL_JSON:
            results = json.loads(body)
            if "boolean" in results:
                return SparqlAnswer("ASK", boolean=bool(results["boolean"]))
            names = tuple(results.get("head", {}).get("vars", []))
            rows = tuple(tuple(json_value(row.get(name)) for name in names)
                         for row in results.get("results", {}).get("bindings", []))
            return SparqlAnswer("SELECT", names, rows)
        if media == N_TRIPLES:
            triples = ox.parse(body, format=ox.RdfFormat.N_TRIPLES)
            return SparqlAnswer("CONSTRUCT", TRIPLE_COLUMNS, tuple(
                (plain_value(t.subject), plain_value(t.predicate), plain_value(t.object)) for t in triples))
    except (ValueError, SyntaxError, AttributeError, KeyError, TypeError) as error:
        raise StoreError(f"{location} sent an answer that cannot be read: {error}") from error
    raise StoreError(f"{location} is not a SPARQL endpoint: it answered a query with {media or 'no media type'}")
