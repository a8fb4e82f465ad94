"""The FoonQL grammar: every statement kind into its syntax tree, spans, strings, fast path."""

from __future__ import annotations

import dataclasses
import typing
import re
from pathlib import Path

import pytest
from hypothesis import example, given, settings
from hypothesis import strategies as st

from foonql.errors import Span
from foonql.query import ast, grammar, notation, parse_query, quote_string
from foonql.query.tokens import is_keyword

HERE = Span(0, 0, 1, 1)  # spans take no part in equality


def obj(label: str, *states: ast.StateLiteral) -> ast.ObjectLiteral:
    return ast.ObjectLiteral(label, states, span=HERE)


def state(label: str, ingredients: tuple[str, ...] = (), related: str | None = None):
    return ast.StateLiteral(label, ingredients, related, span=HERE)


def ref(name: str) -> ast.KitchenRef:
    return ast.KitchenRef(name, span=HERE)


def kitchen_set(*items: ast.ObjectLiteral) -> ast.KitchenLiteral:
    return ast.KitchenLiteral(items, span=HERE)


def field(name: str, operator: str, value: str) -> ast.FieldTest:
    return ast.FieldTest(name, operator, value, span=HERE)


def make(goal, kitchen, strategy=None, level=None, costs=None, network=None, substitutes=None) -> ast.Make:
    return ast.Make(goal, kitchen, strategy, level, costs, network, substitutes, span=HERE)


def costs(*entries: tuple[str, float]) -> ast.CostLiteral:
    return ast.CostLiteral(tuple(ast.CostEntry(motion, cost, span=HERE) for motion, cost in entries),
                           span=HERE)


HOME = ref("home")

