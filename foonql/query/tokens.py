"""The one lexer of FoonQL: its token patterns, its words, and :func:`tokenize`.

Everything that reads FoonQL text takes its tokens from here: the pyparsing
grammar (:mod:`foonql.query.grammar`) builds its terminals from these patterns,
syntax errors (:mod:`foonql.query.parse`) quote the tokens around a failure,
and the TUI's editor colours them. The value words of measures, formats and kinds are the
choices of :mod:`foonql.choices`, which the CLI offers too. A token is one of
:data:`KINDS`:

- ``comment``: ``--`` to the end of the line;
- ``raw``: ``\"\"\"...\"\"\"`` (a SPARQL text), possibly over several lines;
- ``string``: ``"..."`` with JSON escapes, on one line;
- ``number``: ``12``, ``-0.5``, ``1e-6``;
- ``word``: a name or a bare word (``tomato``, ``pick-and-place``, ``chef's``);
  :func:`is_keyword` says whether it is a reserved word;
- ``mark``: punctuation and operators (``(``, ``;``, ``<=``, ...).

An unclosed string is still a token (it runs to the end of its line) so that
an error can point at it.

>>> [(token.kind, token.text) for token in tokenize('MAKE "tea" (hot) ; -- now')]
[('word', 'MAKE'), ('string', '"tea"'), ('mark', '('), ('word', 'hot'), ('mark', ')'), ('mark', ';'), ('comment', '-- now')]
"""

from __future__ import annotations

import json
import re
from dataclasses import dataclass

from foonql.choices import CENTRALITY_MEASURES, EXPORT_FORMATS, FREQUENCY_KINDS
from foonql.errors import TokenError

__all__ = [
    "KINDS",
    "CLOSED_STRING",
    "STRING",
    "RAW_STRING",
    "WORD",
    "BARE_WORDS",
    "NAME",
    "INTEGER",
    "NUMBER",
    "STATEMENT_KEYWORDS",
    "CLAUSE_KEYWORDS",
    "MAKE_STRATEGIES",
    "MAKE_NETWORKS",
    "CENTRALITY_MEASURES",
    "EXPORT_WORDS",
    "LABEL_KINDS",
    "UNIT_FIELDS",
    "LABEL_FIELDS",
    "MATCH_OPERATORS",
    "LOGIC_WORDS",
    "SIDES",
    "MEASURES",
    "COMPARISONS",
    "KEYWORDS",
    "Token",
    "tokenize",
    "is_keyword",
    "blank_comments",
    "statement_spans",
    "decode_string",
    "quote_string",
    "quote_item",
]

KINDS = ("comment", "raw", "string", "number", "word", "mark")
"""The kinds of token, in the order :func:`tokenize` tries them."""

# --- patterns (the grammar's terminals are built from these) ---------------------

CLOSED_STRING = r'"(?:[^"\\\n\r]|\\.)*"'
"""A string literal on one line: ``"`` ... ``"``, ``\\`` escaping the next character."""

STRING = f'{CLOSED_STRING}|"'
"""A string literal, or a lone ``"`` (so that the grammar can say the string is not closed)."""

RAW_STRING = r'"""(?:.|\n)*?"""'
"""A raw string ``\"\"\"...\"\"\"``, which may span lines."""

WORD = r"\w[\w'-]*"
"""A bare word: a letter, digit or ``_``, then those, ``'`` or ``-``."""

NAME = r"[A-Za-z_][A-Za-z0-9_]*(?!\w)"
"""The name of a kitchen or a cost table."""

INTEGER = r"[0-9]+(?![\w.])"
"""A whole number."""

_NUMBER_BODY = r"[+-]?(?:[0-9]+(?:\.[0-9]*)?|\.[0-9]+)(?:[eE][+-]?[0-9]+)?"
NUMBER = rf"{_NUMBER_BODY}(?![\w.])"
"""A number, with a sign, a fraction and an exponent."""

_TOKEN = re.compile(
    rf"(?P<comment>--[^\n]*)"
    rf"|(?P<raw>\"\"\"(?:.|\n)*?(?:\"\"\"|\Z))"
    rf"|(?P<string>\"(?:[^\"\\\n\r]|\\.)*\"?)"
    rf"|(?P<number>(?<![\w.]){NUMBER})"
    rf"|(?P<word>[+-]?\.?\w[\w.'-]*)"
    rf"|(?P<mark><=|>=|!=|\S)")

