"""The stages of FoonQL: compile reads only its QueryContext (no store, no file); execute does the I/O."""

from __future__ import annotations

import pytest

from foonql.errors import ExecuteError
from foonql.kb import default_kb
from foonql.motion import default_library
from foonql.query import Session, parse_query
from foonql.query.compile import compile
from foonql.query.context import Bindings, QueryContext
from foonql.query.execute import execute
from foonql.query.statements import BY_OPERATION, BY_SYNTAX, STATEMENTS

SCRIPT = '''
LOAD "nowhere/at/all.txt" ;
KITCHEN home = kitchen + { "knife" } - { "bread" (sliced) } ;
KITCHEN pantry FROM "no-such-pantry.txt" ;
COSTS fast = { pour = 2, chop = 0.5 } ;
COSTS measured FROM "no-such-costs.json" ;
MAKE "chopped tomato" GIVEN kitchen + { "tomato" (whole) } USING paper AT LEVEL 2 ;
MAKE "sandwich" GIVEN kitchen COSTS FROM "no-such-costs.json" ;
SHOW UNITS WHERE motion = "pour" AND NOT input HAS "bread" (sliced) LIMIT 3 ;
SHOW STATES WHERE label LIKE "%ed" ;
CENTRALITY katz OF objects TOP 5 PLOT "out/c.png" ;
FREQUENCY OF motions TOP 3 ;
PROJECTION AT LEVEL 2 TO "out/p" ;
EXPORT TURTLE TO "out/kb.ttl" ;
STATS ;
SPARQL """SELECT ?s WHERE { ?s ?p ?o } LIMIT 1""" ;
GENERATE MOTION "pour" AT 1 (x = 1, y = 0.5), AT 490 (x = 0.3, y = 0.3) TO "out/pour.csv" ;
SIMULATE MAKE "water" GIVEN kitchen SEED 3 FRAMES "out/frames" ;
'''


class _Frozen:
    """The views of a knowledge base read in advance: what compile may consult, and nothing else."""

    def __init__(self, views):
        self._values = {name: getattr(views, name)() for name in (
            "vocabulary", "motion_types", "state_labels", "object_labels", "sources", "improbable_unit",
            "default_kitchen")}

    def __getattr__(self, name):
        if name == "fetch_goals":  # a local store's views are its whole network's: nothing to fetch
            return lambda labels, level: None
        if name not in self._values:
            raise AssertionError(f"compile asked the store for {name}")
        return lambda: self._values[name]


def test_every_statement_is_declared_once():
    assert len(BY_OPERATION) == len(STATEMENTS)
    assert set(BY_SYNTAX) == {syntax for kind in STATEMENTS for syntax in kind.syntax}
    assert len(BY_SYNTAX) == sum(len(kind.syntax) for kind in STATEMENTS)


def test_compile_reads_only_its_context(tmp_path):
    """Every statement compiles from views read beforehand, with no store and no file at hand."""
    session = Session(default_kb(), base_dir=tmp_path / "scripts")
    views = _Frozen(session.runtime.views)
    session.kb.close()  # the store is gone: compiling must not need it
    ctx = QueryContext(SCRIPT, Bindings(), views, default_library, tmp_path / "scripts", tmp_path / "written")
    ops = [compile(statement, ctx) for statement in parse_query(SCRIPT).statements]
    kinds = [op.kind for op in ops]
    assert kinds == ["load", "kitchen", "kitchen", "costs", "costs", "make", "make", "show", "show",
                     "centrality", "frequency", "projection", "export", "stats", "sparql", "generate",
                     "simulate"]
    assert ops[0].paths == (tmp_path / "scripts" / "nowhere/at/all.txt",)  # named, not opened
    assert ops[12].path == tmp_path / "written" / "out/kb.ttl"  # outputs where the context says
    assert not (tmp_path / "written").exists()


def test_execute_opens_the_files_compile_named(tmp_path):
    session = Session(base_dir=tmp_path)
    runtime = session.runtime
    text = 'KITCHEN pantry FROM "pantry.txt" ;'
    op = compile(parse_query(text).statements[0], runtime.context(text))
    (tmp_path / "pantry.txt").write_text("O\tknife\t1\nS\tclean\n", encoding="utf-8")
    result = execute(op, runtime, text)
    assert [str(node) for node in result.nodes] == ["knife (clean)"]
    (tmp_path / "pantry.txt").unlink()
    with pytest.raises(ExecuteError, match="no such file or folder: `pantry.txt`"):
        execute(op, runtime, text)
