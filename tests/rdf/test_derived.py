"""Derived units in the store: PROV-O records apart from annotated units, all or nothing, idempotent."""

from __future__ import annotations

import pytest

from foonql.errors import MergeError
from foonql.formats import parse_foon
from foonql.kb import stats
from foonql.model import DerivedUnit, Substitution, relabel_unit
from foonql.rdf import open_kb
from foonql.rdf.derived import add_derived_units, derived_iri, read_derived_units
from foonql.rdf.merge import merge_subgraphs
from foonql.rdf.validate import validate_kb
from tests.rdf.conftest import snapshot

STIR = ("# Source:\thttps://example.org/stir.mp4\n"
        "O1\tspoon\t1\nS1\tclean\nO2\tpot\t0\nS2\tcontains\t{water}\nM1\tstir\n"
        "O1\tspoon\t1\nS3\tdirty\nO2\tpot\t0\nS4\tstirred\n//\n"
        "O3\tladle\t1\nS1\tclean\nM2\tpick-and-place\nO3\tladle\t1\nS5\tin\t[pot]\n//\n")


@pytest.fixture()
def kb():
    store = open_kb()
    merge_subgraphs(store, [parse_foon(STIR, "stir.txt")])
    return store


def _derived(kb) -> list[DerivedUnit]:
    stir = kb.network().units[0]
    return [DerivedUnit(relabel_unit(stir, "spoon", "ladle"), stir, Substitution("spoon", "ladle", 0.8235, "wup"))]


def test_derived_units_are_recorded_with_their_provenance_and_read_back(kb):
    report = add_derived_units(kb, _derived(kb), 0.8, "wup")
    assert (report.proposed, report.added, report.known, report.derived_total) == (1, 1, 0, 1)
    (back,) = read_derived_units(kb)
    assert back == _derived(kb)[0]
    iri = derived_iri(back.unit)
    rows = kb.select(f"""SELECT ?original ?from ?to ?score ?measure ?threshold WHERE {{
        <{iri}> a foon:DerivedUnit ; prov:wasDerivedFrom ?original ; prov:wasGeneratedBy ?run ;
                foon:substitution ?s .
        ?s foon:original/rdfs:label ?from ; foon:substitute/rdfs:label ?to ; foon:similarity ?score ;
           foon:similarityMeasure ?measure .
        ?run a foon:Expansion ; foon:threshold ?threshold . ?original a foon:FunctionalUnit }}""")
    assert [row[1:] for row in rows] == [("spoon", "ladle", 0.8235, "wup", 0.8)]


def test_derived_units_are_never_taken_for_annotated_ones(kb):
    before = stats(kb)
    network = kb.network()
    add_derived_units(kb, _derived(kb), 0.8, "wup")
    after = stats(kb)
    assert kb.network().units == network.units and len(kb.network()) == 2
    assert {key: after[key] for key in after if key not in ("triples", "derived_units", "expansions")} == \
        {key: before[key] for key in before if key not in ("triples", "derived_units", "expansions")}
    assert (before["derived_units"], after["derived_units"], after["expansions"]) == (0, 1, 1)
    assert kb.unit_count() == 2
    assert validate_kb(kb) == []


def test_the_shapes_catch_a_unit_that_is_both_derived_and_annotated(kb):
    add_derived_units(kb, _derived(kb), 0.8, "wup")
    iri = derived_iri(_derived(kb)[0].unit)
    kb.update(f"INSERT DATA {{ <{iri}> a foon:FunctionalUnit }}")
    messages = {result.message for result in validate_kb(kb) if result.focus == iri}
    assert "a derived unit is never also an annotated functional unit" in messages
    assert "an annotated functional unit is never also a derived unit" in messages
    assert "a derived unit is derived from exactly one annotated functional unit, not from a source" not in messages
    kb.update(f"DELETE DATA {{ <{iri}> a foon:FunctionalUnit }}")
    source = kb.select("SELECT ?s WHERE { ?s a foon:Source }")[0][0]
    kb.update(f"INSERT DATA {{ <{iri}> prov:wasDerivedFrom <{source}> }}")
    messages = {result.message for result in validate_kb(kb) if result.focus == iri}
    assert "a derived unit is derived from exactly one annotated functional unit, not from a source" in messages


def test_expanding_again_adds_nothing_and_a_refused_expansion_changes_nothing(kb):
    add_derived_units(kb, _derived(kb), 0.8, "wup")
    triples = snapshot(kb)
    again = add_derived_units(kb, _derived(kb), 0.8, "wup")
    assert (again.added, again.known, again.triples_added) == (0, 1, 0) and snapshot(kb) == triples
    kb.read_only = True
    other = [DerivedUnit(relabel_unit(item.unit, "pot", "kettle"), item.original, item.substitution)
             for item in _derived(kb)]
    with pytest.raises(MergeError, match="expansion aborted, nothing changed"):
        add_derived_units(kb, other, 0.9, "wup")
    assert snapshot(kb) == triples
