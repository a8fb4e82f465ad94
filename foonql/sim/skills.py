"""Per skill: how the scene's positions become the constraints of the harmonic motion.

Every generated motion starts at the object to move: all six degrees are
constrained at t = 1 to its pose (its frame: bottom centre, a spoon's tip;
angles as roll, pitch, yaw, zero upright). The target is met at a *key time*
t* of the motion, found on a first trajectory generated with the start
constraint only:

- pick-and-place: t* = T (the end); the object's bottom 1.5 cm above the
  target's support (inside base or top), or at the top of the items
  lying on a flat target (a sandwich's stack), at the target's centre (offset on a
  ring when other items are already there);
- pour, sprinkle: the container's lip (its rim point on the side it tilts
  to) is above the target's centre when the tilt reaches
  :data:`POUR_TILT_FRACTION` of its largest value (x, y), and 3 cm over
  the target's rim (pour) or 2 cm under it, inside its opening (sprinkle:
  the shaken-out pieces then fall in) at the largest tilt (z);
- stir, mix: the centroid of the dwell (the samples within 1 cm of the
  lowest height) goes to the container's centre, 2.5 cm over its base, and
  the path below the rim is kept inside the opening: nine of its samples
  are constrained, their horizontal offsets scaled to fit;
- scoop: a sweep along the base, tip first: on the handle's side of the
  container, at its centre (the lowest sample, the bowl's leading edge
  :data:`SCOOP_DEPTH` over its base, tipped 12 degrees tip down), on the
  tip's side; the end 12 cm over the container's rim, the bowl tipped back
  6 degrees (:data:`SCOOP_TILTS`).

The second generation adds, at t*, the start trajectory's position there
shifted by the gap between where its key point was and where it must be;
angles stay as the model generates them.
"""

from __future__ import annotations

import math

import numpy as np

from foonql.sim.bodies import inner_radius
from foonql.sim.robot import Pose
from foonql.sim.shapes import ShapeSpec

__all__ = ["SIDE_GRASP", "SPRINKLE_TILT", "TOOL_ELEVATION", "BLADE_CLEARANCE", "stroke_start", "SCOOP_DEPTH", "SCOOP_SWEEP", "SCOOP_MARGIN", "SCOOP_TILTS", "rotation_matrices", "key_constraints",
           "support_height", "place_offset"]

SIDE_GRASP = ("pour", "sprinkle")
"""Skills whose container is held on its side wall, the hand horizontal, so it can tilt far."""

_DEGREES = ("x", "y", "z")
POUR_TILT_FRACTION = 0.7
LIP_CLEARANCE = {"pour": 0.03, "sprinkle": 0.01}
SPRINKLE_TILT = 1.9
"""The shaker's tilt (rad, past horizontal) while it shakes: the demonstrations' 1.2 rad keeps an open shaker's grains in."""
STIR_MARGIN = 0.012
"""Metres a stirring tool's tip keeps from the container's wall (at least where the model would come closer)."""
STIR_POINTS = 9
"""How many samples of a stir's or mix's path below the rim are constrained to the container's opening."""
STIR_LEAD_IN = 0.1
"""Fraction of a stir's or mix's samples left free at its start, to go down from over the rim into the container."""
CHOP_STROKE = 0.07
"""Metres over its lowest sample within which a chop's knife is taken to be stroking."""
BLADE_CLEARANCE = 0.002
"""Height (m) of the knife's edge over the object's support at the bottom of a stroke."""
CRACK_HEIGHT = 0.05
"""Metres over a container's rim at which an egg is cracked or a fruit squeezed (its bottom)."""
LID_CLEARANCE = 0.005
"""Metres over the rim (cover) or the table (uncover) at which a lid is let go."""
SPREAD_TILT = math.radians(40)
"""How far (rad) a spreading spoon is tipped, open tip down, over what it spreads on (it is carried tipped back)."""
SPREAD_HEIGHT = 0.012
"""Height (m) of a spreading spoon's tip over the top of what it spreads on."""
SCOOP_DEPTH = 0.003
"""Height (m) of the lowest point of a scoop's bowl (its leading bottom edge) over the container's base."""

TOOL_ELEVATION = {"stir": math.radians(55), "mix": math.radians(55), "scoop": math.radians(20), "chop": 0.0, "mash": 0.0,
                  "spread": math.radians(-6)}
"""Elevation (rad) of a tool's handle over the horizontal at the start of each tool skill."""

SCOOP_SWEEP = 40
"""Samples (of 500) between a scoop's entry on the handle's side, its lowest point and its end on the tip's side."""
SCOOP_MARGIN = 0.006
"""Metres a scoop's sweep keeps the bowl's ends from the container's walls."""
SCOOP_TILTS = (math.radians(12), math.radians(-6))
"""The spoon bowl's tilt, its open tip down (rad), at the scoop's lowest point and as it lifts out.

The bowl enters tipped towards its open tip as the demonstrations do,
ploughs under the contents, tip first and nearly level, and comes up tipped
back towards the handle, so that what it took rolls against its back wall.
"""


