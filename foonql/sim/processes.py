"""Kitchen processes with no demonstrated motion: switching an appliance on or off, heating, blending, brewing.

FOON units such as ``turn on``, ``boil``, ``heat``, ``cook`` or ``simmer``
have no motion model (nothing is moved along a demonstrated path); the
kitchen still executes them, each with a physical effect and a check of it:

- ``switch on`` / ``switch off`` (:data:`PROCESSES` maps the labels): the
  hand presses the appliance's switch, on its top 3 cm in from a corner
  (the nearest the arm it reaches), 1 cm down into it; the appliance's heat state changes
  only when the hand touched it (pybullet's contact points), and the step
  is done only then;
- ``heat`` (boil, heat, cook, simmer, fry, ...): the container's contents
  warm by a lumped model, ``C dT/dt = P - h (T - T_room)``, with the
  burner's power :data:`BURNER_POWER` only while the heat source is on and
  the container stands on it (a kettle is its own source), ``C`` the heat
  capacity of the contents (:data:`CONTENTS_HEAT`) and of the container
  (:data:`CONTAINER_HEAT`); the physics runs meanwhile, in 0.1 s steps, until
  the temperature the output state asks for (:data:`STATE_TEMPERATURES`:
  boiling 100 C, hot 60 C, cooked 90 C, ...) is reached or
  :data:`LONGEST_HEATING` has passed. The step is done when it is reached;
  a container holding none of its contents (they were never poured in)
  fails, as does one off its source or on a source that is off. A
  refrigerator (:data:`COOLERS`, always on) cools the same way (``chill``:
  down to 5 C, drawing :data:`COOLING_POWER`);
- ``blend``: the hand presses the blender's button; its blade swirls the
  pieces in a jar standing on it (:func:`blend_contents`);
- ``brew``: a tea bag steeps in the cup's liquid, which must still be hot
  (:func:`brew_contents`; a pour carries its source's temperature,
  :func:`mix_temperature`).
"""

from __future__ import annotations

import math
from dataclasses import replace
from typing import TYPE_CHECKING

import numpy as np
import pybullet as pb

from foonql.model import normalize_label
from foonql.sim.outcomes import Outcome, inside_container
from foonql.sim.robot import HAND_DOWN, REACH_TOLERANCE, Pose
from foonql.sim.scene import KitchenScene

if TYPE_CHECKING:
    from foonql.sim.executor import StepExecutor
    from foonql.sim.staging import SceneTask

__all__ = [
    "PROCESSES",
    "PROCESS_SKILLS",
    "LID_SKILLS",
    "MODEL_OF",
    "STATE_TEMPERATURES",
    "ROOM_TEMPERATURE",
    "BURNER_POWER",
    "COOLERS",
    "COOLING_POWER",
    "CONTENTS_HEAT",
    "CONTAINER_HEAT",
    "LONGEST_HEATING",
    "PRESS_DEPTH",
    "target_temperature",
    "process_skill",
    "BLEND_SECONDS",
    "BLADE_SPEED",
    "BLENDED_KEPT",
    "BREW_SECONDS",
    "press_switch",
    "heat_contents",
    "blend_contents",
    "brew_contents",
    "mix_temperature",
]

PROCESSES = {
    "turn on": "switch on", "switch on": "switch on", "turn off": "switch off", "switch off": "switch off",
    "boil": "heat", "heat": "heat", "cook": "heat", "simmer": "heat", "fry": "heat", "bake": "heat",
    "toast": "heat", "warm": "heat", "melt": "heat", "reheat": "heat", "chill": "heat", "cool": "heat",
    "refrigerate": "heat", "freeze": "heat",
    "crack": "crack", "break": "crack", "squeeze": "squeeze", "mash": "mash",
    "cover": "cover", "put on lid": "cover", "uncover": "uncover", "remove lid": "uncover", "take off lid": "uncover",
    "take out": "uncover", "attach": "cover", "detach": "uncover", "blend": "blend", "puree": "blend",
    "brew": "brew", "steep": "brew",
}
"""FOON motion labels without a motion model of their own the kitchen executes, by skill.

``cover`` and ``uncover`` move a lid, ``crack`` an egg over a bowl and
``squeeze`` a fruit over a container, by the pick-and-place model
(:data:`MODEL_OF`); the others are processes
(:data:`PROCESS_SKILLS`).
"""

