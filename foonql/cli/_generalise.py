"""``foonql generalise``: FOON-GEN's object categories for a knowledge base, and the compressed network's size."""

from __future__ import annotations

import argparse
import json
import sys
from pathlib import Path

from foonql.cli._load import add_kb_option, open_kb_from_args
from foonql.cli._paths import output_file
from foonql.wording import counted

__all__ = ["register", "add_categories_options", "run_generalise"]


def add_categories_options(parser: argparse.ArgumentParser, senses: bool = True) -> None:
    """Add ``--categories FILE`` (and ``--senses FILE``): where FOON-GEN's categories come from."""
    parser.add_argument("--categories", metavar="FILE", type=Path,
                        help="a categories file (label, category[, synset]; `foonql generalise -o` writes one) "
                             "instead of the categories derived from WordNet")
    if senses:
        parser.add_argument("--senses", metavar="FILE", type=Path,
                            help="a senses file choosing each label's WordNet sense (for derived categories)")


def register(subparsers: argparse._SubParsersAction) -> None:
    """Add the ``generalise`` subcommand (and its spelling ``generalize``)."""
    for name in ("generalise", "generalize"):
        parser = subparsers.add_parser(
            name, help="derive FOON-GEN's object categories; show the compressed network's size",
            description="Give each object label of the knowledge base a category from the WordNet hypernyms of "
                        "its sense (or read them from --categories), compress the network by them (objects "
                        "written as their categories, equal units merged) and print its size. -o writes the "
                        "categories file to edit and pass back with --categories (here, to `foonql run` and "
                        "`foonql tui`, for MAKE ... WITH GENERALISATION).",
        )
        add_kb_option(parser)
        add_categories_options(parser)
        parser.add_argument("--min-depth", type=int, default=7, metavar="N",
                            help="the least WordNet depth of a category (default 7: vegetable, not food)")
        parser.add_argument("--max-distance", type=int, default=3, metavar="N",
                            help="the most hypernym links from a label's sense to its category (default 3)")
        parser.add_argument("--level", type=int, choices=(1, 2, 3), default=3,
                            help="the hierarchy level at which units are merged (default 3)")
        parser.add_argument("-o", "--output", metavar="FILE", type=output_file, help="write the categories file")
        parser.add_argument("--network", metavar="FILE", type=output_file,
                            help="write the compressed network as a FOON text file (objects as their categories)")
        parser.add_argument("--members", action="store_true", help="list every category with its labels")
        parser.add_argument("--format", choices=("text", "json"), default="text")
        parser.set_defaults(func=run_generalise)


def run_generalise(args: argparse.Namespace) -> int:
    """Print the categories' and the compressed network's sizes (text or JSON); write the file with ``-o``."""
    from foonql import categories_for, compress_network, write_categories, write_foon

    network = open_kb_from_args(args).network()
    categories = categories_for(network.units, categories_file=args.categories, senses_file=args.senses,
                                min_depth=args.min_depth, max_distance=args.max_distance)
    compressed = compress_network(network.units, categories.mapping, args.level)
    sizes = compressed.summary()
    if args.format == "json":
        print(json.dumps({"origin": categories.origin, "level": args.level, "sizes": sizes,
                          "categories": {category: {"synset": categories.synsets.get(category), "labels": labels}
                                         for category, labels in categories.members().items()}}, indent=1))
    else:
        print(f"{counted(len(categories), 'label')} in {counted(sizes['categories'], 'category', 'categories')}, "
              f"from {categories.origin}")
        print(f"compressed network (level {args.level}): {counted(sizes['units'], 'unit')} -> "
              f"{sizes['generic_units']} ({sizes['units_kept']:.1%}), {counted(sizes['objects'], 'object node')} -> "
              f"{sizes['generic_objects']} ({sizes['generic_objects'] / max(sizes['objects'], 1):.1%})")
        if args.members:
            for category, labels in categories.members().items():
                synset = categories.synsets.get(category)
                print(f"  {category}{f' ({synset})' if synset else ''}: {', '.join(labels)}")
    if args.output is not None:
        write_categories(categories, args.output)
        print(f"wrote {counted(len(categories), 'label')} to {args.output}", file=sys.stderr)
    if args.network is not None:
        write_foon(compressed.units, args.network)
        print(f"wrote {counted(len(compressed), 'unit')} of the compressed network to {args.network}", file=sys.stderr)
    return 0
