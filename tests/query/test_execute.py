"""Running FoonQL statements through a Session: results, JSON shapes, caching, errors."""

from __future__ import annotations

import json

import pytest

from foonql import kb as knowledge
from foonql.analysis import centrality, frequency
from foonql.errors import CompileError, ExecuteError
from foonql.model import validate_task_tree
from foonql.query import views
from foonql.query.session import Session
from foonql.query.statements.costs import DEFAULT_COSTS

OBJECT_KEYS = ["label", "states", "ingredients"]


@pytest.fixture(scope="module")
def session() -> Session:
    """A read-only session on the embedded recipes; tests here do not change it."""
    return Session()


def one(session: Session, text: str):
    result, = session.run(text, "q.fql")
    json.dumps(result.to_json())  # every result is JSON-ready
    assert result.to_text()
    return result


def test_make_found_json(session):
    result = one(session, 'MAKE "chopped tomato" GIVEN kitchen ;')
    data = result.to_json()
    assert list(data)[:2] == ["kind", "line"] and data["kind"] == "make"
    assert data["goal"] == {"label": "tomato", "states": ["chopped", "on [cutting board]"], "ingredients": []}
    assert (data["kitchen"], data["found"], data["strategy"], data["cost"], data["steps"]) == (
        "kitchen", True, "optimal", 3.0, 3)
    assert [unit["motion"] for unit in data["units"]] == ["pick-and-place", "slice", "chop"]
    for unit in data["units"]:
        assert list(unit) == ["motion", "inputs", "outputs"]
        assert all(list(item) == OBJECT_KEYS for item in unit["inputs"] + unit["outputs"])
    assert "missing" not in data
    validate_task_tree(result.task_tree)
    assert result.found and result.missing == () and result.additions == ()


def test_make_found_text(session):
    lines = one(session, 'MAKE "chopped tomato" GIVEN kitchen ;').to_text().splitlines()
    assert lines == [
        'MAKE "tomato" (chopped, on [cutting board]) GIVEN kitchen USING optimal: found, 3 steps, cost 3, '
        "proven optimal",
        "  1. pick-and-place tomato (whole) onto cutting board -> tomato (whole, on [cutting board]), "
        "cutting board (contains {tomato})",
        "  2. slice tomato (whole, on [cutting board]) on cutting board with knife -> "
        "tomato (sliced, on [cutting board])",
        "  3. chop tomato (sliced, on [cutting board]) on cutting board with knife -> "
        "tomato (chopped, on [cutting board])",
    ]


def test_make_not_found(session):
    result = one(session, 'MAKE "greek salad" GIVEN kitchen - { "knife" } USING paper ;')
    data = result.to_json()
    assert data["found"] is False and data["units"] == [] and data["cost"] is None
    assert data["kitchen"] == 'kitchen - { "knife" }'
    assert data["missing"] == [{"label": "knife", "states": ["clean"], "ingredients": []}]
    assert data["additions"] == data["missing"]
    assert "knife (clean)" in data["reason"]
    assert result.task_tree is None and [str(n) for n in result.missing] == ["knife (clean)"]
    assert result.to_text().splitlines()[1:] == [  # objects in FoonQL notation, which pastes back
        '  missing: "knife" (clean)',
        '  adding "knife" (clean) to the kitchen would make it:',
        '    MAKE "greek salad" (contains {black olive, cucumber, feta cheese, olive oil, onion, oregano, salt, '
        'tomato}, in [bowl]) GIVEN (kitchen - { "knife" }) + { "knife" (clean) } ;']
    retry, = Session().run(result.retry())
    assert retry.found


def test_both_strategies_give_executable_trees(session):
    for goal in ("sandwich", "fried rice", "pancakes", "lemonade", "hot chocolate"):
        paper, optimal = session.run(f'MAKE "{goal}" GIVEN kitchen USING paper ;'
                                     f'MAKE "{goal}" GIVEN kitchen USING optimal ;')
        for result in (paper, optimal):
            validate_task_tree(result.task_tree)
        assert optimal.task_tree.cost <= paper.task_tree.cost
        assert optimal.task_tree.proven_optimal


def test_levels(session):
    result = one(session, 'MAKE "tomato" (sliced, in [bowl]) GIVEN kitchen AT LEVEL 1 ;')
    # at level 1 every tomato is the kitchen's whole tomato: nothing to do
    assert result.found and len(result.task_tree) == 0 and result.to_json()["level"] == 1


