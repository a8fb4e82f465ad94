"""Clearance of a planned step: whether the held body and the hand pass clear of the other bodies.

Before the arm moves, the executor puts the body it will carry (and the arm,
at each key pose's inverse-kinematics solution) where the plan would take
it, without stepping the physics, and asks pybullet for the closest points
to every body the step is not about (:class:`Clearance`). A sample closer
than :data:`CLEARANCE` to such a body, or one deeper than
:data:`TARGET_DEPTH` into the target of a pour or sprinkle (whose container
tilts over the target's rim), is a :class:`Hit`; :func:`lift_profile` turns
the hits of a motion into heights to raise its samples by, so the held body
passes over what it would have hit, and the plan is checked again. What a
step touches by design is not checked: the moved body's own contents and
what rests in or on it or touches it, the other pieces of what it was cut
from, the bodies touching the target at rest (its support, the items in
it), pourable spheres, and, except for a pour or sprinkle, the target
itself; a body already within :data:`CLEARANCE` of the moved one at rest
(a neighbour on a crowded counter) is hit only :data:`TARGET_DEPTH` deep. Nothing here moves the physics: every body is
put back where it was, with its velocity.
"""

from __future__ import annotations

from collections.abc import Iterable, Sequence
from dataclasses import dataclass

import numpy as np
import pybullet as pb

from foonql.motion.demonstrations import minimum_jerk
from foonql.sim.robot import HAND_LINKS, Pose
from foonql.sim.scene import KitchenScene

__all__ = ["CLEARANCE", "TARGET_DEPTH", "BLOCKING_DEPTH", "LIFT_RAMP", "MAX_LIFT", "Hit", "Clearance", "lift_profile"]

CLEARANCE = 0.01
"""Metres the held body and the hand keep from every body the step is not about."""
TARGET_DEPTH = 0.005
"""Metres a poured or sprinkling container may dip into its target (over the rim) before it counts as a hit."""
BLOCKING_DEPTH = 0.005
"""Metres into another body beyond which a plan that lifting could not clear is blocked (a shallower brush is driven)."""
LIFT_RAMP = 40
"""Samples (10 ms each) over which a lifted stretch of a motion rises from and returns to the planned path."""
MAX_LIFT = 0.25
"""The most (m) a motion is raised to pass over what it would hit; beyond it the plan is not clear."""
_TOUCHING = 0.003
_SPARE = 0.005
_CHECKS_TARGET = ("pour", "sprinkle", "crack", "squeeze")


@dataclass(frozen=True, slots=True)
class Hit:
    """Pose ``index`` of a checked sequence comes ``gap`` metres near body ``name`` (negative: into it).

    ``lift`` is how far up the held body would have to go at that pose to
    pass over the body it hits, with :data:`CLEARANCE` to spare.
    """

    index: int
    name: str
    gap: float
    lift: float

    def describe(self, what: str) -> str:
        depth = f"{-self.gap:.3f} m into" if self.gap < 0 else f"{self.gap:.3f} m from"
        return f"{what} would come {depth} {self.name!r}"


