"""The FOON text format: every variant it reads, what it writes, and its error messages."""

from __future__ import annotations

import pytest
from tests.formats.foon_compare import assert_same_subgraph, unit_fields

from foonql.errors import FoonFormatError, FoonValueError
from foonql.formats import generate_foon, parse_foon, read_foon, validate_foon, write_foon
from foonql.model import FoonNetwork, FunctionalUnit, MotionNode, ObjectNode, ObjectRef, SourceFile, State, Subgraph

EGG = "O1\tegg\t1\nS1\twhole\nM{motion}\nO1\tegg\t0\nS2\tcracked\n//\n"


def _motion(fields: str):
    return parse_foon(EGG.format(motion=fields), "t.txt").units[0].motion


def _round_trip(text: str):
    read = parse_foon(text, "t.txt")
    again = parse_foon(generate_foon(read), "t.txt")
    assert_same_subgraph(read, again, same_lines=False)
    return read


def test_reads_the_id_less_variant_and_writes_it_back():
    sub = _round_trip("O\tonion\t1\nS\twhole\nO\tknife\t0\nM\tchop\t0:01\t0:05\nO\tonion\t0\nS\tchopped\n//\n")
    unit = sub.units[0]
    assert [ref.node.object_id for ref in unit.inputs + unit.outputs] == [None, None, None]
    assert unit.motion.motion_id is None and unit.inputs[0].node.states[0].state_id is None
    assert str(unit) == "onion (whole), knife -[chop]-> onion (chopped)"
    assert "O\tonion\t1" in list(generate_foon(sub))


def test_keeps_ids_motion_identifiers_and_line_numbers():
    unit = parse_foon("# Source:\thttp://v\n//\n" + EGG.format(motion="7\tcrack\t0:01\t0:02"), "t.txt").units[0]
    assert unit.line == 3 and unit.sources == frozenset({"t.txt"})
    assert unit.inputs[0].node.object_id == 1 and unit.inputs[0].moving is True
    assert unit.outputs[0].moving is False and unit.outputs[0].node.states[0].state_id == 2
    assert unit.motion.motion_id == 7


@pytest.mark.parametrize(("fields", "start", "end"), [
    ("1\tcrack\t1:10\t1:15", "1:10", "1:15"),
    ("1\tcrack\t1:10:25\t1:12:00", "1:10:25", "1:12:00"),
    ("1\tcrack\t<1:10,1:15>", "1:10", "1:15"),
    ("1\tcrack\t<1:10:25,1:12>", "1:10:25", "1:12"),
    ("1\tcrack\t<Assumed>", "Assumed", "Assumed"),
    ("1\tcrack\tAssumed\tAssumed", "Assumed", "Assumed"),
    ("1\tcrack\tassumed\tassumed", "assumed", "assumed"),
    ("1\tcrack\t0:05", "0:05", None),
    ("1\tcrack\t\t0:05", None, "0:05"),
    ("1\tcrack\t<,0:05>", None, "0:05"),
    ("1\tcrack", None, None),
])
def test_reads_every_time_form(fields, start, end):
    motion = _motion(fields)
    assert (motion.start, motion.end) == (start, end)
    again = parse_foon(generate_foon(parse_foon(EGG.format(motion=fields)))).units[0].motion
    assert again == motion


def test_an_unusual_time_is_kept_with_a_warning():
    sub = parse_foon(EGG.format(motion="1\tmix\t2:57\t3:0s7"), "t.txt")
    assert sub.units[0].motion.end == "3:0s7"
    assert sub.warnings == ("t.txt:3: unusual time '3:0s7' (expected m:ss, m:ss:cc or Assumed)",)


def test_reads_composite_and_weighted_motions():
    composite = _motion("1\tpour*\t0:01\t0:02")
    assert (composite.motion_type, composite.composite) == ("pour", True)
    weighted = _motion("1\tpour\t0:01\t0:02\tRobot\t0.85")
    assert (weighted.executor, weighted.success_rate, weighted.end) == ("Robot", 0.85, "0:02")
    merged_style = _motion("1\tpour*\t<Assumed>\tHuman")
    assert (merged_style.start, merged_style.executor, merged_style.success_rate) == ("Assumed", "Human", None)
    assert _motion("1\tpour\tRobot").executor == "Robot"
    assert _motion("1\tpour\t0:01\t0:02\t0.5").success_rate == 0.5


def test_weighted_fields_survive_a_round_trip_even_without_times():
    unit = FunctionalUnit((ObjectRef(ObjectNode("egg"), True),),
                          MotionNode("crack", None, "0:03", True, None, 0.25, 4), (ObjectRef(ObjectNode("egg")),))
    again = parse_foon(generate_foon(unit)).units[0]
    assert unit_fields(again) == unit_fields(unit)


