"""The Query tab: running FoonQL, task trees, tables, errors at their place, the history."""

from __future__ import annotations

from tests.tui.tui_support import SIZE, run_query, settle
from textual.widgets import DataTable, OptionList, Static, Tree

from foonql.tui.widgets import QueryEditor, ResultsView, TaskTreeView, highlight_spans


def _labels(node) -> list[str]:
    return [str(child.label) for child in node.children]


async def test_a_make_shows_the_task_tree_beside_the_numbered_steps(app):
    async with app.run_test(size=SIZE) as pilot:
        await settle(app, pilot)
        await run_query(app, pilot, 'MAKE "buttered bread" GIVEN kitchen ;')
        view = app.query_one(TaskTreeView)
        tree = view.query_one(Tree)
        assert str(tree.root.label) == "goal bread (toasted, buttered, on [plate])"
        (last,) = tree.root.children
        assert str(last.label) == "step 4: spread"
        assert _labels(last) == ["knife (contains {butter})  (kitchen)", "bread (toasted, on [plate])"]
        assert _labels(last.children[1]) == ["step 3: pick-and-place"]
        steps = view.query_one(OptionList)
        assert steps.option_count == 4
        assert str(steps.get_option_at_index(0).prompt).startswith("1. pick-and-place bread (sliced)")
        summary = app.query_one("#result-summary", Static).render()
        assert "found, 4 steps" in str(summary)


async def test_highlighting_a_step_moves_the_tree_cursor_to_it(app):
    async with app.run_test(size=SIZE) as pilot:
        await settle(app, pilot)
        await run_query(app, pilot, 'MAKE "buttered bread" GIVEN kitchen ;')
        steps = app.query_one("#task-steps", OptionList)
        steps.highlighted = 1
        await pilot.pause()
        assert str(app.query_one("#task-tree", Tree).cursor_node.label) == "step 2: toast"


async def test_an_unreachable_goal_shows_what_is_missing(app):
    async with app.run_test(size=SIZE) as pilot:
        await settle(app, pilot)
        await run_query(app, pilot, 'KITCHEN bare = { "plate" (empty) } ;\nMAKE "buttered bread" GIVEN bare ;')
        tree = app.query_one("#task-tree", Tree)
        assert str(tree.root.label).startswith("no task tree for bread (toasted, buttered, on [plate])")
        assert _labels(tree.root)[0] == "missing"
        assert all(label.startswith('"') for label in _labels(tree.root.children[0]))  # FoonQL notation
        assert app.query_one(ResultsView).query_one("#result-list", OptionList).option_count == 2


async def test_rows_come_in_a_table(app):
    async with app.run_test(size=SIZE) as pilot:
        await settle(app, pilot)
        await run_query(app, pilot, 'SHOW UNITS WHERE motion = "pick-and-place" ;')
        table = app.query_one("#result-table", DataTable)
        assert table.row_count == 2
        assert [str(column.label) for column in table.columns.values()] == [
            "#", "motion", "inputs", "outputs", "sources"]
        assert table.get_row_at(0)[4] == "toast.txt"


async def test_a_result_without_rows_is_shown_as_text(app):
    async with app.run_test(size=SIZE) as pilot:
        await settle(app, pilot)
        await run_query(app, pilot, 'SPARQL """ASK { ?s ?p ?o }""" ;')
        assert app.query_one("#result-switcher").current == "result-text"
        assert app.query_one("#result-text-body", Static).content.plain == "SPARQL: true"


async def test_a_syntax_error_puts_the_cursor_where_it_is(app):
    async with app.run_test(size=SIZE) as pilot:
        await settle(app, pilot)
        await run_query(app, pilot, '-- a comment\nMAKE "bread" () GIVEN kitchen ;')
        editor = app.query_one(QueryEditor)
        assert editor.selection.start == (1, 14)
        assert app.focused is editor
        message = str(app.query_one("#query-error", Static).render())
        assert message.startswith('line 2, column 15: expected a state after `"bread" (`, found `)`')


