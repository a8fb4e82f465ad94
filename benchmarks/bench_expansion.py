"""FOON-EXP on FOON-111: expansion at thresholds 0.8 and 0.9 against the plain load, in one run.

For each threshold, a few runs of: load FOON-111 from its files into a fresh
in-memory store (the baseline), expand it, expand it again (nothing added),
read the derived units back, and read the annotated network back after the
expansion; then MAKE with and without WITH EXPANSION and ALLOW SUBSTITUTES
over FOON-111's dishes (one timed pass each). Prints medians with the spread (min-max) and the
ratio of each to the plain load measured in the same run.

Run: python3 benchmarks/bench_expansion.py [--runs N] [--part all|expansion|retrieval]
"""

from __future__ import annotations

import argparse
import statistics
import sys
import time
from pathlib import Path

sys.path.insert(0, str(Path(__file__).resolve().parents[1]))

from benchmarks._shared import FOON111  # noqa: E402
from foonql.kb import load, open_kb, stats  # noqa: E402
from foonql.normalize import default_similarity  # noqa: E402
from foonql.query import Session, render_object  # noqa: E402
from foonql.query.statements.expand import expand_kb  # noqa: E402
from foonql.rdf.derived import read_derived_units  # noqa: E402


def timed(function):
    start = time.perf_counter()
    value = function()
    return time.perf_counter() - start, value


def spread(values: list[float]) -> str:
    return f"{statistics.median(values):.3f} s (min {min(values):.3f}, max {max(values):.3f})"


def expansion_runs(threshold: float, runs: int) -> None:
    rows: dict[str, list[float]] = {name: [] for name in ("load", "expand", "again", "read", "network", "plain")}
    counts = None
    for _ in range(runs):
        kb = open_kb()
        seconds, _ = timed(lambda: load(kb, [FOON111], show_progress=False))
        rows["load"].append(seconds)
        seconds, _ = timed(lambda: kb.changed() or kb.network())
        rows["plain"].append(seconds)
        seconds, report = timed(lambda: expand_kb(kb, threshold))
        rows["expand"].append(seconds)
        rows["again"].append(timed(lambda: expand_kb(kb, threshold))[0])
        rows["read"].append(timed(lambda: read_derived_units(kb))[0])
        kb.changed()
        rows["network"].append(timed(kb.network)[0])
        counts = (report, stats(kb))
    report, counted = counts
    base = statistics.median(rows["load"])
    print(f"threshold {threshold} (Wu-Palmer): {counted['units']:,} annotated units -> {report.proposed:,} derived "
          f"({report.proposed / counted['units']:.1f}x), {report.triples_added:,} triples added "
          f"({counted['triples']:,} in all)")
    for name, title in (("load", "plain load of FOON-111 (baseline)"), ("expand", "expand"),
                        ("again", "expand again (adds nothing)"), ("read", "read the derived units back"),
                        ("plain", "read the annotated network, before expanding"),
                        ("network", "read the annotated network, after expanding")):
        ratio = statistics.median(rows[name]) / base
        print(f"  {title:48} {spread(rows[name])}  {ratio:5.2f}x the load")


def retrieval() -> None:
    kb = open_kb()
    load(kb, [FOON111], show_progress=False)
    expand_kb(kb, 0.9)
    session = Session(kb)
    goals = list(dict.fromkeys(ref.node for unit in kb.network() for ref in unit.outputs if ref.goal))
    session.run('KITCHEN k = kitchen - { "spoon" } ;')
    statements = {
        "MAKE ... GIVEN kitchen": "GIVEN kitchen ;",
        "MAKE ... GIVEN kitchen WITH EXPANSION": "GIVEN kitchen WITH EXPANSION ;",
        "MAKE ... GIVEN kitchen USING paper WITH EXPANSION": "GIVEN kitchen USING paper WITH EXPANSION ;",
        "MAKE ... GIVEN k (no spoon)": "GIVEN k ;",
        "MAKE ... GIVEN k ALLOW SUBSTITUTES": "GIVEN k ALLOW SUBSTITUTES ;",
    }
    print(f"retrieval over FOON-111's {len(goals)} dishes (optimal unless said), expanded at 0.9; "
          "views built before timing:")
    for title, tail in statements.items():
        session.run(f"MAKE {render_object(goals[0], bare=False)} {tail}")  # builds the index and views
        found, times, derived = 0, [], 0
        for goal in goals:
            seconds, (result,) = timed(lambda: session.run(f"MAKE {render_object(goal, bare=False)} {tail}"))
            times.append(seconds)
            found += result.found
            derived += bool(result.derivations or result.substitutions)
        times.sort()
        print(f"  {title:50} found {found:3}/{len(goals)} ({derived} through derived units or substitutes); "
              f"median {statistics.median(times) * 1000:8.2f} ms, p95 {times[int(0.95 * (len(times) - 1))]:.2f} s, "
              f"max {times[-1]:.2f} s", flush=True)


def main() -> None:
    parser = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    parser.add_argument("--runs", type=int, default=3)
    parser.add_argument("--part", choices=("all", "expansion", "retrieval"), default="all")
    args = parser.parse_args()
    similarity = default_similarity()
    if not similarity.available:
        sys.exit(f"skipped: {similarity.reason}")
    if args.part != "retrieval":
        for threshold in (0.9, 0.8):
            expansion_runs(threshold, args.runs)
    if args.part != "expansion":
        retrieval()


if __name__ == "__main__":
    main()
