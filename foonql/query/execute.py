"""Run compiled FoonQL operations on the knowledge base, one result per statement.

:class:`Workspace` is what a session's statements share: the knowledge base,
the kitchens and cost tables defined so far, the previous result (what
``ASSERT`` checks), and the views built from the store. Those views are built
once per store change (``kb.generation``): the vocabulary of object nodes,
the motion types, the default kitchen, and for retrieval one in-memory index
per hierarchy level and one :class:`~foonql.algorithms.TaskTreeRetriever`
per kitchen and cost table, so a script of many ``MAKE`` statements reads the
store once (DESIGN.md, "Retrieval").

:func:`execute` runs one operation. Errors of the layers below (a broken
FOON file, a store that refuses, a file that cannot be written) leave as
:class:`~foonql.errors.ExecuteError` at the statement's span.
"""

from __future__ import annotations

import os
from collections import OrderedDict
from collections.abc import Callable
from pathlib import Path

from foonql import kb as knowledge
from foonql.algorithms import RetrievalIndex, TaskTreeRetriever, build_index, default_kitchen
from foonql.analysis import (
    centrality,
    frequency,
    plot_centrality,
    plot_frequency,
    projection,
    projection_summary,
    write_projection,
)
from foonql.errors import CompileError, ExecuteError, FoonqlError, NoTaskTreeError
from foonql.model import FunctionalUnit, ObjectNode, normalize_label
from foonql.motion import default_library, generate_motion, write_csv
from foonql.motion.plot import plot_generation
from foonql.query import ast, plan
from foonql.query.grammar import quote_string
from foonql.query.render import object_literal
from foonql.query import results as r
from foonql.query.resolve import Vocabulary, matches
from foonql.rdf import KnowledgeBase
from foonql.wording import counted

__all__ = ["Workspace", "execute"]

_RETRIEVERS = 16
_OPERATORS: dict[str, Callable[[float, float], bool]] = {
    "=": lambda a, b: a == b, "!=": lambda a, b: a != b, "<": lambda a, b: a < b,
    "<=": lambda a, b: a <= b, ">": lambda a, b: a > b, ">=": lambda a, b: a >= b,
}


class Workspace:
    """The state the statements of a session share.

    Parameters
    ----------
    kb : KnowledgeBase
    writable : bool
        Whether SPARQL updates are allowed.
    base_dir : path
        Relative paths of a script are taken from here (the script's folder).
    frames_dir : path, optional
        Where ``SIMULATE`` without ``FRAMES`` writes camera frames (``line-<n>/``), if anywhere.
    sim_progress : callable, optional
        Called after each simulated step as ``(number, total, StepResult)``
        (:data:`foonql.sim.simulate.ProgressCallback`).
    """

    def __init__(self, kb: KnowledgeBase, writable: bool = False, base_dir: str | os.PathLike = ".",
                 frames_dir: str | os.PathLike | None = None,
                 sim_progress: Callable[[int, int, object], None] | None = None):
        self.kb = kb
        self.writable = writable
        self.base_dir = Path(base_dir)
        self.frames_dir = None if frames_dir is None else Path(frames_dir)
        self.sim_progress = sim_progress
        self.kitchens: dict[str, plan.Kitchen] = {}
        self.cost_tables: dict[str, plan.CostTable] = {}
        self.last: r.StatementResult | None = None
        self._generation = -1
        self._views: dict[object, object] = {}
        self._retrievers: OrderedDict[tuple, TaskTreeRetriever] = OrderedDict()

    def _view(self, key: object, build: Callable[[], object]):
        """A view of the store, built on first use after each store change."""
        if self._generation != self.kb.generation:
            self._views.clear()
            self._retrievers.clear()
            self._generation = self.kb.generation
        if key not in self._views:
            self._views[key] = build()
        return self._views[key]

    def vocabulary(self) -> Vocabulary:
        """The knowledge base's object nodes, indexed for resolving goals."""
        return self._view("vocabulary", lambda: Vocabulary(self.kb.network()))

    def motion_types(self) -> frozenset[str]:
        """The motion types of the knowledge base's units."""
        return self._view("motions", lambda: frozenset(self.kb.network().motion_types()))

    def improbable_unit(self) -> FunctionalUnit | None:
        """A unit whose motion's success rate is not in (0, 1] (``COSTS BY SUCCESS RATE`` refuses it), if any."""
        return self._view("improbable", lambda: next(
            (unit for unit in self.kb.network()
             if unit.motion.success_rate is not None and not 0 < unit.motion.success_rate <= 1), None))

    def index(self, level: int) -> RetrievalIndex:
        """The retrieval index of the knowledge base at hierarchy ``level``."""
        return self._view(("index", level), lambda: build_index(self.kb.network().units, level))

    def default_kitchen(self) -> frozenset[ObjectNode]:
        """The knowledge base's input-only object nodes (at level 3)."""
        return self._view("kitchen", lambda: default_kitchen(self.index(3)))

    def retriever(self, level: int, kitchen: frozenset[ObjectNode],
                  costs: plan.CostTable = plan.DEFAULT_COSTS) -> TaskTreeRetriever:
        """The retriever for ``kitchen`` at ``level`` and unit ``costs``; the most recent ones are kept."""
        index = self.index(level)
        key = (level, kitchen, costs)
        retriever = self._retrievers.get(key)
        if retriever is None:
            retriever = self._retrievers[key] = TaskTreeRetriever(index, kitchen, cost=costs.spec())
            if len(self._retrievers) > _RETRIEVERS:
                self._retrievers.popitem(last=False)
        else:
            self._retrievers.move_to_end(key)
        return retriever


