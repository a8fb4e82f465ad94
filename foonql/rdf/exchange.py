"""Export the knowledge base as RDF (Turtle, N-Triples, JSON-LD) and import such files back.

An import reads the file into a scratch in-memory store, rebuilds each unit
as read in each of its sources (its readings, at their places there) and
merges those like any load, so importing an export into an empty knowledge
base gives back the same triples, and into a full one merges the two.
"""

from __future__ import annotations

from pathlib import Path

import pyoxigraph as ox

from foonql.choices import EXPORT_SUFFIXES
from foonql.errors import FoonFormatError
from foonql.rdf.merge import MergeReport, Readings, SourceInfo, merge_stream
from foonql.rdf.store import KnowledgeBase

__all__ = ["RDF_FORMATS", "export_rdf", "rdf_text", "read_rdf", "import_rdf", "rdf_format_of"]

RDF_FORMATS = {"turtle": "ox-turtle", "ntriples": "ox-ntriples", "jsonld": "ox-json-ld"}
_SUFFIXES = {suffix: fmt for suffix, fmt in EXPORT_SUFFIXES.items() if fmt in RDF_FORMATS}


def rdf_format_of(path: str | Path) -> str | None:
    """The RDF format a file name's suffix names (``.ttl``, ``.nt``, ``.jsonld``), or None."""
    return _SUFFIXES.get(Path(path).suffix.lower())


def export_rdf(kb: KnowledgeBase, path: str | Path, fmt: str = "turtle") -> None:
    """Write every triple of ``kb`` to ``path`` in ``fmt`` (turtle, ntriples or jsonld)."""
    if fmt not in RDF_FORMATS:
        raise ValueError(f"Expected an RDF format among {', '.join(RDF_FORMATS)}, got {fmt!r}.")
    kb.rdf_graph().serialize(destination=str(path), format=RDF_FORMATS[fmt])


def rdf_text(kb: KnowledgeBase, fmt: str = "turtle") -> str:
    """Every triple of ``kb`` as text in ``fmt`` (turtle, ntriples or jsonld)."""
    if fmt not in RDF_FORMATS:
        raise ValueError(f"Expected an RDF format among {', '.join(RDF_FORMATS)}, got {fmt!r}.")
    return kb.rdf_graph().serialize(format=RDF_FORMATS[fmt])


def read_rdf(path: str | Path, fmt: str | None = None) -> Readings:
    """Read an RDF export: each source's name, with what is known of it and its units as read there, in order."""
    fmt = fmt or rdf_format_of(path)
    if fmt not in RDF_FORMATS:
        raise FoonFormatError(f"{path}: not an RDF file (expected .ttl, .nt or .jsonld)")
    scratch = KnowledgeBase(ox.Store(), f"scratch:{path}", "oxigraph")
    try:
        scratch.rdf_graph().parse(str(path), format=RDF_FORMATS[fmt])
    except (SyntaxError, ValueError, OSError) as error:
        raise FoonFormatError(f"{path}: {error}") from error
    scratch.changed()
    identities = scratch.source_identities()
    readings = {name: (SourceInfo(videos, count, identities[name][1], identities[name][0]), [])
                for name, (count, videos) in scratch.source_files().items()}
    for unit in scratch.readings():  # by source, at its place there
        for name in unit.sources:
            readings.setdefault(name, (SourceInfo(), []))[1].append(unit)
    return readings


def import_rdf(kb: KnowledgeBase, path: str | Path, fmt: str | None = None) -> MergeReport:
    """Merge the units of an RDF file, as read in each of their sources, into ``kb``."""
    return merge_stream(kb, [read_rdf(path, fmt)])
