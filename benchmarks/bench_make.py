"""MAKE's tail: ``optimal`` and ``paper`` per goal, p50/p95/p99/max, paired in one run.

Goals (issue 14): every final product of the merged FOON-111 (an object some
unit makes and no unit needs) and every file's goal node, from the default
kitchen; and the reference tools' 36 goals on their merged file with their
kitchen (``../shared/reference/retrieval-fga-6e1b1b2.json``, skipped with a
message when absent). Unreachable goals count too: their explanation is part
of MAKE. With ``--units N`` also a generated network of N units
(``generate_network.py``): index build, then the same figures over sampled
recipe goals.

Each round builds fresh retrievers (their goal-independent tables timed
apart, as "set-up") and runs ``paper`` then ``optimal`` on every goal, one
right after the other; per-goal wall-clock and CPU milliseconds. Printed per
round and as the median (lowest-highest) over the rounds, with the ratio of
``optimal`` to ``paper`` at each percentile. Targets: p99 <= 50 ms and max
<= 200 ms for ``optimal``. On generated networks a third retriever, ``search``,
is ``optimal`` without its integer program (the branch and bound alone, its
best tree returned unproven at the node limit, as before issue 14's last
round): the baseline for what the proof costs and what it gains.

Run ``python benchmarks/bench_make.py [--rounds 3] [--units N [N ...]] [--goals 200]``.
"""

from __future__ import annotations

import argparse
import json
import random
import statistics
import sys
import time
from pathlib import Path

sys.path.insert(0, str(Path(__file__).resolve().parents[1]))

from benchmarks._shared import FOON111, REFERENCE  # noqa: E402
from benchmarks.bench_retrieval import REFERENCE_RUN, _reference_node  # noqa: E402
from foonql.algorithms import TaskTreeRetriever, build_index  # noqa: E402
from foonql.errors import NoTaskTreeError  # noqa: E402
from foonql.formats import parse_foon, read_foon  # noqa: E402
from foonql.model import FoonNetwork  # noqa: E402

__all__ = ["main", "foon111_goals", "reference_goals", "time_goals"]

P99_TARGET_MS = 50.0
MAX_TARGET_MS = 200.0
SHARES = (("p50", 0.50), ("p95", 0.95), ("p99", 0.99), ("max", 1.0))


def _percentile(values: list[float], share: float) -> float:
    ordered = sorted(values)
    return ordered[min(len(ordered) - 1, round(share * (len(ordered) - 1)))]


def foon111_goals() -> tuple:
    """The merged FOON-111's index, and its final products and file goals (each once)."""
    subgraphs = [read_foon(path) for path in sorted(FOON111.glob("*.txt"))]
    index = build_index(FoonNetwork(unit for subgraph in subgraphs for unit in subgraph.units))
    finals = [node for node, made, used in zip(index.nodes, index.producers, index.consumers) if made and not used]
    files = [ref.node for subgraph in subgraphs for unit in subgraph.units for ref in unit.outputs if ref.goal]
    return index, None, list(dict.fromkeys(finals + files))


def reference_goals() -> tuple | None:
    """Their merged file's index, their kitchen and their 36 goals; None when the reference is absent."""
    path = REFERENCE / REFERENCE_RUN
    if not path.is_file():
        return None
    run = json.loads(path.read_text())
    index = build_index(read_foon(REFERENCE / run["meta"]["merged_foon"]).units)
    kitchen = parse_foon(run["kitchen_txt"] + "\nM\tkitchen\n//\n", "kitchen").units[0].input_nodes
    return index, kitchen, [_reference_node(index, entry["goal"]["searched_node"]) for entry in run["goals"]]


_STRATEGY = {"paper": "paper", "optimal": "optimal", "search": "optimal"}


def time_goals(index, kitchen, goals, search: bool = False) -> dict:
    """One round: per retriever, per-goal wall and CPU ms, set-up seconds, trees' costs (None if no tree).

    With ``search``, also ``optimal`` without its integer program (``exact_time_limit=0``).
    """
    retrievers = {name: TaskTreeRetriever(index, kitchen, exact_time_limit=0.0 if name == "search" else 60.0)
                  for name in ("paper", "optimal", *(("search",) if search else ()))}
    round_ = {}
    for name, retriever in retrievers.items():
        start = time.perf_counter()
        retriever.derivations, retriever.reachability, retriever.needed
        if name != "paper":
            retriever.landmark_task  # LM-cut's task and h^max from the kitchen: the same for every goal
        round_[name] = {"setup": time.perf_counter() - start, "wall": [], "cpu": [], "cost": [], "proven": 0}
    for goal in goals:
        for name, retriever in retrievers.items():
            figures = round_[name]
            wall, cpu = time.perf_counter(), time.process_time()
            try:
                tree = retriever.retrieve(goal, _STRATEGY[name])
            except NoTaskTreeError:
                tree = None
            figures["wall"].append((time.perf_counter() - wall) * 1000)
            figures["cpu"].append((time.process_time() - cpu) * 1000)
            figures["cost"].append(None if tree is None else tree.cost)
            figures["proven"] += bool(tree is not None and tree.proven_optimal)
    return round_


