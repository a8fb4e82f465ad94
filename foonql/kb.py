"""The knowledge-base front door: open, load, describe and export a FOON knowledge base.

These are the functions the CLI, the query language and the TUI call;
scripts may call them too.
"""

from __future__ import annotations

import gzip
import os
from collections.abc import Iterable
from pathlib import Path

from foonql.choices import DATASET_NAMES, EXPORT_FORMATS
from foonql.data import DATASETS, RECIPES, data_path
from foonql.errors import FoonValueError
from foonql.formats import (
    generate_fga_json,
    generate_foon,
    generate_foon_json,
    iter_foon_files,
    read_subgraph,
)
from foonql.model import SourceFile, Subgraph
from foonql.progress import progress
from foonql.rdf import KnowledgeBase, MergeReport
from foonql.rdf import open_kb as open_store
from foonql.rdf.exchange import RDF_FORMATS, rdf_format_of, rdf_text, read_rdf
from foonql.rdf.iris import content_digest, source_iri
from foonql.rdf.merge import SourceInfo, merge_stream, source_namer

__all__ = [
    "DATASET_NAMES",
    "EXPORT_FORMATS",
    "recipes_dir",
    "dataset_dir",
    "open_kb",
    "open_dataset",
    "write_dataset_dump",
    "default_kb",
    "read_subgraphs",
    "load",
    "stats",
    "export",
    "export_text",
]



def recipes_dir() -> Path:
    """The embedded default knowledge base's folder, ``recipes/``."""
    return data_path(RECIPES)


def dataset_dir(name: str) -> Path:
    """The folder of FOON files of the packaged dataset ``name`` (``"foon-111"``)."""
    if name not in DATASET_NAMES:
        raise FoonValueError(f"no dataset named {name!r}; foonql ships {', '.join(DATASET_NAMES)}")
    return data_path(DATASETS, name)


def _dataset_named(spec: str | os.PathLike) -> str | None:
    """``spec`` as a dataset name: a packaged dataset's name that is not also an existing path."""
    text = os.fspath(spec)
    return text if text in DATASET_NAMES and not Path(text).exists() else None


def open_kb(spec: str | os.PathLike | None = None, *, create: bool = True, wait: float = 0.0,
            timeout: float | None = None) -> KnowledgeBase:
    """Open a knowledge base: in memory (None), a folder, ``http(s)://...``, or a dataset's name.

    A packaged dataset's name (``"foon-111"``) opens it read-only in memory
    (:func:`open_dataset`), unless a file or folder of that name exists here:
    write ``./foon-111`` for a folder of that name. ``create``, ``wait`` and
    ``timeout`` are those of :func:`foonql.rdf.open_kb`.
    """
    name = None if spec is None else _dataset_named(spec)
    return open_dataset(name) if name else open_store(spec, create=create, wait=wait, timeout=timeout)


def open_dataset(name: str, *, writable: bool = False) -> KnowledgeBase:
    """The packaged dataset ``name`` merged in memory, loaded in bulk from its dump.

    It is read-only unless ``writable``: then it is a copy of the session's own,
    which ``LOAD`` and ``EXPAND`` may change (nothing is written back).
    """
    dump = data_path(DATASETS, f"{dataset_dir(name).name}.nt.gz")
    kb = open_store()
    kb.load_ntriples(gzip.decompress(dump.read_bytes()))
    kb.location, kb.read_only = name, not writable
    return kb


def write_dataset_dump(name: str, path: str | os.PathLike | None = None) -> Path:
    """Merge the dataset's files afresh and write the dump :func:`open_dataset` reads.

    The dump is the store's N-Triples, sorted, gzipped without a time stamp, so
    the same files always give the same bytes. Returns the path written.
    """
    kb = open_store()
    load(kb, [dataset_dir(name)], show_progress=False)
    lines = sorted(kb.dump_ntriples().decode().splitlines())
    target = Path(path) if path else data_path(DATASETS) / f"{name}.nt.gz"
    target.write_bytes(gzip.compress(("\n".join(lines) + "\n").encode(), compresslevel=9, mtime=0))
    return target


def read_subgraphs(paths: Iterable[str | os.PathLike], *, show_progress: bool | None = None) -> list[Subgraph]:
    """Read every FOON file named by ``paths`` (files or folders), with a progress bar on a terminal.

    Raises the first :class:`~foonql.errors.FoonFormatError`, which names its
    file, line and column.
    """
    files = list(iter_foon_files(paths))
    return [read_subgraph(path) for path in progress(files, len(files), "reading", enabled=show_progress)]


LOAD_CHUNK = 20_000
"""Units merged per chunk of a load: one existence query each, one chunk in memory at a time."""


