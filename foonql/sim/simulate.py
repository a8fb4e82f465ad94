"""The front door of the simulation: one task sequence in, one :class:`SimulationRun` out.

:func:`simulate_task_sequence` stages the units (:mod:`foonql.sim.staging`),
builds the kitchen in a fresh pybullet DIRECT client, runs every step
(:class:`foonql.sim.executor.StepExecutor`), and reports each as done,
failed with its measured figures, or not simulated with the reason.
"""

from __future__ import annotations

import math
import sys
import time
import warnings
from collections.abc import Callable, Iterable, Mapping, Sequence
from pathlib import Path

from foonql.errors import SimulationError
from foonql.model import FunctionalUnit
from foonql.motion import MotionLibrary, default_library
from foonql.sim.bodies import inner_radius
from foonql.sim.executor import StepExecutor
from foonql.sim.frames import FrameRecorder
from foonql.sim.processes import process_skill
from foonql.sim.report import SimulationRun, StepResult
from foonql.sim.scene import COUNTER_CENTRE, COUNTER_HALF_EXTENTS, KitchenScene
from foonql.sim.shapes import ShapeSpec, ShapeTable, UnknownShapeWarning, load_shape_table
from foonql.sim.skills import place_offset, support_height
from foonql.sim.staging import SceneTask, Staging, layout, stage

__all__ = ["ProgressCallback", "simulate_task_sequence", "build_kitchen", "stage_units", "print_progress"]

_OPEN_CONTAINERS = ("round_container", "box_container")
_ROUND = ("round_container", "cylinder", "sphere")

ProgressCallback = Callable[[int, int, StepResult], None]
"""Called after each step with (step number from 1, number of steps, its result)."""


def print_progress(number: int, total: int, result: StepResult) -> None:
    """A progress line on stderr: ``[3/10] pour: done (4.1 s simulated)``."""
    print(f"[{number}/{total}] {result.motion}: {result.status} ({result.sim_time:.1f} s simulated)",
          file=sys.stderr, flush=True)


def stage_units(units: Sequence[FunctionalUnit], library: MotionLibrary, shapes: ShapeTable) -> Staging:
    """Resolve each unit's motion type in ``library`` (or as a process: ``boil`` -> ``heat``) and stage the sequence."""
    skills = [library.resolve(unit.motion.motion_type) or process_skill(unit.motion.motion_type) for unit in units]
    reasons = [None if skill else library.missing_reason(unit.motion.motion_type)
               for unit, skill in zip(units, skills)]
    return stage(units, skills, reasons, shapes)


def _footprint(spec: ShapeSpec) -> tuple[float, float, float]:
    """The circle a body covers on the table: its bounding box's radius, its own, and how far its frame lies outwards of its centre.

    A round body covers its own circle, inside its bounding box's (which
    leaves the hand room beside it); a spoon, laid with its handle towards
    the arm, has its frame at its tip, outwards of the middle of its
    length; other bodies' frames are at their centres.
    """
    if spec.kind == "spoon":
        return spec.footprint_radius, spec.footprint_radius, (spec.extent[0] - spec.size[0]) / 2
    return spec.footprint_radius, spec.radius if spec.kind in _ROUND else spec.footprint_radius, 0.0


def _counter_top() -> tuple[float, float, float, float]:
    """The counter's top as (x from, x to, y from, y to), metres."""
    (cx, cy, _), (hx, hy, _) = COUNTER_CENTRE, COUNTER_HALF_EXTENTS
    return (cx - hx, cx + hx, cy - hy, cy + hy)


def _lay_out(scene: KitchenScene, top: list, settings: list[SceneTask], pours: list[SceneTask],
             arcs_only: bool) -> list[tuple[float, float]] | None:
    """Table positions of the top-level placements ``top`` in that order, each poured one beside its partner."""
    order = {p.name: index for index, p in enumerate(top)}
    partners: dict[str, int] = {}
    for task in (*settings, *pours):
        if task.target in order and task.moved in order:
            first, second = sorted((task.moved, task.target), key=order.get)
            partners.setdefault(second, order[first])
    footprints = [_footprint(scene.shapes.lookup(p.label)) for p in top]
    return layout([radius for radius, _, _ in footprints], [partners.get(p.name) for p in top], _counter_top(),
                  [tight for _, tight, _ in footprints], arcs_only)


