"""A drawing of functional units in the style of the FOON papers, as PNG or SVG.

Object nodes are circles labelled ``name (states)``; motion nodes are squares
labelled with their motion; arrows go from each input object to the unit's
motion and from the motion to each output object. The same object node
(level 3) is drawn once, so the units of a recipe join into one graph.

The layout is layered, top to bottom, in the order the units can run: a
node sits one layer below the lowest of its predecessors (longest path),
an object that nothing makes sits just above its first use, and nodes are
ordered within a layer by the mean position of their predecessors (one
barycentre pass). An object that is both an input and an output of a unit
(unchanged by it) is laid out as an input; its return arrow is drawn curved.
Drawn with matplotlib and networkx, so no system package (Graphviz) is needed.
"""

from __future__ import annotations

import os
import re
import textwrap
from collections import defaultdict
from collections.abc import Collection, Iterable
from pathlib import Path

import networkx as nx

from foonql.analysis.plots import check_figure_path, new_figure, save_figure
from foonql.choices import MAX_DRAWN_UNITS
from foonql.errors import FoonValueError
from foonql.model import FunctionalUnit, normalize_label

__all__ = ["MAX_UNITS", "unit_graph", "select_units", "layered_layout", "draw_units"]

MAX_UNITS = MAX_DRAWN_UNITS
_OBJECT_COLOUR = "#b7e4a7"
_MOTION_COLOUR = "#f4a6a6"
_GOAL_EDGE = "#1b5e20"
_OBJECT_SIZE = 2900
_MOTION_SIZE = 1300
_Y_GAP = 1.25
_COMMA = re.compile(r",(?=\S)")


def unit_graph(units: Iterable[FunctionalUnit]) -> nx.DiGraph:
    """The bipartite FOON graph of ``units``: object nodes by level-3 key, one motion node per unit.

    Object nodes are ``("object", key)`` with ``label`` (``name (states)``)
    and ``goal``; motion nodes are ``("motion", index)`` with ``label``
    (the motion type, ``*`` for a composite unit). Edges carry ``back=True``
    from a motion to an output object that is also one of its inputs.

    >>> from foonql.model import MotionNode, ObjectNode, ObjectRef, State
    >>> whole = ObjectNode("tomato", (State("whole"),))
    >>> chopped = ObjectNode("tomato", (State("chopped"),))
    >>> G = unit_graph([FunctionalUnit((ObjectRef(whole),), MotionNode("chop"), (ObjectRef(chopped),))])
    >>> sorted(data["label"] for _, data in G.nodes(data=True))
    ['chop', 'tomato (chopped)', 'tomato (whole)']
    """
    graph = nx.DiGraph()
    for index, unit in enumerate(units):
        motion = ("motion", index)
        label = unit.motion.motion_type + ("*" if unit.motion.composite else "")
        graph.add_node(motion, kind="motion", label=label)
        inputs = set()
        for ref in unit.inputs:
            node = ("object", ref.node.key(3))
            inputs.add(node)
            _add_object(graph, node, str(ref.node), ref.goal)
            graph.add_edge(node, motion, back=False)
        for ref in unit.outputs:
            node = ("object", ref.node.key(3))
            _add_object(graph, node, str(ref.node), ref.goal)
            graph.add_edge(motion, node, back=node in inputs)
    return graph


def _add_object(graph: nx.DiGraph, node: tuple, label: str, goal: bool) -> None:
    if node in graph:
        graph.nodes[node]["goal"] = graph.nodes[node]["goal"] or goal
    else:
        graph.add_node(node, kind="object", label=label, goal=goal)


def select_units(units: Iterable[FunctionalUnit], *, motion: str | None = None, object: str | None = None,
                 positions: Collection[int] | None = None) -> list[FunctionalUnit]:
    """The units, in their order, that meet every condition given.

    ``positions`` are 1-based positions in ``units``; ``motion`` is a
    motion type; ``object`` matches an object label
    among the unit's inputs or outputs.
    """
    motion = None if motion is None else normalize_label(motion)
    object = None if object is None else normalize_label(object)
    chosen = []
    for position, unit in enumerate(units, 1):
        if positions is not None and position not in positions:
            continue
        if motion is not None and unit.motion.motion_type != motion:
            continue
        if object is not None and all(node.label != object for node in (*unit.input_nodes, *unit.output_nodes)):
            continue
        chosen.append(unit)
    return chosen


