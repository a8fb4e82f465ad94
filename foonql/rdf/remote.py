"""A remote SPARQL 1.1 endpoint, spoken to over HTTP (the SPARQL 1.1 Protocol) with time-outs.

An address ending in ``/sparql`` (Virtuoso, Blazegraph, Stardog...) takes queries
and updates alike; any other address is a base with ``<base>/query`` and
``<base>/update`` (``oxigraph serve``, Fuseki). Both go as URL-encoded POSTs
(``query=`` / ``update=``), the form of the protocol every engine accepts. A
``default-graph-uri`` in the address (``http://host:8890/sparql?default-graph-uri=urn:foon``)
names the graph the knowledge base lives in: queries send it as the protocol's
parameter, and :class:`~foonql.rdf.store.KnowledgeBase` writes into that graph;
without one the data is the endpoint's default graph. Reads are retried when the
connection fails (a read changes nothing); updates never are. Every failure is a
:class:`~foonql.errors.StoreError` naming the endpoint.
"""

from __future__ import annotations

import http.client
import json
import os
import time
import urllib.error
import urllib.parse
import urllib.request

import pyoxigraph

from foonql.errors import StoreError

__all__ = ["DEFAULT_TIMEOUT", "TIMEOUT_ENV", "timeout_from_environment", "SparqlEndpoint", "SPARQL_JSON", "N_TRIPLES"]

DEFAULT_TIMEOUT = 30.0
"""Seconds to wait for an endpoint to connect, and then for each read of its answer."""

TIMEOUT_ENV = "FOONQL_TIMEOUT"
"""The environment variable that sets another time-out, in seconds."""

SPARQL_JSON = "application/sparql-results+json"
N_TRIPLES = "application/n-triples"
_RETRY_PAUSES = (0.2, 1.0)


def timeout_from_environment() -> float:
    """Seconds to wait for a server: ``$FOONQL_TIMEOUT``, else :data:`DEFAULT_TIMEOUT`."""
    text = os.environ.get(TIMEOUT_ENV)
    if text is None:
        return DEFAULT_TIMEOUT
    try:
        seconds = float(text)
    except ValueError:
        seconds = 0.0
    if not seconds > 0:
        raise StoreError(f"{TIMEOUT_ENV}={text!r}: expected a number of seconds above 0")
    return seconds


class SparqlEndpoint:
    """The endpoint at ``base`` (``http(s)://host:port[/path]``).

    ``timeout`` (seconds) defaults to ``$FOONQL_TIMEOUT`` or :data:`DEFAULT_TIMEOUT`.
    """

    def __init__(self, base: str, timeout: float | None = None):
        address = urllib.parse.urlsplit(base)
        parameters = urllib.parse.parse_qs(address.query)
        graphs = parameters.pop("default-graph-uri", [])
        if len(graphs) > 1 or parameters:
            raise StoreError(f"{base}: an endpoint address takes one default-graph-uri and no other parameter")
        self.graph: str | None = graphs[0] if graphs else None
        """The named graph the knowledge base lives in (None: the endpoint's default graph)."""
        if self.graph is not None:
            try:  # it goes into updates as <IRI>: only a valid IRI, which holds no ">"
                pyoxigraph.NamedNode(self.graph)
            except ValueError:
                raise StoreError(f"{base}: the default-graph-uri {self.graph!r} is not an IRI") from None
        self.base = urllib.parse.urlunsplit(address._replace(query="", fragment="")).rstrip("/")
        one = self.base.rsplit("/", 1)[-1] == "sparql"
        self.urls = {"query": self.base if one else f"{self.base}/query",
                     "update": self.base if one else f"{self.base}/update"}
        self.timeout = timeout_from_environment() if timeout is None else timeout

    def query(self, sparql: str, accept: str = f"{SPARQL_JSON}, {N_TRIPLES};q=0.9") -> tuple[str, bytes]:
        """POST a query; return the answer's media type and body."""
        fields = {"query": sparql} if self.graph is None else {"query": sparql, "default-graph-uri": self.graph}
        return self._post("query", fields, accept, retry=True)

    def select(self, sparql: str) -> dict:
        """The SPARQL JSON results of a SELECT or ASK query."""
        media, body = self.query(sparql, SPARQL_JSON)
        try:
            results = json.loads(body)
        except ValueError:
            results = None
        if media != SPARQL_JSON or not isinstance(results, dict) or not ({"results", "boolean"} & results.keys()):
            raise StoreError(f"{self.base} is not a SPARQL endpoint: it answered a query with "
                             f"{media or 'no media type'}, not SPARQL results")
        return results

    def update(self, sparql: str) -> None:
        """POST an update (not retried: it may have been applied)."""
        self._post("update", {"update": sparql}, "*/*", retry=False)

    def _post(self, path: str, fields: dict[str, str], accept: str, retry: bool) -> tuple[str, bytes]:
        request = urllib.request.Request(self.urls[path], data=urllib.parse.urlencode(fields).encode("ascii"),
                                         method="POST", headers={"Accept": accept, "Content-Type":
                                                                 "application/x-www-form-urlencoded"})
        pauses = list(_RETRY_PAUSES) if retry else []
        while True:
            try:
                with urllib.request.urlopen(request, timeout=self.timeout) as answer:
                    media = answer.headers.get_content_type() if answer.headers.get("Content-Type") else ""
                    return media, answer.read()
            except urllib.error.HTTPError as error:
                plain = error.headers.get_content_type() == "text/plain"
                detail = error.read(300).decode("utf-8", "replace").strip().splitlines() if plain else []
                raise StoreError(f"{self.base} refused the {path}: HTTP {error.code} {error.reason}"
                                 + (f": {detail[0]}" if detail else "")) from None
            except http.client.HTTPException as error:
                raise StoreError(f"{self.base} is not a SPARQL endpoint: its answer is not HTTP "
                                 f"({type(error).__name__})") from None
            except OSError as error:  # URLError, a refused or reset connection, a time-out
                reason = getattr(error, "reason", error)
                if isinstance(error, TimeoutError) or isinstance(reason, TimeoutError):
                    raise StoreError(f"{self.base} did not answer within {self.timeout:g} s "
                                     f"(set {TIMEOUT_ENV} to wait longer)") from None
                if not pauses:
                    raise StoreError(f"cannot reach the SPARQL endpoint {self.base}: {reason}") from None
                time.sleep(pauses.pop(0))
