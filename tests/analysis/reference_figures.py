"""Comparing foonql's centrality under the reference's conventions with the reference's own figures.

The reference's figures are (object key, score) pairs, most central first, as
``tests/formats/reference_api.run_reference_centrality`` computes them: the
reference's ``_calculateCentrality`` with its eigenvector read as a column.
An object key is [label, sorted [state, related object] pairs (from level 2),
sorted ingredients (at level 3)].
"""

from __future__ import annotations

import math

from foonql.analysis import centrality
from foonql.model import FoonNetwork, ObjectNode

__all__ = ["object_key", "names_to_keys", "assert_top_matches"]


def object_key(node: ObjectNode, level: int) -> list:
    states = sorted([state.label, state.related] for state in node.states) if level > 1 else []
    return [node.label, states, sorted(node.ingredients) if level == 3 else []]


def names_to_keys(network: FoonNetwork, level: int) -> dict[str, list]:
    """Each projection name at ``level`` with the key of the objects it stands for."""
    names: dict[str, list] = {}
    for node in network.object_nodes(3).values():
        if level == 1:
            name = node.label
        elif level == 3:
            name = str(node)
        else:
            states = sorted({f"{s.label} [{s.related}]" if s.related else s.label for s in node.states})
            name = f"{node.label} ({', '.join(states)})" if states else node.label
        names.setdefault(name, object_key(node, level))
    return names


def assert_top_matches(kb, level: int, measure: str, theirs: list, top: int = 10, tolerance: float = 0.0) -> None:
    """foonql's ``top`` under the reference's conventions are the reference's, ranks equal up to ties.

    ``theirs`` holds more than ``top`` pairs, so that a tie across the last
    rank can be told. Scores agree within ``tolerance`` (relative).
    """
    keys = names_to_keys(kb.network(), level)
    ours = [(keys[row.name], row.score) for row in centrality(kb, measure, level, top, 0, conventions="reference")]
    assert len(ours) == top
    for rank, ((key, score), (their_key, their_score)) in enumerate(zip(ours, theirs), 1):
        assert math.isclose(score, their_score, rel_tol=tolerance, abs_tol=1e-9), (level, measure, rank, key)
        tied = [k for k, s in theirs if math.isclose(s, their_score, rel_tol=max(tolerance, 1e-9))]
        assert key == their_key or key in tied, (level, measure, rank, key, their_key)
