"""Speed of the FOON readers: parse all 111 files of FOON-111 (text and JSON).

Run from the repository root: ``python3 benchmarks/bench_parse.py [--runs N]``.
FOON-111 is the packaged dataset. Prints the median of several runs (files are
read from disk in every run), units per second, and the target of issue 2.
"""

from __future__ import annotations

import argparse
import statistics
import sys
import time
from pathlib import Path

ROOT = Path(__file__).resolve().parents[1]
sys.path.insert(0, str(ROOT))

from foonql.formats import generate_foon_json, parse_foon_json, read_foon  # noqa: E402
from foonql.kb import dataset_dir  # noqa: E402

TARGET_SECONDS = 0.3


def timed(function, runs: int) -> tuple[float, float, object]:
    """The median wall-clock and CPU seconds of ``runs`` calls of ``function``, and its last result.

    CPU time shows how much of the wall-clock time other work on the machine took.
    """
    walls, cpus, result = [], [], None
    for _ in range(runs):
        wall, cpu = time.perf_counter(), time.process_time()
        result = function()
        walls.append(time.perf_counter() - wall)
        cpus.append(time.process_time() - cpu)
    return statistics.median(walls), statistics.median(cpus), result


def main() -> None:
    parser = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    parser.add_argument("--runs", type=int, default=15, help="runs to take the median of (default 15)")
    runs = parser.parse_args().runs
    files = sorted(dataset_dir("foon-111").glob("*.txt"))
    if len(files) != 111:
        sys.exit(f"expected the 111 FOON-111 files in {dataset_dir('foon-111')}, found {len(files)}")

    seconds, cpu, subgraphs = timed(lambda: [read_foon(path) for path in files], runs)
    units = sum(len(subgraph.units) for subgraph in subgraphs)
    lines = sum(path.read_text(encoding="utf-8").count("\n") for path in files)
    verdict = "meets" if seconds <= TARGET_SECONDS else "MISSES"
    print(f"read_foon, FOON-111 text ({len(files)} files, {lines} lines, {units} units), median of {runs}: "
          f"{seconds:.3f} s (CPU {cpu:.3f} s), {units / seconds:,.0f} units/s "
          f"({verdict} the target <= {TARGET_SECONDS} s)")

    documents = [generate_foon_json(subgraph) for subgraph in subgraphs]
    seconds, cpu, _ = timed(lambda: [parse_foon_json(doc) for doc in documents], runs)
    print(f"parse_foon_json, the same units as JSON text (from memory), median of {runs}: "
          f"{seconds:.3f} s (CPU {cpu:.3f} s), {units / seconds:,.0f} units/s")


if __name__ == "__main__":
    main()
