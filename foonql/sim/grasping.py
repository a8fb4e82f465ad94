"""Grasp candidates: how the hand may hold the moved body, and where its motion may start.

:class:`GraspPlanner` lists, best first, the grasps a step may use (a
:class:`Grasp`: the frame the body is held in, the hand in it, the motion's
frame in the body, and where that frame is carried before the motion). The
executor checks each by inverse kinematics and drives the first the arm
reaches (:meth:`foonql.sim.executor.StepExecutor`).
"""

from __future__ import annotations

import math
from dataclasses import dataclass

import pybullet as pb

from foonql.sim.bodies import grasp_offset
from foonql.sim.robot import HAND_DOWN, Pose
from foonql.sim.scene import KitchenScene
from foonql.sim.shapes import ShapeSpec
from foonql.sim.skills import SIDE_GRASP, TOOL_ELEVATION
from foonql.sim.staging import SceneTask

__all__ = ["TOOL_SKILLS", "TOOL_LIFT", "Grasp", "GraspPlanner", "hand_across", "tool_tilt"]

TOOL_SKILLS = ("stir", "mix", "scoop", "chop", "mash", "spread")
"""Skills whose moved body is a tool held at its handle and lifted over its target first."""
TOOL_LIFT = {"stir": 0.12, "mix": 0.12, "scoop": 0.01, "chop": 0.06, "mash": 0.06, "spread": 0.04}
"""Metres over the target's top a tool is lifted to before its motion."""
_HAND_TURN = -math.pi / 2
_POUR_TURNS = tuple(math.radians(a) for a in (0, 45, -45, 90, -90, 135, -135, 180))
_POUR_LIFT = 0.02
_POUR_GAP = 0.03
_SPOON_POUR_BACK = 0.06
_SPOON_CARRY_TILT = math.radians(12)
_TOOL_SWINGS = tuple(math.radians(a) for a in (0, 45, -45, 90, -90))
_ROUND = ("round_container", "cylinder", "sphere")


@dataclass(frozen=True, slots=True)
class Grasp:
    """A way to hold the moved body and where its motion starts.

    ``start`` is the frame the body is grasped in, ``hand_in_frame`` the
    hand in that frame, ``frame_in_body`` the motion's frame in the body;
    ``lift``, when given, is where that frame is carried before the motion
    starts (a tool over its container, a container to another side of its
    target), else the motion starts where the body is.
    """

    start: Pose
    hand_in_frame: Pose
    frame_in_body: Pose
    lift: Pose | None = None


def _turned(orientation: tuple, turn: float) -> tuple:
    """``orientation`` turned by ``turn`` rad about its own z axis (the hand's approach)."""
    return tuple(pb.multiplyTransforms((0, 0, 0), orientation, (0, 0, 0),
                                       pb.getQuaternionFromEuler((0.0, 0.0, turn)))[1])


def hand_across(wall: int) -> tuple[float, float, float, float]:
    """The hand's orientation, in the object's frame, for a grasp on the wall facing ``wall`` * y.

    ``wall`` is -1 (the hand points along +y) or +1 (along -y). The fingers
    close horizontally, which keeps the Panda's sixth joint clear of its limit.
    """
    pointing = pb.getQuaternionFromEuler((wall * math.pi / 2, 0.0, 0.0))
    return tuple(pb.multiplyTransforms((0, 0, 0), pointing, (0, 0, 0),
                                       pb.getQuaternionFromEuler((0.0, 0.0, _HAND_TURN * wall)))[1])


def tool_tilt(skill: str) -> Pose:
    """The tool in its task frame: its handle raised by :data:`TOOL_ELEVATION`.

    The task frame sits at the tool's tip and is level at the start. For
    stir and mix the handle points along the frame's -x, so the
    demonstrations' tilt about the frame's y (positive theta) raises it
    further, steep in the container; for scoop along +x, so the same tilt
    levels the bowl as it comes up with its load. A knife stands on its
    edge, its handle along -x: its strokes (which advance along y) cut
    planes across the object.
    """
    elevation, turn = TOOL_ELEVATION[skill], (0.0 if skill in ("scoop", "spread") else math.pi)
    return Pose((0.0, 0.0, 0.0), tuple(pb.getQuaternionFromEuler((0.0, -elevation, turn))))



