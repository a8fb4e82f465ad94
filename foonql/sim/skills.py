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
  the shaken-out pieces then fall in) at the largest tilt (z); a wide
  source's lip, which swings back past the target's opening as it tips
  on, is held within it at the largest tilt (:data:`POUR_LIP_MARGIN`,
  :data:`POUR_THROW`);
- stir, mix: the centroid of the dwell (the samples within 1 cm of the
  lowest height) goes to the container's centre, 2.5 cm over its base, and
  the path below the rim is kept inside the opening: nine of its samples
  are constrained, their horizontal offsets scaled to fit;
- scoop: the spoon's open tip follows the container's shape: down on the
  handle's side, along the base :data:`SCOOP_DEPTH` over it to the far
  wall, up that wall until it is level with the rim, out tipped back
  (:data:`SCOOP_TILTS`); tipped all the while just enough that its
  straight handle passes the near rim (:func:`scoop_tilt`), points every
  :data:`SCOOP_EVERY` samples constrained;
- spread: down to the target's end, tipped out (:data:`SPREAD_TILT`), two
  strokes across its top and back, up; flip (:mod:`foonql.sim.turning`):
  lifted, rolled half way round over the target, let fall face down.

Skills of :data:`EXACT_SKILLS` take the model's own path (generated from
the start constraint only) bent exactly onto their many key points.

