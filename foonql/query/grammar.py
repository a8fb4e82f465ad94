"""The FoonQL grammar in pyparsing, building :mod:`foonql.query.ast` nodes as it parses.

Each rule stands under a comment with its production from ``docs/grammar.md``.
Every statement, and every construct inside one, is committed to once its
first token has matched (pyparsing's ``-`` operator), so an error is reported
where it happens and names what was expected there. Element names (set with
``set_name``) are written for those messages: keywords and punctuation in
backticks, everything else as a phrase ("a state"). The grammar raises
pyparsing exceptions; :func:`foonql.query.parse.parse_query` turns them into
:class:`~foonql.errors.QuerySyntaxError`.

The elements can be used on their own, for instance in tests:

>>> text = '"sandwich" (contains {"peanut butter", jelly}, on [plate])'
>>> literal = object_literal.parse_string(text, parse_all=True)[0]
>>> literal.label, literal.states[0].ingredients, literal.states[1].related
('sandwich', ('peanut butter', 'jelly'), 'plate')
"""

from __future__ import annotations

import json
import re
from bisect import bisect_right
from collections.abc import Callable, Iterator
from contextlib import contextmanager
from contextvars import ContextVar
from functools import lru_cache

import pyparsing as pp

from foonql.errors import Span
from foonql.query import ast

__all__ = [
    "KEYWORDS",
    "STATEMENT_KEYWORDS",
    "STATEMENT",
    "quote_string",
    "source_name",
    "blank_comments",
    "string_literal",
    "object_literal",
    "goal",
    "kitchen_expr",
    "statement",
    "script",
]

# --- spans ----------------------------------------------------------------------

_SOURCE: ContextVar[str] = ContextVar("foonql_query_source", default="<string>")


@contextmanager
def source_name(source: str) -> Iterator[None]:
    """Within this block, the spans the grammar builds name ``source`` as their text."""
    token = _SOURCE.set(source)
    try:
        yield
    finally:
        _SOURCE.reset(token)


@lru_cache(maxsize=8)
def _line_starts(text: str) -> tuple[int, ...]:
    return (0, *(match.end() for match in re.finditer("\n", text)))


def _span(text: str, start: int, end: int) -> Span:
    starts = _line_starts(text)
    line = bisect_right(starts, start)
    return Span(start, end, line, start - starts[line - 1] + 1, _SOURCE.get())


def _joined(first: ast.Node, last: ast.Node) -> Span:
    """The span from the start of ``first`` to the end of ``last``."""
    return Span(first.span.start, last.span.end, first.span.line, first.span.col,
                first.span.source)


class _Node(pp.ParseElementEnhance):
    """Match ``expr``, then build one syntax node from its tokens and the span it covers."""

    def __init__(self, expr: pp.ParserElement,
                 build: Callable[[pp.ParseResults, Span], ast.Node]) -> None:
        super().__init__(expr)
        self.build = build
        self.saveAsList = False  # one node, not the list of tokens ``expr`` may give

    def parseImpl(self, instring, loc, do_actions=True):  # noqa: N802 (pyparsing's hook)
        end, tokens = super().parseImpl(instring, loc, do_actions)
        if not do_actions:
            return end, tokens
        return end, [self.build(tokens, _span(instring, loc, end))]


class _ByFirstWord(pp.MatchFirst):
    """The alternative that the first word names, without trying the others in turn.

    ``alternatives`` maps an upper-case word to the element that starts with it.
    """

    def __init__(self, alternatives: dict[str, pp.ParserElement]) -> None:
        super().__init__(list(alternatives.values()))
        self.alternatives = alternatives

    def parseImpl(self, instring, loc, do_actions=True):  # noqa: N802 (pyparsing's hook)
        start = self.preParse(instring, loc)  # a MatchFirst leaves that to its alternatives
        word = _FIRST_WORD.match(instring, start)
        alternative = word and self.alternatives.get(word[0].upper())
        if alternative is None:
            raise pp.ParseException(instring, start, self.errmsg, self)
        return alternative._parse(instring, start, do_actions)


