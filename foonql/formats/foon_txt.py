"""The FOON text format: read, parse, generate and write functional units.

A file is a sequence of functional units separated by ``//`` lines; ``#``
lines are comments (``# Source: <url>`` names a video; a knowledge base's
export names the files its units were read from, ``# Source file:`` lines
first and a ``# Read from:`` line opening each unit). Inside a unit come
the input object lines (``O<id>\\t<label>\\t<motion identifier>[\\t<goal>]``,
each followed by its state lines ``S<id>\\t<label>[\\t{a,b}][\\t[container]]``),
one motion line (``M<id>\\t<label>[*]\\t<start>\\t<end>[\\t<Robot|Human>
[\\t<success rate>]]``) and the output object lines. docs/formats.md
describes every variant this module reads.

References
----------
.. [1] D. Paulius, Y. Huang, R. Milton, W. D. Buchanan, J. Sam and Y. Sun,
   "Functional Object-Oriented Network for Manipulation Learning", IROS 2016.
"""

from __future__ import annotations

import os
import re
from collections.abc import Iterable, Iterator
from pathlib import Path

from foonql.errors import FoonFormatError, FoonValueError, Span, shorten_values
from foonql.formats._common import (
    EXECUTORS,
    NO_MOTION,
    NO_OUTPUTS,
    FoonLike,
    parse_time_group,
    read_text,
    units_of,
    unusual_times,
)
from foonql.model import FunctionalUnit, MotionNode, ObjectNode, ObjectRef, SourceFile, State, Subgraph

__all__ = ["parse_foon", "read_foon", "generate_foon", "write_foon", "validate_foon", "NOT_FOON"]

NOT_FOON = ("not a FOON text: this line is neither a comment nor a FOON line (O, S, M, //), and no FOON "
            "line comes before it (its text is not quoted)")

_GOAL_MARK = "!"
_ID_DIGITS = 18
_FOON_LINE = re.compile(r"[OSM](?:-?\d|\S*\t|$)")  # the shape of a FOON line, before its fields are read


def _as_text(lines: str | Iterable[str]) -> str:
    if isinstance(lines, str):
        return lines
    return "\n".join(line.rstrip("\r\n") for line in lines)


class _UnitBuilder:
    """The functional unit being read: its objects so far, its motion, where it started."""

    __slots__ = ("line", "inputs", "motion", "outputs", "object_line", "states", "state_lines", "object_lineno",
                 "output_lines", "sources")

    def __init__(self) -> None:
        self.sources: frozenset[str] | None = None  # from a ``# Read from:`` line, else the file's name
        self.line: int | None = None
        self.inputs: list[ObjectRef] = []
        self.motion: MotionNode | None = None
        self.outputs: list[ObjectRef] = []
        self.object_line: str | None = None
        self.states: list[State] = []
        self.state_lines: list[str] = []
        self.object_lineno = 0
        self.output_lines: list[int] = []


