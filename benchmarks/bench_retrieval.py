"""Task-tree retrieval speed and results, printed.

1. The merged FOON-111 (the packaged dataset) with its default
   kitchen: every file's goal node plus other objects, each strategy.
2. The reference tools' run (``../shared/reference/retrieval-fga-6e1b1b2.json``):
   their merged file, their kitchen and their 36 goals, side by side.
3. A generated FOON-like network of 100,000 units (``generate_network.py``).

Times are per retrieval with the index built and the kitchen's tables ready
(a ``TaskTreeRetriever`` per strategy, its one-off set-up timed apart), wall
clock and CPU. ``FOONQL_SHARED`` overrides where the shared data is.

Run ``python benchmarks/bench_retrieval.py [--units N] [--seed S] [--goals G]``.
"""

from __future__ import annotations

import argparse
import json
import os
import random
import statistics
import sys
import time
from pathlib import Path

from generate_network import generate_network

from foonql.algorithms import STRATEGIES, TaskTreeRetriever, build_index
from foonql.errors import FoonValueError, NoTaskTreeError
from foonql.formats import parse_foon, read_foon
from foonql.kb import dataset_dir
from foonql.model import (
    FoonNetwork,
    FunctionalUnit,
    MotionNode,
    ObjectNode,
    ObjectRef,
    validate_task_tree,
)

__all__ = ["main"]

ROOT = Path(__file__).resolve().parents[1]
SHARED = Path(os.environ.get("FOONQL_SHARED", ROOT.parent / "shared"))
REFERENCE_RUN = "retrieval-fga-6e1b1b2.json"


def _timed(function, *args):
    wall, cpu = time.perf_counter(), time.process_time()
    result = function(*args)
    return result, time.perf_counter() - wall, time.process_time() - cpu


def _percentile(values: list[float], share: float) -> float:
    ordered = sorted(values)
    return ordered[min(len(ordered) - 1, round(share * (len(ordered) - 1)))]


def _run(retriever: TaskTreeRetriever, goal: ObjectNode, strategy: str) -> dict:
    """One retrieval timed (wall and CPU seconds), then its tree checked."""
    wall, cpu = time.perf_counter(), time.process_time()
    try:
        tree = retriever.retrieve(goal, strategy)
    except NoTaskTreeError as error:
        run = {"found": False, "error": error}
    else:
        run = {"found": True, "tree": tree}
    run["wall"], run["cpu"] = time.perf_counter() - wall, time.process_time() - cpu
    if run["found"]:
        validate_task_tree(run["tree"])
    return run


def _measure(index, goals: list[ObjectNode], kitchen=None, cost=None) -> dict:
    """Every strategy on every goal, each strategy with its own retriever; prints a summary."""
    results = {}
    for strategy in STRATEGIES:
        retriever = TaskTreeRetriever(index, kitchen, cost=cost)
        _, setup, _ = _timed(lambda: (retriever.derivations, retriever.reachability))
        runs = [_run(retriever, goal, strategy) for goal in goals]
        results[strategy] = runs
        _summary(strategy, runs, setup)
    return results


def _summary(strategy: str, runs: list[dict], setup: float) -> None:
    walls = [run["wall"] * 1000 for run in runs]
    cpus = [run["cpu"] * 1000 for run in runs]
    found = [run for run in runs if run["found"]]
    found_walls = [run["wall"] * 1000 for run in found] or [0.0]
    median, found_median = statistics.median(walls), statistics.median(found_walls)
    print(f"  {strategy:8} found {len(found):4}/{len(runs)}  median {median:7.2f} ms"
          f" (cpu {statistics.median(cpus):6.2f})  p95 {_percentile(walls, 0.95):8.2f} ms"
          f"  max {max(walls):8.1f} ms  | found only: median {found_median:6.2f}"
          f" p95 {_percentile(found_walls, 0.95):7.2f} ms  | set-up {setup * 1000:6.1f} ms")
    if found:
        units = sum(len(run["tree"]) for run in found)
        cost = sum(run["tree"].cost for run in found)
        proven = sum(run["tree"].proven_optimal for run in found)
        extra = f", proven optimal {proven}/{len(found)}" if strategy == "optimal" else ""
        print(f"  {'':8} total units {units}, total cost {cost:g}{extra}")
        for run in found:
            tree = run["tree"]
            if strategy == "optimal" and not tree.proven_optimal:
                print(f"  {'':8} unproven: {str(tree.goal)[:50]}: cost {tree.cost:g}, "
                      f"lower bound {tree.lower_bound:g}")


def bench_foon111(extra_goals: int, seed: int) -> None:
    files = sorted(dataset_dir("foon-111").glob("*.txt"))
    subgraphs, read_time, _ = _timed(lambda: [read_foon(path) for path in files])
    network = FoonNetwork(unit for subgraph in subgraphs for unit in subgraph.units)
    goals = [ref.node for subgraph in subgraphs for unit in subgraph.units
             for ref in unit.outputs if ref.goal]
    index, build, build_cpu = _timed(build_index, network)
    file_goals = list(dict.fromkeys(goals))
    kitchen_free = [node for node, made_by in zip(index.nodes, index.producers) if made_by]
    others = random.Random(seed).sample(kitchen_free, extra_goals)
    print(f"FOON-111: {len(files)} files read and merged in {read_time:.2f} s -> {len(index)}"
          f" units, {len(index.nodes)} object nodes; index built in {build * 1000:.0f} ms"
          f" (cpu {build_cpu * 1000:.0f})")
    reachable = TaskTreeRetriever(index).reachability.available
    for name, batch in (("file goals", file_goals), ("other objects", others)):
        made = sum(index.object_id(goal) in reachable for goal in batch)
        print(f" {name}: {len(batch)} goals, {made} reachable from the default kitchen")
        _measure(index, batch)


