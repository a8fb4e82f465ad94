"""Compiling FoonQL statements: resolved plans, and errors that point at the text."""

from __future__ import annotations

import json

import pytest

from foonql.errors import CompileError, ExecuteError, UnknownObjectError
from foonql.kb import default_kb
from foonql.model import ObjectNode, State
from foonql.formats import read_kitchen
from foonql.query import Session, parse_query
from foonql.query.compile import compile
from foonql.query.context import Runtime
from foonql.query.execute import execute
from foonql.query.resolve import object_node
from foonql.query.statements import Operation
from foonql.query.statements.costs import DEFAULT_COSTS, success_rate_cost
from foonql.query.statements.make import MakeOp
from foonql.rdf.sparql_kind import sparql_is_update


@pytest.fixture(scope="module")
def kb():
    return default_kb()


@pytest.fixture
def workspace(kb, tmp_path) -> Runtime:
    return Session(kb, base_dir=tmp_path).runtime


def compile_all(workspace: Runtime, text: str, source: str = "q.fql") -> list[Operation]:
    """Compile each statement, running it as a session would (kitchens and results are needed later)."""
    ops = []
    for statement in parse_query(text, source).statements:
        op = compile(statement, workspace.context(text))
        execute(op, workspace, text)
        ops.append(op)
    return ops


def error_of(workspace: Runtime, text: str, kind=CompileError) -> str:
    with pytest.raises(kind) as caught:
        compile_all(workspace, text)
    return str(caught.value)


def test_make_defaults_and_names(workspace):
    op, = compile_all(workspace, 'MAKE "chopped tomato" GIVEN kitchen ;')
    assert isinstance(op, MakeOp)
    assert (op.strategy, op.level, op.kitchen.name, op.written) == ("optimal", 3, "kitchen", '"chopped tomato"')
    assert str(op.goal) == "tomato (chopped, on [cutting board])"
    assert op.kitchen.nodes == workspace.views.default_kitchen() and len(op.kitchen.nodes) == 100


def test_make_options_and_expression_names(workspace):
    op, = compile_all(workspace, 'MAKE "tomato" (sliced, in [bowl])  GIVEN kitchen -\n  { "knife" }  USING paper AT LEVEL 2 ;')
    assert (op.strategy, op.level) == ("paper", 2)
    assert op.kitchen.name == 'kitchen - { "knife" }'
    assert not any(node.label == "knife" for node in op.kitchen.nodes)
    assert len(op.kitchen.nodes) == 99


def test_object_literals_become_nodes():
    literal = parse_query('MAKE "Sandwich" (contains {"Peanut Butter", jelly}, on [plate]) GIVEN kitchen;') \
        .statements[0].goal
    assert object_node(literal) == ObjectNode("sandwich", (
        State("contains", frozenset({"peanut butter", "jelly"})), State("on", related="plate")))


def test_kitchen_algebra(workspace):
    ops = compile_all(workspace, '''
        KITCHEN a = { "tomato" (whole), "knife" (clean), "bowl" (empty) } ;
        KITCHEN b = a - { "knife" } + { "spoon" (clean) } ;
        KITCHEN c = a - b ;
        KITCHEN d = kitchen - { "shaker" (contains {salt}) } ;
        KITCHEN e = (a - { "tomato" }) + (b - a) ;
    ''')
    names = {op.name: {str(node) for node in op.kitchen.nodes} for op in ops}
    assert names["b"] == {"tomato (whole)", "bowl (empty)", "spoon (clean)"}
    assert names["c"] == {"knife (clean)"}
    assert "shaker (contains {salt})" not in names["d"] and "shaker (contains {oregano})" in names["d"]
    assert len(names["d"]) == 99
    assert names["e"] == {"knife (clean)", "bowl (empty)", "spoon (clean)"}
    assert workspace.bindings.kitchens.keys() == {"a", "b", "c", "d", "e"}