async def test_statements_before_an_error_keep_their_results(app):
    async with app.run_test(size=SIZE) as pilot:
        await settle(app, pilot)
        await run_query(app, pilot, 'STATS ;\nMAKE "jam" GIVEN kitchen ;')
        options = app.query_one("#result-list", OptionList)
        assert options.option_count == 2
        assert str(options.get_option_at_index(0).prompt).startswith("1: STATS")
        assert str(options.get_option_at_index(1).prompt) == "stopped at an error"
        assert "line 2, column 6: no object node" in str(app.query_one("#query-error", Static).render())
        assert app.query_one(QueryEditor).selection.start == (1, 5)


async def test_ctrl_up_and_down_walk_the_history(app):
    async with app.run_test(size=SIZE) as pilot:
        await settle(app, pilot)
        await run_query(app, pilot, "STATS ;")
        await run_query(app, pilot, 'FREQUENCY OF motions TOP 2 ;')
        editor = app.query_one(QueryEditor)
        editor.load_text("-- being written")
        await pilot.press("ctrl+up")
        assert editor.text == 'FREQUENCY OF motions TOP 2 ;'
        await pilot.press("ctrl+up", "ctrl+up")
        assert editor.text == "STATS ;"
        await pilot.press("ctrl+down", "ctrl+down")
        assert editor.text == "-- being written"


def test_highlighting_knows_keywords_strings_numbers_and_comments():
    text = 'make "a -- b" TOP 10 ; -- done\nSPARQL """SELECT\n?s""" ;'
    assert highlight_spans(text) == [
        (0, 0, 4, "keyword"), (0, 5, 13, "string"), (0, 14, 17, "keyword"), (0, 18, 20, "number"),
        (0, 23, 30, "comment"), (1, 0, 6, "keyword"), (1, 7, 16, "string"), (2, 0, 5, "string"),
    ]


async def test_the_editor_starts_empty_and_runs_only_what_is_typed(app):
    async with app.run_test(size=SIZE) as pilot:
        await settle(app, pilot)
        editor = app.query_one(QueryEditor)
        assert editor.text == "" and editor.cursor_location == (0, 0)
        editor.focus()
        for key in 'STATS ;':
            await pilot.press("space" if key == " " else "semicolon" if key == ";" else key)
        await pilot.press("ctrl+r")
        await settle(app, pilot)
        assert editor.text == "STATS ;"
        assert app.query_one(ResultsView).query_one("#result-list", OptionList).option_count == 1


async def test_f2_inserts_the_example_and_ctrl_a_selects_everything(app):
    from foonql.tui.widgets import EXAMPLE_QUERY

    async with app.run_test(size=SIZE) as pilot:
        await settle(app, pilot)
        editor = app.query_one(QueryEditor)
        editor.focus()
        await pilot.press("f2")
        assert editor.text == EXAMPLE_QUERY
        await pilot.press("ctrl+a")
        assert editor.selected_text == EXAMPLE_QUERY
        await pilot.press("delete")
        assert editor.text == ""


async def test_a_tree_found_by_generalisation_shows_what_each_object_stood_for(kb, tmp_path):
    from foonql.tui import FoonqlApp

    (tmp_path / "categories.tsv").write_text("plate\tcrockery\nsaucer\tcrockery\n")
    app = FoonqlApp(kb, base_dir=tmp_path, categories=tmp_path / "categories.tsv")
    async with app.run_test(size=SIZE) as pilot:
        await settle(app, pilot)
        await run_query(app, pilot, 'KITCHEN mine = { "bread" (sliced), "toaster" (empty), "saucer" (empty), '
                                    '"knife" (contains {butter}) } ;\n'
                                    'MAKE "buttered bread" GIVEN mine WITH GENERALISATION ;')
        tree = app.query_one("#task-tree", Tree)
        assert str(tree.root.label) == "goal bread (toasted, buttered, on [saucer])"
        assert _labels(tree.root)[0] == "found by generalisation, for bread (toasted, buttered, on [plate])"
        assert _labels(tree.root)[1] == "step 4: spread  (saucer as crockery (for plate))"
        steps = app.query_one("#task-steps", OptionList)
        assert str(steps.get_option_at_index(2).prompt).endswith("[saucer as crockery (for plate)]")
        summary = str(app.query_one("#result-summary", Static).render())
        assert "WITH generalisation: found by generalisation, 4 steps" in summary
