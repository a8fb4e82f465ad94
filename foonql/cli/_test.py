"""``foonql test PATH...``: run FoonQL test scripts and count their assertions."""

from __future__ import annotations

import argparse
from collections.abc import Iterable, Iterator
from dataclasses import dataclass, field
from pathlib import Path
from typing import TYPE_CHECKING

from foonql.cli._load import add_kb_option, open_kb_from_args
from foonql.cli._run import read_script
from foonql.errors import FoonqlError, FoonValueError

if TYPE_CHECKING:
    from foonql.rdf import KnowledgeBase

__all__ = ["register", "run_test", "script_files", "FileOutcome", "check_file"]


def register(subparsers: argparse._SubParsersAction) -> None:
    """Add the ``test`` subcommand."""
    parser = subparsers.add_parser(
        "test", help="run FoonQL test scripts (their ASSERT statements)",
        description="Run every .fql file (folders are searched recursively), report each failed "
                    "ASSERT with its file:line:col and what was found, and end with 'N passed, N failed' "
                    "(N counts assertions; a script stopped by an error counts as one failure). "
                    "Without --kb each file starts from a fresh copy of the embedded recipes.",
    )
    parser.add_argument("paths", nargs="+", metavar="PATH", help=".fql files or folders")
    add_kb_option(parser)
    parser.set_defaults(func=run_test)


def script_files(paths: Iterable[str | Path]) -> Iterator[Path]:
    """The ``.fql`` files named by ``paths``: files as given, folders searched in name order."""
    for name in paths:
        path = Path(name)
        if path.is_dir():
            yield from sorted(path.rglob("*.fql"))
        elif path.is_file():
            yield path
        else:
            raise FoonValueError(f"no such file or folder: {name}")


@dataclass
class FileOutcome:
    """What one test script came to: its assertions passed and failed, and an error if one stopped it."""

    path: Path
    passed: int = 0
    failures: list[str] = field(default_factory=list)
    error: str | None = None

    @property
    def failed(self) -> int:
        return len(self.failures) + (self.error is not None)


def check_file(path: Path, kb: KnowledgeBase | None = None) -> FileOutcome:
    """Run one script to its end (or its first error), counting its assertions.

    ``kb`` None gives the script a fresh knowledge base of the embedded recipes.
    """
    from foonql.query.session import Session

    outcome = FileOutcome(path)
    try:
        text, source, base_dir = read_script(str(path))
        for result in Session(kb, False, base_dir).iter_run(text, source):
            if result.kind == "assert":
                if result.passed:
                    outcome.passed += 1
                else:
                    outcome.failures.append(result.failure())
    except FoonqlError as error:
        outcome.error = str(error)
    return outcome


def run_test(args: argparse.Namespace) -> int:
    """Run every script; exit status 1 when an assertion failed or a script stopped on an error."""
    files = list(script_files(args.paths))
    if not files:
        raise FoonValueError(f"no .fql files in {', '.join(args.paths)}")
    shared = None if args.kb is None else open_kb_from_args(args)
    passed = failed = 0
    for path in files:
        outcome = check_file(path, shared)
        status = "ok" if not outcome.failed else "FAILED"
        print(f"{path}: {status} ({outcome.passed} passed, {outcome.failed} failed)")
        for failure in outcome.failures:
            print(f"  {failure}")
        if outcome.error is not None:
            print("  error: " + outcome.error.replace("\n", "\n  "))
        passed += outcome.passed
        failed += outcome.failed
    print(f"{passed} passed, {failed} failed")
    return 1 if failed else 0
