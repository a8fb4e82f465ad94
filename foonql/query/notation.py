"""FoonQL's terminals and its FOON object notation in pyparsing: objects, kitchens, cost tables.

The lexical rules are built from the token patterns of :mod:`foonql.query.tokens`;
the rest of the grammar (:mod:`foonql.query.grammar`) builds its statements from
these elements. Each rule stands under a comment with its production from
``docs/grammar.md``, and is committed to once its first token has matched
(pyparsing's ``-``), so an error names what was expected where it happened.

Nothing here overrides pyparsing: a syntax node is built by the parse action of a
``pp.Located`` element, which gives its span. Well-formed object literals and
kitchen sets take a regular-expression fast path made of the same token patterns
(``tests/query/test_grammar.py`` holds the two equal).

>>> text = '"sandwich" (contains {peanut butter, "jelly"}, on [plate])'
>>> literal = object_literal.parse_string(text, parse_all=True)[0]
>>> literal.label, literal.states[0].ingredients, literal.states[1].related
('sandwich', ('peanut butter', 'jelly'), 'plate')
"""

from __future__ import annotations

import math
import re
from bisect import bisect_right
from collections.abc import Callable, Iterator
from contextlib import contextmanager
from contextvars import ContextVar
from functools import lru_cache

import pyparsing as pp

from foonql.errors import Span, TokenError, shorten
from foonql.query import ast, tokens
from foonql.query.tokens import CLOSED_STRING as _CLOSED_STRING
from foonql.query.tokens import KEYWORDS, STATEMENT_KEYWORDS

__all__ = [
    "STATEMENT",
    "source_name",
    "offset",
    "string_literal",
    "raw_string",
    "object_literal",
    "state",
    "state_list",
    "goal",
    "named_goal",
    "kitchen_set",
    "kitchen_expr",
    "cost_expr",
]

# --- spans ----------------------------------------------------------------------

_SOURCE: ContextVar[tuple[str, str | None]] = ContextVar("foonql_query_source", default=("<string>", None))
_OFFSET: ContextVar[int] = ContextVar("foonql_query_offset", default=0)


@contextmanager
def source_name(source: str, text: str | None = None) -> Iterator[None]:
    """Within this block, the spans the grammar builds name ``source`` as their text.

    With ``text`` (the whole script), a statement parsed on its own within
    :func:`offset` gets spans in ``text``.
    """
    token = _SOURCE.set((source, text))
    try:
        yield
    finally:
        _SOURCE.reset(token)


@contextmanager
def offset(start: int) -> Iterator[None]:
    """Within this block, the text parsed starts at ``start`` of the text of :func:`source_name`."""
    token = _OFFSET.set(start)
    try:
        yield
    finally:
        _OFFSET.reset(token)


@lru_cache(maxsize=8)
def _line_starts(text: str) -> tuple[int, ...]:
    return (0, *(match.end() for match in re.finditer("\n", text)))


def _span(text: str, start: int, end: int) -> Span:
    source, whole = _SOURCE.get()
    if whole is not None:
        shift = _OFFSET.get()
        text, start, end = whole, start + shift, end + shift
    starts = _line_starts(text)
    line = bisect_right(starts, start)
    return Span(start, end, line, start - starts[line - 1] + 1, source)


def _joined(first: ast.Node, last: ast.Node) -> Span:
    """The span from the start of ``first`` to the end of ``last``."""
    return Span(first.span.start, last.span.end, first.span.line, first.span.col,
                first.span.source)


def _Node(expr: pp.ParserElement,  # noqa: N802 (read as the element it builds)
          build: Callable[[pp.ParseResults, Span], ast.Node]) -> pp.ParserElement:
    """Match ``expr``, then build one syntax node from its tokens and the span it covers."""
    def action(text: str, loc: int, located: pp.ParseResults) -> ast.Node:
        if len(located) == 1:  # a named Located gives its match as one group
            located = located[0]
        start, value, end = located
        return build(value, _span(text, start, end))
    return pp.Located(expr).set_parse_action(action)


def _single(tokens: pp.ParseResults) -> ast.Node:
    """The one node an alternative of nodes matched (so that a results name holds the node itself)."""
    return tokens[0]


def _middle(tokens: pp.ParseResults) -> ast.Node:
    """What parentheses hold: ``( x )`` is ``x``, its span that of ``x``."""
    return tokens[1]


def _either(names: list[str]) -> str:
    """``a``, ``a or b``, ``a, b or c``."""
    return names[0] if len(names) == 1 else f"{', '.join(names[:-1])} or {names[-1]}"


