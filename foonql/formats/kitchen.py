"""Kitchen files: the object nodes a kitchen holds, in FOON text or FOON JSON.

A text file holds ``O`` lines, each followed by its ``S`` lines, as in a FOON
file (``//`` lines and ``#`` comments may come between them, motion lines may
not). A ``.json`` file holds a list of objects in the FOON JSON notation
(``{"label": "salt", "states": [{"label": "in", "related": "shaker"}]}``), or
``{"objects": [...]}``. ``KITCHEN name FROM "file" ;`` reads one.

>>> sorted(str(node) for node in parse_kitchen("O\\tknife\\t1\\nS\\tclean\\n//\\nO\\tsalt\\t0\\n"))
['knife (clean)', 'salt']
"""

from __future__ import annotations

import json
import os
from collections.abc import Iterable, Iterator
from pathlib import Path

from foonql.errors import FoonFormatError, Span
from foonql.formats._common import read_text
from foonql.formats.foon_json import parse_foon_json
from foonql.formats.foon_txt import generate_foon, parse_foon
from foonql.model import FunctionalUnit, MotionNode, ObjectNode, ObjectRef

__all__ = ["parse_kitchen", "read_kitchen", "generate_kitchen", "write_kitchen", "json_document"]


def json_document(text: str, source: str) -> object:
    """The JSON value of ``text``; a :class:`FoonFormatError` at the place it is not JSON."""
    try:
        return json.loads(text)
    except json.JSONDecodeError as error:
        raise FoonFormatError(f"invalid JSON: {error.msg}",
                              Span.at(text, error.pos, error.pos + 1, source), text) from None


def parse_kitchen(text: str, source: str = "<string>", *, is_json: bool = False) -> frozenset[ObjectNode]:
    """The object nodes of a kitchen file's ``text`` (FOON text, or JSON when ``is_json``).

    Raises
    ------
    FoonFormatError
        Naming ``source``, the line and column (text) or the JSON path of the bad value.
    """
    if is_json:
        document = json_document(text, source)
        objects = document.get("objects") if isinstance(document, dict) else document
        unit = {"inputs": objects, "motion": {"type": "kitchen"}, "outputs": []}
        units = parse_foon_json({"format": "foon", "version": 1, "units": [unit]}, source).units
    else:
        lines = text.splitlines()
        offset = 0
        for line in lines:
            if line.lstrip().startswith("M"):
                raise FoonFormatError("a kitchen file holds object lines (O, S), not motion lines",
                                      Span.at(text, offset, offset + 1, source), text)
            offset += len(line) + 1
        blanked = "\n".join("" if line.strip() == "//" else line for line in lines)
        units = parse_foon(f"{blanked}\nM\tkitchen\n", source, strict=True).units
    return frozenset(units[0].input_nodes) if units else frozenset()


def read_kitchen(path: str | os.PathLike) -> frozenset[ObjectNode]:
    """The object nodes of the kitchen file at ``path`` (``.json``: JSON, else FOON text)."""
    path = Path(path)
    return parse_kitchen(read_text(path), path.name, is_json=path.suffix.lower() == ".json")


def generate_kitchen(nodes: Iterable[ObjectNode]) -> Iterator[str]:
    """The lines of a kitchen text file holding ``nodes`` (sorted), which :func:`parse_kitchen` reads back."""
    refs = tuple(ObjectRef(node, moving=False) for node in sorted(nodes, key=str))
    for line in generate_foon(FunctionalUnit(refs, MotionNode("kitchen"), ())):
        if line.startswith("M"):
            return
        if line != "//":
            yield line


def write_kitchen(nodes: Iterable[ObjectNode], path: str | os.PathLike) -> Path:
    """Write ``nodes`` as a kitchen text file at ``path``; the path written."""
    path = Path(path)
    path.write_text("".join(f"{line}\n" for line in generate_kitchen(nodes)), encoding="utf-8")
    return path
