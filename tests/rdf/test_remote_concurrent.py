"""Loads into one ``oxigraph serve`` at once give the state of the same loads one after the other,
triple for triple, in either order; a load killed while it writes leaves whole entities only."""

from __future__ import annotations

import time

import pytest

from benchmarks.bench_remote_concurrency import clear, finish, partial_entities, start_loads, the_four_loads, triples
from foonql.rdf import open_kb
from foonql.rdf.validate import validate_kb

pytestmark = [pytest.mark.server, pytest.mark.slow]


@pytest.fixture(scope="module")
def sequential(oxigraph_endpoint):
    """The state after the four loads (FOON-111, its halves, recipes/) one after the other."""
    clear(oxigraph_endpoint)
    for paths in the_four_loads():
        finish(start_loads(oxigraph_endpoint, [paths]))
    return triples(oxigraph_endpoint)


def test_four_concurrent_loads_give_the_sequential_state_in_either_order(oxigraph_endpoint, sequential):
    clear(oxigraph_endpoint)
    for paths in reversed(the_four_loads()):
        finish(start_loads(oxigraph_endpoint, [paths]))
    assert triples(oxigraph_endpoint) == sequential
    clear(oxigraph_endpoint)
    finish(start_loads(oxigraph_endpoint, the_four_loads()))
    assert triples(oxigraph_endpoint) == sequential
    assert [result for result in validate_kb(open_kb(oxigraph_endpoint)) if result.severity == "Violation"] == []


def test_loads_killed_while_they_write_leave_whole_entities(oxigraph_endpoint, sequential):
    loads = the_four_loads()
    parts = []
    for paths in (loads[0], loads[3]):  # what each load writes alone
        clear(oxigraph_endpoint)
        finish(start_loads(oxigraph_endpoint, [paths]))
        parts.append(triples(oxigraph_endpoint))
    assert parts[0] | parts[1] <= sequential  # loads are a union
    clear(oxigraph_endpoint)
    processes = start_loads(oxigraph_endpoint, [loads[0], loads[3]])
    while len(triples(oxigraph_endpoint)) < 20_000 and processes[0].poll() is None:
        time.sleep(0.2)
    for process in processes:
        process.kill()
    finish(processes)
    state = triples(oxigraph_endpoint)
    assert state <= sequential  # part of the state (all of it if the loads ended first), nothing foreign
    assert partial_entities(state, parts) == (0, 0)
    finish(start_loads(oxigraph_endpoint, loads))
    assert triples(oxigraph_endpoint) == sequential
