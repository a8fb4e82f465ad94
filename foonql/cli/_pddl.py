"""``foonql export --format pddl``: the PDDL domain and problem of making one goal from a kitchen."""

from __future__ import annotations

import argparse
import sys

from foonql.cli._paths import STDOUT
from foonql.errors import FoonValueError
from foonql.wording import counted

__all__ = ["export_pddl"]


def export_pddl(args: argparse.Namespace) -> int:
    """Write the domain and problem for ``--goal`` and ``--kitchen``: ``NAME.pddl`` gives ``NAME_domain.pddl``
    and ``NAME_problem.pddl``, another path a folder holding ``domain.pddl`` and ``problem.pddl``."""
    from foonql import Vocabulary, build_index, default_kitchen, pddl_for_goal, read_kitchen, write_pddl
    from foonql.cli._load import open_kb_from_args

    if not args.goal:
        raise FoonValueError("--format pddl needs --goal PHRASE: the object to make, as MAKE names it")
    if args.output == STDOUT:
        raise FoonValueError("--format pddl writes two files (a domain and a problem); give -o NAME.pddl")
    with open_kb_from_args(args) as kb:
        network = kb.network()
        index = build_index(network, args.level)
        goal = Vocabulary(network).resolve_phrase(args.goal)
        kitchen = read_kitchen(args.kitchen) if args.kitchen else default_kitchen(index)
        task = pddl_for_goal(index, goal, kitchen, goal.label)
        domain, problem = write_pddl(task, args.output)
    print(f"wrote {domain} ({counted(len(task.actions), 'operator')}) and {problem} "
          f"({counted(len(task.init), 'kitchen object')}) for {goal}", file=sys.stderr)
    if not task.actions and task.goal not in task.init:
        print("warning: the kitchen cannot make the goal: the problem has no plan", file=sys.stderr)
    return 0
