"""MAKE on a large folder store runs on the store's kept index, with goals resolved from the store, and answers
as MAKE on the whole network read as a Python model (which such a store never reads)."""

from __future__ import annotations

import pytest

import foonql
from foonql.errors import FoonqlError
from foonql.kb import load, open_dataset
from foonql.query import views
from foonql.rdf import open_kb

GOALS = [
    'MAKE "caesar salad" GIVEN kitchen ;',
    'MAKE "hamburger" GIVEN kitchen USING paper ;',
    'MAKE "tomato" (chopped) GIVEN kitchen ;',
    'MAKE "sliced tomatoes" GIVEN kitchen ;',
    'MAKE "sandwich" GIVEN kitchen ;',
    'MAKE "lemonade" GIVEN kitchen ;',
    'MAKE "greek salad" GIVEN kitchen ;',
    'MAKE "whipped cream" GIVEN kitchen ;',
]


def _answers(kb, goals: list[str] = GOALS) -> list[str]:
    session, answers = foonql.Session(kb), []
    for goal in goals:
        try:
            answers.append(session.run(goal)[0].to_text())
        except FoonqlError as error:
            answers.append(f"error: {error}")
    return answers


@pytest.fixture(scope="module")
def folder_kb(foon111_dir, tmp_path_factory):
    folder = tmp_path_factory.mktemp("stored") / "kb"
    with open_kb(folder) as kb:
        load(kb, [foon111_dir], show_progress=False)
    kb = open_kb(folder, create=False)
    yield kb
    kb.close()


def test_make_on_the_stored_index_answers_as_make_on_the_model(folder_kb, monkeypatch):
    expected = _answers(open_dataset("foon-111"))
    assert sum(answer.startswith("error") for answer in expected) == 1  # the ambiguous sandwich
    monkeypatch.setattr(views, "STORED_MAKE_UNITS", 0)
    assert _answers(folder_kb) == expected
    unknown = _answers(folder_kb, ['MAKE "unicorn steak" GIVEN kitchen ;'])[0]
    assert unknown.startswith("error: <string>:1:6: no object node of the knowledge base is `unicorn steak`")
    assert folder_kb._network is None  # the Python model of the network was never read


def test_a_small_folder_store_still_reads_the_model(folder_kb):
    session = foonql.Session(folder_kb)
    session.run('MAKE "lemonade" GIVEN kitchen ;')
    assert not session.runtime.views.stored()
