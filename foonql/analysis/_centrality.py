"""Degree, eigenvector and Katz centrality of the objects of a FOON, on its one-mode projection.

All three follow networkx's definitions (a test checks them against
``degree_centrality``, ``eigenvector_centrality_numpy`` and
``katz_centrality_numpy``) but are computed on the scipy sparse adjacency
matrix, so that a level-3 projection of FOON-111 (3,877 objects) takes
milliseconds:

- **degree**: the neighbours of a node over ``n - 1``;
- **eigenvector**: the dominant eigenvector ``x`` of the adjacency matrix,
  ``lambda x_v = sum of x_u over the edges u -> v``, scaled to unit length;
- **Katz**: ``x_v = alpha * sum of x_u over the edges u -> v + 1``, scaled to
  unit length, with ``alpha = 0.5 / max(lambda_max, 1)``, half the largest
  value for which the series converges (and below 1 on graphs whose largest
  eigenvalue is under 1): walks of length k weigh ``2**-k`` relative to the
  walks that eigenvector centrality counts, halfway between degree
  (``alpha -> 0``) and eigenvector centrality (``alpha -> 1/lambda_max``).

``conventions="reference"`` computes them as the reference tools do
(foon_api's ``_calculateCentrality``, with its eigenvector read as a column,
its fault being a row): on the directed projection along out-edges with the
identity added to the adjacency matrix (``M = A + I``), degree the number of
out-neighbours with the object itself when a unit has it among both its
inputs and outputs, eigenvector the dominant right eigenvector of ``M``, and
Katz the solution of ``(I - alpha M) x = 1`` with ``alpha = 1 / (lambda_max(M)
+ 0.25)``. Scores are then the reference's own numbers (counts for degree,
Katz unscaled), so they compare with its files.

``direction`` says which edges count. ``"undirected"`` (the default) forgets
the direction of the projection's edges, as the paper's analysis did: an
object is central when it is joined to many central objects, made from them
or made into them. ``"in"`` keeps the direction as networkx does on a
directed graph (left eigenvector: an object is central when it is made from
central objects); ``"out"`` the reverse (an object is central when it goes
into central objects). The directed projection is close to acyclic at level
3, so its eigenvector centrality is zero for most objects there.

References
----------
Paulius et al., "Functional Object-Oriented Network for Manipulation
Learning", IROS 2016, section "Analysis of FOON".
"""

from __future__ import annotations

from collections.abc import Iterable
from dataclasses import dataclass

import networkx as nx
import numpy as np
import scipy.sparse as sp

from foonql.analysis._projection import Projection, as_projection, sparse_projection
from foonql.choices import (
    ANALYSIS_LEVEL,
    ANALYSIS_TOP,
    CENTRALITY_BOTTOM,
    CENTRALITY_CONVENTION,
    CENTRALITY_CONVENTIONS,
    CENTRALITY_DIRECTION,
    CENTRALITY_DIRECTIONS,
    CENTRALITY_MEASURES,
)
from foonql.errors import AnalysisError, FoonValueError
from foonql.rdf import KnowledgeBase

__all__ = [
    "DEFAULT_LEVEL",
    "DEFAULT_TOP",
    "DEFAULT_BOTTOM",
    "MEASURES",
    "DIRECTIONS",
    "KATZ_FRACTION",
    "CONVENTIONS",
    "CentralityRow",
    "katz_alpha",
    "centralities",
    "rank_rows",
    "centrality",
]

MEASURES = CENTRALITY_MEASURES
DIRECTIONS = CENTRALITY_DIRECTIONS
KATZ_FRACTION = 0.5
CONVENTIONS = CENTRALITY_CONVENTIONS
_REFERENCE_KATZ_SHIFT = 0.25

DEFAULT_LEVEL = ANALYSIS_LEVEL
DEFAULT_TOP = ANALYSIS_TOP
DEFAULT_BOTTOM = CENTRALITY_BOTTOM
_DENSE_BELOW = 64
_ZERO = 1e-12


@dataclass(frozen=True, slots=True)
class CentralityRow:
    """One object's centrality: its rank (1 = most central), name, type, utensil or ingredient, score."""

    rank: int
    name: str
    object: str
    kind: str
    score: float
    measure: str


def _check(measure: str, direction: str | None, conventions: str = CENTRALITY_CONVENTION) -> str:
    """Check the arguments; return the direction (the conventions' own when None)."""
    if measure not in MEASURES:
        raise FoonValueError(f"Expected a centrality measure among {', '.join(MEASURES)}, got {measure!r}.")
    if conventions not in CONVENTIONS:
        raise FoonValueError(f"Expected conventions among {', '.join(CONVENTIONS)}, got {conventions!r}.")
    if conventions == "reference":
        if direction not in (None, "out"):
            raise FoonValueError(f"the reference's centrality counts out-edges; direction {direction!r} "
                                 "does not apply to it")
        return "out"
    direction = CENTRALITY_DIRECTION if direction is None else direction
    if direction not in DIRECTIONS:
        raise FoonValueError(f"Expected a direction among {', '.join(DIRECTIONS)}, got {direction!r}.")
    return direction


