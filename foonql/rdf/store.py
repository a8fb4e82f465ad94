"""The knowledge base: one interface over three RDF stores.

- ``memory`` (the default): an Oxigraph store in memory;
- a folder: a persistent Oxigraph store on disk;
- ``http://host:port`` or ``http://host:port/sparql``: a remote SPARQL 1.1 endpoint,
  spoken to by :mod:`foonql.rdf.remote` with time-outs; the data lives in its default
  graph, or in the graph a ``?default-graph-uri=`` of the address names.

All reads are SPARQL queries from ``queries/*.rq`` with user values bound as
terms; all writes are SPARQL updates. The network read back from the store is
cached and dropped whenever the store changes.
"""

from __future__ import annotations

import gc
import io
import os
import re
import time
import traceback
from collections.abc import Iterable, Iterator, Mapping
from contextlib import contextmanager
from itertools import islice
from functools import cache
from importlib.resources import files
from pathlib import Path
from typing import TYPE_CHECKING

import pyoxigraph as ox

from foonql.errors import StoreError
from foonql.model import FoonNetwork, FunctionalUnit
from foonql.rdf import index_file, rollback
from foonql.rdf.answers import SparqlAnswer, answer_from_endpoint, answer_from_oxigraph, json_value, plain_value
from foonql.rdf.namespace import FOONID, PREFIXES
from foonql.rdf.remote import N_TRIPLES, SPARQL_JSON, SparqlEndpoint

if TYPE_CHECKING:
    import rdflib
    from rdflib.query import Result

    from foonql.rdf import network_index

__all__ = ["KnowledgeBase", "REMOTE_BATCH", "VALUES_BATCH", "open_kb", "load_query"]

_QUERIES = Path(str(files(__package__) / "queries"))


@cache
def load_query(name: str) -> str:
    """The text of ``queries/<name>.rq``."""
    return (_QUERIES / f"{name}.rq").read_text(encoding="utf-8")


VALUES_BATCH = 500
"""IRIs per ``VALUES`` block of a query foonql writes: Virtuoso compiles one into a call that takes
about a thousand arguments at most, so a query asking about more is sent in pieces."""

REMOTE_BATCH = 16_000
"""Bytes of statements per ``INSERT DATA`` request to a remote endpoint (about 200 triples): Virtuoso
refuses a request whose SQL translation passes 10,000 lines (at about 50 kB of statements)."""

_RDF_TYPE = "http://www.w3.org/1999/02/22-rdf-syntax-ns#type"
_TURTLE_HEADER = f"BASE <{FOONID}>\n" + "".join(f"PREFIX {prefix}: <{iri}>\n" for prefix, iri in PREFIXES.items())


class _TextStream(io.RawIOBase):
    """A binary file reading the ``header`` then each of ``parts``, made as they are read."""

    def __init__(self, parts: Iterable[str], header: str = ""):
        self.error: BaseException | None = None  # raised while making the parts, to raise again
        self._parts = iter(parts)
        self._pending = bytearray(header.encode("utf-8"))

    def readable(self) -> bool:
        return True

    def readinto(self, buffer) -> int:
        while len(self._pending) < len(buffer):
            try:
                chunk = list(islice(self._parts, 256))
            except BaseException as error:
                self.error = error
                raise
            if not chunk:
                break
            self._pending += ("\n".join(chunk) + "\n").encode("utf-8")
        count = min(len(buffer), len(self._pending))
        buffer[:count] = self._pending[:count]
        del self._pending[:count]
        return count


def _bind(sparql: str, bindings: Mapping[str, object] | None) -> str:
    """``sparql`` with a trailing VALUES clause binding each variable to its term.

    The terms are pyoxigraph's (or rdflib's), written in their N-Triples form
    (``str(term)``, rdflib's ``Node.n3()``), which escapes every literal, so a
    user's label can never end the literal and become SPARQL.
    """
    if not bindings:
        return sparql
    names = " ".join(f"?{name}" for name in bindings)
    terms = " ".join(term.n3() if hasattr(term, "n3") else str(term) for term in bindings.values())
    return f"{sparql}\nVALUES ({names}) {{ ({terms}) }}"


