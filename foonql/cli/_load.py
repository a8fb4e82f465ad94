"""``foonql load``, ``stats``, ``export`` and ``validate``."""

from __future__ import annotations

import argparse
import json
import sys
from pathlib import Path
from typing import TYPE_CHECKING

from foonql.choices import DATASET_NAMES, EXPORT_FORMATS, EXPORT_SUFFIXES, EXPORT_SUFFIXES_ALSO, GOAL_EXPORT_FORMATS
from foonql.cli._paths import STDOUT, output_file_or_stdout
from foonql.errors import FoonValueError
from foonql.wording import counted

if TYPE_CHECKING:
    from foonql import KnowledgeBase

__all__ = ["register", "add_kb_option", "open_kb_from_args"]


def add_kb_option(parser: argparse.ArgumentParser, default: str | None = None, creates: bool = False) -> None:
    """Add ``--kb`` (and ``--create``, ``--wait``) to a subcommand's parser.

    ``creates``: the command makes a missing store itself (``load``), so it has no ``--create``.
    """
    parser.add_argument(
        "--kb", metavar="DIR|URL|NAME", default=default,
        help="knowledge base: a folder (persistent Oxigraph store), http://host:port (SPARQL endpoint) or a "
             "packaged dataset (foon-111); default: "
             + ("a throw-away one in memory" if default == "memory" else "in memory, holding the embedded recipes/"),
    )
    if not creates:
        parser.add_argument("--create", action="store_true", help="make a new store in a missing --kb folder")
    parser.add_argument("--wait", type=float, default=0.0, metavar="SECONDS",
                        help="wait this long for a --kb folder that another process is using (default: refuse)")


def open_kb_from_args(args: argparse.Namespace) -> KnowledgeBase:
    """The knowledge base ``--kb`` names, or the embedded recipes in memory."""
    import foonql

    if args.kb is None:
        return foonql.default_kb()
    return foonql.open_kb(args.kb, create=getattr(args, "create", True), wait=args.wait)


def _run_load(args: argparse.Namespace) -> int:
    import foonql

    with open_kb_from_args(args) as kb:
        report = foonql.load(kb, args.paths)
        print(f"{counted(report.units_read, 'unit')} read from {counted(report.sources, 'source')}: "
              f"{report.units_added} new, {report.units_known} already known; "
              f"{counted(report.nodes_added, 'new object node')}; {counted(kb.unit_count(), 'unit')} in {kb.location}")
    return 0


def _run_stats(args: argparse.Namespace) -> int:
    import foonql

    with open_kb_from_args(args) as kb:
        counts = foonql.stats(kb)
    if args.format == "json":
        print(json.dumps(counts))
    else:
        for name, value in counts.items():
            print(f"{name:22} {value}")
    return 0


def export_format(fmt: str | None, output: Path | str) -> str:
    """The format to export to ``output`` in: ``fmt``, else the one its suffix names.

    A suffix naming another format than ``fmt`` is refused; standard output
    without ``fmt`` is Turtle.
    """
    suffix = "" if output == STDOUT else Path(output).suffix.lower()
    implied = EXPORT_SUFFIXES.get(suffix)
    if fmt is not None:
        if implied is not None and implied != fmt and fmt not in EXPORT_SUFFIXES_ALSO.get(suffix, ()):
            raise FoonValueError(f"--format {fmt} contradicts the suffix of {output}, which stands for {implied}")
        return fmt
    if output == STDOUT:
        return "turtle"
    if implied is None:
        known = ", ".join(f"{name} {fmt}" for name, fmt in EXPORT_SUFFIXES.items())
        raise FoonValueError(f"cannot tell the format of {output} from its suffix ({known}); give --format")
    return implied


def _run_export(args: argparse.Namespace) -> int:
    import foonql

    fmt = export_format(args.format, args.output)
    if fmt == "pddl":
        from foonql.cli._pddl import export_pddl

        return export_pddl(args)
    with open_kb_from_args(args) as kb:
        if args.output == STDOUT:
            sys.stdout.write(foonql.export_text(kb, fmt))
        else:
            foonql.export(kb, fmt, args.output)
            print(f"wrote {args.output} ({fmt}{'' if args.format else ', from its suffix'})", file=sys.stderr)
    return 0


def _run_validate(args: argparse.Namespace) -> int:
    from foonql import validate_kb

    with open_kb_from_args(args) as kb:
        results = validate_kb(kb)
    for result in results:
        print(f"{result.severity.lower()}: {result.focus}: {result.message}")
    violations = sum(result.severity == "Violation" for result in results)
    print(f"{counted(violations, 'violation')}, {counted(len(results) - violations, 'warning')}")
    return 1 if violations else 0


def _run_datasets(args: argparse.Namespace) -> int:
    import foonql

    for name in DATASET_NAMES:
        if args.rebuild:
            print(f"wrote {foonql.write_dataset_dump(name)}")
        else:
            print(f"{name:10} {foonql.dataset_dir(name)}")
    return 0


def register(subparsers: argparse._SubParsersAction) -> None:
    load = subparsers.add_parser("load", help="merge FOON files or folders into a knowledge base")
    load.add_argument("paths", nargs="+", metavar="PATH", help="FOON .txt/.json files, folders, or .ttl/.nt/.jsonld")
    add_kb_option(load, default="memory", creates=True)
    load.set_defaults(func=_run_load)

    stats = subparsers.add_parser("stats", help="count units, nodes, motions and sources")
    add_kb_option(stats)
    stats.add_argument("--format", choices=("text", "json"), default="text")
    stats.set_defaults(func=_run_stats)

    export = subparsers.add_parser("export", help="write the knowledge base as RDF, FOON text or JSON")
    add_kb_option(export)
    export.add_argument("--format", choices=(*EXPORT_FORMATS, *GOAL_EXPORT_FORMATS), default=None,
                        help="default: the one the suffix of -o names (.ttl .nt .jsonld .txt .json .pddl)")
    export.add_argument("-o", "--output", required=True, type=output_file_or_stdout, metavar="FILE",
                        help="the file to write; - writes to standard output; pddl: NAME.pddl writes "
                             "NAME_domain.pddl and NAME_problem.pddl")
    export.add_argument("--goal", metavar="PHRASE", help="pddl: the goal, as MAKE names it (\"whipped cream\")")
    export.add_argument("--kitchen", metavar="FILE", type=Path,
                        help="pddl: a kitchen file (O/S lines or JSON); default: the input-only nodes")
    export.add_argument("--level", type=int, choices=(1, 2, 3), default=3,
                        help="pddl: the hierarchy level objects are matched at (default 3)")
    export.set_defaults(func=_run_export)

    validate = subparsers.add_parser("validate", help="check the knowledge base against the SHACL shapes")
    add_kb_option(validate)
    validate.set_defaults(func=_run_validate)

    datasets = subparsers.add_parser("datasets", help="list the datasets packaged with foonql (--kb NAME opens one)")
    datasets.add_argument("--rebuild", action="store_true",
                          help="maintainers: merge each dataset's files afresh and rewrite its packaged dump")
    datasets.set_defaults(func=_run_datasets)
