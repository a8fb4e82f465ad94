"""The integer program behind ``optimal`` where the branch and bound stops at its node limit."""

from __future__ import annotations

import pytest
from tests.algorithms.delete_free_ilp import ilp_min_set_cost
from tests.algorithms.test_retrieval_foon111 import HARD_GOALS, merged  # noqa: F401 (a fixture)

import foonql.algorithms.retrieval as retrieval
from foonql.algorithms import TaskTreeRetriever, build_index
from foonql.model import validate_task_tree


@pytest.fixture
def integer_programs(monkeypatch):
    """Each call of the integer program: whether it proved its tree."""
    calls = []
    solve = retrieval.integer_program_order

    def spy(*args, **kwargs):
        found = solve(*args, **kwargs)
        calls.append(found.proven)
        return found

    monkeypatch.setattr(retrieval, "integer_program_order", spy)
    return calls


def test_on_foon111s_hardest_goals_it_proves_what_the_search_proves(merged, integer_programs):  # noqa: F811
    index, _ = merged
    searched = TaskTreeRetriever(index)
    solved = TaskTreeRetriever(index, node_limit=1, quick_node_limit=1)
    for goal in (node for node in index.nodes if str(node) in HARD_GOALS):
        expected, tree = searched.retrieve(goal), solved.retrieve(goal)
        validate_task_tree(tree)
        assert expected.proven_optimal and tree.proven_optimal
        assert tree.cost == tree.lower_bound == expected.cost
    assert len(integer_programs) >= 3 and all(integer_programs)  # one is settled by its LM-cut bound


@pytest.mark.slow
@pytest.mark.parametrize("number", [49, 95])
def test_a_generated_worst_case_goal_gets_the_integer_programs_optimum(number, integer_programs):
    """Generated networks refitted to FOON-111 defeat the search (bound 43, tree 54 for goal 49)."""
    from benchmarks.generate_network import generate_network

    units, goals = generate_network(2_000, 0)
    index = build_index(units)
    retriever = TaskTreeRetriever(index)
    tree = retriever.retrieve(goals[number], "optimal")
    validate_task_tree(tree)
    assert integer_programs == [True]
    assert tree.proven_optimal
    assert tree.cost == ilp_min_set_cost(list(index.units), set(retriever.kitchen), goals[number])
