"""FOON files on disk: expanding folders, reading and checking a file by its suffix (and a JSON file by its keys)."""

from __future__ import annotations

import os
from collections.abc import Iterable, Iterator
from pathlib import Path

from foonql.errors import FoonFormatError, FoonValueError
from foonql.formats._common import read_text
from foonql.formats.fga_json import is_fga_json, parse_fga_json, validate_fga_json
from foonql.formats.foon_json import decode_json, parse_foon_json, validate_foon_json
from foonql.formats.ttg_json import is_ttg_json, parse_ttg_json, validate_ttg_json
from foonql.formats.foon_txt import read_foon, validate_foon
from foonql.model import Subgraph

__all__ = ["FOON_SUFFIXES", "iter_foon_files", "read_subgraph", "check_foon"]

FOON_SUFFIXES = (".txt", ".json")


def iter_foon_files(paths: str | os.PathLike | Iterable[str | os.PathLike]) -> Iterator[Path]:
    """Yield the FOON files named by ``paths``, each once.

    A folder stands for its ``.txt`` and ``.json`` files (not those of its
    subfolders), sorted by name; a file is yielded as given, whatever its
    suffix, so that reading it can say what is wrong.

    Raises
    ------
    FoonValueError
        For a path that does not exist.
    """
    if isinstance(paths, (str, os.PathLike)):
        paths = (paths,)
    seen: set[Path] = set()
    for path in map(Path, paths):
        if path.is_dir():
            found = sorted(p for p in path.iterdir() if p.suffix.lower() in FOON_SUFFIXES and p.is_file())
        elif path.exists():
            found = [path]
        else:
            raise FoonValueError(f"no such file or folder: {path}")
        for file in found:
            if file.resolve() not in seen:
                seen.add(file.resolve())
                yield file


def _suffix(path: Path) -> str:
    suffix = path.suffix.lower()
    if suffix not in FOON_SUFFIXES:
        raise FoonFormatError(f"{path.name}: unknown FOON file suffix {path.suffix or '(none)'!r} "
                              "(expected .txt for the text format or .json)")
    return suffix


def read_subgraph(path: str | os.PathLike, *, strict: bool = False) -> Subgraph:
    """Read a FOON file in the format its suffix names (``.txt`` text, ``.json`` one of three JSON dialects).

    ``strict`` makes a text unit without a motion line an error (see
    :func:`~foonql.formats.parse_foon`).
    """
    path = Path(path)
    if _suffix(path) == ".json":
        doc = decode_json(read_text(path), path.name)
        return _json_dialect(doc)[0](doc, path.name)
    return read_foon(path, strict=strict)


def _json_dialect(doc: object) -> tuple:
    """The (parse, validate) functions of a decoded JSON document's dialect, told by its shape.

    foonql's own JSON (``"format": "foon"``), the reference tools' (a
    ``functional_units`` key) or task-tree-generation's (a list of units).
    """
    if is_fga_json(doc):
        return parse_fga_json, validate_fga_json
    if is_ttg_json(doc):
        return parse_ttg_json, validate_ttg_json
    return parse_foon_json, validate_foon_json


def check_foon(path: str | os.PathLike) -> tuple[list[FoonFormatError], list[str]]:
    """Every problem of the FOON file at ``path``: its errors and its warnings.

    Text files are read strictly and resume after each error at the next
    ``//``; JSON files report one error per bad unit. Nothing is raised for
    a broken file: its errors are returned.
    """
    path = Path(path)
    try:
        suffix = _suffix(path)
        text = read_text(path)
    except FoonFormatError as error:
        return [error], []
    if suffix == ".json":
        try:
            doc = decode_json(text, path.name)
        except FoonFormatError as error:
            return [error], []
        return _json_dialect(doc)[1](doc, path.name)
    return validate_foon(text, path.name)
