"""PDDL: a goal and a kitchen as a planning problem, one operator per functional unit; plans read back.

The translation is that of the FOON-to-PDDL tool (foon_to_pddl, "FOON"
format, Paulius et al.): every object node is a constant of type
``object_node``, one predicate ``(is_available ?obj)`` says it is at hand, and
each functional unit becomes an action without parameters whose precondition
is that its inputs are available and whose effect is that its outputs are.
Nothing is deleted: in a FOON task tree what is made stays at hand. The
problem's initial state holds the kitchen, its goal the goal node. A plan of
such actions, in order, is a task tree; :func:`parse_pddl_plan` turns a
planner's plan back into the functional units it names.

Only the units that can take part in making the goal are written: those of
the goal's backward cone (which stops at what the kitchen holds) whose inputs
the kitchen can all make. No plan needs another, so the planner's search is the
same, over far fewer operators than the universal FOON holds.

References
----------
D. Paulius, A. Agostini, Y. Sun and D. Lee, "A Road-map to Robot Task
Execution with the Functional Object-Oriented Network", arXiv:2106.00158;
https://github.com/davidpaulius/foon_to_pddl.
"""

from __future__ import annotations

import os
import re
from collections.abc import Iterable, Iterator
from dataclasses import dataclass
from pathlib import Path

from foonql.errors import FoonFormatError, NoTaskTreeError, Span
from foonql.formats._common import read_text
from foonql.model import FunctionalUnit, ObjectNode

__all__ = [
    "PlanningTask",
    "pddl_for_goal",
    "generate_pddl_domain",
    "generate_pddl_problem",
    "pddl_paths",
    "write_pddl",
    "parse_pddl_plan",
    "read_pddl_plan",
    "DOMAIN_FILE",
    "PROBLEM_FILE",
]

DOMAIN_FILE = "domain.pddl"
PROBLEM_FILE = "problem.pddl"
_NAME = re.compile(r"[^a-z0-9]+")
_PLAN_STEP = re.compile(r"\(\s*([^\s()]+)\s*\)")


@dataclass(frozen=True, slots=True)
class PlanningTask:
    """A goal and a kitchen over the units that can make the goal, named for PDDL.

    ``nodes`` are the object nodes by constant name, ``actions`` the units by
    action name (in the network's order), ``init`` and ``goal`` constant names.
    """

    name: str
    nodes: dict[str, ObjectNode]
    actions: dict[str, FunctionalUnit]
    preconditions: dict[str, tuple[str, ...]]
    effects: dict[str, tuple[str, ...]]
    init: tuple[str, ...]
    goal: str


def _slug(text: str) -> str:
    return _NAME.sub("_", text.casefold()).strip("_") or "x"


def pddl_for_goal(index, goal: ObjectNode, kitchen: Iterable[ObjectNode], name: str = "foon") -> PlanningTask:
    """The planning task of making ``goal`` from ``kitchen`` with the units of a retrieval index.

    Parameters
    ----------
    index : RetrievalIndex
        The network indexed at a hierarchy level (:func:`foonql.algorithms.build_index`);
        objects are matched at its level.
    goal : ObjectNode
    kitchen : iterable of ObjectNode
        What the kitchen holds (:func:`foonql.algorithms.default_kitchen` for the
        network's input-only nodes).
    name : str
        The domain's and the problem's name.

    Raises
    ------
    NoTaskTreeError
        When no unit of the network makes ``goal`` and the kitchen does not hold it.

    Examples
    --------
    >>> from foonql.algorithms import build_index
    >>> from foonql.model import MotionNode, ObjectRef, State
    >>> whole, chopped = ObjectNode("tomato", (State("whole"),)), ObjectNode("tomato", (State("chopped"),))
    >>> chop = FunctionalUnit((ObjectRef(whole),), MotionNode("chop"), (ObjectRef(chopped),))
    >>> task = pddl_for_goal(build_index([chop]), chopped, [whole])
    >>> task.actions, task.preconditions, task.init, task.goal
    ({'u0_chop': FunctionalUnit('tomato (whole) -[chop]-> tomato (chopped)')}, {'u0_chop': ('o0_tomato',)}, ('o0_tomato',), 'o1_tomato')
    """
    kitchen_ids = index.object_ids(kitchen)
    goal_id = index.object_id(goal)
    if goal_id is None:
        if goal.key(index.level) not in {node.key(index.level) for node in kitchen}:
            raise NoTaskTreeError(f"no unit makes {goal}, and the kitchen does not hold it", (goal,), (goal,))
        goal_id = -1
        objects, units = set(), []
    else:
        objects, units = index.cone(goal_id, kitchen_ids)
        units = _usable(index, units, kitchen_ids)
        objects = {goal_id, *(item for unit in units for item in (*index.inputs[unit], *index.products[unit]))}
    constants = {item: f"o{item}_{_slug(index.nodes[item].label)}" for item in sorted(objects)}
    if goal_id == -1:
        constants[-1] = f"o_goal_{_slug(goal.label)}"
    actions, preconditions, effects = {}, {}, {}
    for unit_id in sorted(units):
        unit = index.units[unit_id]
        action = f"u{unit_id}_{_slug(unit.motion.motion_type)}"
        actions[action] = unit
        preconditions[action] = tuple(constants[item] for item in index.inputs[unit_id])
        effects[action] = tuple(constants[item] for item in index.products[unit_id] if item in constants)
    init = tuple(constants[item] for item in sorted(objects & kitchen_ids))
    if goal_id == -1:
        init = (constants[-1],)
    nodes = {constants[item]: (goal if item == -1 else index.nodes[item]) for item in constants}
    return PlanningTask(_slug(name), nodes, actions, preconditions, effects, init, constants[goal_id])