class _Parser:
    """One pass over a FOON text; raises at the first error unless ``recover`` is set.

    With ``recover`` every error is kept in ``errors`` and reading resumes at
    the next ``//`` line. Unless ``strict``, a unit without a motion line is
    skipped with a warning instead of being an error.
    """

    def __init__(self, text: str, source: str, strict: bool = False, recover: bool = False):
        self.text = text
        self.source = source
        self.strict = strict
        self.recover = recover
        self.errors: list[FoonFormatError] = []
        self.warnings: list[str] = []
        self.units: list[FunctionalUnit] = []
        self.videos: list[str] = []
        self.comments: list[str] = []
        self.source_files: list[SourceFile] = []
        self.sources = frozenset({source})
        self._lines = text.split("\n")
        self._object_cache: dict[str, tuple] = {}
        self._state_cache: dict[str, State] = {}
        self._ref_cache: dict[tuple[str, ...], ObjectRef] = {}
        self._unit = _UnitBuilder()
        self._skipping = False
        self._lineno = 0
        self._indent = 0
        self._line_starts: list[int] | None = None  # offsets of the lines, made at the first error
        self._seen_foon = False  # whether a FOON line (O, S, M, //) has been read without error

    # -- errors ------------------------------------------------------------

    def _error(self, col0: int, width: int, message: str) -> FoonFormatError:
        """The error at 0-based column ``col0`` of the current line.

        Before any FOON line has been read the text may be any file (a
        ``KITCHEN FROM`` path, a mistyped name): the error then says so and
        quotes nothing of it.
        """
        if self._line_starts is None:
            self._line_starts = [0]
            for line in self._lines:
                self._line_starts.append(self._line_starts[-1] + len(line) + 1)
        offset = self._line_starts[self._lineno - 1] + col0
        span = Span(offset, offset + max(width, 1), self._lineno, col0 + 1, self.source)
        if not self._seen_foon:
            return FoonFormatError(NOT_FOON, span)
        return FoonFormatError(message, span, self.text)

    def _fail(self, fields: list[str], index: int, message: str) -> FoonFormatError:
        """The error at field ``index`` of the current line (its first non-blank character)."""
        col0 = self._indent + sum(len(field) + 1 for field in fields[:index])
        if index < len(fields):
            field = fields[index]
            stripped = field.lstrip()
            return self._error(col0 + len(field) - len(stripped), len(stripped.rstrip()), message)
        return self._error(col0 - 1, 1, message)

    def _warn_at(self, lineno: int, message: str) -> None:
        self.warnings.append(shorten_values(f"{self.source}:{lineno}: {message}"))

    # -- the pass ----------------------------------------------------------

    def run(self) -> Subgraph:
        """Read every line, then the end of the text (``None``); keep or raise each error."""
        for lineno, raw in enumerate((*self._lines, None), 1):
            self._lineno = lineno
            try:
                if raw is None:
                    self._indent = 0
                    self._end_unit(None)
                else:
                    self._line(raw)
            except FoonFormatError as error:
                if not self.recover:
                    raise
                self.errors.append(error)
                if error.message == NOT_FOON:
                    break
                self._skipping = True
                self._unit = _UnitBuilder()
        return Subgraph(self.source, tuple(self.units), tuple(self.videos), tuple(self.comments),
                        tuple(self.warnings), tuple(self.source_files))

    def _line(self, raw: str) -> None:
        line = raw.rstrip()
        if not line:
            return
        tag = line[0]
        self._indent = 0
        if tag in " \t":
            stripped = line.lstrip()
            self._indent = len(line) - len(stripped)
            line, tag = stripped, stripped[0]
        if tag == "#":
            self._comment(line[1:].strip())
        elif tag == "/" and line.startswith("//") and not line[2:].strip():
            if self._skipping:
                self._skipping = False
                self._unit = _UnitBuilder()
            else:
                self._end_unit(line)
            self._seen_foon = True
        elif self._skipping:
            return
        elif tag in "OSM" and (self._seen_foon or _FOON_LINE.match(line)):
            self._seen_foon = True
            if tag == "O":
                self._object(line)
            elif tag == "S":
                self._state(line)
            else:
                self._motion(line.split("\t"))
        else:
            fields = line.split("\t")
            raise self._fail(fields, 0,
                             f"expected a line starting with O, S, M, // or #, found {fields[0].strip()!r}")

    def _comment(self, body: str) -> None:
        folded = body[:12].casefold()
        if folded.startswith("source file:"):
            name, units_read, digest, *videos = [*body[12:].strip().split("\t"), "", ""]
            self.source_files.append(SourceFile(name, tuple(video for video in videos if video),
                                                int(units_read) if units_read.isdigit() else None, digest or None))
        elif folded.startswith("read from:"):
            self._unit.sources = frozenset(name for name in body[10:].strip().split("\t") if name) or None
        elif folded.startswith("source:"):
            self.videos.append(body[7:].strip())
        else:
            self.comments.append(body)

    def _number(self, fields: list[str], what: str) -> int | None:
        """The index number after the line tag (``O12`` -> 12), or None when absent."""
        digits = fields[0][1:].strip()
        if not digits:
            return None
        if not (digits.isascii() and digits.isdigit()):
            if " " in digits:
                raise self._fail(fields, 0, f"expected tabs between the fields, found spaces in {fields[0]!r}")
            raise self._fail(fields, 0, f"expected {what} id number after {fields[0][0]!r}, found {digits!r}")
        if len(digits) > _ID_DIGITS:
            raise self._fail(fields, 0, f"expected {what} id number of at most {_ID_DIGITS} digits, "
                             f"found {len(digits)} digits")
        return int(digits)

    def _label(self, fields: list[str], what: str) -> str:
        label = fields[1].strip() if len(fields) > 1 else ""
        if not label:
            raise self._fail(fields, 1, f"expected {what} label after {fields[0].strip()!r}, "
                             f"found {'an empty field' if len(fields) > 1 else 'end of line'}")
        return label

    # -- object, state and motion lines --------------------------------------

    def _begin(self) -> _UnitBuilder:
        unit = self._unit
        if unit.line is None:
            unit.line = self._lineno
        return unit

    def _object(self, line: str) -> None:
        head = self._object_cache.get(line)
        if head is None:
            head = self._object_cache[line] = self._parse_object(line.split("\t"))
        unit = self._begin()
        self._close_object(unit)
        unit.object_line = line
        unit.object_lineno = self._lineno

    def _parse_object(self, fields: list[str]) -> tuple:
        """(object id, label, moving, goal, goal field) of an O line."""
        object_id = self._number(fields, "an object")
        label = self._label(fields, "an object")
        if len(fields) > 4:
            raise self._fail(fields, 4, "expected at most 4 fields on an object line "
                             f"(O<id>, label, motion identifier, goal), found {len(fields)}")
        flag = fields[2].strip() if len(fields) > 2 else ""
        goal = flag.endswith(_GOAL_MARK)
        if goal:
            flag = flag[:-1].rstrip()
        if not flag:
            moving = None
        elif flag.isascii() and flag.isdigit() and flag.lstrip("0") in ("", "1"):
            moving = flag.strip("0") == "1"
        else:
            raise self._fail(fields, 2, f"expected a motion identifier 0 or 1, found {flag!r}")
        goal_field = fields[3].strip() if len(fields) > 3 else ""
        if goal_field == _GOAL_MARK:
            goal, goal_field = True, ""
        elif goal_field:
            goal = True
        return object_id, label, moving, goal, goal_field or None

    def _close_object(self, unit: _UnitBuilder) -> None:
        """Add the object being read (its O line and S lines) to the unit's inputs or outputs."""
        if unit.object_line is None:
            return
        key = (unit.object_line, *unit.state_lines)
        ref = self._ref_cache.get(key)
        if ref is None:
            object_id, label, moving, goal, goal_field = self._object_cache[unit.object_line]
            node = ObjectNode(label, tuple(unit.states), object_id)
            ref = self._ref_cache[key] = ObjectRef(node, moving, goal, goal_field)
        if unit.motion is None:
            unit.inputs.append(ref)
        else:
            unit.outputs.append(ref)
            unit.output_lines.append(unit.object_lineno)
        unit.object_line = None
        unit.states = []
        unit.state_lines = []

    def _state(self, line: str) -> None:
        unit = self._unit
        if unit.object_line is None:
            fields = line.split("\t")
            raise self._fail(fields, 0,
                             f"expected an object line (O) before the state line {fields[0].strip()!r}")
        state = self._state_cache.get(line)
        if state is None:
            state = self._state_cache[line] = self._parse_state(line.split("\t"))
        unit.states.append(state)
        unit.state_lines.append(line)

    def _parse_state(self, fields: list[str]) -> State:
        state_id = self._number(fields, "a state")
        label = self._label(fields, "a state")
        if len(fields) > 4:
            raise self._fail(fields, 4, "expected at most 4 fields on a state line "
                             f"(S<id>, label, {{ingredients}}, [related object]), found {len(fields)}")
        ingredients: list[str] | None = None
        related: str | None = None
        for index in range(2, len(fields)):
            group = fields[index].strip()
            if not group:
                continue
            opener, closer, what = ("{", "}", "ingredient list") if group[0] == "{" else ("[", "]", "related object")
            if group[0] != opener or (ingredients if opener == "{" else related) is not None:
                raise self._fail(fields, index, "expected an ingredient list {...} or a related "
                                 f"object [...] (at most one of each), found {group!r}")
            if not group.endswith(closer) or len(group) == 1:
                found = "end of line" if index == len(fields) - 1 else "end of field"
                end = self._indent + sum(len(field) + 1 for field in fields[: index + 1]) - 1
                raise self._error(end, 1, f"expected {closer!r} to close the {what} {group!r}, found {found}")
            if opener == "{":
                ingredients = group[1:-1].split(",")
            else:
                related = group[1:-1]
        return State(label, frozenset(ingredients or ()), related, state_id)

    def _motion(self, fields: list[str]) -> None:
        unit = self._begin()
        self._close_object(unit)
        if unit.motion is not None:
            unit = self._split(unit, fields)
        if not unit.inputs:
            raise self._fail(fields, 0, "expected an input object line (O) before the motion line "
                             f"{fields[0].strip()!r}")
        motion_id = self._number(fields, "a motion")
        label = self._label(fields, "a motion")
        composite = label.endswith("*")
        if composite:
            label = label[:-1]
        index, times, intervals = self._times(fields)
        executor = None
        if index < len(fields) and (fields[index].strip().casefold() in EXECUTORS or not fields[index].strip()):
            executor = fields[index].strip() or None
            index += 1
        success_rate = None
        if index < len(fields):
            expected = "a success rate" if executor else "Robot, Human or a success rate"
            success_rate = self._rate(fields, index, expected)
            index += 1
        if index < len(fields):
            raise self._fail(fields, index,
                             f"expected the end of the motion line, found {fields[index].strip()!r}")
        unit.motion = MotionNode(label, times[0], times[1], composite, executor, success_rate, motion_id, intervals)

    def _split(self, unit: _UnitBuilder, fields: list[str]) -> _UnitBuilder:
        """A second motion line where a ``//`` was left out: end the unit before the first object read again.

        The objects after the first motion that begin with one already among
        its outputs are taken as the next unit's inputs; strictly, or when no
        object is read again, it is an error.
        """
        seen: set = set()
        cut = None
        for index, ref in enumerate(unit.outputs):
            if ref.node in seen:
                cut = index
                break
            seen.add(ref.node)
        if self.strict or cut is None:
            raise self._fail(fields, 0, "expected O, S or // after the motion of this unit, "
                             f"found a second motion line {fields[0].strip()!r}")
        following = _UnitBuilder()
        following.line = unit.output_lines[cut]
        following.inputs = unit.outputs[cut:]
        unit.outputs, unit.output_lines = unit.outputs[:cut], unit.output_lines[:cut]
        self.units.append(FunctionalUnit(tuple(unit.inputs), unit.motion, tuple(unit.outputs),
                                         unit.sources or self.sources, unit.line))
        self._warn_at(following.line, f"a second motion line ({self._lineno}) without '//' before it: "
                      f"the unit is split before line {following.line}, the first object read again")
        self._unit = following
        return following

    def _times(self, fields: list[str]) -> tuple[int, tuple[str | None, str | None], tuple]:
        """Read the times after the motion label; return the next field index, (start, end) and the intervals."""
        intervals: tuple = ()
        if len(fields) > 2 and fields[2].lstrip().startswith("<"):
            group = fields[2].strip()
            inner = group[1:-1] if group.endswith(">") else group[1:]
            if not group.endswith(">"):
                self._warn_at(self._lineno, f"expected '>' to close the times {group!r}; read as '{group}>'")
            read = parse_time_group(inner)
            if read is None:
                raise self._fail(fields, 2, f"expected <start,end>, <time> or <start-end,...>, found {group!r}")
            times, intervals, notes = read
            for note in notes:
                self._warn_at(self._lineno, note)
            index = 3
        else:
            index = 2
            while index < min(len(fields), 4) and fields[index].strip().casefold() not in EXECUTORS:
                index += 1
            given = [field.strip() or None for field in fields[2:index]]
            times = (given[0] if given else None, given[1] if len(given) > 1 else None)
        for warning in unusual_times(*times, intervals):
            self._warn_at(self._lineno, warning)
        return index, times, intervals

    def _rate(self, fields: list[str], index: int, expected: str) -> float:
        text = fields[index].strip()
        try:
            return float(text)
        except ValueError:
            raise self._fail(fields, index, f"expected {expected}, found {text!r}") from None

    def _end_unit(self, line: str | None) -> None:
        unit = self._unit
        if unit.line is None:
            return
        self._close_object(unit)
        if unit.motion is None:
            self._unit = _UnitBuilder()
            if not self.strict:
                self._warn_at(unit.line, NO_MOTION)
                return
            found = "end of file" if line is None else repr(line)
            col0, width = self._indent, len(line or "")
            if line is None:
                self._lineno = max(number for number, text in enumerate(self._lines, 1) if text.strip())
                col0 = len(self._lines[self._lineno - 1].rstrip())
            raise self._error(col0, width, "expected a motion line (M) in the functional unit "
                              f"starting on line {unit.line}, found {found}")
        if not unit.outputs:
            self._warn_at(unit.line, NO_OUTPUTS)
        self.units.append(FunctionalUnit(tuple(unit.inputs), unit.motion, tuple(unit.outputs),
                                         unit.sources or self.sources, unit.line))
        self._unit = _UnitBuilder()


