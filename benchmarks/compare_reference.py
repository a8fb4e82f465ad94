"""foonql side by side with the reference FOON tools' outputs in ``../shared/reference/``.

These outputs are not part of the project (a user's clone has nothing beside it), so this
script, not the test suite, holds foonql to them; it says so and stops when they are absent.
It prints, and exits 1 if a check fails:

1. the reference tools' merged FOON-111 file is read: its units at levels 3 and 1, and
   every motion time it writes is one of the dataset's own;
2. reachability agrees with the reference tools' own check on their 36 goals and kitchen.

Run ``python benchmarks/compare_reference.py``; ``FOONQL_SHARED`` overrides where the shared
folder is.
"""

from __future__ import annotations

import json
import os
import sys
from collections import Counter
from pathlib import Path

from foonql.algorithms import TaskTreeRetriever, build_index
from foonql.formats import parse_foon, read_foon
from foonql.kb import dataset_dir

ROOT = Path(__file__).resolve().parents[1]
REFERENCE = Path(os.environ.get("FOONQL_SHARED", ROOT.parent / "shared")) / "reference"
MERGED = "FOON-111-merged-by-fga-6e1b1b2.txt"
RUN = "retrieval-fga-6e1b1b2.json"


def _check(name: str, ok: bool, detail: str) -> bool:
    print(f"{'ok  ' if ok else 'FAIL'}  {name}: {detail}")
    return ok


def check_merged_file() -> list[bool]:
    """The reference merged file: its unit counts, and its times are the dataset's."""
    merged = read_foon(REFERENCE / MERGED)
    level3 = len({unit.key(3) for unit in merged.units})
    level1 = len({unit.key(1) for unit in merged.units})
    read = Counter((unit.motion.motion_type, unit.motion.start, unit.motion.end)
                   for path in sorted(dataset_dir("foon-111").glob("*.txt")) for unit in read_foon(path).units)
    times = Counter((unit.motion.motion_type, unit.motion.start, unit.motion.end) for unit in merged.units)
    strange = [warning for warning in merged.warnings if "unusual time" not in warning]
    return [
        _check("reference merged file read", len(merged.units) == 2211,
               f"{len(merged.units)} units (the reference: 2211), {level3} unique at level 3, {level1} at level 1 (1924)"),
        _check("its times are the dataset's", not times - read, f"{sum((times - read).values())} times not in the dataset"),
        _check("its warnings are only unusual times", not strange, f"{len(strange)} other warnings"),
    ]


def check_reachability() -> list[bool]:
    """Reachability of the reference's 36 goals from their kitchen, against their own check."""
    run = json.loads((REFERENCE / RUN).read_text())
    index = build_index(read_foon(REFERENCE / MERGED).units)
    kitchen = parse_foon(run["kitchen_txt"] + "\nM\tkitchen\n//\n", "kitchen").units[0].input_nodes
    available = TaskTreeRetriever(index, kitchen).reachability.available
    agree = 0
    for entry in run["goals"]:
        goal, check = entry["goal"], entry["independent_makeability_check"]
        wanted = (goal["object_label"], frozenset(goal["state_labels"]))
        candidates = [item for item, node in enumerate(index.nodes) if node.key(2) == wanted]
        agree += (len(candidates) == check["n_candidates"]
                  and sum(item in available for item in candidates) == check["n_makeable"])
    total = len(run["goals"])
    return [_check("reachability agrees with the reference's check", agree == total, f"{agree} of {total} goals")]


def main() -> int:
    if not (REFERENCE / MERGED).is_file():
        print(f"skipped: the reference tools' outputs are not at {REFERENCE} (set FOONQL_SHARED)")
        return 0
    results = [*check_merged_file(), *check_reachability()]
    print(f"{sum(results)} passed, {len(results) - sum(results)} failed")
    return 0 if all(results) else 1


if __name__ == "__main__":
    sys.exit(main())
