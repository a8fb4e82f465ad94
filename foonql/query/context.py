"""What the compiler and the executor are given: a :class:`QueryContext` and a :class:`Runtime`.

Compiling is pure: ``compile(statement, ctx)`` reads only its
:class:`QueryContext`, which holds the session's :class:`Bindings` (kitchens,
cost tables, the previous result), the :class:`~foonql.query.views.StoreViews`
it may consult (the vocabulary of object nodes, the motion types, the default
kitchen: each read from the store once per store change, by the executor's
side), the motion library, and where relative paths start. It opens no file,
reads no global and sends nothing to the store.

Executing does all the input and output: ``execute(op, runtime)`` runs an
operation with a :class:`Runtime`, which owns the knowledge base, the views,
the bindings and the session's settings, and gives each statement its
:class:`QueryContext` (:meth:`Runtime.context`).
"""

from __future__ import annotations

import difflib
import os
from collections.abc import Callable
from dataclasses import dataclass, field
from pathlib import Path
from typing import TYPE_CHECKING

from foonql.errors import CompileError
from foonql.query import ast

if TYPE_CHECKING:  # annotations only: the views read the store, which compiling never does itself
    from foonql.motion import MotionLibrary
    from foonql.query.results import StatementResult
    from foonql.query.views import StoreViews
    from foonql.rdf import KnowledgeBase

__all__ = ["Bindings", "QueryContext", "Runtime", "did_you_mean"]


@dataclass(slots=True)
class Bindings:
    """What the statements of a session have defined so far.

    ``kitchens`` and ``cost_tables`` map lower-case names to
    :class:`~foonql.query.statements.kitchen.Kitchen` and
    :class:`~foonql.query.statements.costs.CostTable` values; ``last`` is the
    result an ``ASSERT`` checks (the latest that is not itself an assertion).
    """

    kitchens: dict[str, object] = field(default_factory=dict)
    cost_tables: dict[str, object] = field(default_factory=dict)
    last: StatementResult | None = None


def did_you_mean(written: str, known: list[str] | tuple[str, ...] | frozenset[str], what: str) -> str:
    """``"; did you mean `x`?"`` naming the nearest of ``known`` to ``written``, or ``""``.

    >>> did_you_mean("whisk", ["whip", "stir"], "motion type")
    '; did you mean `whip`?'
    """
    near = difflib.get_close_matches(written, sorted(known), n=1)
    return f"; did you mean `{near[0]}`?" if near else ""


@dataclass(frozen=True, slots=True)
class QueryContext:
    """Everything ``compile(statement, ctx)`` may read, given explicitly.

    Attributes
    ----------
    text : str
        The script, quoted by errors.
    bindings : Bindings
        The session's kitchens, cost tables and previous result.
    views : StoreViews
        What the knowledge base holds, as read by the executor once per store change.
    motions : MotionLibrary
        The motion models ``GENERATE`` and ``SIMULATE`` use.
    base_dir : Path
        Where relative input paths start (the script's folder).
    output_dir : Path
        Where relative output paths start (``base_dir`` unless the session says otherwise).
    frames_dir : Path or None
        Where ``SIMULATE`` without ``FRAMES`` writes frames (``line-<n>/``), if anywhere.
    writable : bool
        Whether SPARQL updates are allowed (and LOAD into a guarded store).
    guarded : bool
        Whether the knowledge base outlives the session (a folder or an endpoint) and the
        session must leave it as it is unless writable (``foonql test``).
    """

    text: str
    bindings: Bindings
    views: StoreViews
    motions: MotionLibrary
    base_dir: Path = Path(".")
    output_dir: Path = Path(".")
    frames_dir: Path | None = None
    writable: bool = False
    guarded: bool = False

    def error(self, message: str, node: ast.Node) -> CompileError:
        """A :class:`CompileError` at ``node``'s span of the script."""
        return CompileError(message, node.span, self.text)

    def source(self, node: ast.Node) -> str:
        """What the script wrote for ``node``, on one line."""
        return " ".join(self.text[node.span.start:node.span.end].split())

    def input_path(self, written: str) -> Path:
        """A path the statement reads, relative to :attr:`base_dir`."""
        path = Path(written)
        return path if path.is_absolute() else self.base_dir / path

    def output_path(self, written: str | None) -> Path | None:
        """A path the statement writes, relative to :attr:`output_dir` (None stays None)."""
        if written is None:
            return None
        path = Path(written)
        return path if path.is_absolute() else self.output_dir / path

    def unknown_name(self, what: str, ref: ast.KitchenRef | ast.CostRef, known: list[str]) -> CompileError:
        """The error of a name that ``known`` (the names defined) does not hold."""
        hint = did_you_mean(ref.name, known, what) or f"; known: {', '.join(known) or 'none'}"
        return self.error(f"unknown {what} `{ref.name}`{hint}", ref)


class Runtime:
    """The state a session's statements share while they run, and what they run on.

    Parameters
    ----------
    kb : KnowledgeBase
    views : StoreViews
        The cache of views of ``kb``.
    motions : MotionLibrary
    writable, guarded, base_dir, output_dir, frames_dir
        As in :class:`QueryContext`.
    sim_progress : callable, optional
        Called after each simulated step as ``(number, total, StepResult)``.
    """

    def __init__(self, kb: KnowledgeBase, views: StoreViews, motions: MotionLibrary, *,
                 writable: bool = False, guarded: bool = False, base_dir: str | os.PathLike = ".",
                 output_dir: str | os.PathLike | None = None, frames_dir: str | os.PathLike | None = None,
                 sim_progress: Callable[[int, int, object], None] | None = None,
                 embedded: bool = False):
        self.kb = kb
        self.views = views
        self.motions = motions
        self.bindings = Bindings()
        self.writable = writable
        self.guarded = guarded
        self.base_dir = Path(base_dir)
        self.output_dir = self.base_dir if output_dir is None else Path(output_dir)
        self.frames_dir = None if frames_dir is None else Path(frames_dir)
        self.sim_progress = sim_progress
        self.embedded = embedded
        """Whether ``kb`` holds the embedded recipes (a LOAD into them says so once)."""
        self.notes_given: set[str] = set()

    def context(self, text: str) -> QueryContext:
        """The :class:`QueryContext` of the next statement of ``text``."""
        return QueryContext(text, self.bindings, self.views, self.motions, self.base_dir, self.output_dir,
                            self.frames_dir, self.writable, self.guarded)

    @staticmethod
    def output(path: Path) -> str:
        """``path`` as a string, its folder created: where a statement writes a file."""
        path.parent.mkdir(parents=True, exist_ok=True)
        return str(path)

    def once(self, note: str) -> bool:
        """True the first time ``note`` is asked about in this session (a note given once)."""
        if note in self.notes_given:
            return False
        self.notes_given.add(note)
        return True