PROCESS_SKILLS = ("switch on", "switch off", "heat", "blend", "brew")
LID_SKILLS = ("cover", "uncover")
MODEL_OF = {"cover": "pick-and-place", "uncover": "pick-and-place", "crack": "pick-and-place",
            "squeeze": "pick-and-place", "mash": "chop"}
"""The motion model a skill without one of its own moves by."""

STATE_TEMPERATURES = {"boiling": 100.0, "boiled": 100.0, "cooked": 90.0, "partly cooked": 70.0, "fried": 120.0,
                      "hot": 60.0, "heated": 50.0, "warm": 40.0, "melted": 35.0, "toasted": 150.0,
                      "baked": 150.0, "simmered": 90.0, "chilled": 5.0, "cold": 5.0, "cooled": 10.0,
                      "frozen": -18.0}
"""The temperature (C) contents must reach for each output state a heating can give them."""

ROOM_TEMPERATURE = 20.0
HOT_COLOUR = (0.75, 0.2, 0.1, 1.0)
"""An appliance switched on is drawn in this colour (its own when off)."""
BURNER_POWER = 1500.0
"""Watts a switched-on burner (or kettle) puts into what stands on it."""
COOLERS = ("refrigerator", "freezer")
"""Appliances that cool what stands on or in them; they are always on."""
COOLING_POWER = 300.0
"""Watts a refrigerator draws out of what stands in it."""
CONTENTS_HEAT = 4000.0
"""Specific heat (J/(kg K)) of food contents (about water's)."""
CONTAINER_HEAT = 500.0
"""Specific heat (J/(kg K)) of a container (about steel's)."""
HEAT_LOSS = 0.5
"""Watts lost to the room per kelvin over room temperature."""
LONGEST_HEATING = 240.0
"""Simulated seconds a heating waits at most for its temperature."""

BLEND_SECONDS = 3.0
"""Simulated seconds a blender's motor runs once its button is pressed."""
BLADE_SPEED = 0.4
"""Speed (m/s) at which a running blender's blade swirls the pieces in its jar, about the jar's axis."""
BLENDED_KEPT = 0.8
"""Fraction of a blended jar's pieces that must still be in it."""

BREW_SECONDS = 10.0
"""Simulated seconds a tea bag steeps (the contents cool meanwhile by the heat model's loss)."""
BREWED_COLOUR = (0.55, 0.3, 0.1, 1.0)
"""The colour of water a tea bag has steeped in."""

_DEFAULT_TARGET = 60.0
_SWITCH_INSET = 0.03
PRESS_DEPTH = 0.01
"""Metres the hand pushes down into a switch."""
_PRESS_SPEED = 0.1


def target_temperature(task: SceneTask) -> tuple[float, str]:
    """The temperature the unit's outputs ask of the heated contents, and the state that asks it (the highest)."""
    found = [(STATE_TEMPERATURES[state], state) for _, states in task.outputs for state in states
             if state in STATE_TEMPERATURES]
    return max(found, default=(_DEFAULT_TARGET, "heated"))


def process_skill(motion: str) -> str | None:
    """The process skill of FOON motion label ``motion`` (``boil`` -> ``heat``), or None."""
    return PROCESSES.get(normalize_label(motion))


def _switch_points(scene: KitchenScene, name: str) -> list[tuple[tuple[float, float, float], float]]:
    """Where an appliance's switch may be pressed, nearest the arm first, and the hand's heading at each.

    The points are on the appliance's top, :data:`_SWITCH_INSET` in from both
    edges at each corner (clear of a pot standing in the middle); the hand's
    long side lies across the line from the middle to the point.
    """
    low, high = (np.array(corner) for corner in pb.getAABB(scene.objects[name].body, physicsClientId=scene.client))
    centre = (low + high) / 2
    points = []
    for cx in (low[0], high[0]):
        for cy in (low[1], high[1]):
            corner = np.array([cx, cy])
            x, y = corner + np.sign(centre[:2] - corner) * _SWITCH_INSET
            points.append(((float(x), float(y), float(high[2])), math.atan2(y - centre[1], x - centre[0])))
    return sorted(points, key=lambda point: math.hypot(*point[0][:2]))


