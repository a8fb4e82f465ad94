"""The FOON-111 dataset and the reference tools' merged file, read and written back."""

from __future__ import annotations


import pytest
from tests.conftest import foon111_files
from tests.formats.foon_compare import assert_same_subgraph

from foonql.formats import generate_foon, generate_foon_json, parse_foon, parse_foon_json, read_foon

@pytest.fixture(scope="module")
def foon111(foon111_dir) -> list:
    return [read_foon(path) for path in foon111_files()]


def _raw_blocks(text: str) -> list[list[str]]:
    """The lines of each ``//``-separated block that has a motion line, split independently of the parser."""
    blocks, block = [], []
    for line in text.splitlines() + ["//"]:
        if line.strip() == "//":
            if any(entry.startswith("M") for entry in block):
                blocks.append(block)
            block = []
        elif line.strip() and not line.startswith("#"):
            block.append(line)
    return blocks


def test_reads_all_111_files_with_the_published_unit_count(foon111):
    assert len(foon111) == 111
    assert sum(len(subgraph.units) for subgraph in foon111) == 2337


def test_every_object_state_and_motion_line_is_kept(foon111):
    for path, subgraph in zip(foon111_files(), foon111):
        blocks = _raw_blocks(path.read_text(encoding="utf-8"))
        assert len(subgraph.units) == len(blocks), path.name
        for unit, block in zip(subgraph.units, blocks):
            refs = unit.inputs + unit.outputs
            assert len(refs) == sum(line.startswith("O") for line in block), (path.name, unit.line)
            assert sum(len(ref.node.states) for ref in refs) == sum(line.startswith("S") for line in block)
            motion_line = next(line for line in block if line.startswith("M"))
            assert unit.motion.motion_id == int(motion_line.split("\t")[0][1:])


def test_each_file_marks_its_final_product_with_the_fourth_field(foon111):
    for path, subgraph in zip(foon111_files(), foon111):
        fields = [line.split("\t")[3].strip() for line in path.read_text(encoding="utf-8").splitlines()
                  if line.startswith("O") and line.count("\t") == 3]
        goals = [ref for unit in subgraph.units for ref in unit.outputs + unit.inputs if ref.goal]
        assert [ref.goal_field for ref in goals] == fields, path.name
        assert len(goals) == 1


def test_sources_become_videos_and_every_unit_names_its_file(foon111):
    for path, subgraph in zip(foon111_files(), foon111):
        text = path.read_text(encoding="utf-8")
        assert len(subgraph.videos) == text.count("# Source:")
        assert all(video.startswith("http") and video == video.strip() for video in subgraph.videos)
        assert {unit.sources for unit in subgraph.units} == {frozenset({path.name})}


def test_known_defects_are_warnings_that_name_file_and_line(foon111):
    warnings = [warning for subgraph in foon111 for warning in subgraph.warnings]
    assert "0018-barbecue-style_country_ribs.txt:83: functional unit has no outputs; it is kept and produces " \
           "nothing" in warnings
    assert "0083-pastel-fried_savory_pastry.txt:517: functional unit has no motion line (M); it is skipped" \
           in warnings
    ribs = next(subgraph for subgraph in foon111 if subgraph.name.startswith("0018-"))
    empty = next(unit for unit in ribs.units if unit.line == 83)
    assert empty.outputs == () and empty.products() == ()


def test_text_round_trip_keeps_every_field_of_all_111_files(foon111):
    for subgraph in foon111:
        lines = list(generate_foon(subgraph))
        again = parse_foon(lines, subgraph.name)
        assert_same_subgraph(subgraph, again, same_lines=False)
        assert list(generate_foon(again)) == lines


def test_json_round_trip_keeps_every_field_of_all_111_files(foon111):
    for subgraph in foon111:
        again = parse_foon_json(generate_foon_json(subgraph), subgraph.name + ".json")
        assert_same_subgraph(subgraph, again)
        assert parse_foon_json(generate_foon_json(subgraph, as_text=False)).units == subgraph.units
