"""Loads and reads at scale, each figure a ratio to its baseline measured in the same round.

1. FOON-111 (default), ``--repeat`` rounds, each figure paired in its round:

   - ``load`` (parse + merge) into memory vs Oxigraph ``bulk_load`` of the
     same triples (the limit), and the merge alone (load minus parse);
   - the load into a disk store vs into memory, and vs ``bulk_load`` into one;
   - the first open of the store after the load vs the open of the same store
     compacted again (``optimize()``);
   - ``stats`` and ``validate`` on the disk store vs the load into it;
   - reading the network back (one pass over the triples) vs the seven SELECTs.

   Printed as median ratio with the lowest and highest round.

2. ``--units N``: one row of the growth table for a generated network of N
   units (``generate_network.py``, fitted to FOON-111), written as FOON files
   of 1,000 units, then each step in a child process (its peak RSS from
   ``wait4``; one whose memory passes 3.5 GB is stopped and said so):
   ``foonql load FILES --kb DIR``, the store's size, the first open,
   ``foonql stats``; MAKE on the stored index (:mod:`foonql.rdf.network_index`:
   built, then reopened in a new process; the retriever's preparation; p50 and
   p99 of ``optimal`` over 200 goals); centrality at levels 1 and 3 (degree);
   the Python model read back (``kb.network()``). ``--load-only`` stops after
   the first open.

Run ``python benchmarks/bench_scale.py [--repeat 5]`` or ``... --units 100000``.
"""

from __future__ import annotations

import argparse
import gzip
import json
import os
import random
import resource
import shutil
import statistics
import subprocess
import sys
import tempfile
import threading
import time
from pathlib import Path

sys.path.insert(0, str(Path(__file__).resolve().parents[1]))
sys.path.insert(0, str(Path(__file__).resolve().parent))

import pyoxigraph as ox  # noqa: E402

from benchmarks._shared import FOON111  # noqa: E402
from foonql.data import DATASETS, data_path  # noqa: E402
from foonql.kb import load, read_subgraphs, stats  # noqa: E402
from foonql.formats import iter_foon_files  # noqa: E402
from foonql.rdf import open_kb  # noqa: E402
from foonql.rdf.convert import network_from_rows  # noqa: E402
from foonql.rdf.validate import validate_kb  # noqa: E402

__all__ = ["main"]

_READS = ("units", "occurrences", "nodes", "states", "ingredients", "sources", "labels")


def _seconds(function) -> float:
    start = time.perf_counter()
    function()
    return time.perf_counter() - start


def _round(scratch: Path, triples: bytes, number: int) -> dict[str, float]:
    """One round of every FOON-111 figure, baselines beside them."""
    files = list(iter_foon_files([FOON111]))
    times = {"parse": _seconds(lambda: read_subgraphs(files, show_progress=False))}
    times["bulk_load"] = _seconds(lambda: ox.Store().bulk_load(triples, format=ox.RdfFormat.N_TRIPLES))
    times["bulk_load disk"] = _seconds(lambda: ox.Store(str(scratch / f"bulk{number}")).bulk_load(
        triples, format=ox.RdfFormat.N_TRIPLES))
    memory = open_kb()
    times["load memory"] = _seconds(lambda: load(memory, [FOON111], show_progress=False))
    folder = scratch / f"kb{number}"
    with open_kb(folder) as kb:
        times["load disk"] = _seconds(lambda: load(kb, [FOON111], show_progress=False))
    start = time.perf_counter()
    with open_kb(folder, create=False) as kb:
        kb.unit_count()
        times["first open"] = time.perf_counter() - start
    with open_kb(folder, create=False, shared=False) as kb:  # compacting needs the writable store
        kb.store.optimize()
    start = time.perf_counter()
    with open_kb(folder, create=False) as kb:
        kb.unit_count()
        times["compacted open"] = time.perf_counter() - start
    with open_kb(folder, create=False) as kb:
        times["stats disk"] = _seconds(lambda: stats(kb))
    with open_kb(folder, create=False) as kb:
        times["validate disk"] = _seconds(lambda: validate_kb(kb))
    memory.changed()
    times["read back"] = _seconds(memory.network)
    times["seven SELECTs"] = _seconds(lambda: network_from_rows(**{
        name: memory.named_select(f"read_{name}") for name in _READS}))
    return times