def rotation_matrices(angles: np.ndarray) -> np.ndarray:
    """Rotation matrices R = Rz(psi) Ry(theta) Rx(phi) of angles (T, 3); shape (T, 3, 3)."""
    phi, theta, psi = angles[:, 0], angles[:, 1], angles[:, 2]
    cx, sx, cy, sy, cz, sz = np.cos(phi), np.sin(phi), np.cos(theta), np.sin(theta), np.cos(psi), np.sin(psi)
    return np.stack([
        np.stack([cz * cy, cz * sy * sx - sz * cx, cz * sy * cx + sz * sx], axis=-1),
        np.stack([sz * cy, sz * sy * sx + cz * cx, sz * sy * cx - cz * sx], axis=-1),
        np.stack([-sy, cy * sx, cy * cx], axis=-1),
    ], axis=1)


def support_height(spec: ShapeSpec) -> float:
    """Height above a body's bottom at which things put in or on it rest, in metres."""
    if spec.kind in ("round_container", "box_container"):
        return spec.wall
    return spec.extent[2]


def place_offset(spec: ShapeSpec, already_there: int, side_by_side: bool = False) -> tuple[float, float]:
    """Where in a target the next item goes: its centre, then around a ring of 40% its inner radius.

    Items put on a flat target are stacked at its centre, unless ``side_by_side``
    (the pieces of a cut object): then on a ring of 20% its footprint.
    """
    if already_there == 0:
        return (0.0, 0.0)
    ring = 0.4 * inner_radius(spec) if spec.is_container else (0.2 * spec.footprint_radius if side_by_side else 0.0)
    angle = 2.0 * math.pi * (already_there - 1) / 5.0
    return (ring * math.cos(angle), ring * math.sin(angle))


def _tilt(values: np.ndarray) -> np.ndarray:
    """Angle (rad) between the held object's up axis and the vertical, per sample of ``values`` (T, 6)."""
    return np.arccos(np.clip(rotation_matrices(values[:, 3:6])[:, 2, 2], -1.0, 1.0))


def _key_time(skill: str, values: np.ndarray) -> int:
    """The 0-based key sample of a first trajectory ``values`` (T, 6) of ``skill`` (pick-and-place, pour, sprinkle)."""
    if skill in ("pour", "sprinkle"):
        return int(np.argmax(_tilt(values)))
    return len(values) - 1


def _key_point(skill: str, values: np.ndarray, t: int, moved: ShapeSpec) -> np.ndarray:
    """Where the key point of ``skill`` (pick-and-place, pour, sprinkle) is at sample ``t`` of ``values``, in metres."""
    if skill in ("pour", "sprinkle"):
        lip = np.array([inner_radius(moved) + moved.wall, 0.0, moved.extent[2]])
        return values[t, :3] + rotation_matrices(values[t:t + 1, 3:6])[0] @ lip
    return values[t, :3].copy()


