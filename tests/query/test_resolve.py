"""Goal resolution: phrases and object literals to the knowledge base's object nodes."""

from __future__ import annotations

import pytest

from foonql.errors import Span, UnknownObjectError
from foonql.kb import default_kb
from foonql.model import FunctionalUnit, MotionNode, ObjectNode, ObjectRef, State
from foonql.query.resolve import Vocabulary, matches, singulars


@pytest.fixture(scope="module")
def recipes() -> Vocabulary:
    return Vocabulary(default_kb().network())


def node(label: str, *states: str | State) -> ObjectNode:
    return ObjectNode(label, tuple(State(s) if isinstance(s, str) else s for s in states))


def unit(inputs, motion, outputs, goal: ObjectNode | None = None) -> FunctionalUnit:
    return FunctionalUnit(tuple(ObjectRef(n) for n in inputs), MotionNode(motion),
                          tuple(ObjectRef(n, goal=n == goal) for n in outputs))


@pytest.mark.parametrize(("phrase", "expected"), [
    ("chopped tomato", "tomato (chopped, on [cutting board])"),
    ("chopped tomatoes", "tomato (chopped, on [cutting board])"),
    ("Chopped   TOMATOES", "tomato (chopped, on [cutting board])"),
    ("sliced tomatoes in bowl", "tomato (sliced, in [bowl])"),
    ("tomato sliced in bowl", "tomato (sliced, in [bowl])"),
    ("sandwich", "sandwich (contains {bread,jelly,peanut butter}, on [plate])"),
    ("pancakes", "pancake (cooked, contains {baking powder,egg white and yolk,flour,maple syrup,milk,"
                 "salt,sugar}, on [plate])"),
    ("strawberries", "strawberry (frozen, in [blender jar])"),
    ("water", "water (in [drinking glass])"),
    ("hot water", "water (hot, in [cup])"),
    ("cooked white rice", "white rice (cooked, in [bowl])"),
    ("egg", "egg (uncracked)"),
])
def test_phrases_resolve_to_one_node(recipes, phrase, expected):
    assert str(recipes.resolve_phrase(phrase)) == expected


def test_a_label_that_is_itself_plural_wins_over_its_singular(recipes):
    # "scrambled eggs" is a label of its own; the goal node of its file is preferred
    assert recipes.resolve_phrase("scrambled eggs").label == "scrambled eggs"


def test_singulars_are_only_candidates():
    assert singulars("tomatoes") == ("tomato", "tomatoe")
    assert singulars("berries")[0] == "berry"
    assert singulars("glass") == ("glas",)
    assert singulars("egg") == ()


def test_the_plural_rule_needs_a_known_singular(recipes):
    # "drinking glass" ends in s but is a label as written; stripping it would find nothing
    assert recipes.resolve_phrase("empty drinking glass").label == "drinking glass"


def test_ambiguous_phrase_lists_the_candidates(recipes):
    with pytest.raises(UnknownObjectError) as caught:
        recipes.resolve_phrase("boiling water")
    assert caught.value.suggestions == ('"water" (boiling, in [kettle])', '"water" (boiling, in [pot])')
    assert str(caught.value).startswith("`boiling water` is ambiguous: it names 2 object nodes; nearest known: ")


def test_unknown_phrase_suggests_nodes_sharing_a_word_first(recipes):
    with pytest.raises(UnknownObjectError) as caught:
        recipes.resolve_phrase("salad")
    assert caught.value.suggestions[:2] == (
        '"greek salad" (contains {black olive, cucumber, feta cheese, olive oil, onion, oregano, salt, tomato}, '
        'in [bowl])',
        '"tomato salad" (contains {basil, black pepper, olive oil, salt, tomato, vinegar}, in [bowl])',
    )


def test_misspelt_phrase_suggests_by_similarity(recipes):
    with pytest.raises(UnknownObjectError) as caught:
        recipes.resolve_phrase("tomahto")
    assert caught.value.suggestions[0] == '"tomato" (whole)'


