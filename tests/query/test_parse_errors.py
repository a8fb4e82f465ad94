"""FoonQL syntax errors: exact messages for typical mistakes, and nothing else escapes."""

from __future__ import annotations

import pyparsing as pp
import pytest
from hypothesis import given, settings
from hypothesis import strategies as st

from foonql.errors import FoonqlError, QuerySyntaxError
from foonql.query import parse_query
from foonql.query.parse import MAX_NESTING

MISTAKES = {
    "missing semicolon at the end of a line": (
        'MAKE "x" GIVEN home\nSTATS ;',
        "q.fql:1:20: expected `USING`, `WITH`, `ALLOW SUBSTITUTES`, `COSTS`, `AT LEVEL` or `;` after `home`, found `STATS`"),
    "missing semicolon at the end of the text": (
        "LOAD \"a\" ;\nSTATS",
        "q.fql:2:6: expected `;` after `STATS`, found end of input"),
    "unknown statement keyword": (
        'MKAE "x" GIVEN home ;',
        "q.fql:1:1: expected a statement, found `MKAE`; did you mean `MAKE`?"),
    "unknown statement far from any keyword": (
        "STATS ;\nPRINT 5 ;",
        "q.fql:2:1: expected a statement, found `PRINT`"),
    "misspelt clause keyword": (
        'MAKE "x" GIVEN home USNG optimal ;',
        "q.fql:1:21: expected `USING`, `WITH`, `ALLOW SUBSTITUTES`, `COSTS`, `AT LEVEL` or `;` after `home`, found `USNG`; "
        "did you mean `USING`?"),
    "misspelt value keyword": (
        'EXPORT TURTEL TO "foon.ttl" ;',
        "q.fql:1:8: expected `turtle`, `ntriples`, `jsonld`, `foon`, `json` or `pddl` after `EXPORT`, "
        "found `TURTEL`; did you mean `turtle`?"),
    "unknown strategy": (
        'MAKE "x" GIVEN home USING greedy ;',
        "q.fql:1:27: expected `paper` or `optimal` after `USING`, found `greedy`"),
    "unclosed string": (
        'LOAD "recipes/ ;\nSTATS ;',
        'q.fql:1:6: unclosed string: a string ends with `"` on its line'),
    "unclosed raw string": (
        'SPARQL """SELECT * WHERE { ?s ?p ?o } ;',
        'q.fql:1:8: unclosed raw string: it ends with `"""`'),
    "invalid escape": (
        r'LOAD "C:\data" ;',
        "q.fql:1:9: invalid escape `\\d` in a string"),
    "unclosed parenthesis": (
        'MAKE "tomato" (chopped GIVEN home ;',
        "q.fql:1:24: expected `,` or `)` after `chopped`, found `GIVEN`; "
        "the `(` at 1:15 is not closed"),
    "unclosed brace": (
        'KITCHEN k = { "tomato" (whole), "knife" (clean) ;',
        'q.fql:1:49: expected `,` or `}` after `"knife" (clean)`, found `;`; '
        "the `{` at 1:13 is not closed"),
    "empty state list": (
        'MAKE "tomato" () GIVEN home ;',
        'q.fql:1:16: expected a state after `"tomato" (`, found `)`'),
    "missing ingredient after a comma": (
        'MAKE "x" (contains {salt, }) GIVEN home ;',
        "q.fql:1:27: expected an ingredient after `,`, found `}`"),
    "unquoted object label": (
        "KITCHEN k = { tomato } ;",
        "q.fql:1:15: expected an object or `}` after `{`, found `tomato`"),
    "missing GIVEN": (
        'MAKE "tomato" (chopped) home ;',
        'q.fql:1:25: expected `GIVEN` after `"tomato" (chopped)`, found `home`'),
    "missing goal": (
        "MAKE GIVEN home ;",
        "q.fql:1:6: expected a goal (a phrase or an object, in quotes) after `MAKE`, "
        "found `GIVEN`"),
    "missing kitchen": (
        'MAKE "x" GIVEN USING paper ;',
        "q.fql:1:16: expected a kitchen (a name or `{`) after `GIVEN`, found `USING`"),
    "bad number": (
        "SHOW UNITS LIMIT 5x ;",
        "q.fql:1:18: expected a whole number after `LIMIT`, found `5x`"),
    "level out of range": (
        'MAKE "x" GIVEN home AT LEVEL 4 ;',
        "q.fql:1:30: expected a level (1, 2 or 3) after `LEVEL`, found `4`"),
    "redefining the default kitchen": (
        "KITCHEN kitchen = {} ;",
        "q.fql:1:9: `kitchen` is the knowledge base's default kitchen and cannot be redefined"),
    "reserved word as a kitchen name": (
        "KITCHEN paper = {} ;",
        "q.fql:1:9: `paper` is a reserved word and cannot name a kitchen"),
    "dangling AND": (
        'SHOW UNITS WHERE motion = "pour" AND ;',
        "q.fql:1:38: expected a condition (on `motion`, `state`, `source`, `input` or `output`)"
        " after `AND`, found `;`"),
    "unknown field": (
        'SHOW OBJECTS WHERE motion = "pour" ;',
        "q.fql:1:20: expected a condition (on `label`) after `WHERE`, found `motion`"),
    "unquoted value": (
        "SHOW UNITS WHERE motion = pour ;",
        "q.fql:1:27: expected a string after `=`, found `pour`"),
    "missing comparison": (
        "ASSERT STEPS 5 ;",
        "q.fql:1:14: expected `=`, `!=`, `<`, `<=`, `>` or `>=` after `STEPS`, found `5`"),
    "missing equals in a constraint": (
        'GENERATE MOTION "pour" AT 1 (x = 1, y 0.5) ;',
        "q.fql:1:39: expected `=` after `y`, found `0.5`"),
    "misspelt COSTS": (
        'MAKE "x" GIVEN home COST { pour = 2 } ;',
        "q.fql:1:21: expected `USING`, `WITH`, `ALLOW SUBSTITUTES`, `COSTS`, `AT LEVEL` or `;` after `home`, found `COST`; "
        "did you mean `COSTS`?"),
    "COSTS without a table": (
        'MAKE "x" GIVEN home COSTS ;',
        "q.fql:1:27: expected a cost table (`{`, `FROM`, `BY SUCCESS RATE` or a name) after `COSTS`, "
        "found `;`"),
    "non-numeric cost": (
        'MAKE "x" GIVEN home COSTS { pour = high } ;',
        "q.fql:1:36: expected a cost (a number) after `=`, found `high`"),
    "cost without a motion": (
        'MAKE "x" GIVEN home COSTS { = 2 } ;',
        "q.fql:1:29: expected a motion type or `}` after `COSTS {`, found `=`"),
    "COSTS after AT LEVEL": (
        'MAKE "x" GIVEN home AT LEVEL 2 COSTS fast ;',
        "q.fql:1:32: expected `;` after `2`, found `COSTS`"),
    "BY without SUCCESS RATE": (
        "COSTS r = BY RATE ;",
        "q.fql:1:14: expected `SUCCESS` after `BY`, found `RATE`"),
    "reserved word as a cost table name": (
        "COSTS optimal = {} ;",
        "q.fql:1:7: `optimal` is a reserved word and cannot name a cost table"),
    "whole number of 5,000 digits": (
        "SHOW UNITS LIMIT " + "9" * 5000 + " ;",
        "q.fql:1:18: expected a whole number of at most 18 digits, found 5,000 digits"),
    "real number beyond a float": (
        'GENERATE MOTION "slice" AT 1 (z = 1e999) ;',
        "q.fql:1:35: expected a number of at most about 1.8e308, found `1e999`"),
    "escape of half a surrogate pair": (
        'LOAD "a\\ud800" ;',
        "q.fql:1:8: `\\ud800` is half a surrogate pair, not a character"),
    "stray closing bracket": (
        "STATS ; )",
        "q.fql:1:9: expected a statement, found `)`"),
}


