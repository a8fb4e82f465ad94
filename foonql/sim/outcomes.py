"""Outcome checks: what a step achieved, measured in the scene after it ran.

Each check returns an :class:`Outcome`: done or not, and the figures it was
decided on (metres, fractions, counts), which go into the report. Pours and
sprinkles are measured 0.6 s after the motion ends, before the container is
put back; placements once the object has been let go and has settled (0.5 s,
and on while it moves, up to 1.5 s).

- pick-and-place: the object rests on or in the target: its centre over
  the target (within a container's inner radius, or a flat item's
  footprint), its bottom at most 8 cm over the target's support (it may lie
  on items already there), and still (under 5 cm/s);
- pour: the fraction of the contents' pieces (spheres, or loose items) in
  the source when the step began that ended inside the target container;
  done at :data:`POUR_SUCCESS` (80%) or more (a source holding none fails);
- sprinkle: the same fraction, of the pieces that left the shaker (a
  shaker tilted about 70 degrees, as demonstrated, does not empty: what
  is shaken out must land in the target), and at least
  :data:`MIN_SPRINKLED` pieces in the target;
- stir, mix: the tool tip stayed inside the container (over the part of the
  motion it spent below the rim) and moved at least :data:`MIN_STIR_PATH`
  there, and the contents moved: the median displacement of the pieces
  that were in the container, in its frame, is at least
  :data:`MIN_CONTENTS_MOTION` (an empty container fails);
- scoop: at least :data:`MIN_SCOOPED` spheres carried in the spoon's bowl
  once it was lifted out.

Every executed step is also held to :data:`PATH_TOLERANCE`: a hand that
strays further from its planned path fails the step with its figure
(:func:`check_path`). A failed outcome names its ``cause``.
"""

from __future__ import annotations

from dataclasses import dataclass, field

import numpy as np
import pybullet as pb

from foonql.sim.bodies import inner_radius
from foonql.sim.robot import Pose
from foonql.sim.scene import AT_REST, KitchenScene
from foonql.sim.shapes import ShapeSpec
from foonql.sim.skills import support_height

__all__ = [
    "POUR_SUCCESS",
    "PATH_TOLERANCE",
    "MIN_SPRINKLED",
    "MIN_CONTENTS_MOTION",
    "MIN_STIR_PATH",
    "MIN_SCOOPED",
    "STILL_SPEED",
    "Outcome",
    "check_path",
    "path_error",
    "check_placed",
    "check_covered",
    "check_poured",
    "check_stirred",
    "check_scooped",
    "check_spread",
    "carried_spheres",
    "piece_positions",
    "pieces_inside",
    "inside_container",
    "to_local",
]

POUR_SUCCESS = 0.8
"""Fraction of the poured pieces that must end in the target."""

MIN_SPRINKLED = 3
"""Pieces a sprinkle must put in the target (besides the fraction of what left the shaker)."""

MIN_CONTENTS_MOTION = 0.01
"""Median displacement (m) of a stirred container's pieces, in its frame, for a stir or mix to count."""

PATH_TOLERANCE = 0.05
"""Metres the hand may stray from its planned path during a FOON motion before the step fails."""

MIN_STIR_PATH = 0.1
"""Metres the tool tip must travel inside the container."""

MIN_SCOOPED = 2
"""Spheres a scoop must carry."""

_STACK_HEIGHT = 0.08
STILL_SPEED = AT_REST
"""An object moving slower than this (m/s) is at rest."""


@dataclass(frozen=True, slots=True)
class Outcome:
    """Whether a step did what it should, and the measured figures."""

    done: bool
    measurements: dict[str, float | int | bool] = field(default_factory=dict)
    cause: str | None = None
    """Why it is not done (None when it is)."""

    @classmethod
    def judged(cls, done: bool, measurements: dict, cause: str) -> Outcome:
        """Done, or failed for ``cause``."""
        return cls(done, measurements, None if done else cause)


def to_local(frame: Pose, points: np.ndarray) -> np.ndarray:
    """Points (N, 3) in world coordinates expressed in ``frame``; shape (N, 3)."""
    inverse = frame.inverse()
    rotation = np.array(pb.getMatrixFromQuaternion(inverse.orientation)).reshape(3, 3)
    return points @ rotation.T + np.array(inverse.position)


