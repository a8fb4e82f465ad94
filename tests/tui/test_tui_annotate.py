"""The Annotate tab: building units with completion and checks, undo, saving and merging."""

from __future__ import annotations

from tests.tui.tui_support import SIZE, settle
from textual.widgets import Checkbox, Input, Static

from foonql.formats import read_foon
from foonql.tui._annotation import AnnotationDraft, LabelVocabulary, object_ref, parse_states
from foonql.tui.widgets import Annotator


def _text(app, selector: str) -> str:
    return app.query_one(selector, Static).content.plain


async def _fill(app, pilot, **fields: str) -> None:
    """Set form fields (each posts Input.Changed, as typing does)."""
    for name, value in fields.items():
        field = app.query_one(f"#{name.replace('_', '-')}", Input)
        field.focus()
        field.value = value
    await pilot.pause()


async def _open(app, pilot) -> Annotator:
    await settle(app, pilot)
    app.action_show_tab("annotate")
    await pilot.pause()
    return app.query_one(Annotator)


async def _build_jam_unit(app, pilot) -> None:
    await _fill(app, pilot, obj_label="bread", obj_states="toasted, on [plate]")
    await pilot.press("ctrl+n")
    await _fill(app, pilot, obj_label="spoon", obj_ingredients="jam")
    app.query_one("#obj-moving", Checkbox).value = True
    await pilot.press("ctrl+n")
    await _fill(app, pilot, motion_label="spread", motion_start="0:10", motion_end="0:20")
    await pilot.press("ctrl+t")


async def test_labels_complete_from_the_vocabulary_and_unknown_ones_are_flagged(app):
    async with app.run_test(size=SIZE) as pilot:
        await _open(app, pilot)
        app.query_one("#obj-label", Input).focus()
        await pilot.press(*"toa")
        await pilot.pause()
        await pilot.press("right")
        assert app.query_one("#obj-label", Input).value == "toaster"
        await _fill(app, pilot, obj_states="toasted, buter")
        await pilot.pause()
        assert _text(app, "#obj-states-note") == "new state 'buter' (nearest known: buttered)"
        assert app.query_one("#obj-states-note").display
        await _fill(app, pilot, motion_label="spred")
        assert _text(app, "#motion-label-note") == "new motion 'spred' (nearest known: spread)"


async def test_a_unit_without_an_output_is_refused_then_finished_and_undone(app):
    async with app.run_test(size=SIZE) as pilot:
        annotator = await _open(app, pilot)
        await _build_jam_unit(app, pilot)
        await pilot.press("ctrl+f")
        assert _text(app, "#annotate-status") == "refused: a functional unit needs at least one output"
        assert not annotator.draft.units
        await _fill(app, pilot, obj_label="bread", obj_states="toasted, jammed, on [plate]")
        app.query_one("#obj-goal", Checkbox).value = True
        await pilot.press("ctrl+o", "ctrl+f")
        assert [str(unit) for unit in annotator.draft.units] == [
            "bread (toasted, on [plate]), spoon (contains {jam}) -[spread]-> bread (toasted, jammed, on [plate])"]
        assert "\nM\tspread\t0:10\t0:20\nO\tbread\t0\t!\n" in app.query_one("#annotate-text", Static).content.plain
        assert "new object 'spoon'" in _text(app, "#annotate-checks")
        assert "new state 'jammed'" in _text(app, "#annotate-checks")
        await pilot.press("ctrl+z")
        assert not annotator.draft.units and len(annotator.draft.outputs) == 1