def test_index_is_built_once_per_store_change(tmp_path):
    session = Session(base_dir=tmp_path)
    workspace = session.runtime.views
    session.run('MAKE "water" GIVEN kitchen ; MAKE "sandwich" GIVEN kitchen USING paper ;')
    index, vocabulary = workspace.index(3), workspace.vocabulary()
    retriever = workspace.retriever(3, workspace.default_kitchen(), DEFAULT_COSTS, None)
    session.run('MAKE "sandwich" GIVEN kitchen ; SHOW UNITS LIMIT 1 ;')
    assert workspace.index(3) is index and workspace.vocabulary() is vocabulary
    assert workspace.retriever(3, workspace.default_kitchen(), DEFAULT_COSTS, None) is retriever
    (tmp_path / "toast.txt").write_text("O\tbread\t1\nS\tsliced\nM\ttoast\nO\ttoast\t0\t!\nS\tcrisp\n//\n",
                                        encoding="utf-8")
    load, make = session.run('LOAD "toast.txt" ; MAKE "toast" GIVEN kitchen ;')
    assert load.to_json()["units_added"] == 1 and load.to_json()["units"] == 168
    assert workspace.index(3) is not index and len(workspace.index(3)) == 168
    assert make.found and [u.motion.motion_type for u in make.task_tree.units] == ["toast"]


def test_kitchens_are_kept_by_the_session(tmp_path):
    session = Session(base_dir=tmp_path)
    kitchen, = session.run('KITCHEN Mine = { "bread" (sliced), "nonesuch" } ;')
    assert session.kitchens == ("kitchen", "mine")
    assert kitchen.to_json()["size"] == 2
    assert kitchen.to_json()["unknown"] == [{"label": "nonesuch", "states": [], "ingredients": []}]
    assert kitchen.to_text() == 'KITCHEN mine: 2 object nodes; 1 not in the knowledge base: "nonesuch"'


def test_show_units(session):
    result = one(session, 'SHOW UNITS WHERE motion = "pour" AND input HAS "bowl" LIMIT 3 ;')
    data = result.to_json()
    assert (data["what"], data["count"], data["matched"]) == ("units", 3, 21)
    assert all(row["motion"] == "pour" and row["sources"] for row in data["rows"])
    assert all(any(item["label"] == "bowl" for item in row["inputs"]) for row in data["rows"])
    assert result.to_text().splitlines()[1] == (
        "  1. pour white rice (cooked, in [spoon]) from spoon into bowl -> bowl (contains {white rice}), "
        "white rice (cooked, in [bowl])  [boiled_rice.txt]")


def test_show_labels(session):
    assert one(session, 'SHOW OBJECTS WHERE label LIKE "tom%" ;').rows == ("tomato", "tomato salad", "tomato sauce")
    motions = one(session, "SHOW MOTIONS ;")
    assert motions.count == 30 and list(motions.rows) == sorted(motions.rows)
    states = one(session, 'SHOW STATES WHERE label = "CHOPPED" OR label LIKE "slic_d" ;')
    assert states.rows == ("chopped", "sliced")


def test_analysis_statements_give_what_foonql_analysis_gives(session):
    cent = one(session, "CENTRALITY katz OF objects TOP 4 BOTTOM 2 ;")
    assert list(cent.rows) == centrality(session.kb, "katz", 1, 4, 2)
    assert cent.to_json()["rows"][0] == {"rank": 1, "name": "bowl", "object": "bowl", "kind": "utensil",
                                         "score": pytest.approx(0.2904, abs=1e-4)}
    freq = one(session, "FREQUENCY OF states TOP 3 BOTTOM 2 ;")
    every = frequency(session.kb, "states", None)
    assert list(freq.rows) == every[:3] + every[-2:]
    assert freq.to_json()["rows"][0] == {"label": every[0][0], "units": every[0][1]}
    proj = one(session, "PROJECTION ;").to_json()
    assert (proj["level"], proj["objects"], proj["files"]) == (1, 99, [])