_FIRST_WORD = re.compile(r"[A-Za-z]+")


def _either(names: list[str]) -> str:
    """``a``, ``a or b``, ``a, b or c``."""
    return names[0] if len(names) == 1 else f"{', '.join(names[:-1])} or {names[-1]}"


# --- keywords and punctuation ------------------------------------------------------

STATEMENT_KEYWORDS = (
    "LOAD", "KITCHEN", "COSTS", "MAKE", "SIMULATE", "SHOW", "CENTRALITY", "FREQUENCY",
    "PROJECTION", "EXPORT", "STATS", "SPARQL", "GENERATE", "ASSERT",
)
"""The words a statement starts with."""

STATEMENT = "a statement"
"""What the grammar expects where a statement may start (the name of that element)."""

_CLAUSE_WORDS = (
    "AT", "AVOIDS", "BOTTOM", "BY", "DATASET", "FOUND", "FRAMES", "FROM", "GIVEN", "HAS", "LAMBDA",
    "LEVEL", "LIMIT", "MOTION", "NOT", "OBJECT", "OBJECTS", "OF", "PLOT", "RATE", "SEED",
    "SUCCESS", "TO", "TOP", "UNITS", "USES", "USING", "WHERE",
)
_LOGIC_WORDS = ("and", "or")
_LIKE = ast.MATCH_OPERATORS[1]
_VALUE_WORDS = (ast.STRATEGIES + ast.CENTRALITY_MEASURES + ast.EXPORT_FORMATS + ast.LABEL_KINDS
                + ast.UNIT_FIELDS + ast.LABEL_FIELDS + ast.SIDES + ast.MEASURES + _LOGIC_WORDS
                + (_LIKE,))

KEYWORDS = frozenset(STATEMENT_KEYWORDS + _CLAUSE_WORDS + tuple(w.upper() for w in _VALUE_WORDS))
"""Every reserved word of FoonQL, upper-case; none can name a kitchen."""


def _keywords(words: tuple[str, ...]) -> tuple[pp.CaselessKeyword, ...]:
    return tuple(keyword.set_name(f"`{keyword.match}`")
                 for keyword in pp.CaselessKeyword.using_each(words))


(
    LOAD, KITCHEN, COSTS, MAKE, SIMULATE, SHOW, CENTRALITY, FREQUENCY, PROJECTION, EXPORT,
    STATS, SPARQL, GENERATE, ASSERT,
) = _keywords(STATEMENT_KEYWORDS)
(
    AT, AVOIDS, BOTTOM, BY, DATASET, FOUND, FRAMES, FROM, GIVEN, HAS, LAMBDA, LEVEL, LIMIT, MOTION,
    NOT, OBJECT, OBJECTS, OF, PLOT, RATE, SEED, SUCCESS, TO, TOP, UNITS, USES, USING, WHERE,
) = _keywords(_CLAUSE_WORDS)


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

_CLOSED_STRING = r'"(?:[^"\\\n\r]|\\.)*"'
_RAW_STRING = r'"""(?:.|\n)*?"""'

# comment ::= "--" [^#x0A]*
_COMMENTS_AND_STRINGS = re.compile(rf"{_RAW_STRING}|{_CLOSED_STRING}|--[^\n]*")


def blank_comments(text: str) -> str:
    """``text`` with each comment replaced by as many spaces: same offsets, same lines.

    Comments are blanked before parsing rather than skipped with pyparsing's
    ``ignore()``, which tries the comment before every token and made parsing
    three times slower.

    >>> blank_comments('STATS ; -- "counts"\\nLOAD "a--b" ;')
    'STATS ;            \\nLOAD "a--b" ;'
    """
    if "--" not in text:
        return text
    return _COMMENTS_AND_STRINGS.sub(
        lambda match: " " * len(match[0]) if match[0].startswith("--") else match[0], text)


