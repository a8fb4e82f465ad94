"""The FoonQL grammar in pyparsing: clauses, conditions and statements, building :mod:`foonql.query.ast` nodes.

Each rule stands under a comment with its production from ``docs/grammar.md``.
Every statement, and every construct inside one, is committed to once its
first token has matched (pyparsing's ``-`` operator), so an error is reported
where it happens and names what was expected there. Element names (set with
``set_name``) are written for those messages: keywords and punctuation in
backticks, everything else as a phrase ("a state"). The terminals and the FOON
object notation are in :mod:`foonql.query.notation`, built from the token
patterns of :mod:`foonql.query.tokens`, the lexer every reader of FoonQL shares.
The grammar raises pyparsing exceptions; :func:`foonql.query.parse.parse_query`
turns them into :class:`~foonql.errors.QuerySyntaxError`.

Nothing here overrides pyparsing: :data:`STATEMENT_RULES` maps each statement's
first word to its rule, for :func:`~foonql.query.parse.parse_query` to pick
without trying the others.

>>> make = STATEMENT_RULES["MAKE"].parse_string('MAKE "tea" GIVEN kitchen USING paper ;')[0]
>>> make.goal.text, make.kitchen.name, make.strategy
('tea', 'kitchen', 'paper')
"""

from __future__ import annotations

from collections.abc import Callable

import pyparsing as pp

from foonql.errors import Span
from foonql.query import ast, tokens
from foonql.query.tokens import KEYWORDS
from foonql.query.notation import (
    ABOVE,
    ALLOW,
    ASSERT,
    AT,
    AVOIDS,
    BOTTOM,
    CENTRALITY,
    COMMA,
    COSTS,
    DATASET,
    EQUALS,
    EXPAND,
    EXPORT,
    FOUND,
    FOR,
    FRAMES,
    FREQUENCY,
    FROM,
    GENERATE,
    GIVEN,
    HAS,
    KITCHEN,
    LAMBDA,
    LEVEL,
    LIMIT,
    LOAD,
    LPAR,
    MAKE,
    MOTION,
    NOT,
    OBJECT,
    OBJECTS,
    OF,
    PDDL,
    PLOT,
    PROJECTION,
    SEED,
    SEMI,
    SHOW,
    SIMULATE,
    SOURCES,
    SPARQL,
    STATEMENT,
    STATEMENT_KEYWORDS,
    STATS,
    SUBSTITUTES,
    TO,
    TOP,
    UNITS,
    USES,
    USING,
    WHERE,
    WITH,
    _LIKE,
    _Node,
    _choice,
    _comma_list,
    _cost_file,
    _either,
    _middle,
    _joined,
    _named,
    _punctuation,
    _single,
    _span,
    cost_expr,
    cost_table_name,
    named_goal,
    integer,
    kitchen_expr,
    kitchen_name,
    level,
    number,
    object_literal,
    raw_string,
    string_literal,
    word,
)

__all__ = ["KEYWORDS", "STATEMENT", "STATEMENT_KEYWORDS", "STATEMENT_RULES"]

# --- clauses ---------------------------------------------------------------------------


def _threshold(tokens: pp.ParseResults) -> float | None:
    return None if "threshold" not in tokens else float(tokens["threshold"])


def _substitutes(text: str, start: int, tokens: pp.ParseResults, end: int) -> ast.Substitutes:
    """The ``ALLOW SUBSTITUTES [ABOVE n]`` node, its span without the blanks an absent ``ABOVE`` leaves."""
    end = start + len(text[start:end].rstrip())
    return ast.Substitutes(_threshold(tokens), span=_span(text, start, end))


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
strategy = _choice(tokens.MAKE_STRATEGIES)
using = _clause(USING, strategy("strategy"), "`USING`")
# network ::= "WITH" ( "EXPANSION" | "GENERALISATION" | "GENERALIZATION" )
network = _clause(WITH, _choice(tokens.MAKE_NETWORKS)("network"), "`WITH`")
# above ::= "ABOVE" number
above = _clause(ABOVE, number("threshold"), "`ABOVE`")
# substitutes ::= "ALLOW" "SUBSTITUTES" above?
substitutes = pp.Located(ALLOW - SUBSTITUTES - pp.Opt(above)).set_parse_action(
    lambda text, loc, found: _substitutes(text, *found[0])).set_name("`ALLOW SUBSTITUTES`")
