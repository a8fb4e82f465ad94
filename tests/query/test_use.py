"""FoonQL does what a user types (issue 13): messages that paste back, bare multi-word states,
kitchen sets that add what they remove, blocked goals explained, names checked in SHOW."""

from __future__ import annotations

import pytest

from foonql.errors import CompileError, UnknownObjectError
from foonql.kb import open_kb
from foonql.query import Session, parse_object, parse_query, render_object
from foonql.query.resolve import object_node


@pytest.fixture(scope="module")
def foon111():
    return Session(open_kb("foon-111"))


@pytest.fixture
def recipes():
    return Session()


def test_every_foon111_node_printed_in_foonql_parses_back_to_itself(foon111):
    nodes = list(foon111.runtime.views.vocabulary().nodes.values())
    assert len(nodes) > 2000
    for node in nodes:
        text = render_object(node)
        assert object_node(parse_object(text)) == node, text
        assert object_node(parse_object(render_object(node, bare=False))) == node


def test_the_candidates_of_an_ambiguous_goal_paste_back(foon111):
    for goal in ("omelette", "salad", "rice"):
        with pytest.raises(UnknownObjectError) as caught:
            foon111.run(f'MAKE "{goal}" GIVEN kitchen ;')
        assert len(caught.value.suggestions) > 1
        for candidate in caught.value.suggestions:
            make, = foon111.run(f"MAKE {candidate} GIVEN kitchen ;")  # resolves to exactly that node
            assert render_object(make.goal) == candidate


def test_multi_word_states_need_no_quotes_inside_parentheses():
    make, = parse_query('MAKE "saran wrap" (over tray, on [cutting board]) GIVEN kitchen '
                        '+ { "bowl" (contains {black pepper, olive oil}) } ;').statements
    assert [state.label for state in make.goal.states] == ["over tray", "on"]
    assert make.goal.states[1].related == "cutting board"
    assert make.kitchen.right.items[0].states[0].ingredients == ("black pepper", "olive oil")
    # a statement word ends the run of words, so a missing `)` is still found where it is
    with pytest.raises(Exception, match=r"expected `,` or `\)` after `chopped`, found `GIVEN`"):
        parse_query('MAKE "tomato" (chopped GIVEN home ;')


def test_a_kitchen_set_adds_what_it_would_remove(recipes):
    vocabulary = recipes.runtime.views.vocabulary()
    knives = {node for node in vocabulary.nodes.values() if node.label == "knife"}
    assert len(knives) > 1
    added, removed, exact = recipes.run('KITCHEN a = {} + { "knife" } ; KITCHEN b = a - { "knife" } ;'
                                        'KITCHEN c = { "tomato" (whole) } ;')
    assert added.nodes == knives and not added.unknown
    assert removed.nodes == frozenset()
    assert [str(node) for node in exact.nodes] == ["tomato (whole)"]  # written in full: that node only
    unknown, = recipes.run('KITCHEN d = { "knife" (blunt) } ;')
    assert [str(node) for node in unknown.unknown] == ["knife (blunt)"]
    assert unknown.to_text() == 'KITCHEN d: 1 object node; 1 not in the knowledge base: "knife" (blunt)'


def test_a_goal_blocked_by_what_a_unit_makes_says_so_and_shows_the_make_that_works(foon111):
    make, = foon111.run('MAKE "pancake batter" GIVEN kitchen ;')
    assert not make.found
    lines = make.to_text().splitlines()
    assert lines[1] == '  missing: "flour" (powder, in [bag])'
    assert lines[2].startswith('  the kitchen lacks "flour" (powder, in [bag]), which a unit of 0035-')
    assert lines[4] == '    MAKE "pancake batter" (raw, in [bowl]) GIVEN kitchen + { "flour" (powder, in [bag]) } ;'
    assert make.to_json()["made_elsewhere"][0]["sources"][0].startswith("0035-")
    retry, = foon111.run(make.retry())
    assert retry.found


@pytest.mark.parametrize(("text", "message"), [
    ('SHOW UNITS WHERE motion = "pur" ;', "no motion type of the knowledge base is `pur`; did you mean `pour`?"),
    ('SHOW UNITS WHERE motion = "whisk" ;',
     "no motion type of the knowledge base is `whisk`; none is close (SHOW MOTIONS lists them)"),
    ('SHOW UNITS WHERE state = "choped" OR motion LIKE "%x%" ;',
     "no state of the knowledge base is `choped`; did you mean `chopped`?"),
    ('SHOW UNITS WHERE input HAS "tomatoe" ;', "no object of the knowledge base is labelled `tomatoe`; did you mean `tomato`?"),
    ('SHOW UNITS WHERE source = "sandwhich.txt" ;', "no source file of the knowledge base is `sandwhich.txt`"),
    ('SHOW MOTIONS WHERE label = "slce" ;', "no motion type of the knowledge base is `slce`; did you mean `slice`?"),
    ('SHOW OBJECTS WHERE NOT label = "bred" ;', "no object of the knowledge base is `bred`; did you mean `bread`?"),
])
def test_unknown_names_in_show_get_did_you_mean(recipes, text, message):
    with pytest.raises(CompileError) as caught:
        recipes.run(text)
    assert str(caught.value).splitlines()[0].split(": ", 1)[1].startswith(message)


def test_like_patterns_that_match_nothing_are_an_answer(recipes):
    show, = recipes.run('SHOW UNITS WHERE motion LIKE "whisk%" ;')
    assert show.count == 0


def test_a_keyword_inside_a_bare_label_says_to_quote_it():
    with pytest.raises(Exception) as caught:
        parse_query('MAKE "x" (attached to [pan]) GIVEN kitchen ;', "q.fql")
    assert str(caught.value).splitlines()[0] == (
        "q.fql:1:20: expected `,` or `)` after `attached`, found `to`; `to` is a keyword, "
        'so a label holding it is quoted (`"attached to"`)')
    make, = parse_query('MAKE "x" ("attached to" [pan]) GIVEN kitchen ;').statements
    assert make.goal.states[0].label == "attached to"
