"""The one-mode projection of objects: a FOON with its motion nodes removed.

Each functional unit gives an edge from each of its input objects to each of
its output objects, direction kept (Paulius et al., IROS 2016, "Analysis of
FOON"). Objects are taken at a hierarchy level: 1 the object type
(``bowl``), 2 the type and its state labels (``bowl (contains, empty)``,
states sorted), 3 the object node itself (``bowl (contains {salt})``).

The projection is built straight into sparse matrices with integer ids
(:class:`Projection`): the store's ``foon:input``, ``foon:output``, label,
object type and state triples are read in one scan each
(:meth:`~foonql.rdf.KnowledgeBase.subject_objects`), the units become two
unit-by-object incidence matrices, and their product counts the units behind
each edge. A networkx graph of it (:func:`projection`) is made on demand, for
drawing and as a cross-check. Both are cached per knowledge base, store
generation and level.
"""

from __future__ import annotations

import csv
import os
from array import array
import weakref
from collections import defaultdict
from collections.abc import Iterable
from dataclasses import dataclass
from functools import cached_property
from pathlib import Path

import networkx as nx
import numpy as np
import scipy.sparse as sp

from foonql.analysis.classify import UtensilRule, utensil_rule
from foonql.model import check_level
from foonql.rdf import KnowledgeBase

__all__ = [
    "Projection",
    "sparse_projection",
    "projection",
    "as_projection",
    "projection_summary",
    "adjacency_matrix",
    "write_projection",
    "read_adjacency",
]

_CACHE: weakref.WeakKeyDictionary[KnowledgeBase, tuple[int, dict]] = weakref.WeakKeyDictionary()


@dataclass(frozen=True, eq=False)
class Projection:
    """A one-mode projection on integer ids: object ``i`` is ``names[i]``.

    ``units[i, j]`` is how many units have object ``i`` among their inputs
    and object ``j`` among their outputs (the diagonal is always 0: an object
    on both sides of a unit is listed in ``self_loops`` instead, which the
    reference tools' degree counts). ``objects[i]`` is the object type and
    ``kinds[i]`` ``"utensil"`` or ``"ingredient"``
    (:mod:`foonql.analysis.classify`). ``level`` is None for a projection
    made from an arbitrary graph.
    """

    level: int | None
    names: tuple[str, ...]
    objects: tuple[str, ...]
    kinds: tuple[str, ...]
    units: sp.csr_array
    self_loops: tuple[str, ...] = ()

    def __len__(self) -> int:
        return len(self.names)

    @property
    def edges(self) -> int:
        """The number of edges (object pairs joined by some unit)."""
        return self.units.nnz

    @cached_property
    def index(self) -> dict[str, int]:
        """Each name's id."""
        return {name: position for position, name in enumerate(self.names)}

    @cached_property
    def adjacency(self) -> sp.csr_array:
        """The 0/1 adjacency matrix as floats, rows = inputs, columns = outputs."""
        matrix = self.units.astype(float)
        matrix.data[:] = 1.0
        return matrix

    def edge_list(self) -> list[tuple[str, str, int]]:
        """Every edge as (source, target, units), by source then target id."""
        edges = self.units.tocoo()
        names = self.names
        return [(names[row], names[column], count)
                for row, column, count in zip(edges.row.tolist(), edges.col.tolist(), edges.data.tolist())]

    @cached_property
    def graph(self) -> nx.DiGraph:
        """The projection as a frozen networkx graph (edges carry ``units``), for drawing and checks."""
        G = nx.DiGraph(level=self.level, self_loops=self.self_loops)
        G.add_nodes_from((name, {"object": object_type, "kind": kind})
                         for name, object_type, kind in zip(self.names, self.objects, self.kinds))
        G.add_edges_from((source, target, {"units": count}) for source, target, count in self.edge_list())
        return nx.freeze(G)

    @classmethod
    def from_graph(cls, G: nx.DiGraph) -> Projection:
        """The projection of a networkx graph, in its node order; ``units`` from the edge attribute, else 1."""
        names = tuple(G)
        if not names:
            return cls(G.graph.get("level"), (), (), (), sp.csr_array((0, 0), dtype=np.int64))
        units = nx.to_scipy_sparse_array(G, nodelist=names, weight="units", dtype=np.int64, format="csr")
        units.setdiag(0)
        units.eliminate_zeros()
        return cls(G.graph.get("level"), names,
                   tuple(G.nodes[name].get("object", name) for name in names),
                   tuple(G.nodes[name].get("kind", "ingredient") for name in names),
                   sp.csr_array(units), tuple(G.graph.get("self_loops", ())))


