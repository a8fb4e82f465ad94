"""Simulation speed: scene set-up time and simulated-to-real time ratio for a 10-step task.

Run ``python benchmarks/bench_sim.py``. The 10 steps are the ham-and-cheese
sandwich recipe (8 units) followed by the glass-of-water recipe (2 pours).
The 10-step task runs 5 times (the runs are alike; this shared machine's speed is
not): the median ratio of simulated seconds per wall second and per CPU second of
the process (the second is stable on a loaded machine), with the slowest and
fastest run, and the share of CPU time in pybullet's stepping and inverse
kinematics (a profiled sixth run). The baseline, run 3 times in the same process
between those runs, plans every key pose of a grasp with pybullet's solver
alone (``PandaArm.reach`` without its damped-least-squares steps); its median
is printed beside, with the ratio. Prints the figures; asserts nothing.
"""

from __future__ import annotations

import cProfile
import pstats
import statistics
import sys
import time
from pathlib import Path

ROOT = Path(__file__).resolve().parents[1]
sys.path.insert(0, str(ROOT))

from foonql.formats import read_foon  # noqa: E402
from foonql.kb import recipes_dir  # noqa: E402
from foonql.motion import default_library  # noqa: E402
from foonql.sim.robot import PandaArm  # noqa: E402
from foonql.sim import (  # noqa: E402
    KitchenScene,
    build_kitchen,
    load_shape_table,
    simulate_task_sequence,
    stage_units,
)

RECIPES = recipes_dir()
RUNS = 5
BASELINE_RUNS = 3


def main() -> None:
    units = [*read_foon(RECIPES / "ham_and_cheese_sandwich.txt").units,
             *read_foon(RECIPES / "glass_of_water.txt").units]
    library, shapes = default_library(), load_shape_table()
    staging = stage_units(units, library, shapes)
    setups = []
    for _ in range(3):
        start = time.perf_counter()
        with KitchenScene(shapes=shapes) as scene:
            build_kitchen(scene, staging)
            setups.append(time.perf_counter() - start)
    print(f"scene set-up ({len(staging.placements)} objects, arm, table, 0.3 s of settling): "
          f"best {min(setups):.3f} s, worst {max(setups):.3f} s")
    runs, cpu, baseline = [], [], []
    for index in range(RUNS):
        start = time.process_time()
        runs.append(simulate_task_sequence(units, library=library, shapes=shapes))
        cpu.append(time.process_time() - start)
        if index < BASELINE_RUNS:
            stepping, PandaArm._dls = PandaArm._dls, lambda arm, target, start, steps, tolerance: (list(start), False)
            try:
                start = time.process_time()
                old = simulate_task_sequence(units, library=library, shapes=shapes)
                baseline.append(old.sim_time / (time.process_time() - start))
            finally:
                PandaArm._dls = stepping
    run = runs[0]  # the runs are alike (one seed): only their wall and CPU times differ
    statuses = {status: run.count(status) for status in ("done", "failed", "not simulated")}
    ratios = sorted(each.speed_ratio for each in runs)
    per_cpu = sorted(run.sim_time / seconds for seconds in cpu)
    print(f"{len(run.steps)}-step task: {run.sim_time:.1f} s simulated in {statistics.median(each.wall_time for each in runs):.2f} s "
          f"wall, {statistics.median(cpu):.2f} CPU s (medians of {RUNS})")
    print(f"  per wall second: {statistics.median(ratios):.1f}x real time (slowest run {ratios[0]:.1f}x, fastest {ratios[-1]:.1f}x)")
    print(f"  per CPU second:  {statistics.median(per_cpu):.1f}x real time (slowest run {per_cpu[0]:.1f}x, "
          f"fastest {per_cpu[-1]:.1f}x); {statuses}")
    baseline.sort()
    print(f"  baseline (grasps planned with pybullet's solver alone, {BASELINE_RUNS} runs): {statistics.median(baseline):.1f}x "
          f"per CPU second ({baseline[0]:.1f}-{baseline[-1]:.1f}x); planned by damped least squares it runs "
          f"{statistics.median(per_cpu) / statistics.median(baseline):.2f} times as fast")
    for number, step in enumerate(run.steps, 1):
        if step.status != "done":
            print(f"  step {number} {step.motion}: {step.status}: {step.reason}")
    profile = cProfile.Profile()
    profile.runcall(simulate_task_sequence, units, library=library, shapes=shapes)
    stats = pstats.Stats(profile)
    total = sum(entry[2] for entry in stats.stats.values())
    for name in ("stepSimulation", "calculateInverseKinematics", "getCameraImage"):
        own = sum(entry[2] for key, entry in stats.stats.items() if name in key[2])
        calls = sum(entry[1] for key, entry in stats.stats.items() if name in key[2])
        if calls:
            print(f"  {name}: {100 * own / total:.0f}% of the CPU time ({calls} calls)")


if __name__ == "__main__":
    main()
