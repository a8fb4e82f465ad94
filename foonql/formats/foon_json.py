"""The FOON JSON format: the same information as the text format, as one JSON document.

A document is ``{"format": "foon", "version": 1, "name": ..., "videos": [...],
"comments": [...], "units": [...]}``; each unit holds ``inputs``, ``motion`` and
``outputs``, each object its ``states``. Keys whose value is the default
(no id, no ingredients, not a goal, ...) are left out. docs/formats.md gives
the whole schema with an example.

Errors name the JSON path of the bad value (``$.units[3].motion.type``) and,
for text that is not JSON at all, the line and column.
"""

from __future__ import annotations

import json
import os
from collections.abc import Callable, Iterable
from pathlib import Path
from typing import Any

from foonql.errors import FoonFormatError, Span
from foonql.formats._common import (EXECUTORS, NO_OUTPUTS, FoonLike, decode_bytes, decode_json_text, read_text, units_of,
                                    unusual_times)
from foonql.model import FunctionalUnit, MotionNode, ObjectNode, ObjectRef, SourceFile, State, Subgraph

__all__ = [
    "parse_foon_json",
    "read_foon_json",
    "generate_foon_json",
    "write_foon_json",
    "validate_foon_json",
    "FORMAT_VERSION",
    "JsonChecks",
    "decode_json",
]

FORMAT_VERSION = 1
_DOCUMENT_KEYS = ("format", "version", "name", "videos", "comments", "source_files", "units")
_SOURCE_FILE_KEYS = ("name", "videos", "units_read", "digest")
_UNIT_KEYS = ("line", "sources", "inputs", "motion", "outputs")
_OBJECT_KEYS = ("id", "label", "moving", "goal", "goal_field", "states")
_STATE_KEYS = ("id", "label", "ingredients", "related")
_MOTION_KEYS = ("id", "type", "composite", "start", "end", "intervals", "executor", "success_rate")


class JsonChecks:
    """Checks of decoded JSON values that name the JSON path of a bad one; collects errors and warnings."""

    def __init__(self, source: str, recover: bool = False):
        self.source = source
        self.recover = recover
        self.errors: list[FoonFormatError] = []
        self.warnings: list[str] = []

    def fail(self, path: str, expected: str, value: Any) -> FoonFormatError:
        found = json.dumps(value)
        if len(found) > 60:
            found = found[:57] + "..."
        return FoonFormatError(f"{self.source}: {path}: expected {expected}, found {found}")

    def mapping(self, value: Any, path: str, keys: tuple[str, ...], required: tuple[str, ...]) -> dict:
        if not isinstance(value, dict):
            raise self.fail(path, "an object", value)
        for key in value:
            if key not in keys:
                raise FoonFormatError(f"{self.source}: {path}: unexpected key {key!r} "
                                      f"(expected one of {', '.join(keys)})")
        for key in required:
            if key not in value:
                raise FoonFormatError(f"{self.source}: {path}: missing key {key!r}")
        return value

    def typed(self, obj: dict, key: str, path: str, kind: type | tuple[type, ...], expected: str,
              default: Any = None) -> Any:
        value = obj.get(key, default)
        if value is default:
            return value
        if not isinstance(value, kind) or (isinstance(value, bool) and bool not in _tuple(kind)):
            raise self.fail(f"{path}.{key}", expected, value)
        return value

    def label(self, obj: dict, key: str, path: str) -> str:
        value = self.typed(obj, key, path, str, "a non-empty string")
        if value is None or not value.strip():
            raise self.fail(f"{path}.{key}", "a non-empty string", value)
        return value

    def strings(self, obj: dict, key: str, path: str) -> list[str]:
        values = self.typed(obj, key, path, list, "a list of strings", ())
        for index, value in enumerate(values):
            if not isinstance(value, str):
                raise self.fail(f"{path}.{key}[{index}]", "a string", value)
        return list(values)

    def ingredients(self, obj: dict, key: str, path: str) -> list[str]:
        """Ingredient names: strings without ``,``, which the FOON text format separates them with."""
        values = self.strings(obj, key, path)
        for index, value in enumerate(values):
            if "," in value:
                raise self.fail(f"{path}.{key}[{index}]", "an ingredient name without ',' (the text format "
                                "separates ingredients with it; list each one apart)", value)
        return values

    def ident(self, obj: dict, key: str, path: str) -> int | None:
        """An id: an integer of at least 0 (the text format writes ``O<id>``), or absent."""
        value = self.typed(obj, key, path, int, "an integer")
        if value is not None and value < 0:
            raise self.fail(f"{path}.{key}", "an id of at least 0", value)
        return value

    def items(self, obj: dict, key: str, path: str, read: Callable[[Any, str], Any]) -> list:
        values = self.typed(obj, key, path, list, "a list", ())
        return [read(value, f"{path}.{key}[{index}]") for index, value in enumerate(values)]

    def document(self, doc: Any) -> Subgraph:
        raise NotImplementedError

    def problems(self, text_or_obj: Any) -> tuple[list[FoonFormatError], list[str]]:
        """Every problem of a document (read with ``recover``): one error per bad unit, and the warnings."""
        try:
            subgraph = self.document(decode_json(text_or_obj, self.source))
        except FoonFormatError as error:
            return [*self.errors, error], self.warnings
        return self.errors, list(subgraph.warnings)

    def intervals(self, motion: dict, path: str) -> tuple[tuple[str | None, str | None], ...]:
        values = self.typed(motion, "intervals", path, list, "a list of [start, end] pairs", ())
        for index, pair in enumerate(values):
            if not (isinstance(pair, list) and len(pair) == 2 and all(t is None or isinstance(t, str) for t in pair)):
                raise self.fail(f"{path}.intervals[{index}]", "a [start, end] pair of strings or null", pair)
        return tuple(tuple(pair) for pair in values)