def test_files_written_relative_to_the_base_folder(tmp_path):
    session = Session(base_dir=tmp_path)
    results = session.run('''
        CENTRALITY degree OF objects TOP 3 PLOT "out/c.png" ;
        FREQUENCY OF motions PLOT "out/f.svg" ;
        PROJECTION AT LEVEL 2 TO "out/p" ;
        EXPORT TURTLE TO "out/kb.ttl" ;
        EXPORT FOON TO "out/kb.txt" ;
        GENERATE MOTION "pour" AT 1 (x = 1, y = 0.5), AT 490 (x = 0.3, y = 0.3) TO "out/pour.csv" PLOT "out/pour.png" ;
    ''')
    out = tmp_path / "out"
    assert {path.name for path in out.iterdir()} == {
        "c.png", "f.svg", "p.npz", "p.nodes.csv", "kb.ttl", "kb.txt", "pour.csv", "pour.png"}
    assert results[2].to_json()["files"] == [str(out / "p.npz"), str(out / "p.nodes.csv")]
    assert (out / "pour.csv").read_text().splitlines()[0] == "t,x,y,z,phi,theta,psi"
    generated = results[-1].to_json()
    assert generated["motion"] == "pour" and generated["length"] == 500
    assert generated["constraint_error"] < 1e-3 and generated["csv"] == str(out / "pour.csv")
    reloaded = knowledge.open_kb()
    knowledge.load(reloaded, [out / "kb.ttl"], show_progress=False)
    assert reloaded.unit_count() == 167


def test_stats_and_sparql(session):
    assert one(session, "STATS ;").counts == knowledge.stats(session.kb)
    select = one(session, 'SPARQL """SELECT (COUNT(*) AS ?n) WHERE { ?u a foon:FunctionalUnit }""" ;')
    assert select.to_json() == {"kind": "sparql", "line": 1, "columns": ["n"], "count": 1, "rows": [{"n": 167}]}
    assert one(session, 'SPARQL "ASK { ?u a foon:FunctionalUnit }" ;').to_json()["boolean"] is True
    built = one(session, 'SPARQL "CONSTRUCT { ?u a foon:FunctionalUnit } WHERE { ?u a foon:FunctionalUnit }" ;')
    assert built.columns == ("subject", "predicate", "object") and built.count == 167


def test_sparql_updates_in_a_writable_session(tmp_path):
    session = Session(writable=True, base_dir=tmp_path)
    before = session.kb.generation
    update, count = session.run('SPARQL "DELETE WHERE { ?u a foon:FunctionalUnit }" ; SHOW UNITS ;')
    assert update.to_json() == {"kind": "sparql", "line": 1, "update": True}
    assert session.kb.generation > before and count.count == 0


def test_asserts(session):
    results = session.run('''MAKE "sandwich" GIVEN kitchen ;
        ASSERT FOUND ; ASSERT NOT FOUND ; ASSERT STEPS = 6 ; ASSERT STEPS != 6 ; ASSERT COST < 6.5 ;
        ASSERT USES MOTION "Spread" ; ASSERT AVOIDS MOTION "spread" ;
        ASSERT USES OBJECT "knife" ; ASSERT USES OBJECT "knife" (dirty) ; ASSERT NOT USES OBJECT "tomato" ;
        SHOW MOTIONS ; ASSERT COUNT = 30 ; ASSERT COUNT >= 31 ;''', "t.fql")
    checks = [(r.passed, r.expected, r.found) for r in results if r.kind == "assert"]
    assert checks == [
        (True, "FOUND", "a task tree of 6 steps"),
        (False, "NOT FOUND", "a task tree of 6 steps"),
        (True, "STEPS = 6", "6 steps"),
        (False, "STEPS != 6", "6 steps"),
        (True, "COST < 6.5", "cost 6"),
        (True, 'USES MOTION "Spread"', 'the task tree uses motion "Spread"'),
        (False, 'NOT USES MOTION "spread"', 'the task tree uses motion "spread"'),
        (True, 'USES OBJECT "knife"', 'the task tree uses "knife"'),
        (False, 'USES OBJECT "knife" (dirty)', 'the task tree does not use "knife" (dirty)'),
        (True, 'NOT USES OBJECT "tomato"', 'the task tree does not use "tomato"'),
        (True, "COUNT = 30", "30 rows"),
        (False, "COUNT >= 31", "30 rows"),
    ]
    failed = next(r for r in results if r.kind == "assert" and not r.passed)
    assert failed.failure() == "t.fql:2:24: assertion failed: expected NOT FOUND, found a task tree of 6 steps"
    assert failed.to_json() == {"kind": "assert", "line": 2, "passed": False, "expected": "NOT FOUND",
                                "found": "a task tree of 6 steps"}


def test_asserts_on_a_tree_not_found(session):
    results = session.run('MAKE "sandwich" GIVEN {} ; ASSERT STEPS < 100 ; ASSERT AVOIDS MOTION "x" ;'
                          'ASSERT NOT FOUND ;')
    assert [r.passed for r in results[1:]] == [False, False, True]
    assert results[1].found.startswith("no task tree (missing: ")