def press_switch(executor: StepExecutor, task: SceneTask, on: bool | None = None) -> Outcome:
    """Press the switch of appliance ``task.moved`` (:data:`PRESS_DEPTH` into its top); set its state if touched.

    The state becomes ``on`` (by default: whether the task is a switch on).
    """
    scene, arm, depth = executor.scene, executor.arm, PRESS_DEPTH
    best = None
    for (x, y, top), heading in _switch_points(scene, task.moved):
        hand = tuple(pb.multiplyTransforms((0, 0, 0), pb.getQuaternionFromEuler((0.0, 0.0, heading)), (0, 0, 0),
                                           HAND_DOWN)[1])
        over, into = Pose((x, y, top + 0.08), hand), Pose((x, y, top - depth), hand)
        miss, _ = arm.reach([over, into])
        best = min(best or (miss, over, into), (miss, over, into), key=lambda choice: choice[0])
        if miss <= REACH_TOLERANCE:
            break
    miss, over, into = best
    if miss > REACH_TOLERANCE:
        return Outcome(False, {"reach_miss_m": round(miss, 4)},
                       f"out of reach: every switch point of {task.moved!r} is missed, the best by {miss:.3f} m")
    executor.move_to(over)
    body = scene.objects[task.moved].body
    touched = False
    for pose in executor.line_poses(into, _PRESS_SPEED):
        executor.follow([pose])
        touched = touched or bool(pb.getContactPoints(arm.body, body, physicsClientId=scene.client))
    executor.follow(executor.line_poses(over))
    on = task.skill == "switch on" if on is None else on
    if touched:
        scene.heat_on[task.moved] = on
        colour = HOT_COLOUR if on else scene.objects[task.moved].spec.colour
        pb.changeVisualShape(body, -1, rgbaColor=list(colour), physicsClientId=scene.client)
    return Outcome.judged(touched, {"pressed": touched, "appliance_on": scene.heat_on.get(task.moved, False),
                                    "reach_miss_m": round(miss, 4)},
                          f"the hand never touched the switch of {task.moved!r}")


def _stands_on(scene: KitchenScene, item: str, support: str) -> bool:
    """Does body ``item`` stand on body ``support`` (its bottom within 1.5 cm of the top, its centre over it)?"""
    low, high = pb.getAABB(scene.objects[support].body, physicsClientId=scene.client)
    item_low, item_high = pb.getAABB(scene.objects[item].body, physicsClientId=scene.client)
    x, y = (item_low[0] + item_high[0]) / 2, (item_low[1] + item_high[1]) / 2
    return low[0] <= x <= high[0] and low[1] <= y <= high[1] and abs(item_low[2] - high[2]) <= 0.015


def _contents_inside(scene: KitchenScene, task: SceneTask) -> tuple[int, float]:
    """How many pieces of ``task.contents`` are inside the container ``task.target``, and their mass (kg)."""
    bodies = [body for name in task.contents for body in scene.bodies(name)]
    if not bodies:
        return 0, 0.0
    points = np.array([pb.getBasePositionAndOrientation(body, physicsClientId=scene.client)[0] for body in bodies])
    inside = inside_container(scene, task.target, points, margin=0.02)
    mass = sum(pb.getDynamicsInfo(body, -1, physicsClientId=scene.client)[0]
               for body, there in zip(bodies, inside) if there)
    return int(inside.sum()), float(mass)


