"""``foonql run``, ``foonql test`` and ``foonql simulate`` on small scripts."""

from __future__ import annotations

import io
import json
from pathlib import Path

import pytest

from foonql.cli import main
from foonql.query import quote_string

RECIPES = Path(__file__).resolve().parents[2] / "recipes"


def script(tmp_path: Path, text: str, name: str = "q.fql") -> str:
    path = tmp_path / name
    path.write_text(text, encoding="utf-8")
    return str(path)


def test_run_text(tmp_path, capsys):
    path = script(tmp_path, 'MAKE "water" GIVEN kitchen ;\nSHOW MOTIONS LIMIT 2 ;\n')
    assert main(["run", path]) == 0
    out = capsys.readouterr().out
    assert out == (
        'MAKE "water" (in [drinking glass]) GIVEN kitchen USING optimal: found, 2 steps, cost 2, proven optimal\n'
        "  1. pour water (in [bottle]) from bottle into pitcher -> pitcher (contains {water}), water (in [pitcher])\n"
        "  2. pour water (in [pitcher]) from pitcher into drinking glass -> drinking glass (contains {water}), "
        "water (in [drinking glass])\n"
        "\n"
        "SHOW MOTIONS: 2 of 30\n"
        "  attach\n"
        "  beat\n")


def test_run_json_one_object_per_line(tmp_path, capsys):
    path = script(tmp_path, 'STATS ; MAKE "sandwich" GIVEN kitchen USING paper ; ASSERT FOUND ;\n'
                            'MAKE "sandwich" GIVEN {} ;')
    assert main(["run", path, "--format", "json"]) == 0
    lines = capsys.readouterr().out.splitlines()
    objects = [json.loads(line) for line in lines]
    assert [o["kind"] for o in objects] == ["stats", "make", "assert", "make"]
    make = objects[1]
    assert {"goal", "kitchen", "found", "strategy", "cost", "units"} <= make.keys()
    assert make["strategy"] == "paper" and make["found"] is True and len(make["units"]) == 6
    missing = objects[3]
    assert missing["found"] is False and missing["kitchen"] == "{}" and missing["missing"]
    assert missing["additions"] and objects[3]["line"] == 2


def test_run_json_costs(tmp_path, capsys):
    (tmp_path / "data").mkdir()
    (tmp_path / "data" / "costs.json").write_text('{"beat": 10}', encoding="utf-8")
    path = script(tmp_path, 'COSTS measured FROM "data/costs.json" ;\n'
                            'MAKE "milk" (in [bowl]) GIVEN kitchen COSTS measured ;\n'
                            'MAKE "milk" (in [bowl]) GIVEN kitchen USING paper COSTS BY SUCCESS RATE ;\n')
    assert main(["run", path, "--format", "json"]) == 0
    table, make, paper = (json.loads(line) for line in capsys.readouterr().out.splitlines())
    assert table == {"kind": "costs", "line": 1, "name": "measured", "by": "motion", "table": {"beat": 10.0}}
    assert make["costs"] == {"name": "measured", "by": "motion", "table": {"beat": 10.0}}
    assert make["cost"] == 4.0 and "beat" not in [unit["motion"] for unit in make["units"]]
    assert paper["costs"] == {"name": "BY SUCCESS RATE", "by": "success rate", "table": {}}
    assert paper["cost"] == 3.0 and paper["strategy"] == "paper"


def test_run_stops_at_the_first_error(tmp_path, capsys):
    path = script(tmp_path, 'STATS ;\nMAKE "water" GIVEN pantry ;\nSTATS ;\n')
    assert main(["run", path]) == 1
    captured = capsys.readouterr()
    assert captured.out.count("STATS") == 1
    assert captured.err == (
        f"foonql: {path}:2:20: unknown kitchen `pantry`; known: kitchen\n"
        '  MAKE "water" GIVEN pantry ;\n'
        "                     ^^^^^^\n")