def load(kb: KnowledgeBase, paths: Iterable[str | os.PathLike], *, show_progress: bool | None = None) -> MergeReport:
    """Merge FOON files (text, JSON) and RDF exports (.ttl, .nt, .jsonld) into ``kb``, all or nothing.

    The files are read one by one while the store takes their triples, in
    chunks of about :data:`LOAD_CHUNK` units, so a load holds one chunk in
    memory, not the whole network; a broken file raises its
    :class:`~foonql.errors.FoonFormatError` and leaves the knowledge base
    exactly as it was.
    """
    paths = [dataset_dir(name) if (name := _dataset_named(path)) else Path(path) for path in paths]
    rdf_files = [path for path in paths if path.is_file() and rdf_format_of(path)]
    foon_paths = [path for path in paths if path not in rdf_files]
    files = list(iter_foon_files(foon_paths)) if foon_paths else []
    name_of = source_namer(kb)

    def chunks():
        readings, size = {}, 0
        for path in progress(files, len(files), "loading", enabled=show_progress):
            digest = content_digest(path.read_bytes())
            subgraph = read_subgraph(path)
            own = frozenset({subgraph.name})
            name = name_of(subgraph.name, digest)
            declared: dict[str, SourceInfo] = {}
            renamed = _declared_sources(subgraph, name_of, declared)
            own_units = sum(unit.sources == own for unit in subgraph.units)
            if own_units or not subgraph.units:  # a file whose every unit names its sources is none itself
                declared[name] = SourceInfo(subgraph.videos, own_units, digest, str(source_iri(subgraph.name, digest)))
            for source, info in declared.items():
                readings.setdefault(source, (info, []))
            for unit in subgraph.units:  # a unit is read, as it stands, in each source it names
                for source in (name,) if unit.sources == own else sorted({renamed[item] for item in unit.sources}):
                    readings[source][1].append(unit)
            size += len(subgraph.units)
            if size >= LOAD_CHUNK:
                yield readings
                readings, size = {}, 0
        for path in rdf_files:
            for name, (info, units) in read_rdf(path).items():
                readings.setdefault(name, (info, []))[1].extend(units)
        yield readings

    with kb.writing():  # a shared folder store is held from the merge's first check to its last insert
        return merge_stream(kb, chunks())


def _declared_sources(subgraph: Subgraph, name_of, sources: dict[str, SourceInfo]) -> dict[str, str]:
    """Note in ``sources`` the files an exported network names as its units' sources; return their names in the store.

    A unit whose ``sources`` are not just its file (a ``# Read from:`` line, a
    JSON unit's ``sources``) keeps them; a source file of the export keeps
    its videos, units read and identity (name and content digest).
    """
    files = {file.name: file for file in subgraph.source_files}
    for unit in subgraph.units:
        if unit.sources != {subgraph.name}:
            for source in unit.sources:
                files.setdefault(source, SourceFile(source))
    renamed = {}
    for file in files.values():
        renamed[file.name] = name = name_of(file.name, file.digest) if file.digest else file.name
        sources.setdefault(name, SourceInfo(file.videos, file.units_read, file.digest,
                                            str(source_iri(file.name, file.digest)) if file.digest else None))
    return renamed


def default_kb() -> KnowledgeBase:
    """A fresh in-memory knowledge base holding the embedded recipes."""
    kb = open_kb()
    load(kb, [recipes_dir()], show_progress=False)
    return kb


def stats(kb: KnowledgeBase) -> dict[str, int]:
    """Counts of the knowledge base, by SPARQL counts in the store (no network read back).

    Units and object nodes are the annotated ones; ``derived_units`` counts the
    units made by expansion apart, ``expansions`` the expansions that made them.
    """
    units, nodes, object_labels, motion_types, edges = kb.named_select("stats")[0]
    level2 = {(kind, frozenset((states or "").split())) for kind, states in kb.named_select("stats_level2")}
    files = kb.source_files()
    derived_units, expansions = kb.named_select("stats_derived")[0]
    return {
        "units_read": sum(count or 0 for count, _ in files.values()),
        "units": units,
        "object_nodes_level1": object_labels,
        "object_nodes_level2": len(level2),
        "object_nodes_level3": nodes,
        "motion_nodes": units,
        "motion_types": motion_types,
        "edges": edges,
        "sources": len(files),
        "derived_units": derived_units,
        "expansions": expansions,
        "triples": kb.triple_count(),
    }


def export(kb: KnowledgeBase, fmt: str, path: str | os.PathLike) -> None:
    """Write the knowledge base to ``path`` as turtle, ntriples, jsonld, foon (text), json or foon-json.

    ``foon-json`` is the reference FOON tools' JSON (:mod:`foonql.formats.fga_json`).
    The FOON text and foonql JSON keep each unit's sources and each source's videos, units read
    and identity, so that loading the export gives the same provenance; ``foon-json`` has no place for them.
    The file holds what :func:`export_text` gives, UTF-8 with LF line ends.
    """
    Path(path).write_text(export_text(kb, fmt), encoding="utf-8", newline="\n")


def _exported_network(kb: KnowledgeBase) -> Subgraph:
    """The whole network as one nameless subgraph naming its source files (videos, units read, identity).

    Its units are the readings (:meth:`KnowledgeBase.readings`): a unit read
    in two files comes twice, each time as read there, under that file's
    name and at its place among that file's units, so loading the export
    gives each reading back as it was, place (``foon:sequence``) included.
    """
    identities = kb.source_identities()
    files = tuple(SourceFile(name, videos, count, identities.get(name, (None, None))[1])
                  for name, (count, videos) in sorted(kb.source_files().items()))
    return Subgraph("", tuple(kb.readings()), source_files=files)


def export_text(kb: KnowledgeBase, fmt: str) -> str:
    """The knowledge base as the text :func:`export` writes in ``fmt``."""
    if fmt in RDF_FORMATS:
        return rdf_text(kb, fmt)
    if fmt == "foon":
        return "".join(line + "\n" for line in generate_foon(_exported_network(kb)))
    if fmt == "json":
        return generate_foon_json(_exported_network(kb))
    if fmt == "foon-json":
        return generate_fga_json(kb.network())
    raise ValueError(f"Expected an export format among {', '.join(EXPORT_FORMATS)}, got {fmt!r}.")
