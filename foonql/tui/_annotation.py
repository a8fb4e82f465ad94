"""What the Annotate tab edits: the functional units of a new video, checked, undoable, saved and merged.

:class:`AnnotationDraft` holds the finished units and the unit being built;
every change can be undone until the draft is saved. :class:`LabelVocabulary`
knows the knowledge base's labels, to complete and check new ones. Saving
writes a FOON text file (:func:`foonql.formats.write_foon`) and merges it
with :func:`foonql.kb.load`, which reads the file back, so what is merged is
exactly what was written.
"""

from __future__ import annotations

import difflib
import os
import re
from collections import Counter
from dataclasses import dataclass, field, replace
from pathlib import Path

from foonql import (
    FoonNetwork,
    FunctionalUnit,
    KnowledgeBase,
    MergeReport,
    MotionNode,
    ObjectNode,
    ObjectRef,
    State,
    Subgraph,
    generate_foon,
    load,
    normalize_label,
    validate_foon,
    write_foon,
)
from foonql import parse_states as read_states
from foonql.errors import FoonqlError, FoonValueError

__all__ = ["LABEL_KINDS", "LabelVocabulary", "AnnotationDraft", "parse_states", "object_ref", "save_draft"]

LABEL_KINDS = ("object", "state", "motion")
_EMPTY_ITEMS = re.compile(r"(?<=[{,])\s*,|,\s*(?=})")
_PENDING_MOTION = "(motion?)"


@dataclass(frozen=True, slots=True, eq=False)
class LabelVocabulary:
    """The object, state and motion labels of a network, most used first."""

    objects: tuple[str, ...] = ()
    states: tuple[str, ...] = ()
    motions: tuple[str, ...] = ()

    @classmethod
    def of_network(cls, network: FoonNetwork) -> LabelVocabulary:
        """The labels of ``network``; ingredients and related objects count as objects."""
        counts: dict[str, Counter] = {kind: Counter() for kind in LABEL_KINDS}
        for unit in network:
            counts["motion"][unit.motion.motion_type] += 1
            for node in (*unit.input_nodes, *unit.output_nodes):
                counts["object"][node.label] += 1
                for state in node.states:
                    counts["state"][state.label] += 1
                    counts["object"].update((*state.ingredients, *filter(None, [state.related])))
        ordered = {kind: tuple(label for label, _ in sorted(c.items(), key=lambda i: (-i[1], i[0])))
                   for kind, c in counts.items()}
        return cls(ordered["object"], ordered["state"], ordered["motion"])

    def labels(self, kind: str) -> tuple[str, ...]:
        """The known labels of ``kind`` (``"object"``, ``"state"`` or ``"motion"``)."""
        return {"object": self.objects, "state": self.states, "motion": self.motions}[kind]

    def check(self, kind: str, label: str) -> str | None:
        """None for a known (or empty) label, else a note naming the nearest known ones.

        >>> LabelVocabulary(objects=("tomato", "potato")).check("object", "tomatoe")
        "new object 'tomatoe' (nearest known: tomato, potato)"
        """
        label = normalize_label(label)
        known = self.labels(kind)
        if not label or label in known:
            return None
        nearest = difflib.get_close_matches(label, known, n=3, cutoff=0.6)
        return f"new {kind} {label!r}" + (f" (nearest known: {', '.join(nearest)})" if nearest else "")


def parse_states(text: str) -> tuple[State, ...]:
    """States in FoonQL's object notation, comma-separated: ``chopped, in [bowl], contains {salt, oil}``.

    The notation of an object's parentheses in FoonQL (:func:`foonql.parse_states`): a label
    may be several bare words, a label with other characters is quoted; FOON's empty
    ingredient entries (``{,salt}``) are dropped.

    >>> [str(state) for state in parse_states("sliced, on [cutting board], seasoned {salt,pepper}")]
    ['sliced', 'on [cutting board]', 'seasoned {pepper,salt}']
    """
    try:
        literals = read_states(_EMPTY_ITEMS.sub("", text), "states")
    except FoonqlError as error:
        raise FoonValueError(f"cannot read the states from {text.strip()!r}: {error.message}") from None
    return tuple(State(literal.label, frozenset(literal.ingredients), literal.related) for literal in literals)


def object_ref(label: str, states: str = "", ingredients: str = "", container: str = "",
               moving: bool | None = None, goal: bool = False) -> ObjectRef:
    """An object node as the form gives it: ``ingredients`` become ``contains {...}``, ``container`` ``in [...]``."""
    if not normalize_label(label):
        raise FoonValueError("an object needs a label")
    parsed = list(parse_states(states))
    if ingredients.strip():
        parsed.append(State("contains", frozenset(ingredients.split(","))))
    if container.strip():
        parsed.append(State("in", related=container))
    return ObjectRef(ObjectNode(label, tuple(parsed)), moving, goal)


@dataclass(frozen=True, slots=True)
class _Draft:
    """One state of the draft: finished units and the unit being built."""

    units: tuple[FunctionalUnit, ...] = ()
    inputs: tuple[ObjectRef, ...] = ()
    motion: MotionNode | None = None
    outputs: tuple[ObjectRef, ...] = ()


