"""The Franka Panda arm of pybullet_data: inverse kinematics, position control, grasping.

Inverse kinematics is pybullet's null-space solver with the arm's joint limits
(read from the URDF) passed as lower and upper limits and ranges, and the
current posture as the rest pose, so that consecutive targets give continuous
joint paths; a solution that misses is refined kinematically (joints set,
solved again, put back) before it is commanded. Planning a grasp's key poses
(:meth:`PandaArm.reach`) takes each after the grasp from the previous solution
by our own damped-least-squares steps with pybullet's Jacobian, pybullet's
solver only where those do not meet it. Joints are driven by position control. A grasp is a fixed
constraint between the hand's grasp frame and the object, made where the
object is when the hand closes; collisions between the arm and the held
object are switched off while it is held and until the hand is clear of it.
"""

from __future__ import annotations

import math
from collections.abc import Callable, Sequence
from dataclasses import dataclass

import numpy as np
import pybullet as pb
import pybullet_data

from foonql.errors import SimulationError

__all__ = ["PandaArm", "Pose", "HOME_POSTURE", "HAND_DOWN", "HAND_LINKS", "REACH_TOLERANCE", "DLS_STEPS", "DLS_DAMPING",
           "DLS_ROTATION_WEIGHT", "DLS_ROTATION_TOLERANCE"]

HOME_POSTURE = (0.0, -0.5, 0.0, -2.2, 0.0, 1.7, 0.785)
REACH_TOLERANCE = 0.03
"""Metres by which inverse kinematics may miss a key pose before the pose counts as out of reach."""
_ARM = tuple(range(7))
_FINGERS = (9, 10)
_GRASP_LINK = 11
HAND_LINKS = (6, 7, 8, 9, 10)
"""The links of the wrist, hand and fingers: the ones that come near what the arm works on."""
_ARM_FORCES = (87.0, 87.0, 87.0, 87.0, 12.0, 12.0, 12.0)
_FINGER_OPEN = 0.04
_FINGER_STATE = (_FINGER_OPEN, _FINGER_OPEN)
_ZEROS = [0.0] * 9
DLS_DAMPING = 0.02
"""The damping (lambda) of the damped-least-squares step."""
DLS_ROTATION_WEIGHT = 0.3
"""Metres per radian: how much a rotation error counts against a position error in the step."""
DLS_ROTATION_TOLERANCE = 0.01
"""Radians by which an orientation reached by damped least squares may miss its target."""
_DAMPING = DLS_DAMPING ** 2 * np.eye(6)
DLS_STEPS = 5
"""Damped-least-squares steps :meth:`PandaArm.reach` takes towards a key pose before it falls back to pybullet's solver."""


@dataclass(frozen=True, slots=True)
class Pose:
    """A position (m) and an orientation quaternion (x, y, z, w) in the world frame."""

    position: tuple[float, float, float]
    orientation: tuple[float, float, float, float] = (0.0, 0.0, 0.0, 1.0)

    def compose(self, other: Pose) -> Pose:
        """This pose followed by ``other`` expressed in this pose's frame."""
        pos, orn = pb.multiplyTransforms(self.position, self.orientation, other.position, other.orientation)
        return Pose(tuple(pos), tuple(orn))

    def inverse(self) -> Pose:
        pos, orn = pb.invertTransform(self.position, self.orientation)
        return Pose(tuple(pos), tuple(orn))


HAND_DOWN = tuple(pb.getQuaternionFromEuler((math.pi, 0.0, 0.0)))
"""The hand's orientation, in a level frame, for a grasp from above (fingers down)."""