For the others the second generation adds, at t*, the start trajectory's position there
shifted by the gap between where its key point was and where it must be;
angles stay as the model generates them.
"""

from __future__ import annotations

import math

import numpy as np

from foonql.motion.demonstrations import minimum_jerk
from foonql.sim.bodies import inner_radius
from foonql.sim.robot import Pose
from foonql.sim.shapes import ShapeSpec

__all__ = ["SIDE_GRASP", "EXACT_SKILLS", "SPRINKLE_TILT", "TOOL_ELEVATION", "BLADE_CLEARANCE", "stroke_start", "SCOOP_DEPTH", "SCOOP_SWEEP", "SCOOP_RISE", "SCOOP_EVERY", "SCOOP_MARGIN",
           "SPREAD_STROKES", "SPREAD_REACH", "SCOOP_RIM_CLEARANCE", "SCOOP_LEAST_TILT", "SCOOP_STEEPEST", "SCOOP_TILTS", "scoop_tilt", "rotation_matrices", "key_constraints",
           "support_height", "place_offset"]

SIDE_GRASP = ("pour", "sprinkle")
"""Skills whose container is held on its side wall, the hand horizontal, so it can tilt far."""

EXACT_SKILLS = ("scoop", "flip", "spread")
"""Skills whose generated path is bent onto its key constraints exactly (more than the harmonics fit)."""
_DEGREES = ("x", "y", "z")
POUR_TILT_FRACTION = 0.7
POUR_LIP_MARGIN = 0.008
"""Metres inside the target's opening a pour's lip is kept at its largest tilt (see :func:`key_constraints`)."""
POUR_THROW = 0.2
"""How far (as a share of the source's height) what leaves a tipped source's lip is thrown on towards the target."""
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
SPREAD_HEIGHT = 0.003
"""Height (m) of a spreading spoon's open tip over the top of what it spreads on."""
SPREAD_STROKES = 2
"""Strokes to the far end of the target and back that a spread makes."""
SPREAD_REACH = 0.5
"""Fraction of the target's half length (its shorter side) a spread's strokes reach from its centre."""
SCOOP_DEPTH = 0.001
"""Height (m) of a scoop's open tip (its bowl's leading bottom edge) over the container's base as it sweeps."""

TOOL_ELEVATION = {"stir": math.radians(55), "mix": math.radians(55), "scoop": math.radians(20), "chop": 0.0, "mash": 0.0,
                  "spread": math.radians(-6)}
"""Elevation (rad) of a tool's handle over the horizontal at the start of each tool skill."""

SCOOP_SWEEP = 40
"""Samples (of 500) between a scoop's entry on the handle's side, its lowest point and the far wall."""
SCOOP_RISE = 60
"""Samples (of 500) in which a scoop's tip rises up the far wall until the bowl's floor is level with the rim."""
SCOOP_EVERY = 10
"""A scoop's path is constrained every this many samples (its tilt must hold between them)."""
SCOOP_MARGIN = 0.002
"""Metres a scoop's sweep keeps the bowl's ends from the container's walls."""
SCOOP_RIM_CLEARANCE = -0.02
"""Metres a scooping spoon's handle line keeps over the container's near rim, reckoned at the rim's inner edge.

Negative: the line from the top of the bowl's back wall may pass 2 cm
under that edge, as a spoon's neck rests on a jar's rim; the handle,
narrower than the bowl, rising and 4 mm under that line, then grazes the
wall's top (measured: a jar moved 1.5-4.6 mm and a bowl 7 mm during a scoop,
against about 10 mm with the line clear of the edge).
"""
SCOOP_LEAST_TILT = math.radians(5)
"""The least tilt (rad, open tip down) of a spoon's bowl in the container: its leading edge goes under the pieces."""
SCOOP_STEEPEST = math.radians(60)
"""The steepest a spoon's bowl is tipped in a container (a narrow deep one would ask more)."""
SCOOP_TILTS = (SCOOP_LEAST_TILT, math.radians(-6))
"""The spoon bowl's tilt, its open tip down (rad), at its least in the container and as it lifts out over the rim.

In the container the bowl is tipped only as much as its handle needs to
clear the near rim (:func:`scoop_tilt`); it comes out tipped back towards
the handle, so that what it took rolls against its back wall.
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
    if skill == "flip":
        from foonql.sim.turning import flip_constraints

        return flip_constraints(first, moved, target, centre, base)
    if skill == "spread":
        return _spread_constraints(first, moved, target, centre, centre[2] + target.extent[2])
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
    if skill == "pour":
        drift = _key_point(skill, first, t, moved)[:2] - _key_point(skill, first, at, moved)[:2]
        inside = max(0.0, inner_radius(target) - POUR_LIP_MARGIN) + POUR_THROW * moved.extent[2]
        if float(np.hypot(*drift)) > inside:  # a wide source's lip swings back past the opening as it tips on
            kept = goal[:2] + drift * inside / float(np.hypot(*drift))
            constraints[t + 1].update(zip(_DEGREES[:2], (first[t, :2] + kept - _key_point(skill, first, t,
                                                                                          moved)[:2]).tolist()))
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


def _spread_constraints(first: np.ndarray, moved: ShapeSpec, target: ShapeSpec, centre: np.ndarray,
                        top: float) -> dict[int, dict[str, float]]:
    """A spread's key constraints: down to one end of the target, tipped out, strokes across its top, up.

    The spoon's frame (the middle of its bowl's floor) goes, by a quarter
    of the motion, to over the target's end on the handle's side (+x) with
    its open tip :data:`SPREAD_HEIGHT` over the target's top, tips forward
    to :data:`SPREAD_TILT` by 40% (its load slides out over the tip onto
    the target), strokes to the far end and back :data:`SPREAD_STROKES`
    times across :data:`SPREAD_REACH` of the target's half length, the tip
    dragging the paste, and lifts 6 cm by the end, tipped back again.
    Points every :data:`SCOOP_EVERY` samples on minimum-jerk profiles; the
    path is bent onto them exactly. The tilt is given as the task frame's
    theta (theta = :data:`TOOL_ELEVATION` - tilt, as for a scoop).
    """
    last = len(first)
    half = _bowl(moved)[0] / 2
    elevation = TOOL_ELEVATION["spread"]
    reach = SPREAD_REACH * min(target.extent[0], target.extent[1]) / 2

    def frame(x: float, tilt: float) -> tuple[float, float, float]:
        return (x + half * math.cos(tilt), top + SPREAD_HEIGHT + half * math.sin(tilt), tilt)

    carried = (0.0, top + 0.04, elevation)  # where the tool was lifted to, its tilt as carried (tipped back)
    stages = [(1, carried), (last // 4, frame(reach, 0.0)), (2 * last // 5, frame(reach, SPREAD_TILT))]
    stroke = (17 * last // 20 - 2 * last // 5) // (2 * SPREAD_STROKES)
    for k in range(2 * SPREAD_STROKES):
        stages.append((2 * last // 5 + (k + 1) * stroke, frame(-reach if k % 2 == 0 else reach, SPREAD_TILT)))
    stages.append((last, (reach, top + 0.06, elevation)))
    constraints = {}
    for (t0, (x0, z0, r0)), (t1, (x1, z1, r1)) in zip(stages, stages[1:]):
        for t in range(t0 + SCOOP_EVERY if t0 == 1 else t0, t1 + 1, SCOOP_EVERY):
            share = float(minimum_jerk(np.array((t - t0) / max(t1 - t0, 1))))
            constraints[t] = {"x": float(centre[0] + x0 + share * (x1 - x0)), "y": float(centre[1]),
                              "z": float(z0 + share * (z1 - z0)),
                              "theta": float(elevation - (r0 + share * (r1 - r0)))}
    x, z, tilt = stages[-1][1]
    constraints[last] = {"x": float(centre[0] + x), "y": float(centre[1]), "z": float(z), "theta": float(elevation - tilt)}
    return constraints


def scoop_tilt(target: ShapeSpec, moved: ShapeSpec, x: float, z: float, rim: float) -> float:
    """The least tilt (rad, open tip down) at which a straight spoon's handle clears the container's near rim.

    The spoon's frame (the middle of its bowl's floor) is at ``x`` along the
    sweep (from the container's axis, its handle towards +x: the near wall
    is at the inner radius on that side) and at height ``z``; its handle
    runs along the floor from the top of the bowl's back wall, so it must
    rise over the near wall :data:`SCOOP_RIM_CLEARANCE` above ``rim``.
    Never less than :data:`SCOOP_LEAST_TILT`, never more than
    :data:`SCOOP_STEEPEST`.
    """
    distance = max(inner_radius(target) - x, 0.01)
    needed = math.atan2(rim + SCOOP_RIM_CLEARANCE - z - _bowl(moved)[1], distance)
    return min(SCOOP_STEEPEST, max(SCOOP_LEAST_TILT, needed))


def _bowl(moved: ShapeSpec) -> tuple[float, float]:
    """A scooping tool's bowl length and wall height (a flat tool's length and thickness)."""
    return (moved.size[0], moved.size[2]) if moved.kind == "spoon" else (moved.extent[0], moved.extent[2])


def _tip_at(target: ShapeSpec, moved: ShapeSpec, tip_x: float, tip_z: float,
            rim: float) -> tuple[float, float, float]:
    """The spoon's frame (x, z) and tilt that put its open tip's bottom edge at (``tip_x``, ``tip_z``).

    The tip is half the bowl's length ahead (-x) of the frame, lower by the
    tilt; the tilt is :func:`scoop_tilt`'s for the frame (found by fixed
    point, two rounds suffice: the tilt changes slowly with the frame).
    """
    half = _bowl(moved)[0] / 2
    x, z, tilt = tip_x + half, tip_z, SCOOP_LEAST_TILT
    for _ in range(3):
        tilt = scoop_tilt(target, moved, x, z, rim)
        x, z = tip_x + half * math.cos(tilt), tip_z + half * math.sin(tilt)
    return x, z, tilt


def _scoop_constraints(first: np.ndarray, moved: ShapeSpec, target: ShapeSpec, centre: np.ndarray, base: float,
                       rim: float) -> dict[int, dict[str, float]]:
    """A scoop's key constraints: down, along the base tip first, up the far wall, out: the container's shape.

    The spoon's open tip follows the container: it goes down on the
    handle's side, sweeps along the base :data:`SCOOP_DEPTH` over it, tip
    first, from where the bowl's back clears the near wall to
    :data:`SCOOP_MARGIN` from the far wall (:data:`SCOOP_SWEEP` samples each
    side of the first trajectory's lowest one: a wide bowl is swept further
    than a jar), pushing what it meets against the far wall and onto its
    floor; it then rises up that wall (:data:`SCOOP_RISE` samples), whose
    face holds the load on the floor behind the open tip, until the tip
    is level with the rim, goes over it tipped back by :data:`SCOOP_TILTS`
    [1] and ends 12 cm over the rim at the centre. All along, the bowl is
    tipped (open tip down) just enough for its straight handle to clear the
    near rim (:func:`scoop_tilt`): steep in a deep jar, nearly level in a
    pan; the tilt is given as the task frame's theta (the handle is raised
    :data:`TOOL_ELEVATION` in that frame, so theta = elevation - tilt).
    Points every :data:`SCOOP_EVERY` samples are constrained; the path is
    then bent onto them exactly (:func:`foonql.motion.generate.meet_constraints`).
    """
    low = int(np.argmin(first[:, 2]))
    length, height = _bowl(moved)
    elevation = TOOL_ELEVATION["scoop"]
    inner = inner_radius(target)
    floor = float(base + SCOOP_DEPTH)
    top = rim  # the floor's leading edge level with the rim: the far wall holds the load to there
    last = len(first)
    enter = max(2, low - SCOOP_SWEEP)
    wall = min(last - 3 * SCOOP_EVERY, low + SCOOP_SWEEP)
    risen = min(last - 2 * SCOOP_EVERY, wall + SCOOP_RISE)
    over = min(last - SCOOP_EVERY, risen + SCOOP_EVERY * 2)
    lead = max(2, round(last * STIR_LEAD_IN))

    def far_tip(tip_z: float) -> float:  # the front of the side walls, leaning forward, kept off the far wall
        tilt = _tip_at(target, moved, -(inner - SCOOP_MARGIN), tip_z, rim)[2]
        return -(inner - SCOOP_MARGIN - height * math.sin(tilt))

    near_tip = inner - SCOOP_MARGIN - length * math.cos(_tip_at(target, moved, 0.0, floor, rim)[2])
    points: dict[int, tuple[float, float, float]] = {}

    def segment(begin: int, end: int, tip0: tuple[float, float], tip1: tuple[float, float], along_wall: bool) -> None:
        for k in range(begin, end + 1, SCOOP_EVERY):
            share = (k - begin) / max(end - begin, 1)
            tip_z = tip0[1] + share * (tip1[1] - tip0[1])
            tip_x = far_tip(tip_z) if along_wall else tip0[0] + share * (tip1[0] - tip0[0])
            points[k] = _tip_at(target, moved, tip_x, tip_z, rim)

    near_tip = max(near_tip, far_tip(floor))
    segment(lead, enter, (near_tip, rim + 0.01), (near_tip, floor), False)
    segment(enter, wall, (near_tip, floor), (far_tip(floor), floor), False)
    segment(wall, risen, (0.0, floor), (0.0, top), True)
    constraints = {k: {"x": float(centre[0] + x), "y": float(centre[1]), "z": float(z),
                       "theta": float(elevation - tilt)} for k, (x, z, tilt) in points.items()}
    out = _tip_at(target, moved, far_tip(top), rim + 0.01, rim)
    constraints[over] = {"x": float(centre[0] + out[0]), "y": float(centre[1]), "z": float(out[1]),
                         "theta": float(elevation - SCOOP_TILTS[1])}
    constraints[last] = {"x": float(centre[0]), "y": float(centre[1]), "z": float(rim + 0.12),
                         "theta": float(elevation - SCOOP_TILTS[1])}
    return constraints
