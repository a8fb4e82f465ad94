"""The categories file of FOON-GEN: its format, its errors, and categories derived from WordNet hypernyms."""

from __future__ import annotations

import pytest

from foonql.errors import FoonFormatError, FoonValueError
from foonql.normalize.categories import (
    Categories,
    derive_categories,
    generate_categories,
    network_categories,
    parse_categories,
    read_categories,
    write_categories,
)
from foonql.normalize.wordnet import Sense, wordnet_source


def test_categories_parse_with_comments_case_folding_and_synsets():
    categories = parse_categories("# mine\n\nCarrot \tVegetable\tvegetable.n.01\nzucchini\tvegetable\n")
    assert list(categories) == [("carrot", "vegetable"), ("zucchini", "vegetable")]
    assert categories.category("ZUCCHINI") == "vegetable" and categories.category("salt") == "salt"
    assert categories.synsets == {"vegetable": "vegetable.n.01"}
    assert categories.members() == {"vegetable": ["carrot", "zucchini"]}


@pytest.mark.parametrize("text, message", [
    ("carrot\n", "c.tsv:1:7: expected 2 or 3 fields separated by tabs (label, category, synset), found 1"),
    ("carrot\tvegetable\tx\ty\n", "c.tsv:1:20: expected 2 or 3 fields separated by tabs (label, category, "
                                  "synset), found 4"),
    ("\tvegetable\n", "c.tsv:1:1: expected a label, found an empty field"),
    ("carrot\t \n", "c.tsv:1:8: expected a category, found an empty field"),
    ("Salt\tsalt\n", "c.tsv:1:6: the label 'salt' is given as its own category"),
    ("carrot\tvegetable\ncarrot\troot\n", "c.tsv:2:8: the label 'carrot' already stands as 'vegetable' "
                                          "(line 1), found 'root'"),
    ("sauce\tcondiment\npesto\tsauce\n", "c.tsv:1:7: 'sauce' is a category (line 2, for 'pesto') and cannot "
                                         "stand as 'condiment'"),
])
def test_a_bad_categories_file_is_an_error_pointing_at_the_field(text, message):
    with pytest.raises(FoonFormatError) as caught:
        parse_categories(text, "c.tsv")
    assert str(caught.value).splitlines()[0] == message


def test_the_written_file_reads_back_the_same(tmp_path):
    categories = Categories({"bowl": "vessel", "carrot": "vegetable", "jar": "vessel"},
                            {"vessel": "vessel.n.03"})
    write_categories(categories, tmp_path / "categories.tsv")
    text = (tmp_path / "categories.tsv").read_text()
    assert text.splitlines()[1:] == ["# vegetable: 1 label", "carrot\tvegetable", "# vessel: 2 labels",
                                     "bowl\tvessel\tvessel.n.03", "jar\tvessel\tvessel.n.03"]
    assert read_categories(tmp_path / "categories.tsv") == categories
    assert read_categories(tmp_path / "categories.tsv").origin == "categories.tsv"
    assert list(generate_categories(Categories()))[1:] == []


def test_a_missing_categories_file_is_a_one_line_error(tmp_path):
    with pytest.raises(FoonValueError, match="cannot read .*nothing.tsv"):
        read_categories(tmp_path / "nothing.tsv")


def _sense(name, *parents, depth=10):
    """A sense whose hypernyms are ``parents``, nearest first, each one link up and one level shallower."""
    return Sense(name, "noun.food", 1, {name: (0, depth), **{parent: (links, depth - links)
                                                              for links, parent in enumerate(parents, 1)}})


SENSES = {
    "carrot": _sense("carrot.n.03", "root_vegetable.n.01", "vegetable.n.01", "produce.n.01"),
    "sweet potato": _sense("sweet_potato.n.02", "root_vegetable.n.01", "vegetable.n.01", "produce.n.01"),
    "celery": _sense("celery.n.02", "vegetable.n.01", "produce.n.01", depth=9),
    "sugar": _sense("sugar.n.01", "sweetening.n.01", "flavorer.n.01"),
    "brown sugar": _sense("brown_sugar.n.01", "sugar.n.01", "sweetening.n.01", "flavorer.n.01", depth=11),
    "herb a": _sense("basil.n.01", "herb.n.01"),
    "herb b": _sense("thyme.n.01", "herb.n.01"),
    "herb c": _sense("mint.n.02", "herb.n.02"),
    "herb d": _sense("dill.n.02", "herb.n.02"),
    "salt": _sense("salt.n.02", "flavorer.n.01", depth=9),
    "parsnip": _sense("parsnip.n.03", "parsnip_root.n.01", "root_vegetable.n.01", depth=11),
    "food": _sense("food.n.02", "solid.n.01", depth=5),
}


def test_derived_categories_are_the_nearest_shared_hypernyms_deep_enough():
    categories = derive_categories([*SENSES, "cheese"], SENSES.get)
    assert categories.mapping == {
        "brown sugar": "sugar",                 # its sense's parent is sugar's own sense
        "carrot": "root vegetable", "sweet potato": "root vegetable", "parsnip": "root vegetable",
        "celery": "vegetable",                  # shares vegetable.n.01 with the root vegetables
        "herb a": "herb.n.01", "herb b": "herb.n.01",   # two categories share a lemma: named by synset
        "herb c": "herb.n.02", "herb d": "herb.n.02",
        "salt": "flavorer",
    }
    assert categories.synsets["root vegetable"] == "root_vegetable.n.01"
    # sugar's own sense is the category of brown sugar, so sugar is not generalised further
    assert categories.category("sugar") == "sugar"


def test_the_depth_and_distance_limits_decide_how_broad_a_category_is():
    assert derive_categories(SENSES, SENSES.get, max_distance=1).category("parsnip") == "parsnip"
    deep = derive_categories(SENSES, SENSES.get, min_depth=9)
    assert deep.category("carrot") == "root vegetable" and deep.category("celery") == "celery"
    assert derive_categories(SENSES, SENSES.get, min_depth=10).mapping == {"brown sugar": "sugar"}


@pytest.mark.skipif(not (wordnet_source() / "data.noun").exists(), reason="WordNet data not installed")
def test_the_categories_of_foon111_come_from_the_wordnet_hypernyms_of_each_labels_sense():
    from tests.conftest import foon111_files

    from foonql.formats import read_foon
    from foonql.normalize import default_similarity

    units = [unit for path in foon111_files() for unit in read_foon(path).units]
    similarity = default_similarity()  # WordNet's senses, with the packaged senses file's corrections
    categories = network_categories(units, similarity)
    assert (len(categories), len(categories.members())) == (413, 123)
    assert categories.members()["root vegetable"] == ["carrot", "sweet potato"]
    assert {"cheddar", "mozzarella", "parmesan"} <= set(categories.members()["cheese"])
    assert categories.synsets["vessel"] == "vessel.n.03" and categories.category("bowl") == "vessel"
    # each category is a hypernym of the chosen sense of each of its labels
    for label, category in categories:
        assert categories.synsets[category] in similarity.chosen(label).sense.hypernyms
    assert categories.category("sugar") == "sugar" and categories.category("brown sugar") == "sugar"
