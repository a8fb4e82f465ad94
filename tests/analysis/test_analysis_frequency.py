"""Frequencies of motions, objects and states: merged units and annotated occurrences."""

from __future__ import annotations

from collections import Counter

import pytest
from tests.analysis.analysis_networks import SALAD, kb_of

from foonql.analysis import composite_counts, frequency
from foonql.errors import FoonValueError


def _raw_motion_labels(folder) -> Counter:
    """Motion labels exactly as FOON-111's M lines write them (what SOURCE.md counts)."""
    labels = Counter()
    for path in sorted(folder.glob("*.txt")):
        for line in path.read_text(encoding="utf-8").splitlines():
            if line.startswith("M"):
                labels[line.split("\t")[1].strip()] += 1
    return labels


def _model_counts(network, of: str, by_sources: bool, apart: bool = False) -> Counter:
    """The frequencies by their definition, over the network read back from the store."""
    counts = Counter()
    for unit in network:
        if of == "motions":
            labels = {unit.motion.motion_type + ("*" if unit.motion.composite and apart else "")}
        elif of == "objects":
            labels = {node.label for node in (*unit.input_nodes, *unit.output_nodes)}
        else:
            labels = {state.label for node in (*unit.input_nodes, *unit.output_nodes) for state in node.states}
        for label in labels:
            counts[label] += len(unit.sources) if by_sources else 1
    return counts


@pytest.mark.parametrize("count", ["units", "occurrences"])
def test_pour_and_pick_and_place_are_the_most_frequent_motions_of_foon111(foon111_kb, count):
    rows = frequency(foon111_kb, "motions", top=2, count=count)
    assert [label for label, _ in rows] == ["pour", "pick-and-place"]


def test_occurrences_reproduce_the_counts_of_the_annotations(foon111_kb, foon111_dir):
    raw = _raw_motion_labels(foon111_dir)
    counted = dict(frequency(foon111_kb, "motions", top=None, count="occurrences", composites="apart"))
    assert counted["pour"] == raw["pour"]
    assert counted["pick-and-place"] == raw["pick-and-place"]
    assert counted.keys() == raw.keys()
    # the store cannot see a unit repeated within one file: never more than the files hold
    assert all(counted[label] <= raw[label] for label in raw)
    assert sum(raw.values()) - sum(counted.values()) == 2337 - 2331


@pytest.mark.parametrize("of", ["motions", "objects", "states"])
@pytest.mark.parametrize("count", ["units", "occurrences"])
def test_frequencies_match_their_definition_over_the_model(foon111_kb, of, count):
    expected = _model_counts(foon111_kb.network(), of, count == "occurrences")
    assert dict(frequency(foon111_kb, of, top=None, count=count)) == dict(expected)
    apart = _model_counts(foon111_kb.network(), of, count == "occurrences", apart=True)
    assert dict(frequency(foon111_kb, of, top=None, count=count, composites="apart")) == dict(apart)


def test_motions_count_their_composites_under_their_type_as_the_reference_does(foon111_kb):
    folded = dict(frequency(foon111_kb, "motions", top=None))
    apart = dict(frequency(foon111_kb, "motions", top=None, composites="apart"))
    composites = composite_counts(foon111_kb)
    # FGA's motion frequency report on FOON-111: pour 490, mix 109
    assert (folded["pour"], apart["pour"], composites["pour"]) == (490, 469, 21)
    assert (folded["mix"], apart["mix"], composites["mix"]) == (109, 93, 16)
    assert all(folded[label] == apart.get(label, 0) + composites.get(label, 0) for label in folded)


def test_top_n_is_sorted_by_count_then_label():
    rows = frequency(kb_of(SALAD), "objects", top=None)
    assert rows == [("bowl", 2), ("tomato", 2), ("knife", 1), ("salt", 1)]
    assert frequency(kb_of(SALAD), "objects", top=1) == [("bowl", 2)]


def test_composite_units_count_under_their_type_or_apart():
    assert dict(frequency(kb_of(SALAD), "motions")) == {"pour": 1, "slice": 1, "sprinkle": 1}
    assert dict(frequency(kb_of(SALAD), "motions", composites="apart")) == {"pour": 1, "slice": 1, "sprinkle*": 1}
    assert composite_counts(kb_of(SALAD)) == {"sprinkle": 1}


def test_bad_arguments_are_refused():
    kb = kb_of(SALAD)
    with pytest.raises(FoonValueError, match="frequencies of"):
        frequency(kb, "verbs")
    with pytest.raises(FoonValueError, match="count"):
        frequency(kb, "motions", count="videos")
    with pytest.raises(FoonValueError, match="top"):
        frequency(kb, "motions", top=-1)
    with pytest.raises(FoonValueError, match="composites"):
        frequency(kb, "motions", composites="merge")