# --- keywords and punctuation ------------------------------------------------------

STATEMENT = "a statement"
"""What the grammar expects where a statement may start (the name of that element)."""

_LIKE = tokens.MATCH_OPERATORS[1]


def _keywords(words: tuple[str, ...]) -> tuple[pp.CaselessKeyword, ...]:
    return tuple(keyword.set_name(f"`{keyword.match}`")
                 for keyword in pp.CaselessKeyword.using_each(words))


(
    LOAD, KITCHEN, COSTS, MAKE, SIMULATE, SHOW, CENTRALITY, FREQUENCY, PROJECTION, EXPORT,
    STATS, SPARQL, GENERATE, ASSERT, EXPAND,
) = _keywords(STATEMENT_KEYWORDS)
(
    ABOVE, ALLOW, AT, AVOIDS, BOTTOM, BY, DATASET, FOR, FOUND, FRAMES, FROM, GIVEN, HAS, LAMBDA, LEVEL,
    LIMIT, MOTION, NOT, OBJECT, OBJECTS, OF, PDDL, PLOT, RATE, SEED, SOURCES, SUBSTITUTES, SUCCESS, TO,
    TOP, UNITS, USES, USING, WHERE, WITH,
) = _keywords(tokens.CLAUSE_KEYWORDS)


def _choice(words: tuple[str, ...]) -> pp.ParserElement:
    """One of ``words`` as keywords (one regular expression), giving it as written in ``words``."""
    return pp.one_of(words, caseless=True, as_keyword=True).set_name(
        _either([f"`{word}`" for word in words]))


def _punctuation(mark: str, name: str | None = None) -> pp.ParserElement:
    """``mark``; ``name`` says what else could have come in its place.

    Punctuation is not suppressed: rules read their parts by results name, and
    a ``Suppress`` around every mark costs a parse call each.
    """
    return pp.Literal(mark).set_name(name or f"`{mark}`")


LPAR, LBRACE, LBRACK, COMMA, SEMI, EQUALS = (
    _punctuation(mark) for mark in ("(", "{", "[", ",", ";", "=")
)

# --- lexical rules ------------------------------------------------------------------

# comment ::= "--" [^#x0A]*   (blanked before parsing: tokens.blank_comments)


def _string_value(text: str, loc: int, raw: str) -> str:
    """Decode the string literal ``raw`` found at ``loc``: its JSON escapes, or why not."""
    if len(raw) > 1 and "\\" not in raw:
        return raw[1:-1]
    try:
        return tokens.decode_string(raw)
    except TokenError as error:
        raise pp.ParseFatalException(text, loc + error.offset, error.message) from None


# string ::= '"' ( [^"\#x0A#x0D] | escape )* '"'
# (a lone '"' is matched too, to say that the string is not closed)
_STRING = tokens.STRING
string_literal = pp.Regex(_STRING).set_name("a string")
string_literal.set_parse_action(lambda text, loc, tokens: _string_value(text, loc, tokens[0]))


def _item_value(text: str, loc: int, raw: str) -> str:
    """Bare words as they are (runs of spaces as one), a string literal decoded."""
    if raw[0] == '"':
        return _string_value(text, loc, raw)
    return raw if "  " not in raw and "\t" not in raw else " ".join(raw.split())


def _raw_string_value(text: str, loc: int, tokens: pp.ParseResults) -> str:
    raw = tokens[0]
    if len(raw) == 3:
        raise pp.ParseFatalException(text, loc, 'unclosed raw string: it ends with `"""`')
    return raw[3:-3]


# raw_string ::= '"""' .* '"""'
raw_string = pp.Regex(f'{tokens.RAW_STRING}|"""').set_name('a raw string `"""...."""`')
raw_string.set_parse_action(_raw_string_value)


def _new_name(what: str) -> Callable[[str, int, pp.ParseResults], str]:
    """The parse action of the name of ``what`` being defined: lower-cased, not a reserved word."""
    def action(text: str, loc: int, tokens: pp.ParseResults) -> str:
        word = tokens[0]
        if word.lower() == ast.DEFAULT_KITCHEN and what == "a kitchen":
            raise pp.ParseFatalException(
                text, loc, "`kitchen` is the knowledge base's default kitchen and cannot be redefined")
        if word.upper() in KEYWORDS:
            raise pp.ParseFatalException(
                text, loc, f"`{word}` is a reserved word and cannot name {what}")
        return word.lower()
    return action