def _written(path: Path) -> str:
    path.parent.mkdir(parents=True, exist_ok=True)
    return str(path)


def _load(op: plan.LoadOp, ws: Workspace) -> r.LoadResult:
    report = knowledge.load(ws.kb, op.paths, show_progress=False)
    return r.LoadResult(op.statement, op.statement.paths, report, ws.kb.unit_count())


def _kitchen(op: plan.KitchenOp, ws: Workspace) -> r.KitchenResult:
    ws.kitchens[op.name] = op.kitchen
    return r.KitchenResult(op.statement, op.name, op.kitchen.nodes, op.kitchen.unknown)


def _costs(op: plan.CostsOp, ws: Workspace) -> r.CostsResult:
    ws.cost_tables[op.name] = op.costs
    return r.CostsResult(op.statement, op.costs)


def _make(op: plan.MakeOp, ws: Workspace) -> r.MakeResult:
    retriever = ws.retriever(op.level, op.kitchen.nodes, op.costs)
    found = dict(goal=op.goal, written=op.written, kitchen=op.kitchen.name, strategy=op.strategy,
                 level=op.level, costs=op.costs)
    try:
        tree = retriever.retrieve(op.goal, op.strategy)
    except NoTaskTreeError as error:
        return r.MakeResult(op.statement, **found, missing=error.missing, additions=error.additions,
                            reason=str(error))
    return r.MakeResult(op.statement, **found, task_tree=tree)


def _simulate(op: plan.SimulateOp, ws: Workspace) -> r.SimulateResult:
    from foonql.sim import simulate_task_sequence  # pybullet loads only for SIMULATE

    made = _make(op.make, ws)
    if not made.found:
        return r.SimulateResult(op.statement, made, None)
    run = simulate_task_sequence(made.units, goal=str(made.goal), seed=op.seed, frames_dir=op.frames,
                                 progress=ws.sim_progress)
    return r.SimulateResult(op.statement, made, run)


def _show_units(op: plan.ShowUnitsOp, ws: Workspace) -> r.ShowResult:
    units = [unit for unit in ws.kb.network() if op.test is None or op.test(unit)]
    return r.ShowResult(op.statement, "units", tuple(units[:op.limit]), len(units))


