"""Retrieval with substitutes: a similar kitchen item stands for a missing one, only when needed."""

from __future__ import annotations

import pytest

from foonql.algorithms import (
    TaskTreeRetriever,
    build_index,
    kitchen_substitutes,
    retrieve_with_substitutes,
    tree_leaves,
)
from foonql.errors import NoTaskTreeError
from foonql.formats import parse_foon
from foonql.model import ObjectNode, State

SOUP = ("O1\tspoon\t1\nS1\tclean\nO2\tpot\t0\nS2\tcontains\t{water}\nM1\tstir\n"
        "O1\tspoon\t1\nS3\tdirty\nO2\tpot\t0\nS4\tstirred\n//\n"
        "O2\tpot\t0\nS4\tstirred\nO3\tbowl\t0\nS5\tempty\nM2\tpour\nO3\tbowl\t0\nS6\tcontains\t{soup}\n//\n"
        "O1\tspoon\t1\nS3\tdirty\nM3\twash\nO1\tspoon\t1\nS1\tclean\n//\n")
SIMILAR = {"spoon": [("teaspoon", 0.95), ("ladle", 0.82)], "bowl": [("cup", 0.85)]}


def node(text):
    """``label (state, state {a,b})`` written as in tests, for short."""
    label, _, rest = text.replace('"', "").partition(" (")
    states = []
    for part in filter(None, rest.rstrip(")").split(", ")):
        name, _, items = part.partition(" {")
        states.append(State(name, frozenset(items.rstrip("}").split(",")) if items else frozenset()))
    return ObjectNode(label, tuple(states))


def similar(label):
    return SIMILAR.get(label, [])


@pytest.fixture()
def index():
    return build_index(parse_foon(SOUP, "soup.txt").units)


def test_a_kitchen_item_stands_for_a_missing_node_in_the_same_states(index):
    kitchen = {node('"ladle" (clean)'), node('"teaspoon" (dirty)'), node('"pot" (contains {water})'),
               node('"bowl" (empty)')}
    found = kitchen_substitutes(index, kitchen, similar)
    spoon = found[node('"spoon" (clean)').key()]
    assert (str(spoon.needed), str(spoon.used), spoon.score) == ("spoon (clean)", "ladle (clean)", 0.82)
    assert node('"bowl" (empty)').key() not in found  # the kitchen has it


def test_substitutes_are_used_only_when_the_kitchen_cannot_make_the_goal(index):
    goal = node('"bowl" (contains {soup})')
    full = frozenset({node('"spoon" (clean)'), node('"ladle" (clean)'), node('"pot" (contains {water})'),
                      node('"bowl" (empty)')})
    lacking = full - {node('"spoon" (clean)')}

    def retriever(kitchen):
        return TaskTreeRetriever(index, kitchen)

    plain = retrieve_with_substitutes(goal, full, "optimal", retriever, kitchen_substitutes(index, full, similar))
    assert plain.substitutions == () and len(plain.tree) == 2
    offered = kitchen_substitutes(index, lacking, similar)
    result = retrieve_with_substitutes(goal, lacking, "optimal", retriever, offered)
    assert [(str(s.needed), str(s.used)) for s in result.substitutions] == [("spoon (clean)", "ladle (clean)")]
    assert [str(leaf) for leaf in tree_leaves(result.tree, {n.key() for n in lacking})] == ["spoon (clean)"]
    with pytest.raises(NoTaskTreeError, match="no task tree makes bowl"):
        retrieve_with_substitutes(goal, lacking, "optimal", retriever, {})


def test_a_substitute_the_tree_does_not_need_is_dropped(index):
    goal = node('"bowl" (contains {soup})')
    # the kitchen lacks a bowl (a cup stands for it) and a clean spoon, which it can wash
    kitchen = frozenset({node('"spoon" (dirty)'), node('"ladle" (clean)'), node('"pot" (contains {water})'),
                         node('"cup" (empty)')})
    offered = kitchen_substitutes(index, kitchen, similar)
    assert {str(item.used) for item in offered.values()} == {"cup (empty)", "ladle (clean)"}
    result = retrieve_with_substitutes(goal, kitchen, "optimal", lambda k: TaskTreeRetriever(index, k), offered)
    assert [str(s.used) for s in result.substitutions] == ["cup (empty)"]
    assert [unit.motion.motion_type for unit in result.tree.units] == ["wash", "stir", "pour"]