def inside_container(scene: KitchenScene, holder: str, points: np.ndarray, margin: float) -> np.ndarray:
    """Which of ``points`` (N, 3) lie inside the container ``holder`` (within ``margin`` over its rim)."""
    return _inside_local(scene.objects[holder].spec, to_local(scene.pose(holder), points), margin)


def _inside_local(spec: ShapeSpec, local: np.ndarray, margin: float) -> np.ndarray:
    """Which of ``local`` (N, 3), in a container's frame, lie inside it (within ``margin`` over its rim)."""
    radial = np.hypot(local[:, 0], local[:, 1])
    return (radial <= inner_radius(spec)) & (local[:, 2] >= -0.005) & (local[:, 2] <= spec.extent[2] + margin)


def check_placed(scene: KitchenScene, name: str, target: str) -> Outcome:
    """Does ``name`` rest on or in ``target``?"""
    pose, frame = scene.pose(name), scene.pose(target)
    local = to_local(frame, np.array([pose.position]))[0]
    spec = scene.objects[target].spec
    offset = float(np.hypot(local[0], local[1]))
    height = float(local[2] - support_height(spec))
    body = scene.objects[name].body
    speed = scene.speed(name)
    touching = bool(pb.getContactPoints(body, scene.objects[target].body, physicsClientId=scene.client))
    reach = inner_radius(spec) if spec.kind in ("round_container", "box_container") else spec.footprint_radius
    done = offset <= reach and -0.01 <= height <= _STACK_HEIGHT and speed <= STILL_SPEED
    return Outcome.judged(done, {"offset_m": round(offset, 4), "height_above_support_m": round(height, 4),
                                 "speed_m_s": round(speed, 4), "touching_target": touching},
                          "the object does not rest on the target")


def check_covered(scene: KitchenScene, lid: str, container: str, covered: bool) -> Outcome:
    """Does ``lid`` lie on ``container``'s rim (``covered``), or off it on the table (not ``covered``)?

    On: its centre within half the container's inner radius of the axis,
    its bottom within 2 cm of the rim, still. Off: its centre further than
    the container's radius plus its own from the axis, on the table
    (bottom under 2 cm), still.
    """
    low, high = pb.getAABB(scene.objects[lid].body, physicsClientId=scene.client)
    centre = np.array([(low[0] + high[0]) / 2, (low[1] + high[1]) / 2, low[2]])
    local = to_local(scene.pose(container), centre[None])[0]
    spec = scene.objects[container].spec
    offset, speed = float(np.hypot(local[0], local[1])), scene.speed(lid)
    figures = {"offset_m": round(offset, 4), "bottom_over_rim_m": round(float(local[2] - spec.extent[2]), 4),
               "speed_m_s": round(speed, 4)}
    if covered:
        done = offset <= inner_radius(spec) / 2 and abs(local[2] - spec.extent[2]) <= 0.02 and speed <= STILL_SPEED
        return Outcome.judged(done, figures, "the lid does not lie on the container's rim")
    off = offset > spec.footprint_radius + scene.objects[lid].spec.footprint_radius * 0.5
    done = off and low[2] <= 0.02 and speed <= STILL_SPEED
    return Outcome.judged(done, figures, "the lid is not off the container on the table")


