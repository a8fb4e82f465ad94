"""``foonql check PATH...``: validate FOON files and report every problem."""

from __future__ import annotations

import argparse

from foonql.wording import counted

__all__ = ["register", "run_check"]


def register(subparsers: argparse._SubParsersAction) -> None:
    """Add the ``check`` subcommand."""
    parser = subparsers.add_parser(
        "check",
        help="validate FOON files (.txt or .json) and report every problem",
        description="Validate FOON files: print every error as file:line:col: message (reading resumes "
                    "at the next //), then the warnings, then a summary. Exit 1 if any file has an error.",
    )
    parser.add_argument("paths", nargs="+", metavar="PATH", help="FOON files, or folders of .txt/.json files")
    parser.add_argument("--no-warnings", action="store_true", help="print errors only")
    parser.set_defaults(func=run_check)


def run_check(args: argparse.Namespace) -> int:
    """Check every file named by ``args.paths``; return 1 if any has an error, else 0."""
    from foonql import check_foon, iter_foon_files

    files = list(iter_foon_files(args.paths))
    if not files:
        print("no FOON files (.txt or .json) found in " + ", ".join(args.paths))
        return 1
    error_count = warning_count = broken = 0
    for path in files:
        errors, warnings = check_foon(path)
        for error in errors:
            print(error)
        if not args.no_warnings:
            for warning in warnings:
                where, _, message = warning.partition(": ")
                print(f"{where}: warning: {message}")
        error_count += len(errors)
        warning_count += len(warnings)
        broken += bool(errors)
    print(f"checked {counted(len(files), 'file')}: {counted(error_count, 'error')} in "
          f"{counted(broken, 'file')}, {counted(warning_count, 'warning')}")
    return 1 if error_count else 0
