"""PDDL export: one operator per unit; pyperplan's optimal plans are task trees as long as USING optimal's."""

from __future__ import annotations

import logging

import pytest

from foonql.algorithms import TaskTreeRetriever, build_index, default_kitchen
from foonql.errors import FoonFormatError, NoTaskTreeError
from foonql.formats import read_foon
from foonql.formats.pddl import (
    generate_pddl_domain,
    generate_pddl_problem,
    parse_pddl_plan,
    pddl_for_goal,
    read_pddl_plan,
    write_pddl,
)
from foonql.model import FoonNetwork, FunctionalUnit, MotionNode, ObjectNode, ObjectRef, State, validate_task_tree
from tests.conftest import foon111_files

WHOLE = ObjectNode("tomato", (State("whole"),))
CHOPPED = ObjectNode("tomato", (State("chopped"),))
KNIFE = ObjectNode("knife", (State("clean"),))
BOWL = ObjectNode("bowl", (State("contains", {"tomato"}),))
CHOP = FunctionalUnit((ObjectRef(WHOLE), ObjectRef(KNIFE)), MotionNode("chop"), (ObjectRef(CHOPPED), ObjectRef(KNIFE)))
POUR = FunctionalUnit((ObjectRef(CHOPPED),), MotionNode("pour"), (ObjectRef(BOWL),))
NOT_NEEDED = FunctionalUnit((ObjectRef(WHOLE),), MotionNode("slice"), (ObjectRef(ObjectNode("tomato", (State("sliced"),))),))


def test_each_unit_that_can_make_the_goal_is_one_operator():
    task = pddl_for_goal(build_index([CHOP, POUR, NOT_NEEDED]), BOWL, [WHOLE, KNIFE])
    domain = "\n".join(generate_pddl_domain(task))
    problem = "\n".join(generate_pddl_problem(task))
    assert list(task.actions) == ["u0_chop", "u1_pour"]
    assert task.preconditions == {"u0_chop": ("o0_tomato", "o1_knife"), "u1_pour": ("o2_tomato",)}
    assert task.effects == {"u0_chop": ("o2_tomato",), "u1_pour": ("o3_bowl",)}
    assert "  (:action u0_chop\n    ; tomato (whole), knife (clean) -[chop]-> tomato (chopped), knife (clean)" in domain
    assert "o3_bowl - object_node ; bowl (contains {tomato})" in domain
    assert "(:init\n    (is_available o0_tomato)\n    (is_available o1_knife)\n  )" in problem
    assert "(:goal (is_available o3_bowl))" in problem


def test_a_plan_reads_back_as_units_and_a_wrong_step_names_its_place(tmp_path):
    task = pddl_for_goal(build_index([CHOP, POUR]), BOWL, [WHOLE, KNIFE])
    (tmp_path / "plan").write_text("(u0_chop )\n(U1_POUR)\n; cost = 2 (unit cost)\n", encoding="utf-8")
    assert read_pddl_plan(tmp_path / "plan", task) == [CHOP, POUR]
    with pytest.raises(FoonFormatError) as caught:
        parse_pddl_plan("(u0_chop)\n(u9_stir)\n", task, "plan")
    assert str(caught.value).splitlines()[0] == "plan:2:2: expected an action of the domain foon, found 'u9_stir'"


def test_a_goal_nothing_makes_is_refused():
    with pytest.raises(NoTaskTreeError, match="no unit makes bowl"):
        pddl_for_goal(build_index([CHOP]), BOWL, [WHOLE, KNIFE])


def _plan(task, folder) -> list[FunctionalUnit]:
    planner = pytest.importorskip("pyperplan.planner", reason="pyperplan (the test extra) is not installed")
    domain, problem = write_pddl(task, folder)
    logging.disable(logging.INFO)
    try:
        plan = planner.search_plan(str(domain), str(problem), planner.SEARCHES["astar"], planner.HEURISTICS["lmcut"])
    finally:
        logging.disable(logging.NOTSET)
    assert plan is not None
    return parse_pddl_plan("\n".join(operator.name for operator in plan), task)


def test_pyperplan_plans_are_task_trees_as_long_as_the_optimal_ones_on_foon111_goals(foon111_dir, tmp_path):
    checked = 0
    for path in foon111_files():
        subgraph = read_foon(path)
        index = build_index(subgraph.units)
        kitchen = default_kitchen(index)
        retriever = TaskTreeRetriever(index, kitchen)
        for goal in dict.fromkeys(ref.node for unit in subgraph.units for ref in unit.outputs if ref.goal):
            try:
                tree = retriever.retrieve(goal, "optimal")
            except NoTaskTreeError:
                continue
            units = _plan(pddl_for_goal(index, goal, kitchen, path.stem), tmp_path / path.stem)
            validate_task_tree(units, kitchen, 3, goal)
            assert tree.proven_optimal and len(units) == len(tree.units), path.name
            checked += 1
        if checked >= 12:
            break
    assert checked >= 12


@pytest.mark.slow
def test_pyperplan_plans_on_the_merged_foon111(foon111_dir, tmp_path):
    network = FoonNetwork()
    for path in foon111_files():
        network.add_all(read_foon(path).units)
    index = build_index(network)
    kitchen = default_kitchen(index)
    goal = next(ref.node for unit in read_foon(foon111_files()[0]).units for ref in unit.outputs if ref.goal)
    task = pddl_for_goal(index, goal, kitchen)
    assert len(task.actions) > 1000
    units = _plan(task, tmp_path)
    validate_task_tree(units, kitchen, 3, goal)
    assert len(units) == len(TaskTreeRetriever(index, kitchen).retrieve(goal, "optimal").units) == 9