def _show_labels(op: plan.ShowLabelsOp, ws: Workspace) -> r.ShowResult:
    network = ws.kb.network()
    if op.kind == "motions":
        labels = network.motion_types()
    elif op.kind == "objects":
        labels = {key[0] for key in network.object_nodes(1)}
    else:
        labels = {state.label for unit in network for node in (*unit.input_nodes, *unit.output_nodes)
                  for state in node.states}
    chosen = sorted(label for label in labels if op.test is None or op.test(label))
    return r.ShowResult(op.statement, op.kind, tuple(chosen[:op.limit]), len(chosen))


def _centrality(op: plan.CentralityOp, ws: Workspace) -> r.CentralityResult:
    rows = tuple(centrality(ws.kb, op.measure, op.level, op.top, op.bottom))
    plot = None
    if op.plot is not None:
        plot = str(plot_centrality(rows, _written(op.plot),
                                   title=f"Object centrality ({op.measure}), level {op.level}"))
    return r.CentralityResult(op.statement, op.measure, op.level, rows, plot)


def _frequency(op: plan.FrequencyOp, ws: Workspace) -> r.FrequencyResult:
    every = frequency(ws.kb, op.kind, None)
    chosen = every[:op.top] + every[max(op.top, len(every) - op.bottom):] if op.bottom else every[:op.top]
    plot = None
    if op.plot is not None:
        plot = str(plot_frequency(chosen, _written(op.plot), title=f"Most frequent {op.kind}"))
    return r.FrequencyResult(op.statement, op.kind, tuple(chosen), plot)


def _projection(op: plan.ProjectionOp, ws: Workspace) -> r.ProjectionResult:
    graph = projection(ws.kb, op.level)
    files = () if op.path is None else tuple(str(path) for path in write_projection(graph, _written(op.path)))
    return r.ProjectionResult(op.statement, projection_summary(graph), files)


def _export(op: plan.ExportOp, ws: Workspace) -> r.ExportResult:
    knowledge.export(ws.kb, op.format, _written(op.path))
    return r.ExportResult(op.statement, op.format, str(op.path))


def _stats(op: plan.StatsOp, ws: Workspace) -> r.StatsResult:
    return r.StatsResult(op.statement, knowledge.stats(ws.kb))


def _plain(term: object) -> object:
    """An rdflib term as a JSON value: numbers and booleans as such, everything else as text."""
    if term is None:
        return None
    value = term.toPython() if hasattr(term, "toPython") else term
    return value if isinstance(value, (bool, int, float)) else str(term)


def _sparql(op: plan.SparqlOp, ws: Workspace) -> r.SparqlResult:
    if op.update:
        ws.kb.update(op.query)
        return r.SparqlResult(op.statement, update=True)
    answer = ws.kb.query(op.query)
    if answer.type == "ASK":
        return r.SparqlResult(op.statement, boolean=bool(answer.askAnswer))
    if answer.type == "SELECT":
        columns = tuple(str(name) for name in answer.vars)
        rows = tuple(tuple(_plain(term) for term in row) for row in answer)
    else:
        columns = ("subject", "predicate", "object")
        rows = tuple(tuple(_plain(term) for term in triple) for triple in answer)
    return r.SparqlResult(op.statement, columns, rows)


def _generate(op: plan.GenerateOp, ws: Workspace) -> r.GenerateResult:
    trajectory = generate_motion(op.motion, op.constraints, op.lam)
    path = None if op.path is None else str(write_csv(trajectory, _written(op.path)))
    plot = None
    if op.plot is not None:
        model = default_library().lookup(op.motion)
        plot = str(plot_generation(model, trajectory, _written(op.plot)))
    return r.GenerateResult(op.statement, trajectory, path, plot)


def _uses(subject: r.MakeResult | r.SimulateResult, check: ast.Check, item: ObjectNode | None) -> bool:
    units = () if subject.task_tree is None else subject.task_tree.units
    if isinstance(check, ast.AssertUsesMotion):
        wanted = normalize_label(check.motion)
        return any(unit.motion.motion_type == wanted for unit in units)
    return any(matches(item, node) for unit in units for node in (*unit.input_nodes, *unit.output_nodes))


