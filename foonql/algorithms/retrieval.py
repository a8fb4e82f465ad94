"""Task-tree retrieval: from a goal object node and a kitchen to an executable task tree.

Strategies
----------
``paper``
    Algorithm 2 of Paulius et al. (IROS 2016) as published, made to
    terminate (:func:`foonql.algorithms._paper.paper_order`). Finds a tree
    whenever one exists; not minimal.
``knuth``
    The tree of minimum *derivation cost* (Knuth 1977): the cost of an object
    is 0 in the kitchen, else the minimum over the units producing it of the
    unit's cost plus the sum of its inputs' costs. An object needed twice is
    paid twice by this recursion; the tree returned pays each unit once, so
    its cost is at most the derivation cost. Polynomial, exact for its
    objective.
``optimal``
    The tree of minimum *set cost*: the sum of the costs of its distinct
    units, the true price of doing it. This problem is NP-hard (set cover
    reduces to it: one unit needs every element, one unit per set makes the
    elements of the set from the kitchen; it is optimal delete-free planning),
    so it is solved by branch and bound
    (:func:`foonql.algorithms._optimal.min_set_cost_order`) seeded with the
    ``knuth`` tree, over undominated producers, stopped early when it meets
    the landmark-cut lower bound (:mod:`foonql.algorithms._lmcut`). When the
    search finishes within its node limit the tree is proven minimal
    (``TaskTree.proven_optimal``); otherwise an integer program over the
    goal's cone (:mod:`foonql.algorithms._integer_program`, HiGHS) finds and
    proves it; only past its time limit is the best tree met (never costlier
    than the ``knuth`` and ``paper`` trees) returned, with the proven
    ``TaskTree.lower_bound``.

References
----------
D. Paulius, Y. Huang, R. Milton, W. D. Buchanan, J. Sam and Y. Sun,
"Functional object-oriented network for manipulation learning", IROS 2016.
D. E. Knuth, "A generalization of Dijkstra's algorithm", IPL 6(1), 1977.
T. Imai and A. Fukunaga, "On a practical, integer-linear programming model
for delete-free tasks and its use as a heuristic for cost-optimal planning",
JAIR 54, 2015.
T. Bylander, "The computational complexity of propositional STRIPS
planning", Artificial Intelligence 69, 1994 (optimal delete-free planning is
NP-hard).
M. Helmert and C. Domshlak, "Landmarks, critical paths and abstractions:
what's the difference anyway?", ICAPS 2009.
"""

from __future__ import annotations

from collections.abc import Iterable, Sequence
from functools import cached_property

from foonql.algorithms._index import (
    CostSpec,
    Reachability,
    RetrievalIndex,
    UniformWeights,
    build_index,
    default_kitchen,
    unit_cost_function,
)
from foonql.algorithms._integer_program import integer_program_order
from foonql.algorithms._knuth import DerivationCosts, derivation_costs
from foonql.algorithms._lmcut import LandmarkCuts, LandmarkTask
from foonql.algorithms._optimal import ProducerOptions, SetSearch, min_set_cost_order
from foonql.algorithms._paper import paper_order
from foonql.algorithms._trees import prune_order, supported_order
from foonql.algorithms._unreachable import Blockage, explain_unreachable
from foonql.errors import FoonValueError, NoTaskTreeError, RetrievalError
from foonql.model import FunctionalUnit, ObjectNode, TaskTree

__all__ = ["STRATEGIES", "TaskTreeRetriever", "retrieve_task_tree"]

STRATEGIES = ("paper", "optimal", "knuth")
_SHARED_TASK_UNITS = 50_000
_WHOLE_TASK_SHARE = 0.25
_GUIDE_SHARE = 0.1