def _prefix_block() -> str:
    return "".join(f"PREFIX {prefix}: <{iri}>\n" for prefix, iri in PREFIXES.items())


class KnowledgeBase:
    """A FOON knowledge base: an Oxigraph ``store`` (pyoxigraph), or a remote ``endpoint``.

    Use :func:`open_kb` to make one. ``location`` says where it lives
    (``folder`` is set for a store on disk); ``read_only`` is True for one
    that refuses every update (a packaged dataset). :meth:`rdf_graph` gives
    an rdflib view for graph formats.

    A folder's store opened ``shared`` reads through a read-only handle, which
    takes no lock, and holds the store's lock only while it writes
    (:meth:`writing`): other processes read it meanwhile, and write it
    between this one's writes; ``wait`` is how long a write waits for another
    process's.
    """

    def __init__(self, store: ox.Store | None, location: str, kind: str, *, read_only: bool = False,
                 endpoint: SparqlEndpoint | None = None, folder: Path | None = None, shared: bool = False,
                 wait: float = 0.0):
        self.store = store
        self.folder = folder
        self.shared = shared and folder is not None
        self._wait = wait
        self._writing = 0
        self._view: rdflib.Graph | None = None
        self.endpoint = endpoint
        self.location = location
        self.kind = kind
        self.read_only = read_only
        self.generation = 0
        self._network: FoonNetwork | None = None
        self._network_generation = -1
        self._index = None
        self._index_generation = -1
        self._files_seen = None  # a read-only handle's folder as it was just before the handle was opened

    # ------------------------------------------------------------ SPARQL

    def query(self, sparql: str, bindings: Mapping[str, object] | None = None) -> Result:
        """Run a SPARQL query (an rdflib result: imports rdflib); user values go in ``bindings``, never into
        the text. :meth:`answer` and :meth:`select` give plain values without rdflib."""
        if self.kind == "remote":
            return self._remote_query(_bind(_prefix_block() + sparql, bindings))
        try:
            return self.rdf_graph().query(_bind(sparql, bindings), initNs=PREFIXES)
        except Exception as error:  # the stores raise their own exception types
            raise StoreError(f"query failed on {self.location}: {error}") from error

    def _remote_query(self, text: str) -> Result:
        import rdflib
        from rdflib.query import Result

        media, body = self.endpoint.query(text)
        try:
            if media == SPARQL_JSON:
                return Result.parse(io.BytesIO(body), format="json")
            if media == N_TRIPLES:
                result = Result("CONSTRUCT")
                result.graph = rdflib.Graph().parse(data=body.decode("utf-8"), format="nt")
                return result
        except Exception as error:  # rdflib's parsers raise their own types
            raise StoreError(f"{self.location} sent an answer that cannot be read: {error}") from error
        raise StoreError(f"{self.location} is not a SPARQL endpoint: it answered a query with "
                         f"{media or 'no media type'}")

    def answer(self, sparql: str) -> SparqlAnswer:
        """A query's answer as plain values (:mod:`foonql.rdf.answers`): a SELECT's rows, an ASK's boolean or
        a CONSTRUCT's triples; run in Oxigraph, or by the endpoint, with no rdflib."""
        if self.kind == "remote":
            return answer_from_endpoint(*self.endpoint.query(_prefix_block() + sparql), self.location)
        try:
            return answer_from_oxigraph(self.store.query(sparql, prefixes=PREFIXES))
        except (SyntaxError, ValueError, OSError, RuntimeError) as error:  # RuntimeError: a SERVICE's reply
            raise StoreError(f"query failed on {self.location}: {error}") from error

    def select(self, sparql: str, bindings: Mapping[str, object] | None = None) -> list[tuple]:
        """Run a SELECT and return its rows as tuples of plain Python values.

        IRIs and strings come back as ``str``, typed literals as ``int``,
        ``float`` or ``bool``, unbound variables as None. On Oxigraph this
        skips rdflib's term objects, which cost ten times the query itself.
        """
        if self.kind == "remote":
            results = self.endpoint.select(_bind(_prefix_block() + sparql, bindings))
            names = results.get("head", {}).get("vars", [])
            return [tuple(json_value(row.get(name)) for name in names)
                    for row in results.get("results", {}).get("bindings", [])]
        prefixes = {prefix: str(iri) for prefix, iri in PREFIXES.items()}
        try:
            solutions = self.store.query(_bind(sparql, bindings), prefixes=prefixes)
            return [tuple(plain_value(term) for term in solution) for solution in solutions]
        except (SyntaxError, ValueError, OSError) as error:
            raise StoreError(f"query failed on {self.location}: {error}") from error

    def named_select(self, name: str, bindings: Mapping[str, object] | None = None) -> list[tuple]:
        """Run the SELECT ``queries/<name>.rq``; rows of plain values."""
        return self.select(load_query(name), bindings)

    def _check_writable(self) -> None:
        if self.read_only:
            raise StoreError(f"{self.location} is read-only; load it into a store of your own to change it "
                             f"(foonql load {self.location} --kb DIR)")

    def update(self, sparql: str) -> None:
        """Run a SPARQL update as one request (one transaction on Oxigraph)."""
        self._check_writable()
        text = _prefix_block() + sparql
        if self.kind == "remote":
            self.endpoint.update(text)
        else:
            with self.writing():
                try:
                    self.store.update(text)
                except (SyntaxError, ValueError, OSError) as error:
                    raise StoreError(f"update failed on {self.location}: {error}") from error
        self.changed()

    def dump_ntriples(self) -> bytes:
        """The default graph as N-Triples (Oxigraph's native serialiser); remote: its CONSTRUCT copy."""
        if self.kind == "remote":
            return self.rdf_graph().serialize(format="nt", encoding="utf-8")
        return self.store.dump(format=ox.RdfFormat.N_TRIPLES, from_graph=ox.DefaultGraph())

    def load_ntriples(self, data: bytes) -> None:
        """Add N-Triples ``data`` to the default graph in one transaction (Oxigraph's native parser)."""
        if self.kind == "remote":
            raise StoreError(f"cannot bulk-load into the remote endpoint {self.location}")
        with self.writing():
            try:
                self.store.load(data, format=ox.RdfFormat.N_TRIPLES, to_graph=ox.DefaultGraph())
            except (SyntaxError, ValueError, OSError) as error:
                raise StoreError(f"cannot load N-Triples into {self.location}: {error}") from error
        self.changed()

    def add_statements(self, statements: Iterable[str]) -> None:
        """Add Turtle ``statements`` (``s p o ; p o .``, IRIs relative to ``foonid:``) all or nothing.

        In memory they are one transaction; on disk they stream into
        Oxigraph's bulk loader in bounded memory, guarded by a checkpoint
        (:mod:`foonql.rdf.rollback`), and the store is compacted at the end
        (a store left in a few uncompacted table files took 10 s to open at
        100k units), so the next open costs what a compacted store's costs; a
        remote endpoint gets them in ``INSERT DATA`` requests of about
        :data:`REMOTE_BATCH` bytes, each one transaction on the server, split
        only between two strings of ``statements`` (see :meth:`_remote_insert`).
        """
        self._check_writable()
        if self.kind == "remote":
            self._remote_insert(statements)
        elif self.folder is None:
            self._native_write(self.store.load, _TURTLE_HEADER + "\n".join(statements))
        else:
            with self.writing():
                self._bulk_write(statements)
        self.changed()

    def _remote_insert(self, statements: Iterable[str]) -> None:
        """Send ``statements`` in ``INSERT DATA`` requests of about :data:`REMOTE_BATCH` bytes.

        A request ends only between two strings, so one cut short (a refusal,
        a killed client) leaves the endpoint with whole strings of the ones
        sent before it, never half of one.
        """
        graph = self.endpoint.graph
        # BASE before the prefixes: Virtuoso reads no BASE after a PREFIX
        head = f"BASE <{FOONID}>\n" + _prefix_block() + "INSERT DATA {\n" + (f"GRAPH <{graph}> {{\n" if graph else "")
        tail = "\n}" + ("\n}" if graph else "")
        batch: list[str] = []
        size = sent = 0
        for statement in [*statements, None]:
            if statement is not None:
                batch.append(statement)
                size += len(statement)
            if batch and (statement is None or size >= REMOTE_BATCH):
                try:
                    self.endpoint.update(head + "\n".join(batch) + tail)
                except StoreError as error:
                    if sent:
                        raise StoreError(f"{error}; the {sent} requests sent before it stay (whole units, nodes "
                                         f"and sources): load again to complete them") from None
                    raise
                sent += 1
                batch, size = [], 0

    @contextmanager
    def writing(self) -> Iterator[None]:
        """Hold a shared folder's store for writing for the block.

        Reads and writes in the block go to the writable store (a merge's
        checks and its inserts see one state, no other writer between them);
        after it the lock is let go and a fresh read-only handle sees what was
        written. Blocks nest; other stores have nothing to do. A store that
        another process writes is waited for as long as :func:`open_kb`'s
        ``wait`` says, then refused naming that process.
        """
        if not self.shared or self._writing:
            self._writing += 1
            try:
                yield
            finally:
                self._writing -= 1
            return
        self._view = None
        self.store = _open_writer(self.folder, self._wait)
        self._writing += 1
        try:
            yield
        finally:
            self._writing -= 1
            self._view = None
            self.store = None
            gc.collect()  # the writable store's last reference goes: its lock with it
            self._files_seen = index_file.fingerprint(self.folder)
            self.store = ox.Store.read_only(str(self.folder))

    def _native_write(self, write, data) -> None:
        try:
            write(data, format=ox.RdfFormat.TURTLE, to_graph=ox.DefaultGraph())
        except (SyntaxError, ValueError, OSError) as error:
            raise StoreError(f"cannot write into {self.location}: {error}") from error

    def _bulk_write(self, statements: Iterable[str]) -> None:
        folder = self.folder
        rollback.begin(self.store, folder)
        stream = _TextStream(statements, _TURTLE_HEADER)
        try:
            self._native_write(self.store.bulk_load, stream)
            self.store.optimize()
        except BaseException as error:
            traceback.clear_frames(error.__traceback__)  # they hold the store open
            self._reopen(folder)
            if stream.error is not None:
                raise stream.error from None
            raise
        rollback.commit(folder)

    def _reopen(self, folder: Path) -> None:
        """Close the store, undo the load cut short in it and open it again."""
        self.close()
        gc.collect()
        rollback.recover(folder)
        self.store = ox.Store(str(folder))

    def changed(self) -> None:
        """Note that the store changed: cached views are rebuilt on next use, the kept index is dropped."""
        self.generation += 1
        if self.folder is not None:
            index_file.drop_stored_index(self.folder)

    # ------------------------------------------------------------ views

    def network(self) -> FoonNetwork:
        """The network held in the store, read once per change.

        From an Oxigraph store in one pass over its triples; from a remote
        endpoint by seven SELECTs.
        """
        if self._network is None or self._network_generation != self.generation:
            from foonql.rdf.convert import network_from_rows

            self._network = network_from_rows(**self._network_rows())
            self._network_generation = self.generation
        return self._network

    def readings(self) -> list[FunctionalUnit]:
        """Every unit as read in each of its sources (naming that source alone), by source name and place there.

        What a whole-network FOON export writes, so that loading it gives
        every reading back (:func:`~foonql.rdf.convert.readings_from_rows`).
        """
        from foonql.rdf.convert import readings_from_rows

        return readings_from_rows(**self._network_rows())

    def _network_rows(self) -> dict[str, list[tuple]]:
        """The rows of the ``read_*`` queries: from a remote endpoint by seven SELECTs, else from the triples."""
        from foonql.rdf.convert import rows_from_triples

        if self.kind == "remote":
            return {name: self.named_select(f"read_{name}")
                    for name in ("units", "occurrences", "nodes", "states", "ingredients", "sources", "labels")}
        return rows_from_triples(self._network_triples())

    def _network_triples(self) -> Iterator[tuple[str, str, str]]:
        """The triples the network is read from, predicate by predicate: nothing else the store holds."""
        from foonql.rdf.convert import NETWORK_CLASSES, NETWORK_PREDICATES

        graph = ox.DefaultGraph()
        for predicate in NETWORK_PREDICATES:
            for quad in self.store.quads_for_pattern(None, ox.NamedNode(predicate), None, graph):
                yield quad.subject.value, predicate, quad.object.value
        kind = ox.NamedNode(_RDF_TYPE)
        for cls in NETWORK_CLASSES:
            for quad in self.store.quads_for_pattern(None, kind, ox.NamedNode(cls), graph):
                yield quad.subject.value, _RDF_TYPE, cls

    def subject_objects(self, predicate: str) -> Iterator[tuple[str, str]]:
        """Every (subject, object) pair of ``predicate`` (``foon:input``, ``rdfs:label``) in the default graph, as text.

        From an Oxigraph store by a scan of its quads, streamed (three times
        faster than the same SELECT, and no term conversion); from a remote
        endpoint by one SELECT. Literal objects come as their lexical text.
        """
        prefix, _, name = predicate.partition(":")
        iri = f"{PREFIXES[prefix]}{name}"
        if self.kind == "remote":
            rows = self.select("SELECT ?s ?o WHERE { ?s ?p ?o }", {"p": ox.NamedNode(iri)})
            return ((subject, str(value)) for subject, value in rows)
        pattern = ox.NamedNode(iri)
        return ((quad.subject.value, quad.object.value)
                for quad in self.store.quads_for_pattern(None, pattern, None, ox.DefaultGraph()))

    def stored_index(self) -> network_index.StoredIndex:
        """The network's structure at level 3 as integer arrays, built without the Python model.

        Kept in a folder's store (:mod:`foonql.rdf.network_index`) and read
        from there while the store is unchanged; once per change.
        """
        if self.kind == "remote":
            raise StoreError(f"{self.location} is a remote endpoint: its network is read, not indexed in place")
        if self._index is None or self._index_generation != self.generation:
            from foonql.rdf import network_index

            self._index = network_index.stored_index(self.store, self.folder, self._files_seen)
            self._index_generation = self.generation
        return self._index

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

    def rdf_graph(self) -> rdflib.Graph:
        """Every triple as an rdflib graph (for RDF formats): a view of the store, or a remote one's copy."""
        import rdflib  # 0.1 s to import: only for the RDF formats and rdflib views
        from rdflib.graph import DATASET_DEFAULT_GRAPH_ID

        if self.kind != "remote":
            if self._view is None:
                from oxrdflib import OxigraphStore  # imports rdflib's SPARQL machinery: only when asked

                self._view = rdflib.Graph(store=OxigraphStore(store=self.store), identifier=DATASET_DEFAULT_GRAPH_ID)
                for prefix, iri in PREFIXES.items():
                    self._view.bind(prefix, iri)
            return self._view
        result = self.query("CONSTRUCT { ?s ?p ?o } WHERE { ?s ?p ?o }")
        graph = result.graph if result.graph is not None else rdflib.Graph()
        for prefix, iri in PREFIXES.items():
            graph.bind(prefix, iri)
        return graph

    def clear(self) -> None:
        """Remove every triple (of a remote endpoint: of the graph the knowledge base lives in)."""
        graph = self.endpoint.graph if self.endpoint is not None else None
        self.update(f"CLEAR SILENT GRAPH <{graph}>" if graph else "DELETE WHERE { ?s ?p ?o }")

    def close(self) -> None:
        self._view = None
        self.store = None

    def __enter__(self) -> KnowledgeBase:
        return self

    def __exit__(self, *exc) -> None:
        self.close()


