"""``foonql tui``: the terminal UI (Textual) over a knowledge base."""

from __future__ import annotations

import argparse

from foonql.cli._generalise import add_categories_options
from foonql.cli._load import add_kb_option

__all__ = ["register", "run_tui"]


def register(subparsers: argparse._SubParsersAction) -> None:
    """Add the ``tui`` subcommand."""
    parser = subparsers.add_parser(
        "tui", help="the terminal UI: query, browse, analyse, annotate, simulate",
        description="Open the terminal UI on a knowledge base: a FoonQL editor with results and task "
                    "trees, a browser of objects, states, motions and units, centrality and frequency "
                    "charts, an annotation form for new videos, and the simulation's step log. "
                    "F1 lists the keys; docs/tui.md describes the tabs.",
    )
    add_kb_option(parser)
    parser.add_argument("--writable", action="store_true",
                        help="allow SPARQL updates (INSERT, DELETE, ...) in the Query tab, refused otherwise")
    add_categories_options(parser, senses=False)
    parser.set_defaults(func=run_tui)


def run_tui(args: argparse.Namespace) -> int:
    """Run the app until the user quits."""
    from foonql.tui import FoonqlApp  # Textual and the widgets load only for this command

    FoonqlApp(args.kb, writable=args.writable, create=args.create, wait=args.wait,
              categories=args.categories).run()
    return 0