def _incoming(P: Projection, direction: str) -> sp.csr_array:
    """``M[v, u] = 1`` when an edge counted in ``direction`` goes from ``u`` into ``v``."""
    A = P.adjacency
    if direction == "undirected":
        return ((A + A.T) > 0).astype(float).tocsr()
    return (A.T if direction == "in" else A).tocsr()


def _dominant(M: sp.csr_array, symmetric: bool) -> tuple[float, float, np.ndarray]:
    """The two largest eigenvalues of ``M`` (real parts) and the eigenvector of the largest."""
    import scipy.linalg  # here: the eigensolvers take 0.3 s to import, and only this needs them
    import scipy.sparse.linalg as spla

    n = M.shape[0]
    if n < _DENSE_BELOW:
        dense = M.toarray()
        values, vectors = scipy.linalg.eigh(dense) if symmetric else scipy.linalg.eig(dense)
        order = np.argsort(-values.real)
        second = values.real[order[1]] if n > 1 else -np.inf
        return values.real[order[0]], second, vectors[:, order[0]].real
    start = np.ones(n)  # a fixed start vector: the same scores on every run
    try:
        if symmetric:
            values, vectors = spla.eigsh(M, k=2, which="LA", v0=start)
        else:
            values, vectors = spla.eigs(M, k=2, which="LR", v0=start)
    except spla.ArpackNoConvergence as error:
        raise AnalysisError(f"the largest eigenvalue of the projection was not found: {error}") from error
    order = np.argsort(-values.real)
    return values.real[order[0]], values.real[order[1]], vectors[:, order[0]].real


def katz_alpha(largest_eigenvalue: float) -> float:
    """The Katz attenuation foonql uses: ``KATZ_FRACTION / max(lambda_max, 1)``.

    >>> katz_alpha(40.0), katz_alpha(0.0)
    (0.0125, 0.5)
    """
    return KATZ_FRACTION / max(largest_eigenvalue, 1.0)


def centralities(
    G: Projection | nx.DiGraph, measures: Iterable[str] = MEASURES, direction: str | None = None,
    conventions: str = CENTRALITY_CONVENTION,
) -> dict[str, dict[str, float]]:
    """The centralities of every node of a projection, by measure.

    Parameters
    ----------
    G : Projection or networkx.DiGraph
        A one-mode projection (:func:`~foonql.analysis._projection.sparse_projection`,
        or its networkx graph :func:`~foonql.analysis._projection.projection`),
        or any directed graph (its self-loops are left out).
    measures : iterable of str
        Among ``"degree"``, ``"eigenvector"``, ``"katz"``.
    direction : str or None
        ``"undirected"`` (foonql's default), ``"in"`` or ``"out"`` (the only
        one, and the default, of the reference's conventions).
    conventions : str
        ``"foonql"`` or ``"reference"`` (see the module notes).

    Returns
    -------
    dict
        ``{measure: {node: score}}``.

    Raises
    ------
    AnalysisError
        For an empty graph, and for eigenvector centrality when it is
        undefined (no edge, or no cycle in a directed graph) or ambiguous
        (the largest eigenvalue is repeated, as with two equal components).

    Examples
    --------
    >>> G = nx.DiGraph([("knife", "tomato"), ("tomato", "bowl"), ("salt", "bowl")])
    >>> scores = centralities(G, ["degree"])["degree"]
    >>> scores["bowl"], scores["knife"]
    (0.6666666666666666, 0.3333333333333333)
    """
    measures = list(dict.fromkeys(measures))
    for measure in measures:
        _check(measure, direction, conventions)
    direction = _check(MEASURES[0], direction, conventions)
    P = as_projection(G)
    if len(P) == 0:
        raise AnalysisError("cannot compute centrality on an empty projection")
    if conventions == "reference":
        return _reference(P, measures)
    nodes = P.names
    M = _incoming(P, direction)
    results: dict[str, dict[str, float]] = {}
    if "degree" in measures:
        counts = M.sum(axis=1)
        scale = 1.0 / (len(nodes) - 1) if len(nodes) > 1 else 1.0
        results["degree"] = dict(zip(nodes, (np.asarray(counts) * scale).tolist()))
    if "eigenvector" in measures or "katz" in measures:
        largest, second, vector = _dominant(M, direction == "undirected")
    if "eigenvector" in measures:
        results["eigenvector"] = dict(zip(nodes, _eigenvector(largest, second, vector, direction).tolist()))
    if "katz" in measures:
        results["katz"] = dict(zip(nodes, _katz(M, katz_alpha(largest)).tolist()))
    return {measure: results[measure] for measure in measures}


