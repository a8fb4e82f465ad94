"""Fuzz every reader with 10,000 inputs and print what came of them: crashes, refusals, time per input.

The inputs and the checks are those of the fuzz tests (``tests/fuzzing.py``):
real files of the project with random edits, or random text. Each input must
be accepted or refused with a foonql error that says where; for FOON files
``check`` must pass exactly when ``load`` succeeds (but for check's two strict
cases). A crash is any other exception (or a failed check), counted here
rather than stopping the run. Each input is timed twice: CPU seconds of this
process (the work the input asks for, what the bound is on: a shared machine's
load does not move it) and wall-clock seconds (what a user waits, inflated by
the machine's load). The figure to reach is 0 crashes and 0 inputs over 2 s of
CPU; inputs over 2 s either way are printed, and kept with ``--slow-out``. The
time Python's garbage collector spent during an input is kept with it (a
collection of the run's whole heap is not the input's work), and numpy's BLAS
runs one thread, so that threads waiting for work add no CPU time. The inputs
are made by runs of 1,000 (:data:`BATCH`), so that hypothesis's record of the
inputs it made does not grow the heap every collection scans.

    .venv/bin/python benchmarks/bench_fuzz.py                 # 10,000 per reader
    .venv/bin/python benchmarks/bench_fuzz.py --inputs 500 --readers foonql-parse
    .venv/bin/python benchmarks/bench_fuzz.py --slow-out slow.json   # the slow inputs, to replay
    .venv/bin/python benchmarks/bench_fuzz.py --replay slow.json      # each alone: CPU per statement
"""

from __future__ import annotations

import argparse
import gc
import json
import os
import statistics
import sys
import tempfile
import time
from pathlib import Path

from hypothesis import HealthCheck, Phase, given, settings

sys.path.insert(0, str(Path(__file__).resolve().parents[1]))
for _threads in ("OPENBLAS_NUM_THREADS", "OMP_NUM_THREADS", "MKL_NUM_THREADS"):
    os.environ.setdefault(_threads, "1")

import foonql  # noqa: E402
from tests import fuzzing  # noqa: E402

BOUND = 2.0
"""Seconds an input may take."""
BATCH = 1000
"""Inputs per hypothesis run: a run keeps a record of every input it made (about 55 objects each), which
every full collection of the garbage collector scans; 10,000 in one run made those collections take 1.4 s."""


def _readers(folder: Path) -> dict[str, tuple[str, object]]:
    """name -> (seed kind, the check of one input returning its outcomes)."""
    session = foonql.Session(base_dir=folder, allow_paths=False)

    def kitchen(text):
        suffix = ".json" if text.lstrip().startswith(("[", "{")) else ".txt"
        return [fuzzing.kitchen_file(text, folder, suffix)]

    return {
        "foon-text": ("foon", lambda text: fuzzing.foon_file(text, folder, ".txt")),
        "foon-json": ("json", lambda text: fuzzing.foon_file(text, folder, ".json")),
        "kitchen": ("kitchen", kitchen),
        "costs": ("costs", lambda text: [fuzzing.cost_file(text, folder)]),
        "foonql-parse": ("script", lambda text: [fuzzing.foonql_parse(text)]),
        "foonql-run": ("script", lambda text: [fuzzing.foonql_run(text, session)]),
    }


def fuzz(kind: str, check, inputs: int) -> dict:
    """Run ``check`` on ``inputs`` fuzzed inputs of ``kind``; count outcomes, crashes, CPU and wall times.

    ``slow`` holds the inputs over :data:`BOUND` seconds of CPU or of wall
    clock, with both times; ``slowest`` the input of the most CPU time.
    """
    times: list[float] = []
    walls: list[float] = []
    counts = {"accepted": 0, "refused": 0}
    crashes: list[str] = []
    slow: list[dict] = []
    slowest: dict = {"cpu": -1.0}
    collecting = [0.0, 0.0]  # seconds the collector took during the current input, and when it started

    def collector(phase: str, _info: dict) -> None:
        if phase == "start":
            collecting[1] = time.process_time()
        else:
            collecting[0] += time.process_time() - collecting[1]

    gc.callbacks.append(collector)

    def one(text):
        collecting[0] = 0.0
        start, cpu = time.perf_counter(), time.process_time()
        try:
            outcomes = check(text)
        except Exception as error:  # a crash: counted, with its first line, and the run goes on
            crashes.append(f"{type(error).__name__}: {str(error).splitlines()[0] if str(error) else ''}"[:200])
        else:
            for status, _seconds, _message in outcomes:
                counts[status] += 1
        times.append(time.process_time() - cpu)
        walls.append(time.perf_counter() - start)
        entry = {"cpu": round(times[-1], 3), "wall": round(walls[-1], 3), "gc": round(collecting[0], 3), "text": text}
        if times[-1] > BOUND or walls[-1] > BOUND:
            slow.append(entry)
        if entry["cpu"] > slowest["cpu"]:
            slowest.update(entry)

    try:
        for first in range(0, inputs, BATCH):
            settings(max_examples=min(BATCH, inputs - first), deadline=None, database=None, phases=[Phase.generate],
                     suppress_health_check=list(HealthCheck))(given(fuzzing.edited(kind))(one))()
    finally:
        gc.callbacks.remove(collector)
    return {"inputs": len(times), **counts, "crashes": crashes, "times": times, "walls": walls, "slow": slow,
            "slowest": slowest}


