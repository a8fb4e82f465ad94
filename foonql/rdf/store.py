"""The knowledge base: one interface over three RDF stores.

- ``memory`` (the default): an Oxigraph store in memory, through oxrdflib;
- a folder: a persistent Oxigraph store on disk;
- ``http://host:port``: a remote SPARQL 1.1 endpoint (``/query`` and ``/update``,
  as ``oxigraph serve`` offers them).

All reads are SPARQL queries from ``queries/*.rq`` with user values bound as
terms; all writes are SPARQL updates. The network read back from the store is
cached and dropped whenever the store changes.
"""

from __future__ import annotations

from collections.abc import Mapping
from functools import cache
from importlib.resources import files
from pathlib import Path

import pyoxigraph as ox
import rdflib
from rdflib.graph import DATASET_DEFAULT_GRAPH_ID
from rdflib.plugins.stores.sparqlstore import SPARQLUpdateStore

from foonql.errors import StoreError
from foonql.model import FoonNetwork
from foonql.rdf.namespace import PREFIXES

__all__ = ["KnowledgeBase", "open_kb", "oxigraph_graph", "load_query"]

_QUERIES = Path(str(files(__package__) / "queries"))


@cache
def load_query(name: str) -> str:
    """The text of ``queries/<name>.rq``."""
    return (_QUERIES / f"{name}.rq").read_text(encoding="utf-8")


_XSD = "http://www.w3.org/2001/XMLSchema#"
_NUMBERS = {f"{_XSD}integer": int, f"{_XSD}double": float, f"{_XSD}decimal": float, f"{_XSD}float": float}


def _plain(term: ox.NamedNode | ox.BlankNode | ox.Literal | None) -> str | int | float | bool | None:
    """An Oxigraph term as a plain Python value."""
    if term is None:
        return None
    if isinstance(term, ox.Literal):
        datatype = term.datatype.value
        if datatype in _NUMBERS:
            return _NUMBERS[datatype](term.value)
        if datatype == f"{_XSD}boolean":
            return term.value in ("true", "1")
    return term.value


def _bind(sparql: str, bindings: Mapping[str, rdflib.term.Node] | None) -> str:
    """``sparql`` with a trailing VALUES clause binding each variable to its term.

    The terms are written by rdflib (``Node.n3()``), which escapes every
    literal, so a user's label can never end the literal and become SPARQL.
    """
    if not bindings:
        return sparql
    names = " ".join(f"?{name}" for name in bindings)
    terms = " ".join(term.n3() for term in bindings.values())
    return f"{sparql}\nVALUES ({names}) {{ ({terms}) }}"


def _prefix_block() -> str:
    return "".join(f"PREFIX {prefix}: <{iri}>\n" for prefix, iri in PREFIXES.items())


