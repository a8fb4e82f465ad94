"""Fuzzed inputs for foonql's readers and the check each input must pass.

Shared by the fuzz tests (``tests/*/test_fuzz_*.py``, a few hundred inputs per
reader so that the suite stays quick) and ``benchmarks/bench_fuzz.py`` (10,000
per reader, with timings). An input is a real file of the project (a recipe,
its JSON in each dialect, an example script, a kitchen or cost file) with
random edits: characters of the formats' syntax and of trouble (tabs, form
feeds, U+2028, lone surrogates, NUL, a BOM, digits by the thousand, deep
brackets), lines dropped, doubled or swapped; or plain random text.

What every input must come to (:func:`outcome`): accepted, or a
:class:`~foonql.errors.FoonqlError` whose message names where (``file:line:col``,
a JSON path ``file:$...``, or the byte offset of bytes that are not UTF-8);
never another exception.
"""

from __future__ import annotations

import re
import time
from collections.abc import Callable
from pathlib import Path

from hypothesis import strategies as st

import foonql
from foonql.errors import LONGEST_VALUE, FoonqlError
from foonql.formats import (check_foon, generate_fga_json, generate_foon, generate_foon_json, generate_ttg_json,
                            parse_foon, read_cost_table, read_foon, read_kitchen, read_subgraph)
from foonql.query import ast, parse_query
from tests.formats.foon_compare import unit_fields

ROOT = Path(__file__).resolve().parents[1]
RECIPES = sorted((ROOT / "recipes").glob("*.txt"))
SCRIPTS = sorted([*(ROOT / "examples").glob("*.fql"), *(ROOT / "tests" / "fql").glob("*.fql")])
KITCHENS = [ROOT / "examples" / "data" / name for name in ("pantry.txt", "pantry.json")]
COSTS = [ROOT / "examples" / "data" / "costs.json"]

SYNTAX = ("\t", "\n", "\r\n", "//\n", "#", "O", "S", "M", "O1\t", "S2\t", "M3\t", "\t0", "\t1", "{", "}", "[",
          "]", "<", ">", ",", "-", ":", "*", "!", "0:01", "Assumed", "\"", "\\", "\\u", "\\ud800", "\\udfff",
          "(", ")", ";", "--", "\"\"\"", "%", "_", "=", " AND ", " OR ", " NOT ", " WHERE ", " GIVEN ", " LIKE ",
          "SERVICE", "{\"", "\":", "[[[[", "]]]]", "((((", "))))", "NOT NOT NOT ", "9" * 50, "1e999")
TROUBLE = ("\x00", "\x0b", "\x0c", "\x85", "\u2028", "\u2029", "\ufeff", "\udfff", "\ud800", "é", "🍅",
           "\x7f", "9" * 5000, "[" * 300, "(" * 200, "{" * 300, "%" * 20, "NOT " * 100, "a " * 1500)

LOCATED = re.compile(r"^(?:foonql: )?[^:\n]+:(?:\d+:\d+: | ?\$\S*: |\d+: | .*\bat offset \d+)")
"""A message that says where: ``file:line:col:``, ``file:$.path:``, ``file:line:`` or a byte offset."""


def _json_seeds() -> list[str]:
    """Three recipes in each of the three JSON dialects foonql reads."""
    subgraphs = [read_foon(path) for path in RECIPES[:3]]
    return [generate(sub) for sub in subgraphs for generate in (generate_foon_json, generate_fga_json,
                                                                generate_ttg_json)]


def _texts(paths: list[Path]) -> list[str]:
    return [path.read_text(encoding="utf-8") for path in paths]


SEEDS = {"foon": lambda: _texts(RECIPES), "json": _json_seeds, "script": lambda: _texts(SCRIPTS),
         "kitchen": lambda: _texts(KITCHENS), "costs": lambda: _texts(COSTS)}
"""The real files each reader's inputs start from, by kind."""
_seeds: dict[str, list[str]] = {}


def seeds(kind: str) -> list[str]:
    if kind not in _seeds:
        _seeds[kind] = SEEDS[kind]()
    return _seeds[kind]


_pieces = st.one_of(st.sampled_from(SYNTAX), st.sampled_from(TROUBLE), st.text(max_size=4),
                    st.characters(codec="utf-8"))


@st.composite
def edited(draw, kind: str) -> str:
    """A seed of ``kind`` with up to six random edits (insert, delete, replace, line shuffles), or random text."""
    if draw(st.integers(0, 9)) == 0:
        return "".join(draw(st.lists(st.one_of(st.characters(), st.sampled_from(SYNTAX)), max_size=80)))
    texts = seeds(kind)
    text = texts[draw(st.integers(0, len(texts) - 1))]
    for _ in range(draw(st.integers(1, 6))):
        kind = draw(st.sampled_from(("insert", "insert", "delete", "replace", "lines")))
        at = draw(st.integers(0, len(text)))
        if kind == "insert":
            text = text[:at] + draw(_pieces) + text[at:]
        elif kind == "delete":
            text = text[:at] + text[at + draw(st.integers(1, 40)):]
        elif kind == "replace":
            text = text[:at] + draw(_pieces) + text[at + 1:]
        else:
            lines = text.split("\n")
            if len(lines) > 1:
                i, j = draw(st.integers(0, len(lines) - 1)), draw(st.integers(0, len(lines) - 1))
                action = draw(st.sampled_from(("drop", "double", "swap")))
                if action == "drop":
                    del lines[i]
                elif action == "double":
                    lines.insert(i, lines[j])
                else:
                    lines[i], lines[j] = lines[j], lines[i]
            text = "\n".join(lines)
    return text