_BROKEN_UNIT = "O1\tegg\t1\nS1\twhole\nM1\tcrack\t0:01\t0:02\nO1\tegg\tyes\nS2\tcracked\n//\n"


def _timed(call, repeat: int) -> tuple[float, float, float]:
    """CPU seconds of ``call``: median, fastest and slowest of ``repeat`` runs, each from a collected heap
    (the collections a run's own objects cause count; the garbage of the run before does not)."""
    times = []
    for _ in range(repeat):
        gc.collect()
        cpu = time.process_time()
        call()
        times.append(time.process_time() - cpu)
    return statistics.median(times), min(times), max(times)


def check_scaling(repeat: int = 5) -> None:
    """``check`` of 2k, 4k, 8k and 16k broken units: CPU seconds (median of ``repeat``, spread) and the ratio
    per doubling, with the garbage collector and without it (its full collections scan the growing list of
    errors, so they add a step wherever the heap crosses their threshold; check's own work is the second)."""
    from foonql.formats import validate_foon

    previous: list[float] = []
    print(f"check of N broken units (one error each): CPU s, median of {repeat} runs (spread), ratio to N/2; "
          "with the collector, then without")
    for count in (2000, 4000, 8000, 16000):
        text = _BROKEN_UNIT * count
        errors, _ = validate_foon(text, "broken.txt")
        assert len(errors) == count
        figures = [_timed(lambda: validate_foon(text, "broken.txt"), repeat)]
        gc.disable()
        try:
            figures.append(_timed(lambda: validate_foon(text, "broken.txt"), repeat))
        finally:
            gc.enable()
        cells = []
        for index, (median, fastest, slowest) in enumerate(figures):
            ratio = f" x{median / previous[index]:.2f}" if previous else ""
            cells.append(f"{median:.3f} s ({fastest:.3f}-{slowest:.3f}){ratio}")
        print(f"  {count:>5} units: " + ";  ".join(cells))
        previous = [median for median, _, _ in figures]


REPRODUCERS = {
    "LIKE, 12 %": 'SHOW UNITS WHERE state LIKE "%%%%%%%%%%%%z" ;',
    "LIKE, 14 %": 'SHOW UNITS WHERE state LIKE "%%%%%%%%%%%%%%z" ;',
    "MAKE, 1,600-word phrase": "MAKE \"" + " ".join(["chopped", "red", "onion", "in", "bowl"] * 320)
                               + "\" GIVEN kitchen ;",
    "MAKE, 1,600 one-letter words": "MAKE \"" + "a " * 1599 + "a\" GIVEN kitchen ;",
}
"""Issue 15's reproducers (11 s, 84 s, 57 s before), each timed against a baseline of its kind."""
BASELINES = {"LIKE": 'SHOW UNITS WHERE state LIKE "%cut%" ;', "MAKE": 'MAKE "purple onion" GIVEN kitchen ;'}


def reproducers(repeat: int = 7) -> None:
    """The LIKE and MAKE-phrase reproducers on the embedded recipes: CPU ms and the ratio to a plain
    statement of the same kind, run interleaved with it (medians of ``repeat``, spread)."""
    from foonql.errors import FoonqlError

    session = foonql.Session(allow_paths=False)

    def run(text: str) -> None:
        try:
            session.run(text, "reproducer.fql")
        except FoonqlError:  # a goal that is not found is an answer too
            pass

    for text in (*BASELINES.values(), *REPRODUCERS.values()):
        run(text)  # warm: the store, the vocabulary
    print(f"issue 15 reproducers on the embedded recipes: CPU ms, median of {repeat} (spread), "
          "ratio to a plain statement of the same kind")
    for name, text in REPRODUCERS.items():
        baseline = BASELINES[name.split(",")[0]]
        pairs = [(_timed(lambda: run(baseline), 1)[0], _timed(lambda: run(text), 1)[0]) for _ in range(repeat)]
        base = statistics.median(b for b, _ in pairs)
        times = [t for _, t in pairs]
        ratios = sorted(t / b for b, t in pairs)
        print(f"  {name:<30} {statistics.median(times) * 1e3:8.2f} ms ({min(times) * 1e3:.2f}-{max(times) * 1e3:.2f})"
              f"  baseline {base * 1e3:.2f} ms: x{statistics.median(ratios):.2f} ({ratios[0]:.2f}-{ratios[-1]:.2f})")


