"""SIGKILLs of real ``foonql load`` and ``foonql run --writable`` processes while they write to a disk store
leave it openable and in one of the states the command passes through (``tests/killing.py``;
``benchmarks/bench_kills.py`` runs 20 per kind)."""

from __future__ import annotations

import pytest

from tests.conftest import foon111_files
from tests.killing import KINDS, KillBench

pytestmark = pytest.mark.slow


@pytest.mark.parametrize("kind", KINDS)
def test_killed_writers_leave_no_partial_or_unopenable_store(tmp_path, kind):
    bench = KillBench(tmp_path, foon111_files()[:30])
    outcomes = list(bench.run(3, [kind]))
    assert [(outcome.opened, outcome.state is not None) for outcome in outcomes] == [(True, True)] * 3, outcomes
    assert any(outcome.mid_write for outcome in outcomes) or all(outcome.state != "before" for outcome in outcomes)
