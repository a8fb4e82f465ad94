"""Kitchen files and cost files, read by foonql.formats (FoonQL's KITCHEN ... FROM and COSTS ... FROM)."""

from __future__ import annotations

import pytest

from foonql.errors import FoonFormatError
from foonql.formats import generate_kitchen, parse_cost_table, parse_kitchen, read_cost_table, read_kitchen, write_kitchen


def test_a_kitchen_file_round_trips(tmp_path):
    text = "# pantry\nO\tknife\t1\nS\tclean\n//\nO\tsalt\t0\nS\tgranulated\nS\tin\t[salt shaker]\n"
    nodes = parse_kitchen(text, "pantry.txt")
    assert sorted(map(str, nodes)) == ["knife (clean)", "salt (granulated, in [salt shaker])"]
    assert parse_kitchen("\n".join(generate_kitchen(nodes))) == nodes
    assert read_kitchen(write_kitchen(nodes, tmp_path / "k.txt")) == nodes


def test_a_json_kitchen_file(tmp_path):
    path = tmp_path / "k.json"
    path.write_text('{"objects": [{"label": "jar", "states": [{"label": "contains", "ingredients": ["jam"]}]}]}',
                    encoding="utf-8")
    assert [str(node) for node in read_kitchen(path)] == ["jar (contains {jam})"]


@pytest.mark.parametrize(("text", "message"), [
    ("O\ttomato\t1\nM\tchop\n", "k.txt:2:1: a kitchen file holds object lines (O, S), not motion lines"),
    ("S\twhole\n", "k.txt:1:1: expected an object line (O) before the state line 'S'"),
])
def test_bad_kitchen_files_name_the_line(text, message):
    with pytest.raises(FoonFormatError) as caught:
        parse_kitchen(text, "k.txt")
    assert str(caught.value).splitlines()[0] == message


def test_cost_files(tmp_path):
    assert parse_cost_table('{"pour": 2, "chop": 0.5}') == {"pour": 2, "chop": 0.5}
    path = tmp_path / "c.json"
    path.write_text("[1, 2]", encoding="utf-8")
    with pytest.raises(FoonFormatError, match="c.json:1:1: a cost file holds a JSON object"):
        read_cost_table(path)
    with pytest.raises(FoonFormatError, match="c.json:1:7: invalid JSON"):
        parse_cost_table('{"a": ', "c.json")
