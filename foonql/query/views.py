"""Views of a knowledge base that FoonQL statements consult, each read from the store once.

A script of many ``MAKE`` statements reads the store once (DESIGN.md,
"Retrieval"). :class:`StoreViews` keeps, per store change
(``kb.generation``, bumped by ``LOAD`` and SPARQL updates): the network read
from the store, the vocabulary of object nodes that goals resolve against,
the motion types, state and object labels, the default kitchen, the units
derived by expansion, one retrieval index per hierarchy level and network
(annotated units, or with ``WITH EXPANSION`` the derived ones too), the
substitutes a kitchen offers at a threshold, and a retriever per (level,
network, kitchen, cost table), the 16 most recent; for ``WITH GENERALISATION``,
FOON-GEN's object categories (the session's categories file, else derived from
WordNet), the compressed network per level and its retrievers. The compiler is given these views in its
:class:`~foonql.query.context.QueryContext`; the executor owns them.

On a remote endpoint the views MAKE uses (vocabulary, indexes, default
kitchen, retrievers) are those of the backward cones of the goals asked so
far (:mod:`foonql.rdf.cone`), fetched by :meth:`StoreViews.fetch_goals`, never
the whole network: a knowledge base bigger than the client answers MAKE.
"""

from __future__ import annotations

from collections import OrderedDict
from collections.abc import Callable, Iterable
from typing import TYPE_CHECKING

from foonql.algorithms import (
    CompressedNetwork,
    CostSpec,
    GeneralisedRetriever,
    RetrievalIndex,
    TaskTreeRetriever,
    build_index,
    compress_network,
    default_kitchen,
    kitchen_substitutes,
)
from foonql.model import DerivedUnit, FoonNetwork, FunctionalUnit, ItemSubstitution, ObjectNode
from foonql.query.resolve import Vocabulary
from foonql.rdf import KnowledgeBase
from foonql.rdf.cone import Cone, backward_cone, cone_network, cone_nodes, nodes_labelled
from foonql.rdf.derived import read_derived_units

if TYPE_CHECKING:  # imported when first used: WordNet is needed only by substitutes and categories
    from foonql.normalize import Similarity
    from foonql.normalize.categories import Categories

__all__ = ["ANNOTATED", "EXPANSION", "StoreViews"]

_RETRIEVERS = 16
ANNOTATED = None
"""The network of ``MAKE`` without ``WITH``: the annotated units alone."""
EXPANSION = "expansion"
"""``WITH EXPANSION``: the annotated units and those derived from them."""