class _Reader(JsonChecks):
    """Turns a decoded foonql JSON document into a subgraph, checking every value on the way."""


    def document(self, doc: Any) -> Subgraph:
        doc = self.mapping(doc, "$", _DOCUMENT_KEYS, ("format", "version", "units"))
        if doc["format"] != "foon":
            raise self.fail("$.format", '"foon"', doc["format"])
        if doc["version"] != FORMAT_VERSION or isinstance(doc["version"], bool):
            raise self.fail("$.version", f"the format version {FORMAT_VERSION}", doc["version"])
        name = self.typed(doc, "name", "$", str, "a string") or self.source
        sources = frozenset({name})
        units = self.typed(doc, "units", "$", list, "a list")
        read = []
        for index, value in enumerate(units):
            path = f"$.units[{index}]"
            try:
                read.append(self.unit(value, path, sources))
            except FoonFormatError as error:
                if not self.recover:
                    raise
                self.errors.append(error)
        videos = [self.provenance(video, f"$.videos[{index}]")
                  for index, video in enumerate(self.strings(doc, "videos", "$"))]
        return Subgraph(name, tuple(read), tuple(videos),
                        tuple(self.strings(doc, "comments", "$")), tuple(self.warnings),
                        tuple(self.items(doc, "source_files", "$", self.source_file)))

    def source_file(self, value: Any, path: str) -> SourceFile:
        entry = self.mapping(value, path, _SOURCE_FILE_KEYS, ("name",))
        units_read = self.typed(entry, "units_read", path, int, "a count of units")
        if units_read is not None and units_read < 0:
            raise self.fail(f"{path}.units_read", "a count of units", units_read)
        return SourceFile(self.provenance(self.label(entry, "name", path), f"{path}.name"),
                          tuple(self.provenance(video, f"{path}.videos[{index}]")
                                for index, video in enumerate(self.strings(entry, "videos", path))),
                          units_read, self.typed(entry, "digest", path, str, "a string") or None)

    def provenance(self, value: str, path: str) -> str:
        """A source name or video the text format can hold: no tab, no line break, no spaces at its ends."""
        if any(char in value for char in "\t\n\r") or value != value.strip():
            raise self.fail(path, "a name without tabs, line breaks or spaces at its ends", value)
        return value

    def unit(self, value: Any, path: str, sources: frozenset[str]) -> FunctionalUnit:
        unit = self.mapping(value, path, _UNIT_KEYS, ("inputs", "motion"))
        line = self.typed(unit, "line", path, int, "an integer")
        if "sources" in unit:
            sources = frozenset(self.provenance(name, f"{path}.sources[{index}]")
                                for index, name in enumerate(self.strings(unit, "sources", path))) or sources
        inputs = self.items(unit, "inputs", path, self.object_ref)
        if not inputs:
            raise self.fail(f"{path}.inputs", "at least one input object", unit["inputs"])
        motion = self.motion(unit["motion"], f"{path}.motion")
        outputs = self.items(unit, "outputs", path, self.object_ref)
        if not outputs:
            self.warnings.append(f"{self.source}:{path}: {NO_OUTPUTS}")
        self.warnings.extend(f"{self.source}:{path}.motion: {warning}"
                             for warning in unusual_times(motion.start, motion.end, motion.intervals))
        return FunctionalUnit(tuple(inputs), motion, tuple(outputs), sources, line)

    def object_ref(self, value: Any, path: str) -> ObjectRef:
        obj = self.mapping(value, path, _OBJECT_KEYS, ("label",))
        moving = self.typed(obj, "moving", path, bool, "true, false or null")
        goal = self.typed(obj, "goal", path, bool, "true or false", False)
        goal_field = self.typed(obj, "goal_field", path, str, "a string")
        states = tuple(self.items(obj, "states", path, self.state))
        node = ObjectNode(self.label(obj, "label", path), states, self.ident(obj, "id", path))
        return ObjectRef(node, moving, goal, goal_field)

    def state(self, value: Any, path: str) -> State:
        state = self.mapping(value, path, _STATE_KEYS, ("label",))
        return State(self.label(state, "label", path), frozenset(self.ingredients(state, "ingredients", path)),
                     self.typed(state, "related", path, str, "a string"),
                     self.ident(state, "id", path))

    def motion(self, value: Any, path: str) -> MotionNode:
        motion = self.mapping(value, path, _MOTION_KEYS, ("type",))
        executor = self.typed(motion, "executor", path, str, '"Robot" or "Human"')
        if executor is not None and executor.casefold() not in EXECUTORS:
            raise self.fail(f"{path}.executor", '"Robot" or "Human"', executor)
        rate = self.typed(motion, "success_rate", path, (int, float), "a number")
        if self.label(motion, "type", path).rstrip().endswith("*"):
            raise self.fail(f"{path}.type", 'a motion type without a trailing "*" (a composite motion is '
                            '"composite": true)', motion["type"])
        return MotionNode(
            self.label(motion, "type", path),
            self.typed(motion, "start", path, str, "a string"),
            self.typed(motion, "end", path, str, "a string"),
            self.typed(motion, "composite", path, bool, "true or false", False),
            executor,
            None if rate is None else float(rate),
            self.ident(motion, "id", path),
            self.intervals(motion, path),
        )


