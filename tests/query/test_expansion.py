"""EXPAND, MAKE ... WITH EXPANSION, ALLOW SUBSTITUTES and SHOW SOURCES OF MAKE, from FoonQL."""

from __future__ import annotations

import json

import pytest

from foonql.errors import CompileError, QuerySyntaxError
from foonql.kb import open_dataset
from foonql.model import validate_task_tree
from foonql.normalize import Similarity, open_wordnet
from foonql.query.session import Session
from foonql.rdf import open_kb
from foonql.rdf.validate import validate_kb

pytestmark = pytest.mark.skipif(not Similarity(open_wordnet()).available, reason="WordNet is not installed")

# A soup stirred with a spoon; elsewhere a ladle is annotated, so ladle is an object label of the network.
SOUP = ("# Source:\thttps://example.org/soup.mp4\n"
        "O1\tspoon\t1\nS1\tclean\nO2\tpot\t0\nS2\tcontains\t{water,miso}\nM1\tstir\n"
        "O1\tspoon\t1\nS3\tdirty\nO2\tpot\t0\nS4\tcontains\t{soup}\n//\n"
        "O3\tladle\t1\nS1\tclean\nO2\tpot\t0\nS4\tcontains\t{soup}\nO4\tbowl\t0\nS5\tempty\nM2\tscoop and pour\n"
        "O3\tladle\t1\nS3\tdirty\nO4\tbowl\t0\nS6\tcontains\t{soup}\n//\n")
KITCHEN = 'KITCHEN k = { "ladle" (clean), "pot" (contains {miso, water}), "bowl" (empty) } ;\n'
GOAL = '"pot" (contains {soup})'


@pytest.fixture()
def soup(tmp_path) -> Session:
    path = tmp_path / "soup.txt"
    path.write_text(SOUP)
    session = Session(open_kb())
    session.run(f'LOAD "{path}" ;' + KITCHEN)
    return session


def one(session: Session, text: str):
    result, = session.run(text, "q.fql")
    json.dumps(result.to_json())
    assert result.to_text()
    return result


def test_expand_adds_derived_units_once_and_make_uses_them_only_when_asked(soup):
    first = one(soup, "EXPAND ABOVE 0.8 ;")
    data = first.to_json()
    assert data["kind"] == "expand" and data["added"] == data["derived"] >= 2 and data["threshold"] == 0.8
    again = one(soup, "EXPAND ABOVE 0.8 ;").to_json()
    assert (again["added"], again["known"], again["derived_units"]) == (0, data["derived"], data["derived"])
    assert not one(soup, f"MAKE {GOAL} GIVEN k ;").found
    made = one(soup, f"MAKE {GOAL} GIVEN k USING optimal WITH EXPANSION ;")
    assert made.found and len(made.derivations) == 1
    assert str(made.derivations[0].substitution).startswith("spoon -> ladle (wup 0.82")
    text = made.to_text()
    assert "WITH expansion" in text and "[derived: spoon -> ladle (wup 0.82)]" in text
    unit = made.to_json()["units"][0]
    assert unit["derived"]["substitution"] == {"original": "spoon", "substitute": "ladle",
                                               "score": 0.8235, "measure": "wup"}
    assert unit["derived"]["original"]["sources"] == ["soup.txt"]
    assert one(soup, f"MAKE {GOAL} GIVEN k USING paper WITH EXPANSION ;").found
    stats = one(soup, "STATS ;").to_json()
    assert stats["units"] == 2 and stats["derived_units"] == data["derived"]
    assert validate_kb(soup.kb) == []


