"""Text and JSON pieces of FoonQL results: objects, units, step-by-step commands, tables.

JSON follows one shape for objects everywhere:
``{"label": "tomato", "states": ["chopped", "in [bowl]"], "ingredients": []}``,
a state with a related object written as in the FOON text format, the
ingredients of all its states in one sorted list. A unit is
``{"motion", "inputs", "outputs"}``.

A task step reads as a command (:func:`step_command`)::

    3. chop tomato (whole) on cutting board with knife -> tomato (chopped)

The objects acted on (ingredients, by :func:`foonql.analysis.object_kind`)
come with their states; a utensil moved by the hand (motion identifier 1) is
what the step works ``with``, or what it takes them ``from`` when it holds
them; a passive utensil is where the step happens, by the states that relate
an object to it: ``from`` when an object related to it before is related to
something else after, else the state's own word (``on cutting board``);
related only after, ``into``/``onto``; never, ``with``. After the arrow
come the outputs the step makes (outputs equal to an input are left out).
"""

from __future__ import annotations

import math
from collections.abc import Iterable, Sequence

from foonql.analysis import object_kind
from foonql.model import FunctionalUnit, ObjectNode, State
from foonql.query.tokens import quote_item, quote_string

__all__ = ["object_json", "render_object", "render_objects", "unit_json", "step_command", "number_text", "table_lines"]


def _state_text(state: State) -> str:
    return f"{state.label} [{state.related}]" if state.related else state.label


def object_json(node: ObjectNode) -> dict:
    """The JSON object of an object node.

    >>> object_json(ObjectNode("tomato", (State("chopped"), State("in", related="bowl"))))
    {'label': 'tomato', 'states': ['chopped', 'in [bowl]'], 'ingredients': []}
    """
    return {"label": node.label, "states": [_state_text(state) for state in node.states],
            "ingredients": sorted(node.ingredients)}


def render_object(node: ObjectNode, bare: bool = True) -> str:
    """An object node in FoonQL notation, which parses back to the same node (a message pastes back).

    The label is quoted; states, ingredients and related objects are bare
    where FoonQL reads them back as written, quoted otherwise; without
    ``bare``, all quoted (FoonQL gives a state ingredients or a related
    object; no FOON-111 state has both).

    >>> print(render_object(ObjectNode("salt", (State("granulated"), State("in", related="salt shaker")))))
    "salt" (granulated, in [salt shaker])
    >>> print(render_object(ObjectNode("bowl", (State("contains", frozenset({"black pepper", "oil"})),))))
    "bowl" (contains {black pepper, oil})
    """
    quote = quote_item if bare else quote_string
    states = []
    for state in node.states:
        text = quote(state.label)
        if state.ingredients:
            text += " {" + ", ".join(quote(item) for item in sorted(state.ingredients)) + "}"
        elif state.related:
            text += f" [{quote(state.related)}]"
        states.append(text)
    return quote_string(node.label) + (f" ({', '.join(states)})" if states else "")


def render_objects(nodes: Iterable[ObjectNode]) -> str:
    """Object nodes in FoonQL notation, separated by ``, `` (a kitchen set's inside)."""
    return ", ".join(render_object(node) for node in nodes)


def unit_json(unit: FunctionalUnit, sources: bool = False) -> dict:
    """The JSON object of a functional unit; with ``sources``, also the files it came from."""
    data = {"motion": unit.motion.motion_type,
            "inputs": [object_json(node) for node in unit.input_nodes],
            "outputs": [object_json(node) for node in unit.output_nodes]}
    if sources:
        data["sources"] = sorted(unit.sources)
    return data


_TOWARDS = {"in": "into", "on": "onto"}


def _relation(label: str, nodes: Iterable[ObjectNode]) -> str | None:
    """The label of the first state (of ``nodes``) whose related object is ``label``."""
    return next((state.label for node in nodes for state in node.states if state.related == label), None)


