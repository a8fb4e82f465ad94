"""Executing a task sequence in the kitchen: grasp, follow the harmonic motion, release, check.

For each step the executor takes the motion model of the step's motion type
from the motion library, builds the constraints from the scene
(:mod:`foonql.sim.skills`), generates the trajectory with
:func:`foonql.motion.generate_motion`, and tracks it with inverse kinematics
and position control, one trajectory sample per 10 ms (the demonstrations'
100 Hz). The trajectory is the path of the held object's frame; the hand
follows it through the fixed grasp. The arm's own transit moves are not
FOON motions: getting to the object (a joint-space move to 8 cm from the
grasp, then a straight line), lifting a tool over the container's rim
(12 cm for stir and mix, 1 cm for scoop: where those demonstrations start),
putting a container or tool back where and as it was picked up (straight
lines over a safe height), and returning to the home posture after each step.
There is no collision-aware planning and the grasp is a fixed constraint:
the arm passes through the object it picks and the step's target; every
other body collides with the arm and with what it carries, as it would in
a kitchen (nothing is frozen to hide a knock).
A step whose motion type has no model, or that the kitchen cannot map, is
not simulated, never counted as done; so is a step during which pybullet or
the motion generation raises (:data:`STEP_FAILURES`).
"""

from __future__ import annotations

import math
from collections.abc import Sequence
from dataclasses import dataclass, replace

import numpy as np
import pybullet as pb

from foonql.errors import FoonqlError
from foonql.motion import MotionLibrary, generate_motion
from foonql.motion.demonstrations import minimum_jerk
from foonql.motion.generate import meet_constraints
from foonql.sim.clearance import BLOCKING_DEPTH, CLEARANCE, MAX_LIFT, Clearance, Hit, lift_profile
from foonql.sim.grasping import TOOL_SKILLS, Grasp, GraspPlanner
from foonql.sim.cutting import MAX_CUTS, check_cut, check_mashed, cut_offsets, expected_pieces, mash, split
from foonql.sim.outcomes import (
    STILL_SPEED,
    Outcome,
    check_covered,
    check_path,
    check_placed,
    check_poured,
    carried_spheres,
    check_scooped,
    check_spread,
    check_stirred,
    piece_positions,
    to_local,
)
from foonql.sim.processes import (
    LID_SKILLS,
    MODEL_OF,
    PROCESS_SKILLS,
    blend_contents,
    brew_contents,
    heat_contents,
    mix_temperature,
    press_switch,
)
from foonql.sim.report import StepResult
from foonql.sim.robot import HOME_POSTURE, REACH_TOLERANCE, Pose
from foonql.sim.scene import KitchenScene
from foonql.sim.skills import key_constraints, stroke_start
from foonql.sim.staging import SceneTask, StagedStep

__all__ = ["STEP_FAILURES", "TRANSIT_SPEED", "CARRY_SPEED", "CARRY_TOLERANCE", "StepExecutor"]

TRANSIT_SPEED = 0.5
"""Speed of the arm's transit moves, in m/s."""
CARRY_SPEED = 0.2
"""Speed (m/s) at which a spoon kept loaded after its scoop is carried to where it pours or spreads."""

STEP_FAILURES = (FoonqlError, pb.error, np.linalg.LinAlgError)
"""What a step may raise when the kitchen cannot carry it out; other exceptions are bugs and propagate."""

_SAMPLE_PERIOD = 0.01
_SAFE_HEIGHT = 0.3
_APPROACH = 0.08
_LONGEST_TRANSIT = 1.5
_LOWEST = -0.05
_GRASP_TOLERANCE = 0.03
_JOINT_SPEED = 1.0
_LEAD_IN = 0.1
_REACH_EVERY = 5
_PLACING = ("pick-and-place", *LID_SKILLS)
_PINNED = (*_PLACING, "crack", "squeeze")
"""Skills whose motion ends where the body is put down (or broken over its container): a lift never moves that end."""
_LIFT_ROUNDS = 4
CARRY_TOLERANCE = 0.08
"""Metres by which inverse kinematics may miss a pose of the carry to a lift (a transit, not a FOON motion's pose)."""
_CHECK_STEP = 0.4
"""Metres per 10 ms at which a carry is sampled for the clearance check (every fifth of these: 2 cm apart)."""
_EXACT = ("scoop",)
"""Skills whose generated path is bent onto its key constraints exactly (a scoop's sweep has more than its harmonics fit)."""


