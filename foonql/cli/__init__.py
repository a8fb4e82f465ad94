"""The ``foonql`` command line: argparse over the same functions a script would call.

Each subcommand lives in its own module ``foonql/cli/_<name>.py`` with a
``register(subparsers)`` function that adds its parser and sets ``func``,
a callable taking the parsed arguments and returning the exit code.
"""

from __future__ import annotations

import argparse
import importlib
import sys

from foonql.errors import FoonqlError

__all__ = ["main", "build_parser"]

COMMAND_MODULES = (
    "foonql.cli._load",
    "foonql.cli._check",
    "foonql.cli._motion",
    "foonql.cli._analyse",
    "foonql.cli._draw",
    "foonql.cli._normalize",
    "foonql.cli._run",
    "foonql.cli._test",
    "foonql.cli._simulate",
    "foonql.cli._tui",
)


# The module that registers each command, so that running one imports only its module
# (a command missing here still works: every module is then imported).
COMMAND_HOMES = {
    "load": "foonql.cli._load", "stats": "foonql.cli._load", "export": "foonql.cli._load",
    "validate": "foonql.cli._load", "datasets": "foonql.cli._load", "check": "foonql.cli._check", "motion": "foonql.cli._motion",
    "analyse": "foonql.cli._analyse", "analyze": "foonql.cli._analyse", "draw": "foonql.cli._draw",
    "normalize": "foonql.cli._normalize", "duplicates": "foonql.cli._normalize", "run": "foonql.cli._run",
    "test": "foonql.cli._test", "simulate": "foonql.cli._simulate", "tui": "foonql.cli._tui",
}


def build_parser(command: str | None = None) -> argparse.ArgumentParser:
    """The parser of ``command``, or of every subcommand when it is None or unknown."""
    parser = argparse.ArgumentParser(
        prog="foonql",
        description="FOON knowledge base, query language, retrieval, motions and simulation.",
    )
    subparsers = parser.add_subparsers(dest="command", required=True, metavar="COMMAND")
    home = COMMAND_HOMES.get(command)
    for name in (home,) if home in COMMAND_MODULES else COMMAND_MODULES:
        importlib.import_module(name).register(subparsers)
    return parser


def _command_of(argv: list[str]) -> str | None:
    """The subcommand named by ``argv``: its first word that is not an option."""
    return next((word for word in argv if not word.startswith("-")), None)


def main(argv: list[str] | None = None) -> int:
    """Run the command line; return the exit code (also used as the console script)."""
    argv = sys.argv[1:] if argv is None else list(argv)
    args = build_parser(_command_of(argv)).parse_args(argv)
    try:
        return int(args.func(args) or 0)
    except FoonqlError as error:
        print(f"foonql: {error}", file=sys.stderr)
        return 1
    except BrokenPipeError:
        return 0