def _string_value(text: str, loc: int, raw: str) -> str:
    """Decode the string literal ``raw`` found at ``loc``: its JSON escapes, or why not."""
    if len(raw) == 1:
        raise pp.ParseFatalException(
            text, loc, 'unclosed string: a string ends with `"` on its line')
    if "\\" not in raw:
        return raw[1:-1]
    try:
        return json.loads(raw, strict=False)
    except json.JSONDecodeError as error:
        start = error.pos - 1 if error.msg.startswith("Invalid \\u") else error.pos
        bad = raw[start:start + (6 if raw[start + 1] == "u" else 2)]
        raise pp.ParseFatalException(text, loc + start, f"invalid escape `{bad}` in a string")


# string ::= '"' ( [^"\#x0A#x0D] | escape )* '"'
# (a lone '"' is matched too, to say that the string is not closed)
_STRING = f'{_CLOSED_STRING}|"'
string_literal = pp.Regex(_STRING).set_name("a string")
string_literal.set_parse_action(lambda text, loc, tokens: _string_value(text, loc, tokens[0]))


def _item_value(text: str, loc: int, raw: str) -> str:
    """A bare word as it is, a string literal decoded."""
    return _string_value(text, loc, raw) if raw[0] == '"' else raw


def _raw_string_value(text: str, loc: int, tokens: pp.ParseResults) -> str:
    raw = tokens[0]
    if len(raw) == 3:
        raise pp.ParseFatalException(text, loc, 'unclosed raw string: it ends with `"""`')
    return raw[3:-3]


# raw_string ::= '"""' .* '"""'
raw_string = pp.Regex(f'{_RAW_STRING}|"""').set_name('a raw string `"""...."""`')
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
name = pp.Regex(r"[A-Za-z_][A-Za-z0-9_]*(?!\w)").set_name("a name")

# word ::= [\w] [\w'-]*
_WORD = r"\w[\w'-]*"
word = pp.Regex(_WORD).set_name("a word")

# integer ::= [0-9]+
integer = pp.Regex(r"[0-9]+(?![\w.])").set_name("a whole number")
integer.set_parse_action(lambda tokens: int(tokens[0]))

# number ::= [+-]? ( [0-9]+ ( "." [0-9]* )? | "." [0-9]+ ) ( [eE] [+-]? [0-9]+ )?
number = pp.Regex(r"[+-]?(?:[0-9]+(?:\.[0-9]*)?|\.[0-9]+)(?:[eE][+-]?[0-9]+)?(?![\w.])")
number.set_name("a number")
number.set_parse_action(lambda tokens: float(tokens[0]) if re.search("[.eE]", tokens[0])
                        else int(tokens[0]))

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

# item ::= string | word
_item = pp.Regex(f"{_STRING}|{_WORD}").set_name("a string or a word")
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
_ITEM = f"(?:{_CLOSED_STRING}|{_WORD})"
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
).set_name("an object (a label in quotes)")

# goal ::= object        /* a string alone is a phrase, with states an object */
goal = (
    _fast_object.copy().set_parse_action(_fast_action(as_goal=True))
    | _Node(_object_body(), _goal)
).set_name("a goal (a phrase or an object, in quotes)")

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
kitchen_expr = pp.Forward().set_name(_A_KITCHEN)
# kitchen_term ::= name | "KITCHEN" | kitchen_set | "(" kitchen_expr ")"
# (the name takes ``kitchen`` too: the default kitchen, KitchenRef("kitchen"))
kitchen_term = (
    name.copy().set_parse_action(_reference(ast.KitchenRef, "a kitchen", (ast.DEFAULT_KITCHEN,)))
    | kitchen_set
    | _Node(LPAR - kitchen_expr("inner") - _punctuation(")", "`+`, `-` or `)`"),
            lambda t, span: t["inner"])
).set_name(_A_KITCHEN)


def _fold_kitchens(tokens: pp.ParseResults, _span: Span) -> ast.KitchenExpr:
    result, *rest = tokens["operands"]
    for operator, right in zip(tokens.get("operators", ()), rest):
        result = ast.KitchenCombination(operator, result, right, span=_joined(result, right))
    return result


