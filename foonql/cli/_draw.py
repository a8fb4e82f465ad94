"""``foonql draw [SOURCE] -o FILE.png``: draw functional units in the style of the FOON papers."""

from __future__ import annotations

import argparse
import difflib
from pathlib import Path

from typing import TYPE_CHECKING

from foonql.choices import MAX_DRAWN_UNITS
from foonql.cli._load import add_kb_option, open_kb_from_args
from foonql.cli._paths import output_file
from foonql.errors import FoonValueError
from foonql.wording import counted

if TYPE_CHECKING:
    from foonql import FunctionalUnit

__all__ = ["register", "run_draw", "parse_positions"]


def register(subparsers: argparse._SubParsersAction) -> None:
    """Add the ``draw`` subcommand."""
    parser = subparsers.add_parser(
        "draw", help="draw functional units: object circles, motion squares",
        description="Draw functional units as the FOON papers do: object nodes as circles labelled "
                    "'name (states)', motion nodes as squares. SOURCE is a FOON file (.txt or .json) or "
                    "the name of a source file in the knowledge base; without it, every unit of the "
                    "knowledge base. --units, --motion and --object narrow the selection.",
    )
    parser.add_argument("source", nargs="?", default=None, metavar="SOURCE",
                        help="a FOON file, or a source name in the knowledge base (see foonql stats)")
    add_kb_option(parser)
    parser.add_argument("-o", "--output", type=output_file, required=True, metavar="FILE.png|FILE.svg")
    parser.add_argument("--units", type=parse_positions, default=None, metavar="1-3,7",
                        help="only the units at these 1-based positions (in file or knowledge-base order)")
    parser.add_argument("--motion", default=None, help="only units with this motion type")
    parser.add_argument("--object", default=None, help="only units with this object among inputs or outputs")
    parser.add_argument("--title", default=None, help="a title (default: the source)")
    parser.add_argument("--max-units", type=int, default=MAX_DRAWN_UNITS, metavar="N",
                        help=f"refuse to draw more than N units (default {MAX_DRAWN_UNITS})")
    parser.set_defaults(func=run_draw)


def parse_positions(text: str) -> frozenset[int]:
    """``"1-3,7"`` -> {1, 2, 3, 7}."""
    positions: set[int] = set()
    try:
        for part in filter(None, (piece.strip() for piece in text.split(","))):
            first, _, last = part.partition("-")
            positions.update(range(int(first), int(last or first) + 1))
    except ValueError:
        raise argparse.ArgumentTypeError(f"expected positions like 1-3,7, got {text!r}") from None
    return frozenset(positions)


def _units_of(args: argparse.Namespace) -> list[FunctionalUnit]:
    from foonql import read_subgraph

    if args.source is not None and Path(args.source).is_file():
        return list(read_subgraph(args.source).units)
    with open_kb_from_args(args) as kb:
        if args.source is None:
            return kb.network().units
        names = kb.source_files()
        if args.source not in names:
            near = [name for name in names if args.source.casefold() in name.casefold()][:3]
            near = near or difflib.get_close_matches(args.source, list(names), n=3)
            hint = f"; nearest known: {', '.join(near)}" if near else ""
            raise FoonValueError(f"{args.source!r} is neither a file nor a source of {kb.location}{hint}")
        return [unit for unit in kb.network() if args.source in unit.sources]


def run_draw(args: argparse.Namespace) -> int:
    """Draw the selected units to ``args.output``."""
    from foonql import draw_units, select_units

    units = select_units(_units_of(args), motion=args.motion, object=args.object, positions=args.units)
    title = args.title if args.title is not None else (args.source or "")
    path = draw_units(units, args.output, title=title or None, max_units=args.max_units)
    print(f"drew {counted(len(units), 'unit')} to {path}")
    return 0