def _reference(node_class: type[ast.KitchenRef] | type[ast.CostRef], what: str,
               allowed: tuple[str, ...] = ()) -> Callable[[str, int, pp.ParseResults], ast.Node]:
    """The parse action of a name where ``what`` is used: not a reserved word, but ``allowed``."""
    def action(text: str, loc: int, tokens: pp.ParseResults) -> ast.Node:
        word = tokens[0]
        if word.upper() in KEYWORDS and word.lower() not in allowed:
            raise pp.ParseException(text, loc, f"`{word}` is a reserved word, not {what}")
        return node_class(word.lower(), span=_span(text, loc, loc + len(word)))
    return action


# name ::= [A-Za-z_] [A-Za-z0-9_]*
name = pp.Regex(tokens.NAME).set_name("a name")

# word ::= [\w] [\w'-]*
word = pp.Regex(tokens.WORD).set_name("a word")

MAX_DIGITS = 18
"""The most digits a whole number of FoonQL may have (a count, a time step, a seed)."""


def _numeric(text: str, loc: int, tokens: pp.ParseResults) -> int | float:
    """A number token's value: a whole number of at most :data:`MAX_DIGITS` digits, or a finite real."""
    written = tokens[0]
    if not re.search("[.eE]", written):
        digits = len(written.lstrip("+-"))
        if digits > MAX_DIGITS:
            raise pp.ParseFatalException(text, loc, f"expected a whole number of at most {MAX_DIGITS} digits, "
                                         f"found {digits:,} digits")
        return int(written)
    value = float(written)
    if not math.isfinite(value):
        raise pp.ParseFatalException(text, loc, "expected a number of at most about 1.8e308, found "
                                     f"`{shorten(written, 40)}`")
    return value


# integer ::= [0-9]+
integer = pp.Regex(tokens.INTEGER).set_name("a whole number")
integer.set_parse_action(_numeric)

# number ::= [+-]? ( [0-9]+ ( "." [0-9]* )? | "." [0-9]+ ) ( [eE] [+-]? [0-9]+ )?
number = pp.Regex(tokens.NUMBER)
number.set_name("a number")
number.set_parse_action(_numeric)

# level ::= "1" | "2" | "3"
level = pp.Regex(r"[123](?![\w.])").set_name("a level (1, 2 or 3)")
level.set_parse_action(lambda tokens: int(tokens[0]))


def _comma_list(item: pp.ParserElement) -> pp.ParserElement:
    """``item ( "," item )*``, committed to an item after each comma."""
    return item + pp.ZeroOrMore(COMMA - item)


def _named(token: pp.ParserElement, description: str) -> pp.ParserElement:
    """A copy of ``token`` under another name, for the messages of one place in the grammar."""
    return token.copy().set_name(description)


# --- FOON object notation ------------------------------------------------------------

# item ::= string | word ( " " word )*
# (inside parentheses, braces and brackets a label may be several bare words)
_BARE = tokens.BARE_WORDS
_item = pp.Regex(f"{_STRING}|{_BARE}").set_name("a string or words")
_item.set_parse_action(lambda text, loc, tokens: _item_value(text, loc, tokens[0]))

# state ::= item ( "{" item ( "," item )* "}" | "[" item "]" )?
_ingredients = (
    LBRACE - _comma_list(_named(_item, "an ingredient")("ingredients*"))
    - _punctuation("}", "`,` or `}`")
).set_name("ingredients")
_related = (LBRACK - _named(_item, "a related object")("related") - _punctuation("]")).set_name(
    "a related object")
state = _Node(
    _named(_item, "a state")("label") + pp.Opt(_ingredients | _related),
    lambda t, span: ast.StateLiteral(t["label"], tuple(t.get("ingredients", ())),
                                     t.get("related"), span=span),
).set_name("a state")


def _object_body() -> pp.ParserElement:
    # object ::= string ( "(" state ( "," state )* ")" )?
    states = (LPAR - _comma_list(state("states*")) - _punctuation(")", "`,` or `)`")).set_name(
        "states")
    return string_literal("label") + pp.Opt(states)


def _object(tokens: pp.ParseResults, span: Span) -> ast.ObjectLiteral:
    return ast.ObjectLiteral(tokens["label"], tuple(tokens.get("states", ())), span=span)


def _goal(tokens: pp.ParseResults, span: Span) -> ast.Goal:
    if "states" in tokens:
        return _object(tokens, span)
    return ast.Phrase(tokens["label"], span=span)


