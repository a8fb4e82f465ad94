"""EXPORT PDDL FOR MAKE ... TO ... : the statement added as docs/foonql.md's worked example."""

from __future__ import annotations

import pytest

from foonql.errors import UnknownObjectError
from foonql.query import Session, parse_query


def test_export_pddl_parses_into_its_node():
    node, = parse_query('EXPORT PDDL FOR MAKE "chopped tomato" GIVEN kitchen + { "knife" } AT LEVEL 2 '
                        'TO "out/tomato.pddl" ;').statements
    assert node.path == "out/tomato.pddl" and node.make.level == 2
    assert node.make.goal.text == "chopped tomato" and node.make.kitchen.operator == "+"


def test_export_pddl_writes_the_domain_and_the_problem(tmp_path):
    result, = Session(base_dir=tmp_path).run('EXPORT PDDL FOR MAKE "chopped tomato" GIVEN kitchen TO "out/tomato.pddl" ;')
    domain, problem = tmp_path / "out" / "tomato_domain.pddl", tmp_path / "out" / "tomato_problem.pddl"
    assert result.files == (str(domain), str(problem)) and result.solvable
    assert result.operators == 3 and "(:action" in domain.read_text(encoding="utf-8")
    assert result.to_json()["format"] == "pddl" and result.kind == "export"
    assert result.to_text().startswith(f"EXPORT pddl: wrote {domain} and {problem} (3 operators, ")


def test_export_pddl_resolves_the_goal_as_make_does(tmp_path):
    with pytest.raises(UnknownObjectError, match="no object node of the knowledge base is `nonesuch`"):
        Session(base_dir=tmp_path).run('EXPORT PDDL FOR MAKE "nonesuch" GIVEN kitchen TO "x.pddl" ;')