class GraspPlanner:
    """The grasp candidates of the steps run in ``scene``."""

    def __init__(self, scene: KitchenScene):
        self.scene = scene

    def grasps(self, task: SceneTask, pose: Pose) -> list[Grasp]:
        """The grasps to try on the moved body at ``pose``, best first.

        Pour and sprinkle run in a task frame turned about the vertical so
        that its +x (the demonstrations' pouring direction) points from the
        container to the target; a round container is the same body in any
        such frame. The hand holds it on the frame's -y or +y wall, pointing
        across it, so that the pour's tilt about y turns only the wrist:
        first on the wall from which the hand points most nearly away from
        the arm's base, then on the other. The container is lifted and carried
        over the counter (clear of what stands there) to just beside its
        target (their footprints :data:`_POUR_GAP` apart), first on the side
        it stands on, then round the target by each of :data:`_POUR_TURNS`,
        so the pour's own motion sweeps little of the counter.
        Other skills hold the body from above, the hand turned 0 or 180
        degrees about its approach, then 90 degrees either way (a tool only
        when it is round; the grasp is a fixed constraint, so a wide body
        is held across too, where its palm clears a neighbour):
        a tool in its own frame, lifted over its container, its heading as it
        lay, then turned by each of :data:`_TOOL_SWINGS`; anything else at
        the top of its bounding box (:meth:`upright`).
        """
        spec = self.scene.objects[task.moved].spec
        if task.skill not in SIDE_GRASP:
            tool = task.skill in TOOL_SKILLS
            frame_in_body = tool_tilt(task.skill).inverse() if tool else Pose((0.0, 0.0, 0.0))
            turns = (0.0, math.pi, math.pi / 2, -math.pi / 2) if spec.kind in _ROUND or not tool else (0.0, math.pi)
            if not tool:
                frame, height = self.upright(task.moved)
                return [Grasp(frame, Pose((0.0, 0.0, height), _turned(HAND_DOWN, turn)), pose.inverse().compose(frame))
                        for turn in turns]
            hands = [Pose(grasp_offset(spec, False), _turned(HAND_DOWN, turn)) for turn in turns]
            held = pose.compose(frame_in_body)
            return [Grasp(pose, hand, frame_in_body, self.lifted(task, held, swing))
                    for swing in _TOOL_SWINGS for hand in hands]
        target = self.scene.pose(task.target).position
        if spec.role == "utensil":
            return self.spoon_pours(task, pose, spec)
        away = (pose.position[0] - target[0], pose.position[1] - target[1])
        bearing, distance = math.atan2(away[1], away[0]), math.hypot(*away)
        beside = min(distance, spec.footprint_radius + self.scene.objects[task.target].spec.footprint_radius
                     + _POUR_GAP)
        outwards = math.atan2(pose.position[1], pose.position[0])
        grasps = []
        for turn in _POUR_TURNS:
            side = bearing + turn
            spot = (target[0] + beside * math.cos(side), target[1] + beside * math.sin(side),
                    pose.position[2] + _POUR_LIFT)
            heading = side + math.pi
            frame = Pose(spot, tuple(pb.getQuaternionFromEuler((0.0, 0.0, heading))))
            here = Pose(pose.position, frame.orientation)
            first = -1 if math.cos(heading + math.pi / 2 - outwards) >= 0.0 else 1
            x, y, z = grasp_offset(spec, True)
            grasps += [Grasp(here, Pose((x, -wall * y, z), hand_across(wall)), pose.inverse().compose(here),
                             frame) for wall in (first, -first)]
        return grasps

    def spoon_pours(self, task: SceneTask, pose: Pose, spec: ShapeSpec) -> list[Grasp]:
        """Grasps for pouring from a spoon: held from above at its handle, carried level to beside the target.

        The motion's frame points along the spoon's open tip (its -x), so the
        pour's tilt tips the bowl out over its tip. The spoon is carried to
        :data:`_SPOON_POUR_BACK` short of the target's centre, seen from the
        arm (then from each of :data:`_TOOL_SWINGS` round it), over its rim,
        its open tip raised by :data:`_SPOON_CARRY_TILT` so its load stays in.
        """
        frame_in_body = Pose((0.0, 0.0, 0.0), tuple(pb.getQuaternionFromEuler((0.0, 0.0, math.pi))))
        frame = pose.compose(frame_in_body)
        target = self.scene.pose(task.target).position
        rim = target[2] + self.scene.objects[task.target].spec.extent[2] + TOOL_LIFT["scoop"] + 0.04
        outwards = math.atan2(target[1], target[0])
        grasps = []
        for swing in _TOOL_SWINGS:
            heading = outwards + swing
            spot = (target[0] - _SPOON_POUR_BACK * math.cos(heading), target[1] - _SPOON_POUR_BACK * math.sin(heading),
                    rim)
            lift = Pose(spot, tuple(pb.getQuaternionFromEuler((0.0, -_SPOON_CARRY_TILT, heading))))
            for turn in (0.0, math.pi):
                hand = pose.compose(Pose(grasp_offset(spec, False), _turned(HAND_DOWN, turn)))
                grasps.append(Grasp(frame, frame.inverse().compose(hand), frame_in_body, lift))
        return grasps

    def upright(self, name: str) -> tuple[Pose, float]:
        """A level frame at the bottom centre of body ``name``'s bounding box, turned as the body is, and its height.

        A body is grasped from above at its top in this frame, also when it
        has fallen over (a slice of tomato lying flat).
        """
        low, high = pb.getAABB(self.scene.objects[name].body, physicsClientId=self.scene.client)
        yaw = pb.getEulerFromQuaternion(self.scene.pose(name).orientation)[2]
        frame = Pose(((low[0] + high[0]) / 2, (low[1] + high[1]) / 2, low[2]),
                     tuple(pb.getQuaternionFromEuler((0.0, 0.0, yaw))))
        return frame, high[2] - low[2]

    def lifted(self, task: SceneTask, held: Pose, swing: float = 0.0) -> Pose:
        """Where a tool's frame ``held`` is lifted to before its motion: level, over the target's rim.

        Its heading is the tool's as it lay, turned by ``swing`` (rad) about the vertical.
        """
        target = self.scene.pose(task.target).position
        above = (target[0], target[1], target[2] + self.scene.objects[task.target].spec.extent[2]
                 + TOOL_LIFT[task.skill])
        heading = pb.getEulerFromQuaternion(held.orientation)[2] + swing
        return Pose(above, tuple(pb.getQuaternionFromEuler((0.0, 0.0, heading))))
