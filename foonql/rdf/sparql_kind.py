"""Tell a SPARQL query from a SPARQL update, and find its ``SERVICE`` calls, by rdflib's parser rather than by keywords."""

from __future__ import annotations

import pyparsing as pp

__all__ = ["sparql_is_update", "sparql_services"]


def sparql_is_update(query: str) -> bool | None:
    """True for a SPARQL update, False for a query, None for text that is neither (or empty).

    Decided by rdflib's SPARQL parser, not by looking for words, so a query
    whose string literal holds ``DROP ALL`` is still a query.

    >>> sparql_is_update("SELECT * WHERE { ?s ?p 'DROP ALL' }"), sparql_is_update("CLEAR ALL")
    (False, True)
    """
    parsed = _parse(query)
    return None if parsed is None else parsed[0]


def sparql_services(query: str) -> list[str]:
    """The endpoints that the ``SERVICE`` clauses of a SPARQL text call (variables as ``?name``).

    A read-only query with ``SERVICE`` makes the store send requests to any
    URL the text names; a session refuses it unless allowed.

    >>> sparql_services("SELECT * WHERE { SERVICE <http://host/x> { ?s ?p ?o } }")
    ['http://host/x']
    >>> sparql_services("SELECT * WHERE { ?s ?p 'SERVICE <http://host/x>' }")
    []
    """
    parsed = _parse(query)
    if parsed is None:
        return []
    found, stack = [], [parsed[1]]
    while stack:  # iterative: a deeply nested query does not exhaust the stack here
        node = stack.pop()
        if getattr(node, "name", None) == "ServiceGraphPattern":
            term = node.get("term")
            found.append(f"?{term}" if type(term).__name__ == "Variable" else str(term))
        if isinstance(node, dict):
            stack.extend(node.values())
        elif isinstance(node, (list, pp.ParseResults)):
            stack.extend(node)
    return found


def _parse(query: str) -> tuple[bool, object] | None:
    """(is an update, rdflib's parse tree), or None for text that is neither."""
    from rdflib.plugins.sparql.parser import parseQuery, parseUpdate  # 0.1 s to import: when first asked

    try:
        return False, parseQuery(query)
    except pp.ParseBaseException:
        pass
    try:
        update = parseUpdate(query)
    except pp.ParseBaseException:
        return None
    return (True, update) if "request" in update else None  # a prologue alone is an empty update