@pytest.mark.parametrize(("flag", "moving", "goal", "goal_field"), [
    ("\t1", True, False, None),
    ("\t0\t15", False, True, "15"),
    ("\t1\t!", True, True, None),
    ("\t1!", True, True, None),
    ("\t0 !", False, True, None),
    ("\t!", None, True, None),
    ("", None, False, None),
    ("\t\t!", None, True, None),
])
def test_reads_motion_identifiers_and_goal_markers(flag, moving, goal, goal_field):
    text = f"O1\tegg\t1\nM1\tcrack\nO2\tegg yolk{flag}\nS3\tin\t[bowl]\n//"
    ref = parse_foon(text).units[0].outputs[0]
    assert (ref.moving, ref.goal, ref.goal_field) == (moving, goal, goal_field)
    again = parse_foon(generate_foon(parse_foon(text))).units[0].outputs[0]
    assert again == ref


def test_reads_crlf_blank_lines_stray_spaces_and_comments():
    text = ("# Source:\thttps://video/1 \r\n#  made by hand\r\n\r\n//\r\n  O1 \t Cutting  Board \t 0 \r\n"
            "S16\tclean\r\n\r\nO2\tgarlic\t1\r\nS91\t peeled \r\nM50\tpick-and-place\tAssumed\tAssumed \r\n"
            "O1\tcutting board\t0\r\nS23\tcontains\t{ garlic ,, }\r\n//\r\n//\r\n")
    sub = parse_foon(text, "t.txt")
    assert sub.videos == ("https://video/1",) and sub.comments == ("made by hand",)
    (unit,) = sub.units
    assert unit.line == 5
    assert str(unit) == "cutting board (clean), garlic (peeled) -[pick-and-place]-> cutting board (contains {garlic})"
    assert unit.inputs[0].moving is False and unit.motion.end == "Assumed"
    assert parse_foon(text.splitlines(keepends=True), "t.txt") == sub


def test_reads_ingredient_lists_and_related_objects():
    text = ("O1\tbowl\t0\nS23\tcontains\t{,salt, black pepper ,}\nS5\tseasoned\t{salt}\t[table]\nS65\tin\t[ fridge ]\n"
            "M1\tstir\nO1\tbowl\t0\nS6\tempty\t[]\n//")
    unit = _round_trip(text).units[0]
    contains, seasoned, inside = unit.inputs[0].node.states
    assert contains == State("contains", frozenset({"salt", "black pepper"}))
    assert (seasoned.ingredients, seasoned.related) == (frozenset({"salt"}), "table")
    assert inside.related == "fridge" and unit.outputs[0].node.states[0].related is None


def test_a_unit_without_outputs_is_kept_with_a_warning():
    sub = parse_foon("//\nO1\toven\t1\nS1\toff\nM1\tturn on\t0:24\t0:27\n//\nO1\toven\t1\nM2\twait\nO1\toven\t1\n//",
                     "ribs.txt")
    assert [len(unit.outputs) for unit in sub.units] == [0, 1]
    assert sub.warnings == ("ribs.txt:2: functional unit has no outputs; it is kept and produces nothing",)


def test_a_unit_without_a_motion_is_skipped_unless_strict():
    text = "O1\tegg\t1\nO2\tbowl\t0\n//\n" + EGG.format(motion="1\tcrack")
    sub = parse_foon(text, "t.txt")
    assert [unit.line for unit in sub.units] == [4]
    assert sub.warnings == ("t.txt:1: functional unit has no motion line (M); it is skipped",)
    with pytest.raises(FoonFormatError) as caught:
        parse_foon(text, "t.txt", strict=True)
    assert str(caught.value).splitlines()[0] == (
        "t.txt:3:1: expected a motion line (M) in the functional unit starting on line 1, found '//'")


