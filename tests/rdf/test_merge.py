"""Merging subgraphs into the store: Algorithm 1 as SPARQL, counts, idempotence, all or nothing."""

from __future__ import annotations

import shutil

import pytest

from foonql.errors import FoonFormatError
from foonql.kb import load
from foonql.model import FoonNetwork, FunctionalUnit, MotionNode, ObjectNode, ObjectRef, State, Subgraph
from foonql.rdf import merge_subgraphs, open_kb
from tests.conftest import foon111_files
from tests.rdf.conftest import snapshot


def test_foon111_counts_match_an_independent_merge(foon111_kb, foon111_subgraphs):
    independent = FoonNetwork()
    for subgraph in foon111_subgraphs:
        independent.add_all(subgraph.units)
    network = foon111_kb.network()
    assert sum(len(sg.units) for sg in foon111_subgraphs) == 2337
    assert len(network) == len(independent) == 2212
    assert set(network.units) == set(independent.units)
    for level, count in ((1, 498), (3, 3877)):
        assert len(network.object_nodes(level)) == len(independent.object_nodes(level)) == count


def test_a_unit_seen_in_several_files_keeps_every_source(foon111_kb, foon111_subgraphs):
    seen: dict[FunctionalUnit, set[str]] = {}
    for subgraph in foon111_subgraphs:
        for unit in subgraph.units:
            seen.setdefault(unit, set()).add(subgraph.name)
    shared = {unit: names for unit, names in seen.items() if len(names) > 1}
    assert shared, "FOON-111 has units annotated in more than one video"
    stored = {unit: unit.sources for unit in foon111_kb.network()}
    for unit, names in shared.items():
        assert stored[unit] == names


def test_loading_the_same_files_twice_changes_nothing(foon111_subgraphs):
    kb = open_kb()
    first = merge_subgraphs(kb, foon111_subgraphs[:30])
    before = snapshot(kb)
    again = merge_subgraphs(kb, foon111_subgraphs[:30])
    assert first.units_added > 0 and again.units_added == 0
    assert again.units_known == first.units_added + first.units_known
    assert snapshot(kb) == before


def test_merge_in_two_batches_equals_one_batch(foon111_kb, foon111_subgraphs):
    kb = open_kb()
    merge_subgraphs(kb, foon111_subgraphs[:50])
    merge_subgraphs(kb, foon111_subgraphs[50:])
    assert set(kb.network().units) == set(foon111_kb.network().units)
    assert {u: u.sources for u in kb.network()} == {u: u.sources for u in foon111_kb.network()}


def test_a_broken_file_leaves_the_store_as_it_was(tmp_path, recipes_dir):
    folder = tmp_path / "many"
    folder.mkdir()
    for path in foon111_files()[:60]:
        shutil.copy(path, folder / path.name)
    (folder / "0057-zz-broken.txt").write_text("//\nO1\tbowl\t0\nS1\tempty\nS2\tcontains\t{salt\n", encoding="utf-8")
    kb = open_kb()
    load(kb, [recipes_dir], show_progress=False)
    before = snapshot(kb)
    with pytest.raises(FoonFormatError) as caught:
        load(kb, [folder], show_progress=False)
    assert str(caught.value).startswith("0057-zz-broken.txt:4:")
    assert snapshot(kb) == before


def test_user_labels_are_never_sparql_text():
    hostile = ['x" } ; DROP ALL ; #', "a\nb", "{braces} [and] <angles>", "DELETE WHERE { ?s ?p ?o }", "é ü 漢字"]
    units = [
        FunctionalUnit(
            (ObjectRef(ObjectNode(label, (State(label, frozenset({label})),)), True),),
            MotionNode(label, start=label),
            (ObjectRef(ObjectNode(label, (State("in", related=label),)), False, True, label),),
            frozenset({"hostile.txt"}),
        )
        for label in hostile
    ]
    kb = open_kb()
    report = merge_subgraphs(kb, [Subgraph("hostile.txt", tuple(units), (hostile[0],))])
    assert report.units_added == len(hostile)
    network = kb.network()
    assert set(network.units) == set(units)
    assert {u.motion.start for u in network} == set(hostile)
    assert kb.source_files() == {"hostile.txt": (len(hostile), (hostile[0],))}


def test_first_annotation_wins_and_times_are_kept(foon111_kb, foon111_subgraphs):
    first: dict[FunctionalUnit, FunctionalUnit] = {}
    first_node: dict[ObjectNode, ObjectNode] = {}
    for subgraph in foon111_subgraphs:
        for unit in subgraph.units:
            first.setdefault(unit, unit)
            for node in (*unit.input_nodes, *unit.output_nodes):
                first_node.setdefault(node, node)
    network = foon111_kb.network()
    for node in network.object_nodes(3).values():
        assert node.states == first_node[node].states
    for unit in network:
        original = first[unit]
        assert unit.motion == original.motion
        assert [(r.node, r.moving, r.goal, r.goal_field) for r in unit.inputs] == \
            [(r.node, r.moving, r.goal, r.goal_field) for r in original.inputs]
        assert [(r.node, r.moving, r.goal, r.goal_field) for r in unit.outputs] == \
            [(r.node, r.moving, r.goal, r.goal_field) for r in original.outputs]


def test_a_load_in_small_chunks_gives_the_triples_of_one_chunk(foon111_kb, foon111_dir, monkeypatch):
    import foonql.kb

    monkeypatch.setattr(foonql.kb, "LOAD_CHUNK", 300)
    kb = open_kb()
    report = load(kb, [foon111_dir], show_progress=False)
    assert (report.units_added, report.units_known, report.nodes_added) == (2212, 0, 3877)
    assert snapshot(kb) == snapshot(foon111_kb)


def test_a_unit_twice_in_a_file_is_read_at_its_first_place_and_places_have_no_gap():
    def unit(label: str) -> FunctionalUnit:
        return FunctionalUnit((ObjectRef(ObjectNode(label, (State("whole"),)), True),), MotionNode("cut"),
                              (ObjectRef(ObjectNode(label, (State("sliced"),))),), frozenset({"twice.txt"}))

    a, b, c = unit("apple"), unit("pear"), unit("plum")
    kb = open_kb()
    merge_subgraphs(kb, [Subgraph("twice.txt", (a, b, a, c))])
    places = sorted(row[0] for row in kb.select("SELECT ?place WHERE { ?motion foon:sequence ?place }"))
    assert places == [0, 1, 2]  # so an export listing the file's readings gives each its place again
    assert [reading.input_nodes[0].label for reading in kb.readings()] == ["apple", "pear", "plum"]
