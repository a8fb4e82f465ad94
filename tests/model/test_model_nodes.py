"""Object nodes, states and motion nodes: normalisation and identity at the three levels."""

from __future__ import annotations

import pytest

from foonql.model import MotionNode, ObjectNode, State, check_level, normalize_label


def test_labels_are_trimmed_folded_and_case_folded():
    assert normalize_label("  Mixing \t Bowl ") == "mixing bowl"
    assert ObjectNode(" Tomato ").label == "tomato"
    assert MotionNode("Pick-and-Place ").motion_type == "pick-and-place"


def test_ingredients_are_a_set_without_empty_entries():
    state = State("contains", ("salt", " Salt", "", " black pepper "))
    assert state.ingredients == frozenset({"salt", "black pepper"})
    assert str(state) == "contains {black pepper,salt}"


def test_related_object():
    assert str(State("in", related=" Bowl")) == "in [bowl]"
    assert State("in", related="bowl") != State("in", related="pot")


def test_states_compare_as_sets_and_keep_their_order():
    a = ObjectNode("egg", (State("whole"), State("in", related="carton"), State("whole")))
    b = ObjectNode("egg", (State("in", related="carton"), State("whole")))
    assert a == b and hash(a) == hash(b)
    assert [s.label for s in a.states] == ["whole", "in"]


def test_identity_at_each_level():
    chopped_bowl = ObjectNode("onion", (State("chopped"), State("in", related="bowl")))
    chopped_pan = ObjectNode("onion", (State("chopped"), State("in", related="pan")))
    sliced = ObjectNode("onion", (State("sliced"),))
    salted_bowl = ObjectNode("onion", (State("chopped", {"salt"}), State("in", related="bowl")))
    assert chopped_bowl.key(1) == sliced.key(1)
    # level 2 keeps related objects and drops ingredients, as the reference tools' level 2 does
    assert chopped_bowl.key(2) == salted_bowl.key(2) != chopped_pan.key(2) != sliced.key(2)
    assert chopped_bowl.key(3) != chopped_pan.key(3) and chopped_bowl.key(3) != salted_bowl.key(3)


def test_ids_are_not_identity():
    assert ObjectNode("egg", (State("whole", state_id=1),), 5) == ObjectNode("egg", (State("whole", state_id=9),), 7)


def test_ingredients_of_all_states():
    node = ObjectNode("bowl", (State("contains", {"salt"}), State("seasoned", {"pepper"})))
    assert node.ingredients == {"salt", "pepper"}


@pytest.mark.parametrize("level", [0, 4, "3"])
def test_bad_level(level):
    with pytest.raises(ValueError, match="hierarchy level"):
        check_level(level)
