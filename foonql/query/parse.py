"""Parse FoonQL text into a :class:`~foonql.query.ast.Script`.

This is the boundary of pyparsing: every parse failure leaves here as a
:class:`~foonql.errors.QuerySyntaxError` that names the place, says what was
expected there and after what, and what was found, for instance::

    query.fql:1:16: expected a state after `"tomato" (`, found `)`
      MAKE "tomato" () GIVEN home ;
                     ^
"""

from __future__ import annotations

import difflib
import re
import pyparsing as pp

from foonql.errors import QuerySyntaxError, Span, shorten
from foonql.query import ast, grammar, notation
from foonql.query.tokens import Token, blank_comments, is_keyword, quote_string, statement_spans, tokenize
from foonql.wording import character_name

__all__ = ["MAX_NESTING", "parse_query", "parse_object", "parse_states"]

MAX_NESTING = 24
"""How deep brackets and ``NOT`` chains may nest in one statement (real scripts stay under 6).

The grammar is recursive; the limit turns what would exhaust Python's stack
into a syntax error at the bracket or ``NOT`` that goes one level too deep.
"""


def parse_query(text: str, source: str = "<string>") -> ast.Script:
    """Parse a FoonQL script.

    Parameters
    ----------
    text : str
        The statements, each ending with ``;`` (grammar: ``docs/grammar.md``).
    source : str
        The name errors and spans give the text, usually its file name.

    Returns
    -------
    ast.Script
        The statements in order; every node carries its span in ``text``.

    Raises
    ------
    QuerySyntaxError
        Where ``text`` does not follow the grammar.

    Examples
    --------
    >>> load, make = parse_query('LOAD "recipes/"; MAKE "chopped tomato" GIVEN kitchen;').statements
    >>> load.paths, make.goal, make.kitchen
    (('recipes/',), Phrase(text='chopped tomato'), KitchenRef(name='kitchen'))
    >>> parse_query('STATS', source="q.fql")
    Traceback (most recent call last):
    ...
    foonql.errors.QuerySyntaxError: q.fql:1:6: expected `;` after `STATS`, found end of input
      STATS
           ^
    """
    blanked = blank_comments(text)
    _check_nesting(text, blanked, source)
    statements = []
    failure = None
    with notation.source_name(source, text):
        for start, end in statement_spans(blanked):
            first = _FIRST_WORD.match(blanked, start)
            rule = grammar.STATEMENT_RULES.get(first["word"].upper()) if first["word"] else None
            if rule is None:
                failure = (first.start("word"), _EXPECTED + grammar.STATEMENT)
                break
            try:
                with notation.offset(start):  # a rule ends at its `;`, which ends the part
                    statements.extend(rule.parse_string(blanked[start:end]))
            except pp.ParseBaseException as error:
                failure = (start + error.loc, error.msg)
                break
            except RecursionError:  # only when called with most of the stack already used
                failure = (start, _TOO_DEEP)
                break
    if failure is None:
        return ast.Script(tuple(statements), text=text, span=Span.at(text, 0, len(text), source))
    raise _syntax_error(text, source, *failure)


_FIRST_WORD = re.compile(r"\s*(?P<word>[A-Za-z]*)")


_SURROGATE = re.compile(r"[\ud800-\udfff]")
_TOO_DEEP = f"nested more than {MAX_NESTING} levels deep (brackets and NOTs); split the statement"


def _check_nesting(text: str, blanked: str, source: str) -> None:
    """Refuse text nested deeper than :data:`MAX_NESTING` before the recursive grammar sees it
    (and text holding half a surrogate pair, which no file or store can encode).

    A level is an open bracket, or a ``NOT`` whose operand has not begun yet
    (``NOT NOT x`` is two levels, ``NOT a AND NOT b`` one).
    """
    if (surrogate := _SURROGATE.search(text)) is not None:  # only from a str, never from a UTF-8 file
        raise QuerySyntaxError(f"U+{ord(surrogate.group()):04X} is half a surrogate pair, not a character",
                               Span.at(text, surrogate.start(), surrogate.end(), source), text)
    levels = [0]  # per open bracket: the NOTs still waiting for their operand
    for token in tokenize(blanked, comments=False):
        if token.text in _OPENERS:
            levels.append(0)
        elif token.text == ";":
            levels = [0]
            continue
        elif token.text in _CLOSERS:
            if len(levels) > 1:
                levels.pop()
            continue
        elif token.kind == "word" and token.text.upper() == "NOT":
            levels[-1] += 1
        else:
            levels[-1] = 0
            continue
        if len(levels) - 1 + sum(levels) > MAX_NESTING:
            raise QuerySyntaxError(_TOO_DEEP, Span.at(text, token.start, token.end, source), text)


