"""``foonql expand`` (FOON-EXP: derived units by similar objects) and ``foonql senses`` (the senses file)."""

from __future__ import annotations

import argparse
import json
import sys
import time

from foonql.cli._load import add_kb_option, open_kb_from_args
from foonql.cli._paths import output_file
from foonql.cli._run import add_senses_option
from foonql.wording import counted

__all__ = ["register", "run_expand", "run_senses"]

MEASURES = ("wup", "path")


def _threshold(text: str) -> float:
    try:
        value = float(text)
    except ValueError:
        raise argparse.ArgumentTypeError(f"expected a number, found {text!r}") from None
    if not 0 < value <= 1:
        raise argparse.ArgumentTypeError(f"a similarity threshold is above 0 and at most 1, not {text}")
    return value


def register(subparsers: argparse._SubParsersAction) -> None:
    """Add the ``expand`` and ``senses`` subcommands."""
    expand = subparsers.add_parser(
        "expand", help="add the units made by substituting similar objects (FOON-EXP), marked as derived",
        description="FOON-EXP (Paulius et al., ICRA 2018): for every annotated unit and every object label of "
                    "it, the unit with that label replaced by each label of the knowledge base at least "
                    "THRESHOLD similar (Wu-Palmer over WordNet) is added as a derived unit, with its "
                    "provenance (PROV-O). All or nothing; expanding again adds nothing. MAKE uses derived "
                    "units only WITH EXPANSION.",
    )
    add_kb_option(expand)
    expand.add_argument("--threshold", type=_threshold, default=0.9, metavar="T",
                        help="the least similarity of a substitute (default 0.9, as the reference tools)")
    expand.add_argument("--measure", choices=MEASURES, default="wup",
                        help="wup (Wu-Palmer, default) or path similarity")
    add_senses_option(expand)
    expand.add_argument("--format", choices=("text", "json"), default="text")
    expand.set_defaults(func=run_expand)

    senses = subparsers.add_parser(
        "senses", help="write the WordNet sense of each object label, a file to edit and pass as --senses",
        description="List the WordNet sense that each object label of the knowledge base stands for when "
                    "similarity is measured (EXPAND, ALLOW SUBSTITUTES), with the other senses it could take. "
                    "Edit the file and pass it with --senses FILE.",
    )
    add_kb_option(senses)
    senses.add_argument("-o", "--output", metavar="FILE", type=output_file, help="write the file here (default: print)")
    add_senses_option(senses)
    senses.set_defaults(func=run_senses)


def _similarity(args: argparse.Namespace):
    from foonql import Similarity, open_wordnet, packaged_senses, read_senses

    return Similarity(open_wordnet(), read_senses(args.senses) if args.senses else packaged_senses())


def run_expand(args: argparse.Namespace) -> int:
    """Expand ``--kb`` at ``--threshold``; print what was added."""
    from foonql import expand_kb

    similarity = _similarity(args)
    with open_kb_from_args(args) as kb:
        start = time.perf_counter()
        report = expand_kb(kb, args.threshold, similarity=similarity, measure=args.measure)
        seconds = time.perf_counter() - start
        location = kb.location
    if args.format == "json":
        print(json.dumps({"threshold": report.threshold, "measure": report.measure, "derived": report.proposed,
                          "added": report.added, "known": report.known, "triples_added": report.triples_added,
                          "derived_units": report.derived_total, "seconds": round(seconds, 3)}))
    else:
        print(f"expanded {location} at {report.measure} >= {report.threshold:g}: "
              f"{counted(report.proposed, 'unit')} derived, {report.added} new, {report.known} already there; "
              f"{counted(report.derived_total, 'derived unit')} in all ({seconds:.1f} s)")
    return 0


def run_senses(args: argparse.Namespace) -> int:
    """Write (or print) the senses file of the object labels of ``--kb``."""
    similarity = _similarity(args)
    with open_kb_from_args(args) as kb:
        labels = {node.label for unit in kb.network() for node in (*unit.input_nodes, *unit.output_nodes)}
    lines = [line + "\n" for line in similarity.generate_senses(labels)]
    similarity.save()
    if args.output is None:
        sys.stdout.writelines(lines)
    else:
        with open(args.output, "w", encoding="utf-8", newline="\n") as file:
            file.writelines(lines)
        print(f"wrote the senses of {counted(len(labels), 'object label')} to {args.output}", file=sys.stderr)
    return 0
