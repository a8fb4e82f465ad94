"""Concurrent loads into one remote endpoint, and loads killed while they run.

Against a real ``oxigraph serve`` on 127.0.0.1 (started here), four ``foonql
load`` processes at once: FOON-111, each half of its files, and recipes/.

1. The state after the four concurrent loads against the state after the
   same loads one after the other, in that order and in the reverse order:
   the sets of triples (every term with its type and datatype) must be equal.
2. ``--rounds N`` (default 5): the four loads at once, every one still
   running SIGKILLed at a random moment; then the state must be made of
   whole entities (:func:`partial_entities`: no triple no load writes, no
   unit reading, node, label or source with only part of what the loads
   write for it), and the four loads again must give the sequential state
   exactly. The sequential state is also the union of what each load leaves
   alone.

Prints the figures: SIGKILLs, partial or duplicated states (goal 0), and the
seconds a round took (median, lowest-highest). Run
``python benchmarks/bench_remote_concurrency.py [--rounds 5]``.
"""

from __future__ import annotations

import argparse
import random
import statistics
import subprocess
import sys
import tempfile
import time
from collections import defaultdict
from collections.abc import Iterable, Sequence
from pathlib import Path

if __package__ in (None, ""):
    sys.path.insert(0, str(Path(__file__).resolve().parents[1]))

from benchmarks._shared import FOON111  # noqa: E402
from foonql.kb import recipes_dir  # noqa: E402
from foonql.rdf import open_kb  # noqa: E402
from foonql.rdf.namespace import FOON, FOONID, PROV  # noqa: E402

__all__ = ["the_four_loads", "start_loads", "finish", "clear", "triples", "partial_entities", "main"]

Triple = tuple[tuple, tuple, tuple]


def the_four_loads() -> list[list[Path]]:
    """FOON-111, the first and the second half of its files, recipes/."""
    files = sorted(FOON111.glob("*.txt"))
    half = len(files) // 2
    return [[FOON111], files[:half], files[half:], [recipes_dir()]]


def start_loads(url: str, loads: Iterable[Sequence[Path]]) -> list[subprocess.Popen]:
    """One ``foonql load PATHS --kb URL`` process per load, all started at once."""
    return [subprocess.Popen([sys.executable, "-m", "foonql", "load", *map(str, paths), "--kb", url],
                             stdout=subprocess.DEVNULL, stderr=subprocess.PIPE) for paths in loads]


def finish(processes: Iterable[subprocess.Popen]) -> None:
    """Wait for ``processes``; raise if one failed (other than by a SIGKILL)."""
    for process in processes:
        error = process.communicate()[1]
        if process.returncode not in (0, -9):
            raise RuntimeError(f"a load failed ({process.returncode}): {error.decode()}")


def triples(url: str) -> set[Triple]:
    """Every triple of the endpoint's knowledge base, each term as (type, value, datatype)."""
    results = open_kb(url).endpoint.select("SELECT ?s ?p ?o WHERE { ?s ?p ?o }")
    return {tuple((term["type"], term["value"], term.get("datatype")) for term in (row["s"], row["p"], row["o"]))
            for row in results["results"]["bindings"]}


_UNIT, _NODE = f"{FOONID}unit/", f"{FOONID}node/"
_LABEL_ID = str(FOON.labelId)
_READING_LINKS = {str(FOON.motion), str(FOON.hasInput), str(FOON.hasOutput), str(PROV.wasDerivedFrom)}


def _entity(triple: Triple) -> tuple:
    """The entity a triple belongs to: a unit's reading in one source, a unit, a node, a label's number,
    or its subject."""
    subject, predicate, value = (term[1] for term in triple)
    if subject.startswith(_UNIT):
        parts = subject[len(_UNIT):].split("/")
        if len(parts) > 1:
            return "reading", parts[0], parts[-1]
        if predicate in _READING_LINKS:
            return "reading", parts[0], value.rsplit("/", 1)[-1]
        return "unit", parts[0]
    if subject.startswith(_NODE):
        return "node", subject[len(_NODE):].split("/")[0]
    if predicate == _LABEL_ID:  # each number a file gives a label is a fact of its own
        return "number", subject, value
    return "subject", subject


