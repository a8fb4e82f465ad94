"""The foonql terminal UI: five tabs over one knowledge base and one FoonQL session.

The app composes the widgets of :mod:`foonql.tui.widgets`, gives them what
they show (attributes down) and answers their messages (messages up) by
calling the same functions as the CLI: :mod:`foonql.kb`, the FoonQL
:class:`~foonql.query.session.Session`, :mod:`foonql.analysis` and
:mod:`foonql.formats`. Everything that touches the store runs in a thread
worker, so the screen stays live.
"""

from __future__ import annotations

import os
import threading
from collections.abc import Callable
from pathlib import Path

from textual import work
from textual.app import App, ComposeResult
from textual.binding import Binding
from textual.widgets import Footer, Header, Static, TabbedContent, TabPane

from foonql import KnowledgeBase, Session, SimulateResult, centrality, default_kb, frequency, open_kb, stats
from foonql.errors import FoonqlError
from foonql.tui._annotation import LabelVocabulary, save_draft
from foonql.tui._catalog import Catalog
from foonql.tui.widgets import (
    AnalysisPanel,
    Annotator,
    Browser,
    QueryEditor,
    QueryPane,
    SimulationLog,
)
from foonql.wording import counted

__all__ = ["FoonqlApp", "TABS"]

TABS = (
    ("query", "Query", QueryPane, "#query-editor",
     "Write FoonQL (statements end with ;). ctrl+r or F5 runs them, ctrl+up/down walk the history. "
     "An error puts the cursor where it is. A MAKE shows its task tree and steps."),
    ("browse", "Browse", Browser, "#browse-search",
     "Type words to search (ctrl+f comes back here). Enter on an item shows its detail: the units that "
     "make and use an object, a unit's inputs, motion, outputs and sources. Enter in the detail follows it."),
    ("analyse", "Analyse", AnalysisPanel, "#measure",
     "Choose a measure, level and direction for centrality, or what to count for frequency: "
     "tables and bars follow. Top N: type a number, then enter. ctrl+r recomputes."),
    ("annotate", "Annotate", Annotator, "#source",
     "Fill in an object, then ctrl+n adds it as an input, ctrl+o as an output; ctrl+t sets the motion, "
     "ctrl+f finishes the unit, ctrl+z undoes; ctrl+s saves the FOON file and merges it."),
    ("simulate", "Simulate", SimulationLog, "#sim-statement",
     "Write a SIMULATE MAKE statement, then enter or ctrl+r: each step of the task tree runs in the "
     "pybullet kitchen and is logged as it ends."),
)
"""Each tab: its id, title, widget, what gets the focus when it opens, and its help line."""


