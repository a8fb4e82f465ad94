"""Where a folder store keeps its network index, and the fingerprint that says whether it is still the store's.

Kept apart from :mod:`foonql.rdf.network_index` so that opening a store
(which takes the fingerprint) imports no numpy.
"""

from __future__ import annotations

import os
from pathlib import Path

__all__ = ["INDEX_FILE", "fingerprint", "drop_stored_index"]

INDEX_FILE = ".foonql-index.npz"


def fingerprint(folder: Path) -> tuple[str, ...]:
    """The names and sizes of the store's data files (RocksDB's tables and non-empty logs)."""
    entries = sorted(f"{entry.name}:{entry.stat().st_size}" for entry in os.scandir(folder)
                     if entry.name.endswith(".sst") or (entry.name.endswith(".log") and entry.stat().st_size))
    return tuple(entries) or ("",)


def drop_stored_index(folder: Path) -> None:
    """Forget the index kept in ``folder`` (the store is about to change)."""
    (folder / INDEX_FILE).unlink(missing_ok=True)
