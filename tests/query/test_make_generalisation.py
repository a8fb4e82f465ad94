"""MAKE ... WITH GENERALISATION: FOON-GEN from FoonQL, a generic tree mapped back to the kitchen, and saying so."""

from __future__ import annotations

import json

import pytest

import foonql
from foonql.errors import FoonFormatError, QuerySyntaxError
from foonql.normalize.wordnet import wordnet_source
from foonql.query import Session, parse_query

SALAD = """O1\tcarrot\t1\nS1\twhole\nO2\tknife\t1\nS2\tclean\nM1\tslice\t0:00\t0:10
O1\tcarrot\t0\nS3\tsliced\nO2\tknife\t0\nS2\tclean\n//
O1\tcarrot\t1\nS3\tsliced\nO3\tbowl\t0\nS4\tempty\nM2\tpour\t0:10\t0:20
O3\tbowl\t0\nS5\tcontains\t{carrot}\n//
O3\tbowl\t0\nS5\tcontains\t{carrot}\nO4\tsalt\t1\nS6\tgranulated\nM3\tmix\t0:20\t0:30
O5\tsalad\t0\t!\nS7\tmixed\nS8\tcontains\t{carrot,salt}\n//
"""
KITCHEN = 'KITCHEN mine = { "zucchini" (whole), "knife" (clean), "bowl" (empty), "salt" (granulated) } ;\n'
GOAL = '"salad" (mixed, contains {carrot, salt})'


@pytest.fixture
def session(tmp_path):
    (tmp_path / "salad.txt").write_text(SALAD)
    (tmp_path / "categories.tsv").write_text("carrot\tvegetable\tvegetable.n.01\nzucchini\tvegetable\n")
    kb = foonql.open_kb()
    foonql.load(kb, [tmp_path / "salad.txt"])
    return Session(kb, base_dir=tmp_path, categories=tmp_path / "categories.tsv")


def test_with_generalisation_parses_in_either_spelling_after_using():
    first, second, plain = parse_query(f'MAKE "x" GIVEN kitchen USING paper WITH GENERALISATION AT LEVEL 2 ;'
                                       f'SIMULATE MAKE "x" GIVEN kitchen WITH generalization SEED 3 ;'
                                       f'MAKE "x" GIVEN kitchen ;').statements
    assert first.network == "generalisation" and first.strategy == "paper" and first.level == 2
    assert second.make.network == "generalization" and second.seed == 3
    assert plain.network is None
    with pytest.raises(QuerySyntaxError) as caught:
        parse_query('MAKE "x" GIVEN kitchen WITH spices ;', "q.fql")
    assert str(caught.value).splitlines()[0] == (
        "q.fql:1:29: expected `expansion`, `generalisation` or `generalization` after `WITH`, found `spices`")


def test_a_missing_object_is_stood_for_by_one_of_its_category_and_the_result_says_so(session):
    plain, generalised = session.run(f"{KITCHEN}MAKE {GOAL} GIVEN mine ;\n"
                                     f"MAKE {GOAL} GIVEN mine WITH GENERALISATION ;")[1:]
    assert not plain.found and [str(node) for node in plain.missing] == ["carrot (whole)"]
    assert generalised.found and generalised.generalisation is not None
    assert generalised.to_text().splitlines() == [
        f"MAKE {GOAL} GIVEN mine USING optimal WITH generalisation: found by generalisation, 3 steps, "
        "cost 3, proven optimal",
        '  makes "salad" (mixed, contains {salt, zucchini}) for the goal asked; categories from '
        "categories.tsv; substituted: zucchini as vegetable (for carrot)",
        "  1. slice zucchini (whole) with knife -> zucchini (sliced)   "
        "[zucchini as vegetable (for carrot)]",
        "  2. pour zucchini (sliced) with bowl -> bowl (contains {zucchini})   [zucchini as vegetable (for carrot)]",
        "  3. mix salt (granulated) with bowl -> salad (mixed, contains {salt,zucchini})   "
        "[zucchini as vegetable (for carrot)]"]
    data = json.loads(json.dumps(generalised.to_json()))
    found = data["generalisation"]
    assert found["same_goal"] is False and found["categories"] == "categories.tsv"
    assert found["goal_made"]["ingredients"] == ["salt", "zucchini"]
    assert found["goal_asked"]["ingredients"] == ["carrot", "salt"]
    assert found["stood_for"] == [{"label": "zucchini", "category": "vegetable", "replaces": ["carrot"]}]
    assert found["steps"][1] == found["stood_for"]
    assert found["generic_units"][0]["inputs"][0]["label"] == "vegetable"
    assert [unit["inputs"][0]["label"] for unit in data["units"]] == ["zucchini", "zucchini", "bowl"]
    assert plain.to_json().get("generalisation", "absent") == "absent"


