"""Cutting: where a knife's strokes went through a body, and the body replaced by its pieces.

A cut (chop, slice, dice, cut, mince) moves the knife, blade down, by the
chop model's strokes over the object. A stroke cuts where the blade's edge
went below :data:`CUT_DEPTH` of the object's height inside its footprint
(:func:`cut_offsets`, from the knife's sampled positions); the cut planes are
perpendicular to the direction the strokes advance in. :func:`split` then
replaces the object's body, or each piece of an object cut before, by the
pieces between the planes: boxes of its colour, standing where it stood. A
knife that never went through leaves the body whole, which the outcome check
(:func:`check_cut`) fails.

A mash moves a fork or masher by the same strokes: where one went through
the object (as a cut's would), :func:`mash` replaces its bodies by
:data:`PASTE_SPHERES` spheres of paste, in its colour, where it lay;
:func:`check_mashed` then asks that most of them stay there.
"""

from __future__ import annotations

import math

import numpy as np
import pybullet as pb

from foonql.sim.bodies import create_body, create_sphere_shapes
from foonql.sim.outcomes import Outcome
from foonql.sim.scene import KitchenScene, SceneObject
from foonql.sim.shapes import ShapeSpec

__all__ = ["CUT_DEPTH", "MAX_CUTS", "PASTE_SPHERES", "PASTE_RADIUS", "expected_pieces", "cut_offsets", "split",
           "check_cut", "mash", "check_mashed"]

CUT_DEPTH = 0.25
"""A stroke cuts where the blade's edge goes below this fraction of the object's height."""

MAX_CUTS = 3
"""At most this many cut planes per step (the pieces are picked one by one later)."""

PASTE_SPHERES = 12
"""Spheres a mashed object becomes."""
PASTE_RADIUS = 0.009
"""Radius (m) of a paste sphere."""
PASTE_KEPT = 0.8
"""Fraction of a mashed object's paste that must stay where it lay."""

_GAP = 0.002
_EDGE = 0.004
_HALVED = ("halved", "cut in half", "split")


def expected_pieces(states: tuple[str, ...]) -> int:
    """How many pieces at least the output states ask for: 2 when halved, else 3 (sliced, chopped, diced, ...)."""
    return 2 if any(state in _HALVED for state in states) else 3


def cut_offsets(scene: KitchenScene, name: str, edges: np.ndarray, normal: np.ndarray, most: int) -> list[float]:
    """Where the knife's strokes cut the object ``name``: offsets (m) along ``normal`` from its centre.

    ``edges`` (N, 3) are the blade edge's world positions during the motion;
    a run of consecutive samples under :data:`CUT_DEPTH` of the object's
    height and inside its footprint is one stroke, cutting at its mean
    offset. Offsets within 4 mm of the object's side, or closer than a
    sixth of its width to one already taken, are dropped; at most ``most`` are kept, nearest the centre
    first.
    """
    centre, bottom, top, half = _extent(scene, name, normal)
    depth = bottom + CUT_DEPTH * (top - bottom)
    relative = edges[:, :2] - centre[:2]
    along = relative @ normal[:2]
    across = np.linalg.norm(relative - along[:, None] * normal[:2], axis=1)
    cutting = (edges[:, 2] <= depth) & (np.abs(along) < half) & (across < half)
    offsets: list[float] = []
    for run in np.split(np.flatnonzero(cutting), np.flatnonzero(np.diff(np.flatnonzero(cutting)) > 1) + 1):
        if len(run):
            offsets.append(float(along[run].mean()))
    kept: list[float] = []
    for offset in sorted(offsets, key=abs):
        if len(kept) < most and abs(offset) < half - _EDGE and all(abs(offset - other) >= half / 3 for other in kept):
            kept.append(offset)
    return sorted(kept)


def _extent(scene: KitchenScene, name: str, normal: np.ndarray) -> tuple[np.ndarray, float, float, float]:
    """The object's centre (x, y of its bodies' boxes), bottom and top heights, and half width along ``normal``."""
    boxes = [pb.getAABB(body, physicsClientId=scene.client) for body in scene.bodies(name)]
    low = np.min([box[0] for box in boxes], axis=0)
    high = np.max([box[1] for box in boxes], axis=0)
    centre = (low + high) / 2
    half = float(np.abs((high - low)[:2] / 2) @ np.abs(normal[:2]))
    return centre, float(low[2]), float(high[2]), max(half, 0.01)