def parse_foon(lines: str | Iterable[str], source: str = "<string>", *, strict: bool = False) -> Subgraph:
    """Parse FOON text into a :class:`~foonql.model.Subgraph`.

    Parameters
    ----------
    lines : str or iterable of str
        The whole text, or its lines (with or without line ends).
    source : str
        The name errors, warnings and each unit's ``sources`` give.
    strict : bool
        Also reject a unit without a motion line. By default such a unit is
        skipped with a warning: FOON-111 has one (the crack of an egg in
        ``0083-pastel-fried_savory_pastry.txt``, line 517, lost its M line).

    Returns
    -------
    Subgraph
        The units in file order, with the file's videos, comments and warnings.

    Raises
    ------
    FoonFormatError
        At the first truly broken line, as ``source:line:col: expected ..., found ...``.

    Examples
    --------
    >>> sub = parse_foon("O\\tegg\\t1\\nS\\twhole\\nM\\tcrack\\nO\\tegg\\t0\\t!\\nS\\tcracked\\n//")
    >>> print(sub.units[0]), sub.units[0].outputs[0].goal
    egg (whole) -[crack]-> egg (cracked)
    (None, True)
    """
    return _Parser(_as_text(lines), source, strict).run()


def validate_foon(lines: str | Iterable[str], source: str = "<string>") -> tuple[list[FoonFormatError], list[str]]:
    """Every problem of a FOON text: the errors (reading resumes at the next ``//``) and the warnings."""
    parser = _Parser(_as_text(lines), source, strict=True, recover=True)
    subgraph = parser.run()
    return parser.errors, list(subgraph.warnings)


