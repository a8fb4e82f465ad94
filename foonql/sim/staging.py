"""Staging a task sequence: which bodies the kitchen needs, where they start, which step uses which.

Object nodes become bodies by following each body through the units: an
output node whose label is also an input's label continues that input's body
(``tomato (whole)`` -> ``tomato (chopped)``); an input node not seen before is
a new body (so the second plain slice of a sandwich is a second ``bread``);
an output with a new label (``sandwich``) names the body of the step's
target. A pour from a spoon after a scoop pours what the scoop took. Pourable contents start as spheres in the container a state names
(``in [pitcher]``, ``contains {water}``) or in their default container from
the shape table; other items named ``in``/``on`` a container start there.
Top-level bodies are laid out on the table by :func:`layout`.
"""

from __future__ import annotations

import math
from collections.abc import Sequence
from dataclasses import dataclass, field

from foonql.model import FunctionalUnit, ObjectNode
from foonql.sim.mapping import StepTask, Unmapped, container_of, map_unit
from foonql.sim.processes import PROCESS_SKILLS
from foonql.sim.shapes import ShapeTable

__all__ = ["Placement", "SceneTask", "StagedStep", "Staging", "stage", "layout", "LAYOUT_GAP"]

_SIDE_REACH = 0.52
LAYOUT_GAP = 0.03
_BEST_ARC = 0.47
"""Metres the layout keeps between the footprints of two bodies when the counter has room."""


@dataclass(frozen=True, slots=True)
class Placement:
    """A body to create: its scene ``name``, FOON ``label``, and the body it starts in or on.

    ``by_step`` placements are created by a step (an egg's contents when it
    is cracked), not when the kitchen is built.
    """

    name: str
    label: str
    holder: str | None = None
    by_step: bool = False


@dataclass(frozen=True, slots=True)
class SceneTask:
    """A step in scene names: ``skill`` moves body ``moved`` with respect to body ``target``.

    ``contents`` name the bodies (sphere groups or loose items) a pour or
    sprinkle transfers, a scoop takes from, or a stir or mix stirs;
    ``outputs`` pairs each output label of the unit with its state labels
    (what a cut or heating is checked against).
    """

    skill: str
    moved: str
    target: str
    contents: tuple[str, ...] = ()
    outputs: tuple[tuple[str, tuple[str, ...]], ...] = ()

    def states_of(self, label: str) -> tuple[str, ...]:
        """The state labels the unit's outputs give ``label`` (none when it is not an output)."""
        return next((states for output, states in self.outputs if output == label), ())


@dataclass(frozen=True, slots=True)
class StagedStep:
    """A unit with its canonical motion type and its task, or why it cannot run."""

    unit: FunctionalUnit
    skill: str | None
    task: SceneTask | Unmapped
    objects: tuple[str, ...] = ()


@dataclass
class Staging:
    """The bodies to create (in creation order) and the staged steps."""

    placements: list[Placement] = field(default_factory=list)
    steps: list[StagedStep] = field(default_factory=list)

    def label_of(self, name: str) -> str:
        return next(p.label for p in self.placements if p.name == name)


