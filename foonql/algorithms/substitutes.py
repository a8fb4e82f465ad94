"""Retrieval with substitutes: a kitchen item stands for a similar item the kitchen lacks.

``MAKE ... ALLOW SUBSTITUTES`` first retrieves as usual. Only when no task
tree exists does it look for substitutes: an object node of the network
whose label ``Y`` the kitchen lacks in that state, when the kitchen has the
same node with a similar label ``X`` instead (``spoon (clean)`` for
``ladle (clean)``: the same states, at the retrieval's level, with ``Y``
replaced by ``X``). The tree is then retrieved from the kitchen with those
nodes added, and the substitutions its leaves use are kept; each one is
then dropped in turn, worst score first, while a tree is still found
without it, so the tree uses no substitute it does not need.
"""

from __future__ import annotations

from collections.abc import Callable, Iterable, Mapping
from dataclasses import dataclass

from foonql.algorithms._index import RetrievalIndex
from foonql.algorithms.expansion import SimilarLabels
from foonql.algorithms.retrieval import TaskTreeRetriever
from foonql.errors import NoTaskTreeError
from foonql.model import ItemSubstitution, ObjectNode, TaskTree, relabel_node

__all__ = ["SubstitutedTree", "kitchen_substitutes", "tree_leaves", "retrieve_with_substitutes"]


@dataclass(frozen=True, slots=True)
class SubstitutedTree:
    """A task tree and the substitutions its leaves use (none when the kitchen sufficed)."""

    tree: TaskTree
    substitutions: tuple[ItemSubstitution, ...] = ()


def kitchen_substitutes(index: RetrievalIndex, kitchen: Iterable[ObjectNode], similar: SimilarLabels,
                        measure: str = "wup") -> dict[tuple, ItemSubstitution]:
    """For each node of ``index`` the kitchen lacks, the best kitchen item that may stand for it, by key.

    ``similar`` gives, for a label, the labels that may replace it (best
    first); only kitchen items identical to the node but for that label
    count.
    """
    level = index.level
    by_key = {node.key(level): node for node in kitchen}
    kitchen_labels = {node.label for node in by_key.values()}
    found: dict[tuple, ItemSubstitution] = {}
    for node in index.nodes:
        key = node.key(level)
        if key in by_key:
            continue
        for label, score in similar(node.label):
            if label not in kitchen_labels:
                continue
            item = by_key.get(relabel_node(node, node.label, label).key(level))
            if item is not None:
                found[key] = ItemSubstitution(node, item, score, measure)
                break
    return found


def tree_leaves(tree: TaskTree, kitchen_keys: set[tuple]) -> list[ObjectNode]:
    """The inputs of ``tree`` that neither ``kitchen_keys`` nor an earlier step provides, in order."""
    level = tree.level
    available = set(kitchen_keys)
    leaves: dict[tuple, ObjectNode] = {}
    for unit in tree.units:
        for node in unit.input_nodes:
            key = node.key(level)
            if key not in available:
                leaves.setdefault(key, node)
        available.update(node.key(level) for node in unit.output_nodes)
    return list(leaves.values())


def retrieve_with_substitutes(goal: ObjectNode, kitchen: frozenset[ObjectNode], strategy: str,
                              retriever: Callable[[frozenset[ObjectNode]], TaskTreeRetriever],
                              substitutes: Mapping[tuple, ItemSubstitution]) -> SubstitutedTree:
    """The tree for ``goal`` from ``kitchen``, using ``substitutes`` only when none exists without them.

    ``retriever(kitchen)`` gives the retriever for a kitchen. Raises the
    :class:`NoTaskTreeError` of the plain kitchen when no tree exists even
    with every substitute.
    """
    try:
        return SubstitutedTree(retriever(kitchen).retrieve(goal, strategy))
    except NoTaskTreeError as plain:
        if not substitutes:
            raise
        error = plain
    level = retriever(kitchen).index.level
    kitchen_keys = {node.key(level) for node in kitchen}
    offered = dict(substitutes)
    try:
        tree = retriever(kitchen | {item.needed for item in offered.values()}).retrieve(goal, strategy)
    except NoTaskTreeError:
        raise error from None
    used = {node.key(level): offered[node.key(level)] for node in tree_leaves(tree, kitchen_keys)
            if node.key(level) in offered}
    for key in sorted(used, key=lambda key: (used[key].score, str(used[key].needed))):
        trial = {other: item for other, item in used.items() if other != key}
        try:
            smaller = retriever(kitchen | {item.needed for item in trial.values()}).retrieve(goal, strategy)
        except NoTaskTreeError:
            continue
        tree, used = smaller, {node.key(level): trial[node.key(level)]
                               for node in tree_leaves(smaller, kitchen_keys) if node.key(level) in trial}
    ordered = [used[node.key(level)] for node in tree_leaves(tree, kitchen_keys) if node.key(level) in used]
    return SubstitutedTree(tree, tuple(ordered))
