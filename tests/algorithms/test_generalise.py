"""FOON-GEN: the compressed network, retrieval over it, and each generic step mapped back to the kitchen."""

from __future__ import annotations

import pytest
from tests.conftest import foon111_files

from foonql.algorithms import GeneralisedRetriever, TaskTreeRetriever, build_index, compress_network, default_kitchen
from foonql.algorithms.generalise import StoodFor
from foonql.errors import NoTaskTreeError
from foonql.formats import read_foon
from foonql.model import FoonNetwork, FunctionalUnit, MotionNode, ObjectNode, ObjectRef, State, validate_task_tree

CATEGORIES = {"carrot": "vegetable", "zucchini": "vegetable", "onion": "vegetable",
              "bowl": "vessel", "mixing bowl": "vessel"}


def node(label, *states, ingredients=(), related=None):
    found = [State(state) for state in states]
    if ingredients:
        found.append(State("contains", frozenset(ingredients)))
    if related:
        found.append(State("in", related=related))
    return ObjectNode(label, tuple(found))


def unit(motion, inputs, outputs):
    return FunctionalUnit(tuple(ObjectRef(each) for each in inputs), MotionNode(motion),
                          tuple(ObjectRef(each) for each in outputs), frozenset({"salad.txt"}))


KNIFE = node("knife", "clean")
BOWL = node("bowl", "empty")
SALT = node("salt", "granulated")
SALAD = node("salad", "mixed", ingredients={"carrot", "salt"})
CARROT_SALAD = [
    unit("slice", [node("carrot", "whole"), KNIFE], [node("carrot", "sliced"), KNIFE]),
    unit("pour", [node("carrot", "sliced"), BOWL], [node("bowl", ingredients={"carrot"})]),
    unit("mix", [node("bowl", ingredients={"carrot"}), SALT], [SALAD]),
]


def test_compression_replaces_labels_ingredients_and_containers_and_merges_equal_units():
    zucchini = [unit("slice", [node("zucchini", "whole"), KNIFE], [node("zucchini", "sliced"), KNIFE])]
    compressed = compress_network(CARROT_SALAD + zucchini, CATEGORIES)
    assert [str(each) for each in compressed.units] == [
        "vegetable (whole), knife (clean) -[slice]-> vegetable (sliced), knife (clean)",
        "vegetable (sliced), vessel (empty) -[pour]-> vessel (contains {vegetable})",
        "vessel (contains {vegetable}), salt (granulated) -[mix]-> salad (mixed, contains {salt,vegetable})"]
    assert [len(sources) for sources in compressed.sources] == [2, 1, 1]
    assert compressed.summary()["units"] == 4 and compressed.summary()["generic_units"] == 3


def test_a_generic_tree_is_mapped_back_to_what_the_kitchen_has():
    kitchen = {node("zucchini", "whole"), KNIFE, node("mixing bowl", "empty"), SALT}
    with pytest.raises(NoTaskTreeError):
        TaskTreeRetriever(build_index(CARROT_SALAD), kitchen).retrieve(SALAD)
    found = GeneralisedRetriever(compress_network(CARROT_SALAD, CATEGORIES), kitchen).retrieve(SALAD)
    assert [str(step) for step in found.tree.steps()] == [
        "1. slice zucchini (whole), knife (clean) -> zucchini (sliced), knife (clean)",
        "2. pour zucchini (sliced), mixing bowl (empty) -> mixing bowl (contains {zucchini})",
        "3. mix mixing bowl (contains {zucchini}), salt (granulated) -> salad (mixed, contains {salt,zucchini})"]
    validate_task_tree(found.tree)
    assert found.asked == SALAD and not found.same_goal
    assert found.stood_for == (StoodFor("mixing bowl", "vessel", ("bowl",)),
                               StoodFor("zucchini", "vegetable", ("carrot",)))
    assert found.substitutions == found.stood_for
    assert found.step_categories[0] == (StoodFor("zucchini", "vegetable", ("carrot",)),)
    assert str(found.step_categories[0][0]) == "zucchini as vegetable (for carrot)"
    assert [str(step) for step in found.generic.steps()][0] == (
        "1. slice vegetable (whole), knife (clean) -> vegetable (sliced), knife (clean)")


