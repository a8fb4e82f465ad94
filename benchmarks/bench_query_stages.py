"""Parse and parse + compile of 1,000 FoonQL statements, as a ratio to a baseline revision.

Run from the repository root: ``python3 benchmarks/bench_query_stages.py [--baseline REV]
[--runs N] [--statements N]``. The two scripts are those of ``bench_query_parse.py``
(every statement kind, parse only) and ``bench_query.py`` (a script over the embedded
recipes that compiles without error; its KITCHEN statements are executed, nothing else).
The package of ``--baseline`` (default ``HEAD``) is taken out with ``git archive`` into a
temporary folder; each run times the baseline and the working tree in turn, each in a
fresh interpreter, so the ratios come from the same minutes of this shared machine.
Prints, per measure, the median seconds of each and the median ratio (working tree /
baseline) with the lowest and highest ratio of the runs.
"""

from __future__ import annotations

import argparse
import json
import os
import statistics
import subprocess
import sys
import tarfile
import tempfile
import time
from pathlib import Path

ROOT = Path(__file__).resolve().parents[1]
_PACKAGE_FOLDERS = ("foonql", "recipes", "motions", "ontology")


def _child(package_root: str, parse_file: str, compile_file: str) -> None:
    """Time one parse of ``parse_file`` and one parse + compile of ``compile_file``; print JSON."""
    sys.path.insert(0, package_root)
    from foonql import kb as knowledge
    from foonql.query import parse_query

    parse_text = Path(parse_file).read_text(encoding="utf-8")
    compile_text = Path(compile_file).read_text(encoding="utf-8")
    kb = knowledge.default_kb()
    kb.network()
    compile_all = _compiler(kb)
    compile_all(compile_text)  # warm: imports, first-use caches of both versions
    start = time.perf_counter()
    parse_query(parse_text, "generated.fql")
    parse = time.perf_counter() - start
    start = time.perf_counter()
    count = compile_all(compile_text)
    both = time.perf_counter() - start
    print(json.dumps({"parse": parse, "parse_compile": both, "statements": count}))


def _compiler(kb):
    """``compile_all(text)`` for the version of foonql imported: parse, then compile each statement."""
    from foonql.query import parse_query

    try:
        from foonql.query.compile import compile_statement
        from foonql.query.execute import Workspace, execute
        from foonql.query.plan import KitchenOp
    except ImportError:
        compile_statement = None
    if compile_statement is not None:  # before issue 13: compile against a Workspace
        def compile_all(text: str) -> int:
            workspace = Workspace(kb)
            first, *rest = parse_query(text, "generated.fql").statements
            last = execute(compile_statement(first, workspace, text), workspace, text)
            for statement in rest:
                op = compile_statement(statement, workspace, text)
                if isinstance(op, KitchenOp):
                    execute(op, workspace, text)
                    workspace.last = last
            return 1 + len(rest)
        return compile_all

    from foonql.query import Session
    from foonql.query.compile import compile
    from foonql.query.execute import execute

    def compile_all(text: str) -> int:
        session = Session(kb)
        first, *rest = parse_query(text, "generated.fql").statements
        runtime = session.runtime
        last = execute(compile(first, runtime.context(text)), runtime, text)
        for statement in rest:
            op = compile(statement, runtime.context(text))
            if op.kind == "kitchen":
                execute(op, runtime, text)
                runtime.bindings.last = last
        return 1 + len(rest)
    return compile_all


def _run_child(package_root: Path, parse_file: Path, compile_file: Path) -> dict:
    env = {**os.environ, "PYTHONPATH": str(package_root)}
    output = subprocess.run(
        [sys.executable, __file__, "--child", str(package_root), str(parse_file), str(compile_file)],
        capture_output=True, text=True, env=env, cwd=package_root, check=True).stdout
    return json.loads(output.strip().splitlines()[-1])


def _extract(revision: str, into: Path) -> None:
    archive = subprocess.run(["git", "archive", "--format=tar", revision, *_PACKAGE_FOLDERS],
                             cwd=ROOT, capture_output=True, check=True).stdout
    archive_file = into / "baseline.tar"
    archive_file.write_bytes(archive)
    with tarfile.open(archive_file) as tar:
        tar.extractall(into, filter="data")
    archive_file.unlink()


def main() -> None:
    parser = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    parser.add_argument("--baseline", default="HEAD", help="git revision to compare with")
    parser.add_argument("--runs", type=int, default=5, help="runs of each version")
    parser.add_argument("--statements", type=int, default=1000)
    parser.add_argument("--child", nargs=3, help=argparse.SUPPRESS)
    options = parser.parse_args()
    if options.child:
        _child(*options.child)
        return
    sys.path.insert(0, str(ROOT))
    from benchmarks import bench_query, bench_query_parse
    from foonql import kb as knowledge

    with tempfile.TemporaryDirectory(prefix="foonql-bench-") as folder:
        folder = Path(folder)
        parse_file, compile_file = folder / "parse.fql", folder / "compile.fql"
        parse_file.write_text(bench_query_parse.generate_script(options.statements), encoding="utf-8")
        compile_file.write_text(bench_query.generate_script(knowledge.default_kb(), options.statements),
                                encoding="utf-8")
        baseline_root = folder / "baseline"
        baseline_root.mkdir()
        _extract(options.baseline, baseline_root)
        runs: dict[str, list[dict]] = {"baseline": [], "tree": []}
        for _ in range(options.runs):
            runs["baseline"].append(_run_child(baseline_root, parse_file, compile_file))
            runs["tree"].append(_run_child(ROOT, parse_file, compile_file))
    print(f"{options.statements} statements; baseline {options.baseline}, {options.runs} runs each, "
          f"alternating; load average {os.getloadavg()[0]:.1f} on {os.cpu_count()} cores")
    for measure in ("parse", "parse_compile"):
        base = [run[measure] for run in runs["baseline"]]
        tree = [run[measure] for run in runs["tree"]]
        ratios = [new / old for new, old in zip(tree, base)]
        print(f"  {measure.replace('_', ' + '):15}: baseline median {statistics.median(base):.3f} s, "
              f"working tree median {statistics.median(tree):.3f} s; ratio median "
              f"{statistics.median(ratios):.2f} (lowest {min(ratios):.2f}, highest {max(ratios):.2f})")


if __name__ == "__main__":
    main()
