"""Primitive pybullet bodies for the kitchen: containers of box walls, utensils, spheres.

pybullet_data has no kitchenware, so every container is a compound of boxes:
a base plus walls (four for a box container, ``segments`` placed around a
circle for a round one). A body's frame sits at the centre of its bottom face,
so its base position is where it stands on the table (the centre of mass
is put there too, which keeps containers upright); a spoon's frame sits at
the bottom of its scoop, its tip, with the handle along +x at the scoop's rim.
A spoon's bowl is a tray open at the tip (-x): a floor, a back wall at the
handle and two side walls, so that, pushed tip first along a container's
base, it takes the pieces in front of it onto its floor, as a scoop does.
"""

from __future__ import annotations

import math

import pybullet as pb

from foonql.errors import SimulationError
from foonql.sim.shapes import ShapeSpec

__all__ = ["create_body", "create_sphere_shapes", "grasp_offset", "inner_radius", "rim_height"]

_IDENTITY = (0.0, 0.0, 0.0, 1.0)
_SIDE_GRASP_HEIGHT = 0.065


def _boxes(spec: ShapeSpec) -> list[tuple[tuple[float, float, float], tuple[float, float, float], tuple]]:
    """The (half extents, centre, orientation) of each box of a compound shape."""
    wall = spec.wall
    if spec.kind == "round_container":
        r, h, n = spec.radius, spec.height, spec.segments
        side = 2 * r * math.tan(math.pi / n) + wall
        base = ((r * math.cos(math.pi / n), r * math.cos(math.pi / n), wall / 2), (0, 0, wall / 2), _IDENTITY)
        walls = [((wall / 2, side / 2, (h - wall) / 2),
                  ((r - wall / 2) * math.cos(a), (r - wall / 2) * math.sin(a), (h + wall) / 2),
                  pb.getQuaternionFromEuler((0, 0, a)))
                 for a in (2 * math.pi * k / n for k in range(n))]
        return [base, *walls]
    if spec.kind == "box_container":
        x, y, h = (s / 2 for s in spec.size)
        return [((x, y, wall / 2), (0, 0, wall / 2), _IDENTITY),
                ((wall / 2, y, h), (x - wall / 2, 0, h), _IDENTITY),
                ((wall / 2, y, h), (-x + wall / 2, 0, h), _IDENTITY),
                ((x, wall / 2, h), (0, y - wall / 2, h), _IDENTITY),
                ((x, wall / 2, h), (0, -y + wall / 2, h), _IDENTITY)]
    if spec.kind == "spoon":
        x, y, h = (s / 2 for s in spec.size)
        handle = ((spec.handle / 2, 0.008, 0.004), (x + spec.handle / 2, 0, 2 * h), _IDENTITY)
        return [((x, y, wall / 2), (0, 0, wall / 2), _IDENTITY),
                ((wall / 2, y, h), (x - wall / 2, 0, h), _IDENTITY),
                ((x, wall / 2, h), (0, y - wall / 2, h), _IDENTITY),
                ((x, wall / 2, h), (0, -y + wall / 2, h), _IDENTITY),
                handle]
    raise SimulationError(f"kind {spec.kind!r} is not a compound shape")


