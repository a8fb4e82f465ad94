"""``foonql load``, ``stats``, ``export`` and ``validate``."""

from __future__ import annotations

import argparse
import json

from foonql import kb as knowledge

__all__ = ["register", "add_kb_option", "open_kb_from_args"]


def add_kb_option(parser: argparse.ArgumentParser) -> None:
    """Add ``--kb`` to a subcommand's parser."""
    parser.add_argument(
        "--kb", metavar="DIR|URL", default=None,
        help="knowledge base: a folder (persistent Oxigraph store) or http://host:port (SPARQL endpoint); "
             "default: in memory, holding the embedded recipes/",
    )


def open_kb_from_args(args: argparse.Namespace) -> knowledge.KnowledgeBase:
    """The knowledge base ``--kb`` names, or the embedded recipes in memory."""
    return knowledge.default_kb() if args.kb is None else knowledge.open_kb(args.kb)


def _run_load(args: argparse.Namespace) -> int:
    with knowledge.open_kb(args.kb) as kb:
        report = knowledge.load(kb, args.paths)
        print(f"{report.units_read} units read from {report.sources} sources: "
              f"{report.units_added} new, {report.units_known} already known; "
              f"{report.nodes_added} new object nodes; {kb.unit_count()} units in {kb.location}")
    return 0


def _run_stats(args: argparse.Namespace) -> int:
    with open_kb_from_args(args) as kb:
        counts = knowledge.stats(kb)
    if args.format == "json":
        print(json.dumps(counts))
    else:
        for name, value in counts.items():
            print(f"{name:22} {value}")
    return 0


def _run_export(args: argparse.Namespace) -> int:
    with open_kb_from_args(args) as kb:
        knowledge.export(kb, args.format, args.output)
    return 0


def _run_validate(args: argparse.Namespace) -> int:
    from foonql.rdf.validate import validate_kb

    with open_kb_from_args(args) as kb:
        results = validate_kb(kb)
    for result in results:
        print(f"{result.severity.lower()}: {result.focus}: {result.message}")
    violations = sum(result.severity == "Violation" for result in results)
    print(f"{violations} violations, {len(results) - violations} warnings")
    return 1 if violations else 0


def _run_datasets(args: argparse.Namespace) -> int:
    for name in knowledge.DATASET_NAMES:
        if args.rebuild:
            print(f"wrote {knowledge.write_dataset_dump(name)}")
        else:
            print(f"{name:10} {knowledge.dataset_dir(name)}")
    return 0


def register(subparsers: argparse._SubParsersAction) -> None:
    load = subparsers.add_parser("load", help="merge FOON files or folders into a knowledge base")
    load.add_argument("paths", nargs="+", metavar="PATH", help="FOON .txt/.json files, folders, or .ttl/.nt/.jsonld")
    load.add_argument("--kb", metavar="DIR|URL", default="memory",
                      help="the knowledge base to merge into (default: a throw-away one in memory)")
    load.set_defaults(func=_run_load)

    stats = subparsers.add_parser("stats", help="count units, nodes, motions and sources")
    add_kb_option(stats)
    stats.add_argument("--format", choices=("text", "json"), default="text")
    stats.set_defaults(func=_run_stats)

    export = subparsers.add_parser("export", help="write the knowledge base as RDF, FOON text or JSON")
    add_kb_option(export)
    export.add_argument("--format", choices=knowledge.EXPORT_FORMATS, default="turtle")
    export.add_argument("-o", "--output", required=True, metavar="FILE")
    export.set_defaults(func=_run_export)

    validate = subparsers.add_parser("validate", help="check the knowledge base against the SHACL shapes")
    add_kb_option(validate)
    validate.set_defaults(func=_run_validate)

    datasets = subparsers.add_parser("datasets", help="list the datasets packaged with foonql (--kb NAME opens one)")
    datasets.add_argument("--rebuild", action="store_true",
                          help="maintainers: merge each dataset's files afresh and rewrite its packaged dump")
    datasets.set_defaults(func=_run_datasets)
