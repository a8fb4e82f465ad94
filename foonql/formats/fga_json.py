"""The reference FOON tools' JSON: what foon_api writes and its loader reads ("foon-json").

A document is ``{"functional_units": [...], "source": [video, ...]}``; a unit
holds ``input_nodes``, a ``motion_node`` (``motion_id``, ``motion_label``,
``start_time``, ``end_time``, optionally ``robot_type`` and
``weight_success``) and ``output_nodes``; an object node holds ``object_id``,
``object_label``, ``object_states`` (``state_id``, ``state_label``, optionally
``relative_object``), its ``ingredients`` (one list for the object),
``object_in_motion`` (``"1"`` or ``"0"``) and ``has_portions``. That is the
shape of ``getFunctionalUnit_JSON`` in foon_api's ``FOON_classes.py`` and
what ``_loadFOON_json`` of its ``FOON_graph_analyser.py`` reads.

What the reference format cannot hold is written in keys its loader ignores,
so a document foonql writes reads back whole: a state's own ``ingredients``
(the reference keeps one list per object), ``intervals`` of a motion, and an
object's ``goal`` and ``goal_field``. A document the reference wrote has
none of these: its object's ingredients go to its ``contains`` (or
``ingredients``) state, as the reference's text writer puts them, else to its
last state. docs/formats.md compares the dialects.
"""

from __future__ import annotations

import json
import os
from pathlib import Path
from typing import Any

from foonql.errors import FoonFormatError
from foonql.formats._common import NO_OUTPUTS, FoonLike, read_text, units_of, unusual_times
from foonql.formats.foon_json import JsonChecks, decode_json
from foonql.model import FunctionalUnit, MotionNode, ObjectNode, ObjectRef, State, Subgraph

__all__ = ["is_fga_json", "parse_fga_json", "read_fga_json", "generate_fga_json", "write_fga_json",
           "validate_fga_json"]

_DOCUMENT_KEYS = ("functional_units", "source")
_UNIT_KEYS = ("input_nodes", "motion_node", "output_nodes")
_OBJECT_KEYS = ("object_id", "object_label", "object_states", "ingredients", "object_in_motion", "has_portions",
                "goal", "goal_field")
_STATE_KEYS = ("state_id", "state_label", "relative_object", "ingredients")
_MOTION_KEYS = ("motion_id", "motion_label", "start_time", "end_time", "robot_type", "weight_success", "intervals")
_INGREDIENT_STATES = ("contains", "ingredients")


def is_fga_json(doc: Any) -> bool:
    """Whether a decoded JSON document is in the reference tools' dialect (it has ``functional_units``)."""
    return isinstance(doc, dict) and "functional_units" in doc


class _Reader(JsonChecks):
    """Reads the reference dialect into a subgraph, checking each value."""

    def document(self, doc: Any) -> Subgraph:
        doc = self.mapping(doc, "$", _DOCUMENT_KEYS, ("functional_units",))
        sources = frozenset({self.source})
        units = []
        for index, value in enumerate(self.typed(doc, "functional_units", "$", list, "a list")):
            try:
                units.append(self.unit(value, f"$.functional_units[{index}]", sources))
            except FoonFormatError as error:
                if not self.recover:
                    raise
                self.errors.append(error)
        return Subgraph(self.source, tuple(units), tuple(self.strings(doc, "source", "$")), (), tuple(self.warnings))

    def unit(self, value: Any, path: str, sources: frozenset[str]) -> FunctionalUnit:
        unit = self.mapping(value, path, _UNIT_KEYS, _UNIT_KEYS)
        inputs = self.items(unit, "input_nodes", path, self.object_ref)
        if not inputs:
            raise self.fail(f"{path}.input_nodes", "at least one input object", unit["input_nodes"])
        motion = self.motion(unit["motion_node"], f"{path}.motion_node")
        outputs = self.items(unit, "output_nodes", path, self.object_ref)
        if not outputs:
            self.warnings.append(f"{self.source}:{path}: {NO_OUTPUTS}")
        self.warnings.extend(f"{self.source}:{path}.motion_node: {warning}"
                             for warning in unusual_times(motion.start, motion.end, motion.intervals))
        return FunctionalUnit(tuple(inputs), motion, tuple(outputs), sources)

    def number(self, obj: dict, key: str, path: str) -> int | None:
        """An id: an integer, or a string of digits as the reference also accepts."""
        value = obj.get(key)
        if isinstance(value, str) and value.strip().isdigit():
            return int(value)
        return self.ident(obj, key, path)

    def object_ref(self, value: Any, path: str) -> ObjectRef:
        obj = self.mapping(value, path, _OBJECT_KEYS, ("object_id", "object_label", "object_states"))
        states = self.items(obj, "object_states", path, self.state)
        ingredients = self.ingredients(obj, "ingredients", path)
        if ingredients and not any(state.ingredients for state in states):
            states = _with_ingredients(states, frozenset(ingredients))
        moving = obj.get("object_in_motion")
        if moving not in (None, "0", "1", 0, 1) or isinstance(moving, bool):
            raise self.fail(f"{path}.object_in_motion", '"0" or "1"', moving)
        goal_field = self.typed(obj, "goal_field", path, str, "a string")
        node = ObjectNode(self.label(obj, "object_label", path), tuple(states), self.number(obj, "object_id", path))
        return ObjectRef(node, None if moving is None else int(moving) == 1,
                         self.typed(obj, "goal", path, bool, "true or false", False), goal_field)

    def state(self, value: Any, path: str) -> State:
        state = self.mapping(value, path, _STATE_KEYS, ("state_id", "state_label"))
        return State(self.label(state, "state_label", path), frozenset(self.ingredients(state, "ingredients", path)),
                     self.typed(state, "relative_object", path, str, "a string"),
                     self.number(state, "state_id", path))

    def motion(self, value: Any, path: str) -> MotionNode:
        motion = self.mapping(value, path, _MOTION_KEYS, ("motion_id", "motion_label"))
        label = self.label(motion, "motion_label", path).strip()
        rate = self.typed(motion, "weight_success", path, (int, float, str), "a number")
        try:
            rate = None if rate is None else float(rate)
        except ValueError:
            raise self.fail(f"{path}.weight_success", "a number", rate) from None
        return MotionNode(
            label.removesuffix("*"),
            self.typed(motion, "start_time", path, str, "a string"),
            self.typed(motion, "end_time", path, str, "a string"),
            label.endswith("*"),
            self.typed(motion, "robot_type", path, str, "a string"),
            rate,
            self.number(motion, "motion_id", path),
            self.intervals(motion, path),
        )