def test_kitchen_items_unknown_to_the_kb_are_kept_and_listed(workspace):
    op, = compile_all(workspace, 'KITCHEN k = { "tomato" (whole), "unobtainium" (shiny) } ;')
    assert len(op.kitchen.nodes) == 2
    assert [str(node) for node in op.kitchen.unknown] == ["unobtainium (shiny)"]


def test_kitchen_names_ignore_case(workspace):
    ops = compile_all(workspace, 'KITCHEN Home = { "tomato" (whole) } ; MAKE "tomato" (whole) GIVEN HOME ;')
    assert ops[1].kitchen.nodes == ops[0].kitchen.nodes


def test_unknown_kitchen(workspace):
    assert error_of(workspace, 'KITCHEN home = {} ;\nMAKE "water" GIVEN hom ;') == (
        "q.fql:2:20: unknown kitchen `hom`; did you mean `home`?\n"
        '  MAKE "water" GIVEN hom ;\n'
        "                     ^^^")
    assert error_of(workspace, 'KITCHEN k = zzz ;').startswith(
        "q.fql:1:13: unknown kitchen `zzz`; known: kitchen")


def test_unknown_and_ambiguous_goals(workspace):
    message = error_of(workspace, 'MAKE "tomato" GIVEN kitchen ;', UnknownObjectError)
    assert message.startswith("q.fql:1:6: `tomato` is ambiguous: it names 6 object nodes; nearest known: "
                              '"tomato" (chopped, in [bowl]), ')  # FoonQL: each candidate pastes back
    assert message.endswith('\n  MAKE "tomato" GIVEN kitchen ;\n       ^^^^^^^^')
    message = error_of(workspace, 'MAKE "pizza" (baked) GIVEN kitchen ;', UnknownObjectError)
    assert message.startswith('q.fql:1:6: no object node of the knowledge base is `"pizza" (baked)`')


def test_kitchen_files(workspace, tmp_path):
    (tmp_path / "k.txt").write_text("# comment\nO\ttomato\t1\nS\twhole\n//\nO\tsalt\t0\nS\tgranulated\n"
                                    "S\tin\t[shaker]\n", encoding="utf-8")
    (tmp_path / "k.json").write_text(json.dumps({"objects": [
        {"label": "jar", "states": [{"label": "contains", "ingredients": ["jelly"]}]}]}), encoding="utf-8")
    assert {str(n) for n in read_kitchen(tmp_path / "k.txt")} == {
        "tomato (whole)", "salt (granulated, in [shaker])"}
    ops = compile_all(workspace, 'KITCHEN a FROM "k.txt" ; KITCHEN b FROM "k.json" ;')
    assert ops[1].path == tmp_path / "k.json"  # compiling names the file; running reads it
    kitchen = workspace.bindings.kitchens["b"]
    assert {str(n) for n in kitchen.nodes} == {"jar (contains {jelly})"}
    assert kitchen.unknown == ()


@pytest.mark.parametrize(("content", "message"), [
    ("O\ttomato\t1\nS\twhole\nM\tchop\n", "k.txt:3:1: a kitchen file holds object lines (O, S), not motion lines"),
    ("O\ttomato\t7\n", "k.txt:1:10: expected a motion identifier 0 or 1, found '7'"),
    ("S\twhole\n", "k.txt:1:1: expected an object line (O) before the state line 'S'"),
])
def test_bad_kitchen_files(workspace, tmp_path, content, message):
    (tmp_path / "k.txt").write_text(content, encoding="utf-8")
    assert error_of(workspace, 'KITCHEN a FROM "k.txt" ;', ExecuteError) == (
        f"q.fql:1:1: cannot read the kitchen file: {message}\n"
        '  KITCHEN a FROM "k.txt" ;\n'
        "  ^^^^^^^^^^^^^^^^^^^^^^^^")


