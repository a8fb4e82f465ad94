"""Every FoonQL statement, declared once: its operation, compile rule, runner and result.

:data:`STATEMENTS` lists the declarations
(:class:`~foonql.query.statements._base.StatementKind`);
:func:`foonql.query.compile.compile` finds a statement's by its syntax class,
:func:`foonql.query.execute.execute` an operation's by its class. To add a
statement: its syntax node in :mod:`foonql.query.ast`, its rule in
:mod:`foonql.query.grammar` (with its production in ``docs/grammar.md``), and
one module here, listed below (``docs/foonql.md``, "Adding a statement").
"""

from foonql.query.statements._base import Operation, StatementKind
from foonql.query.statements.analysis import CENTRALITY, FREQUENCY, PROJECTION
from foonql.query.statements.check import ASSERT
from foonql.query.statements.costs import COSTS
from foonql.query.statements.expand import EXPAND
from foonql.query.statements.export import EXPORT, STATS
from foonql.query.statements.export_pddl import EXPORT_PDDL
from foonql.query.statements.generate import GENERATE
from foonql.query.statements.kitchen import KITCHEN, KITCHEN_FROM
from foonql.query.statements.load import LOAD
from foonql.query.statements.make import MAKE
from foonql.query.statements.show import SHOW_LABELS, SHOW_UNITS
from foonql.query.statements.sources import SHOW_SOURCES
from foonql.query.statements.simulate import SIMULATE
from foonql.query.statements.sparql import SPARQL

__all__ = ["Operation", "StatementKind", "STATEMENTS", "BY_SYNTAX", "BY_OPERATION"]

STATEMENTS: tuple[StatementKind, ...] = (
    LOAD, KITCHEN, KITCHEN_FROM, COSTS, MAKE, SIMULATE, SHOW_UNITS, SHOW_LABELS, CENTRALITY, FREQUENCY,
    PROJECTION, EXPORT, EXPORT_PDDL, STATS, SPARQL, GENERATE, ASSERT, EXPAND, SHOW_SOURCES,
)
"""The declaration of every statement."""

BY_SYNTAX: dict[type, StatementKind] = {syntax: kind for kind in STATEMENTS for syntax in kind.syntax}
"""A statement's declaration by its syntax class."""

BY_OPERATION: dict[type, StatementKind] = {kind.operation: kind for kind in STATEMENTS}
"""A statement's declaration by its operation class."""
