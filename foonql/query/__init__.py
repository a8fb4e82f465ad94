"""FoonQL, the query language of foonql, in stages: tokens -> parse -> ast -> compile -> execute.

``Session(kb).run(text, source)`` runs a script and returns one result per
statement; ``parse_query(text, source)`` gives an :class:`~foonql.query.ast.Script`;
``compile(statement, ctx)`` an operation (pure); ``execute(op, runtime)`` its
result. ``quote_string(text)`` writes any text as a FoonQL string literal and
``render_object(node)`` an object node as FoonQL that parses back;
``parse_object(text)`` reads one. The grammar is in ``docs/grammar.md``.
"""

from foonql.query import ast
from foonql.query.parse import parse_object, parse_query, parse_states
from foonql.query.render import render_object
from foonql.query.session import Session
from foonql.query.tokens import quote_string, tokenize

__all__ = ["Session", "ast", "parse_object", "parse_query", "parse_states", "quote_string", "render_object",
           "tokenize"]