# --- words --------------------------------------------------------------------------

STATEMENT_KEYWORDS = (
    "LOAD", "KITCHEN", "COSTS", "MAKE", "SIMULATE", "SHOW", "CENTRALITY", "FREQUENCY",
    "PROJECTION", "EXPORT", "STATS", "SPARQL", "GENERATE", "ASSERT", "EXPAND",
)
"""The words a statement starts with."""

CLAUSE_KEYWORDS = (
    "ABOVE", "ALLOW", "AT", "AVOIDS", "BOTTOM", "BY", "DATASET", "FOR", "FOUND", "FRAMES", "FROM", "GIVEN",
    "HAS", "LAMBDA", "LEVEL", "LIMIT", "MOTION", "NOT", "OBJECT", "OBJECTS", "OF", "PDDL", "PLOT", "RATE",
    "SEED", "SOURCES", "SUBSTITUTES", "SUCCESS", "TO", "TOP", "UNITS", "USES", "USING", "WHERE", "WITH",
)
"""The words inside statements."""

MAKE_STRATEGIES = ("paper", "optimal")
"""Retrieval strategies of ``MAKE ... USING`` (of :data:`foonql.algorithms.STRATEGIES`)."""

MAKE_NETWORKS = ("expansion", "generalisation", "generalization")
"""What ``MAKE ... WITH`` retrieves over besides the annotated units: ``expansion``, the derived
units too; ``generalisation`` (either spelling), FOON-GEN's network compressed by object categories."""

EXPORT_WORDS = tuple(fmt for fmt in EXPORT_FORMATS if fmt.isalpha())
"""The export formats ``EXPORT`` names (those written as one word; ``foon-json`` is the CLI's)."""

LABEL_KINDS = FREQUENCY_KINDS
"""What ``SHOW`` and ``FREQUENCY OF`` list besides units."""

UNIT_FIELDS = ("motion", "state", "source")
"""Text fields a ``SHOW UNITS`` condition compares."""

LABEL_FIELDS = ("label",)
"""Text fields a ``SHOW OBJECTS|MOTIONS|STATES`` condition compares."""

MATCH_OPERATORS = ("=", "like")
"""How a field is compared: equal, or an SQL ``LIKE`` pattern (``%`` any run, ``_`` one)."""

LOGIC_WORDS = ("and", "or")
"""The connectives of conditions (``NOT`` is a clause keyword)."""

SIDES = ("input", "output")
"""The sides of a unit that ``HAS`` looks at."""

MEASURES = ("steps", "count", "cost")
"""What an ``ASSERT`` can compare: task-tree steps or cost, or rows returned."""

COMPARISONS = ("=", "!=", "<", "<=", ">", ">=")
"""The comparison operators of ``ASSERT``."""

_VALUE_WORDS = (MAKE_STRATEGIES + MAKE_NETWORKS + CENTRALITY_MEASURES + EXPORT_WORDS + LABEL_KINDS + UNIT_FIELDS
                + LABEL_FIELDS + SIDES + MEASURES + LOGIC_WORDS + MATCH_OPERATORS[1:])

KEYWORDS = frozenset(STATEMENT_KEYWORDS + CLAUSE_KEYWORDS + tuple(w.upper() for w in _VALUE_WORDS))
"""Every reserved word of FoonQL, upper-case; none can name a kitchen."""

_STOP_WORDS = "|".join(sorted(STATEMENT_KEYWORDS + CLAUSE_KEYWORDS, key=len, reverse=True))
BARE_WORDS = rf"(?>{WORD}(?:[ \t]+(?!(?i:{_STOP_WORDS})(?![\w'-])){WORD})*)"
"""Bare words separated by spaces, a multi-word label where it cannot be confused
(``on [cutting board]``); a statement or clause keyword (``GIVEN``, ``TO``) ends the run."""


@dataclass(frozen=True, slots=True)
class Token:
    """One token: its kind (of :data:`KINDS`), its text and its offsets (``end`` exclusive)."""

    kind: str
    text: str
    start: int
    end: int


def tokenize(text: str, comments: bool = True) -> list[Token]:
    """The tokens of ``text`` in order; without ``comments``, comments left out."""
    return [Token(match.lastgroup, match.group(), match.start(), match.end())
            for match in _TOKEN.finditer(text) if comments or match.lastgroup != "comment"]


def is_keyword(word: str) -> bool:
    """Whether ``word`` is a reserved word of FoonQL, in any case.

    >>> is_keyword("make"), is_keyword("tomato")
    (True, False)
    """
    return word.upper() in KEYWORDS


