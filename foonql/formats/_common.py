"""What the text and JSON formats share: reading a file's text, unit checks, unit sources."""

from __future__ import annotations

import os
import re
from collections.abc import Iterable
from pathlib import Path

from foonql.errors import FoonFormatError
from foonql.model import FoonNetwork, FunctionalUnit, Subgraph

__all__ = ["FoonLike", "read_text", "units_of", "unusual_times", "parse_time_group", "NO_OUTPUTS", "NO_MOTION",
           "EXECUTORS"]

FoonLike = Subgraph | FoonNetwork | FunctionalUnit | Iterable[FunctionalUnit]

NO_OUTPUTS = "functional unit has no outputs; it is kept and produces nothing"
NO_MOTION = "functional unit has no motion line (M); it is skipped"
EXECUTORS = frozenset({"robot", "human"})
_TIME = re.compile(r"\d+:\d\d(:\d\d)?|assumed", re.IGNORECASE)


def read_text(path: str | os.PathLike) -> str:
    """Return the text of the file at ``path`` (UTF-8, an optional BOM, any line ends)."""
    try:
        with open(path, encoding="utf-8-sig") as file:
            return file.read()
    except UnicodeDecodeError as error:
        raise FoonFormatError(
            f"{Path(path).name}: expected UTF-8 text, found byte 0x{error.object[error.start]:02x} "
            f"at offset {error.start}"
        ) from None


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
