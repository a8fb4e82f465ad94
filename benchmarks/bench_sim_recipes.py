"""Every recipe of recipes/ in the kitchen: steps done / failed / not simulated, by recipe and by motion.

Run ``python benchmarks/bench_sim_recipes.py [--json FILE]``. Each recipe's
units are simulated in file order with seed 0 (``simulate_task_sequence``);
the tables of docs/simulation.md are this script's output. Prints a Markdown
table per recipe (with wall and CPU seconds and the real-time factor per CPU
second), one per motion label (done / failed / not simulated and the main
cause of what is not done), then each failed step with its measured figures;
``--json`` also writes the full report. Asserts nothing.
"""

from __future__ import annotations

import argparse
import sys
import time
import warnings
from collections import Counter, defaultdict
from pathlib import Path

ROOT = Path(__file__).resolve().parents[1]
sys.path.insert(0, str(ROOT))

from foonql.formats import read_foon  # noqa: E402
from foonql.kb import recipes_dir  # noqa: E402
from foonql.sim import simulate_task_sequence, write_report  # noqa: E402

RECIPES = recipes_dir()


def _cause(step) -> str:
    """A short cause of a step not done: its reason up to the first colon or parenthesis."""
    reason = step.reason or "?"
    for mark in (":", " ("):
        reason = reason.split(mark)[0]
    return reason


def main() -> None:
    parser = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    parser.add_argument("--json", help="also write the report of every run to this file")
    args = parser.parse_args()
    warnings.simplefilter("ignore")
    rows, failures, runs = [], [], []
    by_motion: dict[str, Counter] = defaultdict(Counter)
    causes: dict[str, Counter] = defaultdict(Counter)
    totals = Counter()
    for path in sorted(RECIPES.glob("*.txt")):
        wall, cpu = time.perf_counter(), time.process_time()
        try:
            run = simulate_task_sequence(list(read_foon(path).units))
        except Exception as exc:  # a crash is a result to report here, not to hide
            rows.append(f"| `{path.name}` | crashed: {type(exc).__name__}: {exc} | | | | | | |")
            continue
        wall, cpu = time.perf_counter() - wall, time.process_time() - cpu
        runs.append(run)
        counts = [run.count(status) for status in ("done", "failed", "not simulated")]
        totals.update({"steps": len(run.steps), "done": counts[0], "failed": counts[1],
                       "not simulated": counts[2]})
        totals["sim"] += run.sim_time
        totals["cpu"] += cpu
        rows.append(f"| `{path.name}` | {len(run.steps)} | {counts[0]} | {counts[1]} | {counts[2]} "
                    f"| {wall:.1f} | {cpu:.1f} | {run.sim_time / cpu:.0f}x |")
        for number, step in enumerate(run.steps, 1):
            by_motion[step.motion][step.status] += 1
            if step.status != "done":
                causes[step.motion][f"{step.status}: {_cause(step)}"] += 1
            if step.status == "failed":
                failures.append((path.stem, number, step))
    print("| recipe | steps | done | failed | not simulated | wall s | CPU s | per CPU s |")
    print("|---|---:|---:|---:|---:|---:|---:|---:|")
    print("\n".join(rows))
    steps = totals["steps"] or 1
    print(f"\nTotal: {totals['steps']} steps, {totals['done']} done ({100 * totals['done'] / steps:.0f}%), "
          f"{totals['failed']} failed, {totals['not simulated']} not simulated "
          f"({100 * totals['not simulated'] / steps:.0f}%); {totals['sim']:.0f} s simulated in "
          f"{totals['cpu']:.0f} CPU s ({totals['sim'] / max(totals['cpu'], 1e-9):.1f}x real time per CPU second)\n")
    print("| motion | steps | done | failed | not simulated | main cause of what is not done |")
    print("|---|---:|---:|---:|---:|---|")
    for motion, count in sorted(by_motion.items(), key=lambda item: -sum(item[1].values())):
        main = causes[motion].most_common(1)
        cause = f"{main[0][0]} ({main[0][1]})" if main else ""
        print(f"| {motion} | {sum(count.values())} | {count['done']} | {count['failed']} "
              f"| {count['not simulated']} | {cause} |")
    print()
    for recipe, number, step in failures:
        figures = ", ".join(f"{key} {value}" for key, value in step.measurements.items())
        print(f"- {recipe} step {number} {step.motion} ({step.skill}; {', '.join(step.objects)}): "
              f"{_cause(step)}; {figures}")
    if args.json:
        write_report(runs, args.json)


if __name__ == "__main__":
    main()
