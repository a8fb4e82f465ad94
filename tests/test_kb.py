"""The knowledge-base front door: the embedded recipes, loading folders, exports."""

from __future__ import annotations

import pytest

from foonql.errors import FoonValueError
from foonql.formats import read_foon
from foonql.kb import default_kb, export, load, read_subgraphs, stats
from foonql.model import FoonNetwork
from foonql.rdf import open_kb


def test_default_kb_holds_every_recipe(recipes_dir):
    subgraphs = read_subgraphs([recipes_dir], show_progress=False)
    assert len(subgraphs) >= 12
    expected = FoonNetwork()
    for subgraph in subgraphs:
        expected.add_all(subgraph.units)
    kb = default_kb()
    assert set(kb.network().units) == set(expected.units)
    counts = stats(kb)
    assert counts["units_read"] == sum(len(sg.units) for sg in subgraphs) > counts["units"]
    assert counts["sources"] == len(subgraphs)


def test_recipes_share_units_so_merging_matters(recipes_dir):
    names_of = {}
    for path in sorted(recipes_dir.glob("*.txt")):
        for unit in read_foon(path).units:
            names_of.setdefault(unit, set()).add(path.name)
    assert sum(len(names) > 1 for names in names_of.values()) >= 3


def test_each_recipe_has_one_goal(recipes_dir):
    for path in sorted(recipes_dir.glob("*.txt")):
        goals = [ref for unit in read_foon(path).units for ref in unit.outputs if ref.goal]
        assert len(goals) == 1, path.name


def test_loading_a_missing_path_is_an_error(tmp_path):
    with pytest.raises(FoonValueError):
        load(open_kb(), [tmp_path / "nowhere"], show_progress=False)


def test_unknown_export_format(tmp_path):
    with pytest.raises(ValueError, match="export format"):
        export(open_kb(), "xml", tmp_path / "x")


@pytest.fixture(scope="module")
def foon111_kb(foon111_dir):
    kb = open_kb()
    load(kb, [foon111_dir], show_progress=False)
    return kb


@pytest.mark.parametrize(("fmt", "suffix"), [("foon", ".txt"), ("json", ".json")])
def test_a_whole_network_export_keeps_every_units_sources_and_every_sources_videos(foon111_kb, tmp_path, fmt,
                                                                                     suffix):
    path = tmp_path / f"foon-111{suffix}"
    export(foon111_kb, fmt, path)
    again = open_kb()
    load(again, [path], show_progress=False)
    sources = {unit: unit.sources for unit in foon111_kb.network()}
    assert len(sources) == 2212 and len({name for names in sources.values() for name in names}) == 111
    assert {unit: unit.sources for unit in again.network()} == sources
    files = foon111_kb.source_files()
    assert sum(bool(videos) for _, videos in files.values()) >= 30
    assert again.source_files() == files  # videos and units read of each of the 111 files
    assert again.source_identities() == foon111_kb.source_identities()
    assert stats(again) == stats(foon111_kb)
    assert again.readings() == foon111_kb.readings()  # each unit as read in each of its files, at its place there
    assert sorted(again.dump_ntriples().splitlines()) == sorted(foon111_kb.dump_ntriples().splitlines())


def test_loading_a_network_export_into_the_store_it_came_from_changes_nothing(recipes_dir, tmp_path):
    kb = open_kb()
    load(kb, [recipes_dir], show_progress=False)
    path = tmp_path / "all.txt"
    export(kb, "foon", path)
    triples = kb.triple_count()
    report = load(kb, [path], show_progress=False)
    assert report.triples_added == 0 and report.units_added == 0 and kb.triple_count() == triples