def heat_contents(scene: KitchenScene, task: SceneTask) -> Outcome:
    """Heat container ``task.target`` on source ``task.moved`` until its contents reach the output state's temperature.

    A source among :data:`COOLERS` (always on) cools them instead, by
    :data:`COOLING_POWER`, down to the state's temperature (chilled 5 C).
    """
    goal, state = target_temperature(task)
    source, container = task.moved, task.target
    cooler = scene.objects[source].label in COOLERS
    powered = cooler or scene.heat_on.get(source, False)
    standing = source == container or _stands_on(scene, container, source)
    pieces, mass = _contents_inside(scene, task)
    capacity = mass * CONTENTS_HEAT + scene.objects[task.target].spec.mass * CONTAINER_HEAT
    temperature = scene.temperatures.get(container, ROOM_TEMPERATURE)
    power = (-COOLING_POWER if cooler else BURNER_POWER) if powered and standing else 0.0
    sign = -1.0 if cooler else 1.0  # which way the temperature must go
    waited = 0.0
    while sign * (goal - temperature) > 0 and waited < LONGEST_HEATING and (power != 0.0 or waited == 0.0):
        scene.settle(0.1)
        waited += 0.1
        temperature += 0.1 * (power - HEAT_LOSS * (temperature - ROOM_TEMPERATURE)) / capacity
    scene.temperatures[container] = temperature
    figures = {"temperature_c": round(temperature, 1), "target_c": goal, "heated_s": round(waited, 1),
               "source_on": powered, "on_source": standing, "pieces": pieces}
    if not pieces:
        return Outcome(False, figures, f"{container!r} holds none of {', '.join(task.contents) or 'its contents'}")
    if not powered:
        return Outcome(False, figures, f"the heat source {source!r} is off")
    if not standing:
        return Outcome(False, figures, f"{container!r} does not stand on {source!r}")
    return Outcome.judged(sign * (temperature - goal) >= -1e-6, figures,
                          f"the contents reached {temperature:.0f} C, {'over' if cooler else 'under'} the "
                          f"{goal:.0f} C of {state!r}")


def blend_contents(executor: StepExecutor, task: SceneTask) -> Outcome:
    """Press blender ``task.moved``'s button; while its motor runs, the blade swirls the pieces in jar ``task.target``.

    The blade drives only a jar standing on the blender: for
    :data:`BLEND_SECONDS` each piece inside it is given a velocity of
    :data:`BLADE_SPEED` about the jar's axis, as a
    spinning blade would. Done when the button was pressed, the jar stands
    on the blender, its pieces moved (median displacement in the jar's frame
    at least :data:`foonql.sim.outcomes.MIN_CONTENTS_MOTION`) and at least
    :data:`BLENDED_KEPT` of them are still inside it; an empty jar fails.
    """
    from foonql.sim.outcomes import MIN_CONTENTS_MOTION, piece_positions, to_local

    scene, jar = executor.scene, task.target
    pressed = press_switch(executor, task, on=True)
    standing = _stands_on(scene, jar, task.moved)
    frame = scene.pose(jar)
    bodies = [body for name in task.contents for body in scene.bodies(name)]
    before = piece_positions(scene, task.contents)
    inside = inside_container(scene, jar, before, margin=0.02) if len(before) else np.zeros(0, bool)
    driving = pressed.done and standing
    axis = np.array(frame.position)
    for _ in range(round(BLEND_SECONDS / scene.time_step) if driving else 1):
        if driving:
            for body, held in zip(bodies, inside):
                if held:
                    position = np.array(pb.getBasePositionAndOrientation(body, physicsClientId=scene.client)[0])
                    radial = position[:2] - axis[:2]
                    tangent = np.array([-radial[1], radial[0]]) / max(float(np.linalg.norm(radial)), 1e-3)
                    pb.resetBaseVelocity(body, [*(BLADE_SPEED * tangent), 0.0], [0, 0, 0],
                                         physicsClientId=scene.client)
        scene.step()
    scene.heat_on[task.moved] = False
    scene.settle(0.5)
    after = piece_positions(scene, task.contents)
    local_before, local_after = to_local(frame, before[inside]), to_local(scene.pose(jar), after[inside])
    moved = float(np.median(np.linalg.norm(local_after - local_before, axis=1))) if inside.any() else 0.0
    kept = int(inside_container(scene, jar, after[inside], margin=0.02).sum()) if inside.any() else 0
    figures = {"pressed": pressed.done, "on_blender": standing, "pieces": int(inside.sum()),
               "contents_moved_m": round(moved, 4), "still_inside": kept, **pressed.measurements}
    if not pressed.done:
        return Outcome(False, figures, pressed.cause)
    if not standing:
        return Outcome(False, figures, f"{jar!r} does not stand on {task.moved!r}")
    if not inside.any():
        return Outcome(False, figures, f"{jar!r} is empty: nothing to blend")
    if kept < BLENDED_KEPT * inside.sum():
        return Outcome(False, figures, f"under {BLENDED_KEPT:.0%} of the pieces stayed in {jar!r}")
    return Outcome.judged(moved >= MIN_CONTENTS_MOTION, figures, f"the contents moved under {MIN_CONTENTS_MOTION} m")


