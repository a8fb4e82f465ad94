"""The main index: every label gets one id, chosen by the documented rules; the index file."""

from __future__ import annotations

from collections import Counter, defaultdict

import pytest

from foonql.errors import FoonFormatError
from foonql.formats import iter_foon_files, parse_foon, read_subgraph
from foonql.normalize import (
    KINDS,
    build_label_index,
    generate_index,
    iter_labels,
    parse_aliases,
    parse_index,
    read_index,
    relabel_subgraph,
    write_index,
)

# Two annotators: "bowl" is 5 four times and 6 twice; "knife" is 5 first, then 9 (it loses 5 to
# the more frequent bowl and takes its other id, 9); "salt" has no id anywhere; "pepper" only occurs
# in an ingredient list; the motion "mix" is 3 in one file and absent in the other.
FIRST = ("O5\tbowl\t0\nS1\tempty\nO5\tknife\t1\nS2\tclean\nM3\tmix\nO5\tbowl\t0\nS4\tcontains\t{pepper}\n//\n"
         "O5\tbowl\t0\nS4\tcontains\t{pepper}\nO\tsalt\t1\nS7\tgranulated\nM3\tpour\nO5\tbowl\t0\nS4\tcontains\t{salt}\n//\n")
SECOND = "O6\tbowl\t0\nS1\tempty\nO9\tknife\t1\nS2\tclean\nM\tmix\nO6\tbowl\t0\nS1\tempty\n//\n"


def _subgraphs():
    return [parse_foon(FIRST, "first.txt"), parse_foon(SECOND, "second.txt")]


def test_ids_keep_the_majority_resolve_conflicts_and_number_new_labels_after_the_largest():
    index = build_label_index(_subgraphs())
    assert index.ids["object"] == {"bowl": 5, "knife": 9, "salt": 10, "pepper": 11}
    # "mix" and "pour" both claim 3: mix occurs twice, so pour gets a new id after the largest taken.
    assert index.ids["motion"] == {"mix": 3, "pour": 4}
    assert index.ids["state"] == {"empty": 1, "clean": 2, "contains": 4, "granulated": 7}
    assert index.counts["object"] == Counter(bowl=6, knife=2, salt=2, pepper=2)


def test_labels_that_files_write_with_ids_are_numbered_before_ingredient_only_labels():
    sub = parse_foon("O\tcup\t0\nS\tcontains\t{tea,sugar}\nM\tstir\nO\tspoon\t1\nS\twet\n//", "t.txt")
    index = build_label_index([sub])
    assert index.ids["object"] == {"cup": 0, "spoon": 1, "sugar": 2, "tea": 3}


def test_the_index_covers_every_label_of_foon111_and_recipes_with_one_id_each(foon111_dir, recipes_dir):
    subgraphs = [read_subgraph(path) for path in iter_foon_files([foon111_dir, recipes_dir])]
    index = build_label_index(subgraphs)
    labels = defaultdict(set)
    for subgraph in subgraphs:
        for occurrence in iter_labels(subgraph):
            labels[occurrence.kind].add(occurrence.label)
    for kind in KINDS:
        assert set(index.ids[kind]) == labels[kind]
        assert len(set(index.ids[kind].values())) == len(index.ids[kind])
    # FOON-111 is consistent already: every label keeps the one id it has there.
    for subgraph in subgraphs[:111]:
        for occurrence in iter_labels(subgraph):
            if occurrence.label_id is not None:
                assert index.ids[occurrence.kind][occurrence.label] == occurrence.label_id


def test_aliases_merge_labels_and_their_ids_before_numbering():
    aliases = parse_aliases("object\tknife\tbowl\n")
    index = build_label_index(_subgraphs(), aliases=aliases)
    assert "knife" not in index.ids["object"] and index.ids["object"]["bowl"] == 5
    assert index.counts["object"]["bowl"] == 8


def test_a_base_index_keeps_its_ids_and_its_labels():
    base = parse_index("kind\tid\tlabel\tcount\nobject\t40\tknife\t1\nobject\t41\tcleaver\t1\nmotion\t3\tpour\t1\n")
    index = build_label_index(_subgraphs(), base=base)
    assert index.ids["object"] == {"bowl": 5, "knife": 40, "cleaver": 41, "salt": 42, "pepper": 43}
    assert index.ids["motion"] == {"pour": 3, "mix": 4}


def test_building_again_from_consistent_ids_gives_the_same_index():
    index = build_label_index(_subgraphs())
    rewritten = [relabel_subgraph(subgraph, index)[0] for subgraph in _subgraphs()]
    assert build_label_index(rewritten).ids == index.ids


def test_the_index_file_round_trips(tmp_path):
    index = build_label_index(_subgraphs())
    write_index(index, tmp_path / "index.tsv")
    lines = (tmp_path / "index.tsv").read_text().splitlines()
    assert lines[0] == "kind\tid\tlabel\tcount" and lines[1] == "object\t5\tbowl\t6"
    again = read_index(tmp_path / "index.tsv")
    assert again.ids == index.ids and again.counts == index.counts
    assert list(generate_index(again)) == lines


@pytest.mark.parametrize("text, message", [
    ("kind\tid\tlabel\n", "t.tsv:1:1: expected the header 'kind\\tid\\tlabel\\tcount', found 'kind\\tid\\tlabel'"),
    ("kind\tid\tlabel\tcount\nthing\t1\tegg\t2\n", "t.tsv:2:1: expected a kind (object, state, motion), found 'thing'"),
    ("kind\tid\tlabel\tcount\nobject\tx\tegg\t2\n", "t.tsv:2:8: expected a number, found 'x'"),
    ("kind\tid\tlabel\tcount\nobject\t1\tegg\t2\nobject\t2\tEgg\t1\n",
     "t.tsv:3:10: the object label 'egg' is listed twice"),
    ("kind\tid\tlabel\tcount\nobject\t1\tegg\t2\nobject\t1\tham\t1\n", "t.tsv:3:8: the object id 1 is listed twice"),
])
def test_a_bad_index_file_is_an_error_pointing_at_the_field(text, message):
    with pytest.raises(FoonFormatError) as caught:
        parse_index(text, "t.tsv")
    assert str(caught.value).splitlines()[0] == message