def _parse_one(element: pp.ParserElement, text: str, source: str) -> list:
    blanked = blank_comments(text)
    _check_nesting(text, blanked, source)
    with notation.source_name(source, text):
        try:
            return list(element.parse_string(blanked, parse_all=True))
        except pp.ParseBaseException as error:
            failure = (error.loc, error.msg)
        except RecursionError:
            failure = (0, _TOO_DEEP)
    raise _syntax_error(text, source, *failure)


def parse_object(text: str, source: str = "<string>") -> ast.ObjectLiteral:
    """Parse one object literal, ``"tomato" (chopped, on [cutting board])``.

    >>> parse_object('"saran wrap" (over tray)').states[0].label
    'over tray'
    """
    return _parse_one(notation.object_literal, text, source)[0]


def parse_states(text: str, source: str = "<string>") -> tuple[ast.StateLiteral, ...]:
    """Parse the states of an object without its parentheses: ``sliced, on [cutting board]``.

    >>> [state.related for state in parse_states("sliced, on [cutting board]")]
    [None, 'cutting board']
    """
    return tuple(node for node in _parse_one(notation.state_list, text, source) if isinstance(node, ast.Node))


# --- turning a failure into a message -------------------------------------------------

_OPENERS = {"(": ")", "{": "}", "[": "]"}
_CLOSERS = {closer: opener for opener, closer in _OPENERS.items()}
_LONGEST_QUOTE = 40
_LABELS = ("string", "word", "number")
_EXPECTED = "Expected "


def _opener_index(tokens: list[Token], closer_index: int) -> int:
    """The index of the bracket that the bracket at ``closer_index`` closes (itself if none)."""
    depth = 0
    for index in range(closer_index, -1, -1):
        mark = tokens[index].text
        if mark in _CLOSERS:
            depth += 1
        elif mark in _OPENERS:
            depth -= 1
            if depth == 0:
                return index
    return closer_index


def _context(text: str, tokens: list[Token], index: int) -> str:
    """What the token at ``index`` ends: itself, or a bracket with what it belongs to.

    An opening bracket comes with the token before it (``"tomato" (``); a
    closing one with its group and the label before that (``"tomato" (chopped)``).
    """
    last = tokens[index]
    first = opener = index
    if last.text in _OPENERS:
        if index > 0 and tokens[index - 1].kind in _LABELS:
            first = index - 1
    elif last.text in _CLOSERS:
        opener = _opener_index(tokens, index)
        first = opener
        if opener > 0 and tokens[opener - 1].kind in _LABELS:
            first = opener - 1
    quoted = " ".join(text[tokens[first].start:last.end].split())
    if len(quoted) > _LONGEST_QUOTE and opener < index:
        label = f"{shorten(tokens[first].text, _LONGEST_QUOTE // 2)} " if first < opener else ""
        quoted = f"{label}{tokens[opener].text}...{last.text}"
    return shorten(quoted, _LONGEST_QUOTE)


def _unclosed_bracket(tokens: list[Token], before: int) -> Token | None:
    """The innermost bracket opened before ``tokens[before]``, not closed in its statement."""
    stack: list[Token] = []
    for token in tokens[:before]:
        if token.text in _OPENERS:
            stack.append(token)
        elif token.text in _CLOSERS and stack and stack[-1].text == _CLOSERS[token.text]:
            stack.pop()
    if not stack:
        return None
    closer = _OPENERS[stack[-1].text]
    for token in tokens[before:]:
        if token.text in (closer, ";"):
            return None if token.text == closer else stack[-1]
    return stack[-1]


