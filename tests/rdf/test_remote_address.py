"""Where a remote endpoint's queries and updates go, and the graph its address names (no server needed)."""

from __future__ import annotations

import pytest

from foonql.errors import StoreError
from foonql.rdf.remote import SparqlEndpoint


def test_a_base_address_takes_queries_and_updates_beneath_it():
    endpoint = SparqlEndpoint("http://127.0.0.1:7878/")
    assert endpoint.urls == {"query": "http://127.0.0.1:7878/query", "update": "http://127.0.0.1:7878/update"}
    assert endpoint.graph is None


def test_a_sparql_address_takes_both_and_may_name_the_graph():
    endpoint = SparqlEndpoint("http://127.0.0.1:8890/sparql?default-graph-uri=urn%3Afoon")
    assert endpoint.urls == {"query": "http://127.0.0.1:8890/sparql", "update": "http://127.0.0.1:8890/sparql"}
    assert endpoint.graph == "urn:foon"


@pytest.mark.parametrize("address", ["http://h/sparql?default-graph-uri=a&default-graph-uri=b",
                                     "http://h/sparql?timeout=3"])
def test_other_parameters_are_refused(address):
    with pytest.raises(StoreError, match="one default-graph-uri and no other parameter"):
        SparqlEndpoint(address)


def test_a_graph_that_is_not_an_iri_is_refused():
    with pytest.raises(StoreError, match="is not an IRI"):
        SparqlEndpoint("http://h/sparql?default-graph-uri=urn:x%3E%20%7D%20DROP%20ALL%20%23")