def test_run_syntax_error_runs_nothing(tmp_path, capsys):
    path = script(tmp_path, 'STATS ;\nMAKE "water" GIVN kitchen ;\n')
    assert main(["run", path]) == 1
    captured = capsys.readouterr()
    assert captured.out == ""
    assert captured.err.startswith(f"foonql: {path}:2:14: expected `GIVEN` after `\"water\"`, found `GIVN`")


def test_run_failed_assertion(tmp_path, capsys):
    path = script(tmp_path, 'MAKE "water" GIVEN kitchen ;\nASSERT STEPS > 2 ;\nSTATS ;\n')
    assert main(["run", path]) == 1
    captured = capsys.readouterr()
    assert "STATS" not in captured.out
    assert captured.err == f"foonql: {path}:2:1: assertion failed: expected STEPS > 2, found 2 steps\n"


def test_run_writable(tmp_path, capsys):
    path = script(tmp_path, 'SPARQL "CLEAR DEFAULT" ; STATS ;')
    assert main(["run", path]) == 1
    assert "the session is read-only" in capsys.readouterr().err
    assert main(["run", path, "--writable", "--format", "json"]) == 0
    stats = json.loads(capsys.readouterr().out.splitlines()[1])
    assert stats["units"] == 0 and stats["triples"] == 0


def test_run_reads_standard_input(monkeypatch, capsys):
    monkeypatch.setattr("sys.stdin", io.StringIO('SHOW MOTIONS LIMIT 1 ;'))
    assert main(["run", "-"]) == 0
    assert capsys.readouterr().out == "SHOW MOTIONS: 1 of 30\n  attach\n"


def test_run_missing_script(tmp_path, capsys):
    assert main(["run", str(tmp_path / "none.fql")]) == 1
    assert "cannot read the script" in capsys.readouterr().err


def test_run_with_a_persistent_kb(tmp_path, capsys):
    store = tmp_path / "kb"
    water = quote_string(str(RECIPES / "glass_of_water.txt"))
    path = script(tmp_path, f'LOAD {water} ; MAKE "water" GIVEN kitchen ;')
    assert main(["run", path, "--kb", str(store), "--format", "json"]) == 1
    assert "no knowledge base at" in capsys.readouterr().err
    assert main(["run", path, "--kb", str(store), "--create", "--format", "json"]) == 0
    load, make = (json.loads(line) for line in capsys.readouterr().out.splitlines())
    assert load["units"] == 2 and make["found"] and make["steps"] == 2


def test_test_command(tmp_path, capsys):
    good = script(tmp_path, 'MAKE "water" GIVEN kitchen ; ASSERT FOUND ; ASSERT STEPS = 2 ;', "a_good.fql")
    (tmp_path / "more").mkdir()
    bad = script(tmp_path / "more", 'MAKE "water" GIVEN kitchen ;\nASSERT STEPS = 3 ;\nASSERT FOUND ;\n'
                                    'SHOW MOTIONS ;\nASSERT COUNT < 3 ;\n', "b_bad.fql")
    broken = script(tmp_path / "more", 'ASSERT FOUND ;\n', "c_broken.fql")
    assert main(["test", str(tmp_path)]) == 1
    lines = capsys.readouterr().out.splitlines()
    assert lines == [
        f"{good}: ok (2 passed, 0 failed)",
        f"{bad}: FAILED (1 passed, 2 failed)",
        f"  {bad}:2:1: assertion failed: expected STEPS = 3, found 2 steps",
        f"  {bad}:5:1: assertion failed: expected COUNT < 3, found 30 rows",
        f"{broken}: FAILED (0 passed, 1 failed)",
        f"  error: {broken}:1:1: ASSERT checks the result of the statement before it, and there is none",
        "    ASSERT FOUND ;",
        "    ^^^^^^^^^^^^^^",
        "3 passed, 3 failed",
    ]
    assert main(["test", good]) == 0
    assert capsys.readouterr().out.splitlines()[-1] == "2 passed, 0 failed"


def test_test_command_needs_scripts(tmp_path, capsys):
    assert main(["test", str(tmp_path)]) == 1
    assert "no .fql files" in capsys.readouterr().err


