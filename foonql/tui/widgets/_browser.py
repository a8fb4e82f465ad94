"""The Browse tab: the knowledge base's objects, states, motions and units, a search box and a detail tree."""

from __future__ import annotations

from rich.text import Text
from textual.app import ComposeResult
from textual.binding import Binding
from textual.containers import Horizontal, Vertical
from textual.widgets import Input, Label, Tree
from textual.widgets.tree import TreeNode

from foonql import FunctionalUnit, ObjectNode, ObjectRef
from foonql.wording import counted
from foonql.tui._catalog import CATEGORIES, Catalog, unit_title

__all__ = ["Browser"]

MAX_SHOWN = 300
"""How many items of one category the list shows; the search narrows the rest."""


class Browser(Horizontal):
    """A searchable list of the catalog's items (left) and the selected item's detail (right).

    The detail of an object lists the units that make it and those that use
    it; the detail of a unit its inputs, motion, outputs and sources. Choosing
    an object or a unit inside a detail shows its own detail.
    """

    BINDINGS = [Binding("ctrl+f", "search", "Search")]

    def __init__(self, *, id: str | None = None) -> None:
        super().__init__(id=id)
        self.catalog: Catalog | None = None

    def action_search(self) -> None:
        """Go to the search box, its text selected."""
        search = self.query_one("#browse-search", Input)
        search.focus()
        search.select_all()

    def compose(self) -> ComposeResult:
        with Vertical(id="browse-list-pane"):
            yield Input(placeholder="search objects, states, motions, units", id="browse-search")
            yield Tree("knowledge base", id="browse-list")
        with Vertical(id="browse-detail-pane"):
            yield Label("Detail", classes="pane-title")
            yield Tree("choose an item on the left", id="browse-detail")

    def show_catalog(self, catalog: Catalog) -> None:
        """List ``catalog``'s items, filtered by the search box as it is."""
        self.catalog = catalog
        self._fill(self.query_one("#browse-search", Input).value)

    def on_input_changed(self, event: Input.Changed) -> None:
        if event.input.id == "browse-search" and self.catalog is not None:
            self._fill(event.value)

    def _fill(self, text: str) -> None:
        tree = self.query_one("#browse-list", Tree)
        tree.clear()
        found = self.catalog.search(text)
        tree.root.set_label(f"knowledge base ({counted(len(self.catalog.units), 'unit')})")
        for category in CATEGORIES:
            items = found[category]
            branch = tree.root.add(f"{category} ({len(items)})", expand=bool(text) or category == "objects")
            for item in items[:MAX_SHOWN]:
                branch.add_leaf(Text(unit_title(item) if category == "units" else str(item)), data=item)
            if len(items) > MAX_SHOWN:
                branch.add_leaf(Text(f"... {len(items) - MAX_SHOWN} more: narrow the search", style="dim"))
        tree.root.expand()

    def on_tree_node_selected(self, event: Tree.NodeSelected) -> None:
        item = event.node.data
        if item is None or self.catalog is None:
            return
        event.stop()
        self.show_detail(item)

    def show_detail(self, item: ObjectNode | FunctionalUnit | str) -> None:
        """Show the detail of an object node, a unit, a state or a motion (given as text)."""
        detail = self.query_one("#browse-detail", Tree)
        detail.clear()
        catalog = self.catalog
        root = detail.root
        if isinstance(item, FunctionalUnit):
            root.set_label(Text.assemble(("unit ", "bold"), unit_title(item)))
            _add_unit(root, item, catalog)
        elif isinstance(item, ObjectNode):
            root.set_label(Text.assemble(("object ", "bold"), str(item)))
            _add_units(root, "made by", catalog.makers(item), catalog)
            _add_units(root, "used by", catalog.users(item), catalog)
        elif item in catalog.motions:
            root.set_label(Text.assemble(("motion ", "bold"), item))
            _add_units(root, "units", catalog.units_with_motion(item), catalog)
        else:
            root.set_label(Text.assemble(("state ", "bold"), item))
            objects = catalog.objects_in_state(item)
            branch = root.add(f"objects in this state ({len(objects)})", expand=True)
            for node in objects:
                branch.add_leaf(Text(str(node)), data=node)
        root.expand()


def _add_units(parent: TreeNode, title: str, units: list[FunctionalUnit], catalog: Catalog) -> None:
    branch = parent.add(f"{title} ({len(units)})", expand=True)
    for unit in units:
        _add_unit(branch.add(Text(unit_title(unit)), data=unit), unit, catalog)


def _add_unit(node: TreeNode, unit: FunctionalUnit, catalog: Catalog) -> None:
    """The inputs, motion, outputs and sources of ``unit`` under ``node``."""
    inputs = node.add(f"inputs ({len(unit.inputs)})", expand=True)
    for ref in unit.inputs:
        inputs.add_leaf(_ref_label(ref), data=ref.node)
    motion = unit.motion
    times = " - ".join(time for time in (motion.start, motion.end) if time)
    node.add_leaf(Text.assemble(("motion ", "bold"), motion.motion_type, (f"  {times}" if times else "", "dim")),
                  data=motion.motion_type)
    outputs = node.add(f"outputs ({len(unit.outputs)})", expand=True)
    for ref in unit.outputs:
        outputs.add_leaf(_ref_label(ref), data=ref.node)
    sources = node.add("sources", expand=True)
    for source in sorted(unit.sources):
        sources.add_leaf(Text(source))
    for video in catalog.unit_videos(unit):
        sources.add_leaf(Text(video, style="italic"))


def _ref_label(ref: ObjectRef) -> Text:
    text = Text(str(ref.node))
    if ref.moving is not None:
        text.append("  moved" if ref.moving else "  passive", style="dim")
    if ref.goal:
        text.append("  goal", style="bold green")
    return text
