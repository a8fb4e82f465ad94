"""The FOON JSON format: what it writes, what it reads, and errors that name the JSON path."""

from __future__ import annotations

import json
import re

import pytest
from tests.formats.foon_compare import assert_same_subgraph, unit_fields

from foonql.errors import FoonFormatError
from foonql.formats import (
    generate_foon_json,
    parse_foon,
    parse_foon_json,
    read_foon_json,
    validate_foon_json,
    write_foon_json,
)
from foonql.model import FoonNetwork, SourceFile, Subgraph

TEXT = ("# Source:\thttps://video/1\n# hand made\n//\nO\tegg\t1\nS4\twhole\nO2\tbowl\t0\n"
        "S5\tcontains\t{ salt,}\t[table]\n"
        "M7\tcrack*\t<0:01,0:02:30>\tRobot\t0.9\nO2\tbowl\t0\t!\nS6\tcontains\t{egg,salt}\nO8\tshell\t0\t15\n//\n"
        "O2\tbowl\t1\nM\twait\n//\n")


def _doc(**unit) -> dict:
    base = {"inputs": [{"label": "egg", "states": [{"label": "whole"}]}], "motion": {"type": "crack"}, "outputs": []}
    return {"format": "foon", "version": 1, "units": [base | unit]}


def test_writes_only_what_is_not_a_default():
    doc = generate_foon_json(parse_foon(TEXT, "eggs.txt"), as_text=False)
    assert doc["name"] == "eggs.txt" and doc["videos"] == ["https://video/1"] and doc["comments"] == ["hand made"]
    first = doc["units"][0]
    assert first["line"] == 4 and "sources" not in first
    assert first["inputs"][0] == {"label": "egg", "moving": True, "states": [{"id": 4, "label": "whole"}]}
    assert first["inputs"][1]["states"][0] == {"id": 5, "label": "contains", "ingredients": ["salt"],
                                               "related": "table"}
    assert first["motion"] == {"id": 7, "type": "crack", "composite": True, "start": "0:01", "end": "0:02:30",
                               "executor": "Robot", "success_rate": 0.9}
    assert first["outputs"][0]["goal"] is True and "goal_field" not in first["outputs"][0]
    assert first["outputs"][1]["goal_field"] == "15"
    assert doc["units"][1]["outputs"] == []
    assert json.loads(generate_foon_json(parse_foon(TEXT, "eggs.txt"))) == doc


def test_round_trip_keeps_every_field_and_the_warnings():
    read = parse_foon(TEXT, "eggs.txt")
    again = parse_foon_json(generate_foon_json(read), "eggs.json")
    assert_same_subgraph(read, again)
    assert again.warnings == ("eggs.json:$.units[1]: functional unit has no outputs; it is kept and produces nothing",)


def test_a_network_keeps_the_sources_of_each_unit(tmp_path):
    first, second = parse_foon(TEXT, "a.txt"), parse_foon(TEXT, "b.txt")
    network = FoonNetwork(first.units + second.units)
    doc = generate_foon_json(network, as_text=False)
    assert "name" not in doc and doc["units"][0]["sources"] == ["a.txt", "b.txt"]
    path = tmp_path / "net.json"
    write_foon_json(network, path)
    again = read_foon_json(path)
    assert again.name == "net.json"
    assert [unit.sources for unit in again.units] == [frozenset({"a.txt", "b.txt"})] * 2
    assert [unit_fields(unit) for unit in again.units] == [unit_fields(unit) for unit in network]


def test_a_document_without_a_name_takes_the_source_as_name():
    sub = parse_foon_json(_doc(), "x.json")
    assert sub.name == "x.json" and sub.units[0].sources == frozenset({"x.json"})
    assert parse_foon_json(json.dumps(_doc()).encode(), "y.json").units == sub.units