def test_bad_json_kitchen_file(workspace, tmp_path):
    (tmp_path / "k.json").write_text('[{"label": 3}]', encoding="utf-8")
    assert "k.json: $.units[0].inputs[0].label: expected" in error_of(
        workspace, 'KITCHEN a FROM "k.json" ;', ExecuteError)
    (tmp_path / "k.json").write_text('[{"label": ', encoding="utf-8")
    assert "cannot read the kitchen file: k.json:1:12: invalid JSON" in error_of(
        workspace, 'KITCHEN a FROM "k.json" ;', ExecuteError)


def test_missing_files(workspace):
    """Compiling opens no file: a missing one is found when the statement runs."""
    assert error_of(workspace, 'LOAD "a.txt", "nowhere.txt" ;', ExecuteError).startswith(
        "q.fql:1:1: no such file or folder: `a.txt`")
    assert error_of(workspace, 'KITCHEN k FROM "nowhere.txt" ;', ExecuteError).startswith(
        "q.fql:1:1: no such file or folder: `nowhere.txt`")


def test_paths_start_from_the_base_folder(workspace, tmp_path):
    op, = compile_all(workspace, 'PROJECTION TO "out/p" ;')
    assert op.path == tmp_path / "out" / "p"


@pytest.mark.parametrize("update", [
    "INSERT DATA { <urn:a> <urn:b> <urn:c> }",
    "DELETE WHERE { ?s ?p ?o }",
    "DELETE { ?s ?p ?o } INSERT { ?s ?p 1 } WHERE { ?s ?p ?o }",
    "LOAD <http://example.org/x.ttl>",
    "CLEAR ALL", "DROP ALL", "CREATE GRAPH <urn:g>",
    "ADD DEFAULT TO <urn:g>", "MOVE <urn:g> TO DEFAULT", "COPY DEFAULT TO <urn:g>",
    "prefix x: <urn:x#> insert data { x:a x:b x:c }",
])
def test_updates_are_detected_and_refused(workspace, update):
    assert sparql_is_update(update) is True
    from foonql.query import quote_string

    text = f"SPARQL {quote_string(update)} ;"
    assert error_of(workspace, text).startswith(
        "q.fql:1:1: this SPARQL text is an update, and the session is read-only")


@pytest.mark.parametrize("query", [
    "SELECT * WHERE { ?s ?p 'DROP ALL' }",
    "SELECT * WHERE { ?s ?p \"INSERT DATA { }\" }",
    "ASK { ?s ?p ?o }",
    "CONSTRUCT { ?s ?p ?o } WHERE { ?s ?p ?o } LIMIT 1",
    "DESCRIBE <urn:x>",
    "# DROP ALL\nSELECT * WHERE { ?s ?p ?o } LIMIT 1",
])
def test_queries_are_not_updates(query):
    assert sparql_is_update(query) is False


@pytest.mark.parametrize("text", ["SELECT * WHERE { ?s ?p ?o } ; DROP ALL", "DROP", "hello", "", " PREFIX x: <urn:x#>"])
def test_neither_query_nor_update(workspace, text):
    assert sparql_is_update(text) is None
    from foonql.query import quote_string

    assert "the text is neither a SPARQL query nor a SPARQL update" in error_of(
        workspace, f"SPARQL {quote_string(text)} ;")


def test_writable_workspace_accepts_updates(kb):
    writable = Session(kb, writable=True).runtime
    op = compile(parse_query('SPARQL "CLEAR ALL" ;').statements[0], writable.context('SPARQL "CLEAR ALL" ;'))
    assert op.update is True