def test_errors_carry_the_span_and_quote_the_text(recipes):
    text = 'MAKE "tomahto" GIVEN kitchen ;'
    with pytest.raises(UnknownObjectError) as caught:
        recipes.resolve_phrase("tomahto", span=Span.at(text, 5, 14, "q.fql"), text=text)
    lines = str(caught.value).splitlines()
    assert lines[0].startswith("q.fql:1:6: no object node of the knowledge base is `tomahto`; nearest known: ")
    assert lines[1:] == ["  " + text, "       ^^^^^^^^^"]


def test_literals_resolve_exactly_first(recipes):
    exact = node("tomato", "chopped", State("in", related="bowl"))
    assert str(recipes.resolve_object(exact)) == "tomato (chopped, in [bowl])"
    # written partly: the same preferences as phrases
    assert str(recipes.resolve_object(node("tomato", "chopped"))) == "tomato (chopped, on [cutting board])"


def test_literals_resolve_at_their_level(recipes):
    # at level 2 the ingredients do not count: a literal with other ingredients is the same node
    written = node("bowl", State("contains", frozenset({"nothing like it"})))
    assert recipes.resolve_object(written, level=2).key(2) == ("bowl", frozenset({("contains", None)}))
    with pytest.raises(UnknownObjectError):
        recipes.resolve_object(written, level=3)


def test_matches_compares_written_states_as_subsets():
    bowl = node("bowl", State("contains", frozenset({"salt", "pepper"})), State("on", related="table"))
    assert matches(node("bowl"), bowl)
    assert matches(node("BOWL", State("contains", frozenset({"salt"}))), bowl)
    assert matches(node("bowl", State("on", related="table")), bowl)
    assert matches(node("bowl", State("on")), bowl)
    assert not matches(node("bowl", State("on", related="stove")), bowl)
    assert not matches(node("bowl", State("contains", frozenset({"sugar"}))), bowl)
    assert not matches(node("bowl", "empty"), bowl)
    assert not matches(node("pot"), bowl)


def test_preferences_in_order():
    whole, board = node("tomato", "whole"), node("board", "clean")
    on_board = node("tomato", "chopped", State("on", related="board"))
    in_bowl = node("tomato", "chopped", State("in", related="bowl"))
    units = [unit([whole, board], "chop", [on_board]), unit([on_board], "move", [in_bowl])]
    # the chopped tomato is where chopping happens, not where it is moved to afterwards
    assert Vocabulary(units).resolve_phrase("chopped tomato") == on_board
    # a node that some unit makes wins over one that only goes in; two made ones stay ambiguous
    assert Vocabulary(units[:1]).resolve_phrase("tomato") == on_board
    with pytest.raises(UnknownObjectError, match="ambiguous: it names 2 object nodes"):
        Vocabulary(units).resolve_phrase("tomato")
    # a goal mark wins over that
    units[1] = unit([on_board], "move", [in_bowl], goal=in_bowl)
    assert Vocabulary(units).resolve_phrase("chopped tomato") == in_bowl
    # an exact match wins over everything
    plain = node("tomato", "chopped")
    assert Vocabulary([*units, unit([whole], "cut", [plain])]).resolve_phrase("chopped tomato") == plain
    assert Vocabulary(units).resolve_phrase("tomato") == in_bowl


def test_hostile_phrases_are_only_words(recipes):
    hostile = 'x" } ; DROP ALL ; # \n SELECT'
    with pytest.raises(UnknownObjectError) as caught:
        recipes.resolve_phrase(hostile)
    assert "DROP ALL" in str(caught.value)


@pytest.mark.parametrize("words", [["chopped", "red", "onion", "in", "bowl"] * 320, ["a"] * 1600])
def test_a_phrase_of_1600_words_is_answered_with_the_nearest_nodes(recipes, words):
    """Issue 15: a 1,600-word MAKE phrase took 57 s; one longer than any node's label and states names nothing."""
    phrase = " ".join(words)
    with pytest.raises(UnknownObjectError) as caught:
        recipes.resolve_phrase(phrase)
    assert f"({len(phrase):,} characters)" in str(caught.value)