def read_foon(path: str | os.PathLike, *, strict: bool = False) -> Subgraph:
    """Read the FOON text file at ``path``; its file name is the subgraph's name and source."""
    return parse_foon(read_text(path), Path(path).name, strict=strict)


def _id(number: int | None) -> str:
    return "" if number is None else str(number)


def _object_line(ref: ObjectRef) -> str:
    node = ref.node
    moving = "" if ref.moving is None else "01"[ref.moving]
    goal = (ref.goal_field or _GOAL_MARK) if ref.goal else (ref.goal_field or "")
    return f"O{_id(node.object_id)}\t{node.label}\t{moving}\t{goal}".rstrip("\t")


def _state_line(state: State) -> str:
    line = f"S{_id(state.state_id)}\t{state.label}"
    if state.ingredients:
        line += "\t{" + ",".join(sorted(state.ingredients)) + "}"
    if state.related:
        line += f"\t[{state.related}]"
    return line


def _times_fields(motion: MotionNode) -> tuple[str, ...]:
    """The time fields of a motion line; ``<,>`` when there are none, which the reference tools need."""
    if motion.intervals:
        return ("<" + ",".join(f"{start or ''}-{end or ''}" for start, end in motion.intervals) + ">",)
    if motion.start is None or motion.end is None:
        return (f"<{motion.start or ''},{motion.end or ''}>",)
    return motion.start, motion.end


