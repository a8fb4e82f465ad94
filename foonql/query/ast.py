"""The syntax tree of FoonQL: frozen, slotted dataclasses, one per construct.

The parser (:mod:`foonql.query.grammar`) builds these nodes; the compiler maps
them onto the knowledge base. Nodes hold exactly what the text says, with
strings decoded and keywords as lower-case words: nothing is normalised or
looked up here, and nothing refers to :mod:`foonql.model`.

Every node carries the :class:`~foonql.errors.Span` of the text it came from,
so that later stages can point at it. Spans take no part in equality: two
nodes are equal when they say the same thing, wherever they were written.
The grammar is in ``docs/grammar.md``; the words it uses (strategies,
measures, formats, fields) are listed in :mod:`foonql.query.tokens`.

>>> from foonql.errors import Span
>>> here = Span(0, 0, 1, 1)
>>> ObjectLiteral("tomato", (StateLiteral("chopped", span=here),), span=here)
ObjectLiteral(label='tomato', states=(StateLiteral(label='chopped', ingredients=(), related=None),))
"""

from __future__ import annotations

from dataclasses import dataclass, field
from typing import TypeAlias

from foonql.errors import Span

__all__ = [
    "DEFAULT_KITCHEN",
    "Node",
    "StateLiteral",
    "ObjectLiteral",
    "Phrase",
    "Goal",
    "KitchenRef",
    "KitchenLiteral",
    "KitchenCombination",
    "KitchenExpr",
    "CostEntry",
    "CostLiteral",
    "CostFile",
    "CostsBySuccessRate",
    "CostRef",
    "Costs",
    "FieldTest",
    "HasTest",
    "Not",
    "And",
    "Or",
    "Condition",
    "Load",
    "DefineKitchen",
    "ReadKitchen",
    "DefineCosts",
    "Substitutes",
    "Make",
    "Simulate",
    "ShowUnits",
    "ShowLabels",
    "ShowSources",
    "Expand",
    "Analysis",
    "Centrality",
    "Frequency",
    "Projection",
    "Export",
    "ExportPddl",
    "Stats",
    "Sparql",
    "DegreeValue",
    "MotionConstraint",
    "GenerateMotion",
    "AssertFound",
    "AssertMeasure",
    "AssertUsesMotion",
    "AssertUsesObject",
    "Check",
    "Statement",
    "Script",
]

DEFAULT_KITCHEN = "kitchen"
"""The name of the knowledge base's default kitchen (its input-only object nodes)."""

@dataclass(frozen=True, slots=True)
class Node:
    """Base of every syntax node: where in the text it was written."""

    span: Span = field(kw_only=True, compare=False, repr=False)


# --- FOON object notation -----------------------------------------------------


@dataclass(frozen=True, slots=True)
class StateLiteral(Node):
    """One state as written: ``chopped``, ``contains {salt, "black pepper"}``, ``in [bowl]``."""

    label: str
    ingredients: tuple[str, ...] = ()
    related: str | None = None


@dataclass(frozen=True, slots=True)
class ObjectLiteral(Node):
    """An object node as written: ``"tomato" (chopped, in [bowl])``; no states when none given."""

    label: str
    states: tuple[StateLiteral, ...] = ()


@dataclass(frozen=True, slots=True)
class Phrase(Node):
    """A goal written as words (``"chopped tomato"``), to resolve against the vocabulary."""

    text: str


Goal: TypeAlias = ObjectLiteral | Phrase


# --- kitchens -----------------------------------------------------------------


@dataclass(frozen=True, slots=True)
class KitchenRef(Node):
    """A kitchen by name, lower-cased; :data:`DEFAULT_KITCHEN` is the knowledge base's own."""

    name: str


@dataclass(frozen=True, slots=True)
class KitchenLiteral(Node):
    """A kitchen written out: ``{ "tomato" (whole), "knife" }``."""

    items: tuple[ObjectLiteral, ...] = ()


@dataclass(frozen=True, slots=True)
class KitchenCombination(Node):
    """``left + right`` (``operator="+"``, union) or ``left - right`` (``"-"``, difference)."""

    operator: str
    left: KitchenExpr
    right: KitchenExpr


KitchenExpr: TypeAlias = KitchenRef | KitchenLiteral | KitchenCombination


# --- cost tables -------------------------------------------------------------


@dataclass(frozen=True, slots=True)
class CostEntry(Node):
    """``"pour" = 2`` inside a cost table: a motion type as written and its cost (not checked here)."""

    motion: str
    cost: int | float


@dataclass(frozen=True, slots=True)
class CostLiteral(Node):
    """A cost table written out: ``{ "pour" = 2, chop = 0.5 }``."""

    entries: tuple[CostEntry, ...] = ()


