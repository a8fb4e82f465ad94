"""Loads and reads at scale, each figure a ratio to its baseline measured in the same round.

1. FOON-111 (default), ``--repeat`` rounds, each figure paired in its round:

   - ``load`` (parse + merge) into memory vs Oxigraph ``bulk_load`` of the
     same triples (the limit), and the merge alone (load minus parse);
   - the load into a disk store vs into memory, and vs ``bulk_load`` into one;
   - the first open of the store after the load vs the open of the same store
     compacted again (``optimize()``);
   - ``stats`` and ``validate`` on the disk store vs the load into it;
   - reading the network back (one pass over the triples) vs the six SELECTs.

   Printed as median ratio with the lowest and highest round.

2. ``--units N``: one row of the growth table for a generated network of N
   units (``generate_network.py``), written as FOON files of 1,000 units, then in child
   processes (their peak RSS from ``getrusage``): ``foonql load FILE --kb
   DIR``, the store's size, the first open, ``foonql stats``; MAKE (index
   build, p50/p99 of ``optimal`` over up to 200 goals) and centrality
   (level 1 and 3 degree) in this process (``--load-only`` stops after the
   first open).

Run ``python benchmarks/bench_scale.py [--repeat 5]`` or ``... --units 100000``.
"""

from __future__ import annotations

import argparse
import gzip
import os
import random
import resource
import shutil
import statistics
import subprocess
import sys
import tempfile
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

_READS = ("units", "occurrences", "nodes", "states", "ingredients", "sources")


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
    times["six SELECTs"] = _seconds(lambda: network_from_rows(**{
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
    ("network read back in one pass / six SELECTs", lambda t: t["read back"] / t["six SELECTs"]),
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


def _child(command: list[str]) -> tuple[float, float]:
    """Run a foonql command in a child process: its wall seconds and the peak RSS of the children so far (GB)."""
    start = time.perf_counter()
    subprocess.run([sys.executable, "-m", "foonql", *command], check=True, stdout=subprocess.DEVNULL)
    return time.perf_counter() - start, resource.getrusage(resource.RUSAGE_CHILDREN).ru_maxrss / 2 ** 20


_FILE_UNITS = 1000
"""Units per generated file."""


def bench_units(units: int, seed: int, load_only: bool = False) -> None:
    from generate_network import generate_network

    from foonql.algorithms import TaskTreeRetriever, build_index
    from foonql.analysis import centrality
    from foonql.formats import write_foon
    from foonql.model import FoonNetwork

    scratch = Path(tempfile.mkdtemp(prefix="foonql-scale-"))
    try:
        network, goals = generate_network(units, seed)
        source = scratch / "generated"
        source.mkdir()
        for start in range(0, len(network), _FILE_UNITS):  # a folder of files, as FOON-111 is
            write_foon(FoonNetwork(network[start:start + _FILE_UNITS]), source / f"{start // _FILE_UNITS:05}.txt")
        del network
        folder = scratch / "kb"
        cpu = resource.getrusage(resource.RUSAGE_CHILDREN)
        load_wall, load_rss = _child(["load", str(source), "--kb", str(folder)])
        after = resource.getrusage(resource.RUSAGE_CHILDREN)
        load_cpu = after.ru_utime + after.ru_stime - cpu.ru_utime - cpu.ru_stime
        size = sum(path.stat().st_size for path in folder.rglob("*") if path.is_file()) / 2 ** 20
        start = time.perf_counter()
        with open_kb(folder, create=False) as kb:
            kb.unit_count()
            first_open = time.perf_counter() - start
        print(f"{units:,} units: load --kb {load_wall:.1f} s wall, {load_cpu:.1f} s CPU, peak RSS {load_rss:.2f} GB;"
              f" store {size:,.0f} MB; first open {first_open:.2f} s", flush=True)
        if load_only:
            return
        stats_wall, _ = _child(["stats", "--kb", str(folder)])
        with open_kb(folder, create=False) as kb:
            start = time.perf_counter()
            stored = kb.network()
            read_back = time.perf_counter() - start
            start = time.perf_counter()
            index = build_index(stored)
            build = time.perf_counter() - start
            retriever = TaskTreeRetriever(index)
            retriever.derivations, retriever.reachability
            sample = random.Random(seed).sample(goals, min(200, len(goals)))
            walls = []
            for goal in sample:
                start = time.perf_counter()
                try:
                    retriever.retrieve(goal, "optimal")
                except Exception:  # noqa: BLE001 - an unreachable goal is timed too
                    pass
                walls.append((time.perf_counter() - start) * 1000)
            walls.sort()
            central = {}
            for level in (1, 3):
                start = time.perf_counter()
                centrality(kb, "degree", level)
                central[level] = time.perf_counter() - start
        print(f"  stats {stats_wall:.1f} s (a child process, with its open); read back {read_back:.1f} s; MAKE index {build:.1f} s, optimal p50"
              f" {walls[len(walls) // 2]:.2f} ms p99 {walls[min(len(walls) - 1, int(0.99 * len(walls)))]:.2f} ms"
              f" max {walls[-1]:.1f} ms over {len(walls)} goals; centrality L1 {central[1]:.1f} s L3 {central[3]:.1f} s;"
              f" peak RSS of this process {resource.getrusage(resource.RUSAGE_SELF).ru_maxrss / 2 ** 20:.2f} GB")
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
