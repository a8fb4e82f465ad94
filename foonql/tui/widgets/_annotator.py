"""The Annotate tab: a form that builds the functional units of a new video, with live checks."""

from __future__ import annotations

from pathlib import Path

from rich.text import Text
from textual.app import ComposeResult
from textual.binding import Binding
from textual.containers import Horizontal, Vertical, VerticalScroll
from textual.message import Message
from textual.suggester import Suggester, SuggestFromList
from textual.widgets import Button, Input, Label, Static

from foonql import MergeReport
from foonql.errors import FoonqlError
from foonql.tui.widgets._checkbox import StateCheckbox
from foonql.tui._annotation import (
    AnnotationDraft,
    LabelVocabulary,
    object_ref,
    parse_states,
)
from foonql.wording import counted

__all__ = ["Annotator", "LastItemSuggester"]


class LastItemSuggester(Suggester):
    """Completes the last item of a comma-separated list from ``words`` (most likely first)."""

    def __init__(self, words: tuple[str, ...]) -> None:
        super().__init__(use_cache=True, case_sensitive=False)
        self.words = words

    async def get_suggestion(self, value: str) -> str | None:
        head, comma, last = value.rpartition(",")
        stem = last.lstrip()
        if not stem:
            return None
        match = next((word for word in self.words if word.startswith(stem)), None)
        return None if match is None else f"{head}{comma}{last[:len(last) - len(stem)]}{match}"


_FORM = (
    ("obj-label", "label", "tomato"),
    ("obj-states", "states", "chopped, on [cutting board], seasoned {salt}"),
    ("obj-ingredients", "ingredients", "salt, pepper  (a state contains {...})"),
    ("obj-container", "container", "bowl  (a state in [...])"),
)
"""The object fields: id, name shown, placeholder."""


def _field(name: str, title: str, placeholder: str) -> ComposeResult:
    """A named one-line input."""
    with Horizontal(classes="form-row"):
        yield Label(title, classes="field-name")
        yield Input(placeholder=placeholder, id=name, compact=True)