def test_the_recipes_own_object_is_taken_when_the_kitchen_has_it():
    kitchen = {node("zucchini", "whole"), node("carrot", "whole"), KNIFE, BOWL, SALT}
    found = GeneralisedRetriever(compress_network(CARROT_SALAD, CATEGORIES), kitchen).retrieve(SALAD)
    assert found.tree.units == tuple(CARROT_SALAD) and found.same_goal
    assert found.stood_for == (StoodFor("bowl", "vessel"), StoodFor("carrot", "vegetable"))
    assert found.substitutions == ()


def test_ingredients_of_one_category_follow_every_input_of_that_category():
    mix = [unit("mix", [node("carrot", "sliced"), node("bowl", ingredients={"onion"})],
                [node("salad", "mixed", ingredients={"onion", "carrot"})])]
    kitchen = {node("zucchini", "sliced"), node("bowl", ingredients={"onion"})}
    found = GeneralisedRetriever(compress_network(mix, CATEGORIES), kitchen).retrieve(mix[0].output_nodes[0])
    assert str(found.tree.goal) == "salad (mixed, contains {onion,zucchini})"


def test_compression_cannot_tell_one_ingredient_of_a_category_from_two():
    pour = [unit("pour", [node("carrot", "sliced"), node("bowl", ingredients={"onion"})],
                 [node("bowl", ingredients={"onion", "carrot"})])]
    kitchen = {node("zucchini", "sliced"), node("bowl", ingredients={"onion"})}
    found = GeneralisedRetriever(compress_network(pour, CATEGORIES), kitchen).retrieve(pour[0].output_nodes[0])
    assert found.tree.units == () and str(found.tree.goal) == "bowl (contains {onion})" and not found.same_goal


def test_without_a_generic_tree_the_error_names_generic_items():
    kitchen = {KNIFE, BOWL, SALT}
    with pytest.raises(NoTaskTreeError) as caught:
        GeneralisedRetriever(compress_network(CARROT_SALAD, CATEGORIES), kitchen).retrieve(SALAD)
    assert str(caught.value).startswith("over the compressed network (objects as their categories): ")
    assert [str(item) for item in caught.value.missing] == ["vegetable (whole)"]


def test_a_goal_the_kitchen_holds_as_another_member_of_its_category_takes_no_step():
    kitchen = {node("zucchini", "sliced")}
    found = GeneralisedRetriever(compress_network(CARROT_SALAD, CATEGORIES), kitchen).retrieve(
        node("carrot", "sliced"))
    assert found.tree.units == () and str(found.tree.goal) == "zucchini (sliced)"


@pytest.fixture(scope="module")
def foon111():
    network, goals = FoonNetwork(), []
    for path in foon111_files():
        subgraph = read_foon(path)
        network.add_all(subgraph.units)
        goals.extend(ref.node for each in subgraph.units for ref in each.outputs if ref.goal)
    return network, list(dict.fromkeys(goals))


def test_on_foon111_every_concrete_tree_has_a_generic_one_that_maps_back(foon111):
    network, goals = foon111
    categories = {"carrot": "vegetable", "zucchini": "vegetable", "onion": "vegetable", "tomato": "vegetable",
                  "potato": "vegetable", "bowl": "vessel", "mixing bowl": "vessel", "cup": "vessel"}
    compressed = compress_network(network.units, categories)
    assert (compressed.concrete_units, compressed.concrete_objects) == (2212, 3877)
    assert len(compressed) < 2212 and compressed.generic_objects < 3877
    index = build_index(network.units)
    kitchen = default_kitchen(index)
    concrete = TaskTreeRetriever(index, kitchen)
    generalised = GeneralisedRetriever(compressed, kitchen)
    made = 0
    for goal in goals:
        if index.object_id(goal) in concrete.reachability.available:
            made += 1
            assert generalised.reachable(goal)
        if generalised.reachable(goal):
            validate_task_tree(generalised.retrieve(goal, "paper").tree)
    assert made == 47


def test_the_trees_list_merges_what_a_label_replaced_in_every_step():
    found = GeneralisedRetriever(compress_network(CARROT_SALAD, CATEGORIES),
                                 {node("zucchini", "whole"), KNIFE, BOWL, SALT}).retrieve(SALAD)
    steps = ((StoodFor("zucchini", "vegetable", ("carrot",)),), (StoodFor("zucchini", "vegetable", ("onion",)),))
    merged = type(found)(found.tree, found.generic, found.asked, steps)
    assert merged.stood_for == (StoodFor("zucchini", "vegetable", ("carrot", "onion")),)