@dataclass(frozen=True, slots=True)
class _Plan:
    """A grasp's plan: the hand ``poses`` to reach (each in one of the named ``stages``), the moved body's
    poses while ``carried`` to its lift and ``moving`` along the motion (at motion ``samples`` of ``count``)."""

    poses: list[Pose]
    carried: list[Pose]
    moving: list[Pose]
    samples: list[int]
    count: int
    stages: list[str]


def _pose_of(sample: np.ndarray) -> Pose:
    """The pose of one trajectory sample (x, y, z, phi, theta, psi)."""
    return Pose(tuple(sample[:3]), tuple(pb.getQuaternionFromEuler(sample[3:6])))



def _slerp(a: tuple, b: tuple, fraction: float) -> tuple:
    return tuple(pb.getQuaternionSlerp(list(a), list(b), fraction))


class StepExecutor:
    """Runs staged steps in ``scene`` with the models of ``library``.

    Parameters
    ----------
    scene : KitchenScene
        An entered scene holding the staged bodies.
    library : MotionLibrary
        Where motion models are looked up.
    lam : float
        lambda of every generation (weight of the demonstrations' prior).
    """

    def __init__(self, scene: KitchenScene, library: MotionLibrary, lam: float = 1e-6):
        self.scene = scene
        self.arm = scene.arm
        self.library = library
        self.lam = lam
        self.substeps = max(1, round(_SAMPLE_PERIOD / scene.time_step))
        self.placed: dict[str, int] = {}
        self.grasping = GraspPlanner(scene)
        self.following: SceneTask | None = None
        self.piece_by_piece = False
        self.kept: tuple[str, Pose] | None = None
        """The tool the hand kept after a scoop for the next step, and where it lay on the table."""
        self.carried: dict[str, tuple[int, ...]] = {}
        """The spheres each spoon took in its last scoop (what a pour from it pours)."""
        self.planned: list[tuple[float, float, float]] = []
        self.reached: list[tuple[float, float, float]] = []

    def run(self, staged: StagedStep, following: StagedStep | None = None) -> StepResult:
        """Execute one staged step and return its result.

        A step the kitchen cannot carry through (one of
        :data:`STEP_FAILURES` is raised) is reported as not simulated with
        the error as the reason and the simulated time it used; the hand
        has let go and gone home, the arm collides with the step's bodies
        again, and the run goes on. When ``following`` (the next step) pours
        or spreads with the spoon a scoop used, the hand keeps the spoon
        and its load, lifted, instead of putting it back.
        """
        start = self.scene.sim_time
        self.following = following.task if following is not None and isinstance(following.task, SceneTask) else None
        try:
            return self._run(staged, start)
        except STEP_FAILURES as exc:
            return StepResult.not_simulated(
                staged, f"the kitchen could not carry it out: {type(exc).__name__}: {exc}",
                self.scene.sim_time - start)

    def _run(self, staged: StagedStep, start: float) -> StepResult:
        motion = staged.unit.motion.motion_type
        objects = staged.objects
        if not isinstance(staged.task, SceneTask):
            return StepResult.not_simulated(staged, staged.task.reason)
        task = staged.task
        made = [name for name in task.contents if name in self.scene.objects or task.skill in ("crack", "squeeze")]
        if len(made) < len(task.contents):  # an egg an earlier step did not crack made no contents
            if not made and task.skill in ("pour", "sprinkle", "scoop", "spread"):
                return StepResult(motion, objects, "failed", {}, 0.0, task.skill,
                                  f"nothing to {task.skill}: an earlier step did not make "
                                  f"{', '.join(repr(name) for name in task.contents)}")
            task = replace(task, contents=tuple(made))
        pieces = self.scene.objects[task.moved].pieces
        if pieces and task.skill == "pick-and-place":
            return self._place_pieces(staged, task, start)
        if pieces:  # a cut fruit squeezed, say: its first piece is moved
            task = replace(task, moved=pieces[0])
        height = self.scene.pose(task.moved).position[2]
        if height < _LOWEST:
            return StepResult(motion, objects, "failed", {"height_m": round(height, 3)}, 0.0, task.skill,
                              f"{task.moved!r} is not on the table any more")
        self.planned.clear()
        self.reached.clear()
        self.scene.keep_awake({task.moved, task.target, *task.contents})
        if task.skill in PROCESS_SKILLS:  # the hand presses the switch: it must collide with it
            return self._process(staged, task, start)
        bodies = (*self.scene.bodies(task.target), *self.scene.bodies(task.moved))
        for body in bodies:
            self.arm.set_collisions(body, False)
        try:
            try:
                outcome = self._execute(MODEL_OF.get(task.skill, motion), task)
            finally:
                if self.kept is None:
                    if self.arm.held is not None:
                        self._let_go()
                    self._move_joints(HOME_POSTURE)
        finally:
            for body in bodies:
                if body != self.arm.held:
                    self.arm.set_collisions(body, True)
        path = check_path(np.array(self.planned).reshape(-1, 3), np.array(self.reached).reshape(-1, 3))
        measurements = {**outcome.measurements, **path.measurements}
        status = "done" if outcome.done and path.done else "failed"
        reason = outcome.cause or path.cause
        return StepResult(motion, objects, status, measurements, self.scene.sim_time - start, task.skill, reason)

    def _process(self, staged: StagedStep, task: SceneTask, start: float) -> StepResult:
        """Switch an appliance or heat a container (:mod:`foonql.sim.processes`); no FOON motion is tracked."""
        try:
            outcome = heat_contents(self.scene, task) if task.skill == "heat" else \
                brew_contents(self.scene, task) if task.skill == "brew" else \
                blend_contents(self, task) if task.skill == "blend" else press_switch(self, task)
        finally:
            self._move_joints(HOME_POSTURE)
        return StepResult(staged.unit.motion.motion_type, staged.objects, "done" if outcome.done else "failed",
                          outcome.measurements, self.scene.sim_time - start, task.skill, outcome.cause)

    def _place_pieces(self, staged: StagedStep, task: SceneTask, start: float) -> StepResult:
        """A pick-and-place of an object cut in pieces: each piece in turn; done when every one is."""
        self.piece_by_piece = True
        try:
            results = [self._run(replace(staged, task=replace(task, moved=piece)), self.scene.sim_time)
                       for piece in self.scene.objects[task.moved].pieces]
        finally:
            self.piece_by_piece = False
        placed = sum(result.status == "done" for result in results)
        failed = next((result for result in results if result.status != "done"), None)
        measurements = {"pieces": len(results), "pieces_placed": placed,
                        "path_error_m": max(result.measurements.get("path_error_m", 0.0) for result in results)}
        return StepResult(staged.unit.motion.motion_type, staged.objects, "done" if failed is None else "failed",
                          measurements, self.scene.sim_time - start, task.skill,
                          None if failed is None else f"piece {results.index(failed) + 1}: {failed.reason}")

    def _plan(self, motion: str, task: SceneTask, grasp: Grasp, lift: np.ndarray | None,
              hand: Pose | None = None) -> _Plan:
        """The poses a step with ``grasp`` must reach, and where the moved body would go meanwhile.

        The hand must reach over the grasp, the grasp, the tool's lift and
        the motion, which is generated as it will be once the body is held
        (from the pose the grasp predicts), raised by ``lift`` (m per
        sample), and sampled every :data:`_REACH_EVERY` samples and at its
        end. The body goes along the carry to the lift (up, across, down:
        :meth:`_transit_legs`) and then along those motion samples. With
        ``hand`` the body is held already, by the hand there.
        """
        frame = grasp.start.compose(grasp.hand_in_frame)
        body = self.scene.pose(task.moved)
        body_in_hand = (hand or frame).inverse().compose(body)
        held = grasp.start.compose(grasp.frame_in_body) if task.skill in TOOL_SKILLS else grasp.start
        to_hand = held.inverse().compose(frame)
        poses = [frame.compose(Pose((0.0, 0.0, -_APPROACH))), frame]
        stages = ["over the grasp", "the grasp"]
        carried: list[Pose] = []
        if grasp.lift is not None:
            held = grasp.lift
            here = hand or frame
            for leg in self._transit_legs(here, held.compose(to_hand)):
                line = self.line_poses(leg, _CHECK_STEP, here)
                poses += line[4::5]
                here = leg
            poses.append(held.compose(to_hand))
            carried = [each.compose(body_in_hand) for each in poses[2:]]
            stages += ["the carry"] * (len(carried) - 1) + ["the lift"]
        path = self._trajectory(motion, task, held)
        if lift is not None:
            path[:, 2] += lift
        samples = [*range(0, len(path), _REACH_EVERY), len(path) - 1]
        frames = [_pose_of(path[k]) for k in samples]
        to_body = grasp.frame_in_body.inverse()
        return _Plan(poses + [each.compose(to_hand) for each in frames], carried,
                     [each.compose(to_body) for each in frames], samples, len(path),
                     stages + ["the motion"] * len(frames))

    def _clear_plan(self, motion: str, task: SceneTask, grasp: Grasp, clearance: Clearance,
                    hand: Pose | None) -> tuple[_Plan, np.ndarray | None, Grasp] | Hit:
        """The plan of ``grasp`` raised until the moved body passes clear of what it would hit, or the worst hit.

        A hit while the body is carried to its lift raises the lift (the
        motion then starts over what stands beside the target); a hit of the
        motion raises its samples there (:func:`lift_profile`), its end
        pinned where the body is put down. Each is raised by at most
        :data:`MAX_LIFT`, in up to :data:`_LIFT_ROUNDS` rounds; what still
        comes nearer than the clearance after them is accepted only when no
        hit is deeper than :data:`BLOCKING_DEPTH` into a body. Returns the
        cleared plan, the motion's lift (None when not raised) and the grasp
        with its lift raised, or the worst hit left.
        """
        lift, raised, last = None, 0.0, False
        for round_ in range(_LIFT_ROUNDS + 1):
            plan = self._plan(motion, task, grasp, lift, hand)
            carried, moving = clearance.held_hits(plan.carried), clearance.held_hits(plan.moving)
            hits = carried + moving
            last = last or round_ == _LIFT_ROUNDS
            if not hits or (last and min(hit.gap for hit in hits) >= -BLOCKING_DEPTH):
                return plan, lift, grasp
            if last:
                break
            if carried:
                up = min(max(hit.lift for hit in carried), MAX_LIFT - raised)
                raised += up
                last = raised >= MAX_LIFT
                x, y, z = grasp.lift.position
                grasp = replace(grasp, lift=Pose((x, y, z + up), grasp.lift.orientation))
                continue
            extra = lift_profile(plan.count, [(plan.samples[hit.index], hit.lift) for hit in moving],
                                 2 * _REACH_EVERY, task.skill in _PINNED)
            lift = np.minimum(extra if lift is None else lift + extra, MAX_LIFT)
            last = lift.max() >= MAX_LIFT
        return min(hits, key=lambda hit: hit.gap)

    def _choose_grasp(self, motion: str, task: SceneTask, pose: Pose,
                      hand: Pose | None = None) -> tuple[Grasp, dict, np.ndarray | None] | Outcome:
        """The first grasp whose key poses the arm reaches (by inverse kinematics) clear of the other bodies.

        Each grasp's plan is first raised over what the moved body would hit
        (:meth:`_clear_plan`), then its key poses are solved, the hand's
        links checked at each solution. Returns the grasp, its worst miss,
        rank and lift, and the lift (m per motion sample) or None. With
        ``hand`` the body is held already (by the hand there): only each
        grasp's frame and lift count. When no grasp is reachable and clear
        the step fails before the arm moves, with the best grasp's miss or
        the hit that blocked a reachable one: a pose that failed the check
        is never driven.
        """
        best = (math.inf, math.inf, "", 0, 0, REACH_TOLERANCE)
        blocked: str | None = None
        grasps = self.grasping.grasps(task, pose)
        if hand is not None:
            starts = [pose if task.skill in TOOL_SKILLS else pose.compose(grasp.frame_in_body) for grasp in grasps]
            grasps = [Grasp(start, start.inverse().compose(hand), grasp.frame_in_body, grasp.lift)
                      for start, grasp in zip(starts, grasps) if grasp.lift is not None]
        clearance = Clearance(self.scene, task.moved, task.target, task.skill)
        for tried, grasp in enumerate(grasps, 1):
            cleared = self._clear_plan(motion, task, grasp, clearance, hand)
            if isinstance(cleared, Hit):
                blocked = blocked or cleared.describe(f"the carried {task.moved!r}")
                continue
            plan, lift, grasp = cleared
            offset = 2 if hand is not None else 0
            poses, stages = plan.poses[offset:], plan.stages[offset:]
            touched: list[Hit] = []
            misses: list[float] = []

            def probe(index: int) -> None:
                hit = clearance.hand_hit(self.arm.body, index)
                if hit is not None:
                    touched.append(hit)
                misses.append(math.dist(self.arm.hand_pose().position, poses[index].position))

            self.arm.reach(poses, probe=probe)
            tolerances = [CARRY_TOLERANCE if stage == "the carry" else REACH_TOLERANCE for stage in stages]
            where = max(range(len(poses)), key=lambda k: misses[k] / tolerances[k])
            touched = [hit for hit in touched if hit.gap < -BLOCKING_DEPTH]
            if misses[where] <= tolerances[where] and not touched:
                figures = {"reach_miss_m": round(max(misses), 4), "grasps_tried": tried}
                if lift is not None:
                    figures["lifted_m"] = round(float(lift.max()), 3)
                return grasp, figures, lift
            if misses[where] <= tolerances[where]:
                blocked = blocked or min(touched, key=lambda hit: hit.gap).describe("the hand")
                continue
            best = min(best, (misses[where] / tolerances[where], misses[where], stages[where], where, len(poses),
                              tolerances[where]))
        _, miss, stage, where, count, tolerance = best
        figures = {**({"reach_miss_m": round(miss, 4)} if miss < math.inf else {}), "grasps_tried": len(grasps)}
        if blocked is not None and miss == math.inf:
            return Outcome(False, figures, f"no clear path: no grasp of {len(grasps)} passes clear, {blocked} "
                                           f"(clearance {CLEARANCE} m)")
        stage = f"{stage} ({where} of {count} key poses)" if stage in ("the carry", "the motion") else stage
        note = f"; others are blocked: {blocked}" if blocked is not None else ""
        return Outcome(False, figures,
                       f"out of reach: no grasp of {len(grasps)} reaches every key pose, the best misses "
                       f"{stage} by {miss:.3f} m (tolerance {tolerance} m){note}")

    def _execute(self, motion: str, task: SceneTask) -> Outcome:
        scene, arm = self.scene, self.arm
        moved = scene.objects[task.moved]
        body_pose = scene.pose(task.moved)
        kept, self.kept = self.kept, None
        holding = kept is not None and kept[0] == task.moved and arm.held == moved.body
        if holding:
            body_pose = kept[1]  # it goes back where it lay before the scoop
        choice = self._choose_grasp(motion, task, scene.pose(task.moved), arm.hand_pose() if holding else None)
        if isinstance(choice, Outcome):
            return choice
        grasp_choice, reach, lift = choice
        frame_in_body = grasp_choice.frame_in_body
        if not holding:
            grasp = grasp_choice.start.compose(grasp_choice.hand_in_frame)
            self.move_to(grasp.compose(Pose((0.0, 0.0, -_APPROACH))))
            self._line(grasp)
            miss = self._settle_at(grasp)
            if miss > _GRASP_TOLERANCE:
                return Outcome(False, {"grasp_error_m": round(miss, 4)},
                               f"the hand missed its grasp by {miss:.3f} m (tolerance {_GRASP_TOLERANCE} m)")
            arm.grasp(moved.body)
            scene.settle(0.1)
        held = scene.pose(task.moved).compose(frame_in_body)
        to_hand = held.inverse().compose(arm.hand_pose())
        if grasp_choice.lift is not None:
            self._transit(grasp_choice.lift.compose(to_hand), CARRY_SPEED if holding else TRANSIT_SPEED)
            held = scene.pose(task.moved).compose(frame_in_body)
            to_hand = held.inverse().compose(arm.hand_pose())  # the grip as it is after the lift
        path = self._trajectory(motion, task, held)
        if lift is not None:  # over what the body would have hit (planned for the pose the grasp predicted)
            path[:, 2] += np.interp(np.linspace(0.0, 1.0, len(path)), np.linspace(0.0, 1.0, len(lift)), lift)
        stirring = task.skill in ("stir", "mix")
        before = self._contents_in(task) if stirring else None
        cutting = task.skill in ("chop", "mash")
        if cutting:
            self._pass_through(task, False)
        tips = self.follow([_pose_of(v).compose(to_hand) for v in path], task.moved,
                            None if cutting else task.target, record=True)
        outcome = self._outcome(task, tips, before, body_pose, body_pose.compose(frame_in_body).compose(to_hand),
                                pb.getEulerFromQuaternion(held.orientation)[2])
        return Outcome(outcome.done, {**outcome.measurements, **reach}, outcome.cause)

    def _crack(self, task: SceneTask, put_back: Pose) -> Outcome:
        """Crack the held egg, or squeeze the held fruit, where it is; check that what comes out lands inside.

        An egg gives way to its contents' spheres (its body is removed); a
        squeezed fruit stays in the hand, its juice's spheres made just
        under it, and is put back at ``put_back`` once they have fallen.
        """
        scene = self.scene
        fruit = scene.objects[task.moved]
        where = pb.getBasePositionAndOrientation(fruit.body, physicsClientId=scene.client)[0]
        if task.skill == "crack":
            scene.objects.pop(task.moved)
            self.arm.release()
            pb.removeBody(fruit.body, physicsClientId=scene.client)
        else:
            bottom = pb.getAABB(fruit.body, physicsClientId=scene.client)[0][2]
            below = 2.2 * max(scene.shapes.lookup(name.split("#")[0]).radius for name in task.contents)
            where = (where[0], where[1], bottom - scene.objects[task.target].spec.wall - below)
        for name in task.contents:
            scene.add_contents(name.split("#")[0], task.target, at=tuple(where), name=name)
        scene.settle(1.0)
        outcome = check_poured(scene, task.contents, task.target, None)
        if task.skill == "crack":
            hand = self.arm.hand_pose()
            self._line(Pose(tuple(np.add(hand.position, (0.0, 0.0, 0.1))), hand.orientation))
        else:
            self._transit(put_back)
            self._let_go()
        return outcome

    def _pass_through(self, task: SceneTask, collide: bool) -> None:
        """Let the held knife (or masher) pass through the bodies of the object it cuts (or collide with them again)."""
        knife = self.scene.objects[task.moved].body
        for body in self.scene.bodies(task.target):
            pb.setCollisionFilterPair(knife, body, -1, -1, int(collide), physicsClientId=self.scene.client)

    def _cut(self, task: SceneTask, tips: np.ndarray, heading: float) -> Outcome:
        """Where the knife's strokes (its frame at ``tips``, world) went through the object: split it, count the pieces."""
        expected = expected_pieces(task.states_of(self.scene.objects[task.target].label))
        edges = tips  # a knife's frame is at the middle of its edge
        normal = np.array([-math.sin(heading), math.cos(heading), 0.0])
        offsets = cut_offsets(self.scene, task.target, edges, normal, 1 if expected == 2 else MAX_CUTS)
        self._pass_through(task, True)
        pieces = split(self.scene, task.target, offsets, normal) if offsets else len(self.scene.bodies(task.target))
        return check_cut(pieces, expected, offsets)

    def _mash(self, task: SceneTask, tips: np.ndarray, heading: float) -> Outcome:
        """Where the tool's strokes (its frame at ``tips``, world) went through the object: it turns to paste."""
        normal = np.array([-math.sin(heading), math.cos(heading), 0.0])
        strokes = cut_offsets(self.scene, task.target, tips, normal, MAX_CUTS)
        self._pass_through(task, True)
        before = mash(self.scene, task.target) if strokes else None
        if before is not None:
            self.scene.settle(0.5)
        return check_mashed(self.scene, task.target, strokes, before)

    def _outcome(self, task: SceneTask, tips: np.ndarray, before: np.ndarray | None, table_pose: Pose,
                 put_back: Pose, heading: float) -> Outcome:
        """Finish the step (let go, or put the container or tool back at ``put_back``) and check its outcome.

        ``table_pose`` is where the moved body lay before the step (a spoon
        the next step uses is kept, to go back there afterwards).

        ``tips`` are the moved body's positions during the motion (in the
        target's frame; in the world for a cut, whose knife had ``heading``).
        """
        scene = self.scene
        if task.skill in ("crack", "squeeze"):
            return self._crack(task, put_back)
        if task.skill in _PLACING:
            self._let_go()
            scene.settle_until_still(task.moved, STILL_SPEED, 0.5, at_most=1.5)
            if task.skill in LID_SKILLS:
                return check_covered(scene, task.moved, task.target, task.skill == "cover")
            self.placed[task.target] = self.placed.get(task.target, 0) + 1
            return check_placed(scene, task.moved, task.target)
        if task.skill == "scoop":
            carried, spheres = carried_spheres(scene, task.moved, task.contents)
            self.carried[task.moved] = carried
            outcome = check_scooped(carried, spheres)
            following = self.following
            if following is not None and following.moved == task.moved and following.skill in ("pour", "spread"):
                here = self.arm.hand_pose()  # keep the spoon and its load for the next step
                self._line(Pose((here.position[0], here.position[1], here.position[2] + 0.08), here.orientation))
                self.kept = (task.moved, table_pose)
                return outcome
        elif task.skill == "chop":
            outcome = self._cut(task, tips, heading)
        elif task.skill == "mash":
            outcome = self._mash(task, tips, heading)
        elif task.skill == "spread":
            scene.settle(0.3)
            outcome = check_spread(scene, self.carried.pop(task.moved, ()), task.target)
        elif before is not None:
            outcome = check_stirred(scene, task.target, tips, before, self._contents_in(task))
        else:
            scene.settle(0.6)
            outcome = check_poured(scene, task.contents, task.target, task.moved, task.skill == "sprinkle",
                                   self.carried.pop(task.moved, None))
            mix_temperature(scene, task.moved, task.target, int(outcome.measurements.get("in_target", 0)))
        self._transit(put_back)
        self._let_go()
        scene.settle(0.3)
        return outcome

    def _trajectory(self, motion: str, task: SceneTask, held: Pose) -> np.ndarray:
        """Generate the step's motion of frame ``held`` (as it is now) to the target.

        The motion is generated in ``held``'s heading (its yaw) and turned
        back: positions about the start, yaw by the heading. The generation
        fits its constraints by least squares, so its first sample may lie a
        few centimetres from ``held``: the first :data:`_LEAD_IN` of the path
        is blended from ``held`` into it (minimum jerk), so the hand starts
        where it is.
        """
        heading = pb.getEulerFromQuaternion(held.orientation)[2]
        to_task = Pose(held.position, tuple(pb.getQuaternionFromEuler((0.0, 0.0, heading)))).inverse()
        local = to_task.compose(held)
        angles = pb.getEulerFromQuaternion(local.orientation)
        start = {1: dict(zip(("x", "y", "z", "phi", "theta", "psi"), (*local.position, *angles)))}
        first = generate_motion(motion, start, self.lam, self.library).values
        target = self.scene.objects[task.target]
        stack = self._stack_top(task) if task.skill == "pick-and-place" else None
        goal = self._free_spot(task) if task.skill == "uncover" else self.scene.pose(task.target)
        keys = key_constraints(task.skill, first, self.scene.objects[task.moved].spec, target.spec,
                               to_task.compose(goal), self.placed.get(task.target, 0),
                               None if stack is None else stack - held.position[2], self.piece_by_piece)
        path = generate_motion(motion, {**start, **keys}, self.lam, self.library).values
        path = meet_constraints(path, {**start, **keys}) if task.skill in _EXACT else path.copy()
        if task.skill in ("chop", "mash"):  # the tool is lifted over the object: its approach is not needed
            path = path[max(0, stroke_start(first) - round(len(path) * _LEAD_IN)):]
        lead = max(2, round(len(path) * _LEAD_IN))
        blend = 1.0 - minimum_jerk(np.linspace(0.0, 1.0, lead))
        path[:lead] += blend[:, None] * (np.array(list(start[1].values())) - path[0])
        cos, sin = math.cos(heading), math.sin(heading)
        x, y = path[:, 0].copy(), path[:, 1].copy()
        path[:, 0] = held.position[0] + cos * x - sin * y
        path[:, 1] = held.position[1] + sin * x + cos * y
        path[:, 2] += held.position[2]
        path[:, 5] += heading
        return path

    def _contents_in(self, task: SceneTask) -> np.ndarray:
        """The positions (N, 3) of the pieces of ``task``'s contents, in its target's frame."""
        return to_local(self.scene.pose(task.target), piece_positions(self.scene, task.contents))

    def _free_spot(self, task: SceneTask) -> Pose:
        """Where on the table a lid taken off ``task.target`` goes: beside it, clearest of the other bodies."""
        centre = np.array(self.scene.pose(task.target).position)
        away = self.scene.objects[task.target].spec.footprint_radius + \
            self.scene.objects[task.moved].spec.footprint_radius + 0.03
        others = [(np.array(self.scene.pose(name).position[:2]), obj.spec.footprint_radius)
                  for name, obj in self.scene.objects.items()
                  if obj.body is not None and name not in (task.moved, task.target)]

        def clearance(spot: np.ndarray) -> float:
            reach = math.hypot(*spot)
            inside = 0.0 if 0.35 <= reach <= 0.65 else -1.0
            return inside + min((float(np.linalg.norm(spot - xy)) - radius for xy, radius in others), default=1.0)

        spots = [centre[:2] + away * np.array([math.cos(a), math.sin(a)])
                 for a in np.linspace(0.0, 2.0 * math.pi, 12, endpoint=False)]
        best = max(spots, key=clearance)
        return Pose((float(best[0]), float(best[1]), 0.0))

    def _stack_top(self, task: SceneTask) -> float | None:
        """The height of the top of the rigid bodies lying on a flat target (None when nothing does)."""
        target = self.scene.objects[task.target]
        if target.spec.kind in ("round_container", "box_container"):
            return None
        centre = self.scene.pose(task.target).position
        tops = [pb.getAABB(obj.body, physicsClientId=self.scene.client)[1][2]
                for name, obj in self.scene.objects.items()
                if obj.body is not None and name not in (task.moved, task.target)
                and math.dist(self.scene.pose(name).position[:2], centre[:2]) <= target.spec.footprint_radius
                and self.scene.pose(name).position[2] > centre[2] + 0.5 * target.spec.extent[2]]
        return max(tops, default=None)

    def follow(self, targets: list[Pose], name: str | None = None, frame: str | None = None,
                record: bool = False) -> np.ndarray:
        """Track hand poses ``targets``, one per 10 ms.

        Returns the positions (N, 3) of the object ``name`` at each sample,
        in the frame of the body ``frame`` as it is at that sample. With
        ``record`` (the FOON motion) the planned and reached hand positions
        are kept for the path check.
        """
        positions = []
        for target in targets:
            self.arm.command(self.arm.solve(target))
            self.scene.step(self.substeps)
            if record:
                self.planned.append(target.position)
                self.reached.append(self.arm.hand_pose().position)
            if name is not None:
                position = np.array([self.scene.pose(name).position])
                positions.append(to_local(self.scene.pose(frame), position)[0] if frame else position[0])
        return np.array(positions)

    def _move_joints(self, goal: Sequence[float]) -> None:
        """A joint-space move to ``goal`` (minimum jerk, at most about 1 rad/s per joint)."""
        here = np.array(self.arm.joint_positions())
        delta = np.array(goal) - here
        count = max(30, math.ceil(np.abs(delta).max() / _JOINT_SPEED / _SAMPLE_PERIOD))
        for k in range(1, count + 1):
            self.arm.command(here + delta * minimum_jerk(np.array(k / count)))
            self.scene.step(self.substeps)

    def _settle_at(self, target: Pose, seconds: float = 1.0) -> float:
        """Hold the hand at ``target`` until it is within 5 mm (at most ``seconds``); return the miss in m."""
        for _ in range(round(seconds / _SAMPLE_PERIOD)):
            miss = math.dist(self.arm.hand_pose().position, target.position)
            if miss <= 0.005:
                return miss
            self.follow([target])
        return math.dist(self.arm.hand_pose().position, target.position)

    def line_poses(self, target: Pose, speed: float = TRANSIT_SPEED, start: Pose | None = None) -> list[Pose]:
        """Hand poses every 10 ms along a straight line (and a slerp) from where the hand is (or ``start``) to ``target``."""
        here = self.arm.hand_pose() if start is None else start
        distance = min(math.dist(here.position, target.position), _LONGEST_TRANSIT)
        count = max(10, math.ceil(distance / speed / _SAMPLE_PERIOD))
        return [Pose(tuple(np.add(here.position, np.subtract(target.position, here.position) * k / count)),
                     _slerp(here.orientation, target.orientation, k / count)) for k in range(1, count + 1)]

    def move_to(self, target: Pose) -> None:
        """A joint-space move to the posture reaching ``target``, solved from the home posture."""
        self._move_joints(self.arm.solve_from_home(target)[0])

    def _line(self, target: Pose, speed: float = TRANSIT_SPEED) -> None:
        """Move the hand along a straight line to ``target`` (a transit move)."""
        self.follow(self.line_poses(target, speed))

    def _transit(self, target: Pose, speed: float = TRANSIT_SPEED) -> None:
        """Move the hand to ``target`` over the safe height: up, across, down (at ``speed`` m/s)."""
        for leg in self._transit_legs(self.arm.hand_pose(), target):
            self._line(leg, speed)

    @staticmethod
    def _transit_legs(here: Pose, target: Pose) -> list[Pose]:
        """Where each straight leg of a transit from ``here`` to ``target`` ends: up to the safe height, across, down."""
        height = max(_SAFE_HEIGHT, here.position[2], target.position[2] + 0.05)
        return [Pose((here.position[0], here.position[1], height), here.orientation),
                Pose((target.position[0], target.position[1], height), target.orientation), target]

    def _let_go(self) -> None:
        """Release the held body, move the hand clear of it, and let it collide with the arm again."""
        body = self.arm.release()
        self.scene.settle(0.2)
        hand = self.arm.hand_pose()
        self._line(hand.compose(Pose((0.0, 0.0, -_APPROACH))))
        here = self.arm.hand_pose()
        self._line(Pose((here.position[0], here.position[1], max(here.position[2], 0.25)), here.orientation))
        if body is not None:
            self.arm.set_collisions(body, True)