def key_constraints(skill: str, first: np.ndarray, moved: ShapeSpec, target: ShapeSpec, target_pose: Pose,
                    already_there: int = 0, stack_top: float | None = None,
                    side_by_side: bool = False) -> dict[int, dict[str, float]]:
    """The key-time constraints ``{t: {degree: value}}`` (1-based t) of one step.

    The degrees are ``"x"``, ``"y"``, ``"z"`` (positions in metres; pour and
    sprinkle constrain x and y at one time and z at another) and, for scoop
    and sprinkle, ``"theta"`` (the bowl's tilt; the shaker's, held at
    :data:`SPRINKLE_TILT` while it shakes, rad).

    Parameters
    ----------
    skill : str
        A canonical motion type of :data:`foonql.sim.mapping.SKILLS`.
    first : array, shape (T, 6)
        The trajectory generated with the start constraint only.
    moved, target : ShapeSpec
        The shapes of the moved object (or tool) and of the target.
    target_pose : Pose
        The target's frame in the scene.
    already_there : int
        How many items the target holds already (pick-and-place spreads them).
    stack_top : float, optional
        Height (in the target's frame, like ``target_pose``) of the top of
        the items lying on the target; a pick-and-place puts the object down
        over them, not into them.
    side_by_side : bool
        Put the object beside those already on a flat target (pieces), not on them.
    """
    centre = np.array(target_pose.position, dtype=float)
    rim = centre[2] + target.extent[2]
    base = centre[2] + support_height(target)
    if skill == "scoop":
        return _scoop_constraints(first, moved, target, centre, base, rim)
    if skill in ("cover", "uncover", "crack", "squeeze"):  # a lid onto the rim or the table; an egg or fruit over the rim
        lift = {"cover": rim + LID_CLEARANCE, "uncover": centre[2] + LID_CLEARANCE}.get(skill, rim + CRACK_HEIGHT)
        return {len(first): {"x": float(centre[0]), "y": float(centre[1]), "z": float(lift)}}
    if skill == "spread":
        return _spread_constraints(first, target, centre, centre[2] + target.extent[2] + SPREAD_HEIGHT,
                                   TOOL_ELEVATION["spread"] - SPREAD_TILT)
    if skill in ("chop", "mash"):
        return _chop_constraints(first, target, centre, centre[2] + BLADE_CLEARANCE)
    goal = centre.copy()
    if skill in ("stir", "mix"):
        goal[2] = base + 0.025
        return _stir_constraints(first, target, goal, rim)
    if skill == "pick-and-place":
        dx, dy = place_offset(target, already_there, side_by_side)
        goal += np.array([dx, dy, 0.0])
        goal[2] = base + 0.015 if stack_top is None or stack_top <= base else stack_top
    else:
        goal[2] = rim + LIP_CLEARANCE[skill]
    if skill == "sprinkle":
        first = first.copy()
        first[:, 4] *= SPRINKLE_TILT / max(float(first[:, 4].max()), 1e-6)
    t = _key_time(skill, first)
    shifted = first[t, :3] + goal - _key_point(skill, first, t, moved)
    if skill not in ("pour", "sprinkle"):
        return {t + 1: dict(zip(_DEGREES, shifted.tolist()))}
    tilt = _tilt(first)
    at = int(np.argmax(tilt >= POUR_TILT_FRACTION * tilt.max()))
    xy = first[at, :2] + goal[:2] - _key_point(skill, first, at, moved)[:2]
    constraints = {at + 1: dict(zip(_DEGREES[:2], xy.tolist()))}
    constraints.setdefault(t + 1, {})["z"] = float(shifted[2])
    if skill == "sprinkle":  # the shaker held tilted, its lip over the target's centre all the while
        held = np.flatnonzero(first[:, 4] >= 0.9 * SPRINKLE_TILT)
        for k in (int(held[0]), int(held[-1])):
            xy = first[k, :2] + goal[:2] - _key_point(skill, first, k, moved)[:2]
            constraints.setdefault(k + 1, {}).update(theta=SPRINKLE_TILT, x=float(xy[0]), y=float(xy[1]))
    return constraints


def _stir_constraints(first: np.ndarray, target: ShapeSpec, goal: np.ndarray,
                      rim: float) -> dict[int, dict[str, float]]:
    """A stir's or mix's key constraints: its path below the rim kept inside the container's opening.

    The first trajectory's dwell centroid goes to ``goal``; the samples that
    are then below the rim keep their heights about it, and their horizontal
    offsets from it are scaled down (never up) to lie within the container's
    inner radius less :data:`STIR_MARGIN`; :data:`STIR_POINTS` of them, evenly
    spaced, are constrained, none in the first :data:`STIR_LEAD_IN` of the
    motion (the demonstrations start 2 cm over their dwell, the tool 12 cm
    over the rim: constraining the start would make the tool jump down).
    """
    dwell = first[:, 2] <= first[:, 2].min() + 0.01
    centroid = first[dwell, :3].mean(axis=0)
    inside = np.flatnonzero(first[:, 2] - centroid[2] <= rim - goal[2])
    inside = inside[inside >= len(first) * STIR_LEAD_IN]
    offsets = first[inside, :3] - centroid
    spread = float(np.hypot(offsets[:, 0], offsets[:, 1]).max())
    scale = min(1.0, max(0.0, inner_radius(target) - STIR_MARGIN) / spread) if spread > 0 else 1.0
    picked = np.linspace(0, len(inside) - 1, STIR_POINTS).round().astype(int)
    return {int(inside[k]) + 1: dict(zip(_DEGREES, (goal + offsets[k] * (scale, scale, 1.0)).tolist()))
            for k in picked}


def stroke_start(values: np.ndarray) -> int:
    """The first sample of a chop's strokes: where the knife first comes within a stroke's height of its lowest."""
    low = values[:, 2].min()
    return int(np.argmax(values[:, 2] <= low + CHOP_STROKE))