def test_a_kitchen_with_the_recipes_objects_needs_no_generalisation(session):
    result = session.run(f'MAKE {GOAL} GIVEN kitchen WITH GENERALISATION ;')[0]
    assert result.found and result.generalisation is None
    assert result.to_text().splitlines()[0].endswith("WITH generalisation: found, 3 steps, cost 3, proven optimal")
    assert result.to_json()["generalisation"] is None


def test_without_a_generic_tree_either_the_result_says_so(session):
    result = session.run(f'KITCHEN bare = {{ "knife" (clean) }} ; MAKE {GOAL} GIVEN bare WITH GENERALISATION ;')[1]
    assert not result.found
    assert result.to_text().splitlines()[-1] == (
        "  nor over the network compressed by object categories (WITH GENERALISATION)")


def test_a_bad_categories_file_stops_the_session_before_it_runs(tmp_path):
    (tmp_path / "bad.tsv").write_text("carrot\n")
    with pytest.raises(FoonFormatError) as caught:
        Session(categories=tmp_path / "bad.tsv")
    assert str(caught.value).splitlines()[0] == (
        "bad.tsv:1:7: expected 2 or 3 fields separated by tabs (label, category, synset), found 1")


@pytest.mark.skipif(not (wordnet_source() / "data.noun").exists(), reason="WordNet data not installed")
def test_on_foon111_a_kitchen_without_the_jelly_jar_makes_the_sandwich_with_a_blender_jar():
    session = Session(foonql.open_kb("foon-111"))
    kitchen = 'KITCHEN mine = kitchen - { "jar" (contains {jelly}) } + { "blender jar" (contains {jelly}) } ;\n'
    goal = '"sandwich" (contains {jelly, peanut butter}, on [plate])'
    plain, found = session.run(f"{kitchen}MAKE {goal} GIVEN mine ; MAKE {goal} GIVEN mine WITH GENERALISATION ;")[1:]
    assert not plain.found and [str(node) for node in plain.missing] == ["jar (contains {jelly})"]
    assert found.found and found.generalisation.same_goal
    assert "blender jar as vessel (for jar)" in map(str, found.generalisation.substitutions)
    assert found.task_tree.goal == plain.goal
    foonql_tree = found.task_tree
    assert any(node.label == "blender jar" for unit in foonql_tree.units for node in unit.input_nodes)


def test_show_sources_names_the_annotated_unit_each_generalised_step_was_mapped_from(session):
    result = session.run(f"{KITCHEN}SHOW SOURCES OF MAKE {GOAL} GIVEN mine WITH GENERALISATION ;")[1]
    lines = result.to_text().splitlines()
    assert lines[1:4] == ["  1. slice zucchini (whole) with knife -> zucchini (sliced)",
                          "     generalised from: slice carrot (whole) with knife -> carrot (sliced)",
                          "     annotated in salad.txt"]
    step = result.to_json()["steps"][0]
    assert step["generalised_from"]["inputs"][0]["label"] == "carrot"
    assert step["sources"] == [{"file": "salad.txt", "videos": []}]
