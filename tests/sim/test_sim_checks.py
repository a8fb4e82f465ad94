"""The outcome checks prove the effect: hollow executions fail (empty bowl stirred, a sprinkle of one grain,
a hand off its path, a knife that never touches), and bodies outside a step collide."""

from __future__ import annotations


import numpy as np
import pybullet as pb
import pytest

from foonql.formats import parse_foon, read_foon
from foonql.sim import executor, processes, simulate_task_sequence, skills, turning
from foonql.sim.outcomes import MIN_CONTENTS_MOTION, MIN_SPRINKLED, PATH_TOLERANCE, check_path, check_poured, path_error
from foonql.sim.robot import Pose
from foonql.sim.scene import KitchenScene
from foonql.sim.shapes import UnknownShapeWarning

STIR_EMPTY_BOWL = """//
O416\tspoon\t1
S16\tclean
O13\tbowl\t0
S41\tempty
M60\tstir\t0:00\t0:05
O13\tbowl\t0
S41\tempty
//
"""

POUR_PAST_A_CUP = """//
O337\tpitcher\t1
S23\tcontains\t{water}
O475\twater\t1
S65\tin\t[pitcher]
O152\tdrinking glass\t0
S41\tempty
O1\tcup\t0
S41\tempty
M54\tpour\t0:13\t0:18
O152\tdrinking glass\t0
S23\tcontains\t{water}
O475\twater\t1
S65\tin\t[drinking glass]
//
"""


def test_path_error_is_the_distance_off_the_path_not_the_lag_along_it():
    planned = np.column_stack([np.linspace(0, 0.5, 51), np.zeros(51), np.zeros(51)])
    late = planned - [0.05, 0.0, 0.0]  # 5 cm behind, on the path
    assert path_error(planned, np.clip(late, 0, None)) == pytest.approx(0.0)
    off = planned + [0.0, PATH_TOLERANCE + 0.01, 0.0]
    outcome = check_path(planned, off)
    assert not outcome.done
    assert outcome.measurements["path_error_m"] == pytest.approx(PATH_TOLERANCE + 0.01)
    assert f"{PATH_TOLERANCE + 0.01:.3f} m" in outcome.cause
    assert check_path(planned, planned + [0.0, 0.01, 0.0]).done


@pytest.mark.sim
def test_stirring_an_empty_bowl_fails():
    (step,) = simulate_task_sequence(list(parse_foon(STIR_EMPTY_BOWL).units)).steps
    assert step.skill == "stir" and step.status == "failed", step
    assert step.measurements["pieces"] == 0
    assert step.measurements["fraction_inside"] >= 0.95  # the tool did stir inside: only the contents are missing
    assert "empty" in step.reason