# kitchen_expr ::= kitchen_term ( ( "+" | "-" ) kitchen_term )*
_kitchen_operator = pp.one_of("+ -").set_name("`+` or `-`")
kitchen_expr <<= _Node(
    kitchen_term("operands*")
    + pp.ZeroOrMore(_kitchen_operator("operators*") - kitchen_term("operands*")),
    _fold_kitchens,
).set_name(_A_KITCHEN)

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
).set_name("a cost table (`{`, `BY SUCCESS RATE` or a name)")
_cost_file = _Node(FROM - string_literal("path"), lambda t, span: ast.CostFile(t["path"], span=span))
cost_table_name = name.copy().set_parse_action(_new_name("a cost table")).set_name(
    "a cost table name")

# --- clauses ---------------------------------------------------------------------------


def _then_end(*clauses: pp.ParserElement) -> pp.ParserElement:
    """Each of ``clauses`` optionally, in this order, then ``;``.

    A failure names what may still come: the clauses not yet given, and ``;``.
    """
    tail = SEMI
    names = [SEMI.customName]
    for clause in reversed(clauses):
        names.insert(0, clause.customName)
        tail = ((clause - tail) | tail).set_name(_either(names))
    return tail


def _clause(keywords: pp.ParserElement, value: pp.ParserElement, label: str) -> pp.ParserElement:
    return (keywords - value).set_name(label)


# using ::= "USING" ( "PAPER" | "OPTIMAL" )
strategy = _choice(ast.STRATEGIES)
using = _clause(USING, strategy("strategy"), "`USING`")
# costs ::= "COSTS" ( cost_expr | "FROM" string )
costs = _clause(COSTS, (cost_expr | _cost_file).set_name(
    "a cost table (`{`, `FROM`, `BY SUCCESS RATE` or a name)")("costs"), "`COSTS`")
# at_level ::= "AT" "LEVEL" level
at_level = _clause(AT - LEVEL, level("level"), "`AT LEVEL`")
# seed ::= "SEED" integer
seed = _clause(SEED, integer("seed"), "`SEED`")
# frames ::= "FRAMES" string
frames = _clause(FRAMES, string_literal("frames"), "`FRAMES`")
# limit ::= "LIMIT" integer
limit = _clause(LIMIT, integer("limit"), "`LIMIT`")
# top ::= "TOP" integer
top = _clause(TOP, integer("top"), "`TOP`")
# bottom ::= "BOTTOM" integer
bottom = _clause(BOTTOM, integer("bottom"), "`BOTTOM`")
# plot ::= "PLOT" string
plot = _clause(PLOT, string_literal("plot"), "`PLOT`")
# to ::= "TO" string
to = _clause(TO, string_literal("path"), "`TO`")
# regularization ::= "LAMBDA" number
regularization = _clause(LAMBDA, number("regularization"), "`LAMBDA`")

# --- conditions --------------------------------------------------------------------------


def _grouped(node_class: type[ast.And] | type[ast.Or], operands: list) -> ast.Condition:
    if len(operands) == 1:
        return operands[0]
    return node_class(tuple(operands), span=_joined(operands[0], operands[-1]))


def _fold_condition(tokens: pp.ParseResults, _span: Span) -> ast.Condition:
    """Operands joined by ``and`` and ``or``, AND binding tighter: ``a or b and c``."""
    first, *rest = tokens["operands"]
    conjunctions = [[first]]
    for operator, operand in zip(tokens.get("operators", ()), rest):
        if operator == "or":
            conjunctions.append([operand])
        else:
            conjunctions[-1].append(operand)
    return _grouped(ast.Or, [_grouped(ast.And, operands) for operands in conjunctions])


_LOGIC = _choice(_LOGIC_WORDS)


def _condition(test: pp.ParserElement, description: str) -> pp.ParserElement:
    """condition<T>: ``test`` combined with NOT, AND, OR and parentheses."""
    condition = pp.Forward().set_name(description)
    negation = pp.Forward().set_name(description)
    # negation<T> ::= "NOT" negation<T> | "(" condition<T> ")" | T
    negation <<= (
        test
        | _Node(NOT - negation("operand"), lambda t, span: ast.Not(t["operand"], span=span))
        | _Node(LPAR - condition("inner") - _punctuation(")", "`AND`, `OR` or `)`"),
                lambda t, span: t["inner"])
    ).set_name(description)
    # condition<T>   ::= conjunction<T> ( "OR" conjunction<T> )*
    # conjunction<T> ::= negation<T> ( "AND" negation<T> )*
    # (read as one flat list of negations and operators, then folded by precedence:
    # a rule per level cost a dozen parse calls per test)
    condition <<= _Node(
        negation("operands*") + pp.ZeroOrMore(_LOGIC("operators*") - negation("operands*")),
        _fold_condition,
    ).set_name(description)
    return condition


