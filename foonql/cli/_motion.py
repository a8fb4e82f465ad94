"""``foonql motion ...``: list, fit, generate and regenerate motion-harmonics models."""

from __future__ import annotations

import argparse
import sys
import time
from collections.abc import Callable, Sequence
from pathlib import Path

from typing import TYPE_CHECKING

from foonql.cli._paths import output_file
from foonql.errors import MotionError
from foonql.wording import counted

if TYPE_CHECKING:
    from foonql import MotionModel

__all__ = ["register", "parse_at", "run_list", "run_fit", "run_generate", "run_regenerate"]


def register(subparsers: argparse._SubParsersAction) -> None:
    """Add the ``motion`` subcommand and its own subcommands."""
    parser = subparsers.add_parser(
        "motion",
        help="motion harmonics: list, fit, generate and regenerate motion models",
        description="Motion harmonics (Paulius et al. 2016): models learned from demonstrations "
                    "in motions/, and new trajectories generated under constraints.",
    )
    common = argparse.ArgumentParser(add_help=False)
    common.add_argument("--motions", type=Path, default=None, metavar="DIR",
                        help="the motion library folder (default: motions/ or $FOONQL_MOTIONS)")
    actions = parser.add_subparsers(dest="motion_command", required=True, metavar="ACTION")

    listing = actions.add_parser("list", parents=[common],
                                 help="the models, their aliases, T and harmonics")
    listing.set_defaults(func=run_list)

    fit = actions.add_parser("fit", parents=[common], help="refit models from the stored demonstrations")
    fit.add_argument("types", nargs="*", metavar="TYPE", help="motion types to fit")
    fit.add_argument("--all", action="store_true", help="fit every type in the library")
    fit.add_argument("--variance", type=float, default=None,
                     help="keep harmonics explaining this share of each degree's variance")
    fit.add_argument("--harmonics", type=int, default=None, metavar="M",
                     help="keep exactly M harmonics per degree")
    fit.add_argument("--basis", type=int, default=None, metavar="N",
                     help="cubic B-spline basis functions for smoothing")
    fit.set_defaults(func=run_fit)

    generate = actions.add_parser(
        "generate", parents=[common], help="generate a trajectory meeting constraints; CSV t,x,y,z,phi,theta,psi",
        description="Generate a trajectory of TYPE meeting the constraints, e.g. "
                    "foonql motion generate pour --at 1:x=1,y=0.5 --at 490:x=0.3,y=0.3 "
                    "--lambda 1e-6 -o pour.csv",
    )
    generate.add_argument("type", metavar="TYPE", help="a FOON motion type or alias")
    generate.add_argument("--at", action="append", default=[], type=parse_at, metavar="T:DEG=V,...",
                          help="constrain degrees at time step T (metres, radians); repeatable")
    generate.add_argument("--lambda", dest="lam", type=float, default=1e-6, metavar="L",
                          help="weight of the demonstrations' prior (default 1e-6)")
    generate.add_argument("-o", "--output", type=output_file, default=None, metavar="FILE.csv",
                          help="write the CSV here (default: standard output)")
    generate.add_argument("--plot", type=output_file, default=None, metavar="FILE.png",
                          help="draw the demonstrations, the mean and the trajectory")
    generate.set_defaults(func=run_generate)

    regenerate = actions.add_parser(
        "regenerate", parents=[common], help="remake the seeded demonstrations and fit the models, bit for bit")
    regenerate.add_argument("types", nargs="*", metavar="TYPE",
                            help="motion types (default: every demonstrated type)")
    regenerate.set_defaults(func=run_regenerate)


def parse_at(text: str) -> tuple[int, dict[str, float]]:
    """Parse ``T:deg=value,deg=value`` into ``(T, {deg: value})``.

    >>> parse_at("490:x=0.3,y=0.3")
    (490, {'x': 0.3, 'y': 0.3})
    """
    head, sep, body = text.partition(":")
    try:
        t = int(head)
        pairs = [item.split("=") for item in body.split(",")]
        pose = {name.strip(): float(value) for name, value in pairs}
    except ValueError:
        raise argparse.ArgumentTypeError(
            f"expected T:degree=value,... (e.g. 490:x=0.3,y=0.3), got {text!r}"
        ) from None
    if not sep or not pose:
        raise argparse.ArgumentTypeError(f"expected T:degree=value,... after the time step, got {text!r}")
    return t, pose