def _reference_node(index, searched: dict) -> ObjectNode | None:
    """Our node for a reference object (label, states with related objects, ingredients)."""
    states = {(state["label"], state["related"]) for state in searched["states"]}
    for node in index.nodes:
        if (node.label == searched["label"] and node.ingredients == set(searched["ingredients"])
                and {(state.label, state.related) for state in node.states} == states):
            return node
    return None


def bench_reference() -> None:
    if not (SHARED / "reference" / REFERENCE_RUN).is_file():
        print(f"\nReference run skipped: the reference tools' outputs are not at {SHARED / 'reference'} "
              "(set FOONQL_SHARED)")
        return
    run = json.loads((SHARED / "reference" / REFERENCE_RUN).read_text())
    merged = SHARED / "reference" / run["meta"]["merged_foon"]
    index = build_index(read_foon(merged).units)
    kitchen = parse_foon(run["kitchen_txt"] + "\nM\tkitchen\n//\n", "kitchen").units[0].input_nodes
    goals = [_reference_node(index, entry["goal"]["searched_node"]) for entry in run["goals"]]
    print(f"\nReference run ({run['meta']['reference']}): {merged.name}, {len(index)} units, "
          f"their kitchen of {len(kitchen)} items, {len(goals)} goals")
    ours = _measure(index, goals, kitchen)
    print(f"  {'goal':34} {'theirs: greedy':>16} {'optimal':>14} | ours: paper  optimal (proven)")
    for position, entry in enumerate(run["goals"]):
        greedy, best = entry["greedy_patched"], entry["optimal_patched"]
        print(f"  {entry['goal']['note'][:34]:34} {_theirs(greedy):>16} {_theirs(best):>14} | "
              f"{_ours(ours['paper'][position]):>11} {_ours(ours['optimal'][position]):>8}")
    for strategy, key in (("greedy", "greedy_patched"), ("optimal", "optimal_patched")):
        entries = [entry[key] for entry in run["goals"]]
        found = sum(entry["found"] for entry in entries)
        timeouts = sum("timeout" in (entry.get("error") or "") for entry in entries)
        times = [entry["time_s"] for entry in entries]
        print(f"  theirs {strategy:8}: found {found}/{len(entries)}, {timeouts} time-outs (30 s), "
              f"median {statistics.median(times):.2f} s")
    made = sum(entry["independent_makeability_check"]["n_makeable"] > 0 for entry in run["goals"])
    print(f"  their own check: {made} of {len(goals)} goals have a makeable node")
    for key in ("greedy_patched", "optimal_patched"):
        trees = [(entry[key]["task_tree"], goal) for entry, goal in zip(run["goals"], goals)
                 if entry[key]["found"]]
        valid = sum(_replays(index, tree, kitchen, goal) for tree, goal in trees)
        print(f"  their {key.split('_')[0]} trees replayed by validate_task_tree from their kitchen"
              f" (level 3, their order): {valid} of {len(trees)} executable")


def _replays(index, tree: list[dict], kitchen, goal: ObjectNode) -> bool:
    """Whether one of their task trees (JSON units) is executable, by our validator."""
    units = []
    for step in tree:
        inputs = [_reference_node(index, item) for item in step["inputs"]]
        outputs = [_reference_node(index, item) for item in step["outputs"]]
        if None in inputs or None in outputs:
            return False
        motion = MotionNode(step["motion"]["label"])
        units.append(FunctionalUnit(tuple(map(ObjectRef, inputs)), motion,
                                    tuple(map(ObjectRef, outputs))))
    try:
        validate_task_tree(units, kitchen, goal=goal)
    except FoonValueError:
        return False
    return True


def _theirs(entry: dict) -> str:
    if "timeout" in (entry.get("error") or ""):
        return "time-out"
    return f"{entry['n_fu']} units" if entry["found"] else "none"


def _ours(run: dict) -> str:
    if not run["found"]:
        return "none"
    tree = run["tree"]
    if tree.strategy != "optimal":
        return str(len(tree))
    return f"{len(tree)}{'*' if tree.proven_optimal else '?'}"


def bench_generated(units: int, seed: int, sample: int) -> None:
    (network, goals), made, _ = _timed(generate_network, units, seed)
    index, build, build_cpu = _timed(build_index, network)
    print(f"\nGenerated network (seed {seed}): {len(index)} units, {len(index.nodes)} object"
          f" nodes, generated in {made:.1f} s; index built in {build:.2f} s (cpu {build_cpu:.2f})")
    reachable = TaskTreeRetriever(index).reachability.available
    chosen = random.Random(seed).sample(goals, min(sample, len(goals)))

    def made_count(batch: list[ObjectNode]) -> int:
        return sum(index.object_id(goal) in reachable for goal in batch)

    print(f" {len(chosen)} recipe goals sampled, {made_count(chosen)} reachable"
          f" ({made_count(goals)} of all {len(goals)})")
    _measure(index, chosen)


def main(argv: list[str] | None = None) -> None:
    parser = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    parser.add_argument("--units", type=int, default=100_000)
    parser.add_argument("--seed", type=int, default=0)
    parser.add_argument("--goals", type=int, default=200,
                        help="goals sampled in the generated network")
    parser.add_argument("--others", type=int, default=100,
                        help="non-goal FOON-111 objects also asked for")
    options = parser.parse_args(argv)
    print("medians and 95th percentiles over all goals, unreachable ones included (their"
          " explanation is part of the time); 'found only' over the goals with a tree")
    bench_foon111(options.others, options.seed)
    bench_reference()
    bench_generated(options.units, options.seed, options.goals)


if __name__ == "__main__":
    main(sys.argv[1:])
