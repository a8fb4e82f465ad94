"""Units derived by expansion in the store: recorded beside the annotated units, never mistaken for them.

A derived unit is a ``foon:DerivedUnit``, never a ``foon:FunctionalUnit``,
and it is stored as the record of what made it, not as inputs, a motion and
outputs: every query of annotated units (``?unit a foon:FunctionalUnit``),
the network read back (:meth:`KnowledgeBase.network`), the exports of FOON
text and JSON, the analyses and the default kitchen see only those. The
unit itself is its original with the substitution applied
(:func:`foonql.model.relabel_unit`), rebuilt when read. Its IRI is
``id/derived/<hash>``, the hash its unit would have as an annotated
``id/unit/<hash>``, so a unit annotated later with the same identity is a
second, annotated unit. The record is PROV-O provenance::

    <derived/H> a foon:DerivedUnit ;
        prov:wasDerivedFrom <unit/O> ;                # the annotated unit it was made from
        prov:wasGeneratedBy <expansion/wup-0.9> ;     # the expansion that made it
        foon:substitution <derived/H/substitution> .
    <derived/H/substitution> a foon:Substitution ;
        foon:original <object/spoon> ; foon:substitute <object/ladle> ;
        foon:similarity 0.82 ; foon:similarityMeasure "wup" .
    <expansion/wup-0.9> a foon:Expansion ; foon:threshold 0.9 ; foon:similarityMeasure "wup" .

``ontology/foon-shapes.ttl`` checks this shape (``fsh:DerivedUnitShape``).
"""

from __future__ import annotations

from collections.abc import Iterable
from dataclasses import dataclass

from foonql.errors import MergeError, StoreError
from foonql.model import DerivedUnit, FunctionalUnit, Substitution, relabel_unit
from foonql.rdf.convert import derived_unit_lines, expansion_lines
from foonql.rdf.iris import unit_hash, unit_iri
from foonql.rdf.merge import existing_iris
from foonql.rdf.namespace import FOONID
from foonql.rdf.store import KnowledgeBase

__all__ = ["ExpansionReport", "derived_iri", "expansion_iri", "add_derived_units", "read_derived_units",
           "derived_count"]


@dataclass(frozen=True, slots=True)
class ExpansionReport:
    """What one expansion did: units derived, added, already there, triples added, derived units in all."""

    threshold: float
    measure: str
    proposed: int
    added: int
    known: int
    triples_added: int
    derived_total: int


def derived_iri(unit: FunctionalUnit) -> str:
    """The IRI of the derived unit of ``unit``'s identity: ``id/derived/<hash>``."""
    return f"{FOONID}derived/{unit_hash(unit)}"


def expansion_iri(measure: str, threshold: float) -> str:
    """The IRI of the expansion activity at ``threshold`` by ``measure``: ``id/expansion/wup-0.9``."""
    return f"{FOONID}expansion/{measure}-{threshold:g}"


def derived_count(kb: KnowledgeBase) -> int:
    """How many derived units the store holds."""
    return kb.select("SELECT (COUNT(?unit) AS ?n) WHERE { ?unit a foon:DerivedUnit }")[0][0]


def add_derived_units(kb: KnowledgeBase, derived: Iterable[DerivedUnit], threshold: float,
                      measure: str) -> ExpansionReport:
    """Add the derived units the store does not hold yet, all or nothing; return what changed.

    A derived unit already there (an earlier expansion) is left as it is, so
    expanding twice adds nothing.

    Raises
    ------
    MergeError
        When the store refuses the update; it then holds what it held before.
    """
    iris = {derived_iri(item.unit): item for item in derived}
    activity = expansion_iri(measure, threshold)
    try:
        with kb.writing():
            found = existing_iris(kb, [*iris, activity])
            before = kb.triple_count()
            new = [iri for iri in iris if iri not in found]
            lines = []
            if activity not in found and new:
                lines += expansion_lines(activity, measure, threshold)
            for iri in new:
                lines += derived_unit_lines(iris[iri], iri, str(unit_iri(iris[iri].original)), activity)
            if lines:
                kb.add_statements(lines)
            total = derived_count(kb)
            added_triples = kb.triple_count() - before
    except StoreError as error:
        raise MergeError(f"expansion aborted, nothing changed: {error}") from error
    return ExpansionReport(threshold, measure, len(iris), len(new), len(iris) - len(new), added_triples, total)


_DERIVATIONS = """SELECT ?unit ?original ?from ?to ?score ?measure WHERE {
  ?unit a foon:DerivedUnit ; prov:wasDerivedFrom ?original ; foon:substitution ?substitution .
  ?substitution foon:original/rdfs:label ?from ; foon:substitute/rdfs:label ?to ;
                foon:similarity ?score ; foon:similarityMeasure ?measure .
} ORDER BY ?unit"""


def read_derived_units(kb: KnowledgeBase) -> tuple[DerivedUnit, ...]:
    """Every derived unit of the store with the annotated unit it came from and its substitution, by IRI.

    A derived unit is its original with the substitution applied
    (:func:`foonql.model.relabel_unit` made it), so it is rebuilt from the
    derivation rows alone; one whose original is not in the store is left out.
    """
    rows = kb.select(_DERIVATIONS)
    if not rows:
        return ()
    originals = {str(unit_iri(unit)): unit for unit in kb.network()}
    found = []
    for _iri, original, old, new, score, measure in rows:
        unit = originals.get(original)
        if unit is None:
            continue
        found.append(DerivedUnit(relabel_unit(unit, old, new), unit, Substitution(old, new, float(score), measure)))
    return tuple(found)