_SCHEME = re.compile(r"^([A-Za-z][A-Za-z0-9+.-]*)://")


def _lock_holder(folder: Path) -> int | None:
    """The process holding the store's RocksDB ``LOCK`` file, from ``/proc/locks`` (Linux), or None."""
    try:
        lock = os.stat(folder / "LOCK")
        table = Path("/proc/locks").read_text(encoding="ascii")
    except OSError:
        return None
    for line in table.splitlines():
        fields = line.split()
        if len(fields) >= 6 and fields[5].endswith(f":{lock.st_ino}"):
            return int(fields[4]) if fields[4].isdigit() else None
    return None


def _open_folder(path: Path, create: bool, wait: float, shared: bool) -> KnowledgeBase:
    """The Oxigraph store in ``path``: held from now on, waiting up to ``wait`` seconds while another
    process holds it, or (``shared``) read without its lock and held only while writing."""
    if path.exists() and not path.is_dir():
        raise StoreError(f"{path} is a file, not a knowledge base folder")
    if path.is_dir() and any(path.iterdir()) and not (path / "CURRENT").is_file():
        raise StoreError(f"{path} is a folder but not a knowledge base (no Oxigraph store in it)")
    if not (path / "CURRENT").is_file() and not create:
        raise StoreError(f"there is no knowledge base at {path} (--create makes a new one)")
    path.mkdir(parents=True, exist_ok=True)
    if not shared:
        return KnowledgeBase(_open_writer(path, wait), str(path), "oxigraph", folder=path)
    try:  # make a new store, or undo a load cut short, when no other process writes it
        _open_writer(path, 0.0 if (path / "CURRENT").is_file() else wait)
        gc.collect()
    except StoreError:
        if not (path / "CURRENT").is_file():
            raise
    seen = index_file.fingerprint(path)
    try:
        store = ox.Store.read_only(str(path))
    except OSError as error:
        raise StoreError(f"cannot open the Oxigraph store at {path}: {error}") from error
    kb = KnowledgeBase(store, str(path), "oxigraph", folder=path, shared=True, wait=wait)
    kb._files_seen = seen
    return kb


