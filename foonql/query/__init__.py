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
from foonql.query.render import render_object, step_command
from foonql.query.results import StatementResult
from foonql.query.session import Session
from foonql.query.statements.export import StatsResult
from foonql.query.statements.make import MakeResult
from foonql.query.statements.simulate import SimulateResult
from foonql.query.tokens import is_keyword, quote_string, tokenize

__all__ = ["Session", "ast", "parse_object", "parse_query", "parse_states", "quote_string", "render_object",
           "step_command", "tokenize", "is_keyword", "StatementResult", "MakeResult", "SimulateResult",
           "StatsResult"]
