"""Property tests over random (often cyclic) networks and kitchens, against brute force."""

from __future__ import annotations

import pytest
from hypothesis import given, settings
from hypothesis import strategies as st
from tests.algorithms.delete_free_ilp import ilp_min_set_cost
from tests.algorithms.retrieval_networks import (
    brute_force_min_set_cost,
    closure,
    layered_networks,
    random_networks,
    retrieve_each_way,
    set_cover_networks,
    unit_weight,
    value_iteration,
)

from foonql.algorithms import TaskTreeRetriever, build_index
from foonql.algorithms._lmcut import landmark_cuts
from foonql.algorithms._unreachable import explain_unreachable
from foonql.errors import NoTaskTreeError
from foonql.model import validate_task_tree

EXAMPLES = settings(max_examples=150, deadline=None)
NETWORKS = st.one_of(random_networks(), layered_networks(), set_cover_networks())


def _retrieve_all(units, kitchen, goal, costs, **options):
    retriever = TaskTreeRetriever(build_index(units), kitchen, cost=costs, **options)
    return retriever, retrieve_each_way(retriever, goal)


@EXAMPLES
@given(NETWORKS)
def test_every_tree_is_valid_and_found_exactly_when_one_exists(case):
    units, kitchen, goal, costs = case
    reachable = goal.key() in closure(kitchen, units)
    _, results = _retrieve_all(units, kitchen, goal, costs)
    for strategy, result in results.items():
        assert isinstance(result, NoTaskTreeError) != reachable, strategy
        if reachable:
            validate_task_tree(result)
            assert set(result.units) <= set(units)
            assert result.cost == sum(unit_weight(step, costs) for step in result.units)


@EXAMPLES
@given(NETWORKS)
def test_optimal_is_the_minimum_set_cost(case):
    units, kitchen, goal, costs = case
    _, results = _retrieve_all(units, kitchen, goal, costs)
    optimum = brute_force_min_set_cost(units, kitchen, goal, costs)
    if optimum is None:
        return
    optimal = results["optimal"]
    assert optimal.proven_optimal
    assert optimal.cost == optimum <= min(results["paper"].cost, results["knuth"].cost)
    _, with_landmarks = _retrieve_all(units, kitchen, goal, costs, quick_node_limit=1)
    assert with_landmarks["optimal"].cost == optimum
    assert with_landmarks["optimal"].lower_bound <= optimum + 1e-9


@EXAMPLES
@given(NETWORKS)
def test_the_landmark_cut_bound_never_exceeds_the_optimum(case):
    units, kitchen, goal, costs = case
    retriever = TaskTreeRetriever(build_index(units), kitchen, cost=costs)
    goal_id = retriever.index.object_id(goal)
    if goal_id is None or goal.key() in {item.key() for item in kitchen}:
        return
    every_unit = range(len(retriever.index.units))
    bound = landmark_cuts(retriever.index, goal_id, retriever.kitchen_ids,
                          retriever.weights, set(every_unit)).bound
    optimum = brute_force_min_set_cost(units, kitchen, goal, costs)
    if optimum is None:
        assert bound == float("inf")
    else:
        assert bound <= optimum + 1e-9


@EXAMPLES
@given(NETWORKS)
def test_past_the_node_limit_the_integer_program_finds_the_minimum(case):
    """Without it, the search cut short still returns a valid tree, never below the optimum."""
    units, kitchen, goal, costs = case
    optimum = brute_force_min_set_cost(units, kitchen, goal, costs)
    if optimum is None:
        return
    _, results = _retrieve_all(units, kitchen, goal, costs, node_limit=1, exact_time_limit=0.0)
    validate_task_tree(results["optimal"])
    assert optimum <= results["optimal"].cost <= min(results["paper"].cost, results["knuth"].cost)
    _, results = _retrieve_all(units, kitchen, goal, costs, node_limit=1, quick_node_limit=1)
    tree = results["optimal"]
    validate_task_tree(tree)
    assert tree.proven_optimal
    assert tree.cost == pytest.approx(optimum) and tree.lower_bound == pytest.approx(optimum)


@EXAMPLES
@given(NETWORKS)
def test_knuth_computes_the_minimum_derivation_cost(case):
    units, kitchen, goal, costs = case
    retriever, results = _retrieve_all(units, kitchen, goal, costs)
    expected = value_iteration(units, kitchen, costs)
    index = retriever.index
    computed = {index.nodes[item].key(): value
                for item, value in retriever.derivations.cost.items()}
    in_network = {key: value for key, value in expected.items() if key in index.ids}
    assert computed == pytest.approx(in_network)
    tree = results["knuth"]
    if goal.key() in expected and not isinstance(tree, NoTaskTreeError):
        assert tree.cost <= expected[goal.key()]


@EXAMPLES
@given(NETWORKS)
def test_unreachable_goals_come_with_working_additions(case):
    units, kitchen, goal, costs = case
    if goal.key() in closure(kitchen, units):
        return
    retriever, results = _retrieve_all(units, kitchen, goal, costs)
    error = results["optimal"]
    assert isinstance(error, NoTaskTreeError)
    assert goal.key() in closure(kitchen | set(error.additions), units)
    assert goal.key() in closure(kitchen | set(error.missing), units)
    assert set(error.additions) <= set(error.missing)
    goal_id = retriever.index.object_id(goal)
    if goal_id is None:
        assert error.additions == (goal,)
        return
    blockage = explain_unreachable(retriever.index, goal_id, retriever.reachability)
    assert blockage.exact
    assert len(error.additions) == _fewest_additions(units, kitchen, goal)


def _fewest_additions(units, kitchen, goal) -> int:
    """Brute force over the candidates documented in explain_unreachable."""
    from itertools import combinations

    made = closure(kitchen, units)
    cone, frontier = set(), [goal]
    while frontier:
        item = frontier.pop()
        if item.key() in made or item in cone:
            continue
        cone.add(item)
        for candidate in units:
            if item in candidate.products():
                frontier.extend(candidate.input_nodes)
    raw = [item for item in cone if not any(item in candidate.products() for candidate in units)]
    if goal.key() in closure(kitchen | set(raw), units):
        candidates = raw
    else:
        candidates = [item for item in cone if item != goal]
    for size in range(len(candidates) + 1):
        for subset in combinations(candidates, size):
            if goal.key() in closure(kitchen | set(subset), units):
                return size
    raise AssertionError("no additions make the goal")


@settings(max_examples=60, deadline=None)
@given(NETWORKS)
def test_the_integer_program_oracle_agrees_with_brute_force(case):
    """The oracle of the FOON-111 optimality test, checked where brute force can still answer."""
    units, kitchen, goal, costs = case
    expected = brute_force_min_set_cost(units, kitchen, goal, costs)
    assert ilp_min_set_cost(units, set(kitchen), goal, cost=lambda each: unit_weight(each, costs)) == expected
