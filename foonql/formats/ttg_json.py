"""The JSON of the task-tree-generation tools (Sakib et al.): a list of units of plain objects.

A document is a list of functional units, each ``{"input_nodes": [...],
"motion_node": "<motion label>", "output_nodes": [...]}``; an object is
``{"label": ..., "states": [state label, ...], "ingredients": [...],
"container": <label or null>}``. That is what ``preprocess.py`` of
https://github.com/sadman3/task-tree-generation makes of a FOON text file: it
keeps the states without a bracketed field, turns the ``{...}`` list into
``ingredients`` and the last ``[...]`` object into ``container``, and drops
ids, motion identifiers, times and the labels of those two states.

Reading gives the ingredients back a ``contains`` state and the container an
``in`` state; docs/formats.md says what cannot come back.
"""

from __future__ import annotations

import json
import os
from pathlib import Path
from typing import Any

from foonql.errors import FoonFormatError
from foonql.formats._common import NO_OUTPUTS, FoonLike, read_text, units_of
from foonql.formats.foon_json import JsonChecks, decode_json
from foonql.model import FunctionalUnit, MotionNode, ObjectNode, ObjectRef, State, Subgraph

__all__ = ["is_ttg_json", "parse_ttg_json", "read_ttg_json", "generate_ttg_json", "write_ttg_json",
           "validate_ttg_json"]

_UNIT_KEYS = ("input_nodes", "motion_node", "output_nodes")
_OBJECT_KEYS = ("label", "states", "ingredients", "container")
_INGREDIENT_STATE = "contains"
_CONTAINER_STATE = "in"


def is_ttg_json(doc: Any) -> bool:
    """Whether a decoded JSON document is in the task-tree-generation dialect (a list of units)."""
    return isinstance(doc, list)


class _Reader(JsonChecks):
    """Reads the task-tree-generation dialect into a subgraph, checking each value."""

    def document(self, doc: Any) -> Subgraph:
        if not isinstance(doc, list):
            raise self.fail("$", "a list of functional units", doc)
        sources = frozenset({self.source})
        units = []
        for index, value in enumerate(doc):
            try:
                units.append(self.unit(value, f"$[{index}]", sources))
            except FoonFormatError as error:
                if not self.recover:
                    raise
                self.errors.append(error)
        return Subgraph(self.source, tuple(units), (), (), tuple(self.warnings))

    def unit(self, value: Any, path: str, sources: frozenset[str]) -> FunctionalUnit:
        unit = self.mapping(value, path, _UNIT_KEYS, _UNIT_KEYS)
        inputs = self.items(unit, "input_nodes", path, self.object_ref)
        if not inputs:
            raise self.fail(f"{path}.input_nodes", "at least one input object", unit["input_nodes"])
        motion = self.label(unit, "motion_node", path)
        outputs = self.items(unit, "output_nodes", path, self.object_ref)
        if not outputs:
            self.warnings.append(f"{self.source}:{path}: {NO_OUTPUTS}")
        return FunctionalUnit(tuple(inputs), MotionNode(motion.strip().removesuffix("*"),
                                                        composite=motion.strip().endswith("*")),
                              tuple(outputs), sources)

    def object_ref(self, value: Any, path: str) -> ObjectRef:
        obj = self.mapping(value, path, _OBJECT_KEYS, ("label",))
        states = [State(label) for label in self.strings(obj, "states", path) if label.strip()]
        ingredients = self.ingredients(obj, "ingredients", path)
        if any(item.strip() for item in ingredients):
            states.append(State(_INGREDIENT_STATE, frozenset(ingredients)))
        container = self.typed(obj, "container", path, str, "a string or null")
        if container and container.strip():
            states.append(State(_CONTAINER_STATE, related=container))
        return ObjectRef(ObjectNode(self.label(obj, "label", path), tuple(states)))


def parse_ttg_json(text_or_obj: str | bytes | list, source: str = "<string>") -> Subgraph:
    """Parse a document of the task-tree-generation JSON dialect into a subgraph.

    Errors are those of :func:`~foonql.formats.parse_foon_json`.

    Examples
    --------
    >>> doc = [{"input_nodes": [{"label": "carton", "states": [], "ingredients": ["heavy cream"],
    ...         "container": None}], "motion_node": "pour", "output_nodes": [{"label": "heavy cream",
    ...         "states": ["creamy"], "ingredients": [], "container": "measuring cup"}]}]
    >>> print(parse_ttg_json(doc, "cream.json").units[0])
    carton (contains {heavy cream}) -[pour]-> heavy cream (creamy, in [measuring cup])
    """
    return _Reader(source).document(decode_json(text_or_obj, source))


def validate_ttg_json(text_or_obj: str | bytes | list, source: str = "<string>"
                      ) -> tuple[list[FoonFormatError], list[str]]:
    """Every problem of a task-tree-generation document: one error per bad unit, and the warnings."""
    return _Reader(source, recover=True).problems(text_or_obj)


def read_ttg_json(path: str | os.PathLike) -> Subgraph:
    """Read a file of the task-tree-generation JSON dialect; its file name is the subgraph's name."""
    return parse_ttg_json(read_text(path), Path(path).name)


def _object_dict(ref: ObjectRef) -> dict[str, Any]:
    """An object as task-tree-generation writes it: plain states, the ingredients, the last related object."""
    states = ref.node.states
    related = [state.related for state in states if state.related]
    return {"label": ref.node.label,
            "states": [state.label for state in states if not state.ingredients and not state.related],
            "ingredients": sorted(ref.node.ingredients), "container": related[-1] if related else None}


def generate_ttg_json(foon: FoonLike, *, as_text: bool = True, indent: int | None = 4) -> str | list:
    """The document of ``foon`` in the task-tree-generation dialect (what its ``preprocess.py`` keeps)."""
    doc = [{"input_nodes": [_object_dict(ref) for ref in unit.inputs],
            "motion_node": unit.motion.motion_type + ("*" if unit.motion.composite else ""),
            "output_nodes": [_object_dict(ref) for ref in unit.outputs]} for unit in units_of(foon)]
    return json.dumps(doc, indent=indent, ensure_ascii=False) + "\n" if as_text else doc


def write_ttg_json(foon: FoonLike, path: str | os.PathLike) -> None:
    """Write the document of ``foon`` in the task-tree-generation dialect to ``path`` (UTF-8)."""
    with open(path, "w", encoding="utf-8", newline="\n") as file:
        file.write(generate_ttg_json(foon))
