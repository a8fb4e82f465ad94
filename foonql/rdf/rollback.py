"""All or nothing for bulk loads into an Oxigraph store on disk.

Oxigraph's ``bulk_load`` writes sorted files straight into the store, fast and
in bounded memory, but not as one transaction. Around it foonql keeps a
checkpoint of the store as it was (RocksDB's checkpoint: hard links, so it
costs next to nothing and no copy):

1. :func:`begin` writes the checkpoint into ``<store>/.foonql-rollback.partial``
   and renames it to ``.foonql-rollback`` once whole;
2. the load writes into the store;
3. :func:`commit` renames the checkpoint to ``.foonql-rollback.done``, then
   deletes it.

A process killed between 1 and 3 leaves ``.foonql-rollback``: the next open
(:func:`recover`, the store being closed) puts the checkpoint back in place
of the store, so the store is found as it was before the load. Each step of
the restore can be repeated, so a restore that is itself killed finishes at
the next open.
"""

from __future__ import annotations

import fcntl
import os
import shutil
from pathlib import Path

import pyoxigraph as ox

__all__ = ["begin", "commit", "recover", "pending"]

_CHECKPOINT = ".foonql-rollback"
_PARTIAL = ".foonql-rollback.partial"
_DONE = ".foonql-rollback.done"
_RESTORE_LIST = ".foonql-rollback.files"
_OURS = {_CHECKPOINT, _PARTIAL, _DONE, _RESTORE_LIST, "LOCK"}


def pending(folder: Path) -> bool:
    """Whether a load into ``folder`` was cut short and is still to be undone."""
    return (folder / _CHECKPOINT).is_dir()


def begin(store: ox.Store, folder: Path) -> None:
    """Keep a checkpoint of ``store`` (open on ``folder``) to go back to if the load does not finish."""
    shutil.rmtree(folder / _PARTIAL, ignore_errors=True)
    store.flush()
    store.backup(str(folder / _PARTIAL))
    os.replace(folder / _PARTIAL, folder / _CHECKPOINT)
    _sync(folder)


def commit(folder: Path) -> None:
    """The load finished: drop the checkpoint."""
    os.replace(folder / _CHECKPOINT, folder / _DONE)
    _sync(folder)
    shutil.rmtree(folder / _DONE, ignore_errors=True)


def recover(folder: Path) -> bool:
    """Undo a load into ``folder`` cut short, and clear what a cut-short begin or commit left.

    The store must be closed. Returns True when a load was undone; False,
    doing nothing, when there was none or another process holds the store.
    """
    for leftover in (_PARTIAL, _DONE):
        shutil.rmtree(folder / leftover, ignore_errors=True)
    if not pending(folder):
        return False
    with open(folder / "LOCK", "a+b") as lock:
        try:
            fcntl.lockf(lock, fcntl.LOCK_EX | fcntl.LOCK_NB)
        except OSError:
            return False  # a load in progress in another process: its own to finish or undo
        _restore(folder)
    return True


def _restore(folder: Path) -> None:
    checkpoint = folder / _CHECKPOINT
    listing = folder / _RESTORE_LIST
    if not listing.is_file():
        names = sorted(name for name in os.listdir(checkpoint) if name != "LOCK")
        partial = listing.with_suffix(".tmp")
        partial.write_text("\n".join(names), encoding="utf-8")
        os.replace(partial, listing)
    keep = set(listing.read_text(encoding="utf-8").split("\n")) - {""}
    for name in keep:
        if (checkpoint / name).exists():
            os.replace(checkpoint / name, folder / name)
    for entry in folder.iterdir():
        if entry.name not in keep and entry.name not in _OURS:
            shutil.rmtree(entry) if entry.is_dir() else entry.unlink()
    _sync(folder)
    shutil.rmtree(checkpoint)
    listing.unlink()


def _sync(folder: Path) -> None:
    """Make the renames in ``folder`` durable."""
    descriptor = os.open(folder, os.O_RDONLY)
    try:
        os.fsync(descriptor)
    finally:
        os.close(descriptor)