class _Stager:
    def __init__(self, shapes: ShapeTable):
        self.shapes = shapes
        self.result = Staging()
        self.body_of: dict[tuple, str] = {}
        self.latest: dict[str, str] = {}
        self.inside: dict[str, str] = {}
        self.scooped: dict[str, tuple[str, ...]] = {}

    def _new(self, label: str, holder: str | None, by_step: bool = False) -> str:
        taken = {p.name for p in self.result.placements}
        name, count = label, 1
        while name in taken:
            count += 1
            name = f"{label}#{count}"
        self.result.placements.append(Placement(name, label, holder, by_step))
        self.latest[label] = name
        if holder is not None:
            self.inside[name] = holder
        return name

    def body(self, label: str) -> str:
        """The most recent body of ``label``, created on the table if there is none."""
        return self.latest.get(label) or self._new(label, None)

    def _holder(self, label: str | None) -> str | None:
        if label is None or self.shapes.find(label) is None or not self.shapes.lookup(label).is_container:
            return None
        return self.body(label)

    def resolve(self, node: ObjectNode, unit: FunctionalUnit) -> str:
        """The body standing for input ``node`` of ``unit``, creating it if it is new."""
        key = node.key(3)
        if key in self.body_of:
            return self.body_of[key]
        spec = self.shapes.lookup(node.label)
        holder_label = container_of(node)
        if holder_label is None and spec.is_pourable:
            holder_label = next((other.label for other in unit.input_nodes if node.label in other.ingredients),
                                spec.container)
        holder = self._holder(holder_label)
        if holder is None and spec.is_pourable:
            holder = self._holder(spec.container)
        name = self._new(node.label, holder)
        self.body_of[key] = name
        return name

    def _fill(self, node: ObjectNode, name: str) -> None:
        """Create the pourable ingredients that container ``node`` (body ``name``) contains."""
        if not self.shapes.lookup(node.label).is_container:
            return
        present = {self.result.label_of(item) for item in self.contents_in(name)}
        for item in sorted(node.ingredients - present):
            if self.shapes.find(item) is not None and self.shapes.lookup(item).is_pourable:
                self._new(item, name)

    def contents_in(self, holder: str) -> tuple[str, ...]:
        return tuple(name for name, where in self.inside.items() if where == holder)

    def stage(self, unit: FunctionalUnit, skill: str | None, reason: str | None) -> None:
        names = {node.key(3): self.resolve(node, unit) for node in unit.input_nodes}
        for node in unit.input_nodes:
            self._fill(node, names[node.key(3)])
        task: SceneTask | Unmapped = Unmapped(reason or "no motion model")
        if skill is not None:
            mapped = map_unit(unit, skill, self.shapes)
            task = self._in_names(mapped, names, unit) if isinstance(mapped, StepTask) else mapped
        self.result.steps.append(StagedStep(unit, skill, task, tuple(dict.fromkeys(names.values()))))
        self._carry_over(unit, names, task)

    def _name(self, target: ObjectNode | str, names: dict[tuple, str]) -> str:
        if isinstance(target, ObjectNode):
            return names[target.key(3)]
        return next((name for key, name in names.items() if key[0] == target), None) or self.body(target)

    def _in_names(self, task: StepTask, names: dict[tuple, str], unit: FunctionalUnit) -> SceneTask | Unmapped:
        moved, target = self._name(task.moved, names), self._name(task.target, names)
        if self.shapes.lookup(self.result.label_of(moved)).is_pourable:
            if moved not in self.inside:
                return Unmapped(f"{moved!r} is pourable and in no container the arm could move")
            moved = self.inside[moved]
        if moved == target and task.skill not in PROCESS_SKILLS:
            return Unmapped(f"{task.moved.label!r} would be moved with respect to itself")
        source = target if task.skill in ("scoop", "stir", "mix", "heat", "blend", "brew") else moved
        contents = self.contents_in(source) if task.skill not in ("pick-and-place", "chop", "mash", "spread", "switch on",
                                                                  "switch off") else ()
        if task.skill in ("pour", "sprinkle", "spread") and not contents:
            contents = self.scooped.pop(source, ())  # what a spoon took in a scoop
        if task.skill in ("pour", "sprinkle", "scoop", "spread") and not contents:
            return Unmapped(f"nothing in the scene's {source!r} to {task.skill}")
        outputs = tuple((node.label, tuple(state.label for state in node.states)) for node in unit.output_nodes)
        if task.skill in ("crack", "squeeze"):  # what comes out of the egg or fruit: the pourable outputs, made by the step
            known = {p.label for p in self.result.placements}
            contents = tuple(self._new(node.label, target, by_step=True) for node in unit.output_nodes
                             if node.label not in known and self.shapes.find(node.label) is not None
                             and self.shapes.lookup(node.label).is_pourable)
            if not contents:
                return Unmapped(f"no pourable output to {task.skill} {task.moved.label!r} into")
        return SceneTask(task.skill, moved, target, contents, outputs)

    def _carry_over(self, unit: FunctionalUnit, names: dict[tuple, str], task: SceneTask | Unmapped) -> None:
        if isinstance(task, SceneTask) and task.skill == "pick-and-place":
            self.inside[task.moved] = task.target
        elif isinstance(task, SceneTask) and task.skill in ("pour", "sprinkle"):
            for item in task.contents:
                self.inside[item] = task.target
        elif isinstance(task, SceneTask) and task.skill == "scoop":
            self.scooped[task.moved] = task.contents
        output_keys = {node.key(3) for node in unit.output_nodes}
        by_label = {}
        for node in unit.input_nodes:
            by_label.setdefault(node.label, names[node.key(3)])
            if node.key(3) not in output_keys and any(o.label == node.label for o in unit.output_nodes):
                self.body_of.pop(node.key(3), None)
        fallback = task.target if isinstance(task, SceneTask) else next(iter(names.values()), None)
        for node in unit.output_nodes:
            name = by_label.get(node.label, fallback)
            if node.key(3) not in self.body_of and name is not None:
                self.body_of[node.key(3)] = name


def stage(units: Sequence[FunctionalUnit], skills: Sequence[str | None], reasons: Sequence[str | None],
          shapes: ShapeTable) -> Staging:
    """Stage ``units``; ``skills[i]`` is the canonical motion type of unit i, or None with ``reasons[i]``."""
    stager = _Stager(shapes)
    for unit, skill, reason in zip(units, skills, reasons):
        stager.stage(unit, skill, reason)
    return stager.result


