"""``foonql validate`` by SPARQL queries in the store gives pyshacl's results, constraint by constraint."""

from __future__ import annotations

import pytest

from foonql.kb import load
from foonql.model import DerivedUnit, Substitution, relabel_unit
from foonql.rdf import open_kb
from foonql.rdf.derived import add_derived_units
from foonql.rdf.shacl_sparql import compile_shapes
from foonql.rdf.validate import SHAPES, validate_kb

# One break of every constraint of the shapes, each on the first subject of its kind.
BREAKS = {
    "a functional unit has a motion node (one per source it was read in)": [
        "DELETE { ?u foon:motion ?m } WHERE { { SELECT ?u ?m WHERE { ?u a foon:FunctionalUnit ; foon:motion ?m } "
        "ORDER BY ?u LIMIT 1 } }",
        "INSERT { ?u foon:motion ?u } WHERE { { SELECT ?u WHERE { ?u a foon:FunctionalUnit } ORDER BY DESC(?u) LIMIT 1 } }"],
    "a functional unit has at least one input": [
        "DELETE { ?u foon:hasInput ?o } WHERE { { SELECT ?u WHERE { ?u a foon:FunctionalUnit } ORDER BY ?u OFFSET 1 LIMIT 1 } "
        "?u foon:hasInput ?o }"],
    "a functional unit says which source it came from": [
        "INSERT { ?u prov:wasDerivedFrom <https://example.org/not-a-source> } WHERE { { SELECT ?u WHERE "
        "{ ?u a foon:FunctionalUnit } ORDER BY ?u OFFSET 2 LIMIT 1 } }"],
    "a functional unit without outputs produces nothing": [
        "DELETE { ?u foon:hasOutput ?o } WHERE { { SELECT ?u WHERE { ?u a foon:FunctionalUnit } ORDER BY ?u OFFSET 3 LIMIT 1 } "
        "?u foon:hasOutput ?o }"],
    "an occurrence names exactly one object node": [
        "INSERT { ?o foon:object ?o } WHERE { { SELECT ?o WHERE { ?o foon:object ?n } ORDER BY ?o LIMIT 1 } }"],
    "a motion identifier is 0 or 1": [
        "INSERT { ?o foon:motionIdentifier 2 } WHERE { { SELECT ?o WHERE { ?o foon:object ?n } ORDER BY ?o OFFSET 1 LIMIT 1 } }"],
    "an object node has exactly one object type": [
        "INSERT { ?n foon:objectType <https://example.org/other> } WHERE { { SELECT ?n WHERE { ?n a foon:ObjectNode } "
        "ORDER BY ?n LIMIT 1 } }"],
    "a state has exactly one state type": [
        "DELETE { ?s foon:stateType ?t } WHERE { { SELECT ?s WHERE { ?n foon:state ?s } ORDER BY ?s LIMIT 1 } ?s foon:stateType ?t }"],
    "a state has at most one related object": [
        "INSERT { ?s foon:relatedObject <https://example.org/a>, <https://example.org/b> } WHERE { { SELECT ?s WHERE "
        "{ ?n foon:state ?s } ORDER BY ?s OFFSET 1 LIMIT 1 } }"],
    "a motion node has exactly one motion type": [
        "INSERT { ?m foon:motionType <https://example.org/not-a-type> } WHERE { { SELECT ?m WHERE { ?m a foon:MotionNode } "
        "ORDER BY ?m OFFSET 3 LIMIT 1 } }"],
    "intervals are start-end pairs joined by commas": [
        "INSERT { ?m foon:intervals 'soon', 12 } WHERE { { SELECT ?m WHERE { ?m a foon:MotionNode } ORDER BY ?m LIMIT 1 } }"],
    "a success rate is a number between 0 and 1": [
        "INSERT { ?m foon:successRate 1.5e0 } WHERE { { SELECT ?m WHERE { ?m a foon:MotionNode } ORDER BY ?m OFFSET 1 LIMIT 1 } }",
        "INSERT { ?m foon:successRate 'high' } WHERE { { SELECT ?m WHERE { ?m a foon:MotionNode } ORDER BY ?m OFFSET 2 LIMIT 1 } }"],
    "a source has exactly one name": [
        "INSERT { ?s rdfs:label 'another name' } WHERE { { SELECT ?s WHERE { ?s a foon:Source } ORDER BY ?s LIMIT 1 } }"],
    "a content hash is 20 hex digits": [
        "INSERT { ?s foon:contentHash 'XYZ' } WHERE { { SELECT ?s WHERE { ?s a foon:Source } ORDER BY ?s OFFSET 1 LIMIT 1 } }"],
    # an annotated unit typed a derived unit too breaks both unit shapes at once
    "an annotated functional unit is never also a derived unit": [
        "INSERT { ?u a foon:DerivedUnit } WHERE { { SELECT ?u WHERE { ?u a foon:FunctionalUnit } ORDER BY ?u OFFSET 4 LIMIT 1 } }"],
    "a derived unit is never also an annotated functional unit": [],
    "a derived unit is derived from exactly one annotated functional unit, not from a source": [],
    "a derived unit names the one substitution that made it": [],
    "a derived unit has no motion node of its own (it is its original's)": [],
    "a derived unit has no inputs of its own (they are its original's, substituted)": [],
    "an annotated functional unit has no substitution (only derived units do)": [
        "INSERT { ?u foon:substitution <https://example.org/s> } WHERE { { SELECT ?u WHERE { ?u a foon:FunctionalUnit } "
        "ORDER BY ?u OFFSET 5 LIMIT 1 } }"],
    "a derived unit names the expansion that made it": [
        "DELETE { ?u prov:wasGeneratedBy ?e } WHERE { { SELECT ?u WHERE { ?u a foon:DerivedUnit ; foon:substitution ?s } "
        "ORDER BY ?u LIMIT 1 } ?u prov:wasGeneratedBy ?e }"],
    "a substitution replaces exactly one object type": [
        "DELETE { ?s foon:original ?o } WHERE { { SELECT ?s WHERE { ?s a foon:Substitution } ORDER BY ?s LIMIT 1 } "
        "?s foon:original ?o }"],
    "a substitution puts exactly one object type in its place": [
        "INSERT { ?s foon:substitute <https://example.org/not-a-type> } WHERE { { SELECT ?s WHERE { ?s a foon:Substitution } "
        "ORDER BY ?s OFFSET 1 LIMIT 1 } }"],
    "a substitution has one similarity score between 0 and 1": [
        "INSERT { ?s foon:similarity 1.5e0 } WHERE { { SELECT ?s WHERE { ?s a foon:Substitution } ORDER BY ?s OFFSET 2 LIMIT 1 } }"],
    "a substitution's similarity measure is wup or path": [
        "INSERT { ?s foon:similarityMeasure 'cosine' } WHERE { { SELECT ?s WHERE { ?s a foon:Substitution } ORDER BY ?s LIMIT 1 } }"],
    "an expansion has one threshold between 0 and 1": [
        "INSERT { ?e foon:threshold 'high' } WHERE { ?e a foon:Expansion }"],
    "an expansion's similarity measure is wup or path": [
        "INSERT { ?e foon:similarityMeasure 'cosine' } WHERE { ?e a foon:Expansion }"],
}