def check_poured(scene: KitchenScene, contents: tuple[str, ...], target: str, source: str | None,
                 released_only: bool = False, bodies: tuple[int, ...] | None = None) -> Outcome:
    """What fraction of the pieces of ``contents`` ended in ``target`` (and how many stayed in ``source``)?

    With ``released_only`` (a sprinkle) the fraction is of the pieces that
    left ``source``, and at least :data:`MIN_SPRINKLED` must be in the target.
    ``bodies`` restricts the pieces to those (what a spoon carried, or what
    the source held when the pour's step began, before the grasp: pieces an
    earlier step spilled are that step's loss, not this pour's); none fails. Without a ``source`` (an egg cracked) every piece counts as released.
    """
    if bodies is not None and not bodies:
        return Outcome(False, {"fraction_in_target": 0.0, "pieces": 0, "in_target": 0, "left_in_source": 0},
                       f"{source!r} carries nothing to pour")
    points = piece_positions(scene, contents) if bodies is None else \
        np.array([pb.getBasePositionAndOrientation(body, physicsClientId=scene.client)[0] for body in bodies])
    in_source = inside_container(scene, source, points, margin=0.02) if source else np.zeros(len(points), bool)
    inside = inside_container(scene, target, points, margin=0.02) & ~in_source
    left = int(in_source.sum())
    released = len(points) - left if released_only else len(points)
    fraction = float(inside.sum() / released) if released else 0.0
    figures = {"fraction_in_target": round(fraction, 3), "pieces": int(len(points)),
               "in_target": int(inside.sum()), "left_in_source": left}
    if released_only and inside.sum() < MIN_SPRINKLED:
        return Outcome(False, figures, f"fewer than {MIN_SPRINKLED} pieces landed in the target")
    return Outcome.judged(fraction >= POUR_SUCCESS, figures,
                          f"under {POUR_SUCCESS:.0%} of the pieces landed in the target")


def pieces_inside(scene: KitchenScene, contents: tuple[str, ...], holder: str) -> tuple[int, ...]:
    """The bodies of ``contents`` (spheres, loose items) inside container ``holder`` now (within 2 cm over its rim)."""
    bodies = [body for name in contents for body in scene.bodies(name)]
    if not bodies or not scene.objects[holder].spec.is_container:
        return tuple(bodies)
    points = np.array([pb.getBasePositionAndOrientation(body, physicsClientId=scene.client)[0] for body in bodies])
    return tuple(body for body, inside in zip(bodies, inside_container(scene, holder, points, 0.02)) if inside)


def piece_positions(scene: KitchenScene, contents: tuple[str, ...]) -> np.ndarray:
    """The positions (N, 3) of the pieces of ``contents``: each sphere of a pourable, each loose body."""
    return np.concatenate([scene.sphere_positions(name) if scene.objects[name].body is None
                           else np.array([scene.pose(name).position]) for name in contents]
                          or [np.zeros((0, 3))])