def _open_writer(path: Path, wait: float) -> ox.Store:
    """The store in ``path`` opened for writing (its lock taken, a load cut short undone), waiting up to
    ``wait`` seconds while another process holds it."""
    deadline = time.monotonic() + wait
    while True:
        try:
            rollback.recover(path)
            return ox.Store(str(path))
        except OSError as error:
            if "lock" not in str(error).lower():
                raise StoreError(f"cannot open the Oxigraph store at {path}: {error}") from error
            if time.monotonic() >= deadline:
                holder = _lock_holder(path)
                by = f" by process {holder}" if holder else " by another process"
                raise StoreError(f"the knowledge base {path} is in use{by}; wait for it to finish "
                                 f"(--wait SECONDS waits)") from None
            time.sleep(0.2)


def open_kb(spec: str | Path | None = None, *, create: bool = True, wait: float = 0.0,
            timeout: float | None = None, shared: bool = True) -> KnowledgeBase:
    """Open a knowledge base.

    Parameters
    ----------
    spec : str or Path, optional
        None or ``"memory"`` for an in-memory Oxigraph store, ``http(s)://host:port[/path]`` for a remote
        SPARQL 1.1 endpoint (queries to ``<url>/query``, updates to
        ``<url>/update``, data in its default graph), anything else a folder
        for a persistent Oxigraph store.
    create : bool
        Make a new store in a folder that is missing or empty (else refuse it).
        A folder holding anything else than an Oxigraph store is always refused.
    wait : float
        Seconds to wait for a folder's store that another process holds.
    shared : bool
        Read a folder's store without holding it, taking its lock only while
        writing (:meth:`KnowledgeBase.writing`); False holds it from now on.
    timeout : float, optional
        Seconds to wait for a remote endpoint (default: ``$FOONQL_TIMEOUT`` or 30).
    """
    text = "memory" if spec is None else str(spec)
    if text == "memory":
        return KnowledgeBase(ox.Store(), "memory", "oxigraph")
    scheme = _SCHEME.match(text)
    if scheme and scheme[1].lower() in ("http", "https"):
        endpoint = SparqlEndpoint(text, timeout)
        return KnowledgeBase(None, endpoint.base, "remote", endpoint=endpoint)
    if scheme:
        raise StoreError(f"{text}: a knowledge base is a folder or an http(s):// SPARQL endpoint, "
                         f"not a {scheme[1]}:// address")
    return _open_folder(Path(text), create, wait, shared)
