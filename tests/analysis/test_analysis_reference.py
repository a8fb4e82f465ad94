"""Centrality under the reference's conventions gives the reference's figures on FOON-111.

The figures in ``data/reference_centrality_foon111.json`` were computed by the
reference's own code (see its ``about``); the slow test recomputes them when
``FOONQL_REFERENCE_API`` names a checkout of the reference tools. Scores agree
within 5%: the reference's loader glues the output-less unit of 0018 onto the
next unit, which gives ``tongs (clean)`` 3 more out-neighbours at level 3 (75
against 72) and moves eigenvector and Katz scores by under 1%.
"""

from __future__ import annotations

import json
from pathlib import Path

import pytest

from foonql.analysis import centrality
from foonql.errors import FoonValueError
from tests.analysis.reference_figures import assert_top_matches
from tests.conftest import foon111_files
from tests.formats.reference_api import reference_api, run_reference_centrality

FIGURES = json.loads((Path(__file__).parent / "data" / "reference_centrality_foon111.json").read_text())["levels"]
TOLERANCE = 0.05


@pytest.mark.parametrize("measure", ["degree", "eigenvector", "katz"])
@pytest.mark.parametrize("level", [1, 2, 3])
def test_the_top_10_like_the_reference_are_the_references(foon111_kb, level, measure):
    assert_top_matches(foon111_kb, level, measure, FIGURES[str(level)][measure], tolerance=TOLERANCE)


def test_the_reference_conventions_differ_from_foonqls(foon111_kb):
    ours = [row.name for row in centrality(foon111_kb, "katz", 1, 5)]
    theirs = [row.name for row in centrality(foon111_kb, "katz", 1, 5, conventions="reference")]
    assert ours == ["bowl", "spoon", "cooking pan", "plate", "pot"]
    assert theirs == ["bowl", "spoon", "cooking pan", "measuring cup", "cutting board"]
    assert centrality(foon111_kb, "degree", 1, 1, conventions="reference")[0].score == 289.0
    eigen_out = [row.name for row in centrality(foon111_kb, "eigenvector", 1, 10, direction="out")]
    assert eigen_out == [row.name for row in centrality(foon111_kb, "eigenvector", 1, 10, conventions="reference")]


def test_the_reference_conventions_count_out_edges_only(foon111_kb):
    with pytest.raises(FoonValueError, match="counts out-edges"):
        centrality(foon111_kb, "katz", 1, conventions="reference", direction="undirected")
    with pytest.raises(FoonValueError, match="conventions"):
        centrality(foon111_kb, "katz", 1, conventions="networkx")


@pytest.mark.slow
def test_the_recorded_figures_are_what_the_reference_computes(foon111_kb):
    api = reference_api()
    computed = run_reference_centrality(api, foon111_files())
    for level, result in computed.items():
        for measure in ("degree", "eigenvector", "katz"):
            order = sorted(range(len(result["keys"])), key=lambda index: -result[measure][index])[:14]
            figures = [[result["keys"][index], result[measure][index]] for index in order]
            assert [key for key, _ in figures[:10]] == [key for key, _ in FIGURES[str(level)][measure][:10]]
            assert_top_matches(foon111_kb, level, measure, figures, tolerance=TOLERANCE)
