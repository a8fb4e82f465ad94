"""The front door of FoonQL for scripts, the command line and the TUI.

A :class:`Session` holds one knowledge base and what its statements define
(kitchens, cost tables, the previous result). :meth:`Session.run` parses a
whole text first (a syntax error anywhere stops it before anything runs),
then compiles and executes each statement in turn, so a statement sees what
the ones before it did (a ``LOAD``, a ``KITCHEN``). The first error stops the
run and is raised; an ``ASSERT`` that fails is a result (``passed`` False),
not an error, so that ``foonql test`` can report every one.

>>> session = Session()
>>> make, check = session.run('MAKE "water" GIVEN kitchen USING paper ; ASSERT STEPS <= 2 ;')
>>> make.kind, make.found, len(make.task_tree), check.passed
('make', True, 2, True)
>>> print(make.to_text().splitlines()[1])
  1. pour water (in [bottle]) from bottle into pitcher -> pitcher (contains {water}), water (in [pitcher])
"""

from __future__ import annotations

import os
from collections.abc import Callable, Iterator
from pathlib import Path
from typing import TYPE_CHECKING

from foonql.kb import default_kb
from foonql.query.compile import compile
from foonql.query.context import Runtime
from foonql.query.execute import execute
from foonql.query.parse import parse_query
from foonql.query.results import StatementResult
from foonql.query.views import StoreViews
from foonql.rdf import KnowledgeBase

if TYPE_CHECKING:
    from foonql.normalize.categories import Categories

__all__ = ["Session", "StatementResult"]


class Session:
    """Run FoonQL statements on one knowledge base.

    Parameters
    ----------
    kb : KnowledgeBase, optional
        The knowledge base; None for :func:`foonql.kb.default_kb` (the
        embedded recipes in memory; its first ``LOAD`` says it merges into them).
    writable : bool
        Allow ``SPARQL`` updates (refused otherwise).
    guard_store : bool
        Refuse ``LOAD`` too unless ``writable``, when ``kb`` persists (a
        folder or an endpoint): ``foonql test`` leaves a store as it was.
    base_dir : path
        The folder relative paths of scripts start from (the script's own
        folder, for ``foonql run``). Folders of output files are created.
    output_dir : path, optional
        Where relative output paths (``EXPORT ... TO``, ``PLOT``, ``TO``,
        ``FRAMES``) start instead of ``base_dir`` (``foonql test`` writes
        under a temporary folder).
    frames_dir : path, optional
        Where ``SIMULATE`` statements without ``FRAMES`` write camera frames,
        one folder ``line-<n>`` each (``foonql simulate --frames``).
    sim_progress : callable, optional
        Called after each step a ``SIMULATE`` runs, as ``(number, total,
        StepResult)`` (default: a line on standard error when it is a terminal).
    allow_service : bool
        Let ``SPARQL`` text call ``SERVICE`` (refused otherwise: the store would
        send requests to whatever URL a script names).
    allow_paths : bool
        Let the paths a script reads and writes resolve anywhere; when False
        (``foonql run`` and ``foonql test`` without ``--allow-paths``) they must
        resolve inside ``base_dir``, ``output_dir`` or the current folder.
    senses : path, optional
        A senses file (:mod:`foonql.normalize.similarity`): the WordNet sense of
        each object label that ``EXPAND`` and ``ALLOW SUBSTITUTES`` compare.
    categories : path or Categories, optional
        FOON-GEN's object categories for ``MAKE ... WITH GENERALISATION`` (a
        categories file, read here); None derives them from WordNet (by the
        senses of ``senses``, when given).

    Whatever these say, no output overwrites the script (the source of
    :meth:`iter_run`, when it names a file) or a file the session has read.
    """

    def __init__(self, kb: KnowledgeBase | None = None, writable: bool = False,
                 base_dir: str | os.PathLike = ".", *, guard_store: bool = False,
                 output_dir: str | os.PathLike | None = None,
                 frames_dir: str | os.PathLike | None = None,
                 sim_progress: Callable[[int, int, object], None] | None = None,
                 allow_service: bool = False, allow_paths: bool = True,
                 senses: str | os.PathLike | None = None,
                 categories: str | os.PathLike | Categories | None = None):
        embedded = kb is None
        similarity = None
        if senses is not None:
            from foonql.normalize import Similarity, open_wordnet, read_senses

            similarity = Similarity(open_wordnet(), read_senses(senses))
        self.kb = default_kb() if kb is None else kb
        if categories is not None:
            from foonql.normalize.categories import Categories, read_categories

            if not isinstance(categories, Categories):
                categories = read_categories(categories)
        self.runtime = Runtime(self.kb, StoreViews(self.kb, similarity, categories), writable=writable,
                               guarded=guard_store and self.kb.location != "memory", base_dir=base_dir,
                               output_dir=output_dir, frames_dir=frames_dir, sim_progress=sim_progress,
                               embedded=embedded, allow_service=allow_service, allow_paths=allow_paths)

    @property
    def writable(self) -> bool:
        return self.runtime.writable

    @property
    def kitchens(self) -> tuple[str, ...]:
        """The names of the kitchens defined so far (``kitchen``, the default one, first)."""
        return ("kitchen", *sorted(self.runtime.bindings.kitchens))

    @property
    def cost_tables(self) -> dict[str, object]:
        """The cost tables named so far, name -> :class:`~foonql.query.statements.costs.CostTable`."""
        return dict(self.runtime.bindings.cost_tables)

    def iter_run(self, text: str, source: str = "<string>", *,
                 sim_progress: Callable[[int, int, object], None] | None = None) -> Iterator[StatementResult]:
        """Parse ``text``, then compile and run its statements one by one, yielding each result.

        ``sim_progress``, when given, hears of the steps of these statements'
        ``SIMULATE`` runs instead of the session's own callback.

        Raises
        ------
        QuerySyntaxError
            Before anything runs, when ``text`` does not follow the grammar.
        CompileError, UnknownObjectError, ExecuteError
            At the statement that fails; the statements before it have run.
        """
        script = parse_query(text, source)
        runtime = self.runtime
        if os.path.isfile(source):
            runtime.read_from(Path(source))
        session_progress = runtime.sim_progress
        if sim_progress is not None:
            runtime.sim_progress = sim_progress
        try:
            for statement in script.statements:
                yield execute(compile(statement, runtime.context(text)), runtime, text)
        finally:
            runtime.sim_progress = session_progress

    def run(self, text: str, source: str = "<string>") -> list[StatementResult]:
        """Run every statement of ``text``; the results in order (see :meth:`iter_run`)."""
        return list(self.iter_run(text, source))