class FoonqlApp(App[None]):
    """The foonql TUI.

    Parameters
    ----------
    kb : KnowledgeBase, str or None
        An open knowledge base, a location for :func:`foonql.kb.open_kb`
        (folder or ``http://`` endpoint), or None for the embedded recipes;
        kept as ``kb_spec``, and ``kb`` is the open one.
    writable : bool
        Let SPARQL updates through, as ``foonql run --writable`` does.
    base_dir : path
        Where relative paths of LOAD, EXPORT and the annotation file start.
    create, wait : bool, float
        Passed to :func:`foonql.kb.open_kb` for a folder: make a missing store, wait for a busy one.
    categories : path, optional
        A categories file for ``MAKE ... WITH GENERALISATION`` (else derived from WordNet).
    """

    CSS_PATH = "app.tcss"
    TITLE = "foonql"
    BINDINGS = [
        Binding("f1", "toggle_keys", "Keys"),
        Binding("ctrl+g", "simulate_result", "Simulate this MAKE", show=False),
        *(Binding(f"alt+{number}", f"show_tab('{tab}')", title, show=False)
          for number, (tab, title, *_) in enumerate(TABS, 1)),
    ]

    def __init__(self, kb: KnowledgeBase | str | os.PathLike | None = None, *, writable: bool = False,
                 base_dir: str | os.PathLike = ".", create: bool = True, wait: float = 0.0,
                 categories: str | os.PathLike | None = None) -> None:
        super().__init__()
        self.kb_spec = kb
        self.categories = categories
        self._open_options = {"create": create, "wait": wait}
        self.writable = writable
        self.base_dir = Path(base_dir)
        self.kb: KnowledgeBase | None = None
        self.session: Session | None = None
        self.described_generation = -1
        self._session_lock = threading.Lock()

    def compose(self) -> ComposeResult:
        yield Header()
        with TabbedContent(id="tabs"):
            for number, (tab, title, widget, _, help_line) in enumerate(TABS, 1):
                with TabPane(f"{number} {title}", id=tab):
                    yield Static(help_line, classes="help")
                    yield widget(id=f"{tab}-pane")
        yield Footer()

    def on_mount(self) -> None:
        if self.kb_spec is None or isinstance(self.kb_spec, KnowledgeBase):
            # an open store, or the embedded recipes (about 0.15 s): ready sooner here, before
            # the first render, than in a worker sharing the interpreter with that render
            self._opened(*self._open_kb())
            if self.kb is not None:
                self._describe_in_worker(self.kb)
            return
        self.sub_title = "opening the knowledge base..."
        self.query_one(TabbedContent).loading = True
        self._open()

    def _to_screen(self, show: Callable[..., object], *args: object) -> None:
        """From a worker: call ``show(*args)`` on the app's thread; dropped once the app is closing."""
        def guarded() -> None:
            if self.is_running:
                show(*args)

        if self.is_running:
            self.call_from_thread(guarded)

    # --- the knowledge base ----------------------------------------------------------

    def _open_kb(self) -> tuple[KnowledgeBase | None, Session | None, FoonqlError | None]:
        """Open the knowledge base and a session on it: ``(kb, session, None)``, or the error."""
        spec = self.kb_spec
        try:
            kb = spec if isinstance(spec, KnowledgeBase) else default_kb() if spec is None else open_kb(spec, **self._open_options)
            session = Session(kb, writable=self.writable, base_dir=self.base_dir, categories=self.categories,
                              sim_progress=lambda *step: None)  # no progress lines on the TUI's terminal
        except FoonqlError as error:
            return None, None, error
        return kb, session, None

    @work(thread=True, exclusive=True, group="kb")
    def _open(self) -> None:
        """Open the knowledge base and a session on it, then describe it to the tabs."""
        kb, session, error = self._open_kb()
        self._to_screen(self._opened, kb, session, error)
        if kb is not None:
            self._describe(kb)

    @work(thread=True, exclusive=True, group="kb")
    def _describe_in_worker(self, kb: KnowledgeBase) -> None:
        self._describe(kb)

    def _opened(self, kb: KnowledgeBase | None, session: Session | None, error: FoonqlError | None) -> None:
        self.query_one(TabbedContent).loading = False
        if error is not None:
            self.sub_title = f"cannot open the knowledge base: {error}"
            self.notify(str(error), title="knowledge base", severity="error", timeout=30)
            return
        self.kb, self.session = kb, session
        self.query_one(QueryEditor).focus()

    def _describe(self, kb: KnowledgeBase) -> None:
        """Read what the tabs show of ``kb`` (in the calling worker thread) and hand it to them."""
        generation = kb.generation
        catalog = Catalog.of_kb(kb)
        vocabulary = LabelVocabulary.of_network(kb.network())
        counts = stats(kb)
        self._to_screen(self._described, generation, catalog, vocabulary, counts)

    def _described(self, generation: int, catalog: Catalog, vocabulary: LabelVocabulary,
                   counts: dict[str, int]) -> None:
        self.described_generation = generation
        self.sub_title = (f"{self.kb.location}: {counted(counts['units'], 'unit')}, "
                          f"{counted(counts['object_nodes_level3'], 'object node')}, "
                          f"{counted(counts['motion_types'], 'motion type')}, {counted(counts['sources'], 'source')}")
        self.query_one(Browser).show_catalog(catalog)
        self.query_one(Annotator).show_vocabulary(vocabulary)
        self.query_one(AnalysisPanel).request()

    def _describe_if_changed(self) -> None:
        if self.kb is not None and self.kb.generation != self.described_generation:
            self._describe(self.kb)

    # --- Query -----------------------------------------------------------------------

    def on_query_editor_submitted(self, event: QueryEditor.Submitted) -> None:
        if self.session is None:
            self.notify("the knowledge base is still opening", severity="warning")
            return
        pane = event.editor.query_ancestor(QueryPane)
        pane.running(event.text)
        self._run_query(pane, event.text)

    @work(thread=True, exclusive=True, group="query")
    def _run_query(self, pane: QueryPane, text: str) -> None:
        """Run every statement of ``text``, keeping the results before the first error."""
        results, error = [], None
        with self._session_lock:
            try:
                for result in self.session.iter_run(text, "query"):
                    results.append(result)
            except Exception as failure:  # a bug below must not take the app (and unsaved work) down
                error = failure
        self._to_screen(pane.show_results, results, error)
        self._describe_if_changed()

    def action_simulate_result(self) -> None:
        """Hand the MAKE shown in the Query tab over to the Simulate tab."""
        pane = self.query_one(QueryPane)
        text = pane.current_make_text()
        if text is None:
            self.notify("run a MAKE in the Query tab first", severity="warning")
            return
        self.query_one(SimulationLog).set_statement(f"SIMULATE {text}")
        self.action_show_tab("simulate")

    # --- Analyse ---------------------------------------------------------------------

    def on_analysis_panel_requested(self, event: AnalysisPanel.Requested) -> None:
        if self.kb is not None:
            self._analyse(event.panel, event.centrality, event.frequency)

    @work(thread=True, group="analysis")
    def _analyse(self, panel: AnalysisPanel, centrality_options: dict | None,
                 frequency_options: dict | None) -> None:
        if centrality_options is not None:
            options = dict(centrality_options)
            self._call_reporting(panel.show_centrality, lambda: centrality(self.kb, **options))
        if frequency_options is not None:
            options = dict(frequency_options)
            self._call_reporting(panel.show_frequency, lambda: frequency(self.kb, **options))

    def _call_reporting(self, show: Callable, compute: Callable) -> None:
        """``show(compute())`` on the screen, or ``show([], error)`` when it fails."""
        try:
            rows = compute()
        except Exception as error:  # as in _run_query
            self._to_screen(show, [], str(error) if isinstance(error, FoonqlError) else repr(error))
        else:
            self._to_screen(show, rows)

    # --- Annotate --------------------------------------------------------------------

    def on_annotator_save_requested(self, event: Annotator.SaveRequested) -> None:
        if self.kb is not None:
            self._save(event.annotator, event)

    @work(thread=True, exclusive=True, group="save")
    def _save(self, annotator: Annotator, request: Annotator.SaveRequested) -> None:
        path = request.path if request.path.is_absolute() else self.base_dir / request.path
        try:
            report = save_draft(self.kb, request.draft, path, request.source)
        except (FoonqlError, OSError) as error:
            self._to_screen(annotator.report, str(error), True)
            return
        self._to_screen(annotator.saved, path, report)
        self._describe_if_changed()

    # --- Simulate --------------------------------------------------------------------

    def on_simulation_log_requested(self, event: SimulationLog.Requested) -> None:
        if self.session is None:
            self.notify("the knowledge base is still opening", severity="warning")
            return
        event.log.begin(event.text)
        self._simulate(event.log, event.text)

    @work(thread=True, exclusive=True, group="simulate")
    def _simulate(self, log: SimulationLog, text: str) -> None:
        """Run the statements, logging each simulated step as it ends."""
        runs = 0
        with self._session_lock:
            try:
                for result in self.session.iter_run(text, "simulate",
                                                    sim_progress=lambda *step: self._to_screen(log.step, *step)):
                    if isinstance(result, SimulateResult):
                        runs += 1
                        self._to_screen(log.finish, result)
            except Exception as error:  # as in _run_query
                self._to_screen(log.fail, str(error) if isinstance(error, FoonqlError) else repr(error))
                return
        if not runs:
            self._to_screen(log.fail, "no SIMULATE statement was run")

    # --- keys ------------------------------------------------------------------------

    def action_show_tab(self, tab: str) -> None:
        self.query_one(TabbedContent).active = tab

    def on_tabbed_content_tab_activated(self, event: TabbedContent.TabActivated) -> None:
        """Put the focus on the tab's first field, so that its keys show in the footer."""
        focus = next(selector for tab, _, _, selector, _ in TABS if tab == event.pane.id)
        self.query_one(focus).focus()

    def action_toggle_keys(self) -> None:
        """Show or hide the panel of every key of the focused widget."""
        if self.screen.query("HelpPanel"):
            self.action_hide_help_panel()
        else:
            self.action_show_help_panel()
