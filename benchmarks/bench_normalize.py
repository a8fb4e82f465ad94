"""Speed of normalising all of FOON-111 with WordNet duplicate proposals, cold and warm.

Run from the repository root: ``python3 benchmarks/bench_normalize.py [--runs N]``.
Times the whole command ``foonql normalize FOON-111 -o OUT --propose FILE``
in a fresh process: *cold* with an empty cache folder (the WordNet corpus
is laid out, nltk's reader loaded, every label looked up), *warm* with the
cache of the cold run (median of ``--runs``). Then the stages, in this
process. Prints wall-clock and CPU seconds beside the targets of issue 3
(<= 30 s cold, <= 5 s warm). FOON-111 is the packaged dataset.
"""

from __future__ import annotations

import argparse
import os
import resource
import statistics
import subprocess
import sys
import tempfile
import time
from pathlib import Path

ROOT = Path(__file__).resolve().parents[1]
sys.path.insert(0, str(ROOT))

from benchmarks._shared import FOON111  # noqa: E402
from foonql.normalize import (  # noqa: E402
    build_label_index,
    build_wordnet_corpus,
    find_duplicates,
    normalize_files,
    open_wordnet,
    read_inputs,
)
from foonql.normalize.wordnet import NOUN, VERB, wordnet_source  # noqa: E402

COLD_TARGET, WARM_TARGET = 30.0, 5.0


def _children_cpu() -> float:
    usage = resource.getrusage(resource.RUSAGE_CHILDREN)
    return usage.ru_utime + usage.ru_stime


def run_command(cache: Path, out: Path) -> tuple[float, float]:
    """Wall-clock and CPU seconds of one ``foonql normalize ... --propose`` process."""
    env = dict(os.environ, FOONQL_CACHE=str(cache), PYTHONPATH=str(ROOT))
    command = [sys.executable, "-m", "foonql", "normalize", str(FOON111), "-o", str(out / "out"),
               "--propose", str(out / "proposals.tsv")]
    cpu, start = _children_cpu(), time.perf_counter()
    subprocess.run(command, env=env, check=True, stdout=subprocess.DEVNULL, stderr=subprocess.DEVNULL)
    return time.perf_counter() - start, _children_cpu() - cpu


def _stage(name: str, function, rows: list) -> object:
    wall, cpu = time.perf_counter(), time.process_time()
    result = function()
    rows.append((name, time.perf_counter() - wall, time.process_time() - cpu))
    return result


def stages(cache: Path, out: Path) -> list[tuple[str, float, float]]:
    """The stages of a cold run then a warm one, in this process: (name, wall, CPU)."""
    rows: list = []
    _stage("cold: lay out the WordNet corpus", lambda: build_wordnet_corpus(cache=cache), rows)
    wordnet = open_wordnet(cache=cache)
    _stage("cold: load nltk's reader", wordnet.nltk_reader, rows)
    index = build_label_index(subgraph for _, subgraph in read_inputs(FOON111, progress_bar=False))
    _stage("cold: look up every object and motion label",
           lambda: (wordnet.lookup_all(list(index.ids["object"]), NOUN, progress_bar=False),
                    wordnet.lookup_all(list(index.ids["motion"]), VERB, progress_bar=False), wordnet.save()), rows)
    result = _stage("read, index, rewrite and write 111 files",
                    lambda: normalize_files(FOON111, out / "stages", progress_bar=False), rows)
    warm = open_wordnet(cache=cache)
    report = _stage("warm: duplicate proposals from the memo", lambda: find_duplicates(result.index, warm), rows)
    assert not warm.reader_loaded
    rows.append((f"({len(report.proposals)} proposals, {len(result.index)} labels)", 0.0, 0.0))
    return rows


def main() -> None:
    parser = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    parser.add_argument("--runs", type=int, default=3, help="warm runs to take the median of (default 3)")
    runs = parser.parse_args().runs
    if len(list(FOON111.glob("*.txt"))) != 111:
        sys.exit(f"expected the 111 FOON-111 files in {FOON111} ")
    if not (wordnet_source() / "data.noun").exists():
        sys.exit("WordNet is not installed (apt-get install wordnet-base wordnet-sense-index)")
    with tempfile.TemporaryDirectory() as folder:
        work = Path(folder)
        cold = run_command(work / "cache", work / "cold")
        warm = [run_command(work / "cache", work / f"warm{run}") for run in range(runs)]
        wall = statistics.median(run[0] for run in warm)
        cpu = statistics.median(run[1] for run in warm)
        print(f"foonql normalize FOON-111 --propose, one process each (load average {os.getloadavg()[0]:.1f}):")
        print(f"  cold  {cold[0]:6.2f} s wall-clock, {cold[1]:6.2f} s CPU   (target <= {COLD_TARGET:.0f} s)")
        print(f"  warm  {wall:6.2f} s wall-clock, {cpu:6.2f} s CPU   (target <= {WARM_TARGET:.0f} s, "
              f"median of {runs})")
        print("stages in one process (wall-clock, CPU):")
        for name, seconds, cpu_seconds in stages(work / "stage-cache", work):
            print(f"  {seconds:6.2f} s {cpu_seconds:6.2f} s  {name}" if seconds else f"  {name}")


if __name__ == "__main__":
    main()
