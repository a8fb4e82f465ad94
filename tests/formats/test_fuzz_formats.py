"""Fuzzed FOON text, FOON JSON (three dialects), kitchen and cost files: no crash, every refusal located,
``check`` passing exactly when ``load`` succeeds. ``benchmarks/bench_fuzz.py`` runs 10,000 inputs per reader."""

import tempfile
from pathlib import Path

from hypothesis import HealthCheck, given, settings

from tests import fuzzing

FUZZ = settings(max_examples=150, deadline=None, database=None,
                suppress_health_check=[HealthCheck.too_slow, HealthCheck.data_too_large])


@FUZZ
@given(fuzzing.edited("foon"))
def test_fuzzed_foon_text_is_read_or_refused_where_it_breaks_and_check_agrees_with_load(text):
    with tempfile.TemporaryDirectory() as folder:
        fuzzing.foon_file(text, Path(folder), ".txt")


@FUZZ
@given(fuzzing.edited("json"))
def test_fuzzed_foon_json_is_read_or_refused_where_it_breaks_and_check_agrees_with_load(text):
    with tempfile.TemporaryDirectory() as folder:
        fuzzing.foon_file(text, Path(folder), ".json")


@FUZZ
@given(fuzzing.edited("kitchen"))
def test_fuzzed_kitchen_files_are_read_or_refused_where_they_break(text):
    with tempfile.TemporaryDirectory() as folder:
        fuzzing.kitchen_file(text, Path(folder), ".json" if text.lstrip().startswith(("[", "{")) else ".txt")


@FUZZ
@given(fuzzing.edited("costs"))
def test_fuzzed_cost_files_are_read_or_refused_where_they_break(text):
    with tempfile.TemporaryDirectory() as folder:
        fuzzing.cost_file(text, Path(folder))


@FUZZ
@given(fuzzing.edited("json"))
def test_every_accepted_json_goes_to_the_text_format_and_back_unchanged(text):
    with tempfile.TemporaryDirectory() as folder:
        fuzzing.json_round_trip(text, Path(folder))