class TaskTreeRetriever:
    """Retrieves task trees from one index and one kitchen, for many goals.

    What does not depend on the goal (the kitchen's object ids, what it can
    make, the derivation costs) is computed once, on first use.

    Parameters
    ----------
    index : RetrievalIndex
    kitchen : iterable of ObjectNode, optional
        Matched by key at the index's level; the network's default kitchen
        (:func:`default_kitchen`) when None.
    cost : CostSpec, optional
        Unit costs: 1 each by default, or a table by motion type, or a function.
    node_limit : int
        Search nodes the ``optimal`` branch and bound may visit per goal.
    quick_node_limit : int
        Nodes of its first, short search; only when that one does not settle
        the goal is the landmark-cut lower bound computed.
    additions_budget : int
        Trial kitchens the explanation of an unreachable goal may test.
    exact_time_limit : float
        Seconds the integer program (:mod:`foonql.algorithms._integer_program`)
        may take on a goal the branch and bound leaves unproven at its node
        limit; 0 returns the best tree of the branch and bound instead.

    Examples
    --------
    >>> from foonql.model import MotionNode, ObjectRef, State
    >>> egg, bowl = ObjectNode("egg", (State("whole"),)), ObjectNode("bowl", (State("empty"),))
    >>> in_bowl = ObjectNode("egg", (State("cracked"), State("in", related="bowl")))
    >>> crack = FunctionalUnit((ObjectRef(egg), ObjectRef(bowl)), MotionNode("crack"),
    ...                        (ObjectRef(in_bowl),))
    >>> retriever = TaskTreeRetriever(build_index([crack]))
    >>> [str(step) for step in retriever.retrieve(in_bowl).steps()]
    ['1. crack egg (whole), bowl (empty) -> egg (cracked, in [bowl])']
    >>> retriever.retrieve(egg).units
    ()
    """

    def __init__(
        self,
        index: RetrievalIndex,
        kitchen: Iterable[ObjectNode] | None = None,
        *,
        cost: CostSpec = None,
        node_limit: int = 20_000,
        quick_node_limit: int = 300,
        additions_budget: int = 2_000,
        exact_time_limit: float = 60.0,
    ):
        self.index = index
        self.kitchen = default_kitchen(index) if kitchen is None else frozenset(kitchen)
        self.kitchen_ids = index.object_ids(self.kitchen)
        self.node_limit = node_limit
        self.quick_node_limit = quick_node_limit
        self.additions_budget = additions_budget
        self.exact_time_limit = exact_time_limit
        self._cost = cost
        self._kitchen_keys = {node.key(index.level) for node in self.kitchen}
        self._blockages: dict[int, Blockage] = {}

    @cached_property
    def weights(self) -> Sequence[float]:
        """The cost of each unit of the index, by unit id."""
        if self._cost is None:
            return UniformWeights(1.0, len(self.index.units))
        unit_cost = unit_cost_function(self._cost)
        return [unit_cost(unit) for unit in self.index.units]

    @cached_property
    def derivations(self) -> DerivationCosts:
        """Knuth's derivation costs of every object the kitchen can make."""
        return derivation_costs(self.index, dict.fromkeys(self.kitchen_ids, 0.0), self.weights)

    @cached_property
    def needed(self) -> frozenset[int]:
        """Objects that some usable unit (all inputs makeable) needs."""
        makeable = self.derivations.cost
        return frozenset(
            item for unit_inputs in self.index.inputs
            if all(each in makeable for each in unit_inputs) for item in unit_inputs
        )

    @cached_property
    def landmark_task(self) -> LandmarkTask | None:
        """The usable units (all inputs makeable) as a delete-free task, ready for LM-cut on any goal.

        None on a network of more than 50,000 units: there each goal's LM-cut
        works on the goal's own cone when that is at most a quarter of the
        network (:meth:`_landmarks`).
        """
        return self._whole_task if len(self.index) <= _SHARED_TASK_UNITS else None

    @cached_property
    def _whole_task(self) -> LandmarkTask:
        makeable = self.derivations.cost
        usable = [unit for unit, unit_inputs in enumerate(self.index.inputs)
                  if all(each in makeable for each in unit_inputs)]
        return LandmarkTask(self.index, self.kitchen_ids, self.weights, usable)

    def _landmarks(self, goal: int) -> tuple[LandmarkCuts, list[int] | None]:
        """LM-cut for ``goal``, and the goal's usable cone when it was needed for it.

        On the shared task; above 50,000 units on the goal's cone of usable
        units, unless that cone holds more than a quarter of the network (as
        on networks generated with FOON-111's shape, where nearly everything
        feeds everything): then the shared task is made once and lowered from,
        far cheaper than a new task per goal.
        """
        if self.landmark_task is not None:
            return self.landmark_task.cuts(goal), None
        cone = self._usable_cone(goal)
        if len(cone) > _WHOLE_TASK_SHARE * len(self.index):
            return self._whole_task.cuts(goal), cone
        return LandmarkTask(self.index, self.kitchen_ids, self.weights, cone).cuts(goal), cone

    def _usable_cone(self, goal: int) -> list[int]:
        """The units of the goal's cone whose inputs the kitchen can all make: every unit a tree may hold."""
        makeable = self.derivations.cost
        _, cone_units = self.index.cone(goal, self.kitchen_ids)
        return [unit for unit in cone_units if all(each in makeable for each in self.index.inputs[unit])]

    @cached_property
    def reachability(self) -> Reachability:
        """What the kitchen can make, extendable by trial additions."""
        return Reachability(self.index, self.kitchen_ids)

    def retrieve(self, goal: ObjectNode, strategy: str = "optimal") -> TaskTree:
        """The task tree that makes ``goal`` from the kitchen, found by ``strategy``.

        Raises
        ------
        NoTaskTreeError
            When no task tree exists, with the base items ``missing`` and the
            smallest kitchen ``additions`` that would make the goal reachable.
        FoonValueError
            For an unknown strategy.
        """
        if strategy not in STRATEGIES:
            raise FoonValueError(f"unknown strategy {strategy!r}; expected one of {STRATEGIES}")
        if goal.key(self.index.level) in self._kitchen_keys:
            return self._tree(goal, [], strategy, True, 0.0 if strategy == "optimal" else None)
        goal_id = self.index.object_id(goal)
        if goal_id is None:
            raise NoTaskTreeError(f"no unit makes {goal}", (goal,), (goal,))
        if goal_id not in self.reachability.available:
            raise self._no_tree(goal, goal_id)
        if strategy == "paper":
            return self._tree(goal, self._paper(goal_id), strategy)
        order = supported_order(self.index, goal_id, self.derivations.best, self.kitchen_ids)
        if strategy == "knuth":
            return self._tree(goal, order, strategy)
        found = self._optimal(goal_id, order)
        return self._tree(goal, found.order, strategy, found.proven, found.bound)

    def _optimal(self, goal: int, knuth_order: list[int]) -> SetSearch:
        """Branch and bound from the ``knuth`` tree: a short search, then one with LM-cut's landmarks.

        Most goals are settled by the short search. For the others LM-cut's
        cuts give a lower bound, a landmark-guided tree to start from
        (:meth:`_landmark_guided`), and a bound at every node of the second
        search, which often proves the tree optimal at once.
        """
        incumbent = SetSearch(knuth_order, self._set_cost(knuth_order), False)
        quick = min(self.quick_node_limit, self.node_limit)
        found = self._branch_and_bound(goal, incumbent, quick)
        if found.proven:
            return found
        landmarks, cone = self._landmarks(goal)
        guided = self._landmark_guided(goal, landmarks)
        if self._set_cost(guided) < found.cost - 1e-9:
            found = SetSearch(guided, self._set_cost(guided), False, found.nodes, found.bound)
        found = self._branch_and_bound(goal, found, self.node_limit - found.nodes, landmarks)
        if found.proven:
            return found
        if self.exact_time_limit > 0.0:
            cone = self._usable_cone(goal) if cone is None else cone
            found = integer_program_order(self.index, goal, self.kitchen_ids, self.weights,
                                          cone, landmarks, found, self.exact_time_limit)
            if found.proven:
                return found
        paper = self._paper(goal)
        if self._set_cost(paper) < found.cost:
            return SetSearch(paper, self._set_cost(paper), False, found.nodes, found.bound)
        return found

    def _landmark_guided(self, goal: int, landmarks: LandmarkCuts) -> list[int]:
        """Knuth's tree with each unit costing what LM-cut left of it (plus a tenth of its cost).

        Units in many cuts come cheap, so the tree shares them: a far better
        first tree than Knuth's own on networks where objects are needed many
        times (in FOON-111, 19 units instead of 46 for a plate of noodles).
        """
        costs = {unit: left + _GUIDE_SHARE * self.weights[unit] for unit, left in landmarks.left.items()}
        guide = derivation_costs(self.index, dict.fromkeys(self.kitchen_ids, 0.0), costs, units=costs)
        order = supported_order(self.index, goal, guide.best, self.kitchen_ids)
        return prune_order(self.index, goal, order, self.kitchen_ids)

    def _branch_and_bound(self, goal: int, incumbent: SetSearch, node_limit: int,
                          landmarks: LandmarkCuts | None = None) -> SetSearch:
        options = ProducerOptions(self.index, goal, self.kitchen_ids, self.weights,
                                  self.derivations.cost, self.needed)
        return min_set_cost_order(self.index, goal, self.kitchen_ids, self.weights,
                                  options, incumbent, node_limit, landmarks)

    def _paper(self, goal: int) -> list[int]:
        """Algorithm 2's tree without the units the goal turned out not to need."""
        order = paper_order(self.index, goal, self.kitchen_ids)
        if order is None:
            raise RetrievalError("Algorithm 2 missed a reachable goal")
        return prune_order(self.index, goal, order, self.kitchen_ids)

    def _set_cost(self, order: Iterable[int]) -> float:
        return sum(self.weights[unit] for unit in set(order))

    def _tree(self, goal: ObjectNode, order: list[int], strategy: str,
              proven: bool = False, lower_bound: float | None = None) -> TaskTree:
        units = tuple(self.index.units[unit] for unit in order)
        return TaskTree(units, goal, self.kitchen, strategy, self._set_cost(order),
                        self.index.level, proven, lower_bound)

    def _no_tree(self, goal: ObjectNode, goal_id: int) -> NoTaskTreeError:
        """The error for an unreachable goal; its explanation is computed once per goal."""
        blockage = self._blockages.get(goal_id)
        if blockage is None:
            blockage = self._blockages[goal_id] = explain_unreachable(
                self.index, goal_id, self.reachability, self.additions_budget)
        nodes = self.index.nodes
        missing = tuple(nodes[item] for item in blockage.missing)
        additions = tuple(nodes[item] for item in blockage.additions)
        quality = "minimum" if blockage.exact else "inclusion-minimal, search budget reached"
        cycle = " (blocked by a cycle: made only from one another)" if blockage.cycle else ""
        message = (
            f"no task tree makes {goal} from the kitchen; missing: "
            f"{', '.join(map(str, missing))}{cycle}; "
            f"adding {', '.join(map(str, additions))} would make it ({quality})"
        )
        return NoTaskTreeError(message, missing, additions)


def retrieve_task_tree(
    network: RetrievalIndex | Iterable[FunctionalUnit],
    goal: ObjectNode,
    kitchen: Iterable[ObjectNode] | None = None,
    *,
    strategy: str = "optimal",
    level: int | None = None,
    cost: CostSpec = None,
    node_limit: int = 20_000,
) -> TaskTree:
    """Retrieve one task tree; see :class:`TaskTreeRetriever` to serve many goals.

    ``network`` is an index (``level``, if given, must be its level), or
    functional units, indexed here at ``level`` (3 by default).
    """
    if isinstance(network, RetrievalIndex):
        index = network
    else:
        index = build_index(network, 3 if level is None else level)
    if level is not None and index.level != level:
        raise FoonValueError(f"the index is at level {index.level}, not {level}")
    retriever = TaskTreeRetriever(index, kitchen, cost=cost, node_limit=node_limit)
    return retriever.retrieve(goal, strategy)
