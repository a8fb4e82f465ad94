"""From a functional unit to what the arm does: the skill, the object moved, its target.

A unit's motion label is resolved to a canonical motion type by the motion
library (``put inside`` -> ``pick-and-place``, ``slice`` -> ``chop``); the
kitchen executes those of :data:`SKILLS` (with the processes of
:mod:`foonql.sim.processes`); a cut or mash moves the knife or fork (the
moving utensil) through the passive ingredient. The object to move is the input with
motion identifier 1 (``ObjectRef.moving``); the target is the container or
surface the moved object ends ``in`` or ``on`` in the unit's outputs, else
the passive input that is a container or surface. A unit that does not fit
(no moving object, no target, contents that are not in the scene) gets a
:class:`Unmapped` with the reason, and is reported as not simulated.
"""

from __future__ import annotations

from dataclasses import dataclass

from foonql.model import FunctionalUnit, ObjectNode
from foonql.sim.processes import LID_SKILLS, PROCESS_SKILLS
from foonql.sim.shapes import ShapeTable

__all__ = ["SKILLS", "HEAT_SOURCES", "BLENDERS", "StepTask", "Unmapped", "map_unit", "container_of", "contents_of"]

SKILLS = ("pick-and-place", "pour", "sprinkle", "stir", "mix", "scoop", "chop", "mash", "spread", "crack", "squeeze",
          *LID_SKILLS,
          *PROCESS_SKILLS)
"""Canonical motion types and processes the kitchen executes."""

HEAT_SOURCES = ("stove", "oven", "burner", "hot plate", "microwave", "toaster", "grill", "refrigerator", "freezer")
"""Labels of the appliances that heat (or, the last two, cool) what stands on or in them."""

BLENDERS = ("blender", "food processor")
"""Labels of the appliances whose blade blends what is in the jar standing on them."""

_RELATIONS = ("in", "on", "inside", "onto", "into", "on top of", "in between")


@dataclass(frozen=True, slots=True)
class StepTask:
    """One executable step: ``skill`` moves input ``moved`` with respect to ``target``.

    ``target`` is an input node, or the label of a container or surface the
    outputs name. ``contents`` are the labels of the pourable or loose items
    a pour or sprinkle transfers; for stir, mix and scoop ``moved`` is the tool.
    """

    skill: str
    moved: ObjectNode
    target: ObjectNode | str
    contents: tuple[str, ...] = ()


@dataclass(frozen=True, slots=True)
class Unmapped:
    """A step the kitchen cannot execute, and why."""

    reason: str


def container_of(node: ObjectNode) -> str | None:
    """The label of the container or surface ``node`` is ``in`` or ``on``, if a state says so."""
    for state in node.states:
        if state.related and state.label in _RELATIONS:
            return state.related
    return None


def contents_of(node: ObjectNode) -> tuple[str, ...]:
    """The ingredients a container node ``contains``, sorted."""
    return tuple(sorted(node.ingredients))


def _moved_and_passive(unit: FunctionalUnit) -> tuple[list[ObjectNode], list[ObjectNode]]:
    moved = [ref.node for ref in unit.inputs if ref.moving]
    passive = [ref.node for ref in unit.inputs if not ref.moving]
    return moved, passive


def _output_container(unit: FunctionalUnit, label: str) -> str | None:
    """Where the output node of ``label`` ends up (``in [bowl]``), if the unit says."""
    for node in unit.output_nodes:
        if node.label == label and container_of(node):
            return container_of(node)
    return None


def _first(nodes: list[ObjectNode], shapes: ShapeTable, roles: tuple[str, ...]) -> ObjectNode | None:
    return next((node for node in nodes if shapes.lookup(node.label).role in roles), None)


def map_unit(unit: FunctionalUnit, skill: str, shapes: ShapeTable) -> StepTask | Unmapped:
    """Map ``unit``, whose motion resolves to canonical ``skill``, to a :class:`StepTask`."""
    if skill not in SKILLS:
        return Unmapped(f"the kitchen has no way to execute {skill!r} (it executes {', '.join(SKILLS)})")
    moved, passive = _moved_and_passive(unit)
    if skill in ("heat", "blend", "brew"):
        return _map_heat(unit, shapes, skill)
    if skill in ("switch on", "switch off"):  # the appliance, whether or not it is marked as moving
        appliance = next((node for node in unit.input_nodes if node.label in HEAT_SOURCES), None) \
            or (moved or list(unit.input_nodes) or [None])[0]
        return StepTask(skill, appliance, appliance) if appliance else Unmapped(f"nothing to {skill}")
    if not moved:
        return Unmapped("no input has motion identifier 1, so nothing is moved")
    if skill in ("crack", "squeeze"):
        fruit = _first(moved, shapes, ("ingredient",))
        bowl = _first(passive, shapes, ("container",))
        if fruit is None or bowl is None:
            return Unmapped(f"a {skill} needs a moved ingredient and a container to {skill} it into")
        return StepTask(skill, fruit, bowl)
    if skill in LID_SKILLS:
        lid = next((node for node in moved if "lid" in node.label), moved[0])
        others = [node for node in unit.input_nodes if node is not lid]
        holder = _first(others, shapes, ("container",)) or _first(others, shapes, ("surface",))
        if holder is None:
            return Unmapped(f"no container to {skill} with {lid.label!r}")
        return StepTask(skill, lid, holder)
    if skill == "pick-and-place":
        return _map_place(unit, moved, passive, shapes)
    if skill in ("pour", "sprinkle"):
        return _map_pour(unit, skill, moved, passive, shapes)
    if skill in ("chop", "mash"):
        return _map_cut(skill, moved, passive, shapes)
    if skill == "spread":
        return _map_spread(moved, passive, shapes)
    return _map_tool(skill, moved, passive, shapes)


