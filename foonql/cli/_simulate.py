"""``foonql simulate FILE.fql``: run a script whose ``SIMULATE MAKE`` statements build the simulation report."""

from __future__ import annotations

import argparse
import sys

from foonql.cli._load import add_kb_option
from foonql.cli._paths import output_file, output_folder
from foonql.cli._run import add_format_option, open_session, print_results, read_script

__all__ = ["register", "run_simulate"]


def register(subparsers: argparse._SubParsersAction) -> None:
    """Add the ``simulate`` subcommand."""
    parser = subparsers.add_parser(
        "simulate", help="run a FoonQL script and simulate its SIMULATE MAKE statements",
        description="Run a FoonQL script like 'foonql run'; each SIMULATE MAKE statement retrieves its "
                    "task tree and executes it in the headless pybullet kitchen. The runs go to the JSON "
                    "report of foonql.sim (--report). Exit status 1 at an error, a failed assertion or a "
                    "simulated step that failed; steps whose motion has no model are 'not simulated'.",
    )
    parser.add_argument("script", metavar="FILE.fql", help="the script; - reads standard input")
    add_kb_option(parser)
    add_format_option(parser)
    parser.add_argument("--report", type=output_file, default=None, metavar="FILE.json",
                        help="write the simulation report (every SIMULATE statement's run) here")
    parser.add_argument("--frames", type=output_folder, default=None, metavar="DIR",
                        help="write camera frames of each SIMULATE without FRAMES to DIR/line-<n>/")
    parser.set_defaults(func=run_simulate)


def run_simulate(args: argparse.Namespace) -> int:
    """Run the script, write the report, and say how the simulated steps went."""
    from foonql import write_report  # loads pybullet

    text, source, base_dir = read_script(args.script)
    session = open_session(args, base_dir, frames_dir=args.frames)
    results = print_results(session.iter_run(text, source), args.format)
    runs = [result.run for result in results if result.kind == "simulate" and result.run is not None]
    if args.report is not None:
        args.report.parent.mkdir(parents=True, exist_ok=True)
        print(f"wrote {write_report(runs, args.report)}", file=sys.stderr)
    if not any(result.kind == "simulate" for result in results):
        print("foonql: the script has no SIMULATE statement", file=sys.stderr)
    if results and results[-1].kind == "assert" and not results[-1].passed:
        print(f"foonql: {results[-1].failure()}", file=sys.stderr)
        return 1
    return 1 if any(run.count("failed") for run in runs) else 0