def _open_bracket(tokens: list[Token], before: int) -> bool:
    """Whether a bracket opened before ``tokens[before]`` is still open there."""
    depth = 0
    for token in tokens[:before]:
        if token.text == ";":
            depth = 0
        elif token.text in _OPENERS:
            depth += 1
        elif token.text in _CLOSERS:
            depth = max(0, depth - 1)
    return depth > 0


def _suggestion(found: Token, expected: str) -> str | None:
    """The keyword that ``found`` most likely misspells, among those ``expected`` names."""
    if found.kind != "word":
        return None
    if expected == grammar.STATEMENT:
        candidates = list(grammar.STATEMENT_KEYWORDS)
    else:
        candidates = [word for quoted in re.findall(r"`([^`]+)`", expected)
                      for word in quoted.split() if word.isalpha()]
    by_upper = {candidate.upper(): candidate for candidate in candidates}
    if found.text.upper() in by_upper or (
            expected != grammar.STATEMENT and found.text.upper() in grammar.STATEMENT_KEYWORDS):
        return None  # spelt right (a statement keyword here starts the next statement)
    nearest = difflib.get_close_matches(found.text.upper(), list(by_upper), n=1, cutoff=0.6)
    return by_upper[nearest[0]] if nearest else None


_ODD_SPACE = re.compile(r"[^\S \t\n\r]")
"""White space the grammar does not skip (a vertical tab, a form feed, U+2028, ...)."""


def _syntax_error(text: str, source: str, loc: int, message: str) -> QuerySyntaxError:
    """The error for a parse that failed at ``loc`` with pyparsing's ``message``.

    White space the grammar does not skip, between ``loc`` and the next token,
    is named as what is wrong: ``found a vertical tab (U+000B) before `WHERE```.
    """
    tokens = tokenize(text, comments=False)
    index = next((i for i, token in enumerate(tokens) if token.start >= loc), len(tokens))
    found = tokens[index] if index < len(tokens) else None
    previous = tokens[index - 1] if index > 0 else None
    if (odd := _ODD_SPACE.search(blank_comments(text), loc, found.start if found is not None else len(text))):
        after = f" before `{shorten(found.text, _LONGEST_QUOTE)}`" if found is not None else ""
        return QuerySyntaxError(f"found {character_name(odd.group())}{after}; FoonQL separates words by spaces, "
                                "tabs and line breaks only", Span.at(text, odd.start(), odd.end(), source), text)
    if not message.startswith(_EXPECTED):  # the grammar's own words (unclosed string, ...)
        end = found.end if found is not None and found.start == loc else loc + 1
        return QuerySyntaxError(message, Span.at(text, loc, end, source), text)
    expected = message[len(_EXPECTED):]
    follows = previous is not None and previous.text != ";"
    message = f"expected {expected}"
    if follows:
        message += f" after `{_context(text, tokens, index - 1)}`"
    message += ", found end of input" if found is None else f", found `{shorten(found.text, _LONGEST_QUOTE)}`"
    if found is not None and (nearest := _suggestion(found, expected)):
        message += f"; did you mean `{nearest}`?"
    bracket = _unclosed_bracket(tokens, index)
    if (bracket is None and found is not None and previous is not None
            and found.kind == previous.kind == "word" and is_keyword(found.text)
            and _open_bracket(tokens, index)):  # a keyword ended a label of bare words
        message += (f"; `{found.text}` is a keyword, so a label holding it is quoted "
                    f"(`{quote_string(previous.text + ' ' + found.text)}`)")
    if bracket is not None and f"`{_OPENERS[bracket.text]}`" in expected:
        where = Span.at(text, bracket.start, bracket.end, source)
        message += f"; the `{bracket.text}` at {where.line}:{where.col} is not closed"
    if found is None or (follows and "\n" in text[previous.end:found.start]):
        # what is missing belongs to the end of the previous line
        end = previous.end if previous is not None else len(text)
        return QuerySyntaxError(message, Span.at(text, end, end, source), text)
    return QuerySyntaxError(message, Span.at(text, found.start, found.end, source), text)