@pytest.mark.parametrize(("text", "message"), [
    ('GENERATE MOTION "pour" AT 1 (x = 1, yy = 2) ;',
     "q.fql:1:37: unknown degree `yy`; the degrees are x, y, z, phi, theta, psi; did you mean `y`?"),
    ('GENERATE MOTION "pour" AT 1 (x = 1, x = 2) ;', "q.fql:1:37: `x` is given twice at time step 1"),
    ('GENERATE MOTION "pour" AT 0 (x = 1) ;', "q.fql:1:27: time step 0 is outside 1..500 (the pour model's length)"),
    ('GENERATE MOTION "pour" AT 1 (x = 1) LAMBDA 0 ;', "q.fql:1:1: LAMBDA must be greater than 0, got 0"),
    ('GENERATE MOTION "pour" AT 1 (phi = 4) ;', "q.fql:1:1: Expected phi at t=1 inside (-pi, pi) rad, got 4.0."),
    ('GENERATE MOTION "crack" AT 1 (x = 1) ;', "q.fql:1:1: No motion model for 'crack'; the library has "),
    ('GENERATE MOTION "pour" AT 1 (x = 1) PLOT "p.jpg" ;',
     "q.fql:1:1: Expected a figure file ending in .png or .svg"),
    ('FREQUENCY OF motions AT LEVEL 3 ;', "q.fql:1:1: FREQUENCY counts labels (level 1); AT LEVEL 3 does not apply"),
    ('CENTRALITY katz OF objects PLOT "c.pdf" ;', "q.fql:1:1: Expected a figure file ending in .png or .svg"),
    ('ASSERT FOUND ;', "q.fql:1:1: ASSERT checks the result of the statement before it, and there is none"),
    ('STATS ; ASSERT STEPS < 3 ;', "q.fql:1:9: this ASSERT checks a task tree, but the statement before is stats"),
    ('MAKE "water" GIVEN kitchen ; ASSERT COUNT = 1 ;',
     "q.fql:1:30: ASSERT COUNT checks the rows of show, centrality, frequency, sparql, but the statement "
     "before is make"),
])
def test_option_errors(workspace, text, message):
    assert error_of(workspace, text).startswith(message)


def test_generate_compiles_constraints(workspace):
    op, = compile_all(workspace, 'GENERATE MOTION "Slice" AT 1 (z = 0.25), AT 500 (x = 0.5, Y = 0.1) TO "s.csv" ;')
    assert op.motion == "chop" and op.lam == 1e-6
    assert op.constraints == {1: {"z": 0.25}, 500: {"x": 0.5, "y": 0.1}}
    assert op.path == workspace.base_dir / "s.csv"


def test_asserts_check_the_statement_before_the_asserts(workspace):
    ops = compile_all(workspace, 'SHOW MOTIONS ; ASSERT COUNT = 30 ; ASSERT COUNT > 1 ;')
    assert ops[1].subject is ops[2].subject
    assert ops[1].subject.kind == "show"


def test_show_conditions_compile_to_predicates(workspace, kb):
    op, = compile_all(workspace, 'SHOW UNITS WHERE NOT (motion LIKE "p_ur" OR state = "Chopped") ;')
    units = kb.network().units
    expected = [u for u in units if u.motion.motion_type != "pour"
                and not any(s.label == "chopped" for n in (*u.input_nodes, *u.output_nodes) for s in n.states)]
    assert [u for u in units if op.test(u)] == expected


def test_cost_tables_named_copied_and_written_in_place(workspace):
    ops = compile_all(workspace, '''
        COSTS Fast = { "Pour" = 2, chop = 0.5, "pick-and-place" = 0 } ;
        COSTS same = FAST ;
        MAKE "water" GIVEN kitchen COSTS fast ;
        MAKE "water" GIVEN kitchen COSTS same ;
        MAKE "water" GIVEN kitchen COSTS { pour = 3 } ;
        MAKE "water" GIVEN kitchen ;
    ''')
    fast, same, by_fast, by_same, in_place, default = (op.costs for op in ops)
    assert fast.motions == (("chop", 0.5), ("pick-and-place", 0.0), ("pour", 2.0))
    assert (fast.name, same.name, by_fast.name, by_same.name) == ("fast", "same", "fast", "same")
    assert same == fast == by_same and not same.by_success_rate
    assert workspace.bindings.cost_tables.keys() == {"fast", "same"}
    assert (in_place.name, in_place.motions) == ("{ pour = 3 }", (("pour", 3.0),))
    assert default is DEFAULT_COSTS and default.spec() is None


