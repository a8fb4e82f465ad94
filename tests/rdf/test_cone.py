"""MAKE against a remote endpoint fetches the backward cone of its goal, and answers as MAKE on the same
data loaded locally: against ``oxigraph serve`` and against Virtuoso, a second engine (standard SPARQL)."""

from __future__ import annotations

import pytest

import foonql
from foonql.errors import FoonqlError
from foonql.kb import load, stats
from foonql.rdf import open_kb
from foonql.rdf.cone import backward_cone, nodes_labelled

pytestmark = [pytest.mark.server, pytest.mark.slow]

GOALS = {
    "foon-111": [
        'MAKE "caesar salad" GIVEN kitchen ;',
        'MAKE "hamburger" GIVEN kitchen USING paper ;',
        'MAKE "greek salad" GIVEN kitchen AT LEVEL 1 ;',
        'MAKE "tomato" (chopped) GIVEN kitchen ;',
        'MAKE "sliced tomatoes" GIVEN kitchen ;',
        'MAKE "sandwich" GIVEN kitchen ;',
        'MAKE "lemonade" GIVEN kitchen ;',
    ],
    "recipes": [
        'MAKE "sandwich" GIVEN kitchen USING paper ;',
        'MAKE "tomato" (chopped) GIVEN kitchen ;',
        'MAKE "sliced tomatoes" GIVEN kitchen ;',
        'MAKE "greek salad" GIVEN kitchen AT LEVEL 1 ;',
        'MAKE "water" (in ["drinking glass"]) GIVEN kitchen ;',
    ],
}
# Virtuoso takes SPARQL updates slowly (a thousand triples a second): it holds the recipes.
DATA = {"oxigraph": "foon-111", "virtuoso": "recipes"}


def _answers(kb, data: str) -> list[str]:
    session, answers = foonql.Session(kb), []
    for goal in GOALS[data]:
        try:
            answers.append(session.run(goal)[0].to_text())
        except FoonqlError as error:
            answers.append(f"error: {error}")
    return answers


@pytest.fixture(scope="module", params=sorted(DATA))
def stores(request, foon111_kb, recipes_dir):
    """(the remote knowledge base, the same data loaded locally, its name)."""
    kb = open_kb(request.getfixturevalue(f"{request.param}_endpoint"))
    kb.clear()
    data = DATA[request.param]
    if data == "foon-111":
        local = foon111_kb
    else:
        local = open_kb()
        load(local, [recipes_dir], show_progress=False)
    load(kb, ["foon-111" if data == "foon-111" else recipes_dir], show_progress=False)
    return kb, local, data


def test_the_remote_load_holds_what_the_local_one_holds(stores):
    remote, local, _ = stores
    assert stats(remote) == stats(local)
    assert remote.network().units == local.network().units


def test_make_on_the_cone_answers_as_make_on_the_whole_network(stores):
    remote, local, data = stores
    assert _answers(remote, data) == _answers(local, data)


def test_the_cone_is_closed_under_producers_and_smaller_than_the_network(stores):
    remote, local, _ = stores
    goals = nodes_labelled(remote, {"tomato"})
    cone = backward_cone(remote, goals, 3)
    units = set(cone.network.units)
    needed = {node for unit in units for node in unit.input_nodes} | {
        node for unit in units for node in unit.output_nodes if node.label == "tomato"}
    producers = {unit for unit in local.network() if set(unit.products()) & needed}
    assert producers <= units  # every unit making a goal or an input of the cone is in it
    assert 0 < len(units) < len(local.network())