@pytest.fixture(scope="module")
def broken_kb(recipes_dir):
    kb = open_kb()
    load(kb, [recipes_dir], show_progress=False)
    units = [unit for unit in kb.network() if "pot" in {node.label for node in unit.input_nodes}][:3]
    add_derived_units(kb, [DerivedUnit(relabel_unit(unit, "pot", "kettle"), unit, Substitution("pot", "kettle", 0.9))
                           for unit in units], 0.9, "wup")
    for updates in BREAKS.values():
        for update in updates:
            kb.update(update)
    return kb


def test_every_shape_of_foonql_is_checked_by_sparql():
    import rdflib

    checks = compile_shapes(rdflib.Graph().parse(str(SHAPES)))
    assert {check.message for check in checks} == set(BREAKS)


def test_sparql_and_pyshacl_find_the_same_breaks(broken_kb):
    by_sparql = validate_kb(broken_kb, engine="sparql")
    assert by_sparql == validate_kb(broken_kb, engine="pyshacl")
    assert {result.message for result in by_sparql} == set(BREAKS)
    assert [result.severity for result in by_sparql].count("Warning") == 1


def test_shapes_beyond_what_sparql_covers_go_to_pyshacl(tmp_path, recipes_dir):
    shapes = tmp_path / "shapes.ttl"
    shapes.write_text("""@prefix sh: <http://www.w3.org/ns/shacl#> . @prefix foon: <https://w3id.org/foonql/ontology#> .
<urn:s> a sh:NodeShape ; sh:targetClass foon:FunctionalUnit ;
  sh:property [ sh:path foon:sequence ; sh:lessThan foon:motion ] .""", encoding="utf-8")
    kb = open_kb()
    load(kb, [recipes_dir], show_progress=False)
    with pytest.raises(ValueError, match="lessThan"):
        validate_kb(kb, shapes, engine="sparql")
    assert validate_kb(kb, shapes) == validate_kb(kb, shapes, engine="pyshacl")