def test_errors_of_the_layers_below_point_at_the_statement(tmp_path):
    (tmp_path / "broken.txt").write_text("O\ttomato\t5\n", encoding="utf-8")
    (tmp_path / "taken").mkdir()
    session = Session(base_dir=tmp_path)
    with pytest.raises(ExecuteError) as caught:
        session.run('STATS ;\nLOAD "broken.txt" ;', "q.fql")
    assert str(caught.value) == (
        "q.fql:2:1: LOAD failed: broken.txt:1:10: expected a motion identifier 0 or 1, found '5'\n"
        '  LOAD "broken.txt" ;\n'
        "  ^^^^^^^^^^^^^^^^^^^")
    with pytest.raises(ExecuteError, match=r"^q.fql:1:1: EXPORT failed: "):
        session.run('EXPORT TURTLE TO "taken" ;', "q.fql")


def test_iter_run_yields_before_an_error():
    session = Session()
    results = session.iter_run('STATS ; MAKE "nonesuch" GIVEN kitchen ;')
    assert next(results).kind == "stats"
    with pytest.raises(Exception, match="no object node of the knowledge base is `nonesuch`"):
        next(results)


@pytest.mark.slow
@pytest.mark.sim
def test_simulate_make(tmp_path):
    session_heard, heard = [], []
    session = Session(base_dir=tmp_path, sim_progress=lambda *step: session_heard.append(step))
    result, check = session.iter_run('SIMULATE MAKE "water" GIVEN kitchen SEED 0 FRAMES "frames" ; ASSERT FOUND ;',
                                     sim_progress=lambda *step: heard.append(step))
    assert [(number, total) for number, total, _ in heard] == [(1, 2), (2, 2)] and not session_heard
    session.run('SIMULATE MAKE "water" GIVEN kitchen SEED 0 ;')  # the session's own callback is back
    assert len(session_heard) == 2
    assert check.passed and result.kind == "simulate" and result.found
    data = result.to_json()
    assert data["steps"] == 2 and len(data["simulation"]["steps"]) == 2
    assert {step["status"] for step in data["simulation"]["steps"]} <= {"done", "failed", "not simulated"}
    assert data["simulation"]["frames"] and (tmp_path / "frames").is_dir()
    assert "simulate water (in [drinking glass]) (seed 0)" in result.to_text()


def motions(result) -> list[str]:
    """The motion types of a MAKE result's task sequence, in order."""
    return [unit.motion.motion_type for unit in result.task_tree.units]


def test_a_cost_table_changes_the_optimal_tree(session):
    cheap, costly = session.run('MAKE "milk" (in [bowl]) GIVEN kitchen ;'
                                'MAKE "milk" (in [bowl]) GIVEN kitchen COSTS { beat = 10 } ;')
    assert (motions(cheap), cheap.task_tree.cost) == (["crack", "beat", "pour"], 3.0)
    assert (motions(costly), costly.task_tree.cost) == (["crack", "sprinkle", "sprinkle", "pour"], 4.0)
    assert costly.task_tree.proven_optimal
    validate_task_tree(costly.task_tree)
    assert costly.to_text().splitlines()[0] == (
        'MAKE "milk" (in [bowl]) GIVEN kitchen USING optimal COSTS { beat = 10 }: found, 4 steps, cost 4, '
        "proven optimal")


def test_paper_trees_are_costed_with_the_table(session):
    default, costly, cheap = session.run('''MAKE "milk" (in [bowl]) GIVEN kitchen USING paper ;
        MAKE "milk" (in [bowl]) GIVEN kitchen USING paper COSTS { beat = 10 } ;
        MAKE "milk" (in [bowl]) GIVEN kitchen USING paper COSTS { crack = 0.5 } ;''')
    assert motions(default) == motions(costly) == motions(cheap) == ["crack", "beat", "pour"]
    assert [r.task_tree.cost for r in (default, costly, cheap)] == [3.0, 12.0, 2.5]
    assert [r.to_json()["cost"] for r in (default, costly, cheap)] == [3.0, 12.0, 2.5]