# costs ::= "COSTS" ( cost_expr | "FROM" string )
costs = _clause(COSTS, (cost_expr | _cost_file).set_name(
    "a cost table (`{`, `FROM`, `BY SUCCESS RATE` or a name)").set_parse_action(_single)("costs"), "`COSTS`")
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


def _fold_condition(tokens: pp.ParseResults) -> ast.Condition:
    """Operands joined by ``and`` and ``or``, AND binding tighter: ``a or b and c``.

    The tokens are read by position (``operand (operator operand)*``).
    """
    conjunctions = [[tokens[0]]]
    for index in range(1, len(tokens), 2):
        operator, operand = tokens[index], tokens[index + 1]
        if operator == "or":
            conjunctions.append([operand])
        else:
            conjunctions[-1].append(operand)
    return _grouped(ast.Or, [_grouped(ast.And, operands) for operands in conjunctions])


_LOGIC = _choice(tokens.LOGIC_WORDS)


def _condition(test: pp.ParserElement, description: str) -> pp.ParserElement:
    """condition<T>: ``test`` combined with NOT, AND, OR and parentheses."""
    nested = pp.Forward().set_name(description)
    negation = pp.Forward().set_name(description)
    # negation<T> ::= "NOT" negation<T> | "(" condition<T> ")" | T
    negation <<= (
        test
        | _Node(NOT - negation, lambda t, span: ast.Not(t[-1], span=span))
        | (LPAR - nested - _punctuation(")", "`AND`, `OR` or `)`")).set_parse_action(_middle)
    ).set_name(description)
    # condition<T>   ::= conjunction<T> ( "OR" conjunction<T> )*
    # conjunction<T> ::= negation<T> ( "AND" negation<T> )*
    # (read as one flat list of negations and operators, then folded by precedence:
    # a rule per level cost a dozen parse calls per test)
    condition = (
        negation + pp.ZeroOrMore(_LOGIC - negation)
    ).set_parse_action(_fold_condition).set_name(description)
    nested <<= condition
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
    _choice(tokens.SIDES)("side") - HAS - object_literal("item"),
    lambda t, span: ast.HasTest(t["side"], t["item"], span=span),
).set_name("a test on `input` or `output`")
unit_test = (_field_test(tokens.UNIT_FIELDS) | _has_test).set_name("a unit test")
unit_condition = _condition(
    unit_test, "a condition (on `motion`, `state`, `source`, `input` or `output`)")
# label_test ::= "LABEL" match string
label_test = _field_test(tokens.LABEL_FIELDS)
label_condition = _condition(label_test, "a condition (on `label`)")

# --- statements ------------------------------------------------------------------------


def _statement(expr: pp.ParserElement, build: Callable[[pp.ParseResults, Span], ast.Node],
               description: str) -> pp.ParserElement:
    """The rule of one statement, given the text of that statement alone (up to its ``;``).

    Its span runs from its first word to the end of the text it is given (its
    ``;``), so it needs no element of its own to find where it ends.
    """
    def action(text: str, loc: int, tokens: pp.ParseResults) -> ast.Node:
        return build(tokens, _span(text, loc, len(text)))
    return expr.copy().set_parse_action(action).set_name(description)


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
make_head = (MAKE - named_goal("goal") - GIVEN - kitchen_expr("kitchen")).set_name(
    "`MAKE` goal `GIVEN` kitchen")


def _make(tokens: pp.ParseResults, span: Span) -> ast.Make:
    return ast.Make(tokens["goal"], tokens["kitchen"], tokens.get("strategy"),
                    tokens.get("level"), tokens.get("costs"), tokens.get("network"),
                    tokens.get("substitutes"), span=span)


# make_options ::= using? network? substitutes? costs? at_level?
_make_options = (using, network, substitutes("substitutes"), costs, at_level)
# make ::= make_head make_options ";"
make = _statement(make_head - _then_end(*_make_options), _make, "a MAKE statement")
# simulate ::= "SIMULATE" make_head make_options seed? frames? ";"
simulate = _statement(
    SIMULATE - make_head - _then_end(*_make_options, seed, frames),
    lambda t, span: ast.Simulate(_make(t, span), t.get("seed"), t.get("frames"), span=span),
    "a SIMULATE statement",
)


def _show(tokens: pp.ParseResults, span: Span) -> ast.Statement:
    if "make" in tokens:
        return ast.ShowSources(tokens["make"], span=span)
    if "units" in tokens:
        return ast.ShowUnits(tokens.get("where"), tokens.get("limit"), span=span)
    return ast.ShowLabels(tokens["kind"], tokens.get("where"), tokens.get("limit"), span=span)


