"""SIGKILLs during writes to a disk store, and the states they leave.

Shared by the slow test (``tests/rdf/test_kill_stress.py``, a few kills) and
``benchmarks/bench_kills.py`` (20 per kind, with the figures). A pristine
store holding the embedded recipes is copied for each kill; a real
``foonql`` process then writes into the copy, a ``load`` of FOON files or a
``run --writable`` of a script that loads them and then inserts a triple, and
is killed with SIGKILL once it writes: when the load's checkpoint appears,
after a random share of the time an uninterrupted run writes for (so the kill
lands in the bulk load, its compaction, the commit or the insert after it).
The store must then open, and hold exactly the triples of one of the states
the command passes through (before it, after its load, after its insert):
anything else is a partial state.
"""

from __future__ import annotations

import os
import random
import shutil
import signal
import subprocess
import sys
import time
from collections.abc import Iterator, Sequence
from dataclasses import dataclass
from pathlib import Path

from foonql.kb import load, recipes_dir
from foonql.rdf import open_kb, rollback

MARK = '<urn:foonql:stress> <urn:foonql:mark> "written after the load"'
KINDS = ("load", "script")


def snapshot(kb) -> frozenset[tuple]:
    """Every triple of ``kb`` as plain values."""
    return frozenset(kb.select("SELECT ?s ?p ?o WHERE { ?s ?p ?o }"))


@dataclass(frozen=True)
class Outcome:
    """What one kill left: the state it matched (``None`` if none), whether a write was under way."""

    kind: str
    after: float
    """Seconds from the start of the write (the checkpoint appearing) to the kill."""
    mid_write: bool
    """A load's checkpoint was pending when the process died (it was writing)."""
    state: str | None
    """``before``, ``loaded`` or ``marked``: the state the store was found in; None for a partial one."""
    opened: bool


class KillBench:
    """A pristine store, the states a command may leave it in, and the commands to kill."""

    def __init__(self, folder: Path, files: Sequence[Path]):
        self.folder = folder
        self.files = [str(path) for path in files]
        self.pristine = folder / "pristine"
        with open_kb(self.pristine) as kb:
            load(kb, [recipes_dir()], show_progress=False)
        memory = open_kb()
        load(memory, [recipes_dir()], show_progress=False)
        states = {"before": snapshot(memory)}
        load(memory, self.files, show_progress=False)
        states["loaded"] = snapshot(memory)
        memory.update(f"INSERT DATA {{ {MARK} }}")
        states["marked"] = snapshot(memory)
        self.states = states
        self.script = folder / "write.fql"
        loads = ", ".join(f'"{path}"' for path in self.files)
        self.script.write_text(f'LOAD {loads} ;\nSPARQL """INSERT DATA {{ {MARK} }}""" ;\n', encoding="utf-8")

    def command(self, kind: str, store: Path) -> list[str]:
        foonql = [sys.executable, "-m", "foonql"]
        if kind == "load":
            return [*foonql, "load", *self.files, "--kb", str(store)]
        return [*foonql, "run", str(self.script), "--kb", str(store), "--writable", "--allow-paths"]

    def _fresh_store(self) -> Path:
        store = self.folder / "store"
        shutil.rmtree(store, ignore_errors=True)
        shutil.copytree(self.pristine, store)
        return store

    def _start(self, kind: str, store: Path) -> tuple[subprocess.Popen, float]:
        """Start ``kind`` on ``store``; return it and when it began to write (it may have ended first)."""
        child = subprocess.Popen(self.command(kind, store), stdout=subprocess.DEVNULL, stderr=subprocess.DEVNULL)
        while child.poll() is None and not rollback.pending(store):
            time.sleep(0.002)
        return child, time.perf_counter()

    def full_run(self, kind: str) -> float:
        """Seconds an uninterrupted run of ``kind`` writes for; it must end in the command's last state."""
        store = self._fresh_store()
        child, writing = self._start(kind, store)
        assert child.wait() == 0
        seconds = time.perf_counter() - writing
        assert self.check(store)[1] == ("loaded" if kind == "load" else "marked")
        return seconds

    def kill(self, kind: str, after: float) -> Outcome:
        """Start ``kind`` on a fresh copy of the store, SIGKILL it ``after`` seconds into its write, look at the store."""
        store = self._fresh_store()
        child, _ = self._start(kind, store)
        time.sleep(after)
        os.kill(child.pid, signal.SIGKILL)
        child.wait()
        mid_write = rollback.pending(store)
        opened, state = self.check(store)
        return Outcome(kind, after, mid_write, state, opened)

    def check(self, store: Path) -> tuple[bool, str | None]:
        """Whether the store opens, and which of the states it holds (None: a partial one)."""
        try:
            with open_kb(store, create=False) as kb:
                triples = snapshot(kb)
        except Exception:  # an unopenable store is what this counts
            return False, None
        return True, next((name for name, state in self.states.items() if state == triples), None)

    def run(self, kills: int, kinds: Sequence[str] = KINDS, seed: int = 15) -> Iterator[Outcome]:
        """``kills`` kills of each kind, each at a random point of the time an uninterrupted run writes for."""
        rng = random.Random(seed)
        for kind in kinds:
            duration = self.full_run(kind)
            for _ in range(kills):
                yield self.kill(kind, rng.uniform(0.0, duration))