# match ::= "=" | "LIKE"
match_operator = (pp.Literal("=") | _choice((_LIKE,))).set_name("`=` or `like`")


def _field_test(fields: tuple[str, ...]) -> pp.ParserElement:
    return _Node(
        _choice(fields)("field") - match_operator("operator") - string_literal("value"),
        lambda t, span: ast.FieldTest(t["field"], t["operator"], t["value"], span=span),
    ).set_name(f"a test on {_either([f'`{field}`' for field in fields])}")


# unit_test ::= ( "MOTION" | "STATE" | "SOURCE" ) match string
#             | ( "INPUT" | "OUTPUT" ) "HAS" object
_has_test = _Node(
    _choice(ast.SIDES)("side") - HAS - object_literal("item"),
    lambda t, span: ast.HasTest(t["side"], t["item"], span=span),
).set_name("a test on `input` or `output`")
unit_test = (_field_test(ast.UNIT_FIELDS) | _has_test).set_name("a unit test")
unit_condition = _condition(
    unit_test, "a condition (on `motion`, `state`, `source`, `input` or `output`)")
# label_test ::= "LABEL" match string
label_test = _field_test(ast.LABEL_FIELDS)
label_condition = _condition(label_test, "a condition (on `label`)")

# --- statements ------------------------------------------------------------------------


def _statement(expr: pp.ParserElement, build: Callable[[pp.ParseResults, Span], ast.Node],
               description: str) -> pp.ParserElement:
    return _Node(expr, build).set_name(description)


# load ::= "LOAD" "DATASET"? string ( "," string )* ";"
load = _statement(
    LOAD - pp.Opt(DATASET("dataset")) - _comma_list(string_literal("paths*")) - _punctuation(";", "`,` or `;`"),
    lambda t, span: ast.Load(tuple(t["paths"]), "dataset" in t, span=span),
    "a LOAD statement",
)


def _kitchen(tokens: pp.ParseResults, span: Span) -> ast.Statement:
    if "value" in tokens:
        return ast.DefineKitchen(tokens["name"], tokens["value"], span=span)
    return ast.ReadKitchen(tokens["name"], tokens["path"], span=span)


# kitchen ::= "KITCHEN" name ( "=" kitchen_expr | "FROM" string ) ";"
kitchen = _statement(
    KITCHEN - kitchen_name("name")
    - ((EQUALS - kitchen_expr("value")) | (FROM - string_literal("path"))).set_name(
        "`=` or `FROM`")
    - SEMI,
    _kitchen,
    "a KITCHEN statement",
)

# costs_def ::= "COSTS" name ( "=" cost_expr | "FROM" string ) ";"
costs_def = _statement(
    COSTS - cost_table_name("name")
    - ((EQUALS - cost_expr("value")) | _cost_file("value")).set_name("`=` or `FROM`") - SEMI,
    lambda t, span: ast.DefineCosts(t["name"], t["value"], span=span),
    "a COSTS statement",
)

# make_head ::= "MAKE" goal "GIVEN" kitchen_expr
make_head = (MAKE - goal("goal") - GIVEN - kitchen_expr("kitchen")).set_name(
    "`MAKE` goal `GIVEN` kitchen")


def _make(tokens: pp.ParseResults, span: Span) -> ast.Make:
    return ast.Make(tokens["goal"], tokens["kitchen"], tokens.get("strategy"),
                    tokens.get("level"), tokens.get("costs"), span=span)