def path_error(planned: np.ndarray, reached: np.ndarray) -> float:
    """How far (m) the reached positions (N, 3) stray from the planned path (M, 3) at worst.

    Each reached position is measured to its nearest segment of the planned
    polyline, so a hand that follows the path late (position control lags on
    fast motions) is not counted as off it.
    """
    if not len(planned) or not len(reached):
        return 0.0
    if len(planned) == 1:
        return float(np.linalg.norm(reached - planned[0], axis=1).max())
    start, step = planned[:-1], np.diff(planned, axis=0)
    length = np.maximum((step ** 2).sum(axis=1), 1e-12)
    worst = 0.0
    for chunk in np.array_split(reached, max(1, len(reached) // 256)):
        along = np.clip(((chunk[:, None, :] - start[None]) * step[None]).sum(axis=2) / length, 0.0, 1.0)
        nearest = start[None] + along[:, :, None] * step[None]
        worst = max(worst, float(np.linalg.norm(chunk[:, None, :] - nearest, axis=2).min(axis=1).max()))
    return worst


def check_path(planned: np.ndarray, reached: np.ndarray) -> Outcome:
    """Did the hand, at ``reached`` (N, 3) during the FOON motion, keep within :data:`PATH_TOLERANCE` of ``planned``?

    Reports ``path_error_m`` (:func:`path_error`, the checked figure) and
    ``tracking_error_m``, the largest distance between a commanded position
    and the one reached at the same sample (the controller's lag).
    """
    error = path_error(planned, reached)
    lag = float(np.linalg.norm(reached - planned, axis=1).max()) if len(planned) else 0.0
    return Outcome.judged(error <= PATH_TOLERANCE, {"path_error_m": round(error, 4), "tracking_error_m": round(lag, 4)},
                          f"the hand strayed {error:.3f} m from its path (tolerance {PATH_TOLERANCE} m)")


def check_stirred(scene: KitchenScene, target: str, local: np.ndarray, before: np.ndarray,
                  after: np.ndarray) -> Outcome:
    """Did the tool stir inside ``target``, and did its contents move?

    ``local`` (N, 3) is the tool tip sampled in ``target``'s frame during the
    motion; ``before`` and ``after`` (M, 3) are the contents' pieces in that
    frame before and after it. Only the pieces inside the container before
    count (none: it is empty, which fails); the check is on their median
    displacement.
    """
    spec = scene.objects[target].spec
    held = _inside_local(spec, before, margin=0.02)
    before, after = before[held], after[held]
    moved = float(np.median(np.linalg.norm(after - before, axis=1))) if len(before) else 0.0
    figures = {"pieces": int(len(before)), "contents_moved_m": round(moved, 4)}
    below_rim = np.flatnonzero(local[:, 2] <= spec.extent[2])
    if len(below_rim) == 0:
        return Outcome(False, {"samples_below_rim": 0, "fraction_inside": 0.0, "path_inside_m": 0.0, **figures},
                       "the tool never went below the rim")
    dwell = local[below_rim[0]:below_rim[-1] + 1]
    inside = np.hypot(dwell[:, 0], dwell[:, 1]) <= inner_radius(spec)
    path = float(np.linalg.norm(np.diff(dwell, axis=0), axis=1).sum())
    fraction = float(inside.mean())
    figures = {"samples_below_rim": int(len(dwell)), "fraction_inside": round(fraction, 3),
               "path_inside_m": round(path, 3), **figures}
    if fraction < 0.95 or path < MIN_STIR_PATH:
        return Outcome(False, figures, "the tool left the container or hardly moved in it")
    if not len(before):
        return Outcome(False, figures, "the container is empty: nothing to stir")
    return Outcome.judged(moved >= MIN_CONTENTS_MOTION, figures,
                          f"the contents moved under {MIN_CONTENTS_MOTION} m")


def carried_spheres(scene: KitchenScene, tool: str, contents: tuple[str, ...]) -> tuple[tuple[int, ...], int]:
    """The spheres of ``contents`` lying in the spoon ``tool``'s bowl now (body ids), and how many spheres there are."""
    spec = scene.objects[tool].spec
    bodies = [body for name in contents if scene.objects[name].body is None for body in scene.objects[name].spheres]
    if not bodies:
        return (), 0
    local = to_local(scene.pose(tool), np.array([pb.getBasePositionAndOrientation(body, physicsClientId=scene.client)[0]
                                                 for body in bodies]))
    half_x, half_y, height = spec.size[0] / 2, spec.size[1] / 2, spec.size[2]
    carried = (np.abs(local[:, 0]) <= half_x) & (np.abs(local[:, 1]) <= half_y) & \
        (local[:, 2] >= 0.0) & (local[:, 2] <= height + 0.02)
    return tuple(body for body, inside in zip(bodies, carried) if inside), len(bodies)


def check_spread(scene: KitchenScene, bodies: tuple[int, ...], target: str) -> Outcome:
    """Do at least :data:`MIN_SCOOPED` of the spheres a tool carried (``bodies``) lie on top of ``target``?"""
    low, high = pb.getAABB(scene.objects[target].body, physicsClientId=scene.client)
    points = np.array([pb.getBasePositionAndOrientation(body, physicsClientId=scene.client)[0] for body in bodies]
                      or np.zeros((0, 3)))
    on = (points[:, 0] >= low[0]) & (points[:, 0] <= high[0]) & (points[:, 1] >= low[1]) & \
        (points[:, 1] <= high[1]) & (points[:, 2] >= high[2] - 0.01) & (points[:, 2] <= high[2] + 0.05)
    count = int(on.sum())
    cause = "the tool carried nothing to spread" if not bodies else \
        f"fewer than {MIN_SCOOPED} of the {len(bodies)} carried spheres lie on the target"
    return Outcome.judged(count >= MIN_SCOOPED, {"spheres_on_target": count, "spheres_carried": len(bodies)}, cause)


def check_scooped(carried: tuple[int, ...], spheres: int) -> Outcome:
    """Does the spoon carry at least :data:`MIN_SCOOPED` of the ``spheres`` (the ``carried`` ones)?"""
    return Outcome.judged(len(carried) >= MIN_SCOOPED, {"spheres_carried": len(carried), "spheres": spheres},
                          f"the spoon carries fewer than {MIN_SCOOPED} spheres")