CASES = {
    'LOAD "recipes/" ;': ast.Load(("recipes/",), span=HERE),
    'load "a.txt", "b/" ;': ast.Load(("a.txt", "b/"), span=HERE),
    'KITCHEN home = { "tomato" (whole), "knife" (clean), "salt" (granulated, in ["bowl"]) } ;':
        ast.DefineKitchen("home", kitchen_set(
            obj("tomato", state("whole")), obj("knife", state("clean")),
            obj("salt", state("granulated"), state("in", related="bowl"))), span=HERE),
    'KITCHEN K2 = home + { "bread" (sliced) } - { "salt" } ;':
        ast.DefineKitchen("k2", ast.KitchenCombination(
            "-", ast.KitchenCombination("+", HOME, kitchen_set(obj("bread", state("sliced"))),
                                        span=HERE),
            kitchen_set(obj("salt")), span=HERE), span=HERE),
    "KITCHEN bare = Kitchen - (a + b) ;":
        ast.DefineKitchen("bare", ast.KitchenCombination(
            "-", ref("kitchen"), ast.KitchenCombination("+", ref("a"), ref("b"), span=HERE),
            span=HERE), span=HERE),
    "KITCHEN empty = {} ;": ast.DefineKitchen("empty", kitchen_set(), span=HERE),
    'KITCHEN pantry FROM "pantry.txt" ;': ast.ReadKitchen("pantry", "pantry.txt", span=HERE),
    'MAKE "chopped tomato" GIVEN home ;': make(ast.Phrase("chopped tomato", span=HERE), HOME),
    'MAKE "tomato" (chopped) GIVEN kitchen USING optimal ;':
        make(obj("tomato", state("chopped")), ref("kitchen"), "optimal"),
    'make "salad" (mixed) given Home using PAPER at level 2 ;':
        make(obj("salad", state("mixed")), HOME, "paper", 2),
    'MAKE "tomato" (chopped) GIVEN home AT LEVEL 1 ;':
        make(obj("tomato", state("chopped")), HOME, level=1),
    'MAKE "x" GIVEN home USING optimal COSTS { "pour" = 2, chop = 0.5, "pick-and-place" = 1e-1 } '
    'AT LEVEL 2 ;':
        make(ast.Phrase("x", span=HERE), HOME, "optimal", 2,
             costs(("pour", 2), ("chop", 0.5), ("pick-and-place", 0.1))),
    'MAKE "x" GIVEN home COSTS FROM "costs.json" ;':
        make(ast.Phrase("x", span=HERE), HOME, costs=ast.CostFile("costs.json", span=HERE)),
    'MAKE "x" GIVEN home USING paper costs by success rate ;':
        make(ast.Phrase("x", span=HERE), HOME, "paper", costs=ast.CostsBySuccessRate(span=HERE)),
    'MAKE "x" GIVEN home COSTS Fast ;':
        make(ast.Phrase("x", span=HERE), HOME, costs=ast.CostRef("fast", span=HERE)),
    'COSTS Fast = { "pour" = 2, chop = -1 } ;':
        ast.DefineCosts("fast", costs(("pour", 2), ("chop", -1)), span=HERE),
    "COSTS none = {} ;": ast.DefineCosts("none", costs(), span=HERE),
    'COSTS fast FROM "costs.json" ;': ast.DefineCosts("fast", ast.CostFile("costs.json", span=HERE),
                                                      span=HERE),
    "COSTS rates = BY SUCCESS RATE ;": ast.DefineCosts("rates", ast.CostsBySuccessRate(span=HERE),
                                                       span=HERE),
    "COSTS again = fast ;": ast.DefineCosts("again", ast.CostRef("fast", span=HERE), span=HERE),
    'MAKE "sandwich" (contains {"peanut butter", jelly}, on [plate]) GIVEN home ;':
        make(obj("sandwich", state("contains", ("peanut butter", "jelly")),
                 state("on", related="plate")), HOME),
    'MAKE "stove" ("off (ready)") GIVEN {} ;':
        make(obj("stove", state("off (ready)")), kitchen_set()),
    'SIMULATE MAKE "sandwich" GIVEN home SEED 7 FRAMES "frames/" ;':
        ast.Simulate(make(ast.Phrase("sandwich", span=HERE), HOME), 7, "frames/", span=HERE),
    'SIMULATE MAKE "x" (y) GIVEN home USING paper AT LEVEL 3 ;':
        ast.Simulate(make(obj("x", state("y")), HOME, "paper", 3), span=HERE),
    'SIMULATE MAKE "x" GIVEN home COSTS { pour = 3 } SEED 2 ;':
        ast.Simulate(make(ast.Phrase("x", span=HERE), HOME, costs=costs(("pour", 3))), 2, span=HERE),
    'MAKE "soup" GIVEN home USING optimal WITH EXPANSION ALLOW SUBSTITUTES ABOVE 0.8 AT LEVEL 2 ;':
        make(ast.Phrase("soup", span=HERE), HOME, "optimal", 2, network="expansion",
             substitutes=ast.Substitutes(0.8, span=HERE)),
    'SIMULATE MAKE "x" GIVEN home allow substitutes SEED 2 ;':
        ast.Simulate(make(ast.Phrase("x", span=HERE), HOME, substitutes=ast.Substitutes(span=HERE)), 2, span=HERE),
    'SHOW SOURCES OF MAKE "soup" GIVEN home WITH expansion ;':
        ast.ShowSources(make(ast.Phrase("soup", span=HERE), HOME, network="expansion"), span=HERE),
    "EXPAND ;": ast.Expand(span=HERE),
    "EXPAND ABOVE 0.9 ;": ast.Expand(0.9, span=HERE),
    "SHOW UNITS ;": ast.ShowUnits(span=HERE),
    'SHOW UNITS WHERE motion = "pour" AND input HAS "bowl" LIMIT 5 ;':
        ast.ShowUnits(ast.And((field("motion", "=", "pour"),
                               ast.HasTest("input", obj("bowl"), span=HERE)), span=HERE),
                      5, span=HERE),
    'SHOW UNITS WHERE output HAS "tomato" (chopped) OR NOT (state LIKE "%cut%") ;':
        ast.ShowUnits(ast.Or((ast.HasTest("output", obj("tomato", state("chopped")), span=HERE),
                              ast.Not(field("state", "like", "%cut%"), span=HERE)), span=HERE),
                      span=HERE),
    'SHOW UNITS WHERE source = "a" OR motion = "b" AND NOT NOT state = "c" ;':
        ast.ShowUnits(ast.Or((field("source", "=", "a"), ast.And((
            field("motion", "=", "b"),
            ast.Not(ast.Not(field("state", "=", "c"), span=HERE), span=HERE)), span=HERE)),
            span=HERE), span=HERE),
    'SHOW UNITS WHERE (source = "a" OR motion = "b") AND state = "c" ;':
        ast.ShowUnits(ast.And((ast.Or((field("source", "=", "a"), field("motion", "=", "b")),
                                      span=HERE), field("state", "=", "c")), span=HERE),
                      span=HERE),
    'SHOW OBJECTS WHERE label LIKE "tom%" LIMIT 10 ;':
        ast.ShowLabels("objects", field("label", "like", "tom%"), 10, span=HERE),
    "SHOW MOTIONS ;": ast.ShowLabels("motions", span=HERE),
    "show states limit 3 ;": ast.ShowLabels("states", limit=3, span=HERE),
    "CENTRALITY katz OF objects TOP 10 ;": ast.Centrality("katz", top=10, span=HERE),
    'CENTRALITY degree OF objects AT LEVEL 3 TOP 5 BOTTOM 4 PLOT "c.png" ;':
        ast.Centrality("degree", level=3, top=5, bottom=4, plot="c.png", span=HERE),
    "CENTRALITY eigenvector OF OBJECTS BOTTOM 2 ;":
        ast.Centrality("eigenvector", bottom=2, span=HERE),
    "FREQUENCY OF motions TOP 10 ;": ast.Frequency("motions", top=10, span=HERE),
    'FREQUENCY OF states AT LEVEL 1 PLOT "s.svg" ;':
        ast.Frequency("states", level=1, plot="s.svg", span=HERE),
    "PROJECTION ;": ast.Projection(span=HERE),
    'PROJECTION AT LEVEL 1 TO "projection" ;': ast.Projection(1, "projection", span=HERE),
    'EXPORT TURTLE TO "foon.ttl" ;': ast.Export("turtle", "foon.ttl", span=HERE),
    'EXPORT PDDL FOR MAKE "tea" GIVEN home AT LEVEL 2 TO "tea.pddl" ;':
        ast.ExportPddl(make(ast.Phrase("tea", span=HERE), HOME, level=2), "tea.pddl", span=HERE),
    'export JsonLD to "foon.jsonld" ;': ast.Export("jsonld", "foon.jsonld", span=HERE),
    "STATS ;": ast.Stats(span=HERE),
    'SPARQL """SELECT * WHERE { ?s ?p "a\\n" } -- kept""" ;':
        ast.Sparql('SELECT * WHERE { ?s ?p "a\\n" } -- kept', span=HERE),
    'SPARQL "ASK { ?s ?p \\"x\\" }" ;': ast.Sparql('ASK { ?s ?p "x" }', span=HERE),
    'GENERATE MOTION "pour" AT 1 (x = 1, y = 0.5), AT 490 (X = 0.3, y = -3e-1) LAMBDA 1e-6 '
    'TO "pour.csv" PLOT "pour.png" ;':
        ast.GenerateMotion("pour", (
            ast.MotionConstraint(1, (ast.DegreeValue("x", 1, span=HERE),
                                     ast.DegreeValue("y", 0.5, span=HERE)), span=HERE),
            ast.MotionConstraint(490, (ast.DegreeValue("x", 0.3, span=HERE),
                                       ast.DegreeValue("y", -0.3, span=HERE)), span=HERE),
        ), 1e-6, "pour.csv", "pour.png", span=HERE),
    'GENERATE MOTION "stir" AT 10 (phi = 0.25) ;':
        ast.GenerateMotion("stir", (ast.MotionConstraint(
            10, (ast.DegreeValue("phi", 0.25, span=HERE),), span=HERE),), span=HERE),
    "ASSERT FOUND ;": ast.AssertFound(True, span=HERE),
    "assert not found ;": ast.AssertFound(False, span=HERE),
    "ASSERT STEPS <= 5 ;": ast.AssertMeasure("steps", "<=", 5, span=HERE),
    "ASSERT COUNT = 3 ;": ast.AssertMeasure("count", "=", 3, span=HERE),
    "ASSERT COST != 7.5 ;": ast.AssertMeasure("cost", "!=", 7.5, span=HERE),
    'ASSERT USES MOTION "pour" ;': ast.AssertUsesMotion("pour", True, span=HERE),
    'ASSERT NOT USES MOTION "chop" ;': ast.AssertUsesMotion("chop", False, span=HERE),
    'ASSERT AVOIDS OBJECT "knife" ;': ast.AssertUsesObject(obj("knife"), False, span=HERE),
    'ASSERT USES OBJECT "bread" (toasted) ;':
        ast.AssertUsesObject(obj("bread", state("toasted")), True, span=HERE),
}