# make ::= make_head using? costs? at_level? ";"
make = _statement(make_head - _then_end(using, costs, at_level), _make, "a MAKE statement")
# simulate ::= "SIMULATE" make_head using? costs? at_level? seed? frames? ";"
simulate = _statement(
    SIMULATE - make_head - _then_end(using, costs, at_level, seed, frames),
    lambda t, span: ast.Simulate(_make(t, span), t.get("seed"), t.get("frames"), span=span),
    "a SIMULATE statement",
)


def _show(tokens: pp.ParseResults, span: Span) -> ast.Statement:
    if "units" in tokens:
        return ast.ShowUnits(tokens.get("where"), tokens.get("limit"), span=span)
    return ast.ShowLabels(tokens["kind"], tokens.get("where"), tokens.get("limit"), span=span)


# label_kind ::= "OBJECTS" | "MOTIONS" | "STATES"
label_kind = _choice(ast.LABEL_KINDS)
# show ::= "SHOW" ( "UNITS" ( "WHERE" condition<unit_test> )?
#                 | label_kind ( "WHERE" condition<label_test> )? ) limit? ";"
show = _statement(
    SHOW - (
        (UNITS("units") - _then_end(_clause(WHERE, unit_condition("where"), "`WHERE`"), limit))
        | (label_kind("kind")
           - _then_end(_clause(WHERE, label_condition("where"), "`WHERE`"), limit))
    ).set_name("`UNITS`, `OBJECTS`, `MOTIONS` or `STATES`"),
    _show,
    "a SHOW statement",
)

# analysis_options ::= at_level? top? bottom? plot?
_analysis_options = (at_level, top, bottom, plot)
# measure ::= "DEGREE" | "EIGENVECTOR" | "KATZ"
measure = _choice(ast.CENTRALITY_MEASURES)
# format ::= "TURTLE" | "NTRIPLES" | "JSONLD" | "FOON" | "JSON"
export_format = _choice(ast.EXPORT_FORMATS)


def _analysis(node_class: type[ast.Analysis], subject: str) -> Callable[..., ast.Analysis]:
    def build(tokens: pp.ParseResults, span: Span) -> ast.Analysis:
        return node_class(tokens[subject], level=tokens.get("level"), top=tokens.get("top"),
                          bottom=tokens.get("bottom"), plot=tokens.get("plot"), span=span)
    return build


# centrality ::= "CENTRALITY" measure "OF" "OBJECTS" analysis_options ";"
centrality = _statement(
    CENTRALITY - measure("measure") - OF - OBJECTS
    - _then_end(*_analysis_options),
    _analysis(ast.Centrality, "measure"),
    "a CENTRALITY statement",
)
# frequency ::= "FREQUENCY" "OF" label_kind analysis_options ";"
frequency = _statement(
    FREQUENCY - OF - label_kind("kind") - _then_end(*_analysis_options),
    _analysis(ast.Frequency, "kind"),
    "a FREQUENCY statement",
)
# projection ::= "PROJECTION" at_level? to? ";"
projection = _statement(
    PROJECTION - _then_end(at_level, to),
    lambda t, span: ast.Projection(t.get("level"), t.get("path"), span=span),
    "a PROJECTION statement",
)
# export ::= "EXPORT" format "TO" string ";"
export = _statement(
    EXPORT - export_format("format") - TO - string_literal("path") - SEMI,
    lambda t, span: ast.Export(t["format"], t["path"], span=span),
    "an EXPORT statement",
)
# stats ::= "STATS" ";"
stats = _statement(STATS - SEMI, lambda t, span: ast.Stats(span=span), "a STATS statement")
# sparql ::= "SPARQL" ( raw_string | string ) ";"
sparql = _statement(
    SPARQL - (raw_string | string_literal).set_name("a query (a string)")("query") - SEMI,
    lambda t, span: ast.Sparql(t["query"], span=span),
    "a SPARQL statement",
)