def _directory(args: argparse.Namespace) -> Path:
    from foonql import motions_dir

    return motions_dir() if args.motions is None else args.motions


def _describe(model: MotionModel) -> str:
    from foonql import DEGREES

    harmonics = " ".join(f"{name}:{m}" for name, m in zip(DEGREES, model.n_harmonics.tolist()))
    return (f"{model.motion_type}: T={model.length}, {counted(model.n_trials, 'trial')}, M {harmonics}, "
            f"explained {model.explained.min():.1%}-{model.explained.max():.1%}")


def run_list(args: argparse.Namespace) -> int:
    """Print one line per model of the library."""
    from foonql import load_library

    for model in load_library(_directory(args)):
        aliases = f" (also {', '.join(model.aliases)})" if model.aliases else ""
        print(_describe(model) + aliases)
    return 0


def _each(types: Sequence[str], work: Callable[[str], MotionModel], verb: str) -> int:
    """Run ``work`` on every type; progress on a terminal's stderr, one summary line each on stdout."""
    show = sys.stderr.isatty()
    for index, name in enumerate(types, 1):
        if show:
            print(f"\r{verb} {name} ({index}/{len(types)})...\033[K", end="", file=sys.stderr, flush=True)
        start = time.perf_counter()
        model = work(name)
        if show:
            print("\r\033[K", end="", file=sys.stderr, flush=True)
        print(f"{_describe(model)} [{time.perf_counter() - start:.1f} s]")
    return 0


def run_fit(args: argparse.Namespace) -> int:
    """Refit the named types (or all) from their stored demonstrations."""
    from foonql import load_library
    from foonql import refit_motion

    directory = _directory(args)
    if args.all == bool(args.types):
        raise MotionError("Name the motion types to fit, or give --all (not both).")
    if args.all:
        types = sorted(path.parent.name for path in directory.glob("*/demonstrations.npz"))
        if not types:
            raise MotionError(f"{directory}: no demonstrations to fit.")
    else:
        library = load_library(directory)
        types = [library.resolve(name) or name for name in args.types]
    settings = {key: value for key, value in (("variance", args.variance),
                                              ("n_harmonics", args.harmonics),
                                              ("n_basis", args.basis)) if value is not None}
    return _each(types, lambda name: refit_motion(name, directory, **settings), "fitting")


def run_regenerate(args: argparse.Namespace) -> int:
    """Remake demonstrations and models of the named types (default: all demonstrated types)."""
    from foonql import MOTION_SPECS
    from foonql import regenerate_motion

    unknown = [name for name in args.types if name not in MOTION_SPECS]
    if unknown:
        raise MotionError(f"No demonstration generator for {', '.join(map(repr, unknown))}; "
                          f"known: {', '.join(MOTION_SPECS)}.")
    directory = _directory(args)
    types = list(args.types) or list(MOTION_SPECS)
    return _each(types, lambda name: regenerate_motion(name, directory), "regenerating")


def run_generate(args: argparse.Namespace) -> int:
    """Generate one trajectory; write its CSV (and optionally a plot)."""
    from foonql import load_library
    from foonql import generate_trajectory
    from foonql import format_csv, write_csv

    model = load_library(_directory(args)).lookup(args.type)
    constraints: dict[int, dict[str, float]] = {}
    for t, pose in args.at:
        constraints.setdefault(t, {}).update(pose)
    trajectory = generate_trajectory(model, constraints, args.lam)
    if args.output is None:
        sys.stdout.write(format_csv(trajectory))
    else:
        write_csv(trajectory, args.output)
        print(f"wrote {args.output} ({counted(len(trajectory), 'step')} of {model.motion_type})")
    if args.plot is not None:
        from foonql import plot_generation  # matplotlib only when a plot is asked for

        plot_generation(model, trajectory, args.plot)
        if args.output is not None:
            print(f"wrote {args.plot}")
    return 0
