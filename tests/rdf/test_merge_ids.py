"""Index numbers of object, state and motion labels: kept from the files, fresh where missing or taken, whatever the load order."""

from __future__ import annotations

from foonql.formats import parse_foon, read_foon, write_foon
from foonql.model import FoonNetwork
from foonql.rdf import merge_subgraphs, open_kb
from foonql.rdf.convert import label_numbers
from tests.formats.foon_compare import unit_fields


def _numbers(network: FoonNetwork) -> dict[str, dict[str, int | None]]:
    numbers: dict[str, dict[str, int | None]] = {"object": {}, "state": {}, "motion": {}}
    for unit in network:
        numbers["motion"][unit.motion.motion_type] = unit.motion.motion_id
        for node in (*unit.input_nodes, *unit.output_nodes):
            numbers["object"][node.label] = node.object_id
            for state in node.states:
                numbers["state"][state.label] = state.state_id
    return numbers


def test_the_export_of_merged_foon111_reads_back_with_every_id(foon111_kb, foon111_subgraphs, tmp_path):
    path = tmp_path / "universal.txt"
    write_foon(foon111_kb.network(), path)
    lines = path.read_text(encoding="utf-8").splitlines()
    tagged = [line for line in lines if line[:1] in "OSM"]
    assert len(tagged) > 10000
    assert not [line for line in tagged if not line.split("\t")[0][1:].isdigit()]
    independent = FoonNetwork()
    for subgraph in foon111_subgraphs:
        independent.add_all(subgraph.units)
    again = read_foon(path)
    # One stored node stands for its level-3 key, with the state order of its first file.
    assert [_ordered(unit) for unit in again.units] == [_ordered(unit) for unit in independent]


def _ordered(unit) -> tuple:
    inputs, motion, outputs = unit_fields(unit)
    return tuple((*ref[:2], tuple(sorted(ref[2], key=repr)), *ref[3:]) for ref in inputs), motion, \
        tuple((*ref[:2], tuple(sorted(ref[2], key=repr)), *ref[3:]) for ref in outputs)


def test_every_label_keeps_the_number_its_files_give_it(foon111_kb, foon111_subgraphs):
    stored = _numbers(foon111_kb.network())
    for subgraph in foon111_subgraphs:
        for kind, numbers in _numbers(FoonNetwork(subgraph.units)).items():
            for label, number in numbers.items():
                assert stored[kind][label] == number, (subgraph.name, kind, label)


def _stored_ids(kb, kind: str) -> dict[str, int]:
    """The numbers the labels of ``kind`` read back with (the store keeps those the files gave)."""
    return {label: number for (of, label), number in label_numbers(kb.named_select("read_labels")).items()
            if of == kind}


def test_labels_without_a_number_or_with_a_taken_one_get_fresh_numbers():
    kb = open_kb()
    merge_subgraphs(kb, [parse_foon("O5\tbowl\t0\nS2\tcontains\t{salt}\nM7\tpour\nO5\tbowl\t0\nS3\tfull\n//",
                                    "a.txt")])
    # "salt" was only an ingredient; "jar" comes without a number; "cup" claims bowl's 5.
    merge_subgraphs(kb, [parse_foon("O\tjar\t1\nS\tempty\nO5\tcup\t0\nS3\tfull\nM7\tpour\nO5\tcup\t0\n//",
                                    "b.txt")])
    objects = _stored_ids(kb, "object")
    assert objects["bowl"] == 5
    assert len(set(objects.values())) == len(objects) == 4
    assert min(objects[label] for label in ("salt", "jar", "cup")) > 5
    states = _stored_ids(kb, "state")
    assert states["contains"] == 2 and states["full"] == 3 and states["empty"] not in (2, 3)
    assert _stored_ids(kb, "motion") == {"pour": 7}


def test_an_ingredient_seen_before_its_own_object_line_takes_that_lines_number():
    kb = open_kb()
    merge_subgraphs(kb, [parse_foon("O1\tbowl\t0\nS1\tcontains\t{salt}\nM1\tshake\nO1\tbowl\t0\n//\n"
                                    "O9\tsalt\t1\nS2\tgranulated\nM1\tshake\nO9\tsalt\t1\n//", "a.txt")])
    assert _stored_ids(kb, "object") == {"bowl": 1, "salt": 9}


def test_the_numbers_do_not_depend_on_the_order_of_loads():
    a = parse_foon("O5\tbowl\t0\nS2\tcontains\t{salt}\nM7\tpour\nO5\tbowl\t0\nS3\tfull\n//", "a.txt")
    b = parse_foon("O\tjar\t1\nS\tempty\nO5\tcup\t0\nS3\tfull\nM7\tpour\nO5\tcup\t0\n//", "b.txt")
    numbers = []
    for order in ((a, b), (b, a)):
        kb = open_kb()
        for subgraph in order:
            merge_subgraphs(kb, [subgraph])
        numbers.append({kind: _stored_ids(kb, kind) for kind in ("object", "state", "motion")})
    assert numbers[0] == numbers[1]
