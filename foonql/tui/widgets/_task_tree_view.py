"""A retrieved task tree: as a tree from the goal down to the kitchen, beside its numbered steps."""

from __future__ import annotations

from collections.abc import Sequence

from rich.text import Text
from textual.app import ComposeResult
from textual.containers import Horizontal, Vertical
from textual.widgets import Label, OptionList, Tree
from textual.widgets.tree import TreeNode

from foonql import DerivedUnit, FunctionalUnit, ItemSubstitution, ObjectNode, TaskTree, render_object, step_command

__all__ = ["TaskTreeView", "step_producers"]


def step_producers(tree: TaskTree) -> list[dict[int, int]]:
    """For each step (0-based), which earlier step made each of its inputs: ``{input position: step}``.

    An input without an entry comes from the kitchen. The latest earlier step
    that outputs an object (and does not also take it in) is its maker.
    """
    level = tree.level
    made: dict[tuple, int] = {}
    producers = []
    for number, unit in enumerate(tree.units):
        producers.append({position: made[node.key(level)] for position, node in enumerate(unit.input_nodes)
                          if node.key(level) in made})
        made.update((node.key(level), number) for node in unit.products(level))
    return producers


class TaskTreeView(Horizontal):
    """The task tree of a MAKE (goal at the root, each unit under what it makes) and the step list.

    Highlighting a step in the list moves the tree's cursor to that step. A
    tree found by generalisation (``WITH GENERALISATION``) shows, on each
    step, which category each of its objects stood for, and under the root
    the goal asked when the goal made differs.
    """

    def __init__(self, *, id: str | None = None, classes: str | None = None) -> None:
        super().__init__(id=id, classes=classes)
        self._step_nodes: dict[int, TreeNode] = {}
        self._substitutes: dict[tuple, ItemSubstitution] = {}
        self._categories: Sequence[Sequence[object]] = ()

    def compose(self) -> ComposeResult:
        with Vertical(classes="task-tree-pane"):
            yield Label("Task tree", classes="pane-title")
            yield Tree("goal", id="task-tree")
        with Vertical(classes="task-steps-pane"):
            yield Label("Steps", classes="pane-title")
            yield OptionList(id="task-steps")

    def show(self, tree: TaskTree | None, goal: str = "", missing: Sequence[object] = (),
             additions: Sequence[object] = (), substitutions: Sequence[ItemSubstitution] = (),
             derivations: Sequence[DerivedUnit] = (), generalisation: object | None = None) -> None:
        """Show ``tree``; without one, what is missing and what additions would make ``goal``.

        ``substitutions`` (``ALLOW SUBSTITUTES``) are shown as a branch of
        their own and on the kitchen items they stand for; the steps that are
        ``derivations`` (``WITH EXPANSION``) say what they were derived by;
        ``generalisation`` is the result's ``GeneralisedTree`` when the tree
        was found over the compressed network (``WITH GENERALISATION``).
        """
        widget = self.query_one("#task-tree", Tree)
        steps = self.query_one("#task-steps", OptionList)
        widget.clear()
        steps.clear_options()
        self._step_nodes = {}
        self._substitutes = {item.needed.key(tree.level): item for item in substitutions} if tree else {}
        self._categories = () if generalisation is None else generalisation.step_categories
        if tree is None:
            widget.root.set_label(Text(f"no task tree for {goal}", style="bold red"))
            for title, items in (("missing", missing), ("additions that would make it", additions)):
                if items:
                    branch = widget.root.add(title, expand=True)
                    for item in items:
                        branch.add_leaf(Text(render_object(item)))  # FoonQL: pastes into a KITCHEN
            widget.root.expand()
            steps.add_option("(nothing to do)")
            return
        widget.root.set_label(Text.assemble(("goal ", "bold"), str(tree.goal)))
        if generalisation is not None:
            asked = "" if generalisation.same_goal else f", for {generalisation.asked}"
            widget.root.add_leaf(Text(f"found by generalisation{asked}", style="italic"))
        if substitutions:
            branch = widget.root.add(Text(f"substitutions ({len(substitutions)})", style="bold yellow"), expand=True)
            for item in substitutions:
                branch.add_leaf(_substitution_label(item))
        if tree.units:
            self._add_step(widget.root, tree, step_producers(tree), len(tree.units) - 1)
        else:
            widget.root.add_leaf("already in the kitchen")
        widget.root.expand()
        derived = {id(item.unit): item for item in derivations}
        steps.add_options([_step_label(number, unit, tree.level, derived.get(id(unit)))
                           .append(self._stood_for(number - 1, "[]"), style="italic")
                           for number, unit in enumerate(tree.units, 1)])
        steps.highlighted = None

    def _add_step(self, parent: TreeNode, tree: TaskTree, producers: list[dict[int, int]], index: int) -> None:
        unit = tree.units[index]
        if index in self._step_nodes:
            parent.add_leaf(Text(f"step {index + 1}: {unit.motion.motion_type} (shown above)", style="dim"))
            return
        node = parent.add(Text.assemble((f"step {index + 1}: ", "bold"), (unit.motion.motion_type, "italic"),
                                        (self._stood_for(index, "()"), "dim")), expand=True)
        self._step_nodes[index] = node
        for position, item in enumerate(unit.input_nodes):
            maker = producers[index].get(position)
            substitute = self._substitutes.get(item.key(tree.level))
            if maker is None and substitute is not None:
                node.add_leaf(_object_label(item, f"kitchen: {substitute.used} stands for it, "
                                                  f"{substitute.measure} {substitute.score:.2f}", "yellow"))
            elif maker is None:
                node.add_leaf(_object_label(item, "kitchen"))
            else:
                self._add_step(node.add(_object_label(item, None), expand=True), tree, producers, maker)

    def _stood_for(self, index: int, brackets: str) -> str:
        """Which category each object of step ``index`` stood for, in ``brackets`` (``"[]"``); ``""`` if none."""
        found = self._categories[index] if index < len(self._categories) else ()
        return f"  {brackets[0]}{', '.join(map(str, found))}{brackets[1]}" if found else ""

    def on_option_list_option_highlighted(self, event: OptionList.OptionHighlighted) -> None:
        node = self._step_nodes.get(event.option_index)
        if node is not None:
            self.query_one("#task-tree", Tree).move_cursor(node)


def _object_label(node: ObjectNode, where: str | None, style: str = "dim") -> Text:
    text = Text(str(node))
    if where:
        text.append(f"  ({where})", style=style)
    return text


def _substitution_label(item: ItemSubstitution) -> Text:
    return Text.assemble((render_object(item.used), "bold"), " for ", render_object(item.needed),
                         (f"  ({item.measure} {item.score:.2f})", "yellow"))


def _step_label(number: int, unit: FunctionalUnit, level: int, derived: DerivedUnit | None) -> Text:
    text = Text(f"{number}. {step_command(unit, level)}")
    if derived is not None:
        text.append(f"  [derived: {derived.substitution}]", style="yellow")
    return text