ERRORS = [
    ("//\nS1\twhole\nM1\tcrack\n//", "t.txt:2:1: expected an object line (O) before the state line 'S1'"),
    ("O1\tegg\t1\nM1\tcrack\nS2\tcracked\n//", "t.txt:3:1: expected an object line (O) before the state line 'S2'"),
    ("O1\tegg\t1\nS1\twhole\n", "t.txt:2:9: expected a motion line (M) in the functional unit starting on line 1, "
     "found end of file"),
    ("O1\tegg\t1\nX1\twhat\n", "t.txt:2:1: expected a line starting with O, S, M, // or #, found 'X1'"),
    ("O1\tegg\t1\n/\n", "t.txt:2:1: expected a line starting with O, S, M, // or #, found '/'"),
    ("O1\tegg\t1\n  X\n", "t.txt:2:3: expected a line starting with O, S, M, // or #, found 'X'"),
    ("O1\tbowl\t0\nS23\tcontains\t{salt, pepper\n",
     "t.txt:2:27: expected '}' to close the ingredient list '{salt, pepper', found end of line"),
    ("O1\tbowl\t0\nS23\tcontains\t{salt\t[x]\n",
     "t.txt:2:19: expected '}' to close the ingredient list '{salt', found end of field"),
    ("O1\tsalt\t0\nS65\tin\t[bowl\n",
     "t.txt:2:13: expected ']' to close the related object '[bowl', found end of line"),
    ("O1\tbowl\t0\nS1\tcontains\tsalt\n", "t.txt:2:13: expected an ingredient list {...} or a related object [...] "
     "(at most one of each), found 'salt'"),
    ("O1\tbowl\t0\nS1\tcontains\t{salt}\t{pepper}\n", "t.txt:2:20: expected an ingredient list {...} or a related "
     "object [...] (at most one of each), found '{pepper}'"),
    ("O1\tbowl\t0\nS1\tin\t[a]\t[b]\t[c]\n", "t.txt:2:15: expected at most 4 fields on a state line "
     "(S<id>, label, {ingredients}, [related object]), found 5"),
    ("O1\tegg\tyes\n", "t.txt:1:8: expected a motion identifier 0 or 1, found 'yes'"),
    ("O1\tegg\t2\n", "t.txt:1:8: expected a motion identifier 0 or 1, found '2'"),
    ("Oxx\tegg\t1\n", "t.txt:1:1: expected an object id number after 'O', found 'xx'"),
    ("O1\tegg\t1\nS1a\twhole\n", "t.txt:2:1: expected a state id number after 'S', found '1a'"),
    ("O1\tegg\t1\nM-3\tcrack\n", "t.txt:2:1: expected a motion id number after 'M', found '-3'"),
    ("O1 egg 1\n", "t.txt:1:1: expected tabs between the fields, found spaces in 'O1 egg 1'"),
    ("O12\n", "t.txt:1:4: expected an object label after 'O12', found end of line"),
    ("O12\t\t1\n", "t.txt:1:5: expected an object label after 'O12', found an empty field"),
    ("O1\tegg\t1\nS4\n", "t.txt:2:3: expected a state label after 'S4', found end of line"),
    ("O1\tegg\t1\nM4\n", "t.txt:2:3: expected a motion label after 'M4', found end of line"),
    ("O1\tegg\t1\t!\textra\n", "t.txt:1:12: expected at most 4 fields on an object line "
     "(O<id>, label, motion identifier, goal), found 5"),
    ("M3\tcrack\t0:01\t0:02\n", "t.txt:1:1: expected an input object line (O) before the motion line 'M3'"),
    ("O1\tegg\t1\nM1\tcrack\nO1\tegg\t0\nM2\tstir\n",
     "t.txt:4:1: expected O, S or // after the motion of this unit, found a second motion line 'M2'"),
    ("O1\tegg\t1\nM1\tcrack\t0:01\t0:02\tRobot\thigh\n", "t.txt:2:26: expected a success rate, found 'high'"),
    ("O1\tegg\t1\nM1\tcrack\t0:01\t0:02\thigh\n", "t.txt:2:20: expected Robot, Human or a success rate, "
     "found 'high'"),
    ("O1\tegg\t1\nM1\tcrack\t0:01\t0:02\tRobot\t0.5\tx\n",
     "t.txt:2:30: expected the end of the motion line, found 'x'"),
    ("O1\tegg\t1\nM1\tcrack\t<0:01,0:02,0:03>\n", "t.txt:2:10: expected <start,end>, <time> or <start-end,...>, "
     "found '<0:01,0:02,0:03>'"),
]


@pytest.mark.parametrize(("text", "message"), ERRORS)
def test_broken_input_raises_an_error_naming_file_line_and_column(text, message):
    with pytest.raises(FoonFormatError) as caught:
        parse_foon(text, "t.txt", strict=True)
    error = caught.value
    head, quoted, caret = str(error).splitlines()
    assert head == message
    assert f"{error.span}: {error.message}" == message
    line = text.split("\n")[error.span.line - 1]
    assert quoted == f"  {line}"
    assert caret.strip() and set(caret.strip()) == {"^"}


ODD_BREAKS = ["\x0b", "\x0c", "\x1c", "\x1d", "\x1e", "\x85", "\u2028", "\u2029"]
"""Characters Python's ``str.splitlines`` breaks lines at, which a FOON line may hold."""


