"""Speed of FoonQL: compiling a 1,000-statement script, and MAKE on the merged FOON-111.

Run from the repository root: ``python3 benchmarks/bench_query.py [--runs N]
[--statements N] [--goals N]``. Prints:

1. **Parse + compile** of a generated script of ``--statements`` statements
   over the embedded recipes (goals as phrases and object literals, kitchen
   expressions, SHOW conditions, analysis options, assertions), each run on a
   fresh session, so the vocabulary of object nodes is built every time.
   Compiling needs the kitchens the script defines, so KITCHEN statements are
   also executed; nothing else is. Target of issue 4: <= 0.5 s.
2. **MAKE on the merged FOON-111** (the packaged dataset): the store loaded and the retrieval index built, one
   ``MAKE <goal> GIVEN kitchen USING <strategy> ;`` statement per goal, timed
   whole through :meth:`Session.run` (parse, resolve, retrieve, validate the
   tree, build the result). Goals: every file's goal node, then other object
   nodes that some unit makes, to ``--goals``. Median and 95th percentile per
   strategy; target: median <= 5 ms.
"""

from __future__ import annotations

import argparse
import random
import statistics
import sys
import time
from pathlib import Path

sys.path.insert(0, str(Path(__file__).resolve().parents[1]))

from benchmarks._shared import FOON111  # noqa: E402
from foonql import kb as knowledge  # noqa: E402
from foonql.query import parse_query, quote_string  # noqa: E402
from foonql.query.compile import compile  # noqa: E402
from foonql.query.execute import execute  # noqa: E402
from foonql.query.render import render_object  # noqa: E402
from foonql.query.session import Session  # noqa: E402

COMPILE_TARGET = 0.5
MAKE_TARGET_MS = 5.0
PHRASES = ("sandwich", "chopped tomato", "sliced tomatoes", "greek salad", "hot chocolate", "water",
           "cooked white rice", "pancakes", "lemonade", "scrambled eggs", "guacamole", "fried rice")
MOTIONS = ("pour", "chop", "slice", "pick-and-place", "stir", "spread")


def object_literal(node) -> str:
    """An object node as a FoonQL literal with every label quoted (read by every version of the grammar)."""
    return render_object(node, bare=False)


def generate_script(kb: knowledge.KnowledgeBase, statements: int, seed: int = 0) -> str:
    """A script over ``kb``'s recipes that compiles without error, one statement per line."""
    rng = random.Random(seed)
    network = kb.network()
    nodes = sorted(network.object_nodes(3).values(), key=str)
    made = sorted({node for unit in network for node in unit.products()}, key=str)
    lines = ['MAKE "water" GIVEN kitchen ;']  # gives the assertions a result to check
    kitchens = ["kitchen"]
    while len(lines) < statements:
        kind = rng.choices(("make", "kitchen", "show", "analysis"), weights=(40, 15, 25, 10))[0]
        if kind == "make":
            goal = quote_string(rng.choice(PHRASES)) if rng.random() < 0.4 else object_literal(rng.choice(made))
            items = ", ".join(object_literal(rng.choice(nodes)) for _ in range(rng.randint(1, 4)))
            lines.append(f"MAKE {goal} GIVEN {rng.choice(kitchens)} + {{ {items} }} - {{ \"knife\" }}"
                         f" USING {rng.choice(('paper', 'optimal'))} ;")
            for _ in range(rng.randint(0, 2)):  # assertions check the MAKE before them
                lines.append(rng.choice(("ASSERT FOUND ;", "ASSERT STEPS <= 5 ;", "ASSERT COST < 9 ;",
                                         f"ASSERT AVOIDS OBJECT {object_literal(rng.choice(nodes))} ;",
                                         f"ASSERT USES MOTION {quote_string(rng.choice(MOTIONS))} ;")))
        elif kind == "kitchen":
            name = f"k{len(lines)}"
            items = ", ".join(object_literal(rng.choice(nodes)) for _ in range(rng.randint(1, 6)))
            lines.append(f"KITCHEN {name} = {rng.choice(kitchens)} + {{ {items} }} ;")
            kitchens.append(name)
        elif kind == "show":
            lines.append(f"SHOW UNITS WHERE motion = {quote_string(rng.choice(MOTIONS))} AND "
                         f"(input HAS {object_literal(rng.choice(nodes))} OR NOT state LIKE \"%cut%\") LIMIT 5 ;")
        else:
            lines.append(rng.choice(("CENTRALITY katz OF objects AT LEVEL 1 TOP 10 ;", "STATS ;",
                                     "FREQUENCY OF motions TOP 10 BOTTOM 3 ;", "PROJECTION AT LEVEL 3 ;")))
    return "\n".join(lines[:statements]) + "\n"