def _usable(index, units: list[int], kitchen_ids: frozenset[int]) -> list[int]:
    """Those ``units`` whose inputs can all be made from the kitchen by ``units`` (a forward fixpoint)."""
    available = set(kitchen_ids)
    waiting = {unit: set(index.inputs[unit]) - available for unit in units}
    fired: set[int] = set()
    changed = True
    while changed:
        changed = False
        for unit, missing in waiting.items():
            if unit not in fired and missing <= available:
                fired.add(unit)
                available.update(index.products[unit])
                changed = True
    return [unit for unit in units if unit in fired]


def _conjunction(facts: Iterable[str], indent: str) -> Iterator[str]:
    facts = list(facts)
    yield f"{indent}(and" if facts else f"{indent}(and)"
    for fact in facts:
        yield f"{indent}  (is_available {fact})"
    if facts:
        yield f"{indent})"


def generate_pddl_domain(task: PlanningTask) -> Iterator[str]:
    """Yield the lines of the PDDL domain of ``task``: its constants, one predicate, one action per unit."""
    yield f"; FOON units that can make {task.nodes[task.goal]}, one action each (written by foonql)"
    yield f"(define (domain {task.name})"
    yield "  (:requirements :strips :typing)"
    yield "  (:types object_node)"
    yield "  (:constants"
    for constant, node in task.nodes.items():
        yield f"    {constant} - object_node ; {node}"
    yield "  )"
    yield "  (:predicates (is_available ?obj - object_node))"
    for action, unit in task.actions.items():
        yield f"  (:action {action}"
        yield f"    ; {unit}"
        yield "    :parameters ()"
        yield "    :precondition"
        yield from _conjunction(task.preconditions[action], "      ")
        yield "    :effect"
        yield from _conjunction(task.effects[action], "      ")
        yield "  )"
    yield ")"


def generate_pddl_problem(task: PlanningTask) -> Iterator[str]:
    """Yield the lines of the PDDL problem of ``task``: the kitchen as the initial state, the goal node."""
    yield f"; make {task.nodes[task.goal]} from the kitchen (written by foonql)"
    yield f"(define (problem {task.name}_goal)"
    yield f"  (:domain {task.name})"
    yield "  (:init"
    for fact in task.init:
        yield f"    (is_available {fact})"
    yield "  )"
    yield f"  (:goal (is_available {task.goal}))"
    yield ")"


def pddl_paths(target: str | os.PathLike) -> tuple[Path, Path]:
    """Where :func:`write_pddl` writes: ``NAME_domain.pddl`` and ``NAME_problem.pddl`` for a ``NAME.pddl``
    target (as foon_to_pddl names them), ``domain.pddl`` and ``problem.pddl`` inside a folder otherwise."""
    target = Path(target)
    if target.suffix.lower() == ".pddl":
        return target.with_name(f"{target.stem}_{DOMAIN_FILE}"), target.with_name(f"{target.stem}_{PROBLEM_FILE}")
    return target / DOMAIN_FILE, target / PROBLEM_FILE


def write_pddl(task: PlanningTask, target: str | os.PathLike) -> tuple[Path, Path]:
    """Write the domain and the problem of ``task`` (see :func:`pddl_paths`); return their paths."""
    paths = pddl_paths(target)
    paths[0].parent.mkdir(parents=True, exist_ok=True)
    for path, lines in zip(paths, (generate_pddl_domain(task), generate_pddl_problem(task))):
        with open(path, "w", encoding="utf-8", newline="\n") as file:
            file.writelines(line + "\n" for line in lines)
    return paths


def parse_pddl_plan(text: str, task: PlanningTask, source: str = "<plan>") -> list[FunctionalUnit]:
    """The functional units a plan names, in order: one ``(action)`` per line, ``;`` comments ignored.

    Raises
    ------
    FoonFormatError
        At an action the task does not have, as ``source:line:col``.

    >>> from foonql.model import MotionNode, ObjectRef, State
    >>> egg = ObjectNode("egg", (State("whole"),))
    >>> crack = FunctionalUnit((ObjectRef(egg),), MotionNode("crack"), ())
    >>> task = PlanningTask("foon", {"o0_egg": egg}, {"u0_crack": crack}, {}, {}, (), "o0_egg")
    >>> parse_pddl_plan("(u0_crack)\\n; cost = 1 (unit cost)\\n", task)
    [FunctionalUnit('egg (whole) -[crack]-> ')]
    """
    units = []
    offset = 0
    for line in text.splitlines(keepends=True):
        body = line.split(";", 1)[0]
        for match in _PLAN_STEP.finditer(body):
            action = match.group(1).casefold()
            if action not in task.actions:
                span = Span.at(text, offset + match.start(1), offset + match.end(1), source)
                raise FoonFormatError(f"expected an action of the domain {task.name}, found {action!r}", span, text)
            units.append(task.actions[action])
        offset += len(line)
    return units


def read_pddl_plan(path: str | os.PathLike, task: PlanningTask) -> list[FunctionalUnit]:
    """Read the plan file at ``path`` (as planners write them) into the units of ``task``."""
    return parse_pddl_plan(read_text(path), task, Path(path).name)
