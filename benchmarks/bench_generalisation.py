"""The random-search experiment of Paulius, Jelodar and Sun (ICRA 2018) on FOON-111: FOON, FOON-EXP, FOON-GEN.

The default kitchen of the merged FOON-111 (its input-only object nodes, as
``MAKE ... GIVEN kitchen`` uses it) loses a random share of its items, 10 %
to 90 %, ``--trials`` times per share (seeded); for each kitchen, every file
goal of FOON-111 (the final products) is asked of

* FOON: the merged network as annotated;
* FOON-EXP: with the units ``EXPAND`` derives (similar objects substituted,
  Wu-Palmer at least ``--threshold``, 0.9 as the reference tools), as
  ``MAKE ... WITH EXPANSION`` retrieves;
* FOON-GEN: the network compressed by the WordNet categories
  (``foonql generalise``), every tree found mapped back to the kitchen's
  objects and replayed from the kitchen.

A goal succeeds when a task tree makes it; the success rate is over all the
file goals. The table (mean and standard deviation over the trials) is
printed and written to ``docs/generalisation-results.md``, the plot to
``docs/generalisation.png``.

Run ``python benchmarks/bench_generalisation.py [--trials N] [--seed S] [--threshold T]``.
"""

from __future__ import annotations

import argparse
import random
import statistics
import sys
import time
from collections.abc import Callable
from pathlib import Path

from foonql.algorithms import GeneralisedRetriever, TaskTreeRetriever, build_index, compress_network, default_kitchen
from foonql.formats import read_foon
from foonql.kb import dataset_dir, load, open_kb
from foonql.model import FoonNetwork, ObjectNode
from foonql.normalize import default_similarity
from foonql.normalize.categories import network_categories
from foonql.query.statements.expand import DEFAULT_EXPANSION_THRESHOLD, expand_kb
from foonql.rdf.derived import read_derived_units

__all__ = ["main"]

ROOT = Path(__file__).resolve().parents[1]
LEVELS = tuple(range(0, 100, 10))


def _foon111() -> tuple[FoonNetwork, list[ObjectNode]]:
    network, goals = FoonNetwork(), []
    for path in sorted(dataset_dir("foon-111").glob("*.txt")):
        subgraph = read_foon(path)
        network.add_all(subgraph.units)
        goals.extend(ref.node for unit in subgraph.units for ref in unit.outputs if ref.goal)
    return network, list(dict.fromkeys(goals))


Method = Callable[[frozenset[ObjectNode], list[ObjectNode]], dict[str, int]]


def _expanded_index(threshold: float):
    """The retrieval index of FOON-111 with the units expansion derives (as ``WITH EXPANSION`` builds it)."""
    kb = open_kb()
    load(kb, [dataset_dir("foon-111")], show_progress=False)
    report = expand_kb(kb, threshold)
    derived = read_derived_units(kb)
    print(f"FOON-EXP: {report.added} units derived at Wu-Palmer >= {threshold:g}")
    return build_index([*kb.network().units, *(item.unit for item in derived)])


def _concrete(index, name: str) -> Method:
    """Goals with a task tree over ``index``, as the series ``name``."""
    def made(kitchen, goals):
        available = TaskTreeRetriever(index, kitchen).reachability.available
        return {name: sum(index.object_id(goal) in available for goal in goals)}
    return made


def _generalised(index, compressed, compressed_index, mapped: list[int]) -> Method:
    """Goals with a generic tree; and those made exactly as asked, as ``MAKE ... WITH GENERALISATION`` does.

    The second counts a goal when the annotated network has a tree for it
    (MAKE tries that first), or when the generic tree, mapped back to the
    kitchen, makes the goal as asked (not another member of its categories).
    """
    def made(kitchen, goals):
        available = TaskTreeRetriever(index, kitchen).reachability.available
        retriever = GeneralisedRetriever(compressed, kitchen, index=compressed_index)
        found = [goal for goal in goals if retriever.reachable(goal)]
        # each tree mapped back to the kitchen and replayed (retrieve raises when it does not replay)
        exact = {goal for goal in found if retriever.retrieve(goal, "knuth").same_goal}
        mapped[0] += len(found)
        asked = sum(goal in exact or index.object_id(goal) in available for goal in goals)
        return {"FOON-GEN": len(found), "FOON-GEN, goal as asked": asked}
    return made


