"""The Simulate tab: a SIMULATE statement run in the pybullet kitchen, logged step by step."""

from __future__ import annotations

import pytest
from tests.tui.tui_support import SIZE, run_query, settle
from textual.widgets import Input, ProgressBar, RichLog, Static

from foonql.tui.widgets import SimulationLog

pytestmark = [pytest.mark.sim, pytest.mark.filterwarnings("ignore::foonql.sim.UnknownShapeWarning")]


def _log(app) -> list[str]:
    return [line.text.rstrip() for line in app.query_one("#sim-log", RichLog).lines]


async def test_each_step_is_logged_as_it_ends_then_the_totals(app):
    async with app.run_test(size=SIZE) as pilot:
        await settle(app, pilot)
        log = app.query_one(SimulationLog)
        seen: list[int] = []
        step = log.step
        log.step = lambda number, total, result: (seen.append(len(_log(app))), step(number, total, result))
        app.action_show_tab("simulate")
        await pilot.pause()
        app.query_one("#sim-statement", Input).value = 'SIMULATE MAKE "buttered bread" GIVEN kitchen SEED 3 ;'
        await pilot.press("enter")
        await settle(app, pilot)
        text = " ".join(_log(app))
        assert text.startswith('running SIMULATE MAKE "buttered bread" GIVEN kitchen SEED 3 ;')
        marks = ["[1/4] pick-and-place bread, toaster: done  offset_m=",
                 "[2/4] toast bread, toaster: failed  temperature_c=",
                 "[3/4] pick-and-place bread, plate: done", "[4/4] spread knife, bread: not simulated",
                 "no shape for 'toaster' in the shape table; a generic box stands in",
                 "2 done, 1 failed, 1 not simulated; "]
        places = [text.find(mark) for mark in marks]
        assert -1 not in places and places == sorted(places)
        assert seen == sorted(seen) and len(set(seen)) == 4  # each step written before the next one ran
        bar = app.query_one("#sim-progress", ProgressBar)
        assert (bar.total, bar.progress) == (4, 4)


async def test_a_goal_that_cannot_be_made_or_a_wrong_statement_is_reported(app):
    async with app.run_test(size=SIZE) as pilot:
        await settle(app, pilot)
        app.action_show_tab("simulate")
        log = app.query_one(SimulationLog)
        for text, message in (
            ('KITCHEN bare = { "plate" (empty) } ; SIMULATE MAKE "buttered bread" GIVEN bare ;',
             'MAKE "bread" (toasted, buttered, on [plate]) GIVEN bare USING optimal: not found'),
            ("STATS ;", "no SIMULATE statement was run"),
            ("SIMULATE MAKE ;", "simulate:1:15: expected a goal (a phrase or an object, in quotes) after `MAKE`"),
        ):
            log.set_statement(text)
            log.action_run()
            await settle(app, pilot)
            assert app.query_one("#sim-summary", Static).content.plain.startswith(message)


async def test_ctrl_g_hands_the_make_of_the_query_tab_to_the_simulate_tab(app):
    async with app.run_test(size=SIZE) as pilot:
        await settle(app, pilot)
        await run_query(app, pilot, 'STATS ;\nMAKE "buttered bread" GIVEN kitchen ;')
        await pilot.press("ctrl+g")
        assert app.query_one("#sim-statement", Input).value == 'SIMULATE MAKE "buttered bread" GIVEN kitchen ;'
        assert app.query_one("TabbedContent").active == "simulate"
