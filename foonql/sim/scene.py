"""The headless pybullet kitchen: a table, a Franka Panda and the objects of a task.

:class:`KitchenScene` is a context manager owning one pybullet client in
DIRECT mode (no display, no GPU); every pybullet call passes its
``physicsClientId``. The kitchen counter (:data:`COUNTER_HALF_EXTENTS`) has
its top at z = 0, over a floor 0.9 m below; the arm stands on it at the
origin facing +x. Time advances only through :meth:`KitchenScene.step`,
by a fixed time step, so a run is repeatable for a given seed.
"""

from __future__ import annotations

from collections.abc import Callable
from dataclasses import dataclass, field

import numpy as np
import pybullet as pb

from foonql.errors import SimulationError
from foonql.sim.bodies import create_body, create_sphere_shapes, inner_radius
from foonql.sim.robot import PandaArm, Pose
from foonql.sim.shapes import ShapeSpec, ShapeTable, load_shape_table

__all__ = ["SceneObject", "KitchenScene", "COUNTER_HALF_EXTENTS", "COUNTER_CENTRE", "AT_REST", "DOZE_EVERY"]

AT_REST = 0.05
"""Speed (m/s) under which a body counts as at rest (and may sleep)."""
DOZE_EVERY = 50
"""Physics steps between two puttings to sleep of the bodies at rest (:meth:`KitchenScene.keep_awake`)."""

COUNTER_HALF_EXTENTS = (0.55, 0.8, 0.45)
"""The kitchen counter's half extents (m): 1.1 m deep (x), 1.6 m wide (y), 0.9 m high; its top is z = 0."""
COUNTER_CENTRE = (0.45, 0.0, -0.45)
"""Where the counter's centre is: the arm stands 10 cm in from its back edge, facing +x."""


@dataclass(slots=True)
class SceneObject:
    """An object in the kitchen: a rigid body, or pourable contents made of spheres.

    ``name`` is unique in the scene (``bread``, ``bread#2``); ``label`` is the
    FOON object label it stands for. Pourable contents have no ``body`` but
    ``spheres``, and name the ``container`` they started in. An object cut
    into pieces has no ``body`` either: its ``pieces`` name the objects of
    its pieces, whose bodies are its ``spheres``.
    """

    name: str
    label: str
    spec: ShapeSpec
    body: int | None = None
    spheres: tuple[int, ...] = ()
    container: str | None = None
    contents: list[str] = field(default_factory=list)
    pieces: tuple[str, ...] = ()


