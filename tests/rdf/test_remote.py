"""The remote store: a real ``oxigraph serve`` process on 127.0.0.1, started and stopped here."""

from __future__ import annotations

import json
import urllib.request

import pytest
from rdflib import Literal

from foonql.kb import export, load, stats
from foonql.rdf import open_kb
from foonql.rdf.validate import validate_kb
from tests.rdf.conftest import snapshot
from tests.servers import oxigraph_server

pytestmark = pytest.mark.server


@pytest.fixture(scope="module")
def endpoint(tmp_path_factory):
    with oxigraph_server(tmp_path_factory.mktemp("oxigraph")) as url:
        yield url


def test_remote_merge_equals_the_local_one(endpoint, foon111_kb, foon111_dir):
    kb = open_kb(endpoint)
    kb.clear()
    report = load(kb, [foon111_dir], show_progress=False)
    assert report.units_added == 2212
    assert stats(kb) == stats(foon111_kb)
    assert {u: u.sources for u in kb.network()} == {u: u.sources for u in foon111_kb.network()}
    before = kb.triple_count()
    again = load(kb, [foon111_dir], show_progress=False)
    assert again.units_added == 0 and kb.triple_count() == before


def test_the_projection_read_from_an_endpoint_equals_the_local_one(endpoint, recipes_dir):
    from foonql.analysis import sparse_projection

    kb, local = open_kb(endpoint), open_kb()
    kb.clear()
    for each in (kb, local):
        load(each, [recipes_dir], show_progress=False)
    for level in (1, 2, 3):
        remote_projection, local_projection = sparse_projection(kb, level), sparse_projection(local, level)
        assert remote_projection.names == local_projection.names
        assert (remote_projection.units != local_projection.units).nnz == 0
        assert remote_projection.self_loops == local_projection.self_loops


def test_remote_bindings_are_terms(endpoint, recipes_dir):
    kb = open_kb(endpoint)
    kb.clear()
    load(kb, [recipes_dir], show_progress=False)
    before = snapshot(kb)
    hostile = Literal('bowl" } ; DROP ALL ; #')
    assert kb.select("SELECT ?t WHERE { ?t rdfs:label ?label }", {"label": hostile}) == []
    assert kb.select("SELECT ?t WHERE { ?t rdfs:label ?label }", {"label": Literal("bowl")}) == [
        ("https://w3id.org/foonql/id/object/bowl",)
    ]
    assert snapshot(kb) == before


def test_a_second_client_sees_the_same_knowledge_base(endpoint, recipes_dir):
    writer = open_kb(endpoint)
    writer.clear()
    load(writer, [recipes_dir], show_progress=False)
    reader = open_kb(endpoint)
    assert set(reader.network().units) == set(writer.network().units)


def _raw_select(endpoint: str, query: str) -> list[dict]:
    request = urllib.request.Request(f"{endpoint}/query", data=query.encode(), method="POST",
                                     headers={"Content-Type": "application/sparql-query",
                                              "Accept": "application/sparql-results+json"})
    with urllib.request.urlopen(request, timeout=10) as answer:
        return json.loads(answer.read())["results"]["bindings"]


def test_the_data_is_in_the_endpoints_default_graph(endpoint, recipes_dir):
    """Other clients of the endpoint see the units in its default graph; no named graph is made."""
    kb = open_kb(endpoint)
    kb.clear()
    load(kb, [recipes_dir], show_progress=False)
    units = _raw_select(endpoint, "SELECT (COUNT(?u) AS ?n) WHERE { ?u a <https://w3id.org/foonql/ontology#FunctionalUnit> }")
    assert int(units[0]["n"]["value"]) == kb.unit_count() > 0
    assert _raw_select(endpoint, "SELECT DISTINCT ?g WHERE { GRAPH ?g { ?s ?p ?o } }") == []


def test_a_remote_knowledge_base_exports_and_validates(endpoint, recipes_dir, tmp_path):
    kb = open_kb(endpoint)
    kb.clear()
    load(kb, [recipes_dir], show_progress=False)
    export(kb, "ntriples", tmp_path / "kb.nt")
    assert len((tmp_path / "kb.nt").read_text(encoding="utf-8").splitlines()) == kb.triple_count()
    assert [result for result in validate_kb(kb) if result.severity == "Violation"] == []


def test_remote_answers_equal_the_local_ones(endpoint, recipes_dir):
    from tests.rdf.test_store import answers_of

    kb, local = open_kb(endpoint), open_kb()
    kb.clear()
    for store in (kb, local):
        load(store, [recipes_dir], show_progress=False)
    assert answers_of(kb) == answers_of(local)
