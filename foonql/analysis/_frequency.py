"""How often motions, objects and states occur in a FOON: SPARQL GROUP BY aggregates.

Two ways of counting, both from one query per kind
(``queries/analysis_frequency_<kind>.rq``):

- ``"units"`` (the default): the functional units of the merged FOON in which
  the motion, object or state occurs, each unit once however many files
  annotated it. This describes the universal FOON.
- ``"occurrences"``: every annotation of those units, that is every (unit,
  source file) pair the store's provenance (``prov:wasDerivedFrom``) holds.
  This describes the annotations before merging: on FOON-111 it gives pour
  479 and pick-and-place 413, the counts of the dataset's SOURCE.md over the
  2,337 units read. The store cannot see a unit written twice in one file
  (6 of FOON-111's 2,337), so such a repeat counts once.

Motions are counted by motion type, as the reference tools count them
(foon_api's ``_motionFrequencyReport``): a composite unit (``pour*``) counts
under ``pour``. With ``composites="apart"`` labels are counted as annotated,
``pour*`` apart from ``pour`` (as FOON-111's SOURCE.md lists them);
:func:`composite_counts` gives the composite share of each type, which
``foonql analyse frequency`` shows beside it. Objects are object types (hierarchy
level 1); an object counts in a unit when it is among the unit's inputs or
outputs (ingredients listed inside a state do not count). A state counts in
a unit when one of the unit's input or output objects is in it.
"""

from __future__ import annotations

from foonql.choices import (
    ANALYSIS_TOP,
    FREQUENCY_COMPOSITE,
    FREQUENCY_COMPOSITES,
    FREQUENCY_COUNT,
    FREQUENCY_COUNTS,
    FREQUENCY_KINDS,
    FREQUENCY_OF,
)
from foonql.errors import FoonValueError
from foonql.rdf import KnowledgeBase

__all__ = ["FREQUENCY_KINDS", "COUNTS", "COMPOSITES", "frequency", "composite_counts"]

COUNTS = FREQUENCY_COUNTS
COMPOSITES = FREQUENCY_COMPOSITES


def frequency(kb: KnowledgeBase, of: str = FREQUENCY_OF, top: int | None = ANALYSIS_TOP,
              count: str = FREQUENCY_COUNT, composites: str = FREQUENCY_COMPOSITE) -> list[tuple[str, int]]:
    """The ``top`` most frequent motions, objects or states of ``kb``, most frequent first.

    Parameters
    ----------
    kb : KnowledgeBase
        The store to query.
    of : str
        ``"motions"``, ``"objects"`` or ``"states"``.
    top : int or None
        How many to return; None for all.
    count : str
        ``"units"`` (functional units of the merged FOON) or
        ``"occurrences"`` (every annotation, see the module notes).
    composites : str
        Motions only: ``"fold"`` counts ``pour*`` under ``pour`` (the
        reference tools' definition), ``"apart"`` under ``pour*``.

    Returns
    -------
    list of (str, int)
        Labels with their counts; ties in label order.

    Examples
    --------
    >>> from foonql.kb import default_kb
    >>> rows = frequency(default_kb(), "motions", top=3)
    >>> len(rows), rows[0][1] >= rows[1][1] >= rows[2][1]
    (3, True)
    """
    if of not in FREQUENCY_KINDS:
        raise FoonValueError(f"Expected frequencies of {', '.join(FREQUENCY_KINDS)}, got {of!r}.")
    if count not in COUNTS:
        raise FoonValueError(f"Expected a count among {', '.join(COUNTS)}, got {count!r}.")
    if top is not None and top < 0:
        raise FoonValueError(f"Expected a non-negative top, got {top}.")
    if composites not in COMPOSITES:
        raise FoonValueError(f"Expected composites among {', '.join(COMPOSITES)}, got {composites!r}.")
    counts: dict[str, int] = {}
    for label, value in _counts(kb, of, count):
        if of == "motions" and composites == "fold":
            label = label.removesuffix("*")
        counts[label] = counts.get(label, 0) + value
    rows = sorted(counts.items(), key=lambda row: (-row[1], row[0]))
    return rows if top is None else rows[:top]


def composite_counts(kb: KnowledgeBase, count: str = FREQUENCY_COUNT) -> dict[str, int]:
    """For each motion type with composite units (``pour*``), how many of its count they are."""
    return {label[:-1]: value for label, value in _counts(kb, "motions", count) if label.endswith("*")}


def _counts(kb: KnowledgeBase, of: str, count: str) -> list[tuple[str, int]]:
    column = COUNTS.index(count) + 1
    return [(row[0], row[column]) for row in kb.named_select(f"analysis_frequency_{of}")]