@pytest.mark.parametrize("text", list(CASES))
def test_statement_parses_into_its_node(text):
    assert parse_query(text).statements == (CASES[text],)


def test_the_cases_cover_every_statement_kind():
    kinds = set(typing.get_args(ast.Statement)) - {ast.Check} | set(typing.get_args(ast.Check))
    assert kinds == {type(node) for node in CASES.values()}


def test_a_script_keeps_statements_in_order_and_its_text():
    text = "STATS ;\n-- a comment ; MAKE\nLOAD \"a\" ; -- and another\nSHOW MOTIONS ;"
    script = parse_query(text, "q.fql")
    assert [type(node) for node in script.statements] == [ast.Stats, ast.Load, ast.ShowLabels]
    assert script.text == text
    assert script.span == Span(0, len(text), 1, 1, "q.fql")


@pytest.mark.parametrize("text", ["", "  \n\t", "-- only a comment", "-- one\n-- two\n"])
def test_a_script_without_statements_is_empty(text):
    assert parse_query(text).statements == ()


def nodes(node: ast.Node):
    """``node`` and every node inside it, depth first."""
    yield node
    for item in dataclasses.fields(node):
        value = getattr(node, item.name)
        for child in value if isinstance(value, tuple) else (value,):
            if isinstance(child, ast.Node):
                yield from nodes(child)


