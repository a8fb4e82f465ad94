"""The reference loader (foon_api's FOON_graph_analyser at 6e1b1b2) reads what foonql writes.

Slow, and skipped unless ``FOONQL_REFERENCE_API`` names a checkout of the
reference tools (see ``reference_api.py``).
"""

from __future__ import annotations

import os
from pathlib import Path

import pytest

from foonql.formats import check_foon, read_foon, write_fga_json, write_foon
from foonql.model import FoonNetwork
from foonql.kb import export, load
from foonql.rdf import open_kb
from tests.conftest import foon111_files
from tests.formats.reference_api import reference_api, run_reference_loader, run_reference_loader_each

pytestmark = pytest.mark.slow

# The reference's own merge of FOON-111 holds 2,211 / 2,112 / 1,924 units at levels 3 / 2 / 1.
# foonql holds 2,212 at level 3: the extra one is the output-less unit of
# 0018-barbecue-style_country_ribs.txt:83, which the reference loader cannot hold (it skips a
# unit without outputs and glues its lines to the next unit), in its files as in foonql's export.
REFERENCE_UNITS = [2211, 2112, 1924]


@pytest.fixture(scope="module")
def foon111_kb(foon111_dir):
    kb = open_kb()
    load(kb, [foon111_dir], show_progress=False)
    return kb


@pytest.fixture(scope="module")
def foon111_network(foon111_kb):
    return foon111_kb.network()


def test_the_reference_loader_reads_the_foon_text_export_of_merged_foon111(foon111_kb, foon111_network, tmp_path):
    """Both the network's text (a ``# Read from:`` line per unit) and the knowledge base's export (with its
    ``# Source file:`` lines too): the reference loader skips those comments."""
    api = reference_api()
    written, exported = tmp_path / "universal.txt", tmp_path / "exported.txt"
    write_foon(foon111_network, written)
    export(foon111_kb, "foon", exported)
    for path in (written, exported):
        counts = run_reference_loader(api, [path])
        assert counts["error"] is None
        assert counts["units"] == REFERENCE_UNITS


def test_the_reference_loader_reads_the_reference_json_export_of_merged_foon111(foon111_network, tmp_path):
    """Its JSON loader calls ``FOON.Object(objectN=...)`` for every input node, a keyword its Object lacks.

    Unpatched it fails on the first unit of any JSON file; with that one keyword
    taken as the label it reads foonql's export whole: unlike its text loader it
    keeps a unit without outputs, so it counts foonql's 2,212 units (and one more
    at levels 2 and 1).
    """
    api = reference_api()
    path = tmp_path / "universal.json"
    write_fga_json(foon111_network, path)
    assert "objectN" in run_reference_loader(api, [path])["error"]
    counts = run_reference_loader(api, [path], patch_json=True)
    assert counts["error"] is None
    assert counts["units"] == [unit + 1 for unit in REFERENCE_UNITS]


def test_the_reference_loader_reads_each_foon111_file_as_foonql_does_but_0018(foon111_dir):
    """The one unit the reference's merge lacks: 0018's output-less unit, glued to the next one."""
    api = reference_api()
    counts = run_reference_loader_each(api, foon111_files())
    ours = {path.name: len(FoonNetwork(read_foon(path).units)) for path in foon111_files()}
    differing = {name: (ours[name], count) for name, count in counts.items() if count != ours[name]}
    assert differing == {"0018-barbecue-style_country_ribs.txt": (21, 20)}


def test_every_task_tree_generation_subgraph_loads():
    """All of task-tree-generation's subgraphs (FOONQL_REFERENCE_TTG names a checkout of it) load."""
    location = os.environ.get("FOONQL_REFERENCE_TTG")
    if not location or not (Path(location) / "subgraphs" / "TXT").is_dir():
        pytest.skip("task-tree-generation is not at hand: set FOONQL_REFERENCE_TTG to a checkout of "
                    "https://github.com/sadman3/task-tree-generation to run this test")
    subgraphs = Path(location) / "subgraphs"
    for folder, units in (("TXT", 2488), ("JSON", 2487)):
        kb = open_kb()
        report = load(kb, [subgraphs / folder], show_progress=False)
        assert (report.sources, report.units_read) == (111, units)
    refused = {path.name for path in sorted((subgraphs / "TXT").glob("*.txt")) if check_foon(path)[0]}
    assert refused == {"0032-cheeseburger.txt", "0083-pastel-fried_savory_pastry.txt"}
    assert not [path for path in sorted((subgraphs / "JSON").glob("*.json")) if check_foon(path)[0]]