_FIGURES = (
    ("load (parse + merge) / bulk_load of its triples", lambda t: t["load memory"] / t["bulk_load"]),
    ("merge alone (load - parse) / bulk_load", lambda t: (t["load memory"] - t["parse"]) / t["bulk_load"]),
    ("load into a disk store / into memory", lambda t: t["load disk"] / t["load memory"]),
    ("load into a disk store / bulk_load into one", lambda t: t["load disk"] / t["bulk_load disk"]),
    ("first open after the load / compacted open", lambda t: t["first open"] / t["compacted open"]),
    ("stats on the disk store / the load into it", lambda t: t["stats disk"] / t["load disk"]),
    ("validate on the disk store / the load into it", lambda t: t["validate disk"] / t["load disk"]),
    ("network read back in one pass / seven SELECTs", lambda t: t["read back"] / t["seven SELECTs"]),
)


def bench_foon111(repeat: int) -> None:
    triples = gzip.decompress(data_path(DATASETS, "foon-111.nt.gz").read_bytes())
    scratch = Path(tempfile.mkdtemp(prefix="foonql-scale-"))
    try:
        rounds = [_round(scratch, triples, number) for number in range(repeat)]
    finally:
        shutil.rmtree(scratch, ignore_errors=True)
    count = triples.count(b"\n")
    print(f"FOON-111, {repeat} rounds, {count:,} triples; median seconds:")
    for name in rounds[0]:
        print(f"  {name:16} {statistics.median(r[name] for r in rounds):7.3f}")
    print("ratios: median (lowest-highest round)")
    for label, ratio in _FIGURES:
        values = [ratio(r) for r in rounds]
        print(f"  {label:50} {statistics.median(values):6.2f}x ({min(values):.2f}-{max(values):.2f})")


_LIMIT_GB = 3.5
"""A child process whose resident memory passes this is stopped, and its row says so."""


_LIMIT_SECONDS = 900
"""A child step (but the load) still running after this is stopped too."""


def _watched(argv: list[str], limit_gb: float = _LIMIT_GB,
             limit_seconds: float = _LIMIT_SECONDS) -> tuple[float, float, str | None]:
    """Run ``argv`` as a child: (wall seconds, its peak RSS in GB, its last stdout line or None when stopped).

    The child's resident memory is read every 0.2 s; past ``limit_gb``, or
    after ``limit_seconds``, it is killed (the machine is shared: no run may
    take more than it says).
    """
    start = time.perf_counter()
    child = subprocess.Popen(argv, stdout=subprocess.PIPE, text=True)
    over = threading.Event()

    def watch() -> None:
        status = Path(f"/proc/{child.pid}/status")
        while child.poll() is None:
            try:
                rss = next(int(line.split()[1]) for line in status.read_text().splitlines()
                           if line.startswith("VmRSS:"))
            except (OSError, StopIteration):
                return
            if rss > limit_gb * 2 ** 20 or time.perf_counter() - start > limit_seconds:
                over.set()
                child.kill()
                return
            time.sleep(0.2)

    watcher = threading.Thread(target=watch, daemon=True)
    watcher.start()
    out = child.stdout.read()
    _, status, usage = os.wait4(child.pid, 0)
    child.returncode = os.waitstatus_to_exitcode(status)
    watcher.join()
    wall, peak = time.perf_counter() - start, usage.ru_maxrss / 2 ** 20
    if over.is_set():
        return wall, peak, None
    if child.returncode:
        raise SystemExit(f"{' '.join(argv[:4])} failed with exit code {child.returncode}")
    lines = out.strip().splitlines()
    return wall, peak, lines[-1] if lines else ""


def _python(code: str, *args: str) -> list[str]:
    return [sys.executable, "-c", code, *args]


_READ_BACK = """
import sys, time
from foonql.rdf import open_kb
kb = open_kb(sys.argv[1], create=False)
start = time.perf_counter(); network = kb.network()
print(time.perf_counter() - start, len(network))
"""

