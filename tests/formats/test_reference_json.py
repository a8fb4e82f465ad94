"""The reference tools' JSON ("foon-json") and task-tree-generation's JSON: read, written, told apart by keys.

The documents here are written for these tests in the two dialects' shapes
(``getFunctionalUnit_JSON`` of foon_api; ``preprocess.py`` of task-tree-generation).
"""

from __future__ import annotations

import json

import pytest

from foonql.errors import FoonFormatError
from foonql.formats import (
    check_foon,
    generate_fga_json,
    generate_ttg_json,
    parse_fga_json,
    parse_foon,
    parse_ttg_json,
    read_subgraph,
)
from foonql.kb import export, load
from foonql.rdf import open_kb
from tests.formats.foon_compare import unit_fields

TEXT = """# Source:\thttp://example.org/eggs.mp4
//
O12\tbowl\t0
S5\tcontains\t{egg,salt}
O4\twhisk\t1
S2\tclean
M9\tmix*\t<0:58-1:03,1:40-1:50>\tRobot\t0.75
O12\tbowl\t0\t3
S7\tcontains\t{egg,salt}
S8\tmixed
//
"""

FGA_DOC = {"functional_units": [{
    "input_nodes": [{"object_id": 12, "object_label": "bowl",
                     "object_states": [{"state_id": 5, "state_label": "contains"},
                                       {"state_id": 6, "state_label": "on", "relative_object": "table"}],
                     "ingredients": ["egg", "salt"], "object_in_motion": "0", "has_portions": "False"}],
    "motion_node": {"motion_id": 9, "motion_label": "stir", "start_time": "0:01", "end_time": "0:05"},
    "output_nodes": [{"object_id": 12, "object_label": "bowl",
                      "object_states": [{"state_id": 8, "state_label": "mixed"}],
                      "ingredients": ["egg", "salt"], "object_in_motion": "0", "has_portions": "False"}],
}], "source": ["http://example.org/eggs.mp4"]}


def test_foonql_writes_the_reference_json_and_reads_it_back_whole():
    read = parse_foon(TEXT, "eggs.txt")
    doc = generate_fga_json(read, as_text=False)
    unit = doc["functional_units"][0]
    assert list(unit) == ["input_nodes", "motion_node", "output_nodes"]
    assert unit["motion_node"] == {"motion_id": 9, "motion_label": "mix*", "start_time": "0:58", "end_time": "1:50",
                                   "robot_type": "Robot", "weight_success": 0.75,
                                   "intervals": [["0:58", "1:03"], ["1:40", "1:50"]]}
    bowl = unit["input_nodes"][0]
    assert {key: bowl[key] for key in ("object_id", "object_label", "ingredients", "object_in_motion")} == \
        {"object_id": 12, "object_label": "bowl", "ingredients": ["egg", "salt"], "object_in_motion": "0"}
    assert doc["source"] == ["http://example.org/eggs.mp4"]
    again = parse_fga_json(generate_fga_json(read), "eggs.txt")
    assert [unit_fields(u) for u in again.units] == [unit_fields(u) for u in read.units]
    assert again.videos == read.videos


def test_a_document_the_reference_wrote_puts_the_ingredients_on_the_contains_state():
    sub = parse_fga_json(FGA_DOC, "eggs.json")
    assert str(sub.units[0]) == "bowl (contains {egg,salt}, on [table]) -[stir]-> bowl (mixed {egg,salt})"
    assert sub.units[0].inputs[0].moving is False and sub.units[0].motion.motion_id == 9


def test_load_tells_the_three_json_dialects_apart_by_their_keys(tmp_path):
    (tmp_path / "fga.json").write_text(json.dumps(FGA_DOC), encoding="utf-8")
    ttg = [{"input_nodes": [{"label": "egg", "states": ["whole"], "ingredients": [], "container": "bowl"}],
            "motion_node": "crack", "output_nodes": [{"label": "egg", "states": ["cracked"], "ingredients": [],
                                                      "container": "bowl"}]}]
    (tmp_path / "ttg.json").write_text(json.dumps(ttg), encoding="utf-8")
    assert str(read_subgraph(tmp_path / "ttg.json").units[0]) == "egg (whole, in [bowl]) -[crack]-> egg (cracked, in [bowl])"
    kb = open_kb()
    report = load(kb, [tmp_path], show_progress=False)
    assert (report.units_read, report.sources) == (2, 2)
    assert check_foon(tmp_path / "fga.json") == ([], [])


def test_the_task_tree_generation_json_round_trips_what_it_keeps():
    text = "O\tcarton\t1\nS\tcontains\t{heavy cream}\nM\tpour*\nO\theavy cream\t1\nS\tcreamy\nS\tin\t[cup]\n//\n"
    read = parse_foon(text, "cream.txt")
    doc = generate_ttg_json(read, as_text=False)
    assert doc == [{"input_nodes": [{"label": "carton", "states": [], "ingredients": ["heavy cream"],
                                     "container": None}], "motion_node": "pour*",
                    "output_nodes": [{"label": "heavy cream", "states": ["creamy"], "ingredients": [],
                                      "container": "cup"}]}]
    again = parse_ttg_json(json.dumps(doc), "cream.json")
    assert [str(u) for u in again.units] == [str(u) for u in read.units]
    assert again.units[0].motion.composite


@pytest.mark.parametrize(("doc", "message"), [
    ({"functional_units": [{"input_nodes": [], "motion_node": {"motion_id": 1, "motion_label": "x"},
                            "output_nodes": []}]},
     "t.json: $.functional_units[0].input_nodes: expected at least one input object, found []"),
    ({"functional_units": [{"input_nodes": [{"object_id": 1, "object_label": "egg", "object_states": [],
                                             "object_in_motion": "yes"}],
                            "motion_node": {"motion_id": 1, "motion_label": "x"}, "output_nodes": []}]},
     "t.json: $.functional_units[0].input_nodes[0].object_in_motion: expected \"0\" or \"1\", found \"yes\""),
])
def test_bad_reference_json_names_the_json_path(doc, message):
    with pytest.raises(FoonFormatError) as caught:
        parse_fga_json(doc, "t.json")
    assert str(caught.value) == message


def test_ttg_json_errors_name_the_json_path():
    with pytest.raises(FoonFormatError, match=r"t.json: \$\[0\].motion_node: expected a non-empty string"):
        parse_ttg_json([{"input_nodes": [{"label": "egg"}], "motion_node": "", "output_nodes": []}], "t.json")


def test_merged_foon111_exported_as_reference_json_reads_back(foon111_dir, tmp_path):
    kb = open_kb()
    load(kb, [foon111_dir], show_progress=False)
    export(kb, "foon-json", tmp_path / "universal.json")
    again = read_subgraph(tmp_path / "universal.json")
    network = kb.network()
    assert [unit_fields(u) for u in again.units] == [unit_fields(u) for u in network]
