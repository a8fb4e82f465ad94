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
A folder store of at least :data:`STORED_MAKE_UNITS` units answers ``MAKE``
at level 3 without the Python model of its network too: goals resolve against
their candidates and those candidates' producers read from the store
(:func:`foonql.rdf.cone.goal_producers`), the search runs on the network's
integer arrays kept in the store's folder (:meth:`KnowledgeBase.stored_index`),
and the units of a tree are read from the store as the network reads them.
"""

from __future__ import annotations

from collections import OrderedDict
from collections.abc import Callable, Iterable, Mapping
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
from foonql.rdf.cone import Cone, backward_cone, cone_network, cone_nodes, goal_producers, nodes_labelled, read_units
from foonql.rdf.derived import read_derived_units
from foonql.rdf.iris import node_iri

if TYPE_CHECKING:  # imported when first used: WordNet is needed only by substitutes and categories
    from foonql.normalize import Similarity
    from foonql.normalize.categories import Categories

__all__ = ["ANNOTATED", "EXPANSION", "STORED_MAKE_UNITS", "StoreViews"]

_RETRIEVERS = 16
STORED_MAKE_UNITS = 200_000
"""Units from which a folder store answers level-3 ``MAKE`` from its stored index, not the Python model
(which takes about 1.8 GB per 100,000 units)."""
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
        """Fetch what resolving goals labelled one of ``labels`` at ``level`` needs, when the network is not read whole.

        On a remote endpoint, their backward cones; on a large folder store
        (:meth:`stored`), the candidate nodes and their producers. Elsewhere
        nothing: MAKE's views are those of the whole network.
        """
        stored = not self.remote and self.stored()
        if not (self.remote or stored):
            return
        self._view("cones", lambda: None)  # drop what an earlier store generation fetched
        goals = nodes_labelled(self.kb, labels)
        goals -= set().union(*(asked for at, asked in self._asked.items() if at <= level or stored))
        if goals:
            self.cones.append(goal_producers(self.kb, goals) if stored else backward_cone(self.kb, goals, level))
            self._asked.setdefault(level, set()).update(goals)
            if stored:  # the index and retrievers stay: only the goals' vocabulary grew
                for key in ("cone network", "vocabulary"):
                    self._views.pop(key, None)
            else:
                self._forget()

    def stored(self) -> bool:
        """Whether level-3 ``MAKE`` runs on the store's kept index (a folder store of many units), not the model."""
        return self._view("stored", lambda: self.kb.kind != "remote" and self.kb.folder is not None
                          and self.kb.unit_count() >= STORED_MAKE_UNITS)

    def _cone_network(self) -> FoonNetwork:
        return self._view("cone network", lambda: cone_network(self.cones))

    def _make_network(self) -> FoonNetwork:
        """The network MAKE works in: the cones fetched (remote) or the whole network."""
        return self._cone_network() if self.remote else self.kb.network()

    def vocabulary(self) -> Vocabulary:
        """The knowledge base's object nodes (remote or stored: those fetched for goals), indexed for resolving goals."""
        if self.remote or self.stored():
            return self._view("vocabulary", lambda: Vocabulary(self._cone_network(), cone_nodes(self.cones)))
        return self._view("vocabulary", lambda: Vocabulary(self.kb.network()))

    def producers_of(self, nodes: Iterable[ObjectNode]) -> Mapping[tuple, list[FunctionalUnit]]:
        """The units making each of ``nodes`` (among others), by node key: the vocabulary's, or read from a large folder store."""
        if not self.stored():
            return self.vocabulary().producers
        return Vocabulary(goal_producers(self.kb, {str(node_iri(node)) for node in nodes}).network).producers

    def _stored_index(self) -> RetrievalIndex:
        """The level-3 retrieval index on the store's kept arrays, its units read from the store when a tree takes them."""
        stored = self.kb.stored_index()
        labels = set(self.kb.named_select("read_labels"))

        def read(iri: str) -> FunctionalUnit:
            return next(iter(read_units(self.kb, [iri], labels)))

        return RetrievalIndex(3, stored.store_units(read), stored.nodes, stored.ids, stored.inputs, stored.products,
                              stored.producers, stored.consumers)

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
        if level == 3 and self.stored():
            return self._view(("index", level), self._stored_index)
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