class KitchenScene:
    """A kitchen in its own pybullet DIRECT client; use it in a ``with`` block.

    Parameters
    ----------
    seed : int
        Seeds the small jitter of sphere placement; equal seeds give equal runs.
    time_step : float
        The fixed physics time step, in seconds.
    solver_iterations : int
        Constraint solver iterations per step.
    shapes : ShapeTable, optional
        The shape table (``shapes.json`` by default).

    Examples
    --------
    >>> with KitchenScene() as scene:
    ...     bowl = scene.add_object("bowl", (0.5, 0.0))
    ...     salt = scene.add_contents("salt", bowl.name)
    ...     scene.settle(0.2)
    ...     len(salt.spheres) == salt.spec.count
    True
    """

    def __init__(self, *, seed: int = 0, time_step: float = 1.0 / 100.0, solver_iterations: int = 8,
                 shapes: ShapeTable | None = None):
        self.seed = seed
        self.time_step = time_step
        self.solver_iterations = solver_iterations
        self.shapes = shapes if shapes is not None else load_shape_table()
        self.rng = np.random.default_rng(seed)
        self.objects: dict[str, SceneObject] = {}
        self.reserved: set[str] = set()
        """Names kept for objects a step will make (an egg's contents), so others are not given them."""
        self.awake: set[str] = set()
        """Objects kept awake (:meth:`keep_awake`); every other one sleeps once at rest."""
        self.heat_on: dict[str, bool] = {}
        """Which appliances (stove, kettle) are switched on, by name."""
        self.temperatures: dict[str, float] = {}
        """The temperature (C) of each heated container's contents, by container name."""
        self.steps_taken = 0
        self.observers: list[Callable[[KitchenScene], None]] = []
        self.client: int = -1
        self.arm: PandaArm | None = None
        self.table: int = -1

    def __enter__(self) -> KitchenScene:
        self.client = pb.connect(pb.DIRECT)
        if self.client < 0:
            raise SimulationError("pybullet could not start a DIRECT client")
        try:
            self._build()
        except Exception:
            self.close()
            raise
        return self

    def __exit__(self, *exc_info: object) -> None:
        self.close()

    def close(self) -> None:
        """Disconnect the pybullet client (safe to call twice)."""
        if self.client >= 0 and pb.isConnected(physicsClientId=self.client):
            pb.disconnect(physicsClientId=self.client)
        self.client = -1

    def _build(self) -> None:
        client = self.client
        pb.setGravity(0, 0, -9.81, physicsClientId=client)
        pb.setPhysicsEngineParameter(fixedTimeStep=self.time_step, numSolverIterations=self.solver_iterations,
                                     deterministicOverlappingPairs=1, enableConeFriction=0,
                                     contactBreakingThreshold=0.002, physicsClientId=client)
        self.table = self._slab(COUNTER_HALF_EXTENTS, COUNTER_CENTRE, (0.55, 0.4, 0.3, 1))
        self._slab((3.0, 3.0, 0.01), (0.4, 0.0, -2 * COUNTER_HALF_EXTENTS[2] - 0.01), (0.35, 0.35, 0.38, 1))
        self.arm = PandaArm(client)

    def _slab(self, half: tuple, centre: tuple, colour: tuple) -> int:
        """A static box (the counter, the floor) of ``half`` extents at ``centre``."""
        collision = pb.createCollisionShape(pb.GEOM_BOX, halfExtents=list(half), physicsClientId=self.client)
        visual = pb.createVisualShape(pb.GEOM_BOX, halfExtents=list(half), rgbaColor=list(colour),
                                      physicsClientId=self.client)
        body = pb.createMultiBody(0, collision, visual, list(centre), physicsClientId=self.client)
        pb.changeDynamics(body, -1, lateralFriction=0.8, physicsClientId=self.client)
        return body

    def _unique_name(self, label: str) -> str:
        name, count = label, 1
        while name in self.objects or name in self.reserved:
            count += 1
            name = f"{label}#{count}"
        return name

    def add_object(self, label: str, xy: tuple[float, float], z: float = 0.0, yaw: float = 0.0) -> SceneObject:
        """Stand a rigid body for ``label`` at ``xy`` (metres) with its bottom at height ``z``."""
        spec = self.shapes.lookup(label)
        body = create_body(spec, (xy[0], xy[1], z), self.client, yaw)
        obj = SceneObject(self._unique_name(label), label, spec, body=body)
        self.objects[obj.name] = obj
        return obj

    def add_contents(self, label: str, container: str, count: int | None = None,
                     at: tuple[float, float, float] | None = None, name: str | None = None) -> SceneObject:
        """Fill the container named ``container`` with the spheres of pourable ``label``.

        With ``at`` the spheres start in a small cluster there instead (an
        egg's contents where it was cracked, falling into the container);
        ``name`` is a name :attr:`reserved` for them.
        """
        spec = self.shapes.lookup(label)
        if not spec.is_pourable:
            raise SimulationError(f"{label!r} is not pourable in the shape table")
        holder = self.objects[container]
        count = spec.count if count is None else count
        frame = self.pose(container) if at is None else Pose(at)
        centres = self._fill_positions(spec.radius, holder.spec, count, compact=at is not None)
        world = [frame.compose(Pose(centre)).position for centre in centres]
        collision, visual = create_sphere_shapes(spec, self.client)
        spheres = pb.createMultiBody(spec.mass, collision, visual, batchPositions=world,
                                     useMaximalCoordinates=True, physicsClientId=self.client)
        spheres = tuple(spheres) if isinstance(spheres, (list, tuple)) else (spheres,)
        for sphere in spheres:
            pb.changeDynamics(sphere, -1, lateralFriction=spec.friction, rollingFriction=0.0001,
                              spinningFriction=0.0001, restitution=0.0,
                              activationState=pb.ACTIVATION_STATE_ENABLE_SLEEPING, physicsClientId=self.client)
        self.reserved.discard(name)
        obj = SceneObject(name or self._unique_name(label), label, spec, spheres=spheres, container=container)
        self.objects[obj.name] = obj
        holder.contents.append(obj.name)
        return obj

    def _fill_positions(self, radius: float, holder: ShapeSpec, count: int,
                        compact: bool = False) -> list[tuple[float, float, float]]:
        """Sphere centres on a jittered square grid inside ``holder``, layer over layer.

        ``compact`` fills each layer from the middle out (a cluster falling
        from where an egg was cracked), else row by row.
        """
        pitch = 2.05 * radius
        reach = inner_radius(holder) - radius * 1.1
        cells = int(reach // pitch)
        grid = [(i * pitch, j * pitch) for i in range(-cells, cells + 1) for j in range(-cells, cells + 1)
                if (i * pitch) ** 2 + (j * pitch) ** 2 <= reach ** 2]
        if compact:
            grid.sort(key=lambda xy: (round(xy[0] ** 2 + xy[1] ** 2, 9), xy))
        if not grid:
            raise SimulationError(f"spheres of radius {radius} m do not fit in {holder.label!r}")
        centres = []
        for k in range(count):
            x, y = grid[k % len(grid)]
            layer = k // len(grid)
            jitter = self.rng.uniform(-0.05, 0.05, 2) * radius
            centres.append((x + jitter[0], y + jitter[1], holder.wall + radius * (1.05 + 2.1 * layer)))
        return centres

    def pose(self, name: str) -> Pose:
        """The pose of the frame of the body called ``name`` (its bottom centre; a spoon's tip).

        A group of bodies (spheres, pieces) has the centre of their bounding
        box's bottom face, unturned.
        """
        body = self.objects[name].body
        if body is None:
            boxes = [pb.getAABB(each, physicsClientId=self.client) for each in self.bodies(name)]
            low, high = np.min([b[0] for b in boxes], axis=0), np.max([b[1] for b in boxes], axis=0)
            return Pose(((low[0] + high[0]) / 2, (low[1] + high[1]) / 2, float(low[2])))
        pos, orn = pb.getBasePositionAndOrientation(body, physicsClientId=self.client)
        return Pose(tuple(pos), tuple(orn))

    def sphere_positions(self, name: str) -> np.ndarray:
        """Centres of the spheres of the contents called ``name``, shape (N, 3), metres."""
        spheres = self.objects[name].spheres
        return np.array([pb.getBasePositionAndOrientation(s, physicsClientId=self.client)[0] for s in spheres])

    def bodies(self, name: str) -> tuple[int, ...]:
        """The pybullet body ids of the object called ``name`` (its spheres, for contents)."""
        obj = self.objects[name]
        return obj.spheres if obj.body is None else (obj.body,)

    def keep_awake(self, names: set[str]) -> None:
        """Wake the objects of ``names`` (a step's own) and let every other one sleep once at rest.

        Every :data:`DOZE_EVERY` steps, each body of the other objects that
        moves slower than :data:`AT_REST` is put to sleep. A sleeping body
        costs the physics nothing until something touches it: then it wakes
        and collides as usual (a knock moves it), so this hides nothing.
        Bullet's own deactivation does not serve: spheres settled in a pile
        jitter at up to 2 cm/s, and one awake body keeps every body it
        touches awake.
        """
        self.awake = set(names)
        for name in self.awake & set(self.objects):
            for body in self.bodies(name):
                pb.changeDynamics(body, -1, activationState=pb.ACTIVATION_STATE_WAKE_UP, physicsClientId=self.client)
        self._doze()

    def _doze(self) -> None:
        for name in set(self.objects) - self.awake:
            for body in self.bodies(name):
                speed = np.linalg.norm(pb.getBaseVelocity(body, physicsClientId=self.client)[0])
                if speed < AT_REST:
                    pb.changeDynamics(body, -1, activationState=pb.ACTIVATION_STATE_SLEEP,
                                      physicsClientId=self.client)

    @property
    def sim_time(self) -> float:
        """Simulated seconds since the scene was built."""
        return self.steps_taken * self.time_step

    def step(self, count: int = 1) -> None:
        """Advance the physics by ``count`` fixed time steps, telling each observer after each."""
        for _ in range(count):
            pb.stepSimulation(physicsClientId=self.client)
            self.steps_taken += 1
            if self.steps_taken % DOZE_EVERY == 0:
                self._doze()
            for observer in self.observers:
                observer(self)

    def settle(self, seconds: float) -> None:
        """Let the physics run for ``seconds`` of simulated time with the arm held still."""
        self.step(max(1, round(seconds / self.time_step)))

    def speed(self, name: str) -> float:
        """How fast the object ``name`` moves, in m/s."""
        velocity = pb.getBaseVelocity(self.objects[name].body, physicsClientId=self.client)[0]
        return float(np.linalg.norm(velocity))

    def settle_until_still(self, name: str, still: float, seconds: float, at_most: float) -> None:
        """Settle ``seconds``, then on in tenths of a second while ``name`` moves faster than ``still``, to ``at_most``."""
        self.settle(seconds)
        while self.speed(name) > still and seconds < at_most:
            self.settle(0.1)
            seconds += 0.1
