"""The project's FoonQL test scripts (tests/fql) and the examples (examples/*.fql) run clean."""

from __future__ import annotations

import json
import re
import shutil
from pathlib import Path

import pytest

from foonql.cli import main

ROOT = Path(__file__).resolve().parents[2]
EXAMPLES = sorted(path.name for path in (ROOT / "examples").glob("*.fql"))
QUICK_EXAMPLES = [name for name in EXAMPLES if name != "simulate.fql"]


def test_fql_test_scripts_pass(capsys):
    assert main(["test", str(ROOT / "tests" / "fql")]) == 0
    lines = capsys.readouterr().out.splitlines()
    passed, _, failed, _ = lines[-1].split()
    assert int(passed) >= 40 and failed == "0"
    assert len(lines) == 1 + len(list((ROOT / "tests" / "fql").glob("*.fql")))


@pytest.fixture(scope="module")
def examples(tmp_path_factory) -> Path:
    """A copy of examples/ beside a link to recipes/, so that outputs stay out of the tree."""
    root = tmp_path_factory.mktemp("project")
    shutil.copytree(ROOT / "examples", root / "examples", ignore=shutil.ignore_patterns("output"))
    (root / "recipes").symlink_to(ROOT / "recipes")
    return root / "examples"


def test_every_statement_family_has_an_example():
    kinds = set()
    for name in EXAMPLES:
        text = (ROOT / "examples" / name).read_text(encoding="utf-8")
        kinds.update(word for word in ("LOAD", "KITCHEN", "MAKE", "SIMULATE", "SHOW", "CENTRALITY", "FREQUENCY",
                                       "PROJECTION", "EXPORT", "STATS", "SPARQL", "GENERATE", "ASSERT")
                     if f"\n{word} " in text)
    assert len(kinds) == 13


@pytest.mark.parametrize("name", QUICK_EXAMPLES)
def test_examples_run(examples, name, capsys):
    assert main(["run", str(examples / name), "--format", "json"]) == 0
    results = [json.loads(line) for line in capsys.readouterr().out.splitlines()]
    assert results
    assert all(result["passed"] for result in results if result["kind"] == "assert")


@pytest.mark.parametrize("name", QUICK_EXAMPLES)
def test_counted_nouns_agree_with_their_number_in_every_example(examples, name, capsys):
    assert main(["run", str(examples / name)]) == 0
    out = capsys.readouterr()
    assert not re.findall(r"\b1 [a-z]+s\b", out.out + out.err)


def test_tour_shows_the_main_statements(examples, capsys):
    before = sorted(examples.rglob("*"))
    assert main(["run", str(examples / "tour.fql"), "--format", "json"]) == 0
    kinds = [json.loads(line)["kind"] for line in capsys.readouterr().out.splitlines()]
    assert {"stats", "show", "kitchen", "make", "assert", "frequency", "centrality", "sparql",
            "generate", "simulate"} <= set(kinds)
    assert sorted(examples.rglob("*")) == before  # the tour writes nothing


@pytest.mark.slow
@pytest.mark.sim
def test_simulate_example(examples, capsys):
    report = examples / "output" / "report.json"
    main(["simulate", str(examples / "simulate.fql"), "--report", str(report)])
    assert json.loads(report.read_text())["runs"][0]["goal"] == "water (in [drinking glass])"
