"""``foonql expand`` and ``foonql senses`` on a folder store and on the packaged dataset."""

from __future__ import annotations

import json

import pytest

from foonql.cli import main
from foonql.normalize import Similarity, default_similarity, open_wordnet, packaged_senses, read_senses

needs_wordnet = pytest.mark.skipif(not Similarity(open_wordnet()).available, reason="WordNet is not installed")


def test_the_packaged_senses_correct_kitchen_labels_and_reach_the_labels_they_head():
    senses = packaged_senses()
    assert senses.choices["plate"] == "plate.n.04" and senses.choices["onion ring"] == "-"
    if default_similarity().available:
        assert default_similarity().synset("plate") == "plate.n.04"  # the dish, not home plate
        chosen = default_similarity().chosen("apple cake")
        assert (chosen.synset, chosen.word, chosen.origin) == ("cake.n.03", "cake", "file")


@needs_wordnet
def test_expand_a_folder_store_once_and_stats_count_the_derived_units_apart(tmp_path, recipes_dir, capsys):
    store = str(tmp_path / "kb")
    assert main(["load", str(recipes_dir), "--kb", store]) == 0
    capsys.readouterr()
    assert main(["expand", "--kb", store, "--threshold", "0.9", "--format", "json"]) == 0
    first = json.loads(capsys.readouterr().out)
    assert first["added"] == first["derived"] > 0 and first["measure"] == "wup"
    assert main(["expand", "--kb", store]) == 0
    again = capsys.readouterr().out
    assert f"{first['derived']} units derived, 0 new, {first['derived']} already there" in again
    assert main(["stats", "--kb", store, "--format", "json"]) == 0
    counts = json.loads(capsys.readouterr().out)
    assert (counts["units"], counts["derived_units"], counts["expansions"]) == (167, first["derived"], 1)
    assert main(["validate", "--kb", store]) == 0


@needs_wordnet
def test_senses_writes_a_file_that_expand_reads_back(tmp_path, capsys):
    path = tmp_path / "senses.tsv"
    assert main(["senses", "--kb", "foon-111", "-o", str(path)]) == 0
    assert "wrote the senses of 498 object labels" in capsys.readouterr().err
    choices = read_senses(path).choices
    assert choices["plate"] == "plate.n.04" and choices["spoon"] == "spoon.n.01" and len(choices) == 498


def test_bad_expansions_are_one_line_errors(capsys):
    assert main(["expand", "--kb", "foon-111"]) == 1
    error = capsys.readouterr().err
    assert error.count("\n") == 1 and "foon-111 is read-only" in error and "nothing changed" in error
    with pytest.raises(SystemExit):
        main(["expand", "--threshold", "1.5"])
    assert "a similarity threshold is above 0 and at most 1, not 1.5" in capsys.readouterr().err