# The same notation as regular expressions: a fast path, several times quicker than
# the rules, for object literals and kitchen sets that are well formed. What it does not
# take whole (it refuses a "(" or "{" it could not read) goes to the rules, which say
# what is wrong. tests/query/test_grammar.py checks that both give the same nodes.
_ITEM = f"(?:{_CLOSED_STRING}|{_BARE})"
_ITEM_RE = re.compile(_ITEM)
_SEPARATOR = re.compile(r"\s*[,({]\s*")


def _state_pattern(named: bool) -> str:
    def group(name: str, pattern: str) -> str:
        return f"(?P<{name}>{pattern})" if named else f"(?:{pattern})"
    return (group("label", _ITEM)
            + r"(?:\s*\{\s*" + group("ingredients", rf"{_ITEM}(?:\s*,\s*{_ITEM})*") + r"\s*\}"
            + r"|\s*\[\s*" + group("related", _ITEM) + r"\s*\])?")


_STATE = _state_pattern(named=False)
_STATE_PARTS = re.compile(_state_pattern(named=True))
_OBJECT = rf"{_CLOSED_STRING}(?:\s*\(\s*{_STATE}(?:\s*,\s*{_STATE})*\s*\))?"
_OBJECT_PARTS = re.compile(
    rf"(?P<label>{_CLOSED_STRING})(?P<states>\s*\(\s*{_STATE}(?:\s*,\s*{_STATE})*\s*\))?")
_fast_object = pp.Regex(rf"{_OBJECT}(?!\s*\()").set_name("a well-formed object literal")
_fast_kitchen_set = pp.Regex(rf"\{{\s*(?:{_OBJECT}(?:\s*,\s*{_OBJECT})*)?\s*\}}")
_fast_kitchen_set.set_name("a well-formed kitchen set")


def _parts(pattern: re.Pattern, text: str, start: int, end: int) -> Iterator[re.Match]:
    """The matches of ``pattern`` in ``text[start:end]``, after each "(", "{" or ","."""
    while (separator := _SEPARATOR.match(text, start, end)) is not None:
        match = pattern.match(text, separator.end(), end)
        if match is None:
            return
        yield match
        start = match.end()


def _fast_state(text: str, parts: re.Match) -> ast.StateLiteral:
    ingredients = ()
    if parts["ingredients"] is not None:
        ingredients = tuple(_item_value(text, item.start(), item[0])
                            for item in _ITEM_RE.finditer(text, *parts.span("ingredients")))
    related = parts["related"]
    if related is not None:
        related = _item_value(text, parts.start("related"), related)
    return ast.StateLiteral(_item_value(text, parts.start(), parts["label"]), ingredients,
                            related, span=_span(text, *parts.span()))


def _fast_literal(text: str, parts: re.Match, as_goal: bool = False) -> ast.Goal:
    label = _string_value(text, parts.start(), parts["label"])
    span = _span(text, *parts.span())
    if parts["states"] is not None:
        states = tuple(_fast_state(text, state)
                       for state in _parts(_STATE_PARTS, text, *parts.span("states")))
        return ast.ObjectLiteral(label, states, span=span)
    return ast.Phrase(label, span=span) if as_goal else ast.ObjectLiteral(label, span=span)


def _fast_action(as_goal: bool) -> Callable[[str, int, pp.ParseResults], ast.Goal]:
    def action(text: str, loc: int, tokens: pp.ParseResults) -> ast.Goal:
        return _fast_literal(text, _OBJECT_PARTS.match(text, loc), as_goal)
    return action


_object_by_rules = _Node(_object_body(), _object).set_name("an object (a label in quotes)")
object_literal = (
    _fast_object.copy().set_parse_action(_fast_action(as_goal=False)) | _object_by_rules
).set_name("an object (a label in quotes)").set_parse_action(_single)

# goal ::= object        /* a string alone is a phrase, with states an object */
_GOAL = "a goal (a phrase or an object, in quotes)"
_goal_alternatives = (_fast_object.copy().set_parse_action(_fast_action(as_goal=True)),
                      _Node(_object_body(), _goal))
goal = pp.MatchFirst(_goal_alternatives).set_name(_GOAL)


def named_goal(results_name: str) -> pp.ParserElement:
    """:data:`goal` under ``results_name``, each alternative named (the name then holds the node itself)."""
    return pp.MatchFirst([alternative(results_name) for alternative in _goal_alternatives]).set_name(_GOAL)

