"""Retrieval on the merged FOON-111, and agreement with the reference tools' own check."""

from __future__ import annotations


import pytest
from tests.conftest import foon111_files
from tests.algorithms.delete_free_ilp import ilp_min_set_cost
from tests.algorithms.retrieval_networks import retrieve_each_way

import foonql.algorithms.retrieval as retrieval
from foonql.algorithms import TaskTreeRetriever, build_index
from foonql.errors import NoTaskTreeError
from foonql.formats import read_foon
from foonql.model import FoonNetwork, validate_task_tree

@pytest.fixture(scope="module")
def merged(foon111_dir):
    """The 111 files merged into one network, and each file's goal nodes."""
    network, goals = FoonNetwork(), []
    for path in foon111_files():
        subgraph = read_foon(path)
        network.add_all(subgraph.units)
        goals.extend(ref.node for unit in subgraph.units for ref in unit.outputs if ref.goal)
    return build_index(network), list(dict.fromkeys(goals))


def test_every_file_goal_gets_a_valid_tree_or_an_explanation(merged):
    index, goals = merged
    retriever = TaskTreeRetriever(index, node_limit=2_000)
    found = 0
    for goal in goals:
        results = retrieve_each_way(retriever, goal)
        errors = [isinstance(result, NoTaskTreeError) for result in results.values()]
        assert len(set(errors)) == 1, goal
        if errors[0]:
            assert results["optimal"].additions
            continue
        found += 1
        for tree in results.values():
            validate_task_tree(tree)
        assert results["optimal"].cost <= min(results["paper"].cost, results["knuth"].cost)
    assert found == sum(index.object_id(goal) in retriever.reachability.available for goal in goals)
    assert 0 < found < len(goals)


HARD_GOALS = ("hamburger (contains {beef patty,lettuce,tomato}, on [plate])",
              "garlic rice (contains {cilantro,garlic,scallion}, in [pot])",
              "plate (contains {noodle})", "gyoza filling (in [dumpling])")


@pytest.mark.slow
@pytest.mark.parametrize("name", HARD_GOALS)
def test_optimal_costs_equal_an_integer_program_on_the_hardest_foon111_goals(merged, name):
    """The goals that hit the old search's node limit: our proven optimum is the ILP's optimum."""
    index, _ = merged
    retriever = TaskTreeRetriever(index)
    goal = next(node for node in index.nodes if str(node) == name)
    tree = retriever.retrieve(goal, "optimal")
    validate_task_tree(tree)
    assert tree.proven_optimal
    assert tree.cost == ilp_min_set_cost(list(index.units), set(retriever.kitchen), goal)


def test_lm_cut_on_each_goals_cone_gives_what_the_shared_task_gives(merged, monkeypatch):
    """Above 50,000 units each goal's LM-cut runs on its own cone (up to a quarter of the network): the same."""
    index, goals = merged
    shared = TaskTreeRetriever(index)
    assert shared.landmark_task is not None
    monkeypatch.setattr(retrieval, "_SHARED_TASK_UNITS", 0)
    monkeypatch.setattr(retrieval, "_WHOLE_TASK_SHARE", 1.0)
    per_cone = TaskTreeRetriever(index)
    assert per_cone.landmark_task is None
    reachable = [goal for goal in goals if index.object_id(goal) in shared.reachability.available]
    for goal in reachable + [node for node in index.nodes if str(node) in HARD_GOALS]:
        one, other = shared.retrieve(goal), per_cone.retrieve(goal)
        assert (one.cost, one.proven_optimal, one.lower_bound) == (other.cost, other.proven_optimal, other.lower_bound)