def test_every_node_spans_its_own_text():
    text = "\n".join(CASES).replace(" ;", "\n ;").replace("(", "(\t")
    script = parse_query(text, "all.fql")
    for node in list(nodes(script))[1:]:
        covered = text[node.span.start:node.span.end]
        assert covered and covered == covered.strip(), node
        assert node.span == Span.at(text, node.span.start, node.span.end, "all.fql"), node


def test_spans_point_at_line_and_column():
    text = 'LOAD "a" ;\n  MAKE "tomato" (chopped, in [bowl]) GIVEN home ;'
    make_node = parse_query(text, "q.fql").statements[1]
    assert (make_node.span.line, make_node.span.col, make_node.span.source) == (2, 3, "q.fql")
    covered = [text[node.span.start:node.span.end] for node in nodes(make_node)]
    assert covered == [
        'MAKE "tomato" (chopped, in [bowl]) GIVEN home ;',
        '"tomato" (chopped, in [bowl])', "chopped", "in [bowl]", "home",
    ]


def test_comments_are_ignored_between_any_tokens_but_not_in_strings():
    text = 'MAKE -- goal:\n "a -- b" ( -- states\n x ) GIVEN -- where\n home ; -- done'
    assert parse_query(text).statements == (make(obj("a -- b", state("x")), HOME),)


def test_string_escapes_are_decoded():
    text = r'LOAD "q\"b\\s\/n\nt\tu\u00e9\ud83d\ude00" ;'
    assert parse_query(text).statements[0].paths == ('q"b\\s/n\nt\tu\u00e9\U0001f600',)


def test_tabs_and_crlf_keep_their_columns():
    text = 'STATS ;\r\n\tMAKE\t"a" GIVEN home ;'
    make_node = parse_query(text).statements[1]
    assert (make_node.span.line, make_node.span.col) == (2, 2)
    assert (make_node.goal.span.line, make_node.goal.span.col) == (2, 7)


def test_names_are_case_insensitive_and_kitchen_is_the_default():
    script = parse_query('KITCHEN Home = {} ; MAKE "x" GIVEN HOME + KITCHEN ;')
    assert script.statements[0].name == "home"
    assert script.statements[1].kitchen == ast.KitchenCombination(
        "+", HOME, ref(ast.DEFAULT_KITCHEN), span=HERE)


def test_the_documented_reserved_words_are_the_keywords():
    doc = (Path(__file__).resolve().parents[2] / "docs" / "grammar.md").read_text()
    listed = doc.split("Reserved words", 1)[1].split("```")[1]
    assert set(listed.split()) == grammar.KEYWORDS


