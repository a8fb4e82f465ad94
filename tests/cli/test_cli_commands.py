"""The command table: running a command imports only the module that registers it."""

from __future__ import annotations

import argparse
import importlib
import subprocess
import sys

import pytest

from foonql.cli import COMMAND_HOMES, COMMAND_MODULES, build_parser


def _commands(parser: argparse.ArgumentParser) -> set[str]:
    action = next(a for a in parser._actions if isinstance(a, argparse._SubParsersAction))
    return set(action.choices)


def test_every_command_has_its_home():
    assert set(COMMAND_HOMES) == _commands(build_parser())
    for name in COMMAND_MODULES:
        parser = argparse.ArgumentParser()
        importlib.import_module(name).register(parser.add_subparsers())
        for command in _commands(parser):
            assert COMMAND_HOMES[command] == name


def test_one_command_builds_only_its_module():
    assert _commands(build_parser("check")) == {"check"}
    assert _commands(build_parser("nonsense")) == set(COMMAND_HOMES)


HEAVY = ("rdflib", "pyoxigraph", "networkx", "numpy", "scipy", "matplotlib", "pyparsing", "textual", "pybullet",
         "nltk", "pyshacl")


def test_help_of_the_program_and_of_every_command_imports_nothing_heavy():
    """``foonql --help`` and ``foonql COMMAND --help`` start as fast as argparse (benchmarks/bench_startup.py)."""
    code = ("import sys\nfrom foonql.cli import main\n"
            "for argv in [[], *([name] for name in sys.argv[1:])]:\n"
            "    try:\n        main([*argv, '--help'])\n    except SystemExit:\n        pass\n"
            f"print('HEAVY', sorted(m for m in {HEAVY!r} if m in sys.modules))")
    done = subprocess.run([sys.executable, "-c", code, *COMMAND_HOMES], capture_output=True, text=True, check=True)
    assert done.stdout.splitlines()[-1] == "HEAVY []"


@pytest.mark.parametrize("command", [["run", "{script}"], ["stats"]])
def test_store_commands_import_no_numerics_and_no_rdflib(tmp_path, command):
    """Statement runners import their layers when they run, and queries run in Oxigraph: ``foonql run`` of
    ``STATS ; SHOW UNITS`` and ``foonql stats`` load no numpy, scipy, networkx, matplotlib or rdflib
    (benchmarks/bench_startup.py measures the start-up)."""
    script = tmp_path / "one.fql"
    script.write_text('STATS ;\nSHOW UNITS WHERE motion = "pour" LIMIT 1 ;\n', encoding="utf-8")
    argv = [part.format(script=script) for part in command]
    code = ("import sys\nfrom foonql.cli import main\nassert main(sys.argv[1:]) == 0\n"
            f"print('HEAVY', sorted(m for m in {HEAVY!r} if m in sys.modules))")
    done = subprocess.run([sys.executable, "-c", code, *argv], capture_output=True, text=True, check=True)
    heavy = ["pyoxigraph", "pyparsing"] if command[0] == "run" else ["pyoxigraph"]
    assert done.stdout.splitlines()[-1] == f"HEAVY {heavy}"