def test_allow_substitutes_lists_each_substitution_with_its_score(soup):
    plain = one(soup, f"MAKE {GOAL} GIVEN k ;")
    assert not plain.found and plain.substitutions == ()
    made = one(soup, f"MAKE {GOAL} GIVEN k ALLOW SUBSTITUTES ;")
    assert made.found and [(str(s.needed), str(s.used)) for s in made.substitutions] == [
        ("spoon (clean)", "ladle (clean)")]
    assert '"ladle" (clean) for "spoon" (clean) (wup 0.82)' in made.to_text()
    data = made.to_json()
    assert data["substitutes_above"] == 0.8 and data["substitutions"] == [
        {"needed": {"label": "spoon", "states": ["clean"], "ingredients": []},
         "used": {"label": "ladle", "states": ["clean"], "ingredients": []}, "score": 0.8235, "measure": "wup"}]
    assert not one(soup, f"MAKE {GOAL} GIVEN k ALLOW SUBSTITUTES ABOVE 0.9 ;").found


def test_show_sources_names_the_files_and_videos_of_each_step_and_what_derived_ones_came_from(soup):
    one(soup, "EXPAND ABOVE 0.8 ;")
    shown = one(soup, f'SHOW SOURCES OF MAKE "bowl" (contains {{soup}}) GIVEN k + {{ "spoon" (clean) }} '
                      f"WITH EXPANSION ;")
    text = shown.to_text()
    assert text.startswith("SHOW SOURCES OF MAKE") and "annotated in soup.txt (video https://example.org/soup.mp4)" \
        in text
    steps = shown.to_json()["steps"]
    assert [step["sources"] for step in steps] == [[{"file": "soup.txt", "videos": ["https://example.org/soup.mp4"]}]] * 2
    assert all(step["derived"] is None for step in steps)
    derived = one(soup, f"SHOW SOURCES OF MAKE {GOAL} GIVEN k WITH EXPANSION ;")
    step = derived.to_json()["steps"][0]
    assert step["derived"]["substitution"]["substitute"] == "ladle" and step["sources"][0]["file"] == "soup.txt"
    assert "derived by spoon -> ladle (wup 0.82) from: stir" in derived.to_text()
    missing = one(soup, f"SHOW SOURCES OF MAKE {GOAL} GIVEN k ;")
    assert not missing.to_json()["found"] and "not found" in missing.to_text()


@pytest.mark.parametrize("text, words", [
    (f"MAKE {GOAL} GIVEN k ALLOW SUBSTITUTES ABOVE 1.5 ;", "q.fql:1:38: a similarity threshold"),
    ("EXPAND ABOVE 0 ;", "q.fql:1:1: a similarity threshold is above 0 and at most 1, not 0"),
])
def test_a_threshold_out_of_range_is_a_one_line_error_at_its_span(soup, text, words):
    with pytest.raises(CompileError) as caught:
        soup.run(text, "q.fql")
    assert str(caught.value).startswith(words)


def test_expand_with_a_misspelt_clause_names_what_may_come(soup):
    with pytest.raises(QuerySyntaxError, match=r"expected `ABOVE` or `;` after `EXPAND`, found `ABOV`"):
        soup.run("EXPAND ABOV 0.9 ;", "q.fql")


def test_on_foon111_a_kitchen_without_spoon_but_with_ladle_makes_miso_soup_by_a_substitution():
    session = Session(open_dataset("foon-111"))
    session.run('KITCHEN k = kitchen - { "spoon", "fork" } ;')
    assert any(node.label == "ladle" for node in session.runtime.bindings.kitchens["k"].nodes)
    assert not one(session, 'MAKE "miso soup" GIVEN k ;').found
    made = one(session, 'MAKE "miso soup" GIVEN k ALLOW SUBSTITUTES ;')
    assert made.found
    assert [(str(s.needed), str(s.used), round(s.score, 2)) for s in made.substitutions] == [
        ("spoon", "ladle", 0.82)]
    validate_task_tree(made.task_tree, session.runtime.bindings.kitchens["k"].nodes
                       | {s.needed for s in made.substitutions})
    assert '"ladle" for "spoon" (wup 0.82)' in made.to_text()
    assert made.to_json()["substitutions"][0]["used"]["label"] == "ladle"
