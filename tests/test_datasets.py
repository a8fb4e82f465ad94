"""The packaged data and the named dataset FOON-111: found wherever foonql is installed, opened read-only."""

from __future__ import annotations

import gzip

import pytest

from foonql.data import data_path
from foonql.errors import CompileError, FoonqlError, FoonValueError, StoreError
from foonql.kb import dataset_dir, load, open_dataset, open_kb, stats, write_dataset_dump
from foonql.query import Session
from foonql.rdf import open_kb as open_store


@pytest.fixture(scope="module")
def foon111_kb():
    return open_kb("foon-111")


def test_packaged_data_is_found_by_name():
    for parts in (("ontology", "foon.ttl"), ("ontology", "foon-shapes.ttl"), ("ontology", "utensils.txt"),
                  ("recipes", "glass_of_water.txt"), ("motions", "pour"), ("datasets", "foon-111", "LICENSE")):
        assert data_path(*parts).exists(), parts


def test_missing_packaged_data_says_what_is_missing():
    with pytest.raises(FoonqlError, match="packaged data has no ontology/nothing.ttl"):
        data_path("ontology", "nothing.ttl")


def test_the_dataset_ships_its_licence_and_source():
    folder = dataset_dir("foon-111")
    assert len(list(folder.glob("*.txt"))) == 111
    assert "GNU GENERAL PUBLIC LICENSE" in (folder / "LICENSE").read_text(encoding="utf-8")
    assert "davidpaulius/foon_api" in (folder / "SOURCE.md").read_text(encoding="utf-8")


def test_an_unknown_dataset_name_is_refused():
    with pytest.raises(FoonValueError, match="no dataset named 'foon-112'; foonql ships foon-111"):
        dataset_dir("foon-112")


def test_opening_the_dataset_gives_the_merged_foon_111(foon111_kb):
    counts = stats(foon111_kb)
    assert (counts["units_read"], counts["units"], counts["sources"]) == (2337, 2212, 111)
    assert counts["object_nodes_level1"] == 498 and counts["triples"] == 131342


def test_the_opened_dataset_is_read_only(foon111_kb):
    with pytest.raises(StoreError, match="foon-111 is read-only"):
        load(foon111_kb, [data_path("recipes", "glass_of_water.txt")])
    assert stats(foon111_kb)["units"] == 2212


def test_the_dump_is_what_merging_the_files_gives(tmp_path):
    """The packaged dump is up to date with the files and the merge (rebuild: ``foonql datasets --rebuild``)."""
    fresh = write_dataset_dump("foon-111", tmp_path / "foon-111.nt.gz")
    packaged = data_path("datasets", "foon-111.nt.gz")
    assert gzip.decompress(fresh.read_bytes()) == gzip.decompress(packaged.read_bytes()), \
        "the packaged dump is stale: run `foonql datasets --rebuild`"


def test_loading_the_dataset_by_name_merges_its_files():
    kb = open_store()
    report = load(kb, ["foon-111"], show_progress=False)
    assert (report.units_read, report.sources, kb.unit_count()) == (2337, 111, 2212)


def test_a_folder_of_the_dataset_name_wins_over_the_dataset(tmp_path, monkeypatch):
    monkeypatch.chdir(tmp_path)
    (tmp_path / "foon-111").mkdir()
    kb = open_kb("foon-111")
    assert not kb.read_only and kb.unit_count() == 0


def test_foonql_loads_a_dataset_by_name():
    session = Session(open_store())
    result, = session.run('LOAD DATASET "foon-111" ;')
    assert session.kb.unit_count() == 2212 and "2337 units read" in result.to_text()


def test_foonql_refuses_an_unknown_dataset_at_its_name():
    with pytest.raises(CompileError) as caught:
        Session(open_store()).run('LOAD DATASET "foon-112" ;', "q.fql")
    assert str(caught.value).splitlines()[0] == "q.fql:1:1: no dataset named \"foon-112\"; foonql ships \"foon-111\""
