"""Charts (PNG, SVG) and the drawing of functional units."""

from __future__ import annotations

import pytest
from tests.analysis.analysis_networks import SALAD, kb_of

from foonql.analysis import (
    KIND_COLOURS,
    MEASURES,
    centrality,
    draw_units,
    frequency,
    layered_layout,
    plot_centrality,
    plot_frequency,
    select_units,
    unit_graph,
)
from foonql.choices import MAX_CHART_BARS
from foonql.errors import FoonValueError
from foonql.formats import read_subgraph

PNG = b"\x89PNG\r\n\x1a\n"


def test_motion_chart_as_png_and_svg(tmp_path, foon111_kb):
    rows = frequency(foon111_kb, "motions", top=10)
    png = plot_frequency(rows, tmp_path / "motions.png")
    svg = plot_frequency(rows, tmp_path / "motions.svg", title="FOON-111")
    assert png.read_bytes().startswith(PNG)
    text = svg.read_text(encoding="utf-8")
    assert "FOON-111" in text
    assert all(f">{label}<" in text for label, _ in rows)
    assert f">{rows[0][1]}<" in text  # counts are written on the bars


def test_centrality_chart_has_one_panel_per_measure_coloured_by_kind(tmp_path, foon111_kb):
    rows = [row for measure in MEASURES for row in centrality(foon111_kb, measure, top=10, bottom=10)]
    path = plot_centrality(rows, tmp_path / "centrality.svg")
    text = path.read_text(encoding="utf-8")
    for measure in MEASURES:
        assert f">{measure} centrality<" in text
    assert ">1. bowl<" in text
    for kind, colour in KIND_COLOURS.items():
        assert f"fill: {colour}" in text, kind
    assert plot_centrality(rows, tmp_path / "centrality.png").read_bytes().startswith(PNG)


def test_a_chart_of_many_rows_draws_both_ends_and_says_so(tmp_path, foon111_kb):
    rows = frequency(foon111_kb, "objects", top=None)
    assert len(rows) > MAX_CHART_BARS
    text = plot_frequency(rows, tmp_path / "objects.svg").read_text(encoding="utf-8")
    assert f"({MAX_CHART_BARS} of {len(rows)} rows drawn)" in text
    half = MAX_CHART_BARS // 2
    assert f">{rows[0][0]}<" in text and f">{rows[-1][0]}<" in text
    assert f">{rows[half][0]}<" not in text  # the first row left out

    ranked = centrality(foon111_kb, "degree", top=300, bottom=0)
    text = plot_centrality(ranked, tmp_path / "degree.svg").read_text(encoding="utf-8")
    assert f"degree centrality ({MAX_CHART_BARS} of {len(ranked)} rows drawn)" in text
    assert f">{ranked[-1].rank}. " in text and f">{ranked[half].rank}. " not in text


def test_charts_refuse_other_formats_and_empty_rows(tmp_path):
    with pytest.raises(FoonValueError, match=".png or .svg"):
        plot_frequency([("pour", 3)], tmp_path / "chart.pdf")
    with pytest.raises(FoonValueError, match="nothing to plot"):
        plot_frequency([], tmp_path / "chart.png")
    with pytest.raises(FoonValueError, match="nothing to plot"):
        plot_centrality([], tmp_path / "chart.png")


def test_unit_graph_is_bipartite_with_one_motion_per_unit():
    units = kb_of(SALAD).network().units
    G = unit_graph(units)
    motions = [node for node, kind in G.nodes(data="kind") if kind == "motion"]
    assert len(motions) == 3
    assert sorted(G.nodes[node]["label"] for node in motions) == ["pour", "slice", "sprinkle*"]
    for u, v in G.edges:
        assert {G.nodes[u]["kind"], G.nodes[v]["kind"]} == {"object", "motion"}
    assert len(G) - len(motions) == 8  # object nodes at level 3, each drawn once


def test_layout_puts_every_unit_below_its_inputs(recipes_dir):
    units = read_subgraph(recipes_dir / "greek_salad.txt").units
    G = unit_graph(units)
    position = layered_layout(G)
    for u, v, back in G.edges(data="back"):
        if not back:
            assert position[u][1] > position[v][1], (u, v)
    # no two nodes on one spot
    assert len(set(position.values())) == len(G)


def test_drawing_a_recipe_to_png_and_svg(tmp_path, recipes_dir):
    units = read_subgraph(recipes_dir / "greek_salad.txt").units
    png = draw_units(units, tmp_path / "salad.png", title="greek salad")
    assert png.read_bytes().startswith(PNG)
    svg = draw_units(units[:2], tmp_path / "salad.svg").read_text(encoding="utf-8")
    labels = {str(node) for unit in units[:2] for node in (*unit.input_nodes, *unit.output_nodes)}
    assert ">pick-and-place<" in svg
    assert all(label.split(" (")[0] in svg for label in labels)


def test_select_units_and_refusals(tmp_path):
    units = kb_of(SALAD).network().units
    assert select_units(units, motion="Pour") == [units[1]]
    assert select_units(units, object="salt") == [units[2]]
    assert select_units(units, positions={1, 3}, object="bowl") == [units[2]]
    with pytest.raises(FoonValueError, match="no functional unit"):
        draw_units([], tmp_path / "none.png")
    with pytest.raises(FoonValueError, match="too many"):
        draw_units(units, tmp_path / "many.png", max_units=2)
