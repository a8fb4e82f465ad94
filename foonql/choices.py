"""The choices of the parameters users set, defined once for the layers and the shells.

It imports nothing, so the command line offers them (and ``foonql --help`` lists
them) without loading the layers that implement them.
"""

from __future__ import annotations

__all__ = [
    "CENTRALITY_MEASURES",
    "CENTRALITY_DIRECTION",
    "FREQUENCY_OF",
    "FREQUENCY_COUNT",
    "DATASET_NAMES",
    "ANALYSIS_LEVEL",
    "ANALYSIS_TOP",
    "CENTRALITY_BOTTOM",
    "CENTRALITY_DIRECTIONS",
    "FREQUENCY_KINDS",
    "FREQUENCY_COUNTS",
    "FREQUENCY_COMPOSITES",
    "FREQUENCY_COMPOSITE",
    "CENTRALITY_CONVENTIONS",
    "CENTRALITY_CONVENTION",
    "MAX_DRAWN_UNITS",
    "MAX_CHART_BARS",
    "EXPORT_FORMATS",
    "GOAL_EXPORT_FORMATS",
    "EXPORT_SUFFIXES",
    "EXPORT_SUFFIXES_ALSO",
]

CENTRALITY_MEASURES = ("degree", "eigenvector", "katz")
"""Centrality measures of objects on the one-mode projection."""

ANALYSIS_LEVEL = 1
"""The hierarchy level analyses work at unless told (object types, as in the paper)."""

ANALYSIS_TOP = 10
"""How many of the first rows an analysis gives unless told."""

CENTRALITY_BOTTOM = 0
"""How many of the last rows a centrality gives unless told."""

CENTRALITY_DIRECTIONS = ("undirected", "in", "out")
"""Which edges of the projection a centrality counts."""

CENTRALITY_DIRECTION = "undirected"
"""The edges a centrality counts unless told (as in the paper)."""

FREQUENCY_KINDS = ("motions", "objects", "states")
"""What a frequency counts."""

FREQUENCY_OF = "motions"
"""What a frequency counts unless told."""

FREQUENCY_COUNTS = ("units", "occurrences")
"""Frequencies over merged units, or over every annotated occurrence."""

FREQUENCY_COUNT = "units"
"""What a frequency counts over unless told."""

FREQUENCY_COMPOSITES = ("fold", "apart")
"""How composite motions (``pour*``) count: under their motion type (as the reference does), or apart."""

FREQUENCY_COMPOSITE = "fold"
"""How composite motions count unless told."""

CENTRALITY_CONVENTIONS = ("foonql", "reference")
"""Whose definitions centrality follows: foonql's (networkx's) or the reference tools'."""

CENTRALITY_CONVENTION = "foonql"
"""Whose definitions centrality follows unless told."""

DATASET_NAMES = ("foon-111",)
"""The named datasets packaged with foonql (``datasets/<name>/`` and its dump ``<name>.nt.gz``)."""

MAX_DRAWN_UNITS = 120
"""The most units one drawing holds by default."""

MAX_CHART_BARS = 40
"""The most bars one panel of a chart draws (each costs about 8 ms of text layout): of more rows it
draws the first and the last halves, and says so; the answer itself keeps every row."""

EXPORT_FORMATS = ("turtle", "ntriples", "jsonld", "foon", "json", "foon-json")
"""Formats the whole knowledge base exports to: three RDF syntaxes, FOON text, foonql's JSON, the reference tools' JSON."""

GOAL_EXPORT_FORMATS = ("pddl",)
"""Formats ``foonql export`` writes for one goal and kitchen: PDDL (a domain and a problem)."""

EXPORT_SUFFIXES = {".ttl": "turtle", ".nt": "ntriples", ".jsonld": "jsonld", ".txt": "foon", ".json": "json",
                   ".pddl": "pddl"}
"""The export format a file name's suffix stands for."""

EXPORT_SUFFIXES_ALSO = {".json": ("foon-json",)}
"""Other formats a suffix may be given for with ``--format`` (the reference tools' JSON is also ``.json``)."""
