"""Demonstrations from the embedded recipes, a step that fails on purpose, the report, determinism."""

from __future__ import annotations

import json

import pytest

from foonql.errors import MotionError
from foonql.formats import read_foon
from foonql.motion import generate_motion
from foonql.sim import executor, simulate_task_sequence, write_report
from foonql.sim.outcomes import MIN_CONTENTS_MOTION, MIN_SCOOPED, MIN_STIR_PATH, PATH_TOLERANCE, POUR_SUCCESS
from foonql.sim.robot import REACH_TOLERANCE, PandaArm

pytestmark = pytest.mark.sim


def _units(recipes_dir, name):
    return list(read_foon(recipes_dir / f"{name}.txt").units)


def _assert_all_simulated_done(run):
    failed = [(step.motion, step.measurements) for step in run.steps if step.status == "failed"]
    assert not failed
    assert run.count("done") > 0


def test_ham_and_cheese_sandwich_all_simulated_steps_done(recipes_dir):
    run = simulate_task_sequence(_units(recipes_dir, "ham_and_cheese_sandwich"))
    _assert_all_simulated_done(run)
    assert [step.status for step in run.steps].count("done") == 8
    sliced = next(step for step in run.steps if step.motion == "slice")
    assert sliced.skill == "chop" and sliced.measurements["pieces"] >= 3


def test_pour_water_from_the_pitcher_into_the_drinking_glass(recipes_dir):
    pour = _units(recipes_dir, "glass_of_water")[1]
    run = simulate_task_sequence([pour])
    (step,) = run.steps
    assert step.status == "done"
    assert step.measurements["fraction_in_target"] >= POUR_SUCCESS


def test_glass_of_water_recipe_all_simulated_steps_done(recipes_dir):
    run = simulate_task_sequence(_units(recipes_dir, "glass_of_water"))
    _assert_all_simulated_done(run)
    assert [step.skill for step in run.steps] == ["pour", "pour"]
    assert all(step.measurements["fraction_in_target"] >= POUR_SUCCESS for step in run.steps)


def test_guacamole_all_simulated_steps_done(recipes_dir):
    run = simulate_task_sequence(_units(recipes_dir, "guacamole"))
    _assert_all_simulated_done(run)
    skills = {step.skill for step in run.steps if step.status == "done"}
    assert skills == {"pick-and-place", "chop", "mash", "squeeze", "sprinkle", "mix"}
    assert run.count("done") == 15 and not run.warnings


def test_target_moved_out_of_reach_fails_before_the_arm_moves(recipes_dir, tmp_path):
    pour = _units(recipes_dir, "glass_of_water")[1]
    run = simulate_task_sequence([pour], positions={"drinking glass": (1.3, 0.0)})
    (step,) = run.steps
    assert step.status == "failed" and step.reason.startswith("out of reach")
    assert step.measurements["reach_miss_m"] > REACH_TOLERANCE
    assert step.measurements["path_error_m"] == 0.0  # never driven
    report = json.loads(write_report([run], tmp_path / "report.json").read_text())
    (entry,) = report["runs"][0]["steps"]
    assert set(entry) >= {"motion", "objects", "status", "measurements", "sim_time", "reason"}
    assert entry["status"] == "failed" and entry["measurements"] == step.measurements
    assert report["runs"][0]["goal"] == run.goal and report["runs"][0]["wall_time"] > 0


def test_a_pour_aimed_beside_the_glass_fails_with_its_measured_fraction(recipes_dir, monkeypatch):
    aimed = executor.key_constraints

    def beside(*args, **kwargs):
        keys = aimed(*args, **kwargs)
        return {t: {d: v + (0.15 if d == "y" else 0.0) for d, v in pose.items()} for t, pose in keys.items()}

    monkeypatch.setattr(executor, "key_constraints", beside)
    (step,) = simulate_task_sequence([_units(recipes_dir, "glass_of_water")[1]]).steps
    assert step.status == "failed", step
    assert step.measurements["fraction_in_target"] < POUR_SUCCESS
    assert "landed in the target" in step.reason


def test_equal_seeds_give_equal_runs(recipes_dir):
    pour = _units(recipes_dir, "glass_of_water")[1]
    first, second = (simulate_task_sequence([pour], seed=3) for _ in range(2))
    assert [s.to_dict() for s in first.steps] == [s.to_dict() for s in second.steps]


def test_equal_seeds_give_equal_runs_of_a_whole_recipe(recipes_dir):
    units = _units(recipes_dir, "glass_of_water")
    first, second = (simulate_task_sequence(units, seed=5) for _ in range(2))
    assert len(first.steps) == 2
    assert [s.to_dict() for s in first.steps] == [s.to_dict() for s in second.steps]
    assert first.sim_time == second.sim_time


def test_a_step_whose_motion_generation_raises_is_not_simulated_and_the_run_goes_on(recipes_dir, monkeypatch):
    calls = []

    def failing_once(*args, **kwargs):
        calls.append(args[0])
        if len(calls) == 1:
            raise MotionError("forced to fail for the test")
        return generate_motion(*args, **kwargs)

    collisions = {}
    set_collisions = PandaArm.set_collisions

    def recording(self, body, enabled):
        collisions[body] = enabled
        set_collisions(self, body, enabled)

    monkeypatch.setattr(executor, "generate_motion", failing_once)
    monkeypatch.setattr(PandaArm, "set_collisions", recording)
    after_first = {}

    def progress(number, total, result):
        if number == 1:
            after_first.update(collisions)

    run = simulate_task_sequence(_units(recipes_dir, "ham_and_cheese_sandwich")[:3], progress=progress)
    broken, sliced, placed = run.steps
    assert broken.status == "not simulated" and broken.skill == "pick-and-place"
    assert "MotionError: forced to fail for the test" in broken.reason
    assert broken.sim_time > 0
    assert sliced.skill == "chop" and sliced.status == "done", sliced
    assert placed.status == "done", placed.measurements
    assert placed.measurements["path_error_m"] < PATH_TOLERANCE
    assert after_first and all(after_first.values()), after_first  # the arm collides with every body again


def test_spoon_scoops_jelly_from_the_jar_of_the_peanut_butter_sandwich(recipes_dir):
    scoop = _units(recipes_dir, "peanut_butter_and_jelly_sandwich")[3]
    run = simulate_task_sequence([scoop])
    (step,) = run.steps
    assert step.skill == "scoop" and step.objects == ("jar", "jelly", "spoon")
    assert step.status == "done"
    assert step.measurements["spheres_carried"] >= MIN_SCOOPED


def test_spoon_stirs_the_lemonade_inside_the_pitcher(recipes_dir):
    stir = _units(recipes_dir, "lemonade")[7]
    run = simulate_task_sequence([stir])
    (step,) = run.steps
    assert step.skill == "stir" and step.status == "done"
    assert step.measurements["fraction_inside"] >= 0.95
    assert step.measurements["path_inside_m"] >= MIN_STIR_PATH
    assert step.measurements["contents_moved_m"] >= MIN_CONTENTS_MOTION
    assert step.measurements["path_error_m"] <= PATH_TOLERANCE
