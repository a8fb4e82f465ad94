"""What the text and JSON formats share: reading a file's text, unit checks, unit sources."""

from __future__ import annotations

import json
import os
import re
from collections.abc import Iterable
from pathlib import Path

from foonql.errors import FoonFormatError, Span
from foonql.model import FoonNetwork, FunctionalUnit, Subgraph

__all__ = ["FoonLike", "read_text", "decode_bytes", "decode_json_text", "MAX_JSON_NESTING", "units_of", "unusual_times", "parse_time_group", "NO_OUTPUTS", "NO_MOTION",
           "EXECUTORS"]

FoonLike = Subgraph | FoonNetwork | FunctionalUnit | Iterable[FunctionalUnit]

NO_OUTPUTS = "functional unit has no outputs; it is kept and produces nothing"
NO_MOTION = "functional unit has no motion line (M); it is skipped"
EXECUTORS = frozenset({"robot", "human"})
_TIME = re.compile(r"\d+:\d\d(:\d\d)?|assumed", re.IGNORECASE)


def read_text(path: str | os.PathLike) -> str:
    """Return the text of the file at ``path`` (UTF-8, an optional BOM, any line ends)."""
    with open(path, "rb") as file:
        return decode_bytes(file.read(), Path(path).name)


def decode_bytes(data: bytes, source: str) -> str:
    """``data`` as UTF-8 text (a BOM dropped); bytes that are not UTF-8 named by their offset."""
    try:
        return data.decode("utf-8-sig")
    except UnicodeDecodeError as error:
        offset = error.start + (3 if data.startswith(b"\xef\xbb\xbf") else 0)
        raise FoonFormatError(f"{source}: expected UTF-8 text, found byte 0x{data[offset]:02x} "
                              f"at offset {offset}") from None


MAX_JSON_NESTING = 64
"""How deep arrays and objects may nest in a JSON file (FOON JSON needs 6 levels)."""

_JSON_NESTING = re.compile(r'"(?:[^"\\]|\\.)*"?|[\[{]|[\]}]')
_LONG_NUMBER = re.compile(r"-?\d{4000,}")
_LONE_SURROGATE = re.compile(r"[\ud800-\udfff]")


def decode_json_text(text: str, source: str) -> object:
    """The JSON value of ``text``, or a :class:`FoonFormatError` at the place where it is not
    JSON foonql can hold: bad syntax, nesting deeper than :data:`MAX_JSON_NESTING`, a number
    of thousands of digits, a ``\\u`` escape of half a surrogate pair (no UTF-8 for it)."""
    def error(message: str, offset: int) -> FoonFormatError:
        return FoonFormatError(message, Span.at(text, offset, offset + 1, source), text)

    depth = 0
    for match in _JSON_NESTING.finditer(text):
        mark = match.group()
        if mark in "[{":
            depth += 1
            if depth > MAX_JSON_NESTING:
                raise error(f"JSON nested more than {MAX_JSON_NESTING} levels deep", match.start())
        elif mark in "]}":
            depth -= 1
    if (number := _LONG_NUMBER.search(text)) is not None:
        raise error(f"a number of {len(number.group().lstrip('-'))} digits", number.start())
    try:
        document = json.loads(text)
    except json.JSONDecodeError as bad:
        if bad.pos == len(text) - len(text.lstrip()):  # not JSON from its start: any file; quote none of it
            raise FoonFormatError(f"not JSON: {bad.msg.lower()} (its text is not quoted)",
                                  Span.at(text, bad.pos, bad.pos + 1, source)) from None
        raise error(f"invalid JSON: {bad.msg}", bad.pos) from None
    if _LONE_SURROGATE.search(_strings(document)):
        escape = re.search(r"\\u[dD][89a-fA-F][0-9a-fA-F]{2}", text)
        raise error("a \\u escape of half a surrogate pair (no character; write the character itself)",
                    escape.start() if escape else 0)
    return document


def _strings(document: object) -> str:
    """Every string (keys too) of a decoded JSON document, joined; iterative, any depth."""
    found, stack = [], [document]
    while stack:
        value = stack.pop()
        if isinstance(value, str):
            found.append(value)
        elif isinstance(value, dict):
            found.extend(value)
            stack.extend(value.values())
        elif isinstance(value, list):
            stack.extend(value)
    return "\x00".join(found)


def units_of(foon: FoonLike) -> Iterable[FunctionalUnit]:
    """The functional units of a subgraph, a network, one unit or an iterable of units."""
    if isinstance(foon, Subgraph):
        return foon.units
    if isinstance(foon, FunctionalUnit):
        return (foon,)
    return foon


Interval = tuple[str | None, str | None]


def unusual_times(start: str | None, end: str | None, intervals: tuple[Interval, ...] = ()) -> list[str]:
    """The warnings for times that are not ``m:ss``, ``m:ss:cc`` or ``Assumed`` (each once)."""
    times = (start, end, *(time for interval in intervals for time in interval))
    return [f"unusual time {time!r} (expected m:ss, m:ss:cc or Assumed)"
            for time in dict.fromkeys(times) if time is not None and not _TIME.fullmatch(time)]


def parse_time_group(inner: str) -> tuple[Interval, tuple[Interval, ...], list[str]] | None:
    """Read the times inside ``<...>``: ``s,e``, ``t`` or intervals ``s-e,s-e,...``.

    Returns ``((start, end), intervals, notes)`` where ``intervals`` is empty
    unless the times were written as intervals (``start`` is then the first
    start, ``end`` the last end) and ``notes`` are warnings about stray
    dashes; None when ``inner`` is none of these forms.

    >>> parse_time_group("0:58-1:03,1:40-1:50")
    (('0:58', '1:50'), (('0:58', '1:03'), ('1:40', '1:50')), [])
    >>> parse_time_group("Assumed")
    (('Assumed', 'Assumed'), (), [])
    """
    parts = [part.strip() for part in inner.split(",")]
    if not any("-" in part for part in parts):
        if len(parts) > 2:
            return None
        return (parts[0] or None, parts[-1] or None), (), []
    intervals: list[Interval] = []
    notes = []
    for part in parts:
        trimmed = part.strip("-").strip()
        if trimmed != part:
            notes.append(f"stray '-' in the interval {part!r} (read as {trimmed!r})")
        start, _, end = trimmed.partition("-")
        start, end = start.strip() or None, end.strip() or None
        intervals.append((start, end if end is not None or "-" in trimmed else start))
    return (intervals[0][0], intervals[-1][1]), tuple(intervals), notes