@dataclass(slots=True)
class AnnotationDraft:
    """The functional units of one new video, built unit by unit; every change undoable until saved.

    >>> draft = AnnotationDraft()
    >>> draft.add_input(object_ref("egg", "whole", moving=True))
    >>> draft.set_motion("crack", "0:01", "0:03")
    >>> draft.finish_unit()
    Traceback (most recent call last):
    ...
    foonql.errors.FoonValueError: a functional unit needs at least one output
    >>> draft.add_output(object_ref("egg", "cracked", goal=True))
    >>> str(draft.finish_unit()), draft.undo(), len(draft.units)
    ('egg (whole) -[crack]-> egg (cracked)', True, 0)
    """

    _state: _Draft = field(default_factory=_Draft)
    _history: list[_Draft] = field(default_factory=list)

    def _change(self, **changes) -> None:
        self._history.append(self._state)
        self._state = replace(self._state, **changes)

    @property
    def units(self) -> tuple[FunctionalUnit, ...]:
        return self._state.units

    @property
    def inputs(self) -> tuple[ObjectRef, ...]:
        return self._state.inputs

    @property
    def outputs(self) -> tuple[ObjectRef, ...]:
        return self._state.outputs

    @property
    def motion(self) -> MotionNode | None:
        return self._state.motion

    @property
    def can_undo(self) -> bool:
        return bool(self._history)

    @property
    def pending(self) -> bool:
        """True while the unit being built has anything in it."""
        state = self._state
        return bool(state.inputs or state.outputs or state.motion)

    def add_input(self, ref: ObjectRef) -> None:
        self._change(inputs=(*self._state.inputs, ref))

    def add_output(self, ref: ObjectRef) -> None:
        self._change(outputs=(*self._state.outputs, ref))

    def set_motion(self, label: str, start: str = "", end: str = "") -> None:
        """Set the motion of the unit being built; empty times are left out."""
        if not normalize_label(label):
            raise FoonValueError("a motion needs a label")
        self._change(motion=MotionNode(label, start.strip() or None, end.strip() or None))

    def finish_unit(self) -> FunctionalUnit:
        """Close the unit being built; refuse one without inputs, motion or outputs."""
        state = self._state
        if not state.inputs:
            raise FoonValueError("a functional unit needs at least one input")
        if state.motion is None:
            raise FoonValueError("a functional unit needs a motion")
        if not state.outputs:
            raise FoonValueError("a functional unit needs at least one output")
        unit = FunctionalUnit(state.inputs, state.motion, state.outputs)
        self._change(units=(*state.units, unit), inputs=(), motion=None, outputs=())
        return unit

    def undo(self) -> bool:
        """Take back the last change; False when there is none."""
        if not self._history:
            return False
        self._state = self._history.pop()
        return True

    def subgraph(self, name: str, source: str = "") -> Subgraph:
        """The finished units as the subgraph of file ``name``, from video ``source``."""
        return Subgraph(name, self.units, (source.strip(),) if source.strip() else ())

    def _building(self) -> FunctionalUnit | None:
        """The unit being built, a placeholder standing for its motion until it has one."""
        state = self._state
        if not self.pending:
            return None
        return FunctionalUnit(state.inputs, state.motion or MotionNode(_PENDING_MOTION), state.outputs)

    def _lines(self, source: str, building: bool) -> list[str]:
        unit = self._building() if building else None
        subgraph = self.subgraph("draft", source)
        return list(generate_foon(replace(subgraph, units=(*subgraph.units, *filter(None, [unit])))))

    def text(self, source: str = "") -> str:
        """The FOON text of the finished units and of the unit being built, as it would be saved."""
        return "\n".join(self._lines(source, building=True))

    def problems(self, vocabulary: LabelVocabulary, source: str = "") -> list[str]:
        """New labels (with the nearest known ones), then what the FOON text checks say.

        The text checks (:func:`~foonql.formats.validate_foon`) read :meth:`text`, so
        their line numbers are those of the text shown; the unit being built is
        checked there once it has a motion and an output.
        """
        building = self._building()
        units = [*self.units, *filter(None, [building])]
        nodes = [node for unit in units for node in (*unit.input_nodes, *unit.output_nodes)]
        checks = [("object", label) for node in nodes
                  for label in (node.label, *node.ingredients, *(s.related for s in node.states if s.related))]
        checks += [("state", state.label) for node in nodes for state in node.states]
        checks += [("motion", unit.motion.motion_type) for unit in units if unit is not building
                   or self.motion is not None]
        notes = dict.fromkeys(vocabulary.check(kind, label) for kind, label in checks)
        complete = self.motion is not None and bool(self.outputs)
        errors, warnings = validate_foon(self._lines(source, building=complete), "draft")
        notes.update(dict.fromkeys(map(str, (*errors, *warnings))))
        notes.pop(None, None)
        return list(notes)


def save_draft(kb: KnowledgeBase, draft: AnnotationDraft, path: str | os.PathLike,
               source: str = "") -> MergeReport:
    """Write the draft's finished units to the FOON text file ``path`` and merge that file into ``kb``.

    Refuses a draft with a unit still being built, an empty draft, and an
    existing file (nothing is overwritten).
    """
    path = Path(path)
    if draft.pending:
        raise FoonValueError("finish (or undo) the unit being built before saving")
    if not draft.units:
        raise FoonValueError("nothing to save: finish a functional unit first")
    if path.suffix.lower() != ".txt":
        raise FoonValueError(f"a FOON text file ends in .txt, not {path.name!r}")
    if path.exists():
        raise FoonValueError(f"{path} exists already; choose another file name")
    write_foon(draft.subgraph(path.name, source), path)
    return load(kb, [path], show_progress=False)
