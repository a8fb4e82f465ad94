"""Flipping an object over and peeling its skin: the skills, their effects and their checks.

Neither ``flip`` nor ``peel`` has a motion model of its own; both move by the
pick-and-place model (:data:`foonql.sim.processes.MODEL_OF`).

- flip: the hand takes the object (a pancake in its pan) from above, lifts
  it, rolls it :data:`FLIP_ROLL` about a horizontal axis on the way (the
  hand ends under it, pointing up) and lets it fall from
  :data:`FLIP_DROP` over the target's support, face down.
  :func:`finish_flip` lets go and checks the effect by orientation: the
  object's up axis must have turned at least :data:`FLIPPED_ANGLE` from
  where it pointed before the step, and the object must rest in or on its
  target (:func:`foonql.sim.outcomes.check_placed`). The spatula a FOON
  unit names is not used: the gripper turns the object.
- peel: the object's skin is made of :data:`SKIN_PIECES` thin strips on its
  top, each held to it by a fixed constraint (:func:`add_skin`); a strip
  comes off only when the hand takes it (:func:`peel_skin`), and is then
  carried, as a lid is taken off, to the clearest spot beside the object on
  the counter. Done when every strip lies off the object on the table, at
  rest, and the object itself stayed where it was (within
  :data:`PEELED_STILL`): a hand that never takes a strip, or puts it back
  on the object, fails.
"""

from __future__ import annotations

import math
from dataclasses import replace
from typing import TYPE_CHECKING

import numpy as np
import pybullet as pb

from foonql.motion.demonstrations import minimum_jerk
from foonql.sim.bodies import create_body
from foonql.sim.outcomes import STILL_SPEED, Outcome, check_placed
from foonql.sim.scene import KitchenScene, SceneObject
from foonql.sim.shapes import ShapeSpec

if TYPE_CHECKING:
    from foonql.sim.executor import StepExecutor
    from foonql.sim.report import StepResult
    from foonql.sim.robot import Pose
    from foonql.sim.staging import SceneTask, StagedStep

__all__ = ["FLIP_ROLL", "FLIP_DROP", "FLIP_CLEARANCE", "FLIP_EVERY", "FLIPPED_ANGLE", "SKIN_PIECES", "SKIN_THICKNESS",
           "PEELED_STILL", "flip_constraints", "finish_flip", "check_flipped", "add_skin", "peel_skin"]

FLIP_ROLL = 0.97 * math.pi
"""How far (rad) a flip rolls the object about the task frame's x axis (a horizontal axis)."""
FLIP_DROP = 0.25
"""Metres over the target's support from which a flipped object falls (an upturned hand reaches no lower)."""
FLIP_CLEARANCE = 0.05
"""Metres a flipped object keeps over the target's rim, plus its own radius, while it turns."""
FLIP_EVERY = 10
"""A flip's path is constrained every this many samples."""
FLIPPED_ANGLE = math.radians(150)
"""Least angle between the object's up axis before and after a flip."""
SKIN_PIECES = 2
"""Strips of skin made on an object to peel."""
SKIN_THICKNESS = 0.004
"""Thickness (m) of a strip of skin."""
SKIN_COLOUR_SHADE = 0.6
"""A strip of skin is the object's colour darkened by this factor."""
PEELED_STILL = 0.03
"""Metres a peeled object may move while its skin is taken off."""