class Annotator(Vertical):
    """Build units object by object: inputs, a motion with its times, outputs; then finish the unit.

    Every change goes into an :class:`~foonql.tui._annotation.AnnotationDraft` and can be
    undone until the draft is saved. The FOON text so far and its checks are shown
    beside the form. Saving posts :class:`Annotator.SaveRequested`; the app writes and
    merges the file, then calls :meth:`saved`.
    """

    BINDINGS = [
        Binding("ctrl+n", "add('input')", "Add input"),
        Binding("ctrl+o", "add('output')", "Add output"),
        Binding("ctrl+t", "set_motion", "Set motion"),
        Binding("ctrl+f", "finish", "Finish unit"),
        Binding("ctrl+z", "undo", "Undo"),
        Binding("ctrl+s", "save", "Save & merge"),
    ]

    class SaveRequested(Message):
        """``annotator`` asks to save ``draft`` as the FOON text file ``path`` (video ``source``) and merge it."""

        def __init__(self, annotator: Annotator, draft: AnnotationDraft, path: Path, source: str) -> None:
            super().__init__()
            self.annotator = annotator
            self.draft = draft
            self.path = path
            self.source = source

        @property
        def control(self) -> Annotator:
            return self.annotator

    def __init__(self, *, id: str | None = None) -> None:
        super().__init__(id=id)
        self.draft = AnnotationDraft()
        self.vocabulary = LabelVocabulary()

    def compose(self) -> ComposeResult:
        with Horizontal():
            with VerticalScroll(id="annotate-form"):
                yield Label("Video annotated", classes="pane-title")
                yield from _field("source", "source", "the video's address")
                yield Label("Object (an input or an output of the unit)", classes="pane-title")
                for name, title, placeholder in _FORM:
                    yield from _field(name, title, placeholder)
                    yield Static("", id=f"{name}-note", classes="note")
                with Horizontal(classes="form-row"):
                    yield StateCheckbox("moved by the hand (motion identifier 1)", id="obj-moving", compact=True)
                    yield StateCheckbox("goal", id="obj-goal", compact=True)
                with Horizontal(classes="form-row"):
                    yield Button("Add input ^n", id="add-input", compact=True)
                    yield Button("Add output ^o", id="add-output", compact=True)
                yield Label("Motion", classes="pane-title")
                yield from _field("motion-label", "motion", "chop")
                yield Static("", id="motion-label-note", classes="note")
                with Horizontal(classes="form-row"):
                    yield Label("start", classes="field-name")
                    yield Input(placeholder="m:ss", id="motion-start", classes="time", compact=True)
                    yield Label("end", classes="field-name")
                    yield Input(placeholder="m:ss", id="motion-end", classes="time", compact=True)
                with Horizontal(classes="form-row"):
                    yield Button("Set motion ^t", id="set-motion", compact=True)
                    yield Button("Finish unit ^f", id="finish", variant="primary", compact=True)
                    yield Button("Undo ^z", id="undo", compact=True)
                yield Label("Save", classes="pane-title")
                yield from _field("save-path", "file", "new_recipe.txt")
                yield Button("Save & merge ^s", id="save", variant="success", compact=True)
                yield Static("", id="annotate-status")
            with Vertical(id="annotate-preview"):
                yield Label("FOON text so far", classes="pane-title")
                with VerticalScroll(id="annotate-text-scroll"):
                    yield Static("", id="annotate-text")
                yield Label("Checks", classes="pane-title")
                with VerticalScroll(id="annotate-checks-scroll"):
                    yield Static("", id="annotate-checks")

    def on_mount(self) -> None:
        self._refresh()

    def show_vocabulary(self, vocabulary: LabelVocabulary) -> None:
        """Complete and check labels against ``vocabulary``."""
        self.vocabulary = vocabulary
        objects = SuggestFromList(vocabulary.objects, case_sensitive=False)
        for name in ("obj-label", "obj-container"):
            self.query_one(f"#{name}", Input).suggester = objects
        self.query_one("#obj-states", Input).suggester = LastItemSuggester(vocabulary.states)
        self.query_one("#obj-ingredients", Input).suggester = LastItemSuggester(vocabulary.objects)
        self.query_one("#motion-label", Input).suggester = SuggestFromList(vocabulary.motions,
                                                                           case_sensitive=False)
        self._refresh()

    # --- checks as you type ------------------------------------------------------

    def on_input_changed(self, event: Input.Changed) -> None:
        name = event.input.id
        value = event.value
        note = None
        if name in ("obj-label", "obj-container"):
            note = self.vocabulary.check("object", value)
        elif name == "obj-ingredients":
            note = "; ".join(filter(None, (self.vocabulary.check("object", item) for item in value.split(","))))
        elif name == "obj-states":
            try:
                states = parse_states(value)
            except FoonqlError as error:
                note = str(error)
            else:
                note = "; ".join(filter(None, (self.vocabulary.check("state", s.label) for s in states)))
        elif name == "motion-label":
            note = self.vocabulary.check("motion", value)
        elif name == "source":
            self._refresh()
            return
        else:
            return
        widget = self.query_one(f"#{name}-note", Static)
        widget.update(Text(note or ""))
        widget.set_class(bool(note), "-shown")

    # --- actions -------------------------------------------------------------------

    def _value(self, name: str) -> str:
        return self.query_one(f"#{name}", Input).value

    def action_add(self, side: str) -> None:
        """Add the object of the form to the inputs or outputs of the unit being built."""
        try:
            ref = object_ref(self._value("obj-label"), self._value("obj-states"), self._value("obj-ingredients"),
                             self._value("obj-container"), self.query_one("#obj-moving", StateCheckbox).value,
                             self.query_one("#obj-goal", StateCheckbox).value)
        except FoonqlError as error:
            self.report(str(error), error=True)
            return
        (self.draft.add_input if side == "input" else self.draft.add_output)(ref)
        for name, *_ in _FORM:
            self.query_one(f"#{name}", Input).value = ""
        for name in ("obj-moving", "obj-goal"):
            self.query_one(f"#{name}", StateCheckbox).value = False
        self.query_one("#obj-label", Input).focus()
        self.report(f"added {side} {ref.node}")

    def action_set_motion(self) -> None:
        try:
            self.draft.set_motion(self._value("motion-label"), self._value("motion-start"), self._value("motion-end"))
        except FoonqlError as error:
            self.report(str(error), error=True)
            return
        motion = self.draft.motion
        times = " - ".join(time for time in (motion.start, motion.end) if time)
        self.report(f"motion set: {motion.motion_type} {times}".rstrip())

    def action_finish(self) -> None:
        """Close the unit being built (refused without inputs, motion or outputs)."""
        try:
            unit = self.draft.finish_unit()
        except FoonqlError as error:
            self.report(f"refused: {error}", error=True)
            return
        for name in ("motion-label", "motion-start", "motion-end"):
            self.query_one(f"#{name}", Input).value = ""
        self.report(f"unit {len(self.draft.units)} finished: {unit}")

    def action_undo(self) -> None:
        self.report("undone" if self.draft.undo() else "nothing to undo", error=False)

    def action_save(self) -> None:
        text = self._value("save-path").strip()
        if not text:
            self.report("name the FOON text file to save to (new_recipe.txt)", error=True)
            self.query_one("#save-path", Input).focus()
            return
        self.post_message(self.SaveRequested(self, self.draft, Path(text), self._value("source")))

    def on_button_pressed(self, event: Button.Pressed) -> None:
        event.stop()
        actions = {"add-input": lambda: self.action_add("input"), "add-output": lambda: self.action_add("output"),
                   "set-motion": self.action_set_motion, "finish": self.action_finish,
                   "undo": self.action_undo, "save": self.action_save}
        actions[event.button.id]()

    # --- results from the app ----------------------------------------------------

    def saved(self, path: Path, report: MergeReport) -> None:
        """The draft was written to ``path`` and merged: start a new one."""
        self.draft = AnnotationDraft()
        self.query_one("#save-path", Input).value = ""
        self.report(f"saved {path} and merged it: {counted(report.units_added, 'new unit')}, "
                    f"{report.units_known} already known, {counted(report.nodes_added, 'new object node')}")

    def report(self, message: str, error: bool = False) -> None:
        """Say what the last action did, and show the draft as it is now."""
        self.query_one("#annotate-status", Static).update(Text(message, style="bold red" if error else "green"))
        self._refresh()

    def _refresh(self) -> None:
        source = self._value("source")
        count = len(self.draft.units)
        building = " + 1 being built" if self.draft.pending else ""
        self.query_one("#annotate-text", Static).update(Text(self.draft.text(source), tab_size=4))
        self.query_one("#annotate-preview .pane-title", Label).update(
            f"FOON text so far: {count} unit{'s' * (count != 1)}{building}")
        problems = self.draft.problems(self.vocabulary, source)
        self.query_one("#annotate-checks", Static).update(
            Text("\n".join(problems), style="yellow") if problems else Text("no problems", style="green"))