def layered_layout(G: nx.DiGraph, x_gap: float = 2.1, y_gap: float = _Y_GAP) -> dict:
    """Positions ``{node: (x, y)}`` for a layered top-to-bottom drawing of ``G`` (see the module notes)."""
    forward = nx.DiGraph((u, v) for u, v, back in G.edges(data="back", default=False) if not back)
    forward.add_nodes_from(G)
    condensed = nx.condensation(forward)
    members = condensed.graph["mapping"]
    layer_of_component = {}
    for depth, generation in enumerate(nx.topological_generations(condensed)):
        for component in generation:
            layer_of_component[component] = depth
    layer = {node: layer_of_component[members[node]] for node in G}
    for node in G:
        if forward.in_degree(node) == 0 and forward.out_degree(node):
            layer[node] = min(layer[successor] for successor in forward.successors(node)) - 1
    layers: dict[int, list] = defaultdict(list)
    for node in G:
        layers[layer[node]].append(node)
    position: dict = {}
    for depth in sorted(layers):
        keys = {}
        for index, node in enumerate(layers[depth]):
            xs = [position[p][0] for p in forward.predecessors(node) if p in position]
            keys[node] = (sum(xs) / len(xs) if xs else index * x_gap, G.nodes[node]["label"])
        nodes = sorted(layers[depth], key=keys.__getitem__)
        offset = (len(nodes) - 1) / 2
        for index, node in enumerate(nodes):
            position[node] = ((index - offset) * x_gap, -depth * y_gap)
    return position


def _edge_style(back: bool, long: bool) -> tuple[str, str]:
    """How an edge is drawn: curved back to its unit, curved and lighter across layers, else straight."""
    if back:
        return "arc3,rad=0.35", "0.3"
    return ("arc3,rad=0.12", "0.6") if long else ("arc3", "0.3")


def draw_units(units: Iterable[FunctionalUnit], path: str | os.PathLike, *, title: str | None = None,
               max_units: int = MAX_UNITS) -> Path:
    """Draw ``units`` to ``path`` (.png or .svg): object circles, motion squares, arrows.

    Raises
    ------
    FoonValueError
        When there is no unit, more than ``max_units`` (narrow the selection),
        or the suffix is neither .png nor .svg.
    """
    path = check_figure_path(path)
    units = list(units)
    if not units:
        raise FoonValueError("nothing to draw: no functional unit selected")
    if len(units) > max_units:
        raise FoonValueError(f"{len(units)} units are too many to draw legibly (at most {max_units}); "
                             "narrow the selection")
    G = unit_graph(units)
    position = layered_layout(G)
    xs = [x for x, _ in position.values()]
    ys = [y for _, y in position.values()]
    width = max(6.0, (max(xs) - min(xs)) / 1.05 + 2.4)
    height = max(3.5, (max(ys) - min(ys)) / 1.1 + 1.8)
    figure = new_figure(width, height)
    axis = figure.add_axes((0, 0, 1, 0.94 if title else 1))
    axis.set_axis_off()
    objects = [node for node, kind in G.nodes(data="kind") if kind == "object"]
    motions = [node for node, kind in G.nodes(data="kind") if kind == "motion"]
    edge_colours = [_GOAL_EDGE if G.nodes[node]["goal"] else "0.35" for node in objects]
    nx.draw_networkx_nodes(G, position, nodelist=objects, node_shape="o", node_size=_OBJECT_SIZE, ax=axis,
                           node_color=_OBJECT_COLOUR, edgecolors=edge_colours,
                           linewidths=[2.5 if G.nodes[node]["goal"] else 1.0 for node in objects])
    nx.draw_networkx_nodes(G, position, nodelist=motions, node_shape="s", node_size=_MOTION_SIZE, ax=axis,
                           node_color=_MOTION_COLOUR, edgecolors="0.35")
    sizes = [_OBJECT_SIZE if kind == "object" else _MOTION_SIZE for _, kind in G.nodes(data="kind")]
    styles: dict[tuple[str, str], list] = defaultdict(list)
    for u, v, back in G.edges(data="back"):
        span = abs(position[u][1] - position[v][1])
        styles[_edge_style(back, span > 2.5 * _Y_GAP)].append((u, v))
    for (connection, colour), edges in styles.items():
        nx.draw_networkx_edges(G, position, edgelist=edges, ax=axis, nodelist=list(G), node_size=sizes,
                               arrows=True, arrowstyle="-|>", arrowsize=12, edge_color=colour, width=1.0,
                               connectionstyle=connection)
    labels = {node: textwrap.fill(_COMMA.sub(", ", G.nodes[node]["label"]), 18, break_long_words=False)
              for node in G}
    nx.draw_networkx_labels(G, position, labels=labels, font_size=6.5, ax=axis)
    axis.set_xlim(min(xs) - 1.2, max(xs) + 1.2)
    axis.set_ylim(min(ys) - 0.8, max(ys) + 0.8)
    if title:
        figure.suptitle(title, fontsize="medium")
    return save_figure(figure, path, dpi=100)
