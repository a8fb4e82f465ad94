"""FoonQL, the query language of foonql: text -> syntax tree (-> plan -> result).

``Session(kb).run(text, source)`` runs a script and returns one result per
statement; ``parse_query(text, source)`` gives an :class:`~foonql.query.ast.Script`;
``quote_string(text)`` writes any text as a FoonQL string literal. The grammar
is in ``docs/grammar.md``.
"""

from foonql.query import ast
from foonql.query.tokens import quote_string
from foonql.query.parse import parse_query
from foonql.query.session import Session

__all__ = ["Session", "ast", "parse_query", "quote_string"]
