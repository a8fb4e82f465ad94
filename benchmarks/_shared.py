"""Where the benchmarks find FOON-111 (the packaged dataset) and the reference outputs, and a timing helper."""

from __future__ import annotations

import os
import statistics
import time
from pathlib import Path

from foonql.kb import dataset_dir

ROOT = Path(__file__).resolve().parents[1]
FOON111 = dataset_dir("foon-111")
REFERENCE = Path(os.environ.get("FOONQL_SHARED", ROOT.parent / "shared")) / "reference"
"""The reference tools' outputs, beside the repository (never part of it): benchmarks only."""


def median_time(function, repeat: int = 5) -> float:
    """The median wall-clock seconds of ``repeat`` calls of ``function``."""
    times = []
    for _ in range(repeat):
        start = time.perf_counter()
        function()
        times.append(time.perf_counter() - start)
    return statistics.median(times)