def as_projection(G: Projection | nx.DiGraph) -> Projection:
    """``G`` itself when it is a :class:`Projection`, else the projection of the networkx graph."""
    return G if isinstance(G, Projection) else Projection.from_graph(G)


def _node_names(kb: KnowledgeBase, level: int) -> tuple[dict[str, str], dict[str, str]]:
    """Each node IRI's name at ``level``, and each name's object type.

    Only the labels the level needs are kept (at level 1 the object types'
    alone, not every node's).
    """
    type_of = dict(kb.subject_objects("foon:objectType"))
    named = set(type_of.values())
    if level == 3:
        named.update(type_of)
    elif level == 2:
        state_types = dict(kb.subject_objects("foon:stateType"))
        related = dict(kb.subject_objects("foon:relatedObject"))
        named.update(state_types.values(), related.values())
    labels: dict[str, str] = {}
    for subject, label in kb.subject_objects("rdfs:label"):
        if subject in named and (subject not in labels or label < labels[subject]):
            labels[subject] = label  # a node two loads list in two orders has two display labels: the smaller
    types = {node: labels[kind] for node, kind in type_of.items()}
    if level == 3:
        names = {node: labels[node] for node in types}
    elif level == 1:
        names = types
    else:
        states: dict[str, set[str]] = defaultdict(set)
        for node, state in kb.subject_objects("foon:state"):
            label = labels[state_types[state]]
            states[node].add(f"{label} [{labels[related[state]]}]" if state in related else label)
        names = {node: f"{kind} ({', '.join(sorted(states[node]))})" if node in states else kind
                 for node, kind in types.items()}
    return names, {names[node]: kind for node, kind in types.items()}


def _pair_ids(pairs: Iterable[tuple[str, str]], units: dict[str, int],
              node_ids: dict[str, int]) -> tuple[np.ndarray, np.ndarray]:
    """The unit id (numbered on first sight in ``units``) and object id of each (unit, node) pair."""
    rows, columns = array("q"), array("q")
    for unit, node in pairs:
        rows.append(units.setdefault(unit, len(units)))
        columns.append(node_ids[node])
    return np.frombuffer(rows, dtype=np.int64), np.frombuffer(columns, dtype=np.int64)


def _build(kb: KnowledgeBase, level: int, rule: UtensilRule) -> Projection:
    names_of, object_of = _node_names(kb, level)
    names = tuple(sorted(object_of))
    index = {name: position for position, name in enumerate(names)}
    node_ids = {node: index[name] for node, name in names_of.items()}
    units: dict[str, int] = {}
    incidence = [_pair_ids(kb.subject_objects(side), units, node_ids) for side in ("foon:input", "foon:output")]
    shape = (len(units), len(names))
    inputs, outputs = (sp.csr_array((np.ones(len(rows)), (rows, columns)), shape=shape)
                       for rows, columns in incidence)
    for matrix in (inputs, outputs):
        matrix.sum_duplicates()
        matrix.data[:] = 1.0  # an object twice on one side of a unit counts once
    counts = sp.csr_array((inputs.T @ outputs).astype(np.int64))
    loops = counts.diagonal().nonzero()[0]
    counts.setdiag(0)
    counts.eliminate_zeros()
    objects = tuple(object_of[name] for name in names)
    kind_of = {label: rule.kind(label) for label in set(objects)}
    return Projection(level, names, objects, tuple(kind_of[label] for label in objects), sp.csr_array(counts),
                      tuple(names[position] for position in loops))


def sparse_projection(kb: KnowledgeBase, level: int = 1) -> Projection:
    """The one-mode projection of the objects of ``kb`` at hierarchy ``level``, on sparse matrices.

    Every object node of the store is an object, joined to others or not;
    names are in sorted order. Cached per store change and level.

    >>> from foonql.kb import default_kb
    >>> P = sparse_projection(default_kb(), level=1)
    >>> P.kinds[P.index["bowl"]], P.level
    ('utensil', 1)
    """
    check_level(level)
    rule = utensil_rule()
    generation, projections = _CACHE.get(kb, (None, {}))
    if generation != kb.generation:
        projections = {}
        _CACHE[kb] = (kb.generation, projections)
    key = (level, rule)
    if key not in projections:
        projections[key] = _build(kb, level, rule)
    return projections[key]


