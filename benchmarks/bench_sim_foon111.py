"""FOON-111 in the kitchen: the share of units whose motion has a skill, and what a sample of subgraphs comes to.

Run ``python benchmarks/bench_sim_foon111.py [--sample N]``. Every unit of
every file of the packaged FOON-111 dataset is staged from its own subgraph
(``stage_units``): the share of units whose motion resolves to a skill of the
kitchen (a motion model the kitchen executes, or a process such as heating),
by motion and weighted by count, and the share the kitchen also maps to
bodies (not "not simulated"). Then N subgraphs (default 20, every k-th file
by name) are simulated in file order with seed 0: steps done / failed / not
simulated, done among those simulated. Prints the figures; asserts nothing.
"""

from __future__ import annotations

import argparse
import sys
import time
import warnings
from collections import Counter
from pathlib import Path

ROOT = Path(__file__).resolve().parents[1]
sys.path.insert(0, str(ROOT))

from foonql.formats import read_foon  # noqa: E402
from foonql.kb import dataset_dir  # noqa: E402
from foonql.motion import default_library  # noqa: E402
from foonql.sim import load_shape_table, simulate_task_sequence, stage_units  # noqa: E402
from foonql.sim.mapping import SKILLS  # noqa: E402
from foonql.sim.staging import SceneTask  # noqa: E402


def main() -> None:
    parser = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    parser.add_argument("--sample", type=int, default=20, help="how many subgraphs to simulate (default 20)")
    args = parser.parse_args()
    warnings.simplefilter("ignore")
    library, shapes = default_library(), load_shape_table()
    files = sorted(dataset_dir("foon-111").glob("*.txt"))
    with_skill, mapped, total = Counter(), Counter(), Counter()
    for path in files:
        units = list(read_foon(path).units)
        for unit, step in zip(units, stage_units(units, library, shapes).steps):
            motion = unit.motion.motion_type
            total[motion] += 1
            if step.skill in SKILLS:
                with_skill[motion] += 1
                mapped[motion] += isinstance(step.task, SceneTask)
    units = sum(total.values())
    print(f"FOON-111: {len(files)} files, {units} units, {len(total)} motion labels")
    print(f"units whose motion has a skill: {sum(with_skill.values())} ({100 * sum(with_skill.values()) / units:.1f}%); "
          f"also mapped to bodies: {sum(mapped.values())} ({100 * sum(mapped.values()) / units:.1f}%)")
    print("\n| motion | units | with a skill | mapped |\n|---|---:|---:|---:|")
    for motion, count in total.most_common(25):
        print(f"| {motion} | {count} | {with_skill[motion]} | {mapped[motion]} |")
    missing = Counter({motion: count for motion, count in total.items() if not with_skill[motion]})
    print(f"\nmost frequent motions without a skill: {', '.join(f'{m} ({c})' for m, c in missing.most_common(12))}")
    step = max(1, len(files) // max(args.sample, 1))
    sample = files[::step][:args.sample]
    statuses, cpu, sim, crashed = Counter(), 0.0, 0.0, []
    for path in sample:
        start = time.process_time()
        try:
            run = simulate_task_sequence(list(read_foon(path).units))
        except Exception as exc:  # a crash is a result to report here, not to hide
            crashed.append(f"{path.name}: {type(exc).__name__}: {exc}")
            continue
        cpu += time.process_time() - start
        sim += run.sim_time
        statuses.update(step.status for step in run.steps)
    simulated = statuses["done"] + statuses["failed"]
    print(f"\nsample of {len(sample)} subgraphs (every {step}th file): {sum(statuses.values())} steps, "
          f"{statuses['done']} done, {statuses['failed']} failed, {statuses['not simulated']} not simulated; "
          f"done among simulated {100 * statuses['done'] / max(simulated, 1):.0f}%; "
          f"{sim:.0f} s simulated in {cpu:.0f} CPU s ({sim / max(cpu, 1e-9):.1f}x per CPU second)")
    for line in crashed:
        print(f"crashed: {line}")


if __name__ == "__main__":
    main()
