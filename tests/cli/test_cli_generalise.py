"""``foonql generalise``: FOON-GEN's categories for a knowledge base, the compressed network's size, the file."""

from __future__ import annotations

import json

import pytest

from foonql.cli import main
from foonql.formats import read_foon
from foonql.normalize import read_categories
from foonql.normalize.wordnet import wordnet_source

needs_wordnet = pytest.mark.skipif(not (wordnet_source() / "data.noun").exists(),
                                   reason="WordNet data not installed (wordnet-base, wordnet-sense-index)")


@needs_wordnet
def test_the_derived_categories_of_foon111_compress_it_and_are_written_to_edit(tmp_path, capsys):
    out = tmp_path / "categories.tsv"
    assert main(["generalise", "--kb", "foon-111", "-o", str(out)]) == 0
    text, errors = capsys.readouterr()
    lines = text.splitlines()
    assert lines[0].startswith("413 labels in 123 categories, from WordNet hypernyms, depth >= 7")
    assert lines[1] == ("compressed network (level 3): 2212 units -> 2167 (98.0%), "
                        "3877 object nodes -> 3051 (78.7%)")
    assert errors.strip() == f"wrote 413 labels to {out}"
    categories = read_categories(out)
    assert categories.category("cheddar") == "cheese" and categories.category("bowl") == "vessel"
    network = tmp_path / "compressed.txt"
    assert main(["generalise", "--kb", "foon-111", "--categories", str(out), "--format", "json",
                 "--network", str(network)]) == 0
    data = json.loads(capsys.readouterr().out)
    assert len(read_foon(network).units) == 2167
    assert "O\troot vegetable\t" in network.read_text()  # a category has no index number
    assert data["origin"] == "categories.tsv"
    assert data["sizes"]["generic_units"] == 2167 and data["sizes"]["generic_objects"] == 3051
    assert data["categories"]["cheese"]["synset"] == "cheese.n.01"
    assert "mozzarella" in data["categories"]["cheese"]["labels"]


def test_an_edited_file_decides_and_a_bad_one_is_one_line_naming_its_place(tmp_path, capsys):
    mine = tmp_path / "mine.tsv"
    mine.write_text("bowl\tvessel\npitcher\tvessel\n")
    assert main(["generalise", "--categories", str(mine), "--members", "--level", "2"]) == 0
    lines = capsys.readouterr().out.splitlines()
    assert lines[0] == "2 labels in 1 category, from mine.tsv"
    assert lines[-1] == "  vessel: bowl, pitcher"
    mine.write_text("bowl\tvessel\nbowl\tpot\n")
    assert main(["generalise", "--categories", str(mine)]) == 1
    assert capsys.readouterr().err.splitlines()[0] == (
        "foonql: mine.tsv:2:6: the label 'bowl' already stands as 'vessel' (line 1), found 'pot'")