def layout(radii: Sequence[float], partners: Sequence[int | None] = (),
           counter: tuple[float, float, float, float] = (-math.inf, math.inf, -math.inf, math.inf),
           tight: Sequence[float] | None = None, arcs_only: bool = False) -> list[tuple[float, float]] | None:
    """Table positions (x, y) for bodies of footprint ``radii``, in front of the arm, none overlapping.

    Candidates lie on arcs 0.36-0.64 m from the arm's base, between -60 and
    60 degrees and at least 0.25 m in front of it; each body takes the first
    candidate at least :data:`LAYOUT_GAP` clear of the bodies already placed,
    trying the nearest arcs and the middle first. When none of those is clear
    (a crowded counter), the wider workspace is tried, with each body's
    ``tight`` radius (a round body's own circle, where ``radii`` may be its
    bounding box's, which leaves the hand room beside it): arcs every 3 cm from
    0.28 to 0.7 m, every 2.5 degrees between -100 and 100, inside the ``counter`` (x from, x to, y from, y to,
    metres; the arm reaches all of it from above), and only when that is full
    too the most clear of those; there a body goes where the arm works best
    (nearest the 0.47 m arc, then within 60 degrees), unless it has a partner. ``partners[i]`` names a body placed
    earlier that body i is poured into or from: body i then goes beside it on
    the same arc, where the arm holds the poured container from the side
    facing it and tilts it with its wrist (arcs beyond 0.52 m, where a hand
    held level reaches badly, count against a candidate). With ``arcs_only``
    a layout that does not fit on the arcs is None.
    """
    rings = (0.46, 0.52, 0.4, 0.58, 0.36, 0.64)
    grid = _arcs(rings, 60, 0.25)
    wide = _arcs(tuple(0.28 + 0.03 * k for k in range(15)), 100, -math.inf, 2.5)
    tight = radii if tight is None else tight
    placed: list[tuple[float, float, float, float]] = []
    for index, (radius, close) in enumerate(zip(radii, tight)):
        partner = partners[index] if index < len(partners) else None
        if partner is None:
            def preference(c: tuple[float, float]) -> tuple:
                return (abs(math.atan2(c[1], c[0])), min(range(len(rings)),
                                                           key=lambda k: abs(rings[k] - math.hypot(*c))))
        else:
            px, py, pr, _ = placed[partner]
            arc, angle = math.hypot(px, py), math.atan2(py, px)
            step = (pr + radius + 0.06) / arc
            aims = [(arc * math.cos(angle + side * step), arc * math.sin(angle + side * step)) for side in (1, -1)]

            def preference(c: tuple[float, float]) -> tuple:
                return (min(math.dist(c, aim) for aim in aims) + max(0.0, math.hypot(*c) - _SIDE_REACH),)

        def clearance(xy: tuple[float, float], crowded: bool = False) -> float:
            return min((math.dist(xy, (px, py)) - (close + pc if crowded else radius + pr)
                        for px, py, pr, pc in placed), default=1.0)

        candidates = sorted(grid, key=preference)
        spot = next((xy for xy in candidates if clearance(xy) >= LAYOUT_GAP), None)
        if spot is None and arcs_only:
            return None
        if spot is None:
            candidates = sorted((xy for xy in wide if counter[0] + close <= xy[0] <= counter[1] - close
                                 and counter[2] + close <= xy[1] <= counter[3] - close),
                                key=preference if partner is not None else _comfort)
            spot = next((xy for xy in candidates if clearance(xy, True) >= LAYOUT_GAP), None) or \
                max(candidates, key=lambda xy: clearance(xy, True))
        x, y = spot
        placed.append((x, y, radius, close))
    return [(x, y) for x, y, _, _ in placed]


def _comfort(xy: tuple[float, float]) -> float:
    """How badly the arm works at ``xy`` (m; lower is better): off its best arc, then beyond 60 degrees to a side."""
    return abs(math.hypot(*xy) - _BEST_ARC) + 0.1 * max(0.0, abs(math.degrees(math.atan2(xy[1], xy[0]))) - 60.0) / 30.0


def _arcs(rings: Sequence[float], degrees: float, nearest_x: float, every: float = 5.0) -> list[tuple[float, float]]:
    """Points every ``every`` degrees on arcs of ``rings`` (m) about the arm's base, within +-``degrees``, x >= ``nearest_x``."""
    angles = [-degrees + every * k for k in range(round(2 * degrees / every) + 1)]
    return [(x, y) for x, y in ((r * math.cos(math.radians(a)), r * math.sin(math.radians(a)))
                                for r in rings for a in angles) if x >= nearest_x]