@pytest.mark.parametrize("char", ODD_BREAKS)
@pytest.mark.parametrize("where", ["before", "on"])
def test_an_odd_line_break_does_not_move_an_error_to_another_line(char, where):
    """Issue 15: with a form feed, ``\\x0b`` or U+2028 in the text the quoted line and caret were another's."""
    label = f"egg{char}s" if where == "on" else "egg"
    text = f"O1\tegg\t1\nS1\twhole{char if where == 'before' else ''}ish\nM1\tcrack\nO1\t{label}\tyes\n"
    column = 8 + len(label) - 3
    with pytest.raises(FoonFormatError) as caught:
        parse_foon(text, "t.txt", strict=True)
    assert str(caught.value).splitlines() == [
        f"t.txt:4:{column}: expected a motion identifier 0 or 1, found 'yes'",
        f"  O1\t{label.replace(char, ' ')}\tyes",
        "    \t" + " " * len(label) + "\t^^^"]
    errors, _ = validate_foon(text, "t.txt")
    assert [str(error).splitlines()[0] for error in errors] == [str(caught.value).splitlines()[0]]


def test_validate_reports_every_error_resuming_at_the_next_unit():
    text = ("O1\tegg\tyes\nM1\tcrack\n//\n" + EGG.format(motion="1\tcrack\t0:01\t1:116")
            + "S1\twhole\nO1\tegg\t1\nM1\tcrack\n//\nO1\tegg\t1\nX\n//\nO1\tegg\t1\nS1\tin\t[bowl\n")
    errors, warnings = validate_foon(text, "t.txt")
    assert [f"{error.span}: {error.message}" for error in errors] == [
        "t.txt:1:8: expected a motion identifier 0 or 1, found 'yes'",
        "t.txt:10:1: expected an object line (O) before the state line 'S1'",
        "t.txt:15:1: expected a line starting with O, S, M, // or #, found 'X'",
        "t.txt:18:12: expected ']' to close the related object '[bowl', found end of line",
    ]
    assert warnings == ["t.txt:6: unusual time '1:116' (expected m:ss, m:ss:cc or Assumed)"]
    assert validate_foon(EGG.format(motion="1\tcrack")) == ([], [])


def test_generate_accepts_a_network_and_units_and_writes_files(tmp_path):
    sub = parse_foon(EGG.format(motion="1\tcrack") + EGG.format(motion="2\tboil").replace("cracked", "boiled"), "t.txt")
    network = FoonNetwork(sub.units + sub.units)
    assert list(generate_foon(network)) == list(generate_foon(sub.units))
    path = tmp_path / "eggs.txt"
    write_foon(sub, path)
    assert b"\r" not in path.read_bytes()
    again = read_foon(path)
    assert again.name == "eggs.txt" and [unit_fields(u) for u in again.units] == [unit_fields(u) for u in sub.units]
    crlf = tmp_path / "crlf.txt"
    crlf.write_bytes(path.read_bytes().replace(b"\n", b"\r\n"))
    assert [unit_fields(u) for u in read_foon(crlf).units] == [unit_fields(u) for u in sub.units]


def test_read_rejects_a_file_that_is_not_utf8(tmp_path):
    path = tmp_path / "latin.txt"
    path.write_bytes(b"O1\tcr\xe8me\t1\n")
    with pytest.raises(FoonFormatError, match=r"^latin.txt: expected UTF-8 text, found byte 0xe8 at offset 5$"):
        read_foon(path)


def test_a_network_names_each_units_sources_and_an_export_its_source_files():
    first, second = parse_foon(EGG.format(motion="\tcrack"), "a.txt"), parse_foon(EGG.format(motion="\tbeat"), "b c.txt")
    network = FoonNetwork((*first.units, *second.units, first.units[0].with_sources(frozenset({"z.txt"}))))
    files = (SourceFile("a.txt", ("https://video/1", "https://video/2"), 1, "ab12"), SourceFile("b c.txt"))
    text = "\n".join(generate_foon(Subgraph("", tuple(network.units), source_files=files)))
    assert text.splitlines()[:4] == ["# Source file:\ta.txt\t1\tab12\thttps://video/1\thttps://video/2",
                                     "# Source file:\tb c.txt", "//", "# Read from:\ta.txt\tz.txt"]
    again = parse_foon(text, "all.txt")
    assert again.source_files == files and not again.comments and not again.videos
    assert [unit.sources for unit in again.units] == [unit.sources for unit in network]
    assert [unit_fields(unit) for unit in again.units] == [unit_fields(unit) for unit in network]
    assert "# Read from" not in "\n".join(generate_foon(first))  # a file's own units name nothing more
    with pytest.raises(FoonValueError, match="cannot be written in the FOON text format"):
        list(generate_foon(first.units[0].with_sources(frozenset({"tab\there.txt"}))))