def _with_ingredients(states: list[State], ingredients: frozenset[str]) -> list[State]:
    """The states with an object's ingredient list put on its ``contains`` state (else its last one)."""
    if not states:
        return [State("contains", ingredients)]
    targets = [i for i, state in enumerate(states) if any(word in state.label for word in _INGREDIENT_STATES)]
    chosen = targets[0] if targets else len(states) - 1
    return [State(state.label, ingredients, state.related, state.state_id) if i == chosen else state
            for i, state in enumerate(states)]


def parse_fga_json(text_or_obj: str | bytes | dict, source: str = "<string>") -> Subgraph:
    """Parse a document of the reference tools' JSON dialect into a subgraph.

    Errors are those of :func:`~foonql.formats.parse_foon_json`.

    Examples
    --------
    >>> doc = {"functional_units": [{"input_nodes": [{"object_id": 3, "object_label": "egg",
    ...        "object_states": [{"state_id": 1, "state_label": "whole"}], "ingredients": [],
    ...        "object_in_motion": "1"}], "motion_node": {"motion_id": 2, "motion_label": "crack",
    ...        "start_time": "0:01", "end_time": "0:02"}, "output_nodes": []}]}
    >>> parse_fga_json(doc, "egg.json").units[0].inputs[0].node.object_id
    3
    """
    return _Reader(source).document(decode_json(text_or_obj, source))


def validate_fga_json(text_or_obj: str | bytes | dict, source: str = "<string>"
                      ) -> tuple[list[FoonFormatError], list[str]]:
    """Every problem of a document of the reference dialect: one error per bad unit, and the warnings."""
    return _Reader(source, recover=True).problems(text_or_obj)


def read_fga_json(path: str | os.PathLike) -> Subgraph:
    """Read a file of the reference tools' JSON dialect; its file name is the subgraph's name."""
    return parse_fga_json(read_text(path), Path(path).name)


def _object_dict(ref: ObjectRef) -> dict[str, Any]:
    node = ref.node
    states = []
    for state in node.states:
        written: dict[str, Any] = {"state_id": state.state_id or 0, "state_label": state.label}
        if state.related:
            written["relative_object"] = state.related
        if state.ingredients:
            written["ingredients"] = sorted(state.ingredients)
        states.append(written)
    obj = {"object_id": node.object_id or 0, "object_label": node.label, "object_states": states,
           "ingredients": sorted(node.ingredients), "object_in_motion": "1" if ref.moving else "0",
           "has_portions": "False"}
    if ref.goal:
        obj["goal"] = True
    if ref.goal_field is not None:
        obj["goal_field"] = ref.goal_field
    return obj


def _motion_dict(motion: MotionNode) -> dict[str, Any]:
    written: dict[str, Any] = {"motion_id": motion.motion_id or 0,
                               "motion_label": motion.motion_type + ("*" if motion.composite else ""),
                               "start_time": motion.start or "Assumed", "end_time": motion.end or "Assumed"}
    if motion.success_rate is not None:
        written["robot_type"] = motion.executor or ""
        written["weight_success"] = motion.success_rate
    if motion.intervals:
        written["intervals"] = [list(pair) for pair in motion.intervals]
    return written


def generate_fga_json(foon: FoonLike, *, as_text: bool = True, indent: int | None = 7) -> str | dict:
    """The document of ``foon`` in the reference tools' JSON dialect: its text, or the dict.

    Keys, their order and the indent are those of the reference's own writer.
    """
    doc: dict[str, Any] = {"functional_units": [
        {"input_nodes": [_object_dict(ref) for ref in unit.inputs], "motion_node": _motion_dict(unit.motion),
         "output_nodes": [_object_dict(ref) for ref in unit.outputs]}
        for unit in units_of(foon)
    ]}
    if isinstance(foon, Subgraph) and foon.videos:
        doc["source"] = list(foon.videos)
    return json.dumps(doc, indent=indent, ensure_ascii=False) + "\n" if as_text else doc


def write_fga_json(foon: FoonLike, path: str | os.PathLike) -> None:
    """Write the document of ``foon`` in the reference tools' JSON dialect to ``path`` (UTF-8)."""
    with open(path, "w", encoding="utf-8", newline="\n") as file:
        file.write(generate_fga_json(foon))