def _shapes(spec: ShapeSpec, client: int) -> tuple[int, int]:
    """Create the collision and visual shapes of ``spec``; return their ids."""
    colour = list(spec.colour)
    if spec.kind in ("round_container", "box_container", "spoon"):
        boxes = _boxes(spec)
        half = [list(b[0]) for b in boxes]
        pos = [list(b[1]) for b in boxes]
        orn = [list(b[2]) for b in boxes]
        types = [pb.GEOM_BOX] * len(boxes)
        collision = pb.createCollisionShapeArray(types, halfExtents=half, collisionFramePositions=pos,
                                                 collisionFrameOrientations=orn, physicsClientId=client)
        visual = pb.createVisualShapeArray(types, halfExtents=half, visualFramePositions=pos,
                                           visualFrameOrientations=orn, rgbaColors=[colour] * len(boxes),
                                           physicsClientId=client)
        return collision, visual
    if spec.kind == "box":
        half = [s / 2 for s in spec.size]
        frame = [0, 0, half[2]]
        return (pb.createCollisionShape(pb.GEOM_BOX, halfExtents=half, collisionFramePosition=frame,
                                        physicsClientId=client),
                pb.createVisualShape(pb.GEOM_BOX, halfExtents=half, visualFramePosition=frame,
                                     rgbaColor=colour, physicsClientId=client))
    if spec.kind == "cylinder":
        frame = [0, 0, spec.height / 2]
        return (pb.createCollisionShape(pb.GEOM_CYLINDER, radius=spec.radius, height=spec.height,
                                        collisionFramePosition=frame, physicsClientId=client),
                pb.createVisualShape(pb.GEOM_CYLINDER, radius=spec.radius, length=spec.height,
                                     visualFramePosition=frame, rgbaColor=colour, physicsClientId=client))
    if spec.kind == "sphere":
        frame = [0, 0, spec.radius]
        return (pb.createCollisionShape(pb.GEOM_SPHERE, radius=spec.radius, collisionFramePosition=frame,
                                        physicsClientId=client),
                pb.createVisualShape(pb.GEOM_SPHERE, radius=spec.radius, visualFramePosition=frame,
                                     rgbaColor=colour, physicsClientId=client))
    raise SimulationError(f"kind {spec.kind!r} of {spec.label!r} is not a single body")


def create_body(spec: ShapeSpec, position: tuple[float, float, float], client: int, yaw: float = 0.0) -> int:
    """Create the rigid body of ``spec`` standing at ``position``; return its body id."""
    collision, visual = _shapes(spec, client)
    body = pb.createMultiBody(baseMass=spec.mass, baseCollisionShapeIndex=collision,
                              baseVisualShapeIndex=visual, basePosition=list(position),
                              baseOrientation=pb.getQuaternionFromEuler((0, 0, yaw)),
                              useMaximalCoordinates=True, physicsClientId=client)
    pb.changeDynamics(body, -1, lateralFriction=spec.friction,
                      spinningFriction=0.001, rollingFriction=0.001, restitution=0.0,
                      activationState=pb.ACTIVATION_STATE_ENABLE_SLEEPING, physicsClientId=client)
    return body


def create_sphere_shapes(spec: ShapeSpec, client: int) -> tuple[int, int]:
    """The collision and visual shape shared by every sphere of pourable ``spec``."""
    return (pb.createCollisionShape(pb.GEOM_SPHERE, radius=spec.radius, physicsClientId=client),
            pb.createVisualShape(pb.GEOM_SPHERE, radius=spec.radius, rgbaColor=list(spec.colour),
                                 physicsClientId=client))


def inner_radius(spec: ShapeSpec) -> float:
    """Radius of the free space inside a container (half the smaller inner side for boxes)."""
    if spec.kind == "round_container":
        return spec.radius * math.cos(math.pi / spec.segments) - spec.wall
    x, y, _ = spec.extent
    return min(x, y) / 2 - (spec.wall if spec.kind in ("box_container", "spoon") else 0.0)


def rim_height(spec: ShapeSpec) -> float:
    """Height of the top of the body above its bottom face, in metres."""
    return spec.extent[2]


def grasp_offset(spec: ShapeSpec, side: bool) -> tuple[float, float, float]:
    """Where the gripper holds the body, in the body frame.

    Utensils are held at the end of the handle; with ``side`` the body is
    held on its wall facing -y (for pouring, the hand horizontal), at 60% of
    its height but at least 6.5 cm over its bottom, so the hand clears the
    table; otherwise from above at the middle of its top.
    """
    if spec.kind == "spoon":
        return (spec.size[0] / 2 + spec.handle * 0.8, 0.0, spec.size[2])
    if spec.kind == "box" and spec.role == "utensil":
        return (spec.size[0] * 0.3, 0.0, spec.size[2])
    _, y, z = spec.extent
    if side:
        return (0.0, -y / 2, max(0.6 * z, _SIDE_GRASP_HEIGHT))
    return (0.0, 0.0, z)
