"""The store interface: persistent Oxigraph folders, bound queries, the ontology and the shapes."""

from __future__ import annotations

import pytest
import rdflib
from rdflib import Literal

from foonql.errors import StoreError
from foonql.kb import load, stats
from foonql.rdf import FOON, open_kb
from foonql.rdf.validate import validate_kb
from foonql.data import data_path


def test_a_folder_store_persists_between_openings(tmp_path, recipes_dir):
    location = tmp_path / "kb"
    with open_kb(location) as kb:
        load(kb, [recipes_dir], show_progress=False)
        counts = stats(kb)
    with open_kb(location) as kb:
        assert stats(kb) == counts
        assert counts["units"] > 0


def test_a_file_is_not_a_store(tmp_path):
    path = tmp_path / "not-a-folder"
    path.write_text("x")
    with pytest.raises(StoreError, match="is a file"):
        open_kb(path)


def test_bindings_are_terms(foon111_kb):
    rows = foon111_kb.select("SELECT ?type WHERE { ?type rdfs:label ?label }", {"label": Literal("bowl")})
    assert rows == [("https://w3id.org/foonql/id/object/bowl",)]
    assert foon111_kb.select("SELECT ?type WHERE { ?type rdfs:label ?label }",
                             {"label": Literal('bowl" } UNION { ?type ?p ?o')}) == []


def test_bindings_may_be_oxigraph_terms(foon111_kb):
    import pyoxigraph as ox

    assert foon111_kb.select("SELECT ?type WHERE { ?type rdfs:label ?label }", {"label": ox.Literal("bowl")}) == [
        ("https://w3id.org/foonql/id/object/bowl",)]
    assert foon111_kb.select("SELECT ?type WHERE { ?type rdfs:label ?label }",
                             {"label": ox.Literal('bowl" } UNION { ?type ?p ?o')}) == []


ASKED = ("SELECT ?n (COUNT(?u) AS ?units) WHERE { ?u a foon:FunctionalUnit ; foon:motion/foon:motionType ?t . "
         "?t rdfs:label ?n } GROUP BY ?n ORDER BY DESC(?units) ?n LIMIT 3")


def answers_of(kb) -> list:
    """The answers of a SELECT, an ASK and a CONSTRUCT, as plain values."""
    construct = kb.answer("CONSTRUCT { ?t a foon:MotionType } WHERE { ?t a foon:MotionType }")
    return [kb.answer(ASKED), kb.answer("ASK { ?u a foon:FunctionalUnit }").boolean, construct.columns,
            sorted(construct.rows)]


def test_answers_are_plain_values_from_oxigraph_as_rdflib_gave_them(foon111_kb):
    select, asked, columns, triples = answers_of(foon111_kb)
    assert select.kind == "SELECT" and select.columns == ("n", "units")
    through_rdflib = foon111_kb.query(ASKED)
    assert list(select.rows) == [(str(name), int(units)) for name, units in through_rdflib]
    assert asked is True and columns == ("subject", "predicate", "object")
    assert len(triples) == foon111_kb.select("SELECT (COUNT(?t) AS ?n) WHERE { ?t a foon:MotionType }")[0][0]
    with pytest.raises(StoreError, match="query failed"):
        foon111_kb.answer("SELECT WHERE {")


def test_a_bad_query_is_a_store_error(foon111_kb):
    with pytest.raises(StoreError, match="query failed"):
        foon111_kb.select("SELECT WHERE {")


def test_stats_of_foon111(foon111_kb):
    counts = stats(foon111_kb)
    assert counts["units_read"] == 2337
    assert counts["units"] == 2212
    assert counts["object_nodes_level1"] == 498
    assert counts["object_nodes_level3"] == 3877
    assert counts["sources"] == 111
    assert counts["edges"] == sum(len(u.inputs) + len(u.outputs) for u in foon111_kb.network())


def test_the_namespace_and_the_ontology_agree():
    ontology = rdflib.Graph().parse(data_path("ontology", "foon.ttl"))
    defined = {str(s) for s in ontology.subjects() if str(s).startswith(FOON._NS)}
    assert defined == {FOON._NS + name for name in FOON.__annotations__}
    for term in defined:
        assert (rdflib.URIRef(term), rdflib.RDFS.comment, None) in ontology


def test_recipes_satisfy_the_shapes(recipes_dir):
    kb = open_kb()
    load(kb, [recipes_dir], show_progress=False)
    assert validate_kb(kb) == []


@pytest.mark.slow
def test_foon111_violates_no_shape_and_warns_of_its_unit_without_outputs(foon111_kb):
    results = validate_kb(foon111_kb)
    assert [r.severity for r in results] == ["Warning"]
    assert results[0].message == "a functional unit without outputs produces nothing"


def _units(network) -> list[tuple]:
    return [(unit.inputs, unit.motion, unit.outputs, unit.sources) for unit in network]


def test_the_network_read_in_one_pass_is_the_one_the_queries_read(foon111_kb, recipes_dir):
    from foonql.rdf.convert import network_from_rows

    for kb in (foon111_kb, open_kb()):
        if kb is not foon111_kb:
            load(kb, [recipes_dir], show_progress=False)
        kb.changed()
        queried = network_from_rows(**{name: kb.named_select(f"read_{name}") for name in (
            "units", "occurrences", "nodes", "states", "ingredients", "sources", "labels")})
        assert _units(kb.network()) == _units(queried)
        assert kb.network() is kb.network()  # read once per change


def test_stats_counted_in_the_store_are_those_of_the_network(foon111_kb, recipes_dir):
    recipes = open_kb()
    load(recipes, [recipes_dir], show_progress=False)
    for kb in (foon111_kb, recipes):
        network, counts = kb.network(), stats(kb)
        assert counts["units"] == counts["motion_nodes"] == len(network)
        assert [counts[f"object_nodes_level{level}"] for level in (1, 2, 3)] == [
            len(network.object_nodes(level)) for level in (1, 2, 3)]
        assert (counts["motion_types"], counts["edges"]) == (len(network.motion_types()), network.edge_count())