@pytest.mark.parametrize("mistake", list(MISTAKES))
def test_typical_mistakes_have_exact_messages(mistake):
    text, expected = MISTAKES[mistake]
    with pytest.raises(QuerySyntaxError) as caught:
        parse_query(text, "q.fql")
    assert str(caught.value).splitlines()[0] == expected


@pytest.mark.parametrize(("char", "name"), [("\x0b", "a vertical tab (U+000B)"), ("\x0c", "a form feed (U+000C)"),
                                           ("\u2028", "a line separator (U+2028)"),
                                           ("\xa0", "a no-break space (U+00A0)")])
def test_white_space_the_grammar_does_not_skip_is_named_at_its_place(char, name):
    with pytest.raises(QuerySyntaxError) as caught:
        parse_query(f'STATS ;\nSHOW UNITS{char}WHERE motion = "pour" ;', "q.fql")
    assert str(caught.value).splitlines() == [
        f"q.fql:2:11: found {name} before `WHERE`; FoonQL separates words by spaces, tabs and line breaks only",
        '  SHOW UNITS WHERE motion = "pour" ;',
        "            ^"]


def _kitchen(depth: int) -> str:
    return "KITCHEN k = " + "(" * depth + 'home + { "egg" (whole) }' + ")" * depth + " ;"


def _nots(depth: int) -> str:
    return "SHOW UNITS WHERE " + "NOT " * depth + 'motion = "pour" ;'


def _brackets(depth: int) -> str:
    return "SHOW UNITS WHERE " + "(" * depth + 'motion = "pour"' + ")" * depth + " ;"


@pytest.mark.parametrize(("text", "column"), [(_brackets(46), 42), (_kitchen(54), 37), (_nots(74), 114),
                                              (_nots(5000), 114), (_brackets(5000), 42)])