def _chop_constraints(first: np.ndarray, target: ShapeSpec, centre: np.ndarray,
                      bottom: float) -> dict[int, dict[str, float]]:
    """A cut's key constraints: each stroke's lowest sample through the object down to ``bottom``.

    The strokes' lowest samples (local minima after :func:`stroke_start`)
    keep their horizontal offsets from their centroid, scaled down to 60%
    of the object's half width, about the object's ``centre``; their height
    is ``bottom`` (a knife's frame is at the middle of its edge: just over
    the object's support).
    """
    z = first[:, 2]
    begin = stroke_start(first)
    lows = [k for k in range(max(begin, 1), len(first) - 1) if z[k] <= z[k - 1] and z[k] < z[k + 1]
            and z[k] <= z.min() + CHOP_STROKE / 2]
    if not lows:
        lows = [int(np.argmin(z))]
    offsets = first[lows, :2] - first[lows, :2].mean(axis=0)
    spread = float(np.hypot(offsets[:, 0], offsets[:, 1]).max())
    half = 0.3 * min(target.extent[0], target.extent[1])
    scale = min(1.0, half / spread) if spread > 0 else 1.0
    return {k + 1: {"x": float(centre[0] + dx * scale), "y": float(centre[1] + dy * scale), "z": float(bottom)}
            for k, (dx, dy) in zip(lows, offsets)}


def _spread_constraints(first: np.ndarray, target: ShapeSpec, centre: np.ndarray,
                        height: float, theta: float) -> dict[int, dict[str, float]]:
    """A spread's key constraints: its low strokes drawn over the target's top at ``height``, tipped to ``theta``.

    The samples within 1 cm of the first trajectory's lowest (after the
    free lead-in) keep their horizontal offsets from their centroid, scaled
    down to 40% of the target's half width, about its centre;
    :data:`STIR_POINTS` of them are constrained, the tool's task-frame
    theta at ``theta`` (its bowl tipped over the target so its load slides
    out).
    """
    low = np.flatnonzero(first[:, 2] <= first[:, 2].min() + 0.01)
    low = low[low >= len(first) * STIR_LEAD_IN]
    if not len(low):
        low = np.array([int(np.argmin(first[:, 2]))])
    offsets = first[low, :2] - first[low, :2].mean(axis=0)
    spread = float(np.hypot(offsets[:, 0], offsets[:, 1]).max())
    half = 0.2 * min(target.extent[0], target.extent[1])
    scale = min(1.0, half / spread) if spread > 0 else 1.0
    picked = np.linspace(0, len(low) - 1, min(STIR_POINTS, len(low))).round().astype(int)
    return {int(low[k]) + 1: {"x": float(centre[0] + offsets[k, 0] * scale),
                              "y": float(centre[1] + offsets[k, 1] * scale), "z": float(height),
                              "theta": float(theta)} for k in picked}


def _scoop_constraints(first: np.ndarray, moved: ShapeSpec, target: ShapeSpec, centre: np.ndarray, base: float,
                       rim: float) -> dict[int, dict[str, float]]:
    """A scoop's key constraints: a sweep along the container's base, tip first, from wall to wall, then out.

    At the first trajectory's lowest sample the bowl is at the container's
    centre, tipped :data:`SCOOP_TILTS` [0] tip down, its leading edge
    :data:`SCOOP_DEPTH` over the base; :data:`SCOOP_SWEEP` samples before it
    the bowl is as low on the handle's side, and as many after it on the
    tip's side, each as far from the centre as the container's inner radius
    allows (less half the bowl and :data:`SCOOP_MARGIN`): the bowl ploughs
    along the base through the contents and pushes what it meets against
    the far wall, onto its floor. At the end it is 12 cm over the rim,
    tipped back by :data:`SCOOP_TILTS` [1]. The tilt is given as the task
    frame's theta: the handle is raised :data:`TOOL_ELEVATION` in that
    frame, so theta = elevation - tilt. A wide bowl is swept further than a
    jar; the path is then bent onto these points exactly
    (:func:`foonql.motion.generate.meet_constraints`).
    """
    low = int(np.argmin(first[:, 2]))
    half = moved.size[0] / 2 if moved.kind == "spoon" else moved.extent[0] / 2
    elevation = TOOL_ELEVATION["scoop"]
    low_tilt, out_tilt = SCOOP_TILTS
    reach = max(0.0, inner_radius(target) - half - SCOOP_MARGIN)
    z = float(base + SCOOP_DEPTH + half * math.sin(low_tilt))
    enter, leave = max(1, low - SCOOP_SWEEP), min(len(first) - 2, low + SCOOP_SWEEP)
    constraints = {enter + 1: {"x": float(centre[0] + reach), "y": float(centre[1]), "z": z},
                   low + 1: {"x": float(centre[0]), "y": float(centre[1]), "z": z, "theta": elevation - low_tilt},
                   leave + 1: {"x": float(centre[0] - reach), "y": float(centre[1]), "z": z},
                   len(first): {"x": float(centre[0]), "y": float(centre[1]), "z": float(rim + 0.12),
                                "theta": elevation - out_tilt}}
    return constraints