def flip_constraints(first: np.ndarray, moved: ShapeSpec, target: ShapeSpec, centre: np.ndarray,
                     support: float) -> dict[int, dict[str, float]]:
    """A flip's key constraints: lifted level, carried over the target, rolled half way round, dropped face down.

    ``first`` is the pick-and-place trajectory of the object's frame (the
    bottom centre of its box, level, at the origin of the task frame);
    ``centre`` is the target's frame and ``support`` the height things rest
    at in it (task frame). Every :data:`FLIP_EVERY` samples the frame is
    constrained on a minimum-jerk profile: up by a third of the motion to
    where its frame, once upturned (on its top), is :data:`FLIP_DROP` over
    the support (or, if higher, :data:`FLIP_CLEARANCE` plus its own radius
    over the target's rim), over the target's centre by half way, its roll
    (phi, about the task frame's horizontal x axis) from 0 there to
    :data:`FLIP_ROLL` by two thirds; held there to the end, from where it
    falls face down.
    """
    last = len(first)
    rim = centre[2] + target.extent[2]
    drop = np.array([centre[0], centre[1], support + moved.extent[2] + FLIP_DROP])
    high = max(rim + moved.footprint_radius + FLIP_CLEARANCE, float(drop[2]))
    over = np.array([centre[0], centre[1], high])
    stages = [(1, np.zeros(3), 0.0), (last // 3, np.array([0.0, 0.0, high]), 0.0), (last // 2, over, 0.0),
              (2 * last // 3, over, FLIP_ROLL), (last, drop, FLIP_ROLL)]
    constraints = {}
    for (t0, p0, r0), (t1, p1, r1) in zip(stages, stages[1:]):
        for t in range(t0 + FLIP_EVERY if t0 == 1 else t0, t1 + 1, FLIP_EVERY):
            share = float(minimum_jerk(np.array((t - t0) / (t1 - t0))))
            x, y, z = p0 + share * (p1 - p0)
            constraints[t] = {"x": float(x), "y": float(y), "z": float(z), "phi": float(r0 + share * (r1 - r0))}
    constraints[last] = {"x": float(drop[0]), "y": float(drop[1]), "z": float(drop[2]), "phi": FLIP_ROLL}
    return constraints


def _up(orientation: tuple) -> np.ndarray:
    return np.array(pb.getMatrixFromQuaternion(orientation)).reshape(3, 3)[:, 2]


def check_flipped(scene: KitchenScene, name: str, target: str, before: Pose) -> Outcome:
    """Has ``name`` turned over (its up axis :data:`FLIPPED_ANGLE` from ``before``'s) and does it rest on ``target``?"""
    turned = math.degrees(math.acos(float(np.clip(_up(before.orientation) @ _up(scene.pose(name).orientation),
                                                  -1.0, 1.0))))
    placed = check_placed(scene, name, target)
    figures = {"turned_deg": round(turned, 1), **placed.measurements}
    if turned < math.degrees(FLIPPED_ANGLE):
        return Outcome(False, figures, f"the object turned {turned:.0f} degrees, under the "
                                       f"{math.degrees(FLIPPED_ANGLE):.0f} of a flip")
    return Outcome(placed.done, figures, placed.cause)


def finish_flip(executor: StepExecutor, task: SceneTask, before: Pose) -> Outcome:
    """Let the flipped object fall from the upturned hand, move the hand clear, and check the flip."""
    scene, arm = executor.scene, executor.arm
    body = arm.release()
    scene.settle_until_still(task.moved, STILL_SPEED, 0.8, at_most=2.0)
    hand = arm.hand_pose()
    executor.follow(executor.line_poses(type(hand)((hand.position[0], hand.position[1], hand.position[2] + 0.1),
                                                   hand.orientation)))
    if body is not None:
        arm.set_collisions(body, True)
    return check_flipped(scene, task.moved, task.target, before)


def add_skin(scene: KitchenScene, name: str) -> dict[str, int]:
    """Make :data:`SKIN_PIECES` strips of skin on the top of object ``name``, each held to it; return strip -> constraint.

    The strips lie side by side across the top of its bounding box (80% of
    its length, each 80% of its share of the width), darker than it, and a
    fixed constraint holds each where it lies.
    """
    obj = scene.objects[name]
    low, high = (np.array(corner) for corner in pb.getAABB(obj.body, physicsClientId=scene.client))
    yaw = pb.getEulerFromQuaternion(scene.pose(name).orientation)[2]
    length, width = 0.8 * (high[0] - low[0]), 0.8 * (high[1] - low[1]) / SKIN_PIECES
    colour = (*(SKIN_COLOUR_SHADE * c for c in obj.spec.colour[:3]), 1.0)
    mass = max(0.002, 0.05 * obj.spec.mass / SKIN_PIECES)
    frame = pb.getBasePositionAndOrientation(obj.body, physicsClientId=scene.client)
    held = {}
    for k in range(SKIN_PIECES):
        spec = ShapeSpec(f"{obj.label} skin", "box", "ingredient", mass, colour,
                         size=(float(length), float(width), SKIN_THICKNESS), friction=0.9)
        y = low[1] + (high[1] - low[1]) * (k + 0.5) / SKIN_PIECES
        spot = ((low[0] + high[0]) / 2, float(y), float(high[2]) + 0.0005)
        body = create_body(spec, spot, scene.client, yaw=yaw)
        strip = f"{name} skin {k + 1}"
        scene.objects[strip] = SceneObject(strip, spec.label, spec, body=body)
        place = pb.getBasePositionAndOrientation(body, physicsClientId=scene.client)
        inverse = pb.invertTransform(*frame)
        relative = pb.multiplyTransforms(inverse[0], inverse[1], place[0], place[1])
        held[strip] = pb.createConstraint(obj.body, -1, body, -1, pb.JOINT_FIXED, [0, 0, 0],
                                          parentFramePosition=relative[0], childFramePosition=[0, 0, 0],
                                          parentFrameOrientation=relative[1], physicsClientId=scene.client)
    return held


def peel_skin(executor: StepExecutor, staged: StagedStep, task: SceneTask) -> StepResult:
    """Peel ``task.moved`` (an object in pieces: its first piece): make its skin (:func:`add_skin`), take each strip off.

    A strip's constraint is removed when the hand takes it (the skin gives
    way to the grip, not before). Returns the step's result: done when
    every strip is off the object on the table and the object moved under
    :data:`PEELED_STILL`.
    """
    from foonql.sim.report import StepResult

    scene, arm, peeled = executor.scene, executor.arm, task.moved
    start, where = scene.sim_time, np.array(scene.pose(peeled).position)
    held = add_skin(scene, peeled)
    by_body = {scene.objects[strip].body: strip for strip in held}
    grasp = arm.grasp

    def pulled(body: int) -> None:  # the grip tears the strip off the object
        if body in by_body and by_body[body] in held:
            pb.removeConstraint(held.pop(by_body[body]), physicsClientId=scene.client)
        grasp(body)

    arm.grasp = pulled
    try:
        results = [executor.run(replace(staged, task=replace(task, skill="uncover", moved=strip, target=peeled)))
                   for strip in list(held)]
    finally:
        del arm.grasp
    moved = float(np.linalg.norm(np.array(scene.pose(peeled).position) - where))
    off = sum(result.status == "done" for result in results)
    figures = {"skin_pieces": len(results), "pieces_off": off, "still_attached": len(held),
               "object_moved_m": round(moved, 4),
               "path_error_m": max((r.measurements.get("path_error_m", 0.0) for r in results), default=0.0)}
    failed = next((result for result in results if result.status != "done"), None)
    cause = None if failed is None else f"skin piece {results.index(failed) + 1}: {failed.reason}"
    if cause is None and moved > PEELED_STILL:
        cause = f"the object moved {moved:.3f} m while it was peeled (at most {PEELED_STILL} m)"
    return StepResult(staged.unit.motion.motion_type, staged.objects, "done" if cause is None else "failed",
                      figures, scene.sim_time - start, "peel", cause)