def _map_place(unit: FunctionalUnit, moved: list[ObjectNode], passive: list[ObjectNode],
               shapes: ShapeTable) -> StepTask | Unmapped:
    item = _first(moved, shapes, ("ingredient", "container", "surface", "utensil"))
    if item is None:
        return Unmapped("the moved inputs are pourable contents; a pick-and-place needs a rigid object")
    target: ObjectNode | str | None = _output_container(unit, item.label)
    if target is None or target == item.label:
        target = _first(passive, shapes, ("container", "surface")) or _first(passive, shapes, ("ingredient",))
    if target is None:
        return Unmapped(f"no container or surface to put {item.label!r} in or on")
    return StepTask("pick-and-place", item, target)


def _map_pour(unit: FunctionalUnit, skill: str, moved: list[ObjectNode], passive: list[ObjectNode],
              shapes: ShapeTable) -> StepTask | Unmapped:
    source = _first(moved, shapes, ("container", "surface"))
    loose = [node for node in moved if node is not source and shapes.lookup(node.label).role
             in ("pourable", "ingredient")]
    pourables = [node for node in loose if shapes.lookup(node.label).is_pourable]
    if source is None:
        source_label = next((container_of(node) for node in pourables + loose if container_of(node)), None)
        source = next((node for node in unit.input_nodes if node.label == source_label), None)
    if source is None and pourables:
        source = pourables[0]
    if source is None:
        return Unmapped(f"no container to {skill} from among the inputs")
    contents = tuple(node.label for node in loose) or contents_of(source)
    if not contents:
        return Unmapped(f"the {source.label!r} to {skill} from holds nothing the unit names")
    target: ObjectNode | str | None = next(
        (where for label in contents if (where := _output_container(unit, label))), None)
    if target is None or target == source.label:
        target = _first([node for node in passive if node is not source], shapes, ("container", "surface"))
    if target is None:
        return Unmapped(f"no target container to {skill} into")
    return StepTask(skill, source, target, contents)


def _map_heat(unit: FunctionalUnit, shapes: ShapeTable, skill: str = "heat") -> StepTask | Unmapped:
    """Heat (or blend) the container among the inputs (or the one an input is in) on the source among them (or itself)."""
    nodes = list(unit.input_nodes)
    sources = [node for node in nodes if node.label in {"heat": HEAT_SOURCES, "blend": BLENDERS}.get(skill, ())]
    containers = [node for node in nodes if node not in sources and shapes.lookup(node.label).role == "container"]
    holder = next((container_of(node) for node in nodes if container_of(node)), None)
    container = containers[0] if containers else next((node for node in nodes if node.label == holder), None)
    if container is None:
        return Unmapped(f"no container among the inputs to {skill}")
    if skill == "blend" and not sources:
        return Unmapped("no blender among the inputs")
    source = sources[0] if sources else container
    return StepTask(skill, source, container)


def _map_cut(skill: str, moved: list[ObjectNode], passive: list[ObjectNode],
             shapes: ShapeTable) -> StepTask | Unmapped:
    verb = "cut" if skill == "chop" else skill
    knife = _first(moved, shapes, ("utensil",))
    if knife is None:
        return Unmapped(f"no utensil among the moved inputs to {verb} with")
    item = _first(passive, shapes, ("ingredient",))
    if item is None:
        return Unmapped(f"no rigid ingredient among the inputs to {verb}")
    return StepTask(skill, knife, item)


def _map_spread(moved: list[ObjectNode], passive: list[ObjectNode], shapes: ShapeTable) -> StepTask | Unmapped:
    tool = _first(moved, shapes, ("utensil",))
    if tool is None:
        return Unmapped("no utensil among the moved inputs to spread with")
    surface = _first(passive, shapes, ("ingredient", "surface", "container"))
    if surface is None:
        return Unmapped("nothing among the inputs to spread on")
    return StepTask("spread", tool, surface)


def _map_tool(skill: str, moved: list[ObjectNode], passive: list[ObjectNode],
              shapes: ShapeTable) -> StepTask | Unmapped:
    tool = _first(moved, shapes, ("utensil",))
    if tool is None:
        return Unmapped(f"no utensil among the moved inputs to {skill} with")
    holder = _first(passive, shapes, ("container",))
    if holder is None:
        return Unmapped(f"no container to {skill} in")
    return StepTask(skill, tool, holder, contents_of(holder))
