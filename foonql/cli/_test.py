"""``foonql test PATH...``: run FoonQL test scripts and count their assertions."""

from __future__ import annotations

import argparse
import tempfile
from collections.abc import Iterable, Iterator
from dataclasses import dataclass, field
from pathlib import Path
from typing import TYPE_CHECKING

from foonql.cli._load import add_kb_option, open_kb_from_args
from foonql.cli._run import read_script
from foonql.errors import FoonqlError, FoonValueError

if TYPE_CHECKING:
    from foonql import KnowledgeBase

__all__ = ["register", "run_test", "script_files", "FileOutcome", "check_file"]


def register(subparsers: argparse._SubParsersAction) -> None:
    """Add the ``test`` subcommand."""
    parser = subparsers.add_parser(
        "test", help="run FoonQL test scripts (their ASSERT statements)",
        description="Run every .fql file (folders are searched recursively), report each failed "
                    "ASSERT with its file:line:col and what was found, and end with 'N passed, N failed' "
                    "(N counts assertions; a script stopped by an error counts as one failure). "
                    "Without --kb each file starts from a fresh copy of the embedded recipes; with --kb a "
                    "persistent store is left as it was (LOAD and SPARQL updates refused) unless "
                    "--writable. Files the scripts write (EXPORT, PLOT, TO, FRAMES) go under a "
                    "temporary folder, removed afterwards, or under --output DIR/<script name>/.",
    )
    parser.add_argument("paths", nargs="+", metavar="PATH", help=".fql files or folders")
    add_kb_option(parser)
    parser.add_argument("--writable", action="store_true",
                        help="let the scripts change the --kb store (LOAD, SPARQL updates)")
    parser.add_argument("--output", metavar="DIR", default=None,
                        help="keep the files the scripts write, under DIR/<script name>/")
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


def check_file(path: Path, kb: KnowledgeBase | None = None, output_dir: Path | None = None,
               writable: bool = False) -> FileOutcome:
    """Run one script to its end (or its first error), counting its assertions.

    ``kb`` None gives the script a fresh knowledge base of the embedded recipes;
    a persistent ``kb`` is not changed unless ``writable``. The files the
    script writes go under ``output_dir`` (by default a temporary folder,
    removed afterwards).
    """
    from foonql import Session

    outcome = FileOutcome(path)
    with tempfile.TemporaryDirectory(prefix="foonql-test-") as scratch:
        written = Path(scratch) if output_dir is None else output_dir
        try:
            text, source, base_dir = read_script(str(path))
            session = Session(kb, writable, base_dir, guard_store=True, output_dir=written)
            _count(session.iter_run(text, source), outcome)
        except FoonqlError as error:
            outcome.error = str(error)
    return outcome


def _count(results, outcome: FileOutcome) -> None:
    for result in results:
        if result.kind == "assert":
            if result.passed:
                outcome.passed += 1
            else:
                outcome.failures.append(result.failure())


def run_test(args: argparse.Namespace) -> int:
    """Run every script; exit status 1 when an assertion failed or a script stopped on an error."""
    files = list(script_files(args.paths))
    if not files:
        raise FoonValueError(f"no .fql files in {', '.join(args.paths)}")
    shared = None if args.kb is None else open_kb_from_args(args)
    try:
        passed, failed = _run_files(files, shared, args)
    finally:
        if shared is not None:
            shared.close()  # a persistent store is unlocked for what comes next
    print(f"{passed} passed, {failed} failed")
    return 1 if failed else 0


def _run_files(files: list[Path], shared: KnowledgeBase | None, args: argparse.Namespace) -> tuple[int, int]:
    passed = failed = 0
    for path in files:
        output_dir = None if args.output is None else Path(args.output) / path.stem
        outcome = check_file(path, shared, output_dir, args.writable)
        status = "ok" if not outcome.failed else "FAILED"
        print(f"{path}: {status} ({outcome.passed} passed, {outcome.failed} failed)")
        for failure in outcome.failures:
            print(f"  {failure}")
        if outcome.error is not None:
            print("  error: " + outcome.error.replace("\n", "\n  "))
        passed += outcome.passed
        failed += outcome.failed
    return passed, failed