@pytest.mark.sim
@pytest.mark.parametrize("landed, done", [(MIN_SPRINKLED - 1, False), (MIN_SPRINKLED + 1, True)])
def test_a_sprinkle_needs_a_minimum_count_in_the_target(landed, done):
    with KitchenScene() as scene:
        shaker = scene.add_object("shaker", (0.45, 0.2))
        bowl = scene.add_object("bowl", (0.45, -0.1))
        salt = scene.add_contents("salt", shaker.name)
        for k, sphere in enumerate(salt.spheres[:landed]):
            spot = scene.pose(bowl.name).compose(Pose((0.02 * (k % 3 - 1), 0.02 * (k // 3), 0.03))).position
            pb.resetBasePositionAndOrientation(sphere, spot, (0, 0, 0, 1), physicsClientId=scene.client)
        scene.settle(0.5)
        outcome = check_poured(scene, (salt.name,), bowl.name, shaker.name, released_only=True)
    assert outcome.measurements["in_target"] == landed
    assert outcome.measurements["fraction_in_target"] == 1.0  # all that left landed: the count decides
    assert outcome.done is done
    assert (outcome.cause is None) is done


@pytest.mark.sim
@pytest.mark.parametrize("clearance, done", [(skills.BLADE_CLEARANCE, True), (0.15, False)])
def test_a_slice_cuts_the_tomato_into_pieces_and_a_knife_that_never_touches_fails(recipes_dir, monkeypatch,
                                                                                  clearance, done):
    monkeypatch.setattr(skills, "BLADE_CLEARANCE", clearance)  # 0.15: the strokes end 15 cm over the board
    units = list(read_foon(recipes_dir / "ham_and_cheese_sandwich.txt").units)[:2]
    placed, sliced = simulate_task_sequence(units).steps
    assert placed.status == "done"
    assert sliced.skill == "chop" and sliced.status == ("done" if done else "failed"), sliced
    if done:
        assert sliced.measurements["pieces"] >= sliced.measurements["pieces_expected"] == 3
    else:
        assert sliced.measurements["pieces"] == 1 and sliced.measurements["cuts"] == 0
        assert "never went through" in sliced.reason


@pytest.mark.sim
@pytest.mark.parametrize("clearance, done", [(0.002, True), (0.15, False)])
def test_a_mash_turns_the_avocado_to_paste_in_the_bowl_and_a_fork_that_never_touches_fails(recipes_dir, monkeypatch,
                                                                                           clearance, done):
    monkeypatch.setattr(skills, "BLADE_CLEARANCE", clearance)  # 0.15: the strokes end 15 cm over the bowl
    units = list(read_foon(recipes_dir / "guacamole.txt").units)
    (mashed,) = simulate_task_sequence([units[4]]).steps
    assert mashed.skill == "mash" and mashed.status == ("done" if done else "failed"), mashed
    if done:
        assert mashed.measurements["paste"] == 12 and mashed.measurements["paste_in_place"] >= 10
    else:
        assert mashed.measurements["strokes"] == 0 and "never went through" in mashed.reason


@pytest.mark.sim
@pytest.mark.parametrize("chilled", [True, False])
def test_the_jar_chills_in_the_refrigerator_and_one_left_on_the_counter_does_not(recipes_dir, chilled):
    units = list(read_foon(recipes_dir / "overnight_oats.txt").units)
    with pytest.warns(UnknownShapeWarning, match="oat mixture"):  # the chill's input: a box stands in, unused
        steps = simulate_task_sequence([units[2], units[8], units[9]] if chilled else [units[2], units[9]]).steps
    chill = steps[-1]
    assert chill.skill == "heat" and chill.status == ("done" if chilled else "failed"), chill
    assert (chill.measurements["temperature_c"] <= 5.0) is chilled
    assert chill.measurements["on_source"] is chilled


@pytest.mark.sim
@pytest.mark.parametrize("attached", [True, False])
def test_the_blender_swirls_the_milk_in_the_jar_attached_to_it_and_not_in_a_jar_beside_it(recipes_dir, attached):
    units = list(read_foon(recipes_dir / "fruit_smoothie.txt").units)
    steps = simulate_task_sequence([units[7], units[9], units[10]] if attached else [units[7], units[10]]).steps
    if attached:
        assert steps[1].skill == "cover" and steps[1].status == "done", steps[1]  # attach: the jar set on the base
    blend = steps[-1]
    assert blend.skill == "blend" and blend.measurements["pressed"], blend
    assert blend.status == ("done" if attached else "failed") and blend.measurements["on_blender"] is attached
    assert (blend.measurements["contents_moved_m"] >= MIN_CONTENTS_MOTION) is attached
    if attached:
        assert blend.measurements["still_inside"] >= 0.8 * blend.measurements["pieces"] > 0


@pytest.mark.sim
@pytest.mark.parametrize("boiled", [True, False])
def test_the_tea_bag_brews_in_water_poured_from_the_boiled_kettle_and_not_in_cold_water(recipes_dir, boiled):
    units = list(read_foon(recipes_dir / "cup_of_tea.txt").units)
    steps = simulate_task_sequence(units[:6] if boiled else [units[0], *units[3:6]]).steps
    brew = steps[-1]
    assert brew.skill == "brew" and brew.measurements["items_in"] == 1 and brew.measurements["pieces"] > 0, brew
    assert brew.status == ("done" if boiled else "failed")
    assert (brew.measurements["temperature_c"] >= brew.measurements["target_c"] == 60.0) is boiled


@pytest.mark.sim
def test_the_stove_switched_on_heats_the_milk_to_hot_and_a_stove_left_off_does_not(recipes_dir):
    placed, poured, switched, heated = simulate_task_sequence(_hot_chocolate(recipes_dir, 1, 2, 3, 4)).steps
    assert switched.skill == "switch on" and switched.status == "done" and switched.measurements["pressed"]
    assert heated.skill == "heat" and heated.status == "done", heated
    assert heated.measurements["temperature_c"] >= heated.measurements["target_c"] == 60.0
    *_, cold = simulate_task_sequence(_hot_chocolate(recipes_dir, 1, 2, 4)).steps
    assert cold.status == "failed" and "is off" in cold.reason
    assert cold.measurements["temperature_c"] < 60.0


@pytest.mark.sim
def test_a_press_that_stops_over_the_switch_does_not_switch_the_stove_on(recipes_dir, monkeypatch):
    monkeypatch.setattr(processes, "PRESS_DEPTH", -0.05)  # the hand stops 5 cm over the switch
    placed, switched = simulate_task_sequence(_hot_chocolate(recipes_dir, 1, 3)).steps
    assert switched.status == "failed" and not switched.measurements["appliance_on"]
    assert "never touched" in switched.reason


def _hot_chocolate(recipes_dir, *numbers):
    units = list(read_foon(recipes_dir / "hot_chocolate.txt").units)
    return [units[number - 1] for number in numbers]


@pytest.mark.sim
@pytest.mark.parametrize("recipe, number, skill", [("scrambled_eggs", 0, "crack"), ("lemonade", 2, "squeeze")])
@pytest.mark.parametrize("shift, done", [(0.0, True), (0.2, False)])
def test_an_egg_cracked_or_a_lemon_squeezed_over_the_bowl_fills_it_and_one_beside_it_does_not(
        recipes_dir, monkeypatch, recipe, number, skill, shift, done):
    aimed = executor.key_constraints

    def beside(*args, **kwargs):  # 0.2: the egg or lemon is carried 20 cm beside the bowl
        keys = aimed(*args, **kwargs)
        return {t: {d: v + (shift if d == "y" else 0.0) for d, v in pose.items()} for t, pose in keys.items()}

    monkeypatch.setattr(executor, "key_constraints", beside)
    unit = list(read_foon(recipes_dir / f"{recipe}.txt").units)[number]
    (step,) = simulate_task_sequence([unit]).steps
    assert step.skill == skill and step.status == ("done" if done else "failed"), step
    assert step.measurements["pieces"] > 0
    assert (step.measurements["fraction_in_target"] >= 0.8) is done


@pytest.mark.sim
def test_a_spoon_kept_after_its_scoop_pours_exactly_the_spheres_it_carried(recipes_dir):
    units = list(read_foon(recipes_dir / "cup_of_tea.txt").units)[7:9]
    scoop, pour = simulate_task_sequence(units).steps
    assert scoop.skill == "scoop" and pour.skill == "pour"
    assert pour.measurements["pieces"] == scoop.measurements["spheres_carried"]
    if pour.status == "done":
        assert pour.measurements["pieces"] > 0 and pour.measurements["fraction_in_target"] >= 0.8


FLIP_THE_PANCAKE = """//
O311\tpancake\t1
S86\tpartly cooked
S65\tin\t[cooking pan]
O412\tspatula\t1
S16\tclean
M32\tflip\t5:28\t5:31
O311\tpancake\t1
S86\tpartly cooked
S46\tflipped
S65\tin\t[cooking pan]
//
"""


@pytest.mark.sim
@pytest.mark.parametrize("roll, done", [(turning.FLIP_ROLL, True), (0.0, False)])
def test_a_flip_turns_the_pancake_over_in_its_pan_and_one_that_never_rolls_it_fails(monkeypatch, roll, done):
    monkeypatch.setattr(turning, "FLIP_ROLL", roll)  # 0: lifted and let fall back as it was
    (step,) = simulate_task_sequence(list(parse_foon(FLIP_THE_PANCAKE).units)).steps
    assert step.skill == "flip" and step.status == ("done" if done else "failed"), step
    assert (step.measurements["turned_deg"] >= 150) is done
    if not done:
        assert "under the 150 of a flip" in step.reason


@pytest.mark.sim
@pytest.mark.parametrize("put_back, done", [(False, True), (True, False)])
def test_a_peel_takes_every_strip_of_skin_off_the_banana_and_one_that_puts_them_back_fails(
        recipes_dir, monkeypatch, put_back, done):
    if put_back:  # each strip carried "off" to a spot on the banana's own top
        def on_the_banana(self, task):
            low, high = pb.getAABB(self.scene.objects[task.target].body, physicsClientId=self.scene.client)
            return Pose(((low[0] + high[0]) / 2, (low[1] + high[1]) / 2, high[2]))

        monkeypatch.setattr(executor.StepExecutor, "_free_spot", on_the_banana)
    unit = list(read_foon(recipes_dir / "fruit_smoothie.txt").units)[0]
    (step,) = simulate_task_sequence([unit]).steps
    assert step.skill == "peel" and step.status == ("done" if done else "failed"), step
    assert step.measurements["skin_pieces"] == turning.SKIN_PIECES
    assert step.measurements["still_attached"] == 0  # the hand took every strip in both runs
    assert (step.measurements["pieces_off"] == turning.SKIN_PIECES) is done


@pytest.mark.sim
@pytest.mark.parametrize("shift, done", [(0.0, True), (0.15, False)])
def test_jelly_scooped_is_spread_onto_the_bread_and_a_spread_beside_it_fails(recipes_dir, monkeypatch, shift, done):
    aimed = executor.key_constraints

    def beside(skill, *args, **kwargs):  # 0.15: the strokes run 15 cm beside the bread
        keys = aimed(skill, *args, **kwargs)
        if skill != "spread":
            return keys
        return {t: {d: v + (shift if d == "y" else 0.0) for d, v in pose.items()} for t, pose in keys.items()}

    monkeypatch.setattr(executor, "key_constraints", beside)
    units = list(read_foon(recipes_dir / "peanut_butter_and_jelly_sandwich.txt").units)
    _, scoop, spread = simulate_task_sequence([units[0], units[3], units[4]]).steps
    assert scoop.status == "done" and spread.skill == "spread", scoop
    assert spread.status == ("done" if done else "failed"), spread
    assert spread.measurements["spheres_carried"] == scoop.measurements["spheres_carried"]
    assert (spread.measurements["spheres_on_target"] >= 2) is done