# degree_value ::= word "=" number
degree_value = _Node(
    _named(word, "a degree (`x`, `y`, `z`, `phi`, `theta` or `psi`)")("degree") - EQUALS
    - number("value"),
    lambda t, span: ast.DegreeValue(t["degree"].lower(), float(t["value"]), span=span),
).set_name("a degree value")
# constraint ::= integer "(" degree_value ( "," degree_value )* ")"
constraint = _Node(
    _named(integer, "a time step (a whole number)")("time") - LPAR
    - _comma_list(degree_value("values*")) - _punctuation(")", "`,` or `)`"),
    lambda t, span: ast.MotionConstraint(t["time"], tuple(t["values"]), span=span),
).set_name("a constraint")
# generate ::= "GENERATE" "MOTION" string "AT" constraint ( "," "AT" constraint )*
#              regularization? to? plot? ";"
generate = _statement(
    GENERATE - MOTION - string_literal("motion") - AT - constraint("constraints*")
    - pp.ZeroOrMore(COMMA - AT - constraint("constraints*")) - _then_end(regularization, to, plot),
    lambda t, span: ast.GenerateMotion(
        t["motion"], tuple(t["constraints"]),
        None if "regularization" not in t else float(t["regularization"]), t.get("path"),
        t.get("plot"), span=span),
    "a GENERATE statement",
)


def _assert(tokens: pp.ParseResults, span: Span) -> ast.Check:
    present = "negated" not in tokens
    if "measure" in tokens:
        return ast.AssertMeasure(tokens["measure"], tokens["operator"], tokens["value"],
                                 span=span)
    if "motion" in tokens:
        return ast.AssertUsesMotion(tokens["motion"], present, span=span)
    if "item" in tokens:
        return ast.AssertUsesObject(tokens["item"], present, span=span)
    return ast.AssertFound(present, span=span)


# comparison ::= "=" | "!=" | "<" | "<=" | ">" | ">="
comparison = pp.one_of(list(ast.COMPARISONS)).set_name(
    _either([f"`{operator}`" for operator in ast.COMPARISONS]))
_usage = (
    (MOTION - string_literal("motion")) | (OBJECT - object_literal("item"))
).set_name("`MOTION` or `OBJECT`")
# check ::= "NOT"? "FOUND"
#         | ( "STEPS" | "COUNT" | "COST" ) comparison number
#         | ( "NOT"? "USES" | "AVOIDS" ) ( "MOTION" string | "OBJECT" object )
check = (
    (NOT("negated") - (FOUND | (USES - _usage)).set_name("`FOUND` or `USES`"))
    | FOUND
    | (_choice(ast.MEASURES)("measure") - comparison("operator") - number("value"))
    | (USES - _usage)
    | (AVOIDS("negated") - _usage)
).set_name("a check (`FOUND`, `STEPS`, `COUNT`, `COST`, `USES`, `AVOIDS` or `NOT`)")
# assert ::= "ASSERT" check ";"
assert_ = _statement(ASSERT - check - SEMI, _assert, "an ASSERT statement")

# statement ::= load | kitchen | costs_def | make | simulate | show | centrality | frequency
#             | projection | export | stats | sparql | generate | assert
statement = _ByFirstWord(dict(zip(STATEMENT_KEYWORDS, (
    load, kitchen, costs_def, make, simulate, show, centrality, frequency, projection, export, stats,
    sparql, generate, assert_,
)))).set_name(STATEMENT)

# script ::= statement*
# (gives the statements; comments must be blanked first, see blank_comments)
script = (pp.ZeroOrMore(statement) + pp.StringEnd().set_name(STATEMENT)).set_name("a script")
script.parse_with_tabs()


# Characters that str.splitlines() takes as line breaks although JSON leaves them raw.
_LINE_SEPARATORS = str.maketrans({"\x85": "\\u0085", "\u2028": "\\u2028", "\u2029": "\\u2029"})


def quote_string(text: str) -> str:
    """Write ``text`` as a FoonQL string literal, which parses back to ``text``.

    >>> print(quote_string('x" } ; DROP ALL ; #'))
    "x\\" } ; DROP ALL ; #"
    >>> string_literal.parse_string(quote_string('a\\nb "c"'))[0] == 'a\\nb "c"'
    True
    """
    return json.dumps(text, ensure_ascii=False).translate(_LINE_SEPARATORS)

