"""Loads into a disk store are all or nothing: a process killed mid-load, or a load that fails,
leaves the store as it was; a finished load leaves no checkpoint behind and a compacted store."""

from __future__ import annotations

import os
import signal
import subprocess
import sys

import pytest

from foonql.errors import MergeError
from foonql.kb import load
from foonql.rdf import open_kb, rollback
from foonql.rdf.store import KnowledgeBase
from tests.conftest import foon111_files
from tests.rdf.conftest import snapshot

# A child process loading FOON files into a store, stopping (to be killed) at ``where``:
# "stream" after part of the triples went to the bulk loader, "commit" once all of them are in.
CHILD = """
import sys, time
from pathlib import Path
from foonql.kb import load
from foonql.rdf import open_kb, rollback
from foonql.rdf.store import KnowledgeBase

folder, where, files = Path(sys.argv[1]), sys.argv[2], sys.argv[3:]

def stop():
    print("stopped", flush=True)
    time.sleep(600)

if where == "commit":
    rollback.commit = lambda folder: stop()
else:
    write = KnowledgeBase.add_statements
    def add_statements(self, statements):
        def some_then_stop():
            for count, statement in enumerate(statements):
                if count == 2000:
                    self.store.flush()
                    stop()
                yield statement
        write(self, some_then_stop())
    KnowledgeBase.add_statements = add_statements
load(open_kb(folder), files, show_progress=False)
"""


def _loaded_in_memory(recipes_dir, files) -> set[tuple]:
    kb = open_kb()
    load(kb, [recipes_dir], show_progress=False)
    load(kb, files, show_progress=False)
    return snapshot(kb)


@pytest.fixture
def small_store(tmp_path, recipes_dir):
    """A disk store holding the embedded recipes, closed, and its triples."""
    folder = tmp_path / "kb"
    with open_kb(folder) as kb:
        load(kb, [recipes_dir], show_progress=False)
        before = snapshot(kb)
    return folder, before


@pytest.mark.parametrize("where", ["stream", "commit"])
def test_a_load_killed_midway_leaves_the_store_as_it_was(small_store, recipes_dir, where):
    folder, before = small_store
    files = [str(path) for path in foon111_files()[:40]]
    child = subprocess.Popen([sys.executable, "-c", CHILD, str(folder), where, *files],
                             stdout=subprocess.PIPE, text=True)
    try:
        assert child.stdout.readline().strip() == "stopped"
        assert rollback.pending(folder)
    finally:
        os.kill(child.pid, signal.SIGKILL)
        child.wait()
    with open_kb(folder, create=False) as kb:
        assert snapshot(kb) == before
        assert not rollback.pending(folder)
        load(kb, files, show_progress=False)  # and the store takes the load again
        assert snapshot(kb) == _loaded_in_memory(recipes_dir, files)


def test_a_load_that_fails_midway_leaves_the_store_as_it_was_and_usable(small_store, recipes_dir, foon111_dir, monkeypatch):
    folder, before = small_store
    write = KnowledgeBase.add_statements

    def failing(self, statements):
        def broken():
            for count, statement in enumerate(statements):
                if count == 5000:
                    raise MemoryError("the machine ran out")
                yield statement
        write(self, broken())

    with open_kb(folder, create=False) as kb:
        monkeypatch.setattr(KnowledgeBase, "add_statements", failing)
        with pytest.raises((MemoryError, MergeError)):
            load(kb, [foon111_dir], show_progress=False)
        monkeypatch.setattr(KnowledgeBase, "add_statements", write)
        assert snapshot(kb) == before
        assert not rollback.pending(folder)
        load(kb, [foon111_dir], show_progress=False)
        assert snapshot(kb) == _loaded_in_memory(recipes_dir, [foon111_dir])


def test_a_finished_load_leaves_no_checkpoint_and_opens_at_once(tmp_path, foon111_dir):
    folder = tmp_path / "kb"
    with open_kb(folder) as kb:
        load(kb, [foon111_dir], show_progress=False)
    assert not [path.name for path in folder.iterdir() if path.name.startswith(".foonql")]
    assert not [path.name for path in folder.glob("*.log") if path.stat().st_size > 1 << 16]
    with open_kb(folder, create=False) as kb:
        assert kb.unit_count() == 2212