def split(scene: KitchenScene, name: str, offsets: list[float], normal: np.ndarray) -> int:
    """Replace the object ``name`` by its pieces between the cut planes at ``offsets``; return the piece count.

    Each body of the object the planes cross is removed and replaced by box
    pieces as tall as it, spanning its width along the blade, separated by
    the planes (and 2 mm); bodies no plane crosses stay. The object then
    stands for the group of its pieces (like a pourable's spheres).
    """
    obj = scene.objects[name]
    heading = math.atan2(normal[1], normal[0]) - math.pi / 2
    pieces: list[SceneObject] = [scene.objects[piece] for piece in obj.pieces]
    centre, _, _, _ = _extent(scene, name, normal)
    for body in scene.bodies(name):
        low, high = (np.array(corner) for corner in pb.getAABB(body, physicsClientId=scene.client))
        middle = (low + high) / 2
        half_along = float(np.abs((high - low)[:2] / 2) @ np.abs(normal[:2]))
        length = float(np.abs((high - low)[:2]) @ np.abs(np.array([-normal[1], normal[0]])))
        here = float((middle[:2] - centre[:2]) @ normal[:2])
        planes = [o - here for o in offsets if abs(o - here) < half_along - _EDGE]
        if not planes:
            if not obj.pieces:
                pieces.append(SceneObject(f"{name} piece", obj.label, obj.spec, body=body))
            continue
        pieces = [piece for piece in pieces if piece.body != body]
        edges = [-half_along, *planes, half_along]
        mass = pb.getDynamicsInfo(body, -1, physicsClientId=scene.client)[0] or obj.spec.mass
        pb.removeBody(body, physicsClientId=scene.client)
        for start, end in zip(edges, edges[1:]):
            width = end - start - _GAP
            spec = ShapeSpec(f"{obj.label} piece", "box", "ingredient", mass * (end - start) / (2 * half_along),
                             obj.spec.colour, size=(length * 0.9, width, float(high[2] - low[2])),
                             friction=obj.spec.friction)
            spot = middle[:2] + normal[:2] * (start + end) / 2
            piece = create_body(spec, (float(spot[0]), float(spot[1]), float(low[2]) + 0.001), scene.client,
                                yaw=heading)
            pieces.append(SceneObject(f"{name} piece", obj.label, spec, body=piece))
    for old in obj.pieces:
        del scene.objects[old]
    named = []
    for number, piece in enumerate(pieces, 1):
        piece.name = f"{name} piece {number}"
        scene.objects[piece.name] = piece
        named.append(piece.name)
    obj.body, obj.spheres, obj.pieces = None, tuple(piece.body for piece in pieces), tuple(named)
    return len(pieces)


def check_cut(pieces: int, expected: int, offsets: list[float]) -> Outcome:
    """Is the object in at least ``expected`` pieces after the knife's ``offsets`` cuts?"""
    return Outcome.judged(pieces >= expected, {"pieces": pieces, "pieces_expected": expected, "cuts": len(offsets)},
                          "the knife never went through the object" if not offsets else
                          f"{pieces} pieces, fewer than the {expected} the output state asks for")


def mash(scene: KitchenScene, name: str) -> tuple[np.ndarray, np.ndarray]:
    """Replace every body of the object ``name`` by :data:`PASTE_SPHERES` spheres of paste where it lay.

    The spheres fill its bounding box's footprint on a grid, layer over
    layer from its bottom; the object then stands for them (as a pourable's
    spheres). Returns the box's low and high corners (where the paste must stay).
    """
    obj = scene.objects[name]
    boxes = [pb.getAABB(body, physicsClientId=scene.client) for body in scene.bodies(name)]
    low, high = np.min([b[0] for b in boxes], axis=0), np.max([b[1] for b in boxes], axis=0)
    for body in scene.bodies(name):
        pb.removeBody(body, physicsClientId=scene.client)
    for old in obj.pieces:
        del scene.objects[old]
    spec = ShapeSpec(f"mashed {obj.label}", "spheres", "pourable", obj.spec.mass / PASTE_SPHERES, obj.spec.colour,
                     radius=PASTE_RADIUS, friction=0.9, count=PASTE_SPHERES)
    pitch = 2.05 * PASTE_RADIUS
    middle = (low + high) / 2
    columns = max(1, int((high[0] - low[0]) // pitch)), max(1, int((high[1] - low[1]) // pitch))
    per_layer = columns[0] * columns[1]
    centres = [(middle[0] + (k % columns[0] - (columns[0] - 1) / 2) * pitch,
                middle[1] + (k % per_layer // columns[0] - (columns[1] - 1) / 2) * pitch,
                low[2] + PASTE_RADIUS * (1.05 + 2.1 * (k // per_layer))) for k in range(PASTE_SPHERES)]
    collision, visual = create_sphere_shapes(spec, scene.client)
    spheres = pb.createMultiBody(spec.mass, collision, visual, batchPositions=[list(c) for c in centres],
                                 useMaximalCoordinates=True, physicsClientId=scene.client)
    spheres = tuple(spheres) if isinstance(spheres, (list, tuple)) else (spheres,)
    for sphere in spheres:
        pb.changeDynamics(sphere, -1, lateralFriction=spec.friction, restitution=0.0, physicsClientId=scene.client)
    obj.body, obj.spheres, obj.pieces, obj.spec = None, spheres, (), spec
    return low, high


def check_mashed(scene: KitchenScene, name: str, strokes: list[float],
                 where: tuple[np.ndarray, np.ndarray] | None) -> Outcome:
    """Did the strokes mash the object ``name``, and does its paste lie where it was (``where``, its old box)?

    Done when a stroke went through it and at least :data:`PASTE_KEPT` of
    its paste spheres lie within its old footprint (3 cm around), under
    its old top.
    """
    if where is None:
        return Outcome(False, {"strokes": 0, "paste": 0, "paste_in_place": 0},
                       "the tool never went through the object")
    low, high = where
    points = scene.sphere_positions(name)
    kept = int(((points[:, 0] >= low[0] - 0.03) & (points[:, 0] <= high[0] + 0.03) & (points[:, 1] >= low[1] - 0.03)
                & (points[:, 1] <= high[1] + 0.03) & (points[:, 2] <= high[2])).sum())
    return Outcome.judged(kept >= PASTE_KEPT * len(points), {"strokes": len(strokes), "paste": len(points),
                                                              "paste_in_place": kept},
                          f"under {PASTE_KEPT:.0%} of the paste lies where the object was")