# states ::= ( state ( "," state )* )?   (an object's states without the parentheses)
state_list = pp.Opt(_comma_list(state("states*"))).set_name("states")
state_list.parse_with_tabs()

# --- kitchens ------------------------------------------------------------------------


def _fast_kitchen_literal(text: str, loc: int, tokens: pp.ParseResults) -> ast.KitchenLiteral:
    end = loc + len(tokens[0])
    items = tuple(_fast_literal(text, item) for item in _parts(_OBJECT_PARTS, text, loc, end))
    return ast.KitchenLiteral(items, span=_span(text, loc, end))


def _braced(item: pp.ParserElement, items: str, one: str,
            node_class: type[ast.KitchenLiteral] | type[ast.CostLiteral]) -> pp.ParserElement:
    """``"{" ( item ( "," item )* )? "}"``, giving ``node_class(items)``."""
    listed = (_comma_list(item("items*")) - _punctuation("}", "`,` or `}`")).set_name(items)
    return _Node(
        LBRACE - (_punctuation("}") | listed).set_name(f"{one} or `}}`"),
        lambda t, span: node_class(tuple(t.get("items", ())), span=span),
    )


# kitchen_set ::= "{" ( object ( "," object )* )? "}"
_kitchen_set_by_rules = _braced(object_literal, "objects", "an object", ast.KitchenLiteral).set_name(
    "a kitchen set")
kitchen_set = (
    _fast_kitchen_set.set_parse_action(_fast_kitchen_literal) | _kitchen_set_by_rules
).set_name("a kitchen set")

_A_KITCHEN = "a kitchen (a name or `{`)"
_nested_kitchen = pp.Forward().set_name(_A_KITCHEN)
# kitchen_term ::= name | "KITCHEN" | kitchen_set | "(" kitchen_expr ")"
# (the name takes ``kitchen`` too: the default kitchen, KitchenRef("kitchen"))
kitchen_term = (
    name.copy().set_parse_action(_reference(ast.KitchenRef, "a kitchen", (ast.DEFAULT_KITCHEN,)))
    | kitchen_set
    | (LPAR - _nested_kitchen - _punctuation(")", "`+`, `-` or `)`")).set_parse_action(_middle)
).set_name(_A_KITCHEN)


def _fold_kitchens(tokens: pp.ParseResults) -> ast.KitchenExpr:
    """``term (op term)*`` as a left-to-right tree (read by position: names cost a call each)."""
    result = tokens[0]
    for index in range(1, len(tokens), 2):
        right = tokens[index + 1]
        result = ast.KitchenCombination(tokens[index], result, right, span=_joined(result, right))
    return result


# kitchen_expr ::= kitchen_term ( ( "+" | "-" ) kitchen_term )*
_kitchen_operator = pp.one_of("+ -").set_name("`+` or `-`")
# (no span of its own: a combination spans its operands, a single term is itself)
kitchen_expr = (
    kitchen_term + pp.ZeroOrMore(_kitchen_operator - kitchen_term)
).set_parse_action(_fold_kitchens).set_name(_A_KITCHEN)
_nested_kitchen <<= kitchen_expr

kitchen_name = name.copy().set_parse_action(_new_name("a kitchen")).set_name("a kitchen name")

# --- cost tables -----------------------------------------------------------------------

# cost_entry ::= item "=" number
cost_entry = _Node(
    _named(_item, "a motion type")("motion") - EQUALS - _named(number, "a cost (a number)")("cost"),
    lambda t, span: ast.CostEntry(t["motion"], t["cost"], span=span),
).set_name("a motion type")
# cost_table ::= "{" ( cost_entry ( "," cost_entry )* )? "}"
cost_table = _braced(cost_entry, "costs", "a motion type", ast.CostLiteral).set_name(
    "a cost table")
# cost_expr ::= "BY" "SUCCESS" "RATE" | cost_table | name
cost_expr = (
    _Node(BY - SUCCESS - RATE, lambda t, span: ast.CostsBySuccessRate(span=span))
    | cost_table | name.copy().set_parse_action(_reference(ast.CostRef, "a cost table"))
).set_name("a cost table (`{`, `BY SUCCESS RATE` or a name)").set_parse_action(_single)
_cost_file = _Node(FROM - string_literal("path"), lambda t, span: ast.CostFile(t["path"], span=span))
cost_table_name = name.copy().set_parse_action(_new_name("a cost table")).set_name(
    "a cost table name")