def replay(path: Path) -> None:
    """Run each kept FoonQL input alone, statement by statement: its CPU seconds and its costliest statements."""
    from foonql.errors import FoonqlError
    from foonql.query import parse_query

    kept = json.loads(path.read_text(encoding="utf-8"))
    with tempfile.TemporaryDirectory(prefix="foonql-replay-") as scratch:
        os.chdir(scratch)
        session = foonql.Session(base_dir=Path(scratch), allow_paths=False)
        for reader, entries in kept.items():
            print(f"{reader}: {len(entries)} inputs over {BOUND:g} s in the run")
            for entry in entries:
                text, costs = entry["text"], []
                try:
                    statements = parse_query(text, "fuzz.fql").statements if reader == "foonql-run" else []
                except FoonqlError:
                    statements = []
                for statement in (s for s in statements if fuzzing._quick(s)):
                    cpu = time.process_time()
                    try:
                        session.run(text[statement.span.start:statement.span.end], "fuzz.fql")
                    except FoonqlError:
                        pass
                    costs.append((time.process_time() - cpu, type(statement).__name__))
                costs.sort(reverse=True)
                print(f"  run {entry['cpu']:.2f} s CPU, {entry['wall']:.2f} s wall; alone {sum(c for c, _ in costs):.2f}"
                      f" s CPU: " + ", ".join(f"{name} {cpu:.2f}" for cpu, name in costs[:3]))


def main() -> None:
    parser = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    parser.add_argument("--inputs", type=int, default=10_000, help="inputs per reader (default 10,000)")
    parser.add_argument("--readers", nargs="*", default=None, help="some of the readers only")
    parser.add_argument("--check-scaling", action="store_true",
                        help="only the check-scaling figures and the LIKE and MAKE-phrase reproducers")
    parser.add_argument("--replay", type=Path, default=None, help="replay the FoonQL inputs a --slow-out file kept")
    parser.add_argument("--slow-out", type=Path, default=None,
                        help="write the inputs over 2 s (CPU or wall) to this JSON file, by reader")
    args = parser.parse_args()
    if args.check_scaling:
        check_scaling()
        reproducers()
        return
    if args.replay:
        replay(args.replay.resolve())
        return
    slow_out = args.slow_out.resolve() if args.slow_out else None
    kept: dict[str, list[dict]] = {}
    started_in = Path.cwd()
    with tempfile.TemporaryDirectory(prefix="foonql-fuzz-") as scratch:
        folder = Path(scratch)
        os.chdir(folder)  # the session's paths stay in the scratch folder
        readers = _readers(folder)
        names = args.readers or list(readers)
        print(f"{'reader':<14}{'inputs':>8}{'accepted':>10}{'refused':>9}{'crashes':>9}{'> 2 s':>7}"
              f"{'median ms':>11}{'p90 ms':>8}{'p99 ms':>8}{'max ms':>8}{'wall > 2 s':>11}{'wall max':>9}"
              f"{'total s':>9}")
        for name in names:
            kind, check = readers[name]
            start = time.perf_counter()
            result = fuzz(kind, check, args.inputs)
            total = time.perf_counter() - start
            times = sorted(result["times"])
            quantile = statistics.quantiles(times, n=100) if len(times) > 1 else times * 99
            print(f"{name:<14}{result['inputs']:>8}{result['accepted']:>10}{result['refused']:>9}"
                  f"{len(result['crashes']):>9}{sum(t > BOUND for t in times):>7}"
                  f"{statistics.median(times) * 1e3:>11.1f}{quantile[89] * 1e3:>8.1f}{quantile[98] * 1e3:>8.1f}"
                  f"{times[-1] * 1e3:>8.0f}{sum(t > BOUND for t in result['walls']):>11}"
                  f"{max(result['walls']) * 1e3:>9.0f}{total:>9.0f}", flush=True)
            for crash in dict.fromkeys(result["crashes"]):
                print(f"  crash: {crash}", flush=True)
            slowest = result["slowest"]
            print(f"  slowest: {slowest['cpu']:.2f} s CPU ({slowest['gc']:.2f} s of it collecting garbage): "
                  f"{slowest['text'][:100]!r}", flush=True)
            for entry in sorted(result["slow"], key=lambda entry: -entry["cpu"])[:10]:
                print(f"  slow: {entry['cpu']:.2f} s CPU ({entry['gc']:.2f} s of it collecting garbage), "
                      f"{entry['wall']:.2f} s wall: {entry['text'][:100]!r}",
                      flush=True)
            kept[name] = result["slow"]
        os.chdir(started_in)
    if slow_out:
        slow_out.write_text(json.dumps(kept, indent=1), encoding="utf-8")
    print("accepted/refused count outcomes (a FOON file gives two: check and load); times are per input: "
          "median to max in CPU seconds of this process, then inputs over 2 s and the max in wall-clock seconds")
    check_scaling()
    reproducers()


if __name__ == "__main__":
    main()
