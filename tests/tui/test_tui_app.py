"""The app as a whole: tabs and their keys, the key help, opening a knowledge base, ``foonql tui``."""

from __future__ import annotations

import subprocess
import sys

from tests.tui.tui_support import SIZE, TOAST, settle
from textual.widgets import Input, TabbedContent

from foonql.cli import build_parser, main
from foonql.tui import TABS, FoonqlApp
from foonql.tui.widgets import QueryEditor


def _shown(app) -> set[str]:
    """The descriptions of the keys the footer shows now."""
    return {binding.description for _, binding, enabled, _ in app.screen.active_bindings.values()
            if binding.show and enabled}


async def test_alt_digits_switch_tabs_and_focus_their_first_field(app):
    async with app.run_test(size=SIZE) as pilot:
        await settle(app, pilot)
        assert isinstance(app.focused, QueryEditor)
        for number, (tab, _, _, focus, _) in enumerate(TABS, 1):
            await pilot.press(f"alt+{number}")
            await pilot.pause()
            assert app.query_one(TabbedContent).active == tab
            assert app.focused is app.query_one(focus)


async def test_the_footer_shows_the_keys_of_the_tab_and_f1_lists_them_all(app):
    async with app.run_test(size=SIZE) as pilot:
        await settle(app, pilot)
        assert {"Run", "Older", "Newer", "Keys"} <= _shown(app)
        for tab, keys in (("2", {"Search"}), ("3", {"Recompute"}), ("5", {"Simulate"}),
                          ("4", {"Add input", "Add output", "Set motion", "Finish unit", "Undo", "Save & merge"})):
            await pilot.press(f"alt+{tab}")
            await pilot.pause()
            assert keys | {"Keys"} <= _shown(app)
        await pilot.press("f1")
        await pilot.pause()
        assert app.screen.query("HelpPanel")
        await pilot.press("f1")
        await pilot.pause()
        assert not app.screen.query("HelpPanel")


async def test_the_embedded_recipes_open_by_default():
    app = FoonqlApp()
    async with app.run_test(size=SIZE) as pilot:
        await settle(app, pilot)
        assert app.sub_title.startswith("memory: ") and " units, " in app.sub_title
        assert app.kb.unit_count() > 100


async def test_a_knowledge_base_that_cannot_be_opened_is_reported(tmp_path):
    not_a_folder = tmp_path / "kb.txt"
    not_a_folder.write_text("")
    app = FoonqlApp(str(not_a_folder))
    async with app.run_test(size=SIZE) as pilot:
        await settle(app, pilot)
        assert app.sub_title == f"cannot open the knowledge base: {not_a_folder} is a file, not a knowledge base folder"
        assert app.session is None
        app.query_one(QueryEditor).action_submit()
        await pilot.pause()
        assert not app.query_one("#query-results").loading


def test_foonql_tui_opens_the_app_on_the_kb_given(monkeypatch, tmp_path):
    opened = []
    monkeypatch.setattr(FoonqlApp, "run", lambda self: opened.append((self.kb_spec, self.writable)))
    assert main(["tui", "--kb", str(tmp_path / "store"), "--writable"]) == 0
    assert main(["tui"]) == 0
    assert opened == [(str(tmp_path / "store"), True), (None, False)]
    assert "terminal UI" in build_parser().format_help()


async def test_inputs_accept_text_before_the_knowledge_base_is_open(kb):
    app = FoonqlApp(kb)
    async with app.run_test(size=SIZE) as pilot:
        app.query_one("#browse-search", Input).value = "bread"
        await settle(app, pilot)
        assert str(app.query_one("#browse-list").root.children[0].label) == "objects (6)"


def _foonql(*argv: str) -> subprocess.CompletedProcess:
    return subprocess.run([sys.executable, "-m", "foonql", *argv], capture_output=True, text=True, timeout=300)


async def test_an_open_app_on_a_folder_lets_other_processes_load_and_read(tmp_path, recipes_dir):
    """Issue 15: an open TUI locked everyone out of its ``--kb`` folder for its whole run."""
    folder = tmp_path / "kb"
    assert main(["load", str(TOAST), "--kb", str(folder)]) == 0
    app = FoonqlApp(str(folder), base_dir=tmp_path)
    async with app.run_test(size=SIZE) as pilot:
        await settle(app, pilot)
        assert app.kb.unit_count() == 4
        loaded = _foonql("load", str(recipes_dir / "cup_of_tea.txt"), "--kb", str(folder))
        assert loaded.returncode == 0, loaded.stderr
        read = _foonql("stats", "--kb", str(folder), "--format", "json")
        assert read.returncode == 0 and '"units": ' in read.stdout, read.stderr