def build_kitchen(scene: KitchenScene, staging: Staging,
                  positions: Mapping[str, tuple[float, float]] | None = None) -> None:
    """Create the staged bodies in ``scene``, laid out on the table, and let them settle.

    Pour targets (and what they are set on: a pan's stove) are laid out
    first, then what is poured into them (each beside its target), then the
    rest; when they do not all fit on the arcs in front of the arm, the
    largest of each of those groups first; utensils lie with their handles
    towards the arm. ``positions`` puts named top-level
    bodies at given table positions (x, y) instead of the layout's (to move
    a target out of reach, say).
    """
    positions = dict(positions or {})
    pours = [step.task for step in staging.steps
             if isinstance(step.task, SceneTask) and step.task.skill in ("pour", "sprinkle")]
    rank = {name: 0 for task in pours for name in (task.target,)}
    settings = [step.task for step in staging.steps if isinstance(step.task, SceneTask)
                and step.task.skill == "pick-and-place" and step.task.moved in rank]
    rank.update({task.target: 0 for task in settings})  # a stove the poured-into pan is set on
    rank.update({task.moved: 1 for task in pours if task.moved not in rank})
    top = sorted((p for p in staging.placements if p.holder is None), key=lambda p: rank.get(p.name, 2))
    laid = _lay_out(scene, top, settings, pours, True)
    if laid is None:  # the arcs are full: the largest first, the rest where the counter has room
        top.sort(key=lambda p: (rank.get(p.name, 2), -_footprint(scene.shapes.lookup(p.label))[0]))
        laid = _lay_out(scene, top, settings, pours, False)
    footprints = [_footprint(scene.shapes.lookup(p.label)) for p in top]
    spots: dict[str, tuple[float, float, float]] = {}
    for p, (x, y), (_, _, shift) in zip(top, laid, footprints):
        if p.name in positions:
            x, y = positions[p.name]
            bearing = math.atan2(y, x)
        else:
            bearing = math.atan2(y, x)
            x, y = x + shift * math.cos(bearing), y + shift * math.sin(bearing)
        spots[p.name] = (x, y, bearing)
    held: dict[str, int] = {}
    for placement in staging.placements:
        if placement.by_step:
            scene.reserved.add(placement.name)
            continue
        spec = scene.shapes.lookup(placement.label)
        if placement.holder is None:
            x, y, bearing = spots[placement.name]
            yaw = bearing + math.pi if spec.role == "utensil" else 0.0
            obj = scene.add_object(placement.label, (x, y), yaw=yaw)
        elif spec.is_pourable:
            obj = scene.add_contents(placement.label, placement.holder)
        else:
            holder = scene.objects[placement.holder]
            frame = scene.pose(holder.name).position
            dx, dy = place_offset(holder.spec, held.get(holder.name, 0))
            held[holder.name] = held.get(holder.name, 0) + 1
            on_rim = holder.spec.kind in _OPEN_CONTAINERS and spec.footprint_radius > inner_radius(holder.spec)
            rest = holder.spec.extent[2] if on_rim else support_height(holder.spec)  # a lid lies on the rim
            obj = scene.add_object(placement.label, (frame[0] + dx, frame[1] + dy), frame[2] + rest + 0.002)
        if obj.name != placement.name:
            raise AssertionError(f"staged {placement.name!r} became {obj.name!r}")
    scene.settle(0.3)


def simulate_task_sequence(
    units: Iterable[FunctionalUnit],
    *,
    goal: str | None = None,
    seed: int = 0,
    frames_dir: str | Path | None = None,
    frame_every: float = 0.5,
    library: MotionLibrary | None = None,
    shapes: ShapeTable | None = None,
    positions: Mapping[str, tuple[float, float]] | None = None,
    progress: ProgressCallback | None = None,
    time_step: float = 1.0 / 100.0,
) -> SimulationRun:
    """Simulate a task sequence in the pybullet kitchen.

    Parameters
    ----------
    units : iterable of FunctionalUnit
        The task sequence in execution order (a TaskTree's ``units``).
    goal : str, optional
        What the run makes, for the report (default: the last unit's first output).
    seed : int
        Equal seeds give equal runs.
    frames_dir : path, optional
        Write PNG frames (640x480) from a fixed camera here, every ``frame_every`` simulated
        seconds, and an animated GIF of each step (``step_01.gif``, ...).
    library : MotionLibrary, optional
        The motion models (default: the library under ``motions/``).
    shapes : ShapeTable, optional
        The shape table (default: ``foonql/sim/shapes.json``).
    positions : mapping, optional
        Table positions (x, y) for named bodies, overriding the layout.
    progress : callable, optional
        Called after each step; by default a line on stderr when it is a terminal.
    time_step : float
        The fixed physics step, in seconds.

    Returns
    -------
    SimulationRun
    """
    units = list(units)
    library = default_library() if library is None else library
    shapes = load_shape_table() if shapes is None else shapes
    if progress is None and sys.stderr.isatty():
        progress = print_progress
    if goal is None:
        goal = str(units[-1].output_nodes[0]) if units and units[-1].output_nodes else "nothing"
    wall_start = time.perf_counter()
    with warnings.catch_warnings(record=True) as caught:
        warnings.simplefilter("always", UnknownShapeWarning)
        staging = stage_units(units, library, shapes)
        with KitchenScene(seed=seed, time_step=time_step, shapes=shapes) as scene:
            recorder = None
            try:
                build_kitchen(scene, staging, positions)
            except SimulationError as exc:
                unbuilt = f"the kitchen could not be built: {exc}"
            else:
                unbuilt = None
                recorder = FrameRecorder(frames_dir, frame_every) if frames_dir is not None else None
                if recorder is not None:
                    scene.observers.append(recorder)
            executor = StepExecutor(scene, library)
            results = []
            for number, staged in enumerate(staging.steps, 1):
                following = staging.steps[number] if number < len(staging.steps) else None
                results.append(executor.run(staged, following) if unbuilt is None else
                               StepResult.not_simulated(staged, unbuilt))
                if recorder is not None:
                    recorder.end_step(number)
                if progress is not None:
                    progress(number, len(staging.steps), results[-1])
            sim_time = scene.sim_time
    notes = tuple(dict.fromkeys(str(w.message) for w in caught if issubclass(w.category, UnknownShapeWarning)))
    for note in notes:
        warnings.warn(note, UnknownShapeWarning, stacklevel=2)
    frames = tuple(str(path) for path in (*recorder.written, *recorder.animations)) if recorder is not None else ()
    return SimulationRun(goal, tuple(results), sim_time, time.perf_counter() - wall_start, seed, notes, frames)