def _pooled(one: dict, other: dict) -> dict:
    """Two rounds' figures as one round over both goal lists."""
    return {strategy: {"setup": one[strategy]["setup"] + other[strategy]["setup"],
                       "proven": one[strategy]["proven"] + other[strategy]["proven"],
                       **{key: one[strategy][key] + other[strategy][key] for key in ("wall", "cpu", "cost")}}
            for strategy in one}


def _line(figures: dict, clock: str) -> str:
    return "  ".join(f"{name} {_percentile(figures[clock], share):7.2f}" for name, share in SHARES)


def _report(name: str, goals: list, rounds: list[dict]) -> None:
    last = rounds[-1]
    made = sum(cost is not None for cost in last["optimal"]["cost"])
    print(f"\n{name}: {len(goals)} goals, {made} with a tree; optimal proven {last['optimal']['proven']}/{made}")
    baselines = [other for other in ("paper", "search") if other in last]
    for other in baselines:
        pairs = [(o, p) for o, p in zip(last["optimal"]["cost"], last[other]["cost"]) if o is not None]
        print(f"  optimal vs {other}: cheaper on {sum(o < p for o, p in pairs)}, costlier on"
              f" {sum(o > p for o, p in pairs)}; units in all trees {sum(o for o, _ in pairs):.0f} vs"
              f" {sum(p for _, p in pairs):.0f}; {other} proven {last[other]['proven']}")
    for number, round_ in enumerate(rounds, 1):
        for strategy in round_:
            figures = round_[strategy]
            print(f"  round {number} {strategy:7} ms wall: {_line(figures, 'wall')} | cpu: {_line(figures, 'cpu')}"
                  f" | set-up {figures['setup'] * 1000:.0f} ms")
    for clock in ("wall", "cpu"):
        parts = []
        for label, share in SHARES:
            values = [_percentile(round_["optimal"][clock], share) for round_ in rounds]
            ratios = ", ".join(
                f"{statistics.median(_percentile(r['optimal'][clock], share) / _percentile(r[other][clock], share) for r in rounds):.1f}x {other}"
                for other in baselines)
            parts.append(f"{label} {statistics.median(values):.2f} ms ({min(values):.2f}-{max(values):.2f}), {ratios}")
        print(f"  optimal, {clock}, median (range) over {len(rounds)} rounds: " + "; ".join(parts))
    for clock in ("wall", "cpu"):
        p99 = statistics.median(_percentile(round_["optimal"][clock], 0.99) for round_ in rounds)
        most = statistics.median(max(round_["optimal"][clock]) for round_ in rounds)
        print(f"  targets ({clock}): p99 {p99:.1f} ms {'meets' if p99 <= P99_TARGET_MS else 'MISSES'} <= "
              f"{P99_TARGET_MS:g} ms; max {most:.1f} ms {'meets' if most <= MAX_TARGET_MS else 'MISSES'} <= "
              f"{MAX_TARGET_MS:g} ms")
    slowest = sorted(zip(last["optimal"]["cpu"], goals), key=lambda pair: pair[0], reverse=True)[:5]
    print("  slowest (cpu, last round): " + "; ".join(f"{str(goal)[:40]} {ms:.0f} ms" for ms, goal in slowest))


def main(argv: list[str] | None = None) -> None:
    parser = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    parser.add_argument("--rounds", type=int, default=3)
    parser.add_argument("--units", type=int, nargs="*", default=[], help="also generated networks of these sizes")
    parser.add_argument("--goals", type=int, default=200, help="goals sampled in the generated network")
    parser.add_argument("--seed", type=int, default=0)
    options = parser.parse_args(argv)
    index, kitchen, goals = foon111_goals()
    foon111 = [time_goals(index, kitchen, goals) for _ in range(options.rounds)]
    _report("FOON-111 merged, final products and file goals, default kitchen", goals, foon111)
    reference = reference_goals()
    if reference is None:
        print(f"\nreference goals skipped: {REFERENCE / REFERENCE_RUN} is absent (set FOONQL_SHARED)")
    else:
        index, kitchen, reference_list = reference
        theirs = [time_goals(index, kitchen, reference_list) for _ in range(options.rounds)]
        _report("reference merged file, their kitchen, their 36 goals", reference_list, theirs)
        _report("both together (issue 14's goal set)", goals + reference_list,
                [_pooled(one, other) for one, other in zip(foon111, theirs)])
    for size in options.units:
        from benchmarks.generate_network import generate_network

        units, recipe_goals = generate_network(size, options.seed)
        start, cpu = time.perf_counter(), time.process_time()
        index = build_index(units)
        print(f"\ngenerated network, {len(index)} units, {len(index.nodes)} objects: index built in "
              f"{time.perf_counter() - start:.2f} s (cpu {time.process_time() - cpu:.2f})")
        sample = random.Random(options.seed).sample(recipe_goals, min(options.goals, len(recipe_goals)))
        _report(f"generated {len(index)} units, {len(sample)} recipe goals", sample,
                [time_goals(index, None, sample, search=True) for _ in range(options.rounds)])


if __name__ == "__main__":
    main(sys.argv[1:])