def test_cost_tables_from_a_file_and_by_success_rate(workspace, tmp_path):
    (tmp_path / "costs.json").write_text('{"Pour": 2, "chop": 0.5}', encoding="utf-8")
    text = '''
        COSTS measured FROM "costs.json" ;
        MAKE "water" GIVEN kitchen COSTS FROM "costs.json" ;
        MAKE "water" GIVEN kitchen COSTS BY SUCCESS RATE ;
    '''
    ops = compile_all(workspace, text)
    assert ops[1].costs.path == tmp_path / "costs.json"  # read when the statement runs
    named = workspace.bindings.cost_tables["measured"]
    in_place = execute(ops[1], workspace, text).costs
    rates = ops[2].costs
    assert named == in_place and named.motions == (("chop", 0.5), ("pour", 2.0))
    assert (named.name, in_place.name, rates.name) == ("measured", 'FROM "costs.json"', "BY SUCCESS RATE")
    assert rates.by_success_rate and rates.spec() is success_rate_cost


@pytest.mark.parametrize(("text", "message"), [
    ('MAKE "water" GIVEN kitchen\n  COSTS { pour = 1, "brea" = 2 } ;',
     "q.fql:2:21: unknown motion type `brea`; nearest known: brew, beat, spread"),
    ('COSTS fast = { bake = 2 } ;', "q.fql:1:16: unknown motion type `bake`; none is close (SHOW MOTIONS lists them)"),
    ('STATS ;\nCOSTS fast = { pour = -1 } ;', "q.fql:2:16: the cost of `pour` must be a number >= 0, got -1"),
    ('COSTS fast = { pour = 1, "Pour" = 2 } ;', "q.fql:1:26: `Pour` is given twice"),
    ('COSTS fast = { pour = 2 } ;\nMAKE "water" GIVEN kitchen COSTS fsat ;',
     "q.fql:2:34: unknown cost table `fsat`; did you mean `fast`?"),
    ('KITCHEN fast = {} ;\nMAKE "water" GIVEN kitchen COSTS fast ;',  # kitchens are not cost tables
     "q.fql:2:34: unknown cost table `fast`; known: none"),
])
def test_cost_table_errors(workspace, text, message):
    assert error_of(workspace, text).startswith(message + "\n")


def test_cost_table_errors_quote_the_line(workspace):
    assert error_of(workspace, 'COSTS fast = { pour = 1, chop = -0.5 } ;') == (
        "q.fql:1:26: the cost of `chop` must be a number >= 0, got -0.5\n"
        "  COSTS fast = { pour = 1, chop = -0.5 } ;\n"
        "                           ^^^^^^^^^^^")


@pytest.mark.parametrize(("content", "message"), [
    (None, "no such file or folder: `c.json`"),
    ('{"pour": ', "cannot read the cost file: c.json:1:10: invalid JSON: Expecting value"),
    ('[["pour", 2]]', "cannot read the cost file: c.json:1:1: a cost file holds a JSON object of motion type -> cost"),
    ('{"pour": "2"}', 'c.json: the cost of `pour` must be a number >= 0, got "2"'),
    ('{"pour": true}', "c.json: the cost of `pour` must be a number >= 0, got true"),
    ('{"pour": -1}', "c.json: the cost of `pour` must be a number >= 0, got -1"),
    ('{"Pour": 1, "pour": 2}', "c.json: `pour` is given twice"),
    ('{"pur": 1}', "c.json: unknown motion type `pur`; nearest known: pour"),
])
def test_bad_cost_files(workspace, tmp_path, content, message):
    if content is not None:
        (tmp_path / "c.json").write_text(content, encoding="utf-8")
    assert error_of(workspace, 'STATS ;\nCOSTS c FROM "c.json" ;', ExecuteError) == (
        f"q.fql:2:9: {message}\n"
        '  COSTS c FROM "c.json" ;\n'
        "          ^^^^^^^^^^^^^")
    assert error_of(workspace, 'MAKE "water" GIVEN kitchen COSTS FROM "c.json" ;', ExecuteError).startswith(
        f"q.fql:1:34: {message}\n")