_MAKE = """
import json, random, sys, time, pickle
from foonql.rdf import open_kb
from foonql.algorithms import RetrievalIndex, TaskTreeRetriever
from foonql.errors import NoTaskTreeError
figures = {}
start = time.perf_counter()
kb = open_kb(sys.argv[1], create=False)
stored = kb.stored_index()
figures[sys.argv[3]] = time.perf_counter() - start
index = RetrievalIndex(3, stored.units, stored.nodes, stored.ids, stored.inputs, stored.products,
                       stored.producers, stored.consumers)
start = time.perf_counter()
retriever = TaskTreeRetriever(index, frozenset(stored.nodes[item] for item in stored.raw_ids()))
retriever.derivations, retriever.reachability, retriever.needed
figures["prepare"] = time.perf_counter() - start
with open(sys.argv[2], "rb") as file:
    goals = pickle.load(file)
walls, cpus, unreachable = [], [], 0
budget = time.perf_counter() + float(sys.argv[4])
for goal in goals:
    if time.perf_counter() > budget:
        break
    start, cpu = time.perf_counter(), time.process_time()
    try:
        retriever.retrieve(goal, "optimal")
    except NoTaskTreeError:
        unreachable += 1
    walls.append((time.perf_counter() - start) * 1000)
    cpus.append((time.process_time() - cpu) * 1000)
walls.sort()
cpus.sort()
at = lambda values, q: values[min(len(values) - 1, int(q * len(values)))]
figures.update(p50=at(walls, 0.5), p99=at(walls, 0.99), max=walls[-1], cpu50=at(cpus, 0.5), cpu99=at(cpus, 0.99),
               goals=len(walls), unreachable=unreachable)
print(json.dumps(figures))
"""

_FOONQL_MAKE = """
import json, sys, time, pickle
import foonql
from foonql.rdf import open_kb
from foonql.errors import FoonqlError
from foonql.query.render import render_object
kb = open_kb(sys.argv[1], create=False)
session = foonql.Session(kb)
with open(sys.argv[2], "rb") as file:
    goals = pickle.load(file)
walls, cpus, found = [], [], 0
budget = time.perf_counter() + float(sys.argv[3])
for goal in goals:
    if time.perf_counter() > budget:
        break
    wall, cpu = time.perf_counter(), time.process_time()
    try:
        found += session.run(f"MAKE {render_object(goal)} GIVEN kitchen ;")[0].to_text().split(": ", 1)[-1] \
            .startswith("found")
    except FoonqlError:
        pass
    walls.append((time.perf_counter() - wall) * 1000)
    cpus.append((time.process_time() - cpu) * 1000)
first, first_cpu, goals = walls[0], cpus[0], len(walls)
walls, cpus = sorted(walls[1:]), sorted(cpus[1:])
at = lambda values, q: values[min(len(values) - 1, int(q * len(values)))] if values else float("nan")
print(json.dumps(dict(first=first, first_cpu=first_cpu, p50=at(walls, 0.5), p99=at(walls, 0.99), cpu50=at(cpus, 0.5),
                      cpu99=at(cpus, 0.99), goals=goals, found=found, stored=session.runtime.views.stored(),
                      model_read=kb._network is not None)))
"""

_CENTRALITY = """
import sys, time
from foonql.rdf import open_kb
from foonql.analysis import centrality
kb = open_kb(sys.argv[1], create=False)
start = time.perf_counter(); centrality(kb, "degree", int(sys.argv[2])); print(time.perf_counter() - start)
"""


def _or_stopped(line: str | None, figure) -> str:
    return f"stopped (over {_LIMIT_GB} GB or {_LIMIT_SECONDS} s)" if line is None else figure(line)


_FILE_UNITS = 1000
"""Units per generated file."""

_MAKE_BUDGET = 180
"""Seconds of MAKE per run: the goals timed are those started within it (the count is printed)."""