def _expectation(check: ast.Check, item: ObjectNode | None) -> str:
    """What an ASSERT expects, as FoonQL would write it."""
    if isinstance(check, ast.AssertFound):
        return "FOUND" if check.found else "NOT FOUND"
    if isinstance(check, ast.AssertMeasure):
        return f"{check.measure.upper()} {check.operator} {check.value:g}"
    uses = "USES" if check.present else "NOT USES"
    if isinstance(check, ast.AssertUsesMotion):
        return f"{uses} MOTION {quote_string(check.motion)}"
    return f"{uses} OBJECT {object_literal(item)}"


def _tree_found(subject: r.MakeResult | r.SimulateResult) -> str:
    tree = subject.task_tree
    if tree is None:
        return "no task tree (missing: " + ", ".join(map(str, subject.missing)) + ")"
    return f"a task tree of {counted(len(tree), 'step')}"


def _assert(op: plan.AssertOp, ws: Workspace) -> r.AssertResult:
    check, subject = op.statement, op.subject
    if isinstance(check, ast.AssertFound):
        passed = subject.found == check.found
        found = _tree_found(subject)
    elif isinstance(check, ast.AssertMeasure):
        value: float | None = None
        if check.measure == "count":
            value = subject.count
            found = counted(value, "row")
        elif subject.task_tree is None:
            found = _tree_found(subject)
        elif check.measure == "steps":
            value = len(subject.task_tree)
            found = counted(value, "step")
        else:
            value = subject.task_tree.cost
            found = f"cost {value:g}"
        passed = value is not None and _OPERATORS[check.operator](value, check.value)
    else:
        used = _uses(subject, check, op.item)
        passed = subject.found and used == check.present
        what = f"motion {check.motion!r}" if isinstance(check, ast.AssertUsesMotion) else str(op.item)
        found = (_tree_found(subject) if not subject.found
                 else f"the task tree {'uses' if used else 'does not use'} {what}")
    return r.AssertResult(op.statement, passed, _expectation(check, op.item), found)


_RUN: dict[type, Callable] = {
    plan.LoadOp: _load,
    plan.KitchenOp: _kitchen,
    plan.CostsOp: _costs,
    plan.MakeOp: _make,
    plan.SimulateOp: _simulate,
    plan.ShowUnitsOp: _show_units,
    plan.ShowLabelsOp: _show_labels,
    plan.CentralityOp: _centrality,
    plan.FrequencyOp: _frequency,
    plan.ProjectionOp: _projection,
    plan.ExportOp: _export,
    plan.StatsOp: _stats,
    plan.SparqlOp: _sparql,
    plan.GenerateOp: _generate,
    plan.AssertOp: _assert,
}


def execute(op: plan.Operation, workspace: Workspace, text: str = "") -> r.StatementResult:
    """Run one compiled operation and return its result.

    The result becomes ``workspace.last`` (what the next ``ASSERT`` checks),
    unless it is itself an assertion.

    Raises
    ------
    ExecuteError
        When the layer below fails (a FOON file that cannot be read, a store
        that refuses, a file that cannot be written, ...), at the statement's
        span of ``text``.
    """
    try:
        result = _RUN[type(op)](op, workspace)
    except (CompileError, ExecuteError):
        raise
    except (FoonqlError, OSError) as error:
        first = str(error).splitlines()[0] if str(error) else type(error).__name__
        raise ExecuteError(f"{_verb(op.statement, text)} failed: {first}", op.statement.span, text) from error
    if not isinstance(op, plan.AssertOp):
        workspace.last = result
    return result


def _verb(statement: ast.Statement, text: str) -> str:
    """The statement's first keyword (``LOAD``, ``EXPORT``), to name what failed."""
    words = text[statement.span.start:statement.span.end].split(maxsplit=1)
    return words[0].upper() if words else type(statement).__name__.upper()