def _motion_line(motion: MotionNode) -> str:
    rate = "" if motion.success_rate is None else repr(motion.success_rate)
    label = motion.motion_type + ("*" if motion.composite else "")
    fields = (f"M{_id(motion.motion_id)}", label, *_times_fields(motion), motion.executor or "", rate)
    return "\t".join(fields).rstrip("\t")


def generate_foon(foon: FoonLike) -> Iterator[str]:
    """Yield the lines (without line ends) of the FOON text of ``foon``.

    ``foon`` is a subgraph (its videos and comments come first), a network,
    one functional unit or an iterable of them. A subgraph's ``source_files``
    are written as ``# Source file:`` lines (name, units read, digest, videos,
    tab-separated), and a unit whose ``sources`` are not just the subgraph's
    name (every unit of a network) opens with ``# Read from:`` and its
    sources, so that reading the text back gives each unit its sources;
    the reference tools skip both kinds of comment.

    >>> from foonql.model import ObjectNode, MotionNode, ObjectRef, FunctionalUnit, State
    >>> unit = FunctionalUnit((ObjectRef(ObjectNode("egg", (State("whole"),)), True),),
    ...                       MotionNode("crack"), (ObjectRef(ObjectNode("egg", (State("cracked"),))),))
    >>> print("\\n".join(generate_foon(unit)).replace("\\t", " "))
    //
    O egg 1
    S whole
    M crack <,>
    O egg
    S cracked
    //
    """
    name = None
    if isinstance(foon, Subgraph):
        name = frozenset({foon.name})
        for video in foon.videos:
            yield f"# Source:\t{video}"
        for comment in foon.comments:
            yield f"# {comment}"
        for file in foon.source_files:
            fields = (file.name, "" if file.units_read is None else str(file.units_read), file.digest or "",
                      *file.videos)
            yield ("# Source file:\t" + "\t".join(map(_provenance_field, fields))).rstrip("\t")
    yield "//"
    for unit in units_of(foon):
        if unit.sources and unit.sources != name:
            yield "# Read from:\t" + "\t".join(map(_provenance_field, sorted(unit.sources)))
        for ref in unit.inputs:
            yield _object_line(ref)
            yield from map(_state_line, ref.node.states)
        yield _motion_line(unit.motion)
        for ref in unit.outputs:
            yield _object_line(ref)
            yield from map(_state_line, ref.node.states)
        yield "//"


def _provenance_field(value: str) -> str:
    if any(char in value for char in "\t\n\r") or value != value.strip():
        raise FoonValueError(f"the source {value!r} cannot be written in the FOON text format (a tab, a line break "
                             "or spaces at its ends); export the JSON format instead")
    return value


def write_foon(foon: FoonLike, path: str | os.PathLike) -> None:
    """Write the FOON text of ``foon`` to ``path`` (UTF-8, LF line ends)."""
    with open(path, "w", encoding="utf-8", newline="\n") as file:
        for line in generate_foon(foon):
            file.write(line + "\n")