def _tuple(kind: type | tuple[type, ...]) -> tuple[type, ...]:
    return kind if isinstance(kind, tuple) else (kind,)


def decode_json(text_or_obj: str | bytes | Any, source: str) -> Any:
    """The decoded JSON of a text, bytes (or an already decoded object); bad JSON raises naming line and column."""
    if not isinstance(text_or_obj, (str, bytes, bytearray)):
        return text_or_obj
    text = text_or_obj if isinstance(text_or_obj, str) else decode_bytes(bytes(text_or_obj), source)
    return decode_json_text(text, source)


def parse_foon_json(text_or_obj: str | bytes | dict, source: str = "<string>") -> Subgraph:
    """Parse a FOON JSON document (its text, or the decoded object) into a subgraph.

    Parameters
    ----------
    text_or_obj : str, bytes or dict
        The JSON text, or what :func:`json.loads` made of it.
    source : str
        The name errors give; also the subgraph's name when the document has none.

    Raises
    ------
    FoonFormatError
        Naming the JSON path of the first bad value, or ``source:line:col`` for bad JSON.

    Examples
    --------
    >>> doc = {"format": "foon", "version": 1, "units": [{"inputs": [{"label": "egg",
    ...        "states": [{"label": "whole"}]}], "motion": {"type": "crack"}, "outputs": []}]}
    >>> sub = parse_foon_json(doc, "egg.json")
    >>> sub.units[0].input_nodes
    (ObjectNode('egg (whole)'),)
    >>> sub.warnings
    ('egg.json:$.units[0]: functional unit has no outputs; it is kept and produces nothing',)
    """
    return _Reader(source).document(decode_json(text_or_obj, source))