@pytest.mark.parametrize(("doc", "message"), [
    ([], "t.json: $: expected an object, found []"),
    ({"format": "foon", "version": 1}, "t.json: $: missing key 'units'"),
    ({"format": "gml", "version": 1, "units": []}, 't.json: $.format: expected "foon", found "gml"'),
    ({"format": "foon", "version": 2, "units": []}, "t.json: $.version: expected the format version 1, found 2"),
    ({"format": "foon", "version": True, "units": []}, "t.json: $.version: expected the format version 1, found true"),
    ({"format": "foon", "version": 1, "units": {}}, "t.json: $.units: expected a list, found {}"),
    ({"format": "foon", "version": 1, "units": [], "extra": 1}, "t.json: $: unexpected key 'extra' (expected one "
     "of format, version, name, videos, comments, source_files, units)"),
    (_doc(motion={"typ": "crack"}), "t.json: $.units[0].motion: unexpected key 'typ' (expected one of id, type, "
     "composite, start, end, intervals, executor, success_rate)"),
    (_doc(motion={}), "t.json: $.units[0].motion: missing key 'type'"),
    (_doc(motion={"type": 3}), "t.json: $.units[0].motion.type: expected a non-empty string, found 3"),
    (_doc(motion={"type": " "}), 't.json: $.units[0].motion.type: expected a non-empty string, found " "'),
    (_doc(motion={"type": "mix", "executor": "Dog"}), 't.json: $.units[0].motion.executor: expected "Robot" or '
     '"Human", found "Dog"'),
    (_doc(motion={"type": "mix", "success_rate": "high"}), 't.json: $.units[0].motion.success_rate: expected a '
     'number, found "high"'),
    (_doc(motion={"type": "mix", "id": True}), "t.json: $.units[0].motion.id: expected an integer, found true"),
    (_doc(inputs=[]), "t.json: $.units[0].inputs: expected at least one input object, found []"),
    (_doc(inputs=[{"label": "egg", "moving": 1}]), "t.json: $.units[0].inputs[0].moving: expected true, false or "
     "null, found 1"),
    (_doc(inputs=[{"label": "egg", "states": [{"label": "in", "ingredients": ["a", 2]}]}]),
     "t.json: $.units[0].inputs[0].states[0].ingredients[1]: expected a string, found 2"),
    (_doc(inputs=[{"label": "egg", "states": [{"label": "in", "related": ["bowl"]}]}]),
     't.json: $.units[0].inputs[0].states[0].related: expected a string, found ["bowl"]'),
    (_doc(outputs=[{"states": []}]), "t.json: $.units[0].outputs[0]: missing key 'label'"),
    (_doc(line="4"), 't.json: $.units[0].line: expected an integer, found "4"'),
])
def test_errors_name_the_json_path_of_the_bad_value(doc, message):
    with pytest.raises(FoonFormatError) as caught:
        parse_foon_json(doc, "t.json")
    assert str(caught.value) == message


def test_text_that_is_not_json_gives_line_and_column():
    with pytest.raises(FoonFormatError) as caught:
        parse_foon_json('{"format": "foon",\n "version": 1\n "units": []}', "t.json")
    head, quoted, caret = str(caught.value).splitlines()
    assert head == "t.json:3:2: invalid JSON: Expecting ',' delimiter"
    assert quoted == '   "units": []}' and caret == "   ^"


def test_validate_reports_one_error_per_bad_unit_and_the_warnings():
    doc = _doc()
    doc["units"] += [{"inputs": [{"label": 1}], "motion": {"type": "mix"}}, doc["units"][0],
                     {"inputs": [{"label": "egg"}]}]
    errors, warnings = validate_foon_json(doc, "t.json")
    assert [str(error) for error in errors] == ["t.json: $.units[1].inputs[0].label: expected a non-empty string, "
                                                "found 1", "t.json: $.units[3]: missing key 'motion'"]
    assert len(warnings) == 2 and all("no outputs" in warning for warning in warnings)
    assert [str(error) for error in validate_foon_json("[", "t.json")[0]] == [
        "t.json:1:2: invalid JSON: Expecting value\n  [\n   ^"]


def _one_unit(ingredient="salt", motion="pour", object_id=1):
    return {"format": "foon", "version": 1, "units": [{
        "inputs": [{"id": object_id, "label": "bowl", "states": [{"label": "contains", "ingredients": [ingredient]}]}],
        "motion": {"type": motion}, "outputs": [{"label": "bowl", "states": [{"label": "mixed"}]}]}]}


@pytest.mark.parametrize("doc, message", [
    (_one_unit(ingredient="salt,pepper"), "x.json: $.units[0].inputs[0].states[0].ingredients[0]: expected an "
     "ingredient name without ',' (the text format separates ingredients with it; list each one apart), found "
     '"salt,pepper"'),
    (_one_unit(motion="pour*"), 'x.json: $.units[0].motion.type: expected a motion type without a trailing "*" '
     '(a composite motion is "composite": true), found "pour*"'),
    (_one_unit(object_id=-1), "x.json: $.units[0].inputs[0].id: expected an id of at least 0, found -1"),
])
def test_json_the_text_format_cannot_hold_is_refused_by_check_and_load(doc, message):
    with pytest.raises(FoonFormatError) as caught:
        parse_foon_json(doc, "x.json")
    assert str(caught.value) == message
    errors, _ = validate_foon_json(doc, "x.json")
    assert [str(error) for error in errors] == [message]


def test_an_export_keeps_its_source_files_and_refuses_names_the_text_format_cannot_hold():
    files = (SourceFile("a.txt", ("https://video/1",), 2, "ab12"), SourceFile("b.txt"))
    network = Subgraph("", tuple(parse_foon(TEXT, "a.txt").units), source_files=files)
    doc = generate_foon_json(network, as_text=False)
    assert doc["source_files"] == [{"name": "a.txt", "videos": ["https://video/1"], "units_read": 2,
                                    "digest": "ab12"}, {"name": "b.txt"}] and "name" not in doc
    again = parse_foon_json(json.dumps(doc), "all.json")
    assert again.source_files == files and [unit.sources for unit in again.units] == [frozenset({"a.txt"})] * 2
    for bad, path in ((_doc(sources=["a\tb"]), "$.units[0].sources[0]"),
                      (_doc() | {"source_files": [{"name": " a.txt"}]}, "$.source_files[0].name"),
                      (_doc() | {"source_files": [{"name": "a", "units_read": -1}]}, "$.source_files[0].units_read")):
        with pytest.raises(FoonFormatError, match=f"^t.json: {re.escape(path)}: expected"):
            parse_foon_json(bad, "t.json")
