"""Every time form of real FOON files, read the same way by the text, JSON and RDF formats.

The forms come from FOON-111 (``m:ss``, ``m:ss:cc``, ``Assumed``) and from the
subgraphs of the task-tree-generation repository (``<s,e>``, intervals
``<s-e,s-e,...>``, an unclosed ``<Assumed``, a left-out ``//``); the texts
here are written for these tests in the same format.
"""

from __future__ import annotations

import pytest

from foonql.errors import FoonFormatError
from foonql.formats import generate_foon, generate_foon_json, parse_foon, parse_foon_json, validate_foon
from foonql.rdf import open_kb
from foonql.rdf.merge import merge_subgraphs
from tests.formats.foon_compare import assert_same_subgraph

EGG = "O1\tegg\t1\nS1\twhole\nM4\tcrack\t{times}\nO1\tegg\t0\nS2\tcracked\n//\n"


def _motion(times: str, source: str = "t.txt"):
    sub = parse_foon(EGG.format(times=times), source)
    return sub.units[0].motion, list(sub.warnings)


@pytest.mark.parametrize(("times", "start", "end", "intervals"), [
    ("0:01\t0:05", "0:01", "0:05", ()),
    ("1:10:25\t1:12:00", "1:10:25", "1:12:00", ()),
    ("Assumed\tAssumed", "Assumed", "Assumed", ()),
    ("<1:10,1:11>", "1:10", "1:11", ()),
    ("<Assumed>", "Assumed", "Assumed", ()),
    ("<0:02-0:12>", "0:02", "0:12", (("0:02", "0:12"),)),
    ("<0:58-1:03,1:40-1:50,2:08-2:14>", "0:58", "2:14", (("0:58", "1:03"), ("1:40", "1:50"), ("2:08", "2:14"))),
])
def test_every_time_form_is_read_and_written_back(times, start, end, intervals):
    motion, warnings = _motion(times)
    assert (motion.start, motion.end, motion.intervals) == (start, end, intervals)
    assert warnings == []
    read = parse_foon(EGG.format(times=times), "t.txt")
    assert_same_subgraph(read, parse_foon(generate_foon(read), "t.txt"), same_lines=False)
    assert_same_subgraph(read, parse_foon_json(generate_foon_json(read), "t.txt"), same_lines=False)


def test_intervals_survive_the_store():
    read = parse_foon(EGG.format(times="<0:58-1:03,1:40-1:50>"), "t.txt")
    kb = open_kb()
    merge_subgraphs(kb, [read])
    assert kb.network().units[0].motion.intervals == (("0:58", "1:03"), ("1:40", "1:50"))


def test_an_unclosed_time_group_is_read_with_a_warning_naming_file_and_line():
    motion, warnings = _motion("<Assumed", "flip.txt")
    assert (motion.start, motion.end) == ("Assumed", "Assumed")
    assert warnings == ["flip.txt:3: expected '>' to close the times '<Assumed'; read as '<Assumed>'"]
    errors, checked = validate_foon(EGG.format(times="<Assumed"), "flip.txt")
    assert errors == [] and checked == warnings


def test_a_stray_dash_after_the_last_interval_is_a_warning():
    motion, warnings = _motion("<1:16-1:20,1:37-1:43->")
    assert motion.intervals == (("1:16", "1:20"), ("1:37", "1:43"))
    assert warnings == ["t.txt:3: stray '-' in the interval '1:37-1:43-' (read as '1:37-1:43')"]


def test_a_motion_without_times_is_written_so_the_reference_tools_read_it():
    read = parse_foon("O1\tegg\t1\nM4\tcrack\nO1\tegg\t0\n//\n", "t.txt")
    assert "M4\tcrack\t<,>" in list(generate_foon(read))
    assert_same_subgraph(read, parse_foon(generate_foon(read), "t.txt"), same_lines=False)


# A '//' left out between two units (as in a task-tree-generation copy of 0032-cheeseburger).
GLUED = """O1\tpatty\t1
S1\traw
O2\tonion\t1
S2\tminced
M1\tcombine\t<0:42-0:51>
O1\tpatty\t1
S3\tmixed
O2\tonion\t1
S4\tin\t[patty]
O1\tpatty\t1
S3\tmixed
O3\tplate\t0
S5\tempty
M2\tplace\t<Assumed>
O3\tplate\t0
S6\tcontains\t{patty}
//
"""


def test_a_left_out_separator_splits_the_unit_before_the_first_object_read_again():
    sub = parse_foon(GLUED, "burger.txt")
    assert [str(unit) for unit in sub.units] == [
        "patty (raw), onion (minced) -[combine]-> patty (mixed), onion (in [patty])",
        "patty (mixed), plate (empty) -[place]-> plate (contains {patty})",
    ]
    assert [unit.line for unit in sub.units] == [1, 10]
    assert sub.warnings == ("burger.txt:10: a second motion line (14) without '//' before it: the unit is split "
                            "before line 10, the first object read again",)


def test_check_reports_a_left_out_separator_as_an_error_the_reference_would_glue_the_units():
    errors, _ = validate_foon(GLUED, "burger.txt")
    assert [str(error).splitlines()[0] for error in errors] == [
        "burger.txt:14:1: expected O, S or // after the motion of this unit, found a second motion line 'M2'"]
    with pytest.raises(FoonFormatError):
        parse_foon(GLUED.replace("O1\tpatty\t1\nS3\tmixed\nO3", "O3"), "burger.txt")