def test_each_test_file_starts_from_a_fresh_kb(tmp_path, capsys):
    script(tmp_path, 'SPARQL "ASK { ?s ?p ?o }" ; SHOW UNITS ; ASSERT COUNT = 167 ;', "a.fql")
    (tmp_path / "toast.txt").write_text("O\tbread\t1\nS\tsliced\nM\ttoast\nO\ttoast\t0\nS\tcrisp\n//\n",
                                        encoding="utf-8")
    script(tmp_path, 'LOAD "toast.txt" ; SHOW UNITS ; ASSERT COUNT = 168 ;', "b.fql")
    script(tmp_path, 'SHOW UNITS ; ASSERT COUNT = 167 ;', "c.fql")
    assert main(["test", str(tmp_path)]) == 0
    assert capsys.readouterr().out.splitlines()[-1] == "3 passed, 0 failed"


@pytest.mark.slow
@pytest.mark.sim
def test_simulate_command(tmp_path, capsys):
    path = script(tmp_path, 'SIMULATE MAKE "water" GIVEN kitchen SEED 0 ; MAKE "sandwich" GIVEN kitchen ;')
    report = tmp_path / "report.json"
    code = main(["simulate", path, "--report", str(report), "--frames", str(tmp_path / "frames")])
    data = json.loads(report.read_text())
    assert len(data["runs"]) == 1 and data["runs"][0]["goal"] == "water (in [drinking glass])"
    assert code == (1 if any(step["status"] == "failed" for step in data["runs"][0]["steps"]) else 0)
    assert data["runs"][0]["frames"] and (tmp_path / "frames" / "line-1").is_dir()
    assert "simulate water (in [drinking glass]) (seed 0)" in capsys.readouterr().out


def test_test_leaves_a_persistent_store_as_it_was_unless_writable(tmp_path, capsys):
    store = tmp_path / "kb"
    assert main(["load", str(RECIPES / "glass_of_water.txt"), "--kb", str(store)]) == 0
    toast = tmp_path / "toast.txt"
    toast.write_text("O\tbread\t1\nS\tsliced\nM\ttoast\nO\ttoast\t0\t!\nS\tcrisp\n//\n", encoding="utf-8")
    path = script(tmp_path, 'LOAD "toast.txt" ; STATS ;\nSPARQL "CLEAR ALL" ;\n', "t.fql")
    capsys.readouterr()
    assert main(["test", path, "--kb", str(store)]) == 1
    out = capsys.readouterr().out
    assert "LOAD would change a persistent knowledge base, and the session is read-only" in out
    assert main(["stats", "--kb", str(store), "--format", "json"]) == 0
    assert json.loads(capsys.readouterr().out)["units"] == 2
    assert main(["test", str(tmp_path / "t.fql"), "--kb", str(store), "--writable"]) == 0
    capsys.readouterr()
    assert main(["stats", "--kb", str(store), "--format", "json"]) == 0
    assert json.loads(capsys.readouterr().out)["triples"] == 0  # the script's update ran


def test_test_writes_outputs_under_a_temporary_or_stated_folder(tmp_path, capsys):
    scripts = tmp_path / "scripts"
    scripts.mkdir()
    script(scripts, 'EXPORT TURTLE TO "output/kb.ttl" ; PROJECTION TO "output/p" ;\n', "exchange.fql")
    assert main(["test", str(scripts)]) == 0
    assert not (scripts / "output").exists()
    kept = tmp_path / "kept"
    assert main(["test", str(scripts), "--output", str(kept)]) == 0
    assert (kept / "exchange" / "output" / "kb.ttl").is_file()
    assert not (scripts / "output").exists()


def test_a_load_into_the_embedded_recipes_says_so_once(tmp_path, capsys):
    water = quote_string(str(RECIPES / "glass_of_water.txt"))
    path = script(tmp_path, f"LOAD {water} ; LOAD {water} ;")
    assert main(["run", path]) == 0
    out = capsys.readouterr().out
    assert out.count("note: LOAD merged into the embedded recipes") == 1
    assert "`--kb memory` starts from an empty knowledge base" in out
    assert main(["run", path, "--kb", "memory", "--format", "json"]) == 0
    assert "notes" not in capsys.readouterr().out