def compile_script(kb: knowledge.KnowledgeBase, text: str) -> tuple[float, float, int]:
    """Parse and compile ``text`` in a fresh session: (parse seconds, compile seconds, statements)."""
    runtime = Session(kb).runtime
    start = time.perf_counter()
    script = parse_query(text, "generated.fql")
    parsed = time.perf_counter()
    first, *rest = script.statements
    last = execute(compile(first, runtime.context(text)), runtime, text)
    for statement in rest:
        op = compile(statement, runtime.context(text))
        if op.kind == "kitchen":
            execute(op, runtime, text)
            runtime.bindings.last = last
    return parsed - start, time.perf_counter() - parsed, len(script.statements)


def bench_compile(runs: int, statements: int) -> None:
    kb = knowledge.default_kb()
    text = generate_script(kb, statements)
    times = [compile_script(kb, text) for _ in range(runs)]
    total = [parse + compiled for parse, compiled, _ in times]
    print(f"parse + compile {times[0][2]} statements ({len(text):,} characters) on recipes/: median "
          f"{statistics.median(total):.3f} s of {runs} (parse {statistics.median(t[0] for t in times):.3f} s, "
          f"compile {statistics.median(t[1] for t in times):.3f} s); target <= {COMPILE_TARGET} s")


def _percentile(values: list[float], share: float) -> float:
    ordered = sorted(values)
    return ordered[min(len(ordered) - 1, round(share * (len(ordered) - 1)))]


def bench_make(goal_count: int, seed: int) -> None:
    if not FOON111.is_dir():
        print(f"FOON-111 is missing at {FOON111}; MAKE not measured")
        return
    kb = knowledge.open_kb()
    start = time.perf_counter()
    knowledge.load(kb, [FOON111], show_progress=False)
    loaded = time.perf_counter() - start
    start = time.perf_counter()
    vocabulary = Session(kb).runtime.views.vocabulary()
    read = time.perf_counter() - start
    goals = sorted((vocabulary.nodes[key] for key in vocabulary.goals), key=str)
    others = sorted((node for key, node in vocabulary.nodes.items()
                     if key in vocabulary.producers and key not in vocabulary.goals), key=str)
    goals += random.Random(seed).sample(others, max(0, goal_count - len(goals)))
    print(f"FOON-111: loaded in {loaded:.2f} s ({kb.unit_count()} units), network read in {read:.2f} s; "
          f"{len(goals)} goals ({len(vocabulary.goals)} file goals, then nodes that units make)")
    for strategy in ("paper", "optimal"):
        session = Session(kb)  # a session per strategy: nothing cached from the other one
        start = time.perf_counter()
        session.runtime.views.index(3)
        session.run(f"MAKE {object_literal(goals[0])} GIVEN kitchen USING {strategy} ;")
        setup = time.perf_counter() - start
        walls, cpus, found = [], [], 0
        for goal in goals:
            text = f"MAKE {object_literal(goal)} GIVEN kitchen USING {strategy} ;"
            wall, cpu = time.perf_counter(), time.process_time()
            result, = session.run(text)
            walls.append((time.perf_counter() - wall) * 1000)
            cpus.append((time.process_time() - cpu) * 1000)
            found += result.found
        print(f"  MAKE ... USING {strategy:7}: found {found}/{len(goals)}; median {statistics.median(walls):.2f} ms"
              f" (CPU {statistics.median(cpus):.2f} ms), p95 {_percentile(walls, 0.95):.2f} ms, max "
              f"{max(walls):.1f} ms; target median <= {MAKE_TARGET_MS} ms; set-up (index, vocabulary, "
              f"kitchen tables, first MAKE) {setup:.2f} s")


def main() -> None:
    parser = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    parser.add_argument("--runs", type=int, default=5, help="compilations to take the median of")
    parser.add_argument("--statements", type=int, default=1000, help="statements in the generated script")
    parser.add_argument("--goals", type=int, default=150, help="goals of the FOON-111 MAKE statements")
    parser.add_argument("--seed", type=int, default=0)
    options = parser.parse_args()
    bench_compile(options.runs, options.statements)
    bench_make(options.goals, options.seed)


if __name__ == "__main__":
    main()
