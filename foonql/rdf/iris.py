"""IRIs derived from identity: the same object node or unit always gets the same IRI.

Labels are percent-encoded into type IRIs; nodes and units get a hash of their
canonical level-3 key, so equal nodes in two files are one IRI and a unit already
in the store is found by its IRI.
"""

from __future__ import annotations

import hashlib
import json
from functools import lru_cache
from urllib.parse import quote, unquote

from foonql.model import FunctionalUnit, ObjectNode
from foonql.rdf.namespace import FOONID

__all__ = [
    "object_type_iri",
    "state_type_iri",
    "motion_type_iri",
    "source_iri",
    "content_digest",
    "node_iri",
    "unit_iri",
    "label_of_type_iri",
    "reading_key",
    "reading_iri",
]

_BASE = str(FOONID)


def _digest(canonical: str) -> str:
    return hashlib.blake2b(canonical.encode("utf-8"), digest_size=10).hexdigest()


@lru_cache(maxsize=65536)
def object_type_iri(label: str) -> str:
    return f"{_BASE}object/{quote(label, safe='')}"


@lru_cache(maxsize=65536)
def state_type_iri(label: str) -> str:
    return f"{_BASE}state/{quote(label, safe='')}"


@lru_cache(maxsize=65536)
def motion_type_iri(label: str) -> str:
    return f"{_BASE}motion/{quote(label, safe='')}"


def content_digest(data: bytes) -> str:
    """The hash of a source file's bytes (20 hex digits)."""
    return hashlib.blake2b(data, digest_size=10).hexdigest()


def source_iri(name: str, digest: str | None = None) -> str:
    """A source's IRI: from its relative path and content hash, or (without a hash) from its name alone."""
    if digest is None:
        return f"{_BASE}source/{quote(name, safe='')}"
    return f"{_BASE}source/{_digest(name + chr(0) + digest)}"


def reading_key(source: str) -> str:
    """The part of a source's IRI that names a unit's reading in that source (``unit/<hash>/motion/<key>``)."""
    return source.rsplit("/", 1)[1]


def reading_iri(unit: str, source: str) -> str:
    """The IRI of unit ``unit`` as read in source ``source``: its motion node there."""
    return f"{unit}/motion/{reading_key(source)}"


def label_of_type_iri(iri: str) -> str:
    """The label encoded in an object, state or motion type IRI."""
    return unquote(iri.rsplit("/", 1)[1])


@lru_cache(maxsize=1 << 17)  # bounded: a load's chunk meets its nodes again and again, but a million units'
def _node_hash(key: tuple) -> str:  # nodes, or a long-running process (the TUI, a fuzz run), would stay in memory
    label, states = key
    canonical = [
        label,
        sorted([state.label, sorted(state.ingredients), state.related or ""] for state in states),
    ]
    return _digest(json.dumps(canonical, ensure_ascii=False, separators=(",", ":")))


def node_hash(node: ObjectNode) -> str:
    """The stable hash of a node's level-3 key."""
    return _node_hash(node.key(3))


def node_iri(node: ObjectNode) -> str:
    return f"{_BASE}node/{node_hash(node)}"


def unit_hash(unit: FunctionalUnit) -> str:
    """The stable hash of a unit's identity: input node hashes, motion type, output node hashes."""
    canonical = [
        sorted({node_hash(node) for node in unit.input_nodes}),
        unit.motion.motion_type,
        sorted({node_hash(node) for node in unit.output_nodes}),
    ]
    return _digest(json.dumps(canonical, ensure_ascii=False, separators=(",", ":")))


def unit_iri(unit: FunctionalUnit) -> str:
    return f"{_BASE}unit/{unit_hash(unit)}"