class Clearance:
    """The bodies a step of ``task`` must keep clear of in ``scene``, and checks of poses against them.

    Build it while the bodies are where the step finds them (the moved body
    at rest, or held): what touches the moved body or the target then is
    taken to belong with it.
    """

    def __init__(self, scene: KitchenScene, moved: str, target: str, skill: str):
        self.scene = scene
        self.client = scene.client
        self.body = scene.objects[moved].body
        siblings = next((obj.pieces for obj in scene.objects.values() if moved in obj.pieces), ())
        rigid = {obj.body: name for name, obj in scene.objects.items()
                 if obj.body is not None and not obj.spec.is_pourable and name != moved and name not in siblings}
        near_moved = self._touching(self.body, rigid) | self._resting_in(moved, rigid)
        beside = self._touching(self.body, rigid, CLEARANCE + 0.005) - near_moved
        parts = (*scene.objects[target].pieces, target) if target in scene.objects else ()  # a cut target: its pieces
        group: set[int] = set()
        for part in parts:
            body = scene.objects[part].body
            if body is not None:
                group |= {body} | self._stacked_on(body, rigid) | self._resting_in(part, rigid)
        group -= near_moved
        self.group = group
        """The target and what touches or rests in it (the hand passes through these during the step)."""
        self.allowed: dict[int, float] = {}
        """Each checked body and the gap (m) under which a pose hits it."""
        for body in rigid:
            if body in near_moved or (body in group and skill not in _CHECKS_TARGET):
                continue
            self.allowed[body] = -TARGET_DEPTH if body in group or body in beside else CLEARANCE
        self.names = rigid

    def _touching(self, body: int | None, rigid: dict[int, str], within: float = _TOUCHING) -> set[int]:
        """The rigid bodies within ``within`` metres of ``body`` as things stand."""
        if body is None:
            return set()
        return {other for other in rigid if other != body
                and pb.getClosestPoints(body, other, within, physicsClientId=self.client)}

    def _stacked_on(self, body: int, rigid: dict[int, str]) -> set[int]:
        """What touches ``body`` (its support, what lies on it), and what lies on those in turn (a sandwich's stack)."""
        bottom = pb.getAABB(body, physicsClientId=self.client)[0][2] + _TOUCHING
        found = self._touching(body, rigid)
        layer = {other for other in found if pb.getAABB(other, physicsClientId=self.client)[0][2] > bottom}
        while layer:
            above = set().union(*(self._touching(other, rigid) for other in layer)) - found - {body}
            layer = {other for other in above if pb.getAABB(other, physicsClientId=self.client)[0][2] > bottom}
            found |= layer
        return found

    def _resting_in(self, name: str, rigid: dict[int, str]) -> set[int]:
        """The rigid bodies whose centre lies over ``name``'s footprint, above its bottom (in it, on it)."""
        obj = self.scene.objects[name]
        if obj.body is None:
            return set()
        (x0, y0, z0), (x1, y1, _) = pb.getAABB(obj.body, physicsClientId=self.client)
        inside = set()
        for other in rigid:
            if other == obj.body:
                continue
            low, high = pb.getAABB(other, physicsClientId=self.client)
            cx, cy = (low[0] + high[0]) / 2, (low[1] + high[1]) / 2
            if x0 <= cx <= x1 and y0 <= cy <= y1 and low[2] >= z0 - _TOUCHING:
                inside.add(other)
        return inside

    def held_hits(self, poses: Sequence[Pose]) -> list[Hit]:
        """The hits of the moved body put at each of ``poses`` (its frame) in turn; it is put back after."""
        if self.body is None or not self.allowed:
            return []
        client = self.client
        position, orientation = pb.getBasePositionAndOrientation(self.body, physicsClientId=client)
        velocity = pb.getBaseVelocity(self.body, physicsClientId=client)
        hits = []
        try:
            for index, pose in enumerate(poses):
                pb.resetBasePositionAndOrientation(self.body, pose.position, pose.orientation,
                                                   physicsClientId=client)
                hit = self._nearest(self.body, -1, index)
                if hit is not None:
                    hits.append(hit)
        finally:
            pb.resetBasePositionAndOrientation(self.body, position, orientation, physicsClientId=client)
            pb.resetBaseVelocity(self.body, *velocity, physicsClientId=client)
        return hits

    def hand_hit(self, arm_body: int, index: int) -> Hit | None:
        """The worst contact of the hand's links (:data:`HAND_LINKS`) as the arm's joints are set now.

        The hand, which closes round what it grasps beside other bodies,
        hits only what it would touch (no clearance kept).
        """
        hits = [hit for link in HAND_LINKS if (hit := self._nearest(arm_body, link, index, 0.0, self.group)) is not None]
        return min(hits, key=lambda hit: hit.gap, default=None)

    def _nearest(self, body: int, link: int, index: int, margin: float = CLEARANCE,
                 skip: set[int] = frozenset()) -> Hit | None:
        """The deepest hit of link ``link`` of ``body`` (as it is now) among the checked bodies that overlap it.

        A body is hit closer than its allowed gap, and at most ``margin``; those of ``skip`` never.
        """
        client = self.client
        low, high = pb.getAABB(body, link, physicsClientId=client)
        around = CLEARANCE + 0.005
        overlapping = pb.getOverlappingObjects(np.subtract(low, around), np.add(high, around),
                                               physicsClientId=client) or ()
        worst = None
        for other in {uid for uid, _ in overlapping}:
            allowed = self.allowed.get(other)
            if allowed is None or other in skip:
                continue
            allowed = min(allowed, margin)
            points = pb.getClosestPoints(body, other, max(allowed, 0.0) + 0.001, linkIndexA=link,
                                         physicsClientId=client)
            gap = min((point[8] for point in points), default=None)
            if gap is None or gap >= allowed:
                continue
            top = pb.getAABB(other, physicsClientId=client)[1][2]
            lift = max(top + CLEARANCE - low[2], CLEARANCE - gap) + _SPARE
            if worst is None or gap < worst.gap:
                worst = Hit(index, self.names[other], round(float(gap), 4), float(lift))
        return worst


def lift_profile(count: int, hits: Iterable[tuple[int, float]], spread: int, pin_end: bool) -> np.ndarray:
    """Heights (m) to raise each of ``count`` motion samples by, for ``hits`` (sample index, lift).

    Each hit raises the samples within ``spread`` of it by its lift (the
    largest where several overlap), with minimum-jerk ramps of
    :data:`LIFT_RAMP` samples either side; the first sample (where the body
    is) and, with ``pin_end``, the last one (where it is put down) stay.
    """
    profile = np.zeros(count)
    samples = np.arange(count)
    for index, lift in hits:
        distance = np.maximum(np.abs(samples - index) - spread, 0)
        profile = np.maximum(profile, lift * (1.0 - minimum_jerk(np.clip(distance / LIFT_RAMP, 0.0, 1.0))))
    pins = [0, *([count - 1] if pin_end else [])]
    for pin in pins:
        profile *= minimum_jerk(np.clip(np.abs(samples - pin) / LIFT_RAMP, 0.0, 1.0))
    return profile