def partial_entities(state: set[Triple], parts: Sequence[set[Triple]]) -> tuple[int, int]:
    """(triples of ``state`` no load writes, entities of ``state`` that are not whole writes of loads).

    ``parts`` are the states each load leaves alone in an empty store. An
    entity of ``state`` (a unit's reading in one source, a node, a label, a
    source) is whole when its triples are exactly those some of the loads
    write for it (a node or label gets positions or numbers from each load
    that has it).
    """
    entities: list[dict[tuple, set[Triple]]] = []
    for part in parts:
        grouped: dict[tuple, set[Triple]] = defaultdict(set)
        for triple in part:
            grouped[_entity(triple)].add(triple)
        entities.append(grouped)
    present: dict[tuple, set[Triple]] = defaultdict(set)
    for triple in state:
        present[_entity(triple)].add(triple)
    partial = 0
    for key, triples_of_key in present.items():
        covered = set().union(*(grouped[key] for grouped in entities if grouped.get(key, triples_of_key) <= triples_of_key))
        partial += covered != triples_of_key
    return len(state - set().union(*parts)), partial


def clear(url: str) -> None:
    """Empty the endpoint's knowledge base."""
    open_kb(url, timeout=600).clear()  # deleting 140,000 triples takes Oxigraph over 30 s on a busy machine


def _sequential(url: str, loads: Sequence[Sequence[Path]]) -> set[Triple]:
    clear(url)
    for paths in loads:
        finish(start_loads(url, [paths]))
    return triples(url)


def main(argv: list[str] | None = None) -> int:
    parser = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    parser.add_argument("--rounds", type=int, default=5)
    parser.add_argument("--seed", type=int, default=15)
    args = parser.parse_args(argv)
    from tests.servers import oxigraph_server

    loads = the_four_loads()
    rng = random.Random(args.seed)
    with tempfile.TemporaryDirectory() as folder, oxigraph_server(Path(folder)) as url:
        whole = _sequential(url, loads)
        reverse = _sequential(url, loads[::-1])
        parts = [_sequential(url, [paths]) for paths in loads]
        clear(url)
        start = time.perf_counter()
        finish(start_loads(url, loads))
        took = time.perf_counter() - start
        concurrent = triples(url)
        print(f"4 concurrent loads: {len(concurrent):,} triples in {took:.1f} s; sequential {len(whole):,}, "
              f"reversed {len(reverse):,}; concurrent == sequential: {concurrent == whole}, "
              f"sequential == reversed: {whole == reverse}, sequential == union of each alone: "
              f"{whole == set().union(*parts)}")
        bad, kills, seconds = 0, 0, []
        for _ in range(args.rounds):
            clear(url)
            start = time.perf_counter()
            processes = start_loads(url, loads)
            time.sleep(rng.uniform(0.3 * took, 0.8 * took))  # while they send their requests
            running = [process for process in processes if process.poll() is None]
            for process in running:
                process.kill()
            finish(processes)
            state = triples(url)
            extra, partial = partial_entities(state, parts)
            finish(start_loads(url, loads))
            completed = triples(url) == whole
            seconds.append(time.perf_counter() - start)
            kills += len(running)
            bad += bool(extra or partial or not completed)
            print(f"  {len(running)} loads killed: {len(state):,} triples, {extra} foreign, {partial} partial "
                  f"entities, the loads again give the sequential state: {completed}")
        if seconds:
            print(f"{kills} SIGKILLs in {args.rounds} rounds: {bad} partial or duplicated states; "
                  f"{statistics.median(seconds):.1f} s a round ({min(seconds):.1f}-{max(seconds):.1f})")
    return 0 if whole == reverse == concurrent and not bad else 1


if __name__ == "__main__":
    raise SystemExit(main())
