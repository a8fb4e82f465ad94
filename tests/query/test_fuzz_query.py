"""Fuzzed FoonQL scripts: parsed, and run on the embedded recipes, without a crash, every error at its
place in the script. ``benchmarks/bench_fuzz.py`` runs 10,000 inputs per reader."""

import pytest
from hypothesis import HealthCheck, example, given, settings

import foonql
from tests import fuzzing

FUZZ = settings(max_examples=200, deadline=None, database=None,
                suppress_health_check=[HealthCheck.too_slow, HealthCheck.data_too_large,
                                       HealthCheck.function_scoped_fixture])


@pytest.fixture(scope="module")
def session(tmp_path_factory):
    """One read-only session confined to a scratch folder (EXPORT and PLOT write there)."""
    folder = tmp_path_factory.mktemp("fuzz")
    with pytest.MonkeyPatch.context() as patch:
        patch.chdir(folder)
        yield foonql.Session(base_dir=folder, allow_paths=False)


BIG = "9" * 5000
FOUND = [f"SHOW UNITS LIMIT {BIG} ;", f'GENERATE MOTION "slice" AT {BIG} (z = 0.25) ;',
         f'GENERATE MOTION "slice" AT 1 (z = {BIG}.5) ;', "SHOW UNITS\x0bWHERE motion = \"pour\" ;",
         'LOAD "a\\ud800" ;', 'COSTS c FROM "data/costs.' + "a " * 1500 + '" ;']
"""Inputs bench_fuzz.py found (a whole number of 5,000 digits crashed int(); a real one overflowed; a path
with an escape of half a surrogate pair crashed the file system's encoding; a missing file's path of 3,000
characters with spaces was quoted in full), kept here."""


@FUZZ
@given(fuzzing.edited("script"))
@example(FOUND[0]).via("bench_fuzz")
@example(FOUND[1]).via("bench_fuzz")
@example(FOUND[2]).via("bench_fuzz")
@example(FOUND[3]).via("bench_fuzz")
def test_fuzzed_scripts_parse_or_fail_at_their_place(text):
    fuzzing.foonql_parse(text)


@FUZZ
@given(fuzzing.edited("script"))
@example(FOUND[0]).via("bench_fuzz")
@example(FOUND[1]).via("bench_fuzz")
@example(FOUND[4]).via("bench_fuzz")
@example(FOUND[5]).via("bench_fuzz")
def test_fuzzed_scripts_run_or_fail_at_their_place(session, text):
    fuzzing.foonql_run(text, session)
