"""``EXPAND [ABOVE t] ;`` and :func:`expand_kb`: add the units FOON-EXP derives, marked as derived.

Expansion (Paulius, Jelodar and Sun, ICRA 2018) substitutes each object
label of each annotated unit by every other object label of the knowledge
base at least ``t`` similar to it (Wu-Palmer over WordNet,
:mod:`foonql.normalize.similarity`; 0.9 by default, as the reference tools'
``FOON_generalization.py``), by the rule of
:mod:`foonql.algorithms.expansion`. The new units are written as
``foon:DerivedUnit`` with their provenance (:mod:`foonql.rdf.derived`), all
or nothing; expanding again adds nothing. ``MAKE ... WITH EXPANSION`` may use
them; nothing else treats them as annotated.
"""

from __future__ import annotations

import time
from dataclasses import dataclass
from typing import TYPE_CHECKING

from foonql.algorithms import expand_units
from foonql.errors import FoonValueError
from foonql.query import ast
from foonql.query.context import QueryContext, Runtime
from foonql.query.render import number_text
from foonql.query.results import StatementResult
from foonql.query.statements._base import Operation, StatementKind
from foonql.query.statements.make import check_threshold
from foonql.rdf import KnowledgeBase
from foonql.rdf.derived import ExpansionReport, add_derived_units
from foonql.wording import counted

if TYPE_CHECKING:  # imported when an expansion runs: WordNet is needed only then
    from foonql.normalize import Similarity

__all__ = ["DEFAULT_EXPANSION_THRESHOLD", "expand_kb", "ExpandOp", "ExpandResult", "EXPAND"]

DEFAULT_EXPANSION_THRESHOLD = 0.9
"""The reference tools' default threshold of ``FOON_generalization.py``."""


def expand_kb(kb: KnowledgeBase, threshold: float = DEFAULT_EXPANSION_THRESHOLD, *,
              similarity: Similarity | None = None, measure: str = "wup") -> ExpansionReport:
    """Add to ``kb`` the units derived from its annotated units at ``threshold``, all or nothing.

    Raises
    ------
    FoonValueError
        For a threshold outside (0, 1], an unknown measure, or without WordNet.
    MergeError
        When the store refuses the update; it then holds what it held before.
    """
    from foonql.normalize import MEASURES, default_similarity

    if not 0 < threshold <= 1:
        raise FoonValueError(f"a similarity threshold is above 0 and at most 1, not {threshold!r}")
    if measure not in MEASURES:
        raise FoonValueError(f"unknown similarity measure {measure!r}; expected one of {', '.join(MEASURES)}")
    similarity = similarity or default_similarity()
    if not similarity.available:
        raise FoonValueError(f"expansion needs WordNet: {similarity.reason}")
    network = kb.network()
    labels = {node.label for unit in network for node in (*unit.input_nodes, *unit.output_nodes)}
    similar = similarity.similar_pairs(labels, threshold, measure)
    similarity.save()
    derived = expand_units(network, lambda label: similar.get(label, ()), measure)
    return add_derived_units(kb, derived, threshold, measure)


@dataclass(frozen=True, slots=True)
class ExpandOp(Operation):
    """Expand the knowledge base at ``threshold`` (Wu-Palmer)."""

    kind = "expand"
    threshold: float = DEFAULT_EXPANSION_THRESHOLD


@dataclass(frozen=True, slots=True)
class ExpandResult(StatementResult):
    """What an expansion did, and how long it took."""

    kind = "expand"
    report: ExpansionReport | None = None
    seconds: float = 0.0

    def _fields(self) -> dict:
        r = self.report
        return {"threshold": r.threshold, "measure": r.measure, "derived": r.proposed, "added": r.added,
                "known": r.known, "triples_added": r.triples_added,
                "derived_units": r.derived_total, "seconds": round(self.seconds, 3)}

    def to_text(self) -> str:
        r = self.report
        return (f"EXPAND ABOVE {number_text(r.threshold)} ({r.measure}): {counted(r.proposed, 'unit')} derived, "
                f"{r.added} new, {r.known} already there; "
                f"{counted(r.derived_total, 'derived unit')} in all ({self.seconds:.2f} s)")


def compile_expand(node: ast.Expand, ctx: QueryContext) -> ExpandOp:
    if ctx.guarded and not ctx.writable:
        raise ctx.error("EXPAND would change a persistent knowledge base, and the session is read-only "
                        "(open it writable: `--writable`)", node)
    threshold = DEFAULT_EXPANSION_THRESHOLD if node.threshold is None else node.threshold
    return ExpandOp(node, check_threshold(threshold, node, ctx))


def run_expand(op: ExpandOp, runtime: Runtime) -> ExpandResult:
    start = time.perf_counter()
    report = expand_kb(runtime.kb, op.threshold, similarity=runtime.views.similarity)
    return ExpandResult(op.statement, report, time.perf_counter() - start)


EXPAND = StatementKind((ast.Expand,), ExpandOp, compile_expand, run_expand, ExpandResult)