def _kitchens(kitchen: frozenset[ObjectNode], share: int, trials: int, seed: int) -> list[frozenset[ObjectNode]]:
    items = sorted(kitchen, key=str)
    removed = round(share / 100 * len(items))
    return [frozenset(items) - frozenset(random.Random(f"{seed}:{share}:{trial}").sample(items, removed))
            for trial in range(trials)]


def _speed(index, compressed, compressed_index, kitchen, goals, rounds: int) -> None:
    """Retrieval time per goal, FOON-GEN (compressed network, mapped back) against FOON, whole kitchen.

    Algorithm 2 (``paper``, the strategy closest to the 2018 paper's search)
    on the goals both find; ``rounds`` alternating rounds, each timing every
    goal once per method with fresh retrievers (their set-up not timed). The
    times are the medians over goals; the ratio is per round, reported as
    median and range.
    """
    both = [goal for goal in goals
            if index.object_id(goal) in TaskTreeRetriever(index, kitchen).reachability.available]
    medians: dict[str, list[float]] = {"FOON": [], "FOON-GEN search": [], "FOON-GEN mapped back": []}
    for _ in range(rounds):
        concrete = TaskTreeRetriever(index, kitchen)
        generalised = GeneralisedRetriever(compressed, kitchen, index=compressed_index)
        concrete.reachability, generalised.retriever.reachability  # set-up, not timed
        generic_goals = {goal: compressed.generalise(goal) for goal in both}
        runs = (("FOON", lambda goal: concrete.retrieve(goal, "paper")),
                ("FOON-GEN search", lambda goal: generalised.retriever.retrieve(generic_goals[goal], "paper")),
                ("FOON-GEN mapped back", lambda goal: generalised.retrieve(goal, "paper")))
        for method, retrieve in runs:
            times = []
            for goal in both:
                start = time.perf_counter()
                retrieve(goal)
                times.append(time.perf_counter() - start)
            medians[method].append(statistics.median(times))
    for method, values in medians.items():
        ratios = [mine / foon for mine, foon in zip(values, medians["FOON"])]
        print(f"  {method:20} median {statistics.median(values) * 1000:6.2f} ms per goal "
              f"(rounds {min(values) * 1000:.2f}-{max(values) * 1000:.2f}); / FOON: median "
              f"{statistics.median(ratios):.2f}x (range {min(ratios):.2f}-{max(ratios):.2f}x)")
    print(f"  (Algorithm 2 on the {len(both)} goals both find, whole default kitchen, {rounds} rounds; "
          "mapped back: the generic tree made concrete and replayed from the kitchen)")


def _table(results: dict[str, dict[int, list[float]]], goals: int, kitchen: int) -> list[str]:
    lines = [f"| removed | kitchen items | {' | '.join(results)} |",
             f"|---:|---:|{'---:|' * len(results)}"]
    for share in LEVELS:
        cells = []
        for method in results:
            rates = results[method][share]
            spread = statistics.stdev(rates) if len(rates) > 1 else 0.0
            cells.append(f"{statistics.mean(rates):.1%} ± {spread:.1%}")
        lines.append(f"| {share} % | {kitchen - round(share / 100 * kitchen)} | {' | '.join(cells)} |")
    return lines