def test_reserved_words_include_every_keyword_value():
    assert {"MAKE", "GIVEN", "PAPER", "KATZ", "TURTLE", "LABEL", "COST", "AND", "LIKE"} <= \
        grammar.KEYWORDS
    assert "X" not in grammar.KEYWORDS  # degree names stay free for kitchens


# --- strings survive quoting ---------------------------------------------------------


@settings(max_examples=150, deadline=None)
@given(st.text())
@example('x" } ; DROP ALL ; #')
@example('-- not a comment\n"""')
@example("\\u0041 \\ \u2028 \x85 \x00 {[(")
def test_any_text_survives_quote_string_and_parsing(label):
    quoted = quote_string(label)
    text = (f"MAKE {quoted} ({quoted} {{{quoted}, {quoted}}}, {quoted} [{quoted}]) "
            f"GIVEN kitchen ;\nLOAD {quoted} ; SHOW UNITS WHERE motion = {quoted} ;")
    make_node, load, show = parse_query(text).statements
    assert make_node.goal == obj(label, state(label, (label, label)), state(label, related=label))
    assert load.paths == (label,)
    assert show.where.value == label


# --- the fast path gives what the rules give -----------------------------------------

SPACE = st.sampled_from(["", " ", "  ", "\n", " \n  "])
WORD = st.from_regex(r"\w[\w'-]{0,8}", fullmatch=True)
# bare labels of several words (a statement or clause keyword would end the run)
WORDS = st.lists(WORD.filter(lambda word: not is_keyword(word)), min_size=1, max_size=3).map(" ".join)
ITEM = st.one_of(WORD, WORDS, st.text(max_size=8).map(quote_string))


@st.composite
def state_text(draw) -> str:
    text = draw(ITEM)
    shape = draw(st.sampled_from(["plain", "ingredients", "related"]))
    if shape == "ingredients":
        items = draw(st.lists(ITEM, min_size=1, max_size=3))
        separator = draw(SPACE) + "," + draw(SPACE)
        text += draw(SPACE) + "{" + draw(SPACE) + separator.join(items) + draw(SPACE) + "}"
    elif shape == "related":
        text += draw(SPACE) + "[" + draw(SPACE) + draw(ITEM) + draw(SPACE) + "]"
    return text


@st.composite
def object_text(draw) -> str:
    text = quote_string(draw(st.text(max_size=8)))
    states = draw(st.lists(state_text(), max_size=3))
    if states:
        separator = draw(SPACE) + "," + draw(SPACE)
        text += draw(SPACE) + "(" + draw(SPACE) + separator.join(states) + draw(SPACE) + ")"
    return text


def spans(node: ast.Node) -> list[tuple[type, Span]]:
    return [(type(inner), inner.span) for inner in nodes(node)]


@settings(max_examples=150, deadline=None)
@given(object_text())
def test_fast_object_literals_equal_the_rules(text):
    assert notation._fast_object.matches(text, parse_all=True)
    fast = notation.object_literal.parse_string(text, parse_all=True)[0]
    by_rules = notation._object_by_rules.parse_string(text, parse_all=True)[0]
    assert fast == by_rules
    assert spans(fast) == spans(by_rules)


@settings(max_examples=80, deadline=None)
@given(st.lists(object_text(), max_size=4), SPACE)
def test_fast_kitchen_sets_equal_the_rules(items, space):
    text = "{" + space + ("," + space).join(items) + space + "}"
    assert notation._fast_kitchen_set.matches(text, parse_all=True)
    fast = notation.kitchen_set.parse_string(text, parse_all=True)[0]
    by_rules = notation._kitchen_set_by_rules.parse_string(text, parse_all=True)[0]
    assert fast == by_rules
    assert spans(fast) == spans(by_rules)


def test_the_readme_shows_the_documented_grammar():
    root = Path(__file__).resolve().parents[2]
    blocks = [re.findall(r"```ebnf\n(.*?)```", (root / name).read_text(), re.S)
              for name in ("README.md", "docs/grammar.md")]
    assert blocks[0] == blocks[1] and blocks[0]
