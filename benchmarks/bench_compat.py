"""Speed of the formats shared with the reference tools, each as a ratio to a baseline of the same run.

Run from the repository root: ``python3 benchmarks/bench_compat.py [--runs N]``.

1. The merged FOON-111 written and read back as FOON text (the baseline), as
   foonql's JSON and as the reference tools' JSON (``foon-json``).
2. PDDL for the goals of the first 12 FOON-111 files their own kitchen can make:
   writing the domain and problem, and pyperplan's optimal search (A* with LM-cut),
   against foonql's own optimal retrieval of the same goal (the baseline).

Prints medians with the spread (slowest and fastest run), never a best run.
"""

from __future__ import annotations

import argparse
import logging
import statistics
import sys
import tempfile
import time
from pathlib import Path

sys.path.insert(0, str(Path(__file__).resolve().parents[1]))

from benchmarks._shared import FOON111  # noqa: E402
from foonql import kb as knowledge  # noqa: E402
from foonql.algorithms import TaskTreeRetriever, build_index, default_kitchen  # noqa: E402
from foonql.errors import NoTaskTreeError  # noqa: E402
from foonql.formats import (  # noqa: E402
    read_fga_json,
    read_foon,
    read_foon_json,
    write_fga_json,
    write_foon,
    write_foon_json,
)
from foonql.formats.pddl import pddl_for_goal, write_pddl  # noqa: E402


def times_of(function, runs: int) -> list[float]:
    measured = []
    for _ in range(runs):
        start = time.perf_counter()
        function()
        measured.append(time.perf_counter() - start)
    return measured


def describe(name: str, measured: list[float], baseline: list[float] | None = None) -> str:
    median = statistics.median(measured)
    text = f"{name:38} median {median * 1000:9.1f} ms (runs {min(measured) * 1000:.1f}-{max(measured) * 1000:.1f})"
    if baseline is not None:
        text += f", {median / statistics.median(baseline):.2f}x the baseline"
    return text


def bench_formats(runs: int, folder: Path) -> None:
    kb = knowledge.open_kb()
    knowledge.load(kb, [FOON111], show_progress=False)
    network = kb.network()
    print(f"merged FOON-111: {len(network)} units")
    baseline = None
    for name, write, read, suffix in (("FOON text (baseline)", write_foon, read_foon, ".txt"),
                                      ("foonql JSON", write_foon_json, read_foon_json, ".json"),
                                      ("reference JSON (foon-json)", write_fga_json, read_fga_json, ".json")):
        path = folder / f"universal{suffix}"
        written = times_of(lambda write=write, path=path: write(network, path), runs)
        read_back = times_of(lambda read=read, path=path: read(path), runs)
        both = [w + r for w, r in zip(written, read_back)]
        baseline = baseline or both
        print(describe(f"{name}: write + read", both, baseline), f"({path.stat().st_size / 1e6:.1f} MB)")


def bench_pddl(runs: int, folder: Path) -> None:
    planner = __import__("pyperplan.planner", fromlist=["search_plan"])
    logging.disable(logging.INFO)
    cases = []
    for path in sorted(FOON111.glob("*.txt")):
        units = read_foon(path).units
        index = build_index(units)
        kitchen = default_kitchen(index)
        retriever = TaskTreeRetriever(index, kitchen)
        for goal in dict.fromkeys(ref.node for unit in units for ref in unit.outputs if ref.goal):
            try:
                retriever.retrieve(goal, "optimal")
            except NoTaskTreeError:
                continue
            cases.append((index, kitchen, goal))
        if len(cases) >= 12:
            break

    def retrieve_all():
        for index, kitchen, goal in cases:
            TaskTreeRetriever(index, kitchen).retrieve(goal, "optimal")

    def write_all():
        for number, (index, kitchen, goal) in enumerate(cases):
            write_pddl(pddl_for_goal(index, goal, kitchen), folder / f"g{number}.pddl")

    def plan_all():
        for number in range(len(cases)):
            planner.search_plan(str(folder / f"g{number}_domain.pddl"), str(folder / f"g{number}_problem.pddl"),
                                planner.SEARCHES["astar"], planner.HEURISTICS["lmcut"])

    baseline = times_of(retrieve_all, runs)
    print(f"{len(cases)} FOON-111 goals, each with its file's units and kitchen:")
    print(describe("foonql USING optimal (baseline)", baseline))
    print(describe("PDDL: build and write domain + problem", times_of(write_all, runs), baseline))
    print(describe("pyperplan A* + LM-cut", times_of(plan_all, runs), baseline))


def main() -> None:
    parser = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    parser.add_argument("--runs", type=int, default=5, help="runs of each measurement (default 5)")
    runs = parser.parse_args().runs
    with tempfile.TemporaryDirectory() as scratch:
        bench_formats(runs, Path(scratch))
        try:
            bench_pddl(runs, Path(scratch))
        except ImportError:
            print("pyperplan is not installed (the test extra): PDDL planning not measured")


if __name__ == "__main__":
    main()