# label_kind ::= "OBJECTS" | "MOTIONS" | "STATES"
label_kind = _choice(tokens.LABEL_KINDS)
# (the MAKE that SHOW SOURCES names, as a node of its own)
_sources_make = _Node(make_head + _then_end(*_make_options), _make)
# show ::= "SHOW" ( "UNITS" ( "WHERE" condition<unit_test> )? limit? ";"
#                 | label_kind ( "WHERE" condition<label_test> )? limit? ";"
#                 | "SOURCES" "OF" make_head make_options ";" )
show = _statement(
    SHOW - (
        (UNITS("units") - _then_end(_clause(WHERE, unit_condition("where"), "`WHERE`"), limit))
        | (label_kind("kind")
           - _then_end(_clause(WHERE, label_condition("where"), "`WHERE`"), limit))
        | (SOURCES - OF - _sources_make("make"))
    ).set_name("`UNITS`, `OBJECTS`, `MOTIONS`, `STATES` or `SOURCES`"),
    _show,
    "a SHOW statement",
)

# analysis_options ::= at_level? top? bottom? plot?
_analysis_options = (at_level, top, bottom, plot)
# measure ::= "DEGREE" | "EIGENVECTOR" | "KATZ"
measure = _choice(tokens.CENTRALITY_MEASURES)
# format ::= "TURTLE" | "NTRIPLES" | "JSONLD" | "FOON" | "JSON"
export_format = _choice(tokens.EXPORT_WORDS)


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
def _export(tokens: pp.ParseResults, span: Span) -> ast.Export | ast.ExportPddl:
    if "format" in tokens:
        return ast.Export(tokens["format"], tokens["path"], span=span)
    return ast.ExportPddl(tokens["make"], tokens["path"], span=span)


# (the MAKE that EXPORT PDDL names, as a node of its own)
_pddl_make = _Node(make_head + pp.Opt(at_level),
                   lambda t, span: ast.Make(t["goal"], t["kitchen"], level=t.get("level"), span=span))

# export ::= "EXPORT" ( format | "PDDL" "FOR" make_head at_level? ) "TO" string ";"
export = _statement(
    EXPORT - (export_format("format") | (PDDL - FOR - _pddl_make("make"))).set_name(
        _either([f"`{word}`" for word in (*tokens.EXPORT_WORDS, "pddl")]))
    - TO - string_literal("path") - SEMI,
    _export,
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
comparison = pp.one_of(list(tokens.COMPARISONS)).set_name(
    _either([f"`{operator}`" for operator in tokens.COMPARISONS]))
_usage = (
    (MOTION - string_literal("motion")) | (OBJECT - object_literal("item"))
).set_name("`MOTION` or `OBJECT`")
# check ::= "NOT"? "FOUND"
#         | ( "STEPS" | "COUNT" | "COST" ) comparison number
#         | ( "NOT"? "USES" | "AVOIDS" ) ( "MOTION" string | "OBJECT" object )
check = (
    (NOT("negated") - (FOUND | (USES - _usage)).set_name("`FOUND` or `USES`"))
    | FOUND
    | (_choice(tokens.MEASURES)("measure") - comparison("operator") - number("value"))
    | (USES - _usage)
    | (AVOIDS("negated") - _usage)
).set_name("a check (`FOUND`, `STEPS`, `COUNT`, `COST`, `USES`, `AVOIDS` or `NOT`)")
# assert ::= "ASSERT" check ";"
assert_ = _statement(ASSERT - check - SEMI, _assert, "an ASSERT statement")

# expand ::= "EXPAND" above? ";"
expand = _statement(EXPAND - _then_end(above), lambda t, span: ast.Expand(_threshold(t), span=span),
                    "an EXPAND statement")

# statement ::= load | kitchen | costs_def | make | simulate | show | centrality | frequency
#             | projection | export | stats | sparql | generate | assert | expand
STATEMENT_RULES: dict[str, pp.ParserElement] = dict(zip(STATEMENT_KEYWORDS, (
    load, kitchen, costs_def, make, simulate, show, centrality, frequency, projection, export, stats,
    sparql, generate, assert_, expand,
)))
"""The rule of each statement, by its first word (upper-case)."""
for _rule in STATEMENT_RULES.values():
    _rule.parse_with_tabs()
del _rule

# script ::= statement*
# (parse_query blanks the comments, splits the script at the `;` that end statements and
# parses each part by the rule its first word names)