def _moved_away(label: str, unit: FunctionalUnit) -> bool:
    """Whether an object related to ``label`` before the unit is related only to something else after."""
    held = {node.label for node in unit.input_nodes if any(s.related == label for s in node.states)}
    return any(node.label in held and any(s.related for s in node.states)
               and not any(s.related == label for s in node.states) for node in unit.output_nodes)


def _place(label: str, unit: FunctionalUnit) -> str:
    """Where a passive utensil comes in: ``on X`` (objects stay), ``from X``, ``into X`` or ``with X``."""
    before = _relation(label, unit.input_nodes)
    after = _relation(label, unit.output_nodes)
    if before is not None and _moved_away(label, unit):
        return f"from {label}"
    if before is not None:
        return f"{before} {label}"
    if after is not None:
        return f"{_TOWARDS.get(after, after)} {label}"
    return f"with {label}"


def step_command(unit: FunctionalUnit, level: int = 3) -> str:
    """A functional unit as a command: motion, objects, where, with what, and what it makes.

    >>> from foonql.model import MotionNode, ObjectRef
    >>> board = ObjectRef(ObjectNode("cutting board", (State("empty"),)), moving=False)
    >>> whole = ObjectRef(ObjectNode("tomato", (State("whole"), State("on", related="cutting board"))), False)
    >>> knife = ObjectRef(ObjectNode("knife", (State("clean"),)), moving=True)
    >>> chopped = ObjectRef(ObjectNode("tomato", (State("chopped"), State("on", related="cutting board"))))
    >>> step_command(FunctionalUnit((board, whole, knife), MotionNode("chop"), (chopped, board, knife)))
    'chop tomato (whole, on [cutting board]) on cutting board with knife -> tomato (chopped, on [cutting board])'
    """
    refs = list(unit.inputs)
    objects = [ref for ref in refs if object_kind(ref.node.label) == "ingredient"]
    if not objects and refs:
        objects = [next((ref for ref in refs if ref.moving), refs[0])]
    utensils = [ref for ref in refs if ref not in objects]
    holders = {state.related for ref in objects for state in ref.node.states if state.related}
    words = [unit.motion.motion_type, ", ".join(str(ref.node) for ref in objects)]
    words.extend(f"from {ref.node.label}" for ref in utensils if ref.moving and ref.node.label in holders)
    places = [_place(ref.node.label, unit) for ref in utensils if not ref.moving]
    words.extend(place for place in places if not place.startswith("with "))
    tools = [ref.node.label for ref in utensils if ref.moving and ref.node.label not in holders]
    tools.extend(place.removeprefix("with ") for place in places if place.startswith("with "))
    if tools:
        words.append("with " + ", ".join(dict.fromkeys(tools)))
    made = unit.products(level) or unit.output_nodes
    return " ".join(word for word in words if word) + " -> " + ", ".join(str(node) for node in made)


def number_text(value: float) -> str:
    """A number for text output: whole numbers without a decimal point, others to 6 digits.

    >>> number_text(3.0), number_text(0.1234567), number_text(float("inf"))
    ('3', '0.123457', 'inf')
    """
    if math.isfinite(value) and float(value).is_integer():
        return str(int(value))
    return f"{value:.6g}"


def table_lines(header: Sequence[str], rows: Iterable[Sequence[object]]) -> list[str]:
    """Rows as aligned text columns under ``header``; numbers right-aligned.

    >>> print("\\n".join(table_lines(("label", "count"), [("pour", 12), ("stir", 3)])))
    label  count
    pour      12
    stir       3
    """
    rows = [[number_text(cell) if isinstance(cell, float) else str(cell) for cell in row] for row in rows]
    numeric = [all(_is_number(row[column]) for row in rows) if rows else False for column in range(len(header))]
    widths = [max(len(str(cell)) for cell in column) for column in zip(header, *rows)]
    lines = []
    for row in (list(header), *rows):
        cells = [cell.rjust(width) if right else cell.ljust(width)
                 for cell, width, right in zip(row, widths, numeric)]
        lines.append("  ".join(cells).rstrip())
    return lines


def _is_number(text: str) -> bool:
    try:
        float(text)
    except ValueError:
        return False
    return True