def test_nesting_past_the_limit_is_a_syntax_error_at_the_level_too_deep(text, column):
    """Issue 15's reproducers (46 brackets, kitchens 54 deep, 74 NOTs) were RecursionError tracebacks."""
    with pytest.raises(QuerySyntaxError) as caught:
        parse_query(text, "q.fql")
    assert str(caught.value).splitlines()[0] == (
        f"q.fql:1:{column}: nested more than {MAX_NESTING} levels deep (brackets and NOTs); split the statement")


def test_nesting_up_to_the_limit_parses():
    assert parse_query(_nots(MAX_NESTING)).statements and parse_query(_brackets(MAX_NESTING)).statements
    assert parse_query(_kitchen(MAX_NESTING - 2)).statements  # and the set's braces, the state's brackets


def test_odd_white_space_at_the_end_or_inside_a_string_is_no_confusion():
    with pytest.raises(QuerySyntaxError, match=r"^q.fql:1:6: found a form feed \(U\+000C\);"):
        parse_query("STATS\x0c", "q.fql")
    assert parse_query('SHOW UNITS WHERE motion = "po\x0bur" ;').statements


def test_the_error_quotes_the_line_with_a_caret_under_the_place():
    with pytest.raises(QuerySyntaxError) as caught:
        parse_query('LOAD "a" ;\n\nKITCHEN k = { "tomato" () } ;', "query.fql")
    assert str(caught.value) == (
        'query.fql:3:25: expected a state after `"tomato" (`, found `)`\n'
        '  KITCHEN k = { "tomato" () } ;\n'
        "                          ^")


def test_a_missing_semicolon_is_shown_after_the_last_token_of_its_line():
    with pytest.raises(QuerySyntaxError) as caught:
        parse_query("STATS\nSTATS ;")
    assert caught.value.span.line == 1 and caught.value.span.col == 6
    assert str(caught.value).endswith("  STATS\n       ^")


def test_a_misspelt_keyword_is_underlined_whole():
    with pytest.raises(QuerySyntaxError) as caught:
        parse_query("  MKAE ;")
    assert str(caught.value).splitlines()[1:] == ["    MKAE ;", "    ^^^^"]


def test_the_error_carries_span_text_and_no_pyparsing_exception():
    text = 'SHOW UNITS WHERE motion = pour ;'
    with pytest.raises(QuerySyntaxError) as caught:
        parse_query(text, "q.fql")
    error = caught.value
    assert isinstance(error, FoonqlError) and isinstance(error, ValueError)
    assert (error.span.source, error.span.start, error.span.end) == ("q.fql", 26, 30)
    assert error.text == text and error.message.startswith("expected a string")
    assert error.__cause__ is None and error.__context__ is None


VALID = [
    'KITCHEN home = { "tomato" (whole), "salt" (granulated, in [bowl]) } - { "knife" } ;',
    'MAKE "tomato" (chopped, contains {salt, "black pepper"}) GIVEN home USING paper ;',
    'SHOW UNITS WHERE motion = "pour" AND NOT (input HAS "bowl" OR source LIKE "x%") LIMIT 5 ;',
    'GENERATE MOTION "pour" AT 1 (x = 1, y = 0.5), AT 490 (x = 0.3) LAMBDA 1e-6 TO "p.csv" ;',
    'SIMULATE MAKE "x" GIVEN kitchen SEED 3 ; ASSERT NOT USES OBJECT "knife" (clean) ;',
    'CENTRALITY katz OF objects AT LEVEL 1 TOP 3 ; SPARQL """ASK {}""" ;',
    'COSTS fast = { "pour" = 2, chop = 0.5 } ; MAKE "x" GIVEN home USING optimal COSTS fast AT LEVEL 2 ;',
]
TOKENS = st.sampled_from([
    "MAKE", "GIVEN", "KITCHEN", "SHOW", "UNITS", "WHERE", "AND", "NOT", "ASSERT", "AT", "LEVEL",
    "COSTS", "BY", "SUCCESS", "RATE", "FROM",
    '"x"', '"', '"""', "(", ")", "{", "}", "[", "]", ",", ";", "=", "+", "-", "<=", "home",
    "5", "5x", "1e-6", "--", "\n", "\\", "\t", "é",
])


@settings(max_examples=250, deadline=None)
@given(st.lists(TOKENS, max_size=25), st.sampled_from([" ", "", "\n"]))
def test_any_token_soup_parses_or_raises_a_query_syntax_error(tokens, glue):
    try:
        parse_query(glue.join(tokens))
    except QuerySyntaxError as error:
        assert error.message and error.span is not None
        assert not isinstance(error.__context__, pp.ParseBaseException)


@settings(max_examples=250, deadline=None)
@given(st.sampled_from(VALID), st.data())
def test_a_valid_statement_with_a_piece_cut_out_parses_or_raises_cleanly(text, data):
    start = data.draw(st.integers(0, len(text) - 1))
    end = data.draw(st.integers(start + 1, min(len(text), start + 12)))
    try:
        parse_query(text[:start] + text[end:], "cut.fql")
    except QuerySyntaxError as error:
        assert str(error).startswith("cut.fql:")
