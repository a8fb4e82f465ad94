"""Small hand-made FOONs for the analysis tests, and an oracle projection built from the model."""

from __future__ import annotations

from collections import defaultdict

from foonql import kb as knowledge
from foonql.formats import parse_foon
from foonql.model import FoonNetwork, ObjectNode
from foonql.rdf import merge_subgraphs

SALAD = """\
//
O1\tknife\t0
S1\tclean
O2\ttomato\t1
S2\twhole
M1\tslice\t0:01\t0:05
O2\ttomato\t1
S3\tsliced
O1\tknife\t0
S4\tdirty
//
O3\tbowl\t0
S5\tempty
O2\ttomato\t1
S3\tsliced
M2\tpour\t0:06\t0:07
O3\tbowl\t0
S6\tcontains\t{tomato}
//
O3\tbowl\t0
S6\tcontains\t{tomato}
O4\tsalt\t1
S7\tgranulated
M3\tsprinkle*\t0:08\t0:09
O3\tbowl\t0
S6\tcontains\t{tomato,salt}
//
"""


def kb_of(*texts: str, names: tuple[str, ...] = ()):
    """A fresh in-memory kb holding the FOON texts, named ``names`` (default a.txt, b.txt, ...)."""
    kb = knowledge.open_kb()
    names = names or tuple(f"{chr(97 + index)}.txt" for index in range(len(texts)))
    merge_subgraphs(kb, [parse_foon(text, source=name) for text, name in zip(texts, names)])
    return kb


def node_name(node: ObjectNode, level: int) -> str:
    """The name foonql gives ``node`` in a projection at ``level`` (the documented convention)."""
    if level == 1:
        return node.label
    if level == 3:
        return str(node)
    states = sorted({f"{state.label} [{state.related}]" if state.related else state.label for state in node.states})
    return f"{node.label} ({', '.join(states)})" if states else node.label


def oracle_edges(network: FoonNetwork, level: int) -> dict[tuple[str, str], int]:
    """The one-mode projection by its definition, over the model: edge -> how many units give it."""
    units: dict[tuple[str, str], set[int]] = defaultdict(set)
    for index, unit in enumerate(network):
        for source in unit.input_nodes:
            for target in unit.output_nodes:
                edge = (node_name(source, level), node_name(target, level))
                if edge[0] != edge[1]:
                    units[edge].add(index)
    return {edge: len(ids) for edge, ids in units.items()}
