"""SVG snapshots of three screens, compared with tests/tui/snapshots/.

After a deliberate change of a screen, look at the new picture and rewrite
the snapshots with ``FOONQL_UPDATE_SNAPSHOTS=1 pytest tests/tui/test_tui_snapshots.py``.
"""

from __future__ import annotations

import os
from pathlib import Path

from tests.tui.test_tui_annotate import _build_jam_unit, _fill
from tests.tui.tui_support import run_query, settle

SNAPSHOTS = Path(__file__).parent / "snapshots"
SIZE = (110, 32)


def _hold_cursors_still(app) -> None:
    """No cursor blinks: a blink timer that fires while the machine is loaded would flip a cell."""
    for widget in app.query("Input, TextArea"):
        widget.cursor_blink = False


async def _compare(app, pilot, name: str, tmp_path: Path) -> None:
    """The screen now, as SVG, against ``snapshots/<name>.svg`` (cursors still, so that it is stable)."""
    _hold_cursors_still(app)
    await pilot.pause()
    svg = app.export_screenshot(title=name)
    path = SNAPSHOTS / f"{name}.svg"
    if os.environ.get("FOONQL_UPDATE_SNAPSHOTS") == "1":
        path.write_text(svg, encoding="utf-8")
        return
    assert path.exists(), f"no snapshot {path.name}: write it with FOONQL_UPDATE_SNAPSHOTS=1"
    if svg != path.read_text(encoding="utf-8"):
        (tmp_path / path.name).write_text(svg, encoding="utf-8")
        raise AssertionError(f"the {name} screen differs from {path.name}; the new one is in {tmp_path}")


async def test_snapshot_of_a_make_in_the_query_tab(app, tmp_path):
    async with app.run_test(size=SIZE) as pilot:
        _hold_cursors_still(app)
        await settle(app, pilot)
        await run_query(app, pilot, '-- the goal of the test recipe\nMAKE "buttered bread" GIVEN kitchen ;')
        await _compare(app, pilot, "query_make", tmp_path)


async def test_snapshot_of_the_analyse_tab(app, tmp_path):
    async with app.run_test(size=SIZE) as pilot:
        _hold_cursors_still(app)
        await settle(app, pilot)
        await pilot.press("alt+3")
        await settle(app, pilot)
        await _compare(app, pilot, "analyse", tmp_path)


async def test_snapshot_of_a_unit_being_annotated(app, tmp_path):
    async with app.run_test(size=SIZE) as pilot:
        _hold_cursors_still(app)
        await settle(app, pilot)
        await pilot.press("alt+4")
        await _fill(app, pilot, source="https://example.org/jam-toast")
        await _build_jam_unit(app, pilot)
        await _fill(app, pilot, obj_label="bred", obj_states="jammed, on [plate]")
        await _compare(app, pilot, "annotate", tmp_path)