async def test_save_writes_the_foon_file_and_merges_it(app, kb, tmp_path):
    async with app.run_test(size=SIZE) as pilot:
        annotator = await _open(app, pilot)
        await _fill(app, pilot, source="https://example.org/jam-toast")
        await _build_jam_unit(app, pilot)
        await _fill(app, pilot, obj_label="bread", obj_states="jammed, on [plate]")
        await pilot.press("ctrl+o", "ctrl+f")
        await _fill(app, pilot, save_path="jam_toast.txt")
        await pilot.press("ctrl+s")
        await settle(app, pilot)
        assert _text(app, "#annotate-status").startswith(f"saved {tmp_path / 'jam_toast.txt'} and merged it: 1 new unit, ")
        subgraph = read_foon(tmp_path / "jam_toast.txt")
        assert subgraph.videos == ("https://example.org/jam-toast",)
        assert str(subgraph.units[0].motion) == "spread" and subgraph.units[0].motion.start == "0:10"
        assert kb.unit_count() == 5 and "jam_toast.txt" in kb.source_files()
        assert not annotator.draft.units and not annotator.draft.can_undo
        assert "motions (3)" in [str(node.label) for node in app.query_one("#browse-list").root.children]
        assert "jam" in annotator.vocabulary.objects


async def test_save_refuses_an_empty_draft_a_unit_in_progress_and_an_existing_file(app, kb, tmp_path):
    (tmp_path / "taken.txt").write_text("//\n")
    async with app.run_test(size=SIZE) as pilot:
        await _open(app, pilot)
        await _fill(app, pilot, save_path="taken.txt")
        for build, refusal in ((None, "nothing to save: finish a functional unit first"),
                               (_build_jam_unit, "finish (or undo) the unit being built before saving"),
                               ("output", f"{tmp_path / 'taken.txt'} exists already; choose another file name")):
            if build == "output":
                await _fill(app, pilot, obj_label="bread", obj_states="jammed")
                await pilot.press("ctrl+o", "ctrl+f")
            elif build is not None:
                await build(app, pilot)
            await pilot.press("ctrl+s")
            await settle(app, pilot)
            assert _text(app, "#annotate-status") == refusal
        assert kb.unit_count() == 4 and (tmp_path / "taken.txt").read_text() == "//\n"


def test_the_draft_text_is_foon_text_and_its_checks_point_into_it():
    draft = AnnotationDraft()
    draft.add_input(object_ref("egg", "whole", moving=True))
    draft.set_motion("crack", "0:01", "0:0x")
    vocabulary = LabelVocabulary(objects=("egg",), states=("whole", "cracked"), motions=("crack",))
    assert draft.text("video") == "# Source:\tvideo\n//\nO\tegg\t1\nS\twhole\nM\tcrack\t0:01\t0:0x\n//"
    assert draft.problems(vocabulary, "video") == []
    draft.add_output(object_ref("egg", "craked {shell}"))
    assert draft.problems(vocabulary, "video") == [
        "new object 'shell'", "new state 'craked' (nearest known: cracked)",
        "draft:5: unusual time '0:0x' (expected m:ss, m:ss:cc or Assumed)",
    ]


def test_states_are_written_as_in_foon_and_broken_ones_are_refused():
    assert [str(s) for s in parse_states(" in [ bowl ] , contains {salt, ,oil}")] == ["in [bowl]", "contains {oil,salt}"]
    ref = object_ref("Tomato", "chopped", ingredients="salt", container="bowl", moving=False)
    assert str(ref.node) == "tomato (chopped, contains {salt}, in [bowl])" and ref.moving is False
    for broken in ("in [bowl", "a {b} c"):
        try:
            parse_states(broken)
        except ValueError as error:
            assert "cannot read the states" in str(error)
        else:
            raise AssertionError(f"{broken!r} was read")


async def test_compact_checkboxes_show_whether_they_are_checked(app):
    async with app.run_test(size=SIZE) as pilot:
        await _open(app, pilot)
        goal = app.query_one("#obj-goal", Checkbox)
        assert goal.render().plain.startswith("[ ]")
        goal.focus()
        await pilot.press("space")
        assert goal.value and goal.render().plain.startswith("[x]")
        await pilot.press("space")
        assert not goal.value and goal.render().plain.startswith("[ ]")