def _reference(P: Projection, measures: list[str]) -> dict[str, dict[str, float]]:
    """The reference tools' degree, eigenvector and Katz centrality (see the module notes)."""
    import scipy.sparse.linalg as spla

    nodes = P.names
    A = _incoming(P, "out")
    M = (A + sp.identity(len(nodes), format="csr")).tocsr()
    results: dict[str, dict[str, float]] = {}
    if "degree" in measures:
        loops = set(P.self_loops)
        counts = np.asarray(A.sum(axis=1)).ravel()
        results["degree"] = {node: float(count + (node in loops)) for node, count in zip(nodes, counts)}
    if "eigenvector" in measures or "katz" in measures:
        largest, second, vector = _dominant(M, symmetric=False)
    if "eigenvector" in measures:
        results["eigenvector"] = dict(zip(nodes, _eigenvector(largest, second, vector, "out").tolist()))
    if "katz" in measures:
        alpha = 1.0 / (largest + _REFERENCE_KATZ_SHIFT)
        system = (sp.identity(len(nodes), format="csc") - alpha * M).tocsc()
        results["katz"] = dict(zip(nodes, spla.spsolve(system, np.ones(len(nodes))).tolist()))
    return {measure: results[measure] for measure in measures}


def _eigenvector(largest: float, second: float, vector: np.ndarray, direction: str) -> np.ndarray:
    if largest <= 1e-9:
        kind = "has no edge" if direction == "undirected" else f"has no cycle along {direction}-edges"
        raise AnalysisError(f"eigenvector centrality is undefined: the projection {kind}")
    if largest - second <= 1e-9 * largest:
        raise AnalysisError(
            f"eigenvector centrality is ambiguous: the largest eigenvalue {largest:.6g} is repeated "
            "(several components of equal weight); use degree or katz"
        )
    vector = vector * np.sign(vector.sum()) / np.linalg.norm(vector)
    vector[vector < _ZERO] = 0.0  # rounding noise where the exact vector is 0: ties, ranked by name
    return vector


def _katz(M: sp.csr_array, alpha: float, tol: float = 1e-12, max_iter: int = 10_000) -> np.ndarray:
    """Solve ``x = alpha M x + 1`` by fixed-point iteration (contracting: ``alpha lambda_max <= 0.5``)."""
    ones = np.ones(M.shape[0])
    x = ones
    for _ in range(max_iter):
        following = ones + alpha * (M @ x)
        if np.abs(following - x).max() <= tol * np.abs(following).max():
            return following / np.linalg.norm(following)
        x = following
    raise AnalysisError(f"Katz centrality did not converge in {max_iter} iterations (alpha = {alpha:.6g})")


def rank_rows(G: Projection | nx.DiGraph, scores: dict[str, float], measure: str,
              top: int | None = 10, bottom: int = 0) -> list[CentralityRow]:
    """The ``top`` most central nodes, then the ``bottom`` least central, as rows.

    Nodes are ranked by score, highest first, ties by name; ``top=None``
    gives every node. A node is listed once even when ``top + bottom``
    exceeds the number of nodes.
    """
    order = sorted(scores, key=lambda name: (-scores[name], name))
    ranks = range(len(order)) if top is None else range(min(top, len(order)))
    if bottom and top is not None:
        ranks = [*ranks, *range(max(len(ranks), len(order) - bottom), len(order))]
    P = as_projection(G)
    rows = []
    for index in ranks:
        name = order[index]
        position = P.index[name]
        rows.append(CentralityRow(index + 1, name, P.objects[position], P.kinds[position], scores[name], measure))
    return rows


def centrality(kb: KnowledgeBase, measure: str = "degree", level: int = DEFAULT_LEVEL,
               top: int | None = DEFAULT_TOP, bottom: int = DEFAULT_BOTTOM, direction: str | None = None,
               conventions: str = CENTRALITY_CONVENTION) -> list[CentralityRow]:
    """The most (and least) central objects of ``kb`` by ``measure`` at hierarchy ``level``.

    Computed on :func:`~foonql.analysis._projection.sparse_projection` (cached per
    store change); see :func:`centralities` for ``direction`` and
    ``conventions``, :func:`rank_rows` for ``top`` and ``bottom``. Each row says whether the
    object is a utensil or an ingredient.

    Examples
    --------
    >>> from foonql.kb import default_kb
    >>> rows = centrality(default_kb(), "katz", top=3)
    >>> [row.rank for row in rows], rows[0].measure
    ([1, 2, 3], 'katz')
    """
    direction = _check(measure, direction, conventions)
    P = sparse_projection(kb, level)
    scores = centralities(P, [measure], direction, conventions)[measure]
    return rank_rows(P, scores, measure, top, bottom)
