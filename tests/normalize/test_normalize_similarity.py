"""Object similarity: the senses file, the chosen sense of a label, Wu-Palmer and path scores."""

from __future__ import annotations

import pytest

from foonql.errors import FoonFormatError, FoonValueError
from foonql.normalize import (
    Similarity,
    chosen_synset,
    open_wordnet,
    parse_senses,
    path_similarity,
    read_senses,
    similarity,
)
from foonql.normalize.wordnet import wordnet_source

needs_wordnet = pytest.mark.skipif(not (wordnet_source() / "data.noun").exists(),
                                   reason="WordNet data not installed (wordnet-base, wordnet-sense-index)")


def test_the_senses_file_reads_labels_and_synsets_and_names_its_bad_lines():
    senses = parse_senses("# label\tsynset\n  Onion \tonion.n.03\nchopped onion\t-\n\nspoon\tspoon.n.01\n", "s.tsv")
    assert senses.choices == {"onion": "onion.n.03", "chopped onion": "-", "spoon": "spoon.n.01"}
    assert senses.lines["spoon"] == 5
    for text, words in (("onion\n", "expected 2 fields"), ("onion\tonion\n", "expected a noun synset"),
                        ("onion\tonion.v.01\n", "expected a noun synset"), ("\tonion.n.01\n", "expected a label"),
                        ("a\ta.n.01\nb\tb.n.01\na\ta.n.02\n", r"already stands for .a.n.01. \(line 1\)")):
        with pytest.raises(FoonFormatError, match=words) as caught:
            parse_senses(text, "s.tsv")
        assert str(caught.value).startswith("s.tsv:")


def test_a_missing_senses_file_is_a_one_line_error(tmp_path):
    with pytest.raises(FoonValueError, match="cannot read"):
        read_senses(tmp_path / "nothing.tsv")


def test_path_similarity_joins_two_senses_by_their_nearest_common_hypernym():
    first = {"cheddar": (0, 9), "cheese": (1, 8), "food": (4, 5)}
    second = {"brie": (0, 9), "cheese": (1, 8), "food": (4, 5)}
    assert path_similarity(first, second) == 1 / 3
    assert path_similarity(first, {"stone": (0, 3)}) == 0.0


def test_without_wordnet_only_equal_labels_are_similar(tmp_path):
    none = Similarity(open_wordnet(use=False))
    assert not none.available and "not requested" in none.reason
    assert none.similarity("Spoon ", "spoon") == 1.0 and none.similarity("spoon", "ladle") == 0.0
    assert none.synset("spoon") is None and none.chosen("spoon").origin == "none"


@pytest.fixture(scope="module")
def wordnet_similarity() -> Similarity:
    found = Similarity(open_wordnet())
    if not found.available:
        pytest.skip(found.reason)
    return found


@needs_wordnet
def test_a_label_stands_for_its_first_food_or_artefact_sense_or_that_of_its_head(wordnet_similarity):
    sim = wordnet_similarity
    assert sim.synset("onion") == "onion.n.03"  # the food, not the plant (onion.n.01)
    assert sim.synset("glass") == "glass.n.02"  # the container, not the material
    assert sim.synset("spoon") == "spoon.n.01" == chosen_synset("spoon")
    head = sim.chosen("chopped onion")
    assert (head.synset, head.word, head.origin) == ("onion.n.03", "onion", "head")
    assert sim.chosen("zzkq blorf").sense is None
    assert "vegetable.n.01" in sim.chosen("tomato").sense.hypernyms  # what categories are derived from


@needs_wordnet
def test_spoon_and_ladle_are_similar_by_wu_palmer_as_nltk_measures_them(wordnet_similarity):
    sim = wordnet_similarity
    reader = sim.wordnet.nltk_reader()
    pairs = (("spoon", "ladle"), ("tomato", "cherry tomato"), ("bowl", "pot"), ("milk", "cream"),
             ("knife", "fork"), ("salt", "sugar"), ("onion", "garlic"))
    for first, second in pairs:
        one, two = reader.synset(sim.synset(first)), reader.synset(sim.synset(second))
        assert sim.similarity(first, second) == pytest.approx(one.wup_similarity(two))
        assert sim.similarity(first, second, "path") == pytest.approx(one.path_similarity(two))
        assert sim.similarity(second, first) == sim.similarity(first, second)
    assert 0.8 < similarity("spoon", "ladle") < 0.9
    assert sim.similarity("spoon", "spoon") == 1.0
    with pytest.raises(FoonValueError, match="unknown similarity measure"):
        sim.similarity("spoon", "ladle", "cosine")


@needs_wordnet
def test_similar_labels_are_listed_best_first_and_pairs_both_ways(wordnet_similarity):
    sim = wordnet_similarity
    labels = ["spoon", "ladle", "teaspoon", "tomato", "cherry tomato", "zzkq blorf"]
    found = sim.similar("spoon", labels, 0.8)
    assert [label for label, _ in found] == ["teaspoon", "ladle"]
    assert found[0][1] > found[1][1] >= 0.8
    pairs = sim.similar_pairs(labels, 0.8)
    assert ("spoon", sim.similarity("spoon", "ladle")) in pairs["ladle"]
    assert pairs["zzkq blorf"] == [] and pairs["tomato"] == [("cherry tomato", sim.similarity("tomato", "cherry tomato"))]


@needs_wordnet
def test_the_senses_file_overrides_the_choice_and_round_trips(wordnet_similarity, tmp_path):
    auto = wordnet_similarity
    lines = list(auto.generate_senses(["onion", "chopped onion", "spoon", "zzkq blorf"]))
    assert "onion\tonion.n.03" in lines and "zzkq blorf\t-" in lines
    assert any(line.startswith("# onion: onion.n.03 (noun.food); others: onion.n.01") for line in lines)
    path = tmp_path / "senses.tsv"
    path.write_text("\n".join(lines) + "\n")
    assert read_senses(path).choices["chopped onion"] == "onion.n.03"
    edited = Similarity(auto.wordnet, parse_senses("onion\tonion.n.01\nspoon\t-\nsoup ladle\tladle.n.01\n"))
    assert edited.synset("onion") == "onion.n.01" and edited.chosen("onion").origin == "file"
    assert edited.similarity("spoon", "ladle") == 0.0
    assert edited.similarity("soup ladle", "ladle") == 1.0
    wrong = Similarity(auto.wordnet, parse_senses("x\t-\nonion\tonion.n.99\n", "mine.tsv"))
    with pytest.raises(FoonValueError, match=r"^mine.tsv:2: WordNet has no noun synset 'onion.n.99'"):
        wrong.synset("onion")