def projection(kb: KnowledgeBase, level: int = 1) -> nx.DiGraph:
    """The one-mode projection of the objects of ``kb`` at hierarchy ``level``, as a networkx graph.

    Parameters
    ----------
    kb : KnowledgeBase
        The store to read.
    level : int
        1 (object types), 2 (types with their states and related objects) or 3 (object nodes).

    Returns
    -------
    networkx.DiGraph
        A frozen graph (copy it to modify it), the ``graph`` of
        :func:`sparse_projection`. Nodes are object names at the level, in
        sorted order, with attributes ``object`` (the object type) and
        ``kind`` (``"utensil"`` or ``"ingredient"``, see
        :mod:`foonql.analysis.classify`); an edge ``a -> b`` means some unit
        has ``a`` among its inputs and ``b`` among its outputs, and carries
        ``units``, how many units do. Self-loops (an object among both the
        inputs and the outputs of a unit, at the level) are left out. Every
        object node of the store is a node, joined to others or not.
        ``graph.graph["level"]`` is the level, ``graph.graph["self_loops"]``
        the objects left out of a self-loop (which the reference tools' degree counts).

    Examples
    --------
    >>> from foonql.kb import default_kb
    >>> G = projection(default_kb(), level=1)
    >>> G.nodes["bowl"]["kind"], G.graph["level"]
    ('utensil', 1)
    """
    return sparse_projection(kb, level).graph


def projection_summary(G: Projection | nx.DiGraph) -> dict[str, object]:
    """Counts of a projection: objects, edges, density, isolated objects, components, utensils.

    >>> projection_summary(nx.DiGraph([("knife", "tomato")], level=1))["edges"]
    1
    """
    import scipy.sparse.csgraph as csgraph  # here: only the summary needs it

    P = as_projection(G)
    n = len(P)
    touching = P.units.sum(axis=0) + P.units.sum(axis=1)
    components = csgraph.connected_components(P.units, directed=True, connection="weak")[0] if n else 0
    return {
        "level": P.level,
        "objects": n,
        "edges": P.edges,
        "density": P.edges / (n * (n - 1)) if n > 1 else 0.0,
        "isolated": int(np.count_nonzero(touching == 0)),
        "components": int(components),
        "utensils": P.kinds.count("utensil"),
        "ingredients": P.kinds.count("ingredient"),
    }


def adjacency_matrix(G: Projection | nx.DiGraph) -> tuple[sp.csr_array, list[str]]:
    """The 0/1 adjacency matrix of a projection, rows = inputs, columns = outputs, and its node list.

    ``A[i, j] == 1`` when an edge goes from ``nodes[i]`` to ``nodes[j]``;
    the node order is the graph's.
    """
    P = as_projection(G)
    return P.adjacency.astype(np.int8), list(P.names)


def _nodes_path(matrix_path: Path) -> Path:
    return matrix_path.with_name(matrix_path.name.removesuffix(".npz") + ".nodes.csv")


def write_projection(G: Projection | nx.DiGraph, path: str | os.PathLike) -> tuple[Path, Path]:
    """Write a projection's adjacency matrix (``.npz``) and its node list (``.nodes.csv``).

    The matrix goes to ``path`` (``.npz`` is added when missing) as written
    by :func:`scipy.sparse.save_npz`; the node list goes beside it, named
    ``<stem>.nodes.csv``, with columns ``index,name,object,kind`` (index =
    row and column of the matrix). Returns both paths.
    """
    P = as_projection(G)
    matrix, nodes = adjacency_matrix(P)
    matrix_path = Path(path)
    if matrix_path.suffix != ".npz":
        matrix_path = matrix_path.with_name(matrix_path.name + ".npz")
    nodes_path = _nodes_path(matrix_path)
    sp.save_npz(matrix_path, matrix)
    with nodes_path.open("w", encoding="utf-8", newline="") as stream:
        writer = csv.writer(stream, lineterminator="\n")
        writer.writerow(("index", "name", "object", "kind"))
        for index, name in enumerate(nodes):
            writer.writerow((index, name, P.objects[index], P.kinds[index]))
    return matrix_path, nodes_path


def read_adjacency(path: str | os.PathLike) -> tuple[sp.csr_array, list[str]]:
    """Read back what :func:`write_projection` wrote: the matrix and the node names in index order."""
    matrix_path = Path(path)
    matrix = sp.csr_array(sp.load_npz(matrix_path))
    with _nodes_path(matrix_path).open(encoding="utf-8", newline="") as stream:
        rows = list(csv.DictReader(stream))
    return matrix, [row["name"] for row in rows]
