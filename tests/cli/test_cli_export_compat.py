"""``foonql export`` to the reference tools' JSON and to PDDL for a goal and a kitchen."""

from __future__ import annotations

import json

import pytest

from foonql.cli import main
from foonql.formats import read_subgraph
from foonql.formats.pddl import parse_pddl_plan, pddl_for_goal
from foonql.kb import default_kb
from foonql.algorithms import build_index, default_kitchen


def test_export_writes_the_reference_json_with_a_json_suffix(tmp_path, capsys):
    target = tmp_path / "kb.json"
    assert main(["export", "--format", "foon-json", "-o", str(target)]) == 0
    assert list(json.loads(target.read_text(encoding="utf-8"))) == ["functional_units"]
    assert len(read_subgraph(target).units) == len(default_kb().network())


def test_export_pddl_writes_a_domain_and_a_problem_into_a_folder(tmp_path, capsys):
    assert main(["export", "--goal", "sandwich", "-o", str(tmp_path / "pddl" / "pbj.pddl")]) == 0
    err = capsys.readouterr().err
    assert err.startswith(f"wrote {tmp_path / 'pddl' / 'pbj_domain.pddl'} (6 operators) and "
                          f"{tmp_path / 'pddl' / 'pbj_problem.pddl'} (8 kitchen objects)")
    assert err.rstrip().endswith("for sandwich (contains {bread,jelly,peanut butter}, on [plate])")
    domain = (tmp_path / "pddl" / "pbj_domain.pddl").read_text(encoding="utf-8")
    assert domain.count("(:action ") == 6


def test_export_pddl_with_a_kitchen_file_that_cannot_make_the_goal_warns(tmp_path, capsys):
    kitchen = tmp_path / "kitchen.txt"
    kitchen.write_text("O\tplate\t0\nS\tempty\n", encoding="utf-8")
    assert main(["export", "--goal", "sandwich", "--kitchen", str(kitchen), "-o", str(tmp_path / "a.pddl")]) == 0
    assert capsys.readouterr().err.splitlines()[-1] == "warning: the kitchen cannot make the goal: the problem has no plan"
    problem = (tmp_path / "a_problem.pddl").read_text(encoding="utf-8")
    assert problem.count("(is_available ") == 1   # only the goal


@pytest.mark.parametrize("argv, message", [
    (["--format", "pddl", "-o", "x"], "foonql: --format pddl needs --goal PHRASE: the object to make, as MAKE names it"),
    (["--format", "pddl", "--goal", "sandwich", "-o", "-"],
     "foonql: --format pddl writes two files (a domain and a problem); give -o NAME.pddl"),
])
def test_export_pddl_says_what_it_needs(argv, message, capsys, tmp_path, monkeypatch):
    monkeypatch.chdir(tmp_path)
    assert main(["export", *argv]) == 1
    assert capsys.readouterr().err.strip() == message


def test_the_pddl_plan_of_the_recipes_sandwich_is_the_optimal_tree(tmp_path):
    planner = pytest.importorskip("pyperplan.planner", reason="pyperplan (the test extra) is not installed")
    assert main(["export", "--goal", "sandwich", "-o", str(tmp_path / "pbj.pddl")]) == 0
    plan = planner.search_plan(str(tmp_path / "pbj_domain.pddl"), str(tmp_path / "pbj_problem.pddl"),
                               planner.SEARCHES["astar"], planner.HEURISTICS["lmcut"])
    network = default_kb().network()
    index = build_index(network)
    goal = next(node for node in index.nodes if str(node).startswith("sandwich (contains {bread,jelly"))
    task = pddl_for_goal(index, goal, default_kitchen(index), goal.label)
    units = parse_pddl_plan("\n".join(op.name for op in plan), task)
    assert [str(unit.motion) for unit in units][-1] == "pick-and-place" and len(units) == 6
