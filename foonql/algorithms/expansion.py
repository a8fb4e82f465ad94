"""FOON-EXP: new functional units made by substituting an object label with a similar one.

As the reference tools' ``FOON_generalization.py`` expands a network
(Paulius, Jelodar and Sun, ICRA 2018): for every annotated unit and every
object label ``Y`` of one of its object nodes, and every other label ``X``
of the network's object nodes at least as similar to ``Y`` as the
threshold, the unit with ``Y`` replaced by ``X`` everywhere in it (the
objects labelled ``Y``, in any state; ``Y`` among the ingredients of a
container; ``Y`` as the related object of a state) is a derived unit, unless
it equals a unit already there. One substitution makes one derived unit;
derived units are not expanded again.

One difference from the reference: a unit that already mentions ``X`` is
not expanded by ``Y -> X`` (``salt`` and ``pepper`` in one unit would become
two ``pepper`` objects, one unit that mixes a thing with itself).
"""

from __future__ import annotations

from collections.abc import Callable, Iterable, Sequence

from foonql.model import DerivedUnit, FunctionalUnit, Substitution, relabel_unit, unit_labels

__all__ = ["SimilarLabels", "expand_units"]

SimilarLabels = Callable[[str], Sequence[tuple[str, float]]]
"""A label -> the labels similar enough to stand for it, with their scores, best first."""


def expand_units(units: Iterable[FunctionalUnit], similar: SimilarLabels, measure: str = "wup") -> list[DerivedUnit]:
    """The derived units of ``units``, in the order of their originals (labels in order, best substitute first).

    ``similar`` gives, for a label, the labels that may replace it with their
    scores (:class:`foonql.normalize.Similarity` over the network's object
    labels, above the threshold). A derived unit equal to a unit of
    ``units`` or to one derived before it is left out.
    """
    units = list(units)
    known = {unit.key() for unit in units}
    derived: dict[tuple, DerivedUnit] = {}
    for unit in units:
        mentioned = unit_labels(unit)
        for old in dict.fromkeys(node.label for node in (*unit.input_nodes, *unit.output_nodes)):
            for new, score in similar(old):
                if new in mentioned:
                    continue
                made = relabel_unit(unit, old, new)
                key = made.key()
                if key not in known and key not in derived:
                    derived[key] = DerivedUnit(made, unit, Substitution(old, new, score, measure))
    return list(derived.values())
