"""Network analysis of a FOON: one-mode projection, centrality, frequencies, charts and drawings.

Every function takes the knowledge base (or a projection) as its first
argument and reads the store itself: the projection by one scan per predicate
(:meth:`~foonql.rdf.KnowledgeBase.subject_objects`), the frequencies through
SPARQL (``foonql/rdf/queries/analysis_*.rq``).

References
----------
Paulius et al., "Functional Object-Oriented Network for Manipulation
Learning", IROS 2016, section "Analysis of FOON".
"""

from foonql.lazy import lazy_exports

# Where each name lives. Names are imported on first use, so that a module needing only
# ``object_kind`` (FoonQL's rendering) or ``frequency`` does not pay for numpy, scipy and networkx.
_HOMES = {
    "foonql.analysis._centrality": ("CONVENTIONS", "DEFAULT_BOTTOM", "DEFAULT_LEVEL", "DEFAULT_TOP", "DIRECTIONS",
                                    "KATZ_FRACTION", "MEASURES", "CentralityRow", "centralities", "centrality",
                                    "katz_alpha", "rank_rows"),
    "foonql.analysis.classify": ("UTENSILS_FILE", "UtensilRule", "object_kind", "read_utensil_rule", "utensil_rule"),
    "foonql.analysis.drawing": ("MAX_UNITS", "draw_units", "layered_layout", "select_units", "unit_graph"),
    "foonql.analysis._frequency": ("COMPOSITES", "COUNTS", "FREQUENCY_KINDS", "composite_counts", "frequency"),
    "foonql.analysis.plots": ("KIND_COLOURS", "check_figure_path", "plot_centrality", "plot_frequency"),
    "foonql.analysis._projection": ("Projection", "adjacency_matrix", "as_projection", "projection",
                                    "projection_summary", "read_adjacency", "sparse_projection", "write_projection"),
}
__getattr__, __dir__, __all__ = lazy_exports(__name__, _HOMES)
