"""The ``foonql`` command line: argparse over the same functions a script would call.

Each subcommand lives in its own module ``foonql/cli/_<name>.py`` with a
``register(subparsers)`` function that adds its parser and sets ``func``,
a callable taking the parsed arguments and returning the exit code.
"""

from __future__ import annotations

import argparse
import importlib
import os
import sys
import traceback
import warnings

from foonql.errors import FoonqlError, shorten_values

__all__ = ["main", "build_parser"]

COMMAND_MODULES = (
    "foonql.cli._load",
    "foonql.cli._check",
    "foonql.cli._motion",
    "foonql.cli._analyse",
    "foonql.cli._draw",
    "foonql.cli._normalize",
    "foonql.cli._expand",
    "foonql.cli._generalise",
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
    "normalize": "foonql.cli._normalize", "duplicates": "foonql.cli._normalize",
    "expand": "foonql.cli._expand", "senses": "foonql.cli._expand",
    "generalise": "foonql.cli._generalise", "generalize": "foonql.cli._generalise", "run": "foonql.cli._run",
    "test": "foonql.cli._test", "simulate": "foonql.cli._simulate", "tui": "foonql.cli._tui",
}


class _Parser(argparse.ArgumentParser):
    """argparse whose usage errors shorten long values, as foonql's errors do (subcommands are of it too)."""

    def error(self, message: str):
        super().error(shorten_values(message))


def build_parser(command: str | None = None) -> argparse.ArgumentParser:
    """The parser of ``command``, or of every subcommand when it is None or unknown."""
    parser = _Parser(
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


DEBUG_ENV = "FOONQL_DEBUG"
"""Set to 1 to see the traceback of an unexpected error instead of its one line."""


def show_warning(message, category, filename, lineno, file=None, line=None) -> None:
    """Print a Python warning as one plain line, ``warning: ...``, without its source line."""
    print(f"warning: {shorten_values(str(message))}", file=sys.stderr if file is None else file)


def main(argv: list[str] | None = None) -> int:
    """Run the command line; return the exit code (also used as the console script).

    Every failure ends in one line on standard error: foonql's own errors as
    they read, a failing file operation with its path, anything else as an
    internal error (``FOONQL_DEBUG=1`` shows its traceback).
    """
    argv = sys.argv[1:] if argv is None else list(argv)
    args = build_parser(_command_of(argv)).parse_args(argv)
    with warnings.catch_warnings():
        warnings.showwarning = show_warning
        try:
            return int(args.func(args) or 0)
        except FoonqlError as error:
            print(f"foonql: {error}", file=sys.stderr)
        except BrokenPipeError:
            return 0
        except KeyboardInterrupt:
            print("foonql: interrupted", file=sys.stderr)
            return 130
        except OSError as error:
            where = f"{error.filename}: " if error.filename else ""
            print(f"foonql: {shorten_values(f'{where}{error.strerror or error}')}", file=sys.stderr)
        except Exception as error:  # a bug: say so in one line, keep the traceback for FOONQL_DEBUG
            if os.environ.get(DEBUG_ENV):
                traceback.print_exc()
            print(shorten_values(f"foonql: internal error ({type(error).__name__}: {error}); "
                                 f"set {DEBUG_ENV}=1 to see where, and please report it"), file=sys.stderr)
        return 1