def bench_units(units: int, seed: int, load_only: bool = False) -> None:
    import pickle

    from generate_network import generate_network

    from foonql.formats import write_foon
    from foonql.model import FoonNetwork

    scratch = Path(tempfile.mkdtemp(prefix="foonql-scale-"))
    try:
        started = time.perf_counter()
        network, goals = generate_network(units, seed)
        source = scratch / "generated"
        source.mkdir()
        for start in range(0, len(network), _FILE_UNITS):  # a folder of files, as FOON-111 is
            write_foon(FoonNetwork(network[start:start + _FILE_UNITS]), source / f"{start // _FILE_UNITS:05}.txt")
        del network
        goal_file = scratch / "goals.pickle"
        goal_file.write_bytes(pickle.dumps(random.Random(seed).sample(goals, min(200, len(goals)))))
        del goals
        print(f"{units:,} units generated and written in {time.perf_counter() - started:.0f} s", flush=True)
        folder = scratch / "kb"
        cpu = resource.getrusage(resource.RUSAGE_CHILDREN)
        load_wall, load_rss, _ = _watched([sys.executable, "-m", "foonql", "load", str(source), "--kb", str(folder)],
                                          limit_gb=8, limit_seconds=4 * 3600)
        after = resource.getrusage(resource.RUSAGE_CHILDREN)
        load_cpu = after.ru_utime + after.ru_stime - cpu.ru_utime - cpu.ru_stime
        size = sum(path.stat().st_size for path in folder.rglob("*") if path.is_file()) / 2 ** 20
        start = time.perf_counter()
        with open_kb(folder, create=False) as kb:
            kb.unit_count()
            first_open = time.perf_counter() - start
        print(f"  load --kb {load_wall:.1f} s wall, {load_cpu:.1f} s CPU, peak RSS {load_rss:.2f} GB;"
              f" store {size:,.0f} MB; first open {first_open:.2f} s", flush=True)
        if load_only:
            return
        stats_wall, stats_rss, _ = _watched([sys.executable, "-m", "foonql", "stats", "--kb", str(folder)])
        print(f"  stats {stats_wall:.1f} s (a child process, with its open), peak RSS {stats_rss:.2f} GB", flush=True)
        for label, name in (("index build", "build"), ("index reopened", "reopen")):
            wall, rss, line = _watched(_python(_MAKE, str(folder), str(goal_file), name, str(_MAKE_BUDGET)))
            if line is None:
                print(f"  MAKE ({label}): {_or_stopped(None, str)} after {wall:.0f} s", flush=True)
                continue
            f = json.loads(line)
            print(f"  MAKE: {label} {f[name]:.2f} s, retriever prepared {f['prepare']:.1f} s; optimal p50"
                  f" {f['p50']:.2f} ms p99 {f['p99']:.1f} ms max {f['max']:.0f} ms wall, p50 {f['cpu50']:.2f} ms"
                  f" p99 {f['cpu99']:.1f} ms CPU, over {f['goals']} goals"
                  f" ({f['unreachable']} unreachable); peak RSS {rss:.2f} GB", flush=True)
        wall, rss, line = _watched(_python(_FOONQL_MAKE, str(folder), str(goal_file), str(_MAKE_BUDGET)))
        if line is None:
            print(f"  FoonQL MAKE: {_or_stopped(None, str)} after {wall:.0f} s", flush=True)
        else:
            f = json.loads(line)
            print(f"  FoonQL MAKE (a session, {'the stored index' if f['stored'] else 'the Python model'};"
                  f" model read: {f['model_read']}): first {f['first'] / 1000:.1f} s wall"
                  f" ({f['first_cpu'] / 1000:.1f} s CPU) with its set-up, then p50"
                  f" {f['p50']:.0f} ms p99 {f['p99']:.0f} ms wall, p50 {f['cpu50']:.0f} ms p99 {f['cpu99']:.0f} ms CPU"
                  f" over {f['goals']} goals ({f['found']} found); peak RSS {rss:.2f} GB", flush=True)
        for level in (1, 3):
            wall, rss, line = _watched(_python(_CENTRALITY, str(folder), str(level)))
            print(f"  centrality L{level} (degree): "
                  f"{_or_stopped(line, lambda text: f'{float(text):.1f} s')}, peak RSS {rss:.2f} GB", flush=True)
        wall, rss, line = _watched(_python(_READ_BACK, str(folder)))
        print(f"  the Python model read back: {_or_stopped(line, lambda text: f'{float(text.split()[0]):.1f} s')},"
              f" peak RSS {rss:.2f} GB", flush=True)
    finally:
        shutil.rmtree(scratch, ignore_errors=True)


def main(argv: list[str] | None = None) -> None:
    parser = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    parser.add_argument("--repeat", type=int, default=5)
    parser.add_argument("--units", type=int)
    parser.add_argument("--seed", type=int, default=0)
    parser.add_argument("--load-only", action="store_true", help="with --units: stop after load and stats")
    args = parser.parse_args(argv)
    if args.units:
        bench_units(args.units, args.seed, args.load_only)
    else:
        bench_foon111(args.repeat)


if __name__ == "__main__":
    os.environ.setdefault("FOONQL_TIMEOUT", "600")
    main()