def mix_temperature(scene: KitchenScene, source: str, target: str, poured: int) -> None:
    """After ``poured`` pieces from ``source`` landed in ``target``, its temperature is their mix by piece count.

    Only a source with a temperature of its own (heated, cooled) changes
    the target's; the pieces already in the target count at its own.
    """
    if source not in scene.temperatures or not poured:
        return
    spheres = [body for obj in scene.objects.values() if obj.body is None and not obj.pieces for body in obj.spheres]
    points = np.array([pb.getBasePositionAndOrientation(b, physicsClientId=scene.client)[0] for b in spheres])
    inside = int(inside_container(scene, target, points, margin=0.02).sum()) if len(points) else poured
    already = max(0, inside - poured)
    mixed = (poured * scene.temperatures[source]
             + already * scene.temperatures.get(target, ROOM_TEMPERATURE)) / (poured + already)
    scene.temperatures[target] = mixed


def brew_contents(scene: KitchenScene, task: SceneTask) -> Outcome:
    """Steep the rigid items (a tea bag) in the liquid of container ``task.target`` for :data:`BREW_SECONDS`.

    Done when every rigid item lies inside the container, some of the
    liquid's pieces are in it, and the liquid is still as hot as the output
    state asks (hot: 60 C) after steeping (it cools by the heat model's
    loss meanwhile); the liquid then takes :data:`BREWED_COLOUR`.
    """
    goal, state = target_temperature(task)
    cup = task.target
    items = [name for name in task.contents if scene.objects[name].body is not None]
    liquids = tuple(name for name in task.contents if scene.objects[name].body is None)
    points = np.array([scene.pose(name).position for name in items]).reshape(-1, 3)
    soaking = int(inside_container(scene, cup, points, margin=0.0).sum())
    pieces, mass = _contents_inside(scene, replace(task, contents=liquids))
    capacity = mass * CONTENTS_HEAT + scene.objects[cup].spec.mass * CONTAINER_HEAT
    temperature = scene.temperatures.get(cup, ROOM_TEMPERATURE)
    for _ in range(round(BREW_SECONDS / 0.1)):
        scene.settle(0.1)
        temperature -= 0.1 * HEAT_LOSS * (temperature - ROOM_TEMPERATURE) / max(capacity, 1e-6)
    scene.temperatures[cup] = temperature
    figures = {"temperature_c": round(temperature, 1), "target_c": goal, "items_in": soaking,
               "items": len(items), "pieces": pieces}
    if not items or soaking < len(items):
        return Outcome(False, figures, f"nothing to steep lies in {cup!r}")
    if not pieces:
        return Outcome(False, figures, f"{cup!r} holds none of {', '.join(liquids) or 'its liquid'}")
    done = temperature >= goal - 1e-6
    if done:
        for body in (body for name in liquids for body in scene.bodies(name)):
            pb.changeVisualShape(body, -1, rgbaColor=list(BREWED_COLOUR), physicsClientId=scene.client)
    return Outcome.judged(done, figures, f"the liquid is at {temperature:.0f} C, under the {goal:.0f} C of {state!r}")
