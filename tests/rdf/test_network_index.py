"""The network's structure as integer arrays straight from the store, kept in its folder (foonql/rdf/network_index.py)."""

from __future__ import annotations

import os

import pyoxigraph as ox
import pytest

from foonql.algorithms import RetrievalIndex, TaskTreeRetriever, build_index, default_kitchen
from foonql.errors import NoTaskTreeError
from foonql.kb import load
from foonql.rdf import open_kb
from foonql.rdf.network_index import INDEX_FILE, build_stored_index


def _same_as_a_fresh_build(stored, network) -> None:
    fresh = build_index(network.units, 3)
    assert (stored.unit_count, stored.node_count) == (len(fresh.units), len(fresh.nodes))
    assert tuple(stored.inputs) == fresh.inputs and tuple(stored.products) == fresh.products
    assert tuple(stored.producers) == fresh.producers and tuple(stored.consumers) == fresh.consumers
    assert list(stored.nodes) == list(fresh.nodes) and list(stored.units) == list(fresh.units)
    assert all(stored.ids.get(node.key(3)) == number for number, node in enumerate(fresh.nodes))
    assert {fresh.nodes[item] for item in stored.raw_ids()} == default_kitchen(fresh)


def test_the_stored_index_of_foon111_equals_build_index_of_its_network(foon111_kb):
    _same_as_a_fresh_build(build_stored_index(foon111_kb.store), foon111_kb.network())


def test_a_node_not_in_the_network_has_no_id(foon111_kb):
    from foonql.model import ObjectNode, State

    assert foon111_kb.stored_index().ids.get(ObjectNode("unicorn", (State("whole"),)).key(3)) is None


def test_retrieval_over_the_stored_index_gives_the_trees_of_the_model(foon111_kb):
    stored = foon111_kb.stored_index()
    network = foon111_kb.network()
    fresh = build_index(network.units, 3)
    index = RetrievalIndex(3, stored.units, stored.nodes, stored.ids, stored.inputs, stored.products,
                           stored.producers, stored.consumers)
    kitchen = frozenset(stored.nodes[item] for item in stored.raw_ids())
    on_store, on_model = TaskTreeRetriever(index, kitchen), TaskTreeRetriever(fresh)
    goals = [node for unit in network.units[::40] for node in unit.products()]
    for goal in goals:
        for strategy in ("paper", "knuth", "optimal"):
            try:
                expected = on_model.retrieve(goal, strategy).units
            except NoTaskTreeError:
                with pytest.raises(NoTaskTreeError):
                    on_store.retrieve(goal, strategy)
                continue
            assert on_store.retrieve(goal, strategy).units == expected


def test_a_folder_store_keeps_its_index_and_reads_it_back_while_unchanged(tmp_path, foon111_dir, recipes_dir):
    folder = tmp_path / "kb"
    with open_kb(folder) as kb:
        load(kb, [foon111_dir], show_progress=False)
        kept = kb.stored_index()
    saved = os.stat(folder / INDEX_FILE)
    for _ in range(2):
        with open_kb(folder, create=False) as kb:
            again = kb.stored_index()
            assert os.stat(folder / INDEX_FILE).st_mtime_ns == saved.st_mtime_ns  # read, not built again
            assert again.arrays.keys() == kept.arrays.keys()
            assert all((again.arrays[name] == kept.arrays[name]).all() for name in kept.arrays)
            _same_as_a_fresh_build(again, kb.network())
    with open_kb(folder, create=False) as kb:
        load(kb, [recipes_dir], show_progress=False)  # foonql's own write drops the kept index
        assert not (folder / INDEX_FILE).exists()
        grown = kb.stored_index()
        assert grown.unit_count > kept.unit_count
        _same_as_a_fresh_build(grown, kb.network())


def test_a_write_by_another_tool_is_seen_and_the_index_built_again(tmp_path, recipes_dir):
    folder = tmp_path / "kb"
    with open_kb(folder) as kb:
        load(kb, [recipes_dir], show_progress=False)
        kept = kb.stored_index()
    store = ox.Store(str(folder))  # not foonql: nothing drops the kept file
    sequence = ox.NamedNode("https://w3id.org/foonql/ontology#sequence")
    readings = list(store.quads_for_pattern(None, sequence, None))
    unit = readings[0].subject.value.split("/motion/")[0]
    for reading in readings:  # every reading of one unit loses its place: the unit is no longer indexed
        if reading.subject.value.startswith(unit + "/"):
            store.remove(reading)
    del store
    with open_kb(folder, create=False) as kb:
        assert kb.stored_index().unit_count == kept.unit_count - 1


def test_a_remote_endpoint_has_no_stored_index():
    from foonql.errors import StoreError

    kb = open_kb("http://127.0.0.1:9/sparql")
    with pytest.raises(StoreError, match="remote"):
        kb.stored_index()
