"""``foonql normalize`` (the consistency parser) and ``foonql duplicates`` (proposed aliases)."""

from __future__ import annotations

import argparse
import json
import sys
from dataclasses import asdict
from pathlib import Path

from foonql.cli._paths import output_file, output_folder
from foonql.errors import FoonValueError
from foonql.wording import counted
from typing import TYPE_CHECKING

if TYPE_CHECKING:
    from foonql import DuplicateReport, LabelIndex

__all__ = ["register", "run_normalize", "run_duplicates"]


def _add_wordnet_options(parser: argparse.ArgumentParser) -> None:
    parser.add_argument("--no-wordnet", action="store_true",
                        help="do not use WordNet (only the stem, spelling and word-order rules run)")
    parser.add_argument("--min-score", type=float, default=0.5, metavar="S",
                        help="leave out proposals scoring under S (default 0.5)")
    parser.add_argument("--min-active", type=float, default=0.8, metavar="S",
                        help="in the proposal file, comment out the lines scoring under S (default 0.8)")


def register(subparsers: argparse._SubParsersAction) -> None:
    """Add the ``normalize`` and ``duplicates`` subcommands."""
    normalize = subparsers.add_parser(
        "normalize", help="rewrite FOON files with one id per label; write the index and the records of changes",
        description="The consistency parser: write each input rewritten with consistent ids and the labels of "
                    "the alias file into DIR, with DIR/index.tsv (every label and its id) and DIR/records.tsv "
                    "(every change). The sources are never written.",
    )
    normalize.add_argument("paths", nargs="+", metavar="SRC", help="FOON files, or folders of .txt/.json files")
    normalize.add_argument("-o", "--output", required=True, metavar="DIR", type=output_folder,
                           help="the folder to write into (not a source folder)")
    normalize.add_argument("--aliases", metavar="FILE", type=Path, help="an alias file to apply (kind, alias, canonical)")
    normalize.add_argument("--index", metavar="FILE", type=Path,
                           help="an earlier index.tsv whose ids are kept (new labels get new ids)")
    normalize.add_argument("--propose", metavar="FILE", type=output_file,
                           help="also write proposed aliases for duplicate labels (as `duplicates -o`) to FILE")
    _add_wordnet_options(normalize)
    normalize.set_defaults(func=run_normalize)

    duplicates = subparsers.add_parser(
        "duplicates", help="propose duplicate object and motion labels, with evidence and a score",
        description="Find candidate duplicate labels (plurals and inflections, shared stems, WordNet synonyms, "
                    "Wu-Palmer similarity of food and artefact senses, one-letter slips) and report each with "
                    "its evidence and score. Nothing is merged: -o writes an alias file to review and pass to "
                    "`foonql normalize --aliases`.",
    )
    duplicates.add_argument("paths", nargs="+", metavar="SRC", help="FOON files, or folders of .txt/.json files")
    duplicates.add_argument("-o", "--output", metavar="FILE", type=output_file, help="write the proposals as an alias file")
    duplicates.add_argument("--format", choices=("text", "json"), default="text")
    duplicates.add_argument("--aliases", metavar="FILE", type=Path,
                            help="apply these aliases first (their merges are not proposed again)")
    duplicates.add_argument("--kind", choices=("object", "motion"), action="append",
                            help="compare only these labels (default: objects and motions)")
    _add_wordnet_options(duplicates)
    duplicates.set_defaults(func=run_duplicates)


def _write_proposals(report: DuplicateReport, path: Path, min_active: float) -> None:
    from foonql import generate_proposals

    with open(path, "w", encoding="utf-8", newline="\n") as file:
        file.writelines(line + "\n" for line in generate_proposals(report, min_active=min_active))


def _find(index: LabelIndex, args: argparse.Namespace, kinds: tuple[str, ...] = ("object", "motion")) -> DuplicateReport:
    from foonql import find_duplicates, open_wordnet

    return find_duplicates(index, open_wordnet(use=not args.no_wordnet), kinds=kinds, min_score=args.min_score)


def run_normalize(args: argparse.Namespace) -> int:
    """Normalise ``args.paths`` into ``args.output``; print a summary and the readers' warnings."""
    from foonql import INDEX_FILE, RECORDS_FILE, normalize_files, read_aliases, read_index

    aliases = read_aliases(args.aliases) if args.aliases else None
    base = read_index(args.index) if args.index else None
    result = normalize_files(args.paths, args.output, aliases=aliases, base=base,
                             extra_outputs=[args.propose] if args.propose else [])
    for warning in result.warnings:
        print(f"warning: {warning}", file=sys.stderr)
    kinds = ", ".join(f"{len(labels)} {kind}s" for kind, labels in result.index.ids.items())
    applied = f", {counted(len(aliases), 'alias', 'aliases')} applied" if aliases else ""
    print(f"normalized {counted(len(result.files), 'file')} into {args.output}{applied}: "
          f"{counted(len(result.index), 'label')} in {args.output / INDEX_FILE} ({kinds}), "
          f"{counted(len(result.changes), 'change')} in {args.output / RECORDS_FILE}")
    if args.propose:
        report = _find(result.index, args)
        _write_proposals(report, args.propose, args.min_active)
        print(f"{counted(len(report.proposals), 'proposed alias', 'proposed aliases')} in {args.propose}; "
              f"{report.wordnet_note}")
    return 0


def _print_text(report: DuplicateReport) -> None:
    print(report.wordnet_note)
    for proposal in report.proposals:
        print(f"{proposal.score:.2f}  {proposal.kind:6}  {proposal.alias} ({proposal.alias_count}) -> "
              f"{proposal.canonical} ({proposal.canonical_count})")
        for evidence in proposal.evidence:
            print(f"      {evidence.rule} {evidence.score:.2f}: {evidence.detail}")
    compared = ", ".join(counted(count, f"{kind} label") for kind, count in report.label_counts.items())
    print(f"{counted(len(report.proposals), 'proposal')} from {compared}")


def run_duplicates(args: argparse.Namespace) -> int:
    """Report the proposed aliases of ``args.paths`` as text or JSON; write them with ``-o``."""
    from foonql import build_label_index, read_aliases, read_inputs

    aliases = read_aliases(args.aliases) if args.aliases else None
    inputs = read_inputs(args.paths)
    if args.output is not None and args.output.resolve() in {path.resolve() for path, _ in inputs}:
        raise FoonValueError(f"refusing to overwrite the input {args.output}")
    index = build_label_index([subgraph for _, subgraph in inputs], aliases=aliases)
    report = _find(index, args, tuple(dict.fromkeys(args.kind or ("object", "motion"))))
    if args.format == "json":
        print(json.dumps({"wordnet_used": report.wordnet_used, "wordnet_note": report.wordnet_note,
                          "label_counts": report.label_counts,
                          "proposals": [asdict(proposal) for proposal in report.proposals]}, indent=1))
    else:
        _print_text(report)
    if args.output is not None:
        _write_proposals(report, args.output, args.min_active)
        print(f"wrote {counted(len(report.proposals), 'proposed alias', 'proposed aliases')} to {args.output}",
              file=sys.stderr)
    return 0
