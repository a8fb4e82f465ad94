"""``foonql run FILE.fql``: run a FoonQL script and print each statement's result."""

from __future__ import annotations

import argparse
import json
import sys
from collections.abc import Iterable
from pathlib import Path

from typing import TYPE_CHECKING

from foonql.cli._generalise import add_categories_options
from foonql.cli._load import add_kb_option, open_kb_from_args
from foonql.errors import FoonValueError

if TYPE_CHECKING:
    from foonql import StatementResult
    from foonql import Session

__all__ = ["register", "run_run", "read_script", "open_session", "print_results", "add_sandbox_options",
           "add_senses_option"]

FORMATS = ("text", "json")


def register(subparsers: argparse._SubParsersAction) -> None:
    """Add the ``run`` subcommand."""
    parser = subparsers.add_parser(
        "run", help="run a FoonQL script",
        description="Run the statements of a FoonQL script in order (the language: docs/grammar.md) "
                    "and print each result; stop at the first error with exit status 1. Relative "
                    "paths in the script start from its folder.",
    )
    parser.add_argument("script", metavar="FILE.fql", help="the script; - reads standard input")
    add_kb_option(parser)
    add_format_option(parser)
    parser.add_argument("--writable", action="store_true",
                        help="allow SPARQL updates (INSERT, DELETE, ...), refused otherwise")
    add_senses_option(parser)
    add_sandbox_options(parser)
    add_categories_options(parser, senses=False)
    parser.set_defaults(func=run_run)


def add_senses_option(parser: argparse.ArgumentParser) -> None:
    """Add ``--senses FILE``: the WordNet sense of each object label that similarity compares."""
    parser.add_argument("--senses", metavar="FILE", type=Path,
                        help="a senses file (label<TAB>synset, from `foonql senses`) for EXPAND and "
                             "ALLOW SUBSTITUTES (default: foonql's own, then each label's first food or "
                             "artefact sense)")


def add_sandbox_options(parser: argparse.ArgumentParser) -> None:
    """Add ``--allow-paths`` and ``--allow-service``, what a script may reach beyond its folders."""
    parser.add_argument("--allow-paths", action="store_true",
                        help="let the script read and write paths outside its folder and the current "
                             "folder (refused otherwise)")
    parser.add_argument("--allow-service", action="store_true",
                        help="let SPARQL text call SERVICE, which sends requests to other servers "
                             "(refused otherwise)")


def add_format_option(parser: argparse.ArgumentParser) -> None:
    """Add ``--format text|json`` (json: one object per statement, one per line)."""
    parser.add_argument("--format", choices=FORMATS, default="text",
                        help="text (default) or json: one JSON object per statement, one per line")


def read_script(name: str) -> tuple[str, str, Path]:
    """The text of a script, its source name for errors and the folder its paths start from."""
    if name == "-":
        return sys.stdin.read(), "<stdin>", Path.cwd()
    from foonql import read_text

    path = Path(name)
    try:
        return read_text(path), str(path), path.parent
    except OSError as error:
        raise FoonValueError(f"cannot read the script {name}: {error.strerror}") from None


def open_session(args: argparse.Namespace, base_dir: Path, **options) -> Session:
    """A session on the knowledge base ``--kb`` names, with paths from ``base_dir``."""
    from foonql import Session

    kb = None if args.kb is None else open_kb_from_args(args)  # None: the embedded recipes, which say so
    return Session(kb, getattr(args, "writable", False), base_dir, allow_paths=args.allow_paths,
                   allow_service=args.allow_service, senses=getattr(args, "senses", None),
                   categories=getattr(args, "categories", None), **options)


def print_results(results: Iterable[StatementResult], fmt: str) -> list[StatementResult]:
    """Print each result as it comes (text blocks, or JSON lines); return them all.

    Stops at the first failed ``ASSERT``, after printing it.
    """
    done = []
    for result in results:
        if fmt == "json":
            print(json.dumps(result.to_json()), flush=True)
        else:
            print(("\n" if done else "") + result.to_text(), flush=True)
        done.append(result)
        if result.kind == "assert" and not result.passed:
            break
    return done


def run_run(args: argparse.Namespace) -> int:
    """Run the script; exit status 1 at an error or a failed assertion."""
    text, source, base_dir = read_script(args.script)
    results = print_results(open_session(args, base_dir).iter_run(text, source), args.format)
    if results and results[-1].kind == "assert" and not results[-1].passed:
        print(f"foonql: {results[-1].failure()}", file=sys.stderr)
        return 1
    return 0