_COMMENTS_AND_STRINGS = re.compile(rf"{RAW_STRING}|{CLOSED_STRING}|--[^\n]*")


def blank_comments(text: str) -> str:
    """``text`` with each comment replaced by as many spaces: same offsets, same lines.

    A byte-order mark that starts the text (a script saved by some editors)
    becomes a space too.

    The grammar parses the blanked text rather than skipping comments with
    pyparsing's ``ignore()``, which tries the comment before every token and
    made parsing three times slower.

    >>> blank_comments('STATS ; -- "counts"\\nLOAD "a--b" ;')
    'STATS ;            \\nLOAD "a--b" ;'
    """
    if text.startswith("\ufeff"):
        text = " " + text[1:]
    if "--" not in text:
        return text
    return _COMMENTS_AND_STRINGS.sub(
        lambda match: " " * len(match[0]) if match[0].startswith("--") else match[0], text)


_STATEMENT_END = re.compile(r'"""(?:.|\n)*?(?:"""|\Z)|"(?:[^"\\\n\r]|\\.)*"?|--[^\n]*|;')


def statement_spans(text: str) -> list[tuple[int, int]]:
    """Where the statements of ``text`` are: up to and including each ``;`` outside strings
    and comments, then what follows the last one unless it is blank or comments only.

    >>> statement_spans('STATS ; LOAD "a;b" ; -- end;')
    [(0, 7), (7, 20)]
    """
    spans, start = [], 0
    for match in _STATEMENT_END.finditer(text):
        if match[0] == ";":
            spans.append((start, match.end()))
            start = match.end()
    rest = blank_comments(text[start:])
    if rest.strip():
        spans.append((start, len(text)))
    return spans


def decode_string(raw: str) -> str:
    """The value of the string literal ``raw`` (JSON escapes), or :class:`TokenError` saying why not.

    >>> decode_string('"a\\\\tb"')
    'a\\tb'
    """
    if len(raw) == 1:
        raise TokenError('unclosed string: a string ends with `"` on its line', 0)
    if "\\" not in raw:
        return raw[1:-1]
    try:
        value = json.loads(raw, strict=False)
    except json.JSONDecodeError as error:
        start = error.pos - 1 if error.msg.startswith("Invalid \\u") else error.pos
        bad = raw[start:start + (6 if raw[start + 1] == "u" else 2)]
        raise TokenError(f"invalid escape `{bad}` in a string", start) from None
    if _SURROGATE.search(value):  # a \\u escape of half a pair: no file or store can hold it
        half = next(match for match in _SURROGATE_ESCAPES.finditer(raw) if len(match.group()) == 6)
        raise TokenError(f"`{half.group()}` is half a surrogate pair, not a character", half.start())
    return value


_SURROGATE = re.compile(r"[\ud800-\udfff]")
_SURROGATE_ESCAPES = re.compile(r"\\u[dD][89abAB][0-9a-fA-F]{2}(?:\\u[dD][c-fC-F][0-9a-fA-F]{2})?"
                                r"|\\u[dD][c-fC-F][0-9a-fA-F]{2}")
"""``\\u`` escapes of surrogates: a pair (12 characters) or half of one (6)."""


# Characters that str.splitlines() takes as line breaks although JSON leaves them raw.
_LINE_SEPARATORS = str.maketrans({"\x85": "\\u0085", "\u2028": "\\u2028", "\u2029": "\\u2029"})


def quote_string(text: str) -> str:
    """Write ``text`` as a FoonQL string literal, which decodes back to ``text``.

    >>> print(quote_string('x" } ; DROP ALL ; #'))
    "x\\" } ; DROP ALL ; #"
    >>> decode_string(quote_string('a\\nb "c"')) == 'a\\nb "c"'
    True
    """
    return json.dumps(text, ensure_ascii=False).translate(_LINE_SEPARATORS)


_BARE = re.compile(BARE_WORDS)


def quote_item(text: str) -> str:
    """``text`` bare where FoonQL reads it back as written (words with single spaces), else quoted.

    For labels inside an object's parentheses, braces and brackets.

    >>> quote_item("cutting board"), quote_item("off (ready)")
    ('cutting board', '"off (ready)"')
    """
    if _BARE.fullmatch(text) and " ".join(text.split(" ")) == " ".join(text.split()):
        return text
    return quote_string(text)
