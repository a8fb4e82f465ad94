"""Export to Turtle, N-Triples and JSON-LD, and import back: the same network."""

from __future__ import annotations

import pytest

from foonql.kb import export, load
from foonql.rdf import open_kb


def _details(network):
    return {
        unit: (
            unit.sources,
            unit.motion,
            tuple((r.node, r.moving, r.goal, r.goal_field, tuple(r.node.states)) for r in unit.inputs),
            tuple((r.node, r.moving, r.goal, r.goal_field, tuple(r.node.states)) for r in unit.outputs),
        )
        for unit in network
    }


@pytest.mark.parametrize("fmt, suffix", [("turtle", "ttl"), ("ntriples", "nt"), ("jsonld", "jsonld")])
def test_round_trip_over_foon111(foon111_kb, tmp_path, fmt, suffix):
    path = tmp_path / f"foon.{suffix}"
    export(foon111_kb, fmt, path)
    kb = open_kb()
    load(kb, [path], show_progress=False)
    assert _details(kb.network()) == _details(foon111_kb.network())
    assert kb.source_files() == foon111_kb.source_files()
    assert kb.triple_count() == foon111_kb.triple_count()
    assert kb.readings() == foon111_kb.readings()  # every unit as read in each source, at its place there


@pytest.mark.parametrize("fmt, suffix", [("foon", "txt"), ("json", "json")])
def test_foon_text_and_json_exports_read_back(foon111_kb, tmp_path, fmt, suffix):
    path = tmp_path / f"merged.{suffix}"
    export(foon111_kb, fmt, path)
    kb = open_kb()
    load(kb, [path], show_progress=False)
    assert set(kb.network().units) == set(foon111_kb.network().units)


def test_importing_into_a_full_store_merges(foon111_kb, recipes_dir, tmp_path):
    path = tmp_path / "foon.ttl"
    export(foon111_kb, "turtle", path)
    kb = open_kb()
    load(kb, [recipes_dir], show_progress=False)
    recipes_units = set(kb.network().units)
    load(kb, [path], show_progress=False)
    assert set(kb.network().units) == recipes_units | set(foon111_kb.network().units)
