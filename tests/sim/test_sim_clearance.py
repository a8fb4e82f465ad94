"""Collision-aware plans: the layout leaves room, a carried body is lifted over what stands in its way,
a plan that would knock a body is never driven, and the planning IK's damped-least-squares steps meet their poses."""

from __future__ import annotations

import math

import numpy as np
import pybullet as pb
import pytest

from foonql.formats import parse_foon
from foonql.sim import executor, simulate_task_sequence
from foonql.sim.clearance import CLEARANCE, Clearance, lift_profile
from foonql.sim.grasping import GraspPlanner
from foonql.sim.robot import DLS_STEPS, HAND_DOWN, Pose
from foonql.sim.scene import KitchenScene
from foonql.sim.staging import LAYOUT_GAP, layout

from tests.sim.test_sim_checks import POUR_PAST_A_CUP

COUNTER = (-0.1, 1.0, -0.8, 0.8)


def test_a_crowded_layout_overlaps_nothing_and_stays_on_the_counter():
    radii = [0.21, 0.12, 0.1, 0.1, 0.1, 0.1, 0.1, 0.1, 0.07, 0.06, 0.06, 0.05, 0.04, 0.03]  # 14 bodies, as fried rice
    spots = layout(radii, [None] * len(radii), COUNTER)
    for i, (a, ra) in enumerate(zip(spots, radii)):
        assert COUNTER[0] + ra <= a[0] <= COUNTER[1] - ra and COUNTER[2] + ra <= a[1] <= COUNTER[3] - ra
        for b, rb in zip(spots[:i], radii):
            assert math.dist(a, b) - ra - rb >= LAYOUT_GAP - 1e-9, (a, b)


def test_an_uncrowded_layout_keeps_to_the_arcs_in_front_of_the_arm():
    spots = layout([0.07, 0.06, 0.05], [None, 0, None], COUNTER)
    assert all(0.36 - 1e-9 <= math.hypot(*xy) <= 0.64 + 1e-9 and abs(math.atan2(xy[1], xy[0])) <= math.pi / 3 + 1e-9
               for xy in spots)


def test_a_lift_profile_rises_over_the_hit_and_keeps_the_pinned_ends():
    profile = lift_profile(500, [(250, 0.08)], 10, pin_end=True)
    assert profile[0] == 0.0 and profile[-1] == 0.0
    assert profile[240:261] == pytest.approx(0.08)
    assert np.all(np.diff(profile[:240]) >= -1e-12) and profile[150] == 0.0
    free = lift_profile(100, [(95, 0.05)], 10, pin_end=False)
    assert free[-1] == pytest.approx(0.05) and free[0] == 0.0


@pytest.mark.sim
def test_a_pose_through_a_body_not_in_the_step_is_a_hit_and_one_over_it_is_clear():
    with KitchenScene() as scene:
        scene.add_object("pitcher", (0.45, 0.25))
        scene.add_object("drinking glass", (0.45, -0.1))
        cup = scene.add_object("cup", (0.45, 0.1))
        scene.settle(0.2)
        check = Clearance(scene, "pitcher", "drinking glass", "pour")
        start = scene.pose("pitcher").position
        through = Pose((0.45, 0.12, start[2]))
        over = Pose((0.45, 0.12, start[2] + scene.objects[cup.name].spec.extent[2] + 2 * CLEARANCE))
        (hit,) = check.held_hits([through, over])
        assert hit.index == 0 and hit.name == "cup" and hit.gap < 0
        assert hit.lift > 0.1  # over the cup's top, with room to spare
        assert scene.pose("pitcher").position == pytest.approx(start)  # put back; the physics never stepped


@pytest.mark.sim
@pytest.mark.parametrize("checked", [True, False])
def test_a_carried_pitcher_passes_clear_of_the_cup_in_its_way_and_a_blind_plan_knocks_it(monkeypatch, checked):
    moved = []
    run = executor.StepExecutor._run

    def measuring(self, staged, start):
        before = self.scene.pose("cup").position
        result = run(self, staged, start)
        moved.append(math.dist(before, self.scene.pose("cup").position))
        return result

    monkeypatch.setattr(executor.StepExecutor, "_run", measuring)
    if not checked:  # a plan blind to the cup: the hand and the pitcher go through it
        monkeypatch.setattr(Clearance, "held_hits", lambda self, poses: [])
        monkeypatch.setattr(Clearance, "hand_hit", lambda self, arm, index: None)
    positions = {"pitcher": (0.45, 0.22), "drinking glass": (0.45, -0.05), "cup": (0.5, 0.09)}
    (step,) = simulate_task_sequence(list(parse_foon(POUR_PAST_A_CUP).units), positions=positions).steps
    assert step.status == "done", step
    if checked:
        assert moved[0] < 0.002  # left alone, a body moves under 1 mm
    else:
        assert moved[0] > 0.02


@pytest.mark.sim
def test_a_plan_that_cannot_pass_clear_is_never_driven(monkeypatch):
    grasps = GraspPlanner.grasps
    monkeypatch.setattr(GraspPlanner, "grasps", lambda self, task, pose: grasps(self, task, pose)[:1])
    monkeypatch.setattr(executor, "MAX_LIFT", 0.0)  # one grasp, carried straight beside the glass: the cup is in the way
    positions = {"pitcher": (0.45, 0.22), "drinking glass": (0.45, -0.05), "cup": (0.45, 0.09)}
    (step,) = simulate_task_sequence(list(parse_foon(POUR_PAST_A_CUP).units), positions=positions).steps
    assert step.status == "failed" and "no clear path" in step.reason and "'cup'" in step.reason, step
    assert step.sim_time < 1.0  # the arm never moved


@pytest.mark.sim
def test_damped_least_squares_steps_meet_nearby_poses_and_reach_plans_a_path_with_them():
    with KitchenScene() as scene:
        arm = scene.arm
        path = [Pose((0.45 + 0.1 * math.sin(t / 10), 0.15 * math.cos(t / 14), 0.2),
                     tuple(pb.getQuaternionFromEuler((math.pi, 0.2 * math.sin(t / 8), t / 40)))) for t in range(40)]
        angles = arm.solve_from_home(path[0])[0]
        for target in path[1:]:  # a few centimetres apart, as a plan's key poses
            angles, met = arm._dls(target, angles, DLS_STEPS, 0.003)
            assert met
            assert math.dist(arm.hand_pose().position, target.position) <= 0.003
        far = Pose((0.3, -0.4, 0.1), HAND_DOWN)  # a jump no few steps make: reach falls back to pybullet's solver
        assert not arm._dls(far, angles, 1, 0.003)[1]
        miss, _ = arm.reach([path[0], path[0], *path[1:], far])
        assert miss <= 0.01
