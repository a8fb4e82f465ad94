"""SIGKILL ``foonql load`` and ``foonql run --writable`` while they write to a disk store: 0 partial or unopenable stores.

For each kind, a real process writes FOON-111 (all 111 files) into a copy of a
store holding the embedded recipes and is killed with SIGKILL at a random
point of the time an uninterrupted run writes for (from the load's checkpoint
appearing to the process's end: the bulk load, its compaction, the commit, a
script's INSERT after it). After each kill the store must open and hold exactly
one state the command passes through: as before, loaded, or (a script) loaded
and then marked by its insert. The harness is ``tests/killing.py``, which the
slow test ``tests/rdf/test_kill_stress.py`` runs with fewer kills.

    .venv/bin/python benchmarks/bench_kills.py              # 20 kills per kind
    .venv/bin/python benchmarks/bench_kills.py --kills 5 --kinds load
"""

from __future__ import annotations

import argparse
import statistics
import sys
import tempfile
from collections import Counter
from pathlib import Path

sys.path.insert(0, str(Path(__file__).resolve().parents[1]))

from foonql.kb import dataset_dir  # noqa: E402
from foonql.formats import iter_foon_files  # noqa: E402
from tests.killing import KINDS, KillBench  # noqa: E402


def main() -> None:
    parser = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    parser.add_argument("--kills", type=int, default=20, help="kills per kind (default 20)")
    parser.add_argument("--kinds", nargs="*", choices=KINDS, default=list(KINDS))
    parser.add_argument("--seed", type=int, default=15)
    args = parser.parse_args()
    files = list(iter_foon_files([dataset_dir("foon-111")]))
    with tempfile.TemporaryDirectory(prefix="foonql-kills-") as scratch:
        bench = KillBench(Path(scratch), files)
        print(f"{len(files)} FOON-111 files into a store holding the embedded recipes; states: "
              + ", ".join(f"{name} {len(state):,} triples" for name, state in bench.states.items()))
        print(f"{'kind':<8}{'kills':>6}{'mid-write':>11}{'before':>8}{'loaded':>8}{'marked':>8}{'partial':>9}"
              f"{'unopenable':>12}  kill point, s into the write: median (min-max)")
        total = Counter()
        for kind in args.kinds:
            outcomes = list(bench.run(args.kills, [kind], args.seed))
            states = Counter(outcome.state for outcome in outcomes)
            partial = sum(outcome.opened and outcome.state is None for outcome in outcomes)
            unopenable = sum(not outcome.opened for outcome in outcomes)
            mid = sum(outcome.mid_write for outcome in outcomes)
            points = [outcome.after for outcome in outcomes]
            total.update(kills=len(outcomes), partial=partial, unopenable=unopenable)
            print(f"{kind:<8}{len(outcomes):>6}{mid:>11}{states['before']:>8}{states['loaded']:>8}"
                  f"{states['marked']:>8}{partial:>9}{unopenable:>12}  {statistics.median(points):.2f} "
                  f"({min(points):.2f}-{max(points):.2f})", flush=True)
        print(f"{total['kills']} SIGKILLs: {total['partial']} partial, {total['unopenable']} unopenable stores "
              "(mid-write: the load's checkpoint was still there, so the next open rolled it back)")


if __name__ == "__main__":
    main()
