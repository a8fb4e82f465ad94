"""The cheapest task tree as an integer program over the goal's cone, its cycles cut lazily.

Where the branch and bound (:mod:`foonql.algorithms._optimal`) cannot close
the gap to LM-cut's bound within its node limit (on networks in which nearly
every object can be made many ways and everything feeds everything, as the
generated ones refitted to FOON-111), the cheapest tree is found by HiGHS
(``scipy.optimize.milp``) on a model with one binary ``x_u`` per usable unit
of the goal's cone:

- some unit making the goal is used;
- a used unit's inputs outside the kitchen are each made by a used unit;
- each LM-cut landmark holds a used unit (valid for every tree; it tightens
  the relaxation from the start).

A solution of this model may hold objects that only make one another (a
cycle: flour poured back into its bag). Its units are then fired from the
kitchen; the objects they need but never reach split into strongly connected
parts, and for a part ``S`` with no way in (a source of that graph, so one
exists) the cut ``x_v <= sum of x_u over the units u that make something of
S from nothing of S`` is added for each used unit ``v`` needing an object of
``S`` (the first object of ``S`` a tree makes is made so). The cut is valid
for every tree and violated by the solution, so the loop ends; it ends when
the units chosen fire up to the goal. Each round's optimum bounds every
tree from below, so the last one, executable, is the cheapest tree.

References
----------
T. Imai and A. Fukunaga, "On a practical, integer-linear programming model
for delete-free tasks and its use as a heuristic for cost-optimal
planning", JAIR 54, 2015 (the delete-free task as an integer program).
P. Haslum, J. Slaney and S. Thiébaux, "Minimal landmarks for optimal
delete-free planning", ICAPS 2012 (landmarks added until the chosen actions
form a plan).
"""

from __future__ import annotations

import time
from collections.abc import Collection, Sequence

from foonql.algorithms._index import RetrievalIndex
from foonql.algorithms._lmcut import LandmarkCuts
from foonql.algorithms._optimal import SetSearch
from foonql.algorithms._trees import fire_units, prune_order

__all__ = ["integer_program_order"]

_ROUNDS = 500
"""Rounds of cycle cuts at most (a round adds at least one violated cut)."""


def integer_program_order(
    index: RetrievalIndex,
    goal: int,
    kitchen: Collection[int],
    weights: Sequence[float],
    units: Collection[int],
    landmarks: LandmarkCuts,
    incumbent: SetSearch,
    time_limit: float,
) -> SetSearch:
    """The cheapest tree of ``units`` (the goal's usable cone) that makes ``goal``, or ``incumbent``.

    Returns a proven tree when HiGHS solves every round within ``time_limit``
    seconds in all; otherwise ``incumbent`` with the best lower bound proven
    (LM-cut's, or a round's optimum).
    """
    import numpy as np
    import scipy.sparse as sp
    from scipy.optimize import Bounds, LinearConstraint, milp

    columns = list(units)
    column = {unit: position for position, unit in enumerate(columns)}
    rows: list[list[tuple[int, float]]] = []
    lower: list[float] = []
    rows.append([(column[unit], 1.0) for unit in index.producers[goal] if unit in column])
    lower.append(1.0)
    for unit in columns:
        for needed in index.inputs[unit]:
            if needed not in kitchen:
                rows.append([(column[unit], -1.0)]
                            + [(column[maker], 1.0) for maker in index.producers[needed] if maker in column])
                lower.append(0.0)
    for _, members in landmarks.cuts:
        rows.append([(column[unit], 1.0) for unit in members if unit in column])
        lower.append(1.0)
    cost = np.array([weights[unit] for unit in columns], dtype=float)
    bound = landmarks.bound
    deadline = time.perf_counter() + time_limit
    for _ in range(_ROUNDS):
        left = deadline - time.perf_counter()
        if left <= 0.0:
            break
        matrix = sp.csr_array(
            ([value for row in rows for _, value in row],
             ([number for number, row in enumerate(rows) for _ in row], [place for row in rows for place, _ in row])),
            shape=(len(rows), len(columns)))
        result = milp(cost, constraints=LinearConstraint(matrix, lower, np.inf), bounds=Bounds(0.0, 1.0),
                      integrality=np.ones(len(columns)), options={"time_limit": left, "mip_rel_gap": 0.0})
        if result.status != 0:  # the time limit, or infeasible (the cone holds no tree: never for a makeable goal)
            dual = getattr(result, "mip_dual_bound", None)
            if dual is not None and np.isfinite(dual):
                bound = max(bound, float(dual))
            break
        bound = max(bound, float(result.fun))
        chosen = [columns[place] for place in np.flatnonzero(result.x > 0.5)]
        order, reached = fire_units(index, chosen, kitchen, goal)
        if goal in reached:
            order = prune_order(index, goal, order, kitchen)
            found = sum(weights[unit] for unit in order)
            return SetSearch(order, found, True, incumbent.nodes, found)
        for row, least in _cycle_cuts(index, goal, reached, chosen, column):
            rows.append(row)
            lower.append(least)
    return SetSearch(incumbent.order, incumbent.cost, False, incumbent.nodes, max(bound, incumbent.bound))


def _cycle_cuts(index: RetrievalIndex, goal: int, reached: set[int], chosen: list[int],
                column: dict[int, int]) -> list[tuple[list[tuple[int, float]], float]]:
    """Cuts (row, lower bound) that every tree meets and ``chosen`` violates.

    ``chosen`` fires from the kitchen up to the objects ``reached``, not the goal.
    """
    import numpy as np
    import scipy.sparse as sp
    from scipy.sparse.csgraph import connected_components

    unreached = list(dict.fromkeys(
        [item for unit in chosen for item in index.inputs[unit] if item not in reached]
        + ([goal] if goal not in reached else [])))
    place = {item: number for number, item in enumerate(unreached)}
    edges = [(place[item], place[made]) for unit in chosen for item in index.inputs[unit] if item in place
             for made in index.products[unit] if made in place]
    graph = sp.csr_array((np.ones(len(edges)), ([a for a, _ in edges], [b for _, b in edges])),
                         shape=(len(unreached), len(unreached)))
    _, part_of = connected_components(graph, directed=True, connection="strong")
    fed = {part_of[b] for a, b in edges if part_of[a] != part_of[b]}
    cuts = []
    for part in sorted(set(part_of.tolist()) - fed):
        members = {item for item in unreached if part_of[place[item]] == part}
        entries = [(column[unit], 1.0) for unit in dict.fromkeys(
            maker for item in members for maker in index.producers[item] if maker in column)
            if members.isdisjoint(index.inputs[unit])]
        if goal in members:
            cuts.append((entries, 1.0))
        cuts.extend(([(column[unit], -1.0), *entries], 0.0)
                    for unit in chosen if not members.isdisjoint(index.inputs[unit]))
    return cuts