class KnowledgeBase:
    """A FOON knowledge base over an rdflib graph.

    Use :func:`open_kb` to make one. ``location`` says where it lives;
    ``read_only`` is True for one that refuses every update (a packaged dataset).
    """

    def __init__(self, graph: rdflib.Graph, location: str, kind: str, *, read_only: bool = False):
        self.graph = graph
        self.location = location
        self.kind = kind
        self.read_only = read_only
        self.generation = 0
        self._network: FoonNetwork | None = None
        self._network_generation = -1
        for prefix, iri in PREFIXES.items():
            graph.bind(prefix, iri)

    # ------------------------------------------------------------ SPARQL

    def query(self, sparql: str, bindings: Mapping[str, rdflib.term.Node] | None = None):
        """Run a SPARQL query; user values go in ``bindings``, never into the text."""
        text = _bind(sparql if self.kind != "remote" else _prefix_block() + sparql, bindings)
        try:
            return self.graph.query(text, initNs=PREFIXES)
        except Exception as error:  # the stores raise their own exception types
            raise StoreError(f"query failed on {self.location}: {error}") from error

    def select(self, sparql: str, bindings: Mapping[str, rdflib.term.Node] | None = None) -> list[tuple]:
        """Run a SELECT and return its rows as tuples of plain Python values.

        IRIs and strings come back as ``str``, typed literals as ``int``,
        ``float`` or ``bool``, unbound variables as None. On Oxigraph this
        skips rdflib's term objects, which cost ten times the query itself.
        """
        if self.kind == "remote":
            return [tuple(None if term is None else term.toPython() for term in row)
                    for row in self.query(sparql, bindings)]
        prefixes = {prefix: str(iri) for prefix, iri in PREFIXES.items()}
        try:
            solutions = self.graph.store._inner.query(_bind(sparql, bindings), prefixes=prefixes)
            return [tuple(_plain(term) for term in solution) for solution in solutions]
        except (SyntaxError, ValueError, OSError) as error:
            raise StoreError(f"query failed on {self.location}: {error}") from error

    def named_select(self, name: str, bindings: Mapping[str, rdflib.term.Node] | None = None) -> list[tuple]:
        """Run the SELECT ``queries/<name>.rq``; rows of plain values."""
        return self.select(load_query(name), bindings)

    def update(self, sparql: str) -> None:
        """Run a SPARQL update as one request (one transaction on Oxigraph)."""
        if self.read_only:
            raise StoreError(f"{self.location} is read-only; load it into a store of your own to change it "
                             f"(foonql load {self.location} --kb DIR)")
        text = _prefix_block() + sparql
        try:
            if self.kind == "remote":
                self.graph.update(text)
            else:
                self.graph.update(text, initNs=PREFIXES)
        except Exception as error:
            raise StoreError(f"update failed on {self.location}: {error}") from error
        self.changed()

    def load_ntriples(self, data: bytes) -> None:
        """Add N-Triples ``data`` to the default graph in one transaction (Oxigraph's native parser)."""
        if self.kind == "remote":
            raise StoreError(f"cannot bulk-load into the remote endpoint {self.location}")
        try:
            self.graph.store._inner.load(data, format=ox.RdfFormat.N_TRIPLES, to_graph=ox.DefaultGraph())
        except (SyntaxError, ValueError, OSError) as error:
            raise StoreError(f"cannot load N-Triples into {self.location}: {error}") from error
        self.changed()

    def changed(self) -> None:
        """Note that the store changed: cached views are rebuilt on next use."""
        self.generation += 1

    # ------------------------------------------------------------ views

    def network(self) -> FoonNetwork:
        """The network held in the store, read once per change (six SELECTs)."""
        if self._network is None or self._network_generation != self.generation:
            from foonql.rdf.convert import network_from_rows

            rows = {
                name: self.named_select(f"read_{name}")
                for name in ("units", "occurrences", "nodes", "states", "ingredients", "sources")
            }
            self._network = network_from_rows(**rows)
            self._network_generation = self.generation
        return self._network

    def source_files(self) -> dict[str, tuple[int | None, tuple[str, ...]]]:
        """Every source file: (units read from it, the videos it annotates)."""
        files: dict[str, tuple[int | None, list[str]]] = {}
        for name, units_read, video, _iri, _digest in self.named_select("read_source_files"):
            count, videos = files.setdefault(name, (units_read, []))
            if video is not None:
                videos.append(video)
        return {name: (count, tuple(sorted(videos))) for name, (count, videos) in files.items()}

    def source_identities(self) -> dict[str, tuple[str, str | None]]:
        """Every source's name with its IRI and content hash (None for a source known by name alone)."""
        return {name: (iri, digest) for name, _, _, iri, digest in self.named_select("read_source_files")}

    def unit_count(self) -> int:
        return self.named_select("count_units")[0][0]

    def triple_count(self) -> int:
        return self.select("SELECT (COUNT(*) AS ?n) WHERE { ?s ?p ?o }")[0][0]

    def clear(self) -> None:
        """Remove every triple."""
        self.update("DELETE WHERE { ?s ?p ?o }")

    def close(self) -> None:
        self.graph.close()

    def __enter__(self) -> KnowledgeBase:
        return self

    def __exit__(self, *exc) -> None:
        self.close()


def oxigraph_graph() -> rdflib.Graph:
    """An rdflib graph over a new Oxigraph store, bound to its default graph.

    Bound to the default graph, queries and updates go to Oxigraph's own SPARQL
    engine instead of rdflib's much slower one.
    """
    return rdflib.Graph(store="Oxigraph", identifier=DATASET_DEFAULT_GRAPH_ID)


def open_kb(spec: str | Path | None = None) -> KnowledgeBase:
    """Open a knowledge base.

    Parameters
    ----------
    spec : str or Path, optional
        None or ``"memory"`` for an in-memory Oxigraph store, ``http(s)://host:port[/path]`` for a remote
        SPARQL 1.1 endpoint (queries to ``<url>/query``, updates to
        ``<url>/update``), anything else a folder for a persistent Oxigraph
        store (created when missing).
    """
    text = "memory" if spec is None else str(spec)
    if text == "memory":
        return KnowledgeBase(oxigraph_graph(), "memory", "oxigraph")
    if text.startswith(("http://", "https://")):
        base = text.rstrip("/")
        store = SPARQLUpdateStore(query_endpoint=f"{base}/query", update_endpoint=f"{base}/update",
                                  method="POST", returnFormat="json", autocommit=True)
        return KnowledgeBase(rdflib.Graph(store=store, identifier=DATASET_DEFAULT_GRAPH_ID), base, "remote")
    path = Path(text)
    if path.exists() and not path.is_dir():
        raise StoreError(f"{path} is a file, not a knowledge base folder")
    path.mkdir(parents=True, exist_ok=True)
    graph = oxigraph_graph()
    try:
        graph.open(str(path))
    except Exception as error:
        raise StoreError(f"cannot open the Oxigraph store at {path}: {error}") from error
    return KnowledgeBase(graph, str(path), "oxigraph")
