"""Start-up of the ``foonql`` command, as whole processes, against a bare Python start.

Every command runs as a fresh process, 10 times, interleaved with the baseline
``python -c "import argparse"`` so both see the same machine load; it prints each
command's median (and its spread, min-max) and its ratio to the baseline's median.
The target: ``foonql --help`` and ``foonql COMMAND --help`` within 3x of the baseline.

Then, for ``foonql check FILE``, ``foonql stats`` on the embedded recipes and ``foonql
run`` of a one-statement script: the whole-process wall-clock and CPU (user + system)
time, median and spread, interleaved with the same baseline, and their ratios to it
(the CPU ratio is the steadier on a loaded machine), and what its imports cost
(``python -X importtime``: the total, and the heaviest top-level packages).

``--commands`` measures only those (``PYTHONPATH=DIR`` measures another checkout's
``foonql``, e.g. a ``git archive`` of an earlier revision).

Run ``python benchmarks/bench_startup.py [--repeat N]``.
"""

from __future__ import annotations

import argparse
import os
import re
import shutil
import statistics
import subprocess
import sys
import tempfile
import time
from collections import defaultdict
from pathlib import Path

from foonql.kb import recipes_dir

HELP_COMMANDS = ("check", "load", "stats", "export", "validate", "datasets", "analyse", "draw", "motion",
                 "normalize", "duplicates", "run", "test", "simulate", "tui")


def _foonql() -> list[str]:
    """The installed console script beside this interpreter, else ``python -m foonql``."""
    script = shutil.which("foonql", path=str(Path(sys.executable).parent))
    return [script] if script else [sys.executable, "-m", "foonql"]


def _seconds(command: list[str]) -> float:
    return _run(command)[0]


def _run(command: list[str], cwd: str | None = None) -> tuple[float, float]:
    """Wall-clock and CPU seconds (user + system) of ``command`` as a whole process."""
    start = time.perf_counter()
    child = subprocess.Popen(command, stdout=subprocess.DEVNULL, stderr=subprocess.DEVNULL, cwd=cwd)
    _, _, usage = os.wait4(child.pid, 0)
    child.returncode = 0  # reaped by wait4
    return time.perf_counter() - start, usage.ru_utime + usage.ru_stime


def _spread(times: list[float]) -> str:
    return f"median {statistics.median(times) * 1000:6.1f} ms (min-max {min(times) * 1000:.0f}-{max(times) * 1000:.0f})"


def bench_help(repeat: int) -> None:
    """``--help`` of the program and of each command, interleaved with the bare Python start."""
    baseline_command = [sys.executable, "-c", "import argparse"]
    commands = {"foonql --help": [*_foonql(), "--help"]}
    commands.update({f"foonql {name} --help": [*_foonql(), name, "--help"] for name in HELP_COMMANDS})
    times: dict[str, list[float]] = defaultdict(list)
    for _ in range(repeat):
        for name, command in commands.items():
            times["python -c 'import argparse'"].append(_seconds(baseline_command))
            times[name].append(_seconds(command))
    baseline = statistics.median(times.pop("python -c 'import argparse'"))
    print(f"Whole-process start, {repeat} runs each, interleaved with the baseline")
    label = "python -c 'import argparse' (baseline)"
    print(f"  {label:34} median {baseline * 1000:6.1f} ms")
    for name, values in times.items():
        ratio = statistics.median(values) / baseline
        print(f"  {name:34} {_spread(values)}  {ratio:4.2f}x the baseline"
              f"{'' if ratio <= 3 else '  (over the 3x target)'}")


def _import_costs(command: list[str], cwd: str) -> tuple[float, list[tuple[str, float]]]:
    """The total import time of ``command`` and its heaviest top-level packages (seconds)."""
    done = subprocess.run([sys.executable, "-X", "importtime", *command], capture_output=True, text=True, cwd=cwd)
    packages: dict[str, float] = defaultdict(float)
    total = 0.0
    for match in re.finditer(r"import time:\s+\d+ \|\s+(\d+) \| (\s*)(\S+)", done.stderr):
        cumulative, indent, name = int(match[1]) / 1e6, match[2], match[3]
        if not indent:  # a module imported at the top level: its cumulative time counts once
            total += cumulative
            packages[name.split(".")[0]] += cumulative
    return total, sorted(packages.items(), key=lambda item: -item[1])[:5]


def bench_commands(repeat: int) -> None:
    """Whole-process times of three everyday commands, and what their imports cost."""
    with tempfile.TemporaryDirectory() as folder:
        script = Path(folder) / "one.fql"
        script.write_text("STATS ;\n", encoding="utf-8")
        recipe = str(recipes_dir() / "glass_of_water.txt")
        module = [sys.executable, "-m", "foonql"]
        cases = {"foonql check FILE": ["check", recipe], "foonql stats": ["stats"],
                 "foonql run one.fql (STATS ;)": ["run", str(script)]}
        baseline_command = [sys.executable, "-c", "import argparse"]
        print(f"\nEveryday commands, {repeat} runs each (python -m foonql), interleaved with the baseline")
        for name, arguments in cases.items():
            times, cpus, baseline, baseline_cpus = [], [], [], []
            for _ in range(repeat):
                wall, cpu = _run(baseline_command)
                baseline.append(wall)
                baseline_cpus.append(cpu)
                wall, cpu = _run([*module, *arguments], cwd=folder)  # not the checkout: -m would import it
                times.append(wall)
                cpus.append(cpu)
            ratio = statistics.median(times) / statistics.median(baseline)
            cpu_ratio = statistics.median(cpus) / statistics.median(baseline_cpus)
            total, heaviest = _import_costs(["-m", "foonql", *arguments], folder)
            parts = ", ".join(f"{package} {seconds * 1000:.0f} ms" for package, seconds in heaviest)
            print(f"  {name:30} wall {_spread(times)}  {ratio:4.1f}x the baseline "
                  f"({statistics.median(baseline) * 1000:.0f} ms)\n  {'':30} CPU  {_spread(cpus)}  {cpu_ratio:4.1f}x "
                  f"the baseline ({statistics.median(baseline_cpus) * 1000:.0f} ms); imports {total * 1000:.0f} ms: "
                  f"{parts}")


def main() -> None:
    parser = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    parser.add_argument("--repeat", type=int, default=10)
    parser.add_argument("--commands", action="store_true", help="only the everyday commands")
    args = parser.parse_args()
    if not args.commands:
        bench_help(args.repeat)
    bench_commands(args.repeat)


if __name__ == "__main__":
    main()