def _plot(results: dict[str, dict[int, list[float]]], path: Path, title: str) -> None:
    import matplotlib

    matplotlib.use("Agg")
    import matplotlib.pyplot as plt

    figure, axes = plt.subplots(figsize=(6.4, 4.0), dpi=120)
    for method, marker in zip(results, "o^sd"):
        means = [100 * statistics.mean(results[method][share]) for share in LEVELS]
        spreads = [100 * (statistics.stdev(results[method][share]) if len(results[method][share]) > 1 else 0)
                   for share in LEVELS]
        axes.errorbar(LEVELS, means, yerr=spreads, marker=marker, capsize=3, label=method)
    axes.set_xlabel("share of the default kitchen removed (%)")
    axes.set_ylabel("file goals with a task tree (%)")
    axes.set_title(title, fontsize=9)
    axes.set_xticks(LEVELS)
    axes.grid(alpha=0.3)
    axes.legend()
    figure.tight_layout()
    figure.savefig(path)
    plt.close(figure)


def main(argv: list[str] | None = None) -> None:
    parser = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    parser.add_argument("--trials", type=int, default=10, help="random kitchens per removed share")
    parser.add_argument("--seed", type=int, default=0)
    parser.add_argument("--threshold", type=float, default=DEFAULT_EXPANSION_THRESHOLD,
                        help="FOON-EXP's least Wu-Palmer similarity (default %(default)s)")
    parser.add_argument("--rounds", type=int, default=5, help="timing rounds of the retrieval speed")
    parser.add_argument("--docs", type=Path, default=ROOT / "docs", help="where the table and the plot go")
    options = parser.parse_args(argv)

    start = time.perf_counter()
    network, goals = _foon111()
    index = build_index(network.units)
    kitchen = default_kitchen(index)
    categories = network_categories(network.units, default_similarity())
    compressed = compress_network(network.units, categories.mapping)
    sizes = compressed.summary()
    print(f"FOON-111: {len(index)} units, {len(index.nodes)} object nodes, {len(goals)} file goals, "
          f"default kitchen of {len(kitchen)} items")
    print(f"FOON-GEN: {len(categories)} labels in {sizes['categories']} categories; "
          f"{sizes['generic_units']} units ({sizes['units_kept']:.1%} kept), {sizes['generic_objects']} object nodes")
    mapped = [0]
    compressed_index = build_index(compressed.units)
    methods = [_concrete(index, "FOON"), _concrete(_expanded_index(options.threshold), "FOON-EXP"),
               _generalised(index, compressed, compressed_index, mapped)]
    _speed(index, compressed, compressed_index, kitchen, goals, options.rounds)
    print(f"{options.trials} random kitchens per share, seed {options.seed}")
    results: dict[str, dict[int, list[float]]] = {}
    for share in LEVELS:
        kitchens = _kitchens(kitchen, share, 1 if share == 0 else options.trials, options.seed)
        for made in methods:
            for each in kitchens:
                for series, count in made(each, goals).items():
                    results.setdefault(series, {}).setdefault(share, []).append(count / len(goals))
        print(f"  {share:2} % removed: " + "  ".join(
            f"{series} {statistics.mean(rates[share]):6.1%}" for series, rates in results.items())
            + f"   ({time.perf_counter() - start:.1f} s)", flush=True)
    print(f"FOON-GEN trees mapped back to the kitchen and replayed: {mapped[0]}")
    table = _table(results, len(goals), len(kitchen))
    print("\n".join(table))
    options.docs.mkdir(parents=True, exist_ok=True)
    header = (f"Success rate over FOON-111's {len(goals)} file goals (mean ± standard deviation over "
              f"{options.trials} random kitchens per share, seed {options.seed}; 0 %: the whole default "
              f"kitchen of {len(kitchen)} items). Written by `benchmarks/bench_generalisation.py`.")
    (options.docs / "generalisation-results.md").write_text(
        "# The random-search experiment on FOON-111\n\n" + header + "\n\n" + "\n".join(table) + "\n",
        encoding="utf-8")
    _plot(results, options.docs / "generalisation.png",
          f"FOON-111, {len(goals)} file goals, {options.trials} kitchens per share (seed {options.seed})")
    print(f"wrote {options.docs / 'generalisation-results.md'} and {options.docs / 'generalisation.png'}"
          f" in {time.perf_counter() - start:.1f} s")


if __name__ == "__main__":
    main(sys.argv[1:])
