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
from foonql.formats import FOON_SUFFIXES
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
    motion_library : callable
        Gives the motion models ``GENERATE`` and ``SIMULATE`` use (:attr:`motions`),
        loaded when a statement first asks.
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
    allow_service : bool
        Whether ``SPARQL`` text may call ``SERVICE`` (the store would send requests to any URL).
    roots : tuple of Path, or None
        The folders paths must resolve into (symbolic links followed); None for anywhere.
    inputs : frozenset of Path
        The files and folders the session has read (its script among them): no output overwrites them.
    """

    text: str
    bindings: Bindings
    views: StoreViews
    motion_library: Callable[[], MotionLibrary]
    base_dir: Path = Path(".")
    output_dir: Path = Path(".")
    frames_dir: Path | None = None
    writable: bool = False
    guarded: bool = False
    allow_service: bool = False
    roots: tuple[Path, ...] | None = None
    inputs: frozenset[Path] = frozenset()

    @property
    def motions(self) -> MotionLibrary:
        return self.motion_library()

    def error(self, message: str, node: ast.Node) -> CompileError:
        """A :class:`CompileError` at ``node``'s span of the script."""
        return CompileError(message, node.span, self.text)

    def source(self, node: ast.Node) -> str:
        """What the script wrote for ``node``, on one line."""
        return " ".join(self.text[node.span.start:node.span.end].split())

    def input_path(self, written: str, node: ast.Node) -> Path:
        """A path the statement at ``node`` reads, relative to :attr:`base_dir`, inside :attr:`roots`."""
        path = self._written_path(written, node)
        return self._confined(path if path.is_absolute() else self.base_dir / path, written, node)

    def output_path(self, written: str | None, node: ast.Node) -> Path | None:
        """A path the statement at ``node`` writes, relative to :attr:`output_dir` (None stays None);
        inside :attr:`roots`, and never the script or a file the session has read."""
        if written is None:
            return None
        path = self._written_path(written, node)
        path = self._confined(path if path.is_absolute() else self.output_dir / path, written, node)
        resolved = path.resolve()
        for read in self.inputs:
            if resolved == read or (resolved.parent == read and resolved.suffix.lower() in FOON_SUFFIXES):
                what = "the script" if resolved.suffix.lower() == ".fql" else "a file this session has read"
                raise self.error(f"`{written}` is {what}; it is not overwritten (write to another file)", node)
        return path

    def _written_path(self, written: str, node: ast.Node) -> Path:
        if "\x00" in written or not written.strip():
            raise self.error("a path is not empty and holds no NUL character", node)
        return Path(written)

    def _confined(self, path: Path, written: str, node: ast.Node) -> Path:
        if self.roots is None:
            return path
        resolved = path.resolve()
        if not any(resolved.is_relative_to(root) for root in self.roots):
            raise self.error(f"`{written}` is outside the script's folder and the current folder "
                             "(run with `--allow-paths` to reach it)", node)
        return path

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
    motions : MotionLibrary, optional
        The motion models; by default the packaged ones, loaded (with numpy and
        scipy) when a statement first needs them, so that a script without
        motions does not pay for them.
    writable, guarded, base_dir, output_dir, frames_dir, allow_service
        As in :class:`QueryContext`.
    allow_paths : bool
        Let paths reach outside ``base_dir``, ``output_dir`` and the current folder.
    sim_progress : callable, optional
        Called after each simulated step as ``(number, total, StepResult)``.
    """

    def __init__(self, kb: KnowledgeBase, views: StoreViews, motions: MotionLibrary | None = None, *,
                 writable: bool = False, guarded: bool = False, base_dir: str | os.PathLike = ".",
                 output_dir: str | os.PathLike | None = None, frames_dir: str | os.PathLike | None = None,
                 sim_progress: Callable[[int, int, object], None] | None = None,
                 embedded: bool = False, allow_service: bool = False, allow_paths: bool = True):
        self.kb = kb
        self.views = views
        self._motions = motions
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
        self.allow_service = allow_service
        self.roots = None if allow_paths else tuple(
            dict.fromkeys(folder.resolve() for folder in (self.base_dir, self.output_dir, Path.cwd())))
        self.inputs: set[Path] = set()
        """What the session has read (resolved): its script, LOAD paths, kitchen and cost files."""

    @property
    def motions(self) -> MotionLibrary:
        if self._motions is None:
            from foonql.motion import default_library

            self._motions = default_library()
        return self._motions

    def context(self, text: str) -> QueryContext:
        """The :class:`QueryContext` of the next statement of ``text``."""
        return QueryContext(text, self.bindings, self.views, lambda: self.motions, self.base_dir, self.output_dir,
                            self.frames_dir, self.writable, self.guarded, self.allow_service, self.roots,
                            frozenset(self.inputs))

    def read_from(self, *paths: Path) -> None:
        """Note that the session reads ``paths``, which its outputs then never overwrite."""
        self.inputs.update(path.resolve() for path in paths)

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