def as_bytes(text: str) -> bytes:
    """``text`` as a file would hold it: UTF-8, lone surrogates as their three bytes (not UTF-8)."""
    return text.encode("utf-8", "surrogatepass")


def assert_short(message: str) -> None:
    """A message quotes no value in full past :data:`~foonql.errors.LONGEST_VALUE` characters (the
    inputs hold 5,000-digit numbers and 3,000-character phrases)."""
    longest = max(message.split(), key=len, default="")
    assert len(longest) <= LONGEST_VALUE + 20 and len(message) < 800, f"a message too long: {message[:300]!r}"


def outcome(call: Callable[[], object]) -> tuple[str, float, str | None]:
    """Run ``call``: ("accepted" or "refused", seconds, the refusal's first line).

    Raises AssertionError for a refusal that does not say where; any
    exception that is not a :class:`FoonqlError` goes through (a crash).
    """
    start = time.perf_counter()
    try:
        call()
    except FoonqlError as error:
        first = str(error).splitlines()[0] if str(error) else ""
        assert LOCATED.match(first), f"an error that does not say where: {first!r}"
        assert_short(first)
        return "refused", time.perf_counter() - start, first
    return "accepted", time.perf_counter() - start, None


# --- the properties, one per reader: each takes one input and a scratch folder -----------------

def foon_file(text: str, folder: Path, suffix: str) -> list[tuple[str, float, str | None]]:
    """A FOON file (``.txt`` or ``.json``): ``check`` and ``load`` agree, each refusal says where.

    ``check`` passing (no errors) must mean ``load`` succeeds into a fresh
    store, and ``load`` succeeding must mean ``check`` passed, but for the
    :data:`STRICT_ONLY` defects.
    """
    path = folder / f"fuzz{suffix}"
    path.write_bytes(as_bytes(text))
    start = time.perf_counter()
    errors, _warnings = check_foon(path)
    checked = ("accepted" if not errors else "refused", time.perf_counter() - start,
               str(errors[0]).splitlines()[0] if errors else None)
    for error in errors:
        assert LOCATED.match(str(error).splitlines()[0]), f"a check error that does not say where: {error}"
        assert_short(str(error).splitlines()[0])
    loaded = outcome(lambda: foonql.load(foonql.open_kb(), [path], show_progress=False))
    if checked[0] == "accepted":
        assert loaded[0] == "accepted", f"check passed but load refused: {loaded[2]}"
    elif loaded[0] == "accepted":  # only check's strict cases, which load reads with a warning
        strict_only = [error for error in errors if not STRICT_ONLY.search(error.message)]
        assert not strict_only, f"load read what check refused: {strict_only[0]}"
    return [checked, loaded]


STRICT_ONLY = re.compile(r"^expected a motion line \(M\)|found a second motion line")
"""The two defects ``check`` refuses and ``load`` reads with a warning (a unit without a motion
line is skipped; a left-out ``//`` is split at the first object read again): docs/formats.md."""


def json_round_trip(text: str, folder: Path) -> tuple[str, float, str | None]:
    """A FOON JSON document that is read goes to the text format and back with every field kept."""
    path = folder / "fuzz.json"
    path.write_bytes(as_bytes(text))
    read = []
    result = outcome(lambda: read.append(read_subgraph(path)))
    if read:
        subgraph = read[0]
        again = parse_foon("".join(f"{line}\n" for line in generate_foon(subgraph)), subgraph.name)
        assert [unit_fields(unit) for unit in again.units] == [unit_fields(unit) for unit in subgraph.units]
        assert again.videos == subgraph.videos and again.source_files == subgraph.source_files
        assert [unit.sources for unit in again.units] == [unit.sources for unit in subgraph.units]
    return result


def foonql_parse(text: str) -> tuple[str, float, str | None]:
    """FoonQL text through the parser."""
    return outcome(lambda: parse_query(text, "fuzz.fql"))


def _quick(statement: ast.Node) -> bool:
    """Not a SIMULATE (a pybullet run) nor a LOAD DATASET (seconds, by design)."""
    return not isinstance(statement, ast.Simulate) and not (isinstance(statement, ast.Load) and statement.dataset)


def foonql_run(text: str, session: foonql.Session) -> tuple[str, float, str | None]:
    """FoonQL text parsed, and when it parses, run statement by statement (not SIMULATE, not LOAD DATASET)."""
    try:
        script = parse_query(text, "fuzz.fql")
    except FoonqlError:
        return foonql_parse(text)
    runnable = "\n".join(text[statement.span.start:statement.span.end]
                         for statement in script.statements if _quick(statement))
    return outcome(lambda: session.run(runnable, "fuzz.fql"))


def kitchen_file(text: str, folder: Path, suffix: str) -> tuple[str, float, str | None]:
    """A kitchen file (FOON text or JSON), from its bytes on disk."""
    path = folder / f"kitchen{suffix}"
    path.write_bytes(as_bytes(text))
    return outcome(lambda: read_kitchen(path))


def cost_file(text: str, folder: Path) -> tuple[str, float, str | None]:
    """A cost file, from its bytes on disk."""
    path = folder / "costs.json"
    path.write_bytes(as_bytes(text))
    return outcome(lambda: read_cost_table(path))