def validate_foon_json(text_or_obj: str | bytes | dict, source: str = "<string>"
                       ) -> tuple[list[FoonFormatError], list[str]]:
    """Every problem of a FOON JSON document: one error per bad unit (or for the document), and the warnings."""
    return _Reader(source, recover=True).problems(text_or_obj)


def read_foon_json(path: str | os.PathLike) -> Subgraph:
    """Read the FOON JSON file at ``path``; errors name its file name."""
    return parse_foon_json(read_text(path), Path(path).name)


def _compact(pairs: Iterable[tuple[str, Any]]) -> dict[str, Any]:
    """The pairs whose value is not a default (None, False or an empty list)."""
    return {key: value for key, value in pairs if value is not None and value is not False and value != []}


def _object_dict(ref: ObjectRef) -> dict[str, Any]:
    node = ref.node
    states = [_compact((("id", s.state_id), ("label", s.label), ("ingredients", sorted(s.ingredients)),
                        ("related", s.related))) for s in node.states]
    written = _compact((("id", node.object_id), ("label", node.label)))
    if ref.moving is not None:
        written["moving"] = ref.moving
    return written | _compact((("goal", ref.goal), ("goal_field", ref.goal_field), ("states", states)))


def _unit_dict(unit: FunctionalUnit, name: str | None) -> dict[str, Any]:
    motion = unit.motion
    written: dict[str, Any] = {} if unit.line is None else {"line": unit.line}
    if name is None or unit.sources != {name}:
        written["sources"] = sorted(unit.sources)
    return written | {
        "inputs": [_object_dict(ref) for ref in unit.inputs],
        "motion": _compact((("id", motion.motion_id), ("type", motion.motion_type),
                            ("composite", motion.composite), ("start", motion.start), ("end", motion.end),
                            ("intervals", [list(pair) for pair in motion.intervals]),
                            ("executor", motion.executor), ("success_rate", motion.success_rate))),
        "outputs": [_object_dict(ref) for ref in unit.outputs],
    }


def generate_foon_json(foon: FoonLike, *, as_text: bool = True, indent: int | None = 1) -> str | dict:
    """The FOON JSON document of ``foon``: its text, or with ``as_text=False`` the dict.

    ``foon`` is a subgraph (its name, videos, comments and source files are
    kept), a network, one functional unit or an iterable of them. A unit's
    ``sources`` are written unless they are just the document's name. ``indent`` is
    passed to :func:`json.dumps`.
    """
    name = (foon.name or None) if isinstance(foon, Subgraph) else None
    doc = _compact((
        ("format", "foon"), ("version", FORMAT_VERSION), ("name", name),
        ("videos", list(foon.videos) if isinstance(foon, Subgraph) else None),
        ("comments", list(foon.comments) if isinstance(foon, Subgraph) else None),
        ("source_files", [_compact((("name", file.name), ("videos", list(file.videos)),
                                    ("units_read", file.units_read), ("digest", file.digest)))
                          for file in foon.source_files] if isinstance(foon, Subgraph) else None),
    )) | {"units": [_unit_dict(unit, name) for unit in units_of(foon)]}
    return json.dumps(doc, indent=indent, ensure_ascii=False) + "\n" if as_text else doc


def write_foon_json(foon: FoonLike, path: str | os.PathLike) -> None:
    """Write the FOON JSON document of ``foon`` to ``path`` (UTF-8)."""
    with open(path, "w", encoding="utf-8", newline="\n") as file:
        file.write(generate_foon_json(foon))
