"""From units to skills: what is executable, what is reported as not simulated and why."""

from __future__ import annotations

import warnings

import pytest

from foonql.model import FunctionalUnit, MotionNode, ObjectNode, ObjectRef, State
from foonql.motion import default_library
from foonql.sim.mapping import StepTask, Unmapped, map_unit
from foonql.sim.shapes import UnknownShapeWarning, load_shape_table
from foonql.sim.simulate import stage_units
from foonql.sim.staging import SceneTask

pytestmark = pytest.mark.sim


def _unit(motion, inputs, outputs):
    return FunctionalUnit(tuple(inputs), MotionNode(motion), tuple(outputs))


def test_pick_and_place_target_comes_from_the_output_state():
    tomato = ObjectNode("tomato", (State("whole"),))
    board = ObjectNode("cutting board", (State("empty"),))
    placed = ObjectNode("tomato", (State("whole"), State("on", related="cutting board")))
    task = map_unit(_unit("pick-and-place", [ObjectRef(tomato, True), ObjectRef(board, False)],
                          [ObjectRef(placed, True)]), "pick-and-place", load_shape_table())
    assert isinstance(task, StepTask)
    assert (task.moved, task.target) == (tomato, "cutting board")


def test_motion_without_model_and_motion_the_kitchen_cannot_do_are_not_simulated():
    egg = ObjectNode("egg", (State("whole"),))
    bowl = ObjectNode("bowl", (State("empty"),))
    knife = ObjectNode("knife", (State("clean"),))
    crack = _unit("peel", [ObjectRef(egg, True), ObjectRef(bowl, False)], [ObjectRef(egg, True)])
    slice_ = _unit("slice", [ObjectRef(knife, True), ObjectRef(bowl, False)], [ObjectRef(bowl, False)])
    spread = _unit("spread", [ObjectRef(knife, True), ObjectRef(bowl, False)], [ObjectRef(bowl, False)])
    staging = stage_units([crack, slice_, spread], default_library(), load_shape_table())
    reasons = [step.task.reason for step in staging.steps]
    assert all(isinstance(step.task, Unmapped) for step in staging.steps)
    assert "No motion model for 'peel'" in reasons[0]
    assert "no rigid ingredient among the inputs to cut" in reasons[1]
    assert "nothing in the scene's 'knife' to spread" in reasons[2]  # nothing scooped onto it before


def test_a_crack_with_no_pourable_output_is_not_simulated_and_one_with_it_makes_it_by_the_step():
    egg = ObjectNode("egg", (State("whole"),))
    bowl = ObjectNode("bowl", (State("empty"),))
    inside = ObjectNode("egg white and yolk", (State("in", related="bowl"),))
    bare = _unit("crack", [ObjectRef(egg, True), ObjectRef(bowl, False)], [ObjectRef(egg, True)])
    full = _unit("crack", [ObjectRef(egg, True), ObjectRef(bowl, False)], [ObjectRef(inside, False)])
    first, = stage_units([bare], default_library(), load_shape_table()).steps
    assert "no pourable output to crack 'egg' into" in first.task.reason
    staging = stage_units([full], default_library(), load_shape_table())
    assert staging.steps[0].task.contents == ("egg white and yolk",)
    assert [(p.name, p.by_step) for p in staging.placements][-1] == ("egg white and yolk", True)


def test_a_slice_moves_the_knife_through_the_ingredient_and_knows_the_output_state():
    tomato = ObjectNode("tomato", (State("whole"),))
    knife = ObjectNode("knife", (State("clean"),))
    sliced = ObjectNode("tomato", (State("sliced"),))
    unit = _unit("slice", [ObjectRef(knife, True), ObjectRef(tomato, False)], [ObjectRef(sliced, False)])
    (step,) = stage_units([unit], default_library(), load_shape_table()).steps
    assert (step.task.skill, step.task.moved, step.task.target) == ("chop", "knife", "tomato")
    assert step.task.states_of("tomato") == ("sliced",)


def test_pour_stages_the_spheres_in_the_source_and_moves_them_to_the_target():
    pitcher = ObjectNode("pitcher", (State("contains", ["water"]),))
    water = ObjectNode("water", (State("in", related="pitcher"),))
    glass = ObjectNode("drinking glass", (State("empty"),))
    poured = ObjectNode("water", (State("in", related="drinking glass"),))
    unit = _unit("pour", [ObjectRef(pitcher, True), ObjectRef(water, True), ObjectRef(glass, False)],
                 [ObjectRef(poured, True)])
    staging = stage_units([unit], default_library(), load_shape_table())
    assert [(p.name, p.holder) for p in staging.placements] == [
        ("pitcher", None), ("water", "pitcher"), ("drinking glass", None)]
    assert staging.steps[0].task == SceneTask("pour", "pitcher", "drinking glass", ("water",),
                                              (("water", ("in",)),))


def test_every_recipe_stages_its_pourables_inside_containers(recipes_dir):
    from foonql.formats import read_foon

    library, shapes = default_library(), load_shape_table()
    for path in sorted(recipes_dir.glob("*.txt")):
        with warnings.catch_warnings():
            warnings.simplefilter("ignore", UnknownShapeWarning)
            staging = stage_units(list(read_foon(path).units), library, shapes)
            loose = [p.name for p in staging.placements if shapes.lookup(p.label).is_pourable and p.holder is None]
        assert not loose, (path.name, loose)
        stranded = [step.task.reason for step in staging.steps
                    if isinstance(step.task, Unmapped) and "is pourable and in no container" in step.task.reason]
        assert not stranded, (path.name, stranded)


def test_pouring_milk_that_is_in_a_carton_moves_the_carton():
    carton = ObjectNode("carton", (State("contains", ["milk"]),))
    milk = ObjectNode("milk", (State("in", related="carton"),))
    cup = ObjectNode("cup", (State("contains", ["tea"]),))
    poured = ObjectNode("milk", (State("in", related="cup"),))
    both = _unit("pour", [ObjectRef(carton, True), ObjectRef(milk, True), ObjectRef(cup, False)],
                 [ObjectRef(poured, True)])
    milk_only = _unit("pour", [ObjectRef(milk, True), ObjectRef(cup, False)], [ObjectRef(poured, True)])
    for unit in (both, milk_only):
        staging = stage_units([unit], default_library(), load_shape_table())
        assert staging.steps[0].task == SceneTask("pour", "carton", "cup", ("milk",), (("milk", ("in",)),))


def test_a_pour_from_a_spoon_after_a_scoop_pours_what_the_scoop_took(recipes_dir):
    from foonql.formats import read_foon

    units = list(read_foon(recipes_dir / "cup_of_tea.txt").units)[7:9]
    scoop, pour = stage_units(units, default_library(), load_shape_table()).steps
    assert (scoop.task.skill, scoop.task.moved, scoop.task.contents) == ("scoop", "spoon", ("sugar",))
    assert (pour.task.skill, pour.task.moved, pour.task.contents) == ("pour", "spoon", ("sugar",))