def test_costs_json_and_text():
    table, make, plain = Session().run('COSTS Fast = { "Pour" = 2, chop = 0.5 } ;'
                                       'MAKE "water" GIVEN kitchen COSTS FAST ; MAKE "water" GIVEN kitchen ;')
    assert table.to_json() == {"kind": "costs", "line": 1, "name": "fast", "by": "motion",
                               "table": {"chop": 0.5, "pour": 2.0}}
    assert table.to_text() == "COSTS fast: chop 0.5, pour 2; other motions 1"
    data = make.to_json()
    assert data["costs"] == {"name": "fast", "by": "motion", "table": {"chop": 0.5, "pour": 2.0}}
    assert data["cost"] == 4.0 and data["steps"] == 2
    assert make.to_text().startswith('MAKE "water" (in [drinking glass]) GIVEN kitchen USING optimal COSTS fast: ')
    assert plain.to_json()["costs"] == {"name": None, "by": "motion", "table": {}}
    assert " COSTS " not in plain.to_text()


def test_equal_cost_tables_share_a_retriever(monkeypatch):
    built = []
    real = views.TaskTreeRetriever
    monkeypatch.setattr(views, "TaskTreeRetriever",
                        lambda *args, **kwargs: built.append(kwargs["cost"]) or real(*args, **kwargs))
    Session().run('''COSTS slow = { pour = 2 } ; MAKE "water" GIVEN kitchen COSTS slow ;
        MAKE "water" GIVEN kitchen COSTS { "Pour" = 2.0 } ; MAKE "sandwich" GIVEN kitchen COSTS slow ;
        MAKE "water" GIVEN kitchen COSTS { pour = 3 } ; MAKE "water" GIVEN kitchen ;''')
    assert built == [{"pour": 2.0}, {"pour": 3.0}, None]


BREAD = """\
O\tdough\t1
S\traw
M\tbake\t0:00\t0:10\tRobot\t{rate}
O\tbread\t0\t!
S\tbaked
//
O\tdough\t1
S\traw
M\tknead\t0:00\t0:05\tRobot\t1
O\tdough\t0
S\tkneaded
//
O\tdough\t1
S\tkneaded
M\tbake\t0:10\t0:20\tHuman\t0.5
O\tbread\t0\t!
S\tbaked
//
"""
"""Bread two ways: baked at once (success rate ``rate``), or kneaded first (rate 1) and then baked (0.5)."""


def bread_session(tmp_path, rate: float) -> Session:
    """A fresh session on the recipes, with BREAD written to ``bread.txt`` in its folder."""
    (tmp_path / "bread.txt").write_text(BREAD.format(rate=rate), encoding="utf-8")
    return Session(base_dir=tmp_path)


def test_costs_by_success_rate(tmp_path):
    session = bread_session(tmp_path, 0.25)
    counted, by_rate, table, paper, water = session.run('''LOAD "bread.txt" ;
        MAKE "bread" (baked) GIVEN kitchen ;
        MAKE "bread" (baked) GIVEN kitchen COSTS BY SUCCESS RATE ;
        COSTS risky = BY SUCCESS RATE ;
        MAKE "bread" (baked) GIVEN kitchen USING paper COSTS risky ;
        MAKE "water" GIVEN kitchen COSTS risky ;''')[1:]
    assert (motions(counted), counted.task_tree.cost) == (["bake"], 1.0)
    assert (motions(by_rate), by_rate.task_tree.cost) == (["knead", "bake"], 1 / 1 + 1 / 0.5)
    assert (motions(paper), paper.task_tree.cost) == (["bake"], 1 / 0.25)
    assert water.task_tree.cost == 2.0  # the recipes give no success rate: 1 per unit
    assert by_rate.to_json()["costs"] == {"name": "BY SUCCESS RATE", "by": "success rate", "table": {}}
    assert table.to_text() == "COSTS risky: 1 / success rate per unit (1 without one)"


@pytest.mark.parametrize("rate", [0, 1.5])
def test_success_rates_must_be_probabilities(tmp_path, rate):
    session = bread_session(tmp_path, rate)
    with pytest.raises(CompileError) as caught:
        session.run('LOAD "bread.txt" ;\nMAKE "bread" (baked) GIVEN kitchen COSTS BY SUCCESS RATE ;', "q.fql")
    assert str(caught.value).startswith(
        f"q.fql:2:42: BY SUCCESS RATE needs success rates in (0, 1]; the bake unit of bread.txt has {rate:g}\n")
    # a table named before the LOAD is checked again where it is used
    session = bread_session(tmp_path, rate)
    with pytest.raises(CompileError, match=r"^q.fql:3:42: BY SUCCESS RATE needs success rates in \(0, 1\]"):
        session.run('COSTS risky = BY SUCCESS RATE ;\nLOAD "bread.txt" ;\n'
                    'MAKE "bread" (baked) GIVEN kitchen COSTS risky ;', "q.fql")