@dataclass(frozen=True, slots=True)
class CostFile(Node):
    """``FROM "costs.json"``: a cost table read from a JSON object of motion type -> cost."""

    path: str


@dataclass(frozen=True, slots=True)
class CostsBySuccessRate(Node):
    """``BY SUCCESS RATE``: each unit costs the inverse of its motion's success rate."""


@dataclass(frozen=True, slots=True)
class CostRef(Node):
    """A cost table by name, lower-cased, as ``COSTS name = ... ;`` defined it."""

    name: str


Costs: TypeAlias = CostLiteral | CostFile | CostsBySuccessRate | CostRef


# --- conditions of SHOW -------------------------------------------------------


@dataclass(frozen=True, slots=True)
class FieldTest(Node):
    """``field = "value"`` or ``field LIKE "pattern"``; ``operator``: :data:`~foonql.query.tokens.MATCH_OPERATORS`."""

    field: str
    operator: str
    value: str


@dataclass(frozen=True, slots=True)
class HasTest(Node):
    """``input HAS object`` or ``output HAS object``; ``side`` is one of :data:`~foonql.query.tokens.SIDES`."""

    side: str
    item: ObjectLiteral


@dataclass(frozen=True, slots=True)
class Not(Node):
    """``NOT operand``."""

    operand: Condition


@dataclass(frozen=True, slots=True)
class And(Node):
    """``a AND b AND ...``: two or more operands."""

    operands: tuple[Condition, ...]


@dataclass(frozen=True, slots=True)
class Or(Node):
    """``a OR b OR ...``: two or more operands."""

    operands: tuple[Condition, ...]


Condition: TypeAlias = FieldTest | HasTest | Not | And | Or


# --- statements ---------------------------------------------------------------


@dataclass(frozen=True, slots=True)
class Load(Node):
    """``LOAD "path", ... ;``: files or folders to merge into the knowledge base.

    ``LOAD DATASET "foon-111" ;`` names packaged datasets instead (``dataset`` is True).
    """

    paths: tuple[str, ...]
    dataset: bool = False


@dataclass(frozen=True, slots=True)
class DefineKitchen(Node):
    """``KITCHEN name = kitchen-expression ;``."""

    name: str
    value: KitchenExpr


@dataclass(frozen=True, slots=True)
class ReadKitchen(Node):
    """``KITCHEN name FROM "file" ;``: object nodes read from a file."""

    name: str
    path: str


@dataclass(frozen=True, slots=True)
class DefineCosts(Node):
    """``COSTS name = table ;`` or ``COSTS name FROM "file" ;``: a named cost table."""

    name: str
    value: Costs


@dataclass(frozen=True, slots=True)
class Substitutes(Node):
    """``ALLOW SUBSTITUTES [ABOVE n]``: a similar kitchen item may stand for a missing one (None: the default)."""

    threshold: float | None = None


@dataclass(frozen=True, slots=True)
class Make(Node):
    """``MAKE goal GIVEN kitchen [USING strategy] [WITH network] [ALLOW SUBSTITUTES [ABOVE n]] [COSTS table]
    [AT LEVEL n] ;``; None where not written.

    ``network`` is what the retrieval may use besides the annotated units, one
    of :data:`~foonql.query.tokens.MAKE_NETWORKS` (``expansion``: the derived
    units; ``generalisation``: the network compressed by object categories, FOON-GEN).
    """

    goal: Goal
    kitchen: KitchenExpr
    strategy: str | None = None
    level: int | None = None
    costs: Costs | None = None
    network: str | None = None
    substitutes: Substitutes | None = None


@dataclass(frozen=True, slots=True)
class Simulate(Node):
    """``SIMULATE MAKE ... [SEED n] [FRAMES "dir"] ;``: retrieve, then run in simulation."""

    make: Make
    seed: int | None = None
    frames: str | None = None


@dataclass(frozen=True, slots=True)
class ShowUnits(Node):
    """``SHOW UNITS [WHERE condition] [LIMIT n] ;``."""

    where: Condition | None = None
    limit: int | None = None


@dataclass(frozen=True, slots=True)
class ShowLabels(Node):
    """``SHOW OBJECTS|MOTIONS|STATES [WHERE condition] [LIMIT n] ;``; ``kind``: a label kind."""

    kind: str
    where: Condition | None = None
    limit: int | None = None


@dataclass(frozen=True, slots=True)
class ShowSources(Node):
    """``SHOW SOURCES OF MAKE ... ;``: where each step of the tree was annotated (or derived from)."""

    make: Make