class StoreViews:
    """The views of ``kb`` FoonQL statements use, rebuilt on first use after each store change.

    ``similarity`` is the session's (its senses file; None: the shared
    default); ``categories`` are FOON-GEN's (a categories file read by the
    session), None derives them from WordNet for the knowledge base's labels.
    """

    def __init__(self, kb: KnowledgeBase, similarity: Similarity | None = None,
                 categories: Categories | None = None):
        self.kb = kb
        self._similarity = similarity
        self.given_categories = categories
        self._generation = -1
        self._views: dict[object, object] = {}
        self._retrievers: OrderedDict[tuple, TaskTreeRetriever] = OrderedDict()
        self.remote = kb.kind == "remote"
        self.cones: list[Cone] = []
        """The backward cones fetched from a remote endpoint since its last change."""
        self._asked: dict[int, set[str]] = {}  # level -> goal node IRIs whose cone is fetched

    def _fresh(self) -> None:
        """Forget every view when the store changed since they were built."""
        if self._generation != self.kb.generation:
            self._forget()
            self.cones.clear()
            self._asked.clear()
            self._generation = self.kb.generation

    def _view(self, key: object, build: Callable[[], object]):
        self._fresh()
        if key not in self._views:
            self._views[key] = build()
        return self._views[key]

    def _forget(self) -> None:
        self._views.clear()
        self._retrievers.clear()

    def network(self) -> FoonNetwork:
        """The knowledge base's network (cached by the store itself)."""
        return self.kb.network()

    def fetch_goals(self, labels: Iterable[str], level: int) -> None:
        """On a remote endpoint, fetch the backward cone (at ``level``) of every object node labelled one of ``labels``.

        Elsewhere nothing: MAKE's views are those of the whole network.
        """
        if not self.remote:
            return
        self._view("cones", lambda: None)  # drop what an earlier store generation fetched
        goals = nodes_labelled(self.kb, labels)
        goals -= set().union(*(asked for at, asked in self._asked.items() if at <= level))
        if goals:
            self.cones.append(backward_cone(self.kb, goals, level))
            self._asked.setdefault(level, set()).update(goals)
            self._forget()

    def _make_network(self) -> FoonNetwork:
        """The network MAKE works in: the cones fetched (remote) or the whole network."""
        if self.remote:
            return self._view("cone network", lambda: cone_network(self.cones))
        return self.kb.network()

    def vocabulary(self) -> Vocabulary:
        """The knowledge base's object nodes (remote: those of the cones fetched), indexed for resolving goals."""
        if self.remote:
            return self._view("vocabulary", lambda: Vocabulary(self._make_network(), cone_nodes(self.cones)))
        return self._view("vocabulary", lambda: Vocabulary(self.kb.network()))

    def motion_types(self) -> frozenset[str]:
        """The motion types of the knowledge base's units."""
        return self._view("motions", lambda: frozenset(self.kb.network().motion_types()))

    def state_labels(self) -> frozenset[str]:
        """The labels of every state of every object node."""
        return self._view("states", lambda: frozenset(
            state.label for node in self.vocabulary().nodes.values() for state in node.states))

    def object_labels(self) -> frozenset[str]:
        """The labels of the object nodes."""
        return self._view("objects", lambda: frozenset(self.vocabulary().by_label))

    def sources(self) -> frozenset[str]:
        """The source files the units came from."""
        return self._view("sources", lambda: frozenset(
            source for unit in self.kb.network() for source in unit.sources))

    def source_files(self) -> dict[str, tuple[int | None, tuple[str, ...]]]:
        """Every source file: (units read from it, the videos it annotates)."""
        return self._view("source files", self.kb.source_files)

    def improbable_unit(self) -> FunctionalUnit | None:
        """A unit whose motion's success rate is not in (0, 1] (``COSTS BY SUCCESS RATE`` refuses it), if any."""
        return self._view("improbable", lambda: next(
            (unit for unit in self._make_network()
             if unit.motion.success_rate is not None and not 0 < unit.motion.success_rate <= 1), None))

    @property
    def similarity(self) -> Similarity:
        """How similar object labels are: the session's (its senses file), else the shared default."""
        if self._similarity is None:
            from foonql.normalize import default_similarity

            self._similarity = default_similarity()
        return self._similarity

    def derived(self) -> tuple[DerivedUnit, ...]:
        """The units derived by expansion, with what each came from."""
        return self._view("derived", lambda: read_derived_units(self.kb))

    def derivations(self) -> dict[FunctionalUnit, DerivedUnit]:
        """Each derived unit's derivation, by the unit."""
        return self._view("derivations", lambda: {item.unit: item for item in self.derived()})

    def index(self, level: int, network: str | None = ANNOTATED) -> RetrievalIndex:
        """The retrieval index at hierarchy ``level`` of the annotated units, or (``expansion``) with the derived."""
        if network == EXPANSION:
            return self._view(("index", level, network), lambda: build_index(
                [*self._make_network().units, *(item.unit for item in self.derived())], level))
        return self._view(("index", level), lambda: build_index(self._make_network().units, level))

    def substitutes(self, level: int, network: str | None, kitchen: frozenset[ObjectNode],
                    threshold: float) -> dict[tuple, ItemSubstitution]:
        """For each node of the index the kitchen lacks, the kitchen item at least ``threshold`` similar to it."""
        def build() -> dict[tuple, ItemSubstitution]:
            similarity = self.similarity
            labels = sorted({node.label for node in kitchen})
            similar = {}

            def similar_labels(label: str) -> list[tuple[str, float]]:
                if label not in similar:
                    similar[label] = similarity.similar(label, labels, threshold)
                return similar[label]

            found = kitchen_substitutes(self.index(level, network), kitchen, similar_labels)
            similarity.save()
            return found
        return self._view(("substitutes", level, network, kitchen, threshold), build)

    def default_kitchen(self) -> frozenset[ObjectNode]:
        """The knowledge base's input-only object nodes (at level 3)."""
        return self._view("kitchen", lambda: default_kitchen(self.index(3)))

    def categories(self) -> Categories:
        """FOON-GEN's object categories: the session's file, else derived from WordNet by :attr:`similarity`'s
        senses (once per store change)."""
        if self.given_categories is not None:
            return self.given_categories
        from foonql.normalize.categories import categories_for

        return self._view("categories", lambda: categories_for(self.kb.network().units, similarity=self.similarity))

    def compressed(self, level: int) -> tuple[CompressedNetwork, RetrievalIndex]:
        """The network compressed by :meth:`categories` at ``level``, and its retrieval index."""
        def build() -> tuple[CompressedNetwork, RetrievalIndex]:
            compressed = compress_network(self.kb.network().units, self.categories().mapping, level)
            return compressed, build_index(compressed.units, level)
        return self._view(("compressed", level), build)

    def retriever(self, level: int, kitchen: frozenset[ObjectNode], costs: object,
                  spec: CostSpec, network: str | None = ANNOTATED) -> TaskTreeRetriever:
        """The retriever for ``kitchen`` at ``level`` over ``network`` and the cost table ``costs`` (priced by ``spec``)."""
        return self._cached((level, network, kitchen, costs),
                            lambda: TaskTreeRetriever(self.index(level, network), kitchen, cost=spec))

    def generalised_retriever(self, level: int, kitchen: frozenset[ObjectNode], costs: object,
                              spec: CostSpec) -> GeneralisedRetriever:
        """:meth:`retriever` over the compressed network (``WITH GENERALISATION``), mapping trees back."""
        def build() -> GeneralisedRetriever:
            compressed, index = self.compressed(level)
            return GeneralisedRetriever(compressed, kitchen, cost=spec, index=index)
        return self._cached(("generalised", level, kitchen, costs), build)

    def _cached(self, key: tuple, build: Callable[[], object]):
        """One of the 16 most recent retrievers, built when missing."""
        self._fresh()
        retriever = self._retrievers.get(key)
        if retriever is None:
            retriever = self._retrievers[key] = build()
            if len(self._retrievers) > _RETRIEVERS:
                self._retrievers.popitem(last=False)
        else:
            self._retrievers.move_to_end(key)
        return retriever
