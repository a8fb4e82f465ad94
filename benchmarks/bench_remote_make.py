"""MAKE against a SPARQL server holding a generated network: what the client fetches and holds.

A network of ``--units`` units (``generate_network.py``, fitted to FOON-111) is
written as FOON files, loaded into a disk store (``foonql load --kb DIR``, a
child process) and served by ``oxigraph serve`` on 127.0.0.1. Then, each in a
child process whose peak RSS it reports:

- the client: ``MAKE <goal> GIVEN kitchen ;`` for ``--goals`` final products
  against the endpoint (backward cones, :mod:`foonql.rdf.cone`): per goal the
  wall time, the SPARQL requests and result rows it took, the cone's units;
- ``--compare``: the same MAKEs on the disk store itself (the whole network
  read into the process), whose answers must be the client's.

Printed: the store's units and triples, the client's peak RSS, rows fetched
(median and highest per goal) against the store's triples, cone units
against the store's, MAKE wall times (median, lowest-highest).
Run ``python benchmarks/bench_remote_make.py --units 100000 [--compare]``.
"""

from __future__ import annotations

import argparse
import json
import random
import shutil
import statistics
import subprocess
import sys
import tempfile
from pathlib import Path

if __package__ in (None, ""):
    sys.path.insert(0, str(Path(__file__).resolve().parents[1]))

from foonql.formats import write_foon  # noqa: E402
from foonql.model import FoonNetwork  # noqa: E402
from foonql.query.render import render_object  # noqa: E402
from foonql.rdf import open_kb  # noqa: E402

_FILE_UNITS = 1000

_CLIENT = """
import json, resource, sys, time
import foonql
from foonql.errors import FoonqlError
kb = foonql.open_kb(sys.argv[1], create=False)
session, answers = foonql.Session(kb), []
for goal in json.loads(sys.stdin.read()):
    start = time.perf_counter()
    try:
        text = session.run(f"MAKE {goal} GIVEN kitchen ;")[0].to_text()
    except FoonqlError as error:
        text = f"error: {error}"
    wall = time.perf_counter() - start
    cones = session.runtime.views.cones
    answers.append({"text": text, "wall": wall, "requests": sum(c.requests for c in cones),
                    "rows": sum(c.fetched for c in cones),
                    "units": len(cones[-1].network) if cones else 0})
    session = foonql.Session(kb)  # a fresh session per goal: each MAKE fetches its own cone
print(json.dumps({"answers": answers, "rss": resource.getrusage(resource.RUSAGE_SELF).ru_maxrss / 2 ** 20}))
"""


def _client(kb: str, goals: list[str]) -> dict:
    done = subprocess.run([sys.executable, "-c", _CLIENT, kb], input=json.dumps(goals), capture_output=True,
                          text=True, check=True)
    return json.loads(done.stdout)


def main(argv: list[str] | None = None) -> int:
    parser = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    parser.add_argument("--units", type=int, default=100_000)
    parser.add_argument("--goals", type=int, default=20)
    parser.add_argument("--seed", type=int, default=0)
    parser.add_argument("--compare", action="store_true", help="also MAKE on the whole network, locally")
    args = parser.parse_args(argv)
    from benchmarks.generate_network import generate_network
    from tests.servers import oxigraph_server

    scratch = Path(tempfile.mkdtemp(prefix="foonql-remote-"))
    try:
        network, goals = generate_network(args.units, args.seed)
        source = scratch / "generated"
        source.mkdir()
        for start in range(0, len(network), _FILE_UNITS):
            write_foon(FoonNetwork(network[start:start + _FILE_UNITS]), source / f"{start // _FILE_UNITS:05}.txt")
        del network
        sample = [render_object(goal) for goal in random.Random(args.seed).sample(goals, min(args.goals, len(goals)))]
        folder = scratch / "kb"
        subprocess.run([sys.executable, "-m", "foonql", "load", str(source), "--kb", str(folder)], check=True,
                       stdout=subprocess.DEVNULL)
        with oxigraph_server(folder) as url:
            kb = open_kb(url)
            units, store_triples = kb.unit_count(), kb.triple_count()
            client = _client(url, sample)
        answers = client["answers"]
        rows = [answer["rows"] for answer in answers]
        walls = [answer["wall"] for answer in answers]
        cone = [answer["units"] for answer in answers]
        print(f"{units:,} units, {store_triples:,} triples in the server; client peak RSS {client['rss']:.2f} GB "
              f"over {len(answers)} MAKEs")
        print(f"  rows fetched per MAKE: median {statistics.median(rows):,.0f}, highest {max(rows):,} "
              f"({max(rows) / store_triples:.2%} of the store's triples); cone units median "
              f"{statistics.median(cone):,.0f}, highest {max(cone):,} of {units:,}; requests median "
              f"{statistics.median(a['requests'] for a in answers):.0f}")
        print(f"  MAKE wall {statistics.median(walls):.2f} s median ({min(walls):.2f}-{max(walls):.2f}); found "
              f"{sum(' found' in a['text'] for a in answers)} of {len(answers)}")
        if args.compare:
            local = _client(str(folder), sample)
            same = sum(a["text"] == b["text"] for a, b in zip(answers, local["answers"]))
            print(f"  the same MAKEs on the whole network in the process: {same} of {len(answers)} answers equal; "
                  f"peak RSS {local['rss']:.2f} GB (client / whole {client['rss'] / local['rss']:.2f}x)")
            return 0 if same == len(answers) else 1
        return 0
    finally:
        shutil.rmtree(scratch, ignore_errors=True)


if __name__ == "__main__":
    raise SystemExit(main())