class PandaArm:
    """A Franka Panda standing at ``base`` in pybullet client ``client``.

    Parameters
    ----------
    client : int
        The physicsClientId every call goes to.
    base : tuple of float
        Where the arm's base stands, in metres.
    """

    def __init__(self, client: int, base: Sequence[float] = (0.0, 0.0, 0.0)):
        self.client = client
        path = f"{pybullet_data.getDataPath()}/franka_panda/panda.urdf"
        self.body = pb.loadURDF(path, list(base), useFixedBase=True, physicsClientId=client)
        limits = [pb.getJointInfo(self.body, j, physicsClientId=client)[8:10] for j in (*_ARM, *_FINGERS)]
        self.lower = [low for low, _ in limits]
        self.upper = [high for _, high in limits]
        self.ranges = [high - low for low, high in limits]
        self._lower, self._upper = np.array(self.lower[:7]), np.array(self.upper[:7])

        self.links = tuple(range(-1, pb.getNumJoints(self.body, physicsClientId=client)))
        self._constraint: int | None = None
        self.held: int | None = None
        self.reset(HOME_POSTURE)

    @property
    def joint_limits(self) -> list[tuple[float, float]]:
        """(lower, upper) limits of the seven arm joints, in radians."""
        return list(zip(self.lower[:7], self.upper[:7]))

    def reset(self, posture: Sequence[float]) -> None:
        """Put the arm in ``posture`` at once (no dynamics), gripper open, holding it there."""
        self._set_joints(posture)
        for joint in _FINGERS:
            pb.resetJointState(self.body, joint, _FINGER_OPEN, physicsClientId=self.client)
        self.command(posture)
        self.set_gripper(_FINGER_OPEN)

    def joint_positions(self) -> list[float]:
        states = pb.getJointStates(self.body, _ARM, physicsClientId=self.client)
        return [state[0] for state in states]

    def hand_pose(self) -> Pose:
        """The pose of the grasp frame between the fingertips."""
        state = pb.getLinkState(self.body, _GRASP_LINK, computeForwardKinematics=True,
                                physicsClientId=self.client)
        return Pose(tuple(state[4]), tuple(state[5]))

    def solve(self, target: Pose, iterations: int = 12, tolerance: float = 0.003,
              refinements: int = 4) -> list[float]:
        """Joint angles putting the grasp frame at ``target``, within the joint limits.

        A solution whose grasp frame misses ``target`` by more than
        ``tolerance`` metres is refined: the joints are set to it, solved
        again (up to ``refinements`` times), then put back as they were, so
        the physics is not disturbed.
        """
        saved = pb.getJointStates(self.body, _ARM, physicsClientId=self.client)
        angles = self._ik(target, [state[0] for state in saved], iterations)
        for _ in range(refinements):
            self._set_joints(angles)
            if math.dist(self.hand_pose().position, target.position) <= tolerance:
                break
            angles = self._ik(target, angles, iterations)
        self._restore(saved)
        return angles

    def _dls(self, target: Pose, start: Sequence[float], steps: int, tolerance: float) -> tuple[list[float], bool]:
        """Up to ``steps`` damped-least-squares steps from ``start`` towards ``target``; the angles, and whether they meet it.

        Each step is ``dq = J^T (J J^T + lambda^2 I)^-1 e`` (:data:`DLS_DAMPING`;
        J the grasp frame's Jacobian from pybullet, e its position error and
        :data:`DLS_ROTATION_WEIGHT` times its rotation error), clipped to the
        joint limits. The target is met within ``tolerance`` metres and
        :data:`DLS_ROTATION_TOLERANCE` rad. The joints are left at the last
        angles tried (the caller puts them back).
        """
        angles = np.array(start, dtype=float)
        goal, (gx, gy, gz, gw) = np.array(target.position), target.orientation
        for step in range(steps + 1):
            self._set_joints(angles)
            state = pb.getLinkState(self.body, _GRASP_LINK, computeForwardKinematics=True, physicsClientId=self.client)
            x, y, z, w = state[5]
            # the rotation from the hand's orientation to the target's: q_goal * conj(q_hand), as a rotation vector
            rw = gw * w + gx * x + gy * y + gz * z
            rotation = np.array((-gw * x + gx * w - gy * z + gz * y, -gw * y + gy * w - gz * x + gx * z,
                                 -gw * z + gz * w - gx * y + gy * x)) * (2.0 if rw >= 0.0 else -2.0)
            offset = goal - state[4]
            if offset @ offset <= tolerance * tolerance and rotation @ rotation <= DLS_ROTATION_TOLERANCE ** 2:
                return angles.tolist(), True
            if step == steps:
                break
            linear, angular = pb.calculateJacobian(self.body, _GRASP_LINK, (0.0, 0.0, 0.0), [*angles, *_FINGER_STATE],
                                                   _ZEROS, _ZEROS, physicsClientId=self.client)
            jacobian = np.vstack((np.asarray(linear)[:, :7], DLS_ROTATION_WEIGHT * np.asarray(angular)[:, :7]))
            error = np.concatenate((offset, DLS_ROTATION_WEIGHT * rotation))
            change = jacobian.T @ np.linalg.solve(jacobian @ jacobian.T + _DAMPING, error)
            angles = np.clip(angles + change, self._lower, self._upper)
        return angles.tolist(), False

    def solve_from_home(self, target: Pose, refinements: int = 6) -> tuple[list[float], float]:
        """Joint angles for ``target`` solved from the home posture, and by how much they miss it (m).

        The joints are set to the home posture and the solution refined
        ``refinements`` times, then put back as they were (for planning a
        joint-space move; the physics is not disturbed).
        """
        saved = pb.getJointStates(self.body, _ARM, physicsClientId=self.client)
        angles = list(HOME_POSTURE)
        for _ in range(refinements):
            self._set_joints(angles)
            angles = self._ik(target, HOME_POSTURE, 50)
        self._set_joints(angles)
        miss = math.dist(self.hand_pose().position, target.position)
        self._restore(saved)
        return angles, miss

    def reach(self, targets: Sequence[Pose], refinements: int = 3,
              probe: Callable[[int], None] | None = None) -> tuple[float, int]:
        """How well the arm reaches ``targets`` in turn, from the home posture: the worst miss (m) and where.

        The first two targets (a grasp's approach and the grasp) are solved
        as :meth:`solve_from_home` does, each next one warm-started from the previous solution (as the arm would
        move through them): damped-least-squares steps (:meth:`_dls`), and
        where those do not meet it pybullet's solver, refined up to ``refinements`` times; the joints are put back as they were, so the physics is not
        disturbed. ``probe(index)`` is called with the joints at each
        target's solution (to check what the arm would touch there). Returns
        the largest distance between a target and the grasp frame at its
        solution, and the index of that target.
        """
        saved = pb.getJointStates(self.body, _ARM, physicsClientId=self.client)
        angles, worst, where = list(HOME_POSTURE), 0.0, 0
        for index, target in enumerate(targets):
            if index > 1:  # near the previous one: damped least squares first
                angles, met = self._dls(target, angles, DLS_STEPS, 0.003)
                if met:
                    if probe is not None:
                        probe(index)
                    continue
            for _ in range(refinements if index > 1 else 6):  # the approach and the grasp: as solve_from_home
                angles = self._ik(target, angles if index else HOME_POSTURE, 20 if index > 1 else 50)
                self._set_joints(angles)
                miss = math.dist(self.hand_pose().position, target.position)
                if miss <= 0.003:
                    break
            if miss > worst:
                worst, where = miss, index
            if probe is not None:
                probe(index)
        self._restore(saved)
        return worst, where

    def _ik(self, target: Pose, rest: Sequence[float], iterations: int) -> list[float]:
        angles = pb.calculateInverseKinematics(
            self.body, _GRASP_LINK, list(target.position), list(target.orientation),
            lowerLimits=self.lower, upperLimits=self.upper, jointRanges=self.ranges,
            restPoses=[*rest, _FINGER_OPEN, _FINGER_OPEN], maxNumIterations=iterations,
            residualThreshold=1e-4, physicsClientId=self.client)
        return [min(max(angle, low), high) for angle, low, high in zip(angles[:7], self.lower, self.upper)]

    def _set_joints(self, angles: Sequence[float]) -> None:
        """Set the arm joints to ``angles`` at rest, in one call."""
        pb.resetJointStatesMultiDof(self.body, _ARM, [[angle] for angle in angles], [[0.0]] * 7,
                                    physicsClientId=self.client)

    def _restore(self, saved: Sequence[tuple]) -> None:
        """Put the arm joints back to the states ``saved`` (positions and velocities)."""
        pb.resetJointStatesMultiDof(self.body, _ARM, [[state[0]] for state in saved],
                                    [[state[1]] for state in saved], physicsClientId=self.client)

    def command(self, angles: Sequence[float]) -> None:
        """Drive the arm joints towards ``angles`` by position control."""
        pb.setJointMotorControlArray(self.body, _ARM, pb.POSITION_CONTROL, targetPositions=list(angles),
                                     forces=_ARM_FORCES, positionGains=[0.3] * 7,
                                     physicsClientId=self.client)

    def set_gripper(self, width: float) -> None:
        """Drive each finger to ``width`` (0 closed, 0.04 open), in metres."""
        pb.setJointMotorControlArray(self.body, _FINGERS, pb.POSITION_CONTROL,
                                     targetPositions=[width, width], forces=[40.0, 40.0],
                                     physicsClientId=self.client)

    def set_collisions(self, body: int, enabled: bool) -> None:
        """Switch collisions between every link of the arm and ``body`` on or off."""
        for link in self.links:
            pb.setCollisionFilterPair(self.body, body, link, -1, int(enabled), physicsClientId=self.client)

    def grasp(self, body: int) -> None:
        """Close the hand and hold ``body`` by a fixed constraint where it is now."""
        if self.held is not None:
            raise SimulationError(f"the hand already holds body {self.held}")
        self.set_collisions(body, False)
        hand = self.hand_pose()
        pos, orn = pb.getBasePositionAndOrientation(body, physicsClientId=self.client)
        relative = hand.inverse().compose(Pose(tuple(pos), tuple(orn)))
        self._constraint = pb.createConstraint(
            self.body, _GRASP_LINK, body, -1, pb.JOINT_FIXED, [0, 0, 0],
            parentFramePosition=list(relative.position), childFramePosition=[0, 0, 0],
            parentFrameOrientation=list(relative.orientation), physicsClientId=self.client)
        pb.changeConstraint(self._constraint, maxForce=400.0, physicsClientId=self.client)
        self.held = body
        self.set_gripper(0.01)

    def release(self) -> int | None:
        """Open the hand and let go of what it holds; return that body's id.

        Collisions with the released body stay off until the caller, once the
        hand is clear of it, calls ``set_collisions(body, True)``.
        """
        if self._constraint is not None:
            pb.removeConstraint(self._constraint, physicsClientId=self.client)
        released = self.held
        self._constraint = None
        self.held = None
        self.set_gripper(_FINGER_OPEN)
        return released