@dataclass(frozen=True, slots=True)
class Expand(Node):
    """``EXPAND [ABOVE n] ;``: add the units made by substituting similar objects (None: the default)."""

    threshold: float | None = None


@dataclass(frozen=True, slots=True, kw_only=True)
class Analysis(Node):
    """The options of the analysis statements: ``[AT LEVEL n] [TOP n] [BOTTOM n] [PLOT "file"]``."""

    level: int | None = None
    top: int | None = None
    bottom: int | None = None
    plot: str | None = None


@dataclass(frozen=True, slots=True)
class Centrality(Analysis):
    """``CENTRALITY measure OF objects ...options ;``; ``measure``: :data:`~foonql.query.tokens.CENTRALITY_MEASURES`."""

    measure: str


@dataclass(frozen=True, slots=True)
class Frequency(Analysis):
    """``FREQUENCY OF motions|objects|states ...options ;``; ``kind`` from :data:`~foonql.query.tokens.LABEL_KINDS`."""

    kind: str


@dataclass(frozen=True, slots=True)
class Projection(Node):
    """``PROJECTION [AT LEVEL n] [TO "file"] ;``: the one-mode projection of objects."""

    level: int | None = None
    path: str | None = None


@dataclass(frozen=True, slots=True)
class Export(Node):
    """``EXPORT format TO "file" ;``; ``format`` from :data:`~foonql.query.tokens.EXPORT_WORDS`."""

    format: str
    path: str


@dataclass(frozen=True, slots=True)
class ExportPddl(Node):
    """``EXPORT PDDL FOR MAKE goal GIVEN kitchen [AT LEVEL n] TO "name.pddl" ;``: a planning task.

    ``make`` holds the goal, the kitchen and the level (no strategy or costs).
    """

    make: Make
    path: str


@dataclass(frozen=True, slots=True)
class Stats(Node):
    """``STATS ;``: counts of the knowledge base."""


@dataclass(frozen=True, slots=True)
class Sparql(Node):
    """``SPARQL \"\"\"...\"\"\" ;``: a query passed through to the store as written."""

    query: str


@dataclass(frozen=True, slots=True)
class DegreeValue(Node):
    """``x = 0.5`` inside a motion constraint; ``degree`` lower-cased, not checked here."""

    degree: str
    value: float


@dataclass(frozen=True, slots=True)
class MotionConstraint(Node):
    """``AT t (x = 1, y = 0.5)``: values some degrees must take at time step ``t``."""

    time: int
    values: tuple[DegreeValue, ...]


@dataclass(frozen=True, slots=True)
class GenerateMotion(Node):
    """``GENERATE MOTION "type" AT t (...), ... [LAMBDA l] [TO "file"] [PLOT "file"] ;``.

    ``regularization`` is the paper's lambda, None where not written.
    """

    motion: str
    constraints: tuple[MotionConstraint, ...]
    regularization: float | None = None
    path: str | None = None
    plot: str | None = None


# --- checks on the previous result --------------------------------------------


@dataclass(frozen=True, slots=True)
class AssertFound(Node):
    """``ASSERT FOUND ;`` (``found=True``) or ``ASSERT NOT FOUND ;``."""

    found: bool


@dataclass(frozen=True, slots=True)
class AssertMeasure(Node):
    """``ASSERT STEPS|COUNT|COST op number ;``; from :data:`~foonql.query.tokens.MEASURES` and :data:`~foonql.query.tokens.COMPARISONS`."""

    measure: str
    operator: str
    value: int | float


@dataclass(frozen=True, slots=True)
class AssertUsesMotion(Node):
    """``ASSERT USES MOTION "m" ;`` (``present=True``), ``NOT USES`` or ``AVOIDS`` (False)."""

    motion: str
    present: bool


@dataclass(frozen=True, slots=True)
class AssertUsesObject(Node):
    """``ASSERT USES OBJECT object ;`` (``present=True``), ``NOT USES`` or ``AVOIDS`` (False)."""

    item: ObjectLiteral
    present: bool


Check: TypeAlias = AssertFound | AssertMeasure | AssertUsesMotion | AssertUsesObject

Statement: TypeAlias = (
    Load | DefineKitchen | ReadKitchen | DefineCosts | Make | Simulate | ShowUnits | ShowLabels | ShowSources
    | Expand | Centrality | Frequency | Projection | Export | ExportPddl | Stats | Sparql | GenerateMotion | Check
)


@dataclass(frozen=True, slots=True)
class Script(Node):
    """A whole FoonQL text: its statements in order, and the text itself for error snippets."""

    statements: tuple[Statement, ...]
    text: str = field(default="", compare=False, repr=False)
