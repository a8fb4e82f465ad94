"""Goal resolution: from what a script writes to the knowledge base's object nodes.

A goal is written as an object literal (``"tomato" (chopped)``) or as a phrase
(``"chopped tomato"``, ``"chopped tomatoes"``). Both are resolved against the
object nodes of the knowledge base by one rule, :meth:`Vocabulary.resolve`:

1. **Candidates.** A literal names its node when its key at the hierarchy level
   is a node's key. Otherwise every node it *matches* is a candidate
   (:func:`matches`: same label, and every state written is among the node's
   states). A phrase matches a node when its words split into the node's label
   and some of its states, each a run of words: a state's label (``chopped``)
   or a state with its related object (``in bowl``). The last word of the label
   may be written in the plural: ``-ies`` for ``-y`` (``strawberries``), ``-es``
   or ``-s`` added (``tomatoes``, ``eggs``), taken only when the singular is
   the node's label. Only runs as long as a known label are tried, and a
   phrase longer than every node's label and states together names nothing:
   a phrase of n words costs O(n) label look-ups, not O(n²).
2. **Preference**, applied in order while more than one candidate is left,
   each filter kept only when some candidate passes it: the node has no state
   beyond those written (an exact match); it is a goal node of its file
   (``ObjectRef.goal``, the file's final product); a unit makes it from an
   object of the same label that did not have a state written (the node
   where the named state comes about: ``chopped tomato`` is the chopped tomato
   on the cutting board, not the one moved to the bowl later); a unit makes it.
3. One candidate left is the goal. None, or several, raise
   :class:`~foonql.errors.UnknownObjectError` listing the nearest known nodes
   (:mod:`difflib` over labels and states) or the candidates left.

>>> from foonql.kb import default_kb
>>> vocabulary = Vocabulary(default_kb().network())
>>> str(vocabulary.resolve_phrase("chopped tomatoes"))
'tomato (chopped, on [cutting board])'
>>> str(vocabulary.resolve_phrase("sandwich"))
'sandwich (contains {bread,jelly,peanut butter}, on [plate])'
"""

from __future__ import annotations

import difflib
import re
from collections import defaultdict
from collections.abc import Iterable, Sequence
from dataclasses import dataclass

from foonql.errors import Span, UnknownObjectError
from foonql.model import FoonNetwork, FunctionalUnit, ObjectNode, State, normalize_label
from foonql.query import ast
from foonql.query.render import render_object

__all__ = ["MAX_SUGGESTIONS", "object_node", "matches", "singulars", "phrase_labels", "Vocabulary"]

MAX_SUGGESTIONS = 6
"""How many nodes an unknown or ambiguous goal lists."""

_WORD = re.compile(r"[^\s]+")


def object_node(literal: ast.ObjectLiteral) -> ObjectNode:
    """The object node an object literal writes (labels normalised, states as a set)."""
    return ObjectNode(literal.label, tuple(State(state.label, frozenset(state.ingredients), state.related)
                                           for state in literal.states))


def matches(pattern: ObjectNode, node: ObjectNode) -> bool:
    """Whether ``node`` is what ``pattern`` describes: same label, every written state present.

    A written state is present when ``node`` has a state of the same label
    holding at least the ingredients written and the related object written.
    A pattern without states matches every node of its label.

    >>> bowl = ObjectNode("bowl", (State("contains", frozenset({"salt", "pepper"})),))
    >>> matches(ObjectNode("bowl"), bowl), matches(ObjectNode("bowl", (State("contains", {"salt"}),)), bowl)
    (True, True)
    >>> matches(ObjectNode("bowl", (State("empty"),)), bowl)
    False
    """
    if pattern.label != node.label:
        return False
    return all(any(_state_matches(wanted, state) for state in node.states) for wanted in pattern.states)


def _state_matches(wanted: State, state: State) -> bool:
    return (wanted.label == state.label and wanted.ingredients <= state.ingredients
            and (wanted.related is None or wanted.related == state.related))


def singulars(word: str) -> tuple[str, ...]:
    """The singulars a plural ``word`` may stand for, by the rule of this module.

    >>> singulars("strawberries"), singulars("tomatoes"), singulars("egg")
    (('strawberry', 'strawberri', 'strawberrie'), ('tomato', 'tomatoe'), ())
    """
    forms = []
    if word.endswith("ies") and len(word) > 3:
        forms.append(word[:-3] + "y")
    if word.endswith("es") and len(word) > 2:
        forms.append(word[:-2])
    if word.endswith("s") and len(word) > 1:
        forms.append(word[:-1])
    return tuple(forms)


@dataclass(frozen=True, slots=True)
class _Candidate:
    node: ObjectNode
    named: frozenset[str]
    """The labels of the states the goal wrote."""


def _spellings(run: Sequence[str]) -> list[str]:
    """The labels a run of words may spell: as written, or with its last word singular."""
    *head, last = run
    return list(dict.fromkeys([" ".join(run)] + [" ".join((*head, single)) for single in singulars(last)]))


def phrase_labels(phrase: str, longest: int = 8) -> set[str]:
    """Every label a goal phrase may name a node by (runs of up to ``longest`` words), to fetch candidates."""
    words = _WORD.findall(normalize_label(phrase))
    return {label for start in range(len(words)) for end in range(start + 1, min(len(words), start + longest) + 1)
            for label in _spellings(words[start:end])}


class Vocabulary:
    """The object nodes of a network, indexed for resolving goals.

    Parameters
    ----------
    network : FoonNetwork or iterable of FunctionalUnit
        The knowledge base's network (``kb.network()``).
    loose : iterable of ObjectNode
        Nodes of the knowledge base that no unit of ``network`` holds (a
        part of the network fetched from a remote endpoint), resolved among too.
    """

    def __init__(self, network: FoonNetwork | Iterable[FunctionalUnit], loose: Iterable[ObjectNode] = ()):
        self.nodes: dict[tuple, ObjectNode] = {}
        self.goals: set[tuple] = set()
        self.producers: dict[tuple, list[FunctionalUnit]] = defaultdict(list)
        for unit in network:
            for ref in (*unit.inputs, *unit.outputs):
                self.nodes.setdefault(ref.node.key(), ref.node)
                if ref.goal:
                    self.goals.add(ref.node.key())
            for node in unit.products():
                self.producers[node.key()].append(unit)
        for node in loose:
            self.nodes.setdefault(node.key(), node)
        self.node_set = frozenset(self.nodes.values())
        self.by_label: dict[str, list[ObjectNode]] = defaultdict(list)
        for node in self.nodes.values():
            self.by_label[node.label].append(node)
        self._keys: dict[int, dict[tuple, ObjectNode]] = {3: self.nodes}
        self._label_words = max((len(label.split(" ")) for label in self.by_label), default=0)
        self._phrase_words = max((len(node.label.split(" ")) + sum(
            len(state.label.split(" ")) + (len(state.related.split(" ")) if state.related else 0)
            for state in node.states) for node in self.nodes.values()), default=0)
        """The most words a label, and a phrase naming a node, can have: longer runs name nothing."""

    def matching(self, pattern: ObjectNode) -> list[ObjectNode]:
        """The nodes that ``pattern`` describes (:func:`matches`), in the order of the network."""
        return [node for node in self.by_label.get(pattern.label, ()) if matches(pattern, node)]

    # -- resolution ------------------------------------------------------------

    def resolve_object(self, pattern: ObjectNode, level: int = 3, *, written: str | None = None,
                       span: Span | None = None, text: str | None = None) -> ObjectNode:
        """The node an object literal names at hierarchy ``level``; see the module's rule.

        Raises
        ------
        UnknownObjectError
            When no node, or more than one, is left; at ``span`` of ``text``.
        """
        exact = self._by_key(level).get(pattern.key(level))
        if exact is not None:
            return exact
        named = frozenset(state.label for state in pattern.states)
        candidates = [_Candidate(node, named) for node in self.matching(pattern)]
        return self._choose(candidates, written or render_object(pattern), span, text)

    def resolve_phrase(self, phrase: str, *, span: Span | None = None,
                       text: str | None = None) -> ObjectNode:
        """The node a phrase (``"chopped tomatoes"``) names; see the module's rule.

        Raises
        ------
        UnknownObjectError
            When no node, or more than one, is left; at ``span`` of ``text``.
        """
        words = _WORD.findall(normalize_label(phrase))
        found: dict[tuple, _Candidate] = {}
        if len(words) > self._phrase_words:  # longer than any node's label and states together
            words = []
        for start in range(len(words)):
            for end in range(start + 1, min(len(words), start + self._label_words) + 1):
                run = words[start:end]
                for label in self._labels_of(run):
                    for node in self.by_label[label]:
                        named = _cover(words[:start], node.states)
                        rest = _cover(words[end:], node.states) if named is not None else None
                        if rest is not None and not named & rest:
                            candidate = _Candidate(node, named | rest)
                            previous = found.get(node.key())
                            if previous is None or len(candidate.named) > len(previous.named):
                                found[node.key()] = candidate
        return self._choose(list(found.values()), phrase, span, text)

    def _labels_of(self, run: Sequence[str]) -> list[str]:
        """The known labels a run of words spells, as written or with its last word singular."""
        return [label for label in _spellings(run) if label in self.by_label]

    def _choose(self, candidates: list[_Candidate], written: str, span: Span | None,
                text: str | None) -> ObjectNode:
        preferences = (
            lambda c: c.named == {state.label for state in c.node.states},
            lambda c: c.node.key() in self.goals,
            lambda c: bool(c.named) and self._introduces(c),
            lambda c: c.node.key() in self.producers,
        )
        for prefer in preferences:
            if len(candidates) <= 1:
                break
            preferred = [candidate for candidate in candidates if prefer(candidate)]
            candidates = preferred or candidates
        if len(candidates) == 1:
            return candidates[0].node
        if candidates:
            names = sorted(render_object(candidate.node) for candidate in candidates)
            raise UnknownObjectError(f"`{written}` is ambiguous: it names {len(names)} object nodes",
                                     span, text, tuple(names[:MAX_SUGGESTIONS]))
        raise UnknownObjectError(f"no object node of the knowledge base is `{written}`", span, text,
                                 self.nearest(written))

    def _introduces(self, candidate: _Candidate) -> bool:
        """Whether a unit makes the node from an object of its label lacking a named state."""
        for unit in self.producers.get(candidate.node.key(), ()):
            before = [node for node in unit.input_nodes if node.label == candidate.node.label]
            if not before or any(not candidate.named <= {s.label for s in node.states} for node in before):
                return True
        return False

    def _by_key(self, level: int) -> dict[tuple, ObjectNode]:
        keys = self._keys.get(level)
        if keys is None:
            keys = self._keys[level] = {}
            for node in self.nodes.values():
                keys.setdefault(node.key(level), node)
        return keys

    # -- suggestions -------------------------------------------------------------

    def nearest(self, written: str, count: int = MAX_SUGGESTIONS) -> tuple[str, ...]:
        """The object nodes nearest to ``written``, in FoonQL notation (they paste back).

        First the nodes whose label shares a word with ``written`` (goal
        nodes, then nodes with fewer states, first), then those whose label,
        or states and label, read most like it (:func:`difflib.get_close_matches`).
        """
        target = normalize_label(written)
        words = set(_WORD.findall(target))
        words.update(single for word in list(words) for single in singulars(word))
        sharing = sorted((node for label, nodes in self.by_label.items() if words & set(label.split(" "))
                          for node in nodes),
                         key=lambda node: (node.key() not in self.goals, len(node.states), str(node)))
        forms: dict[str, list[ObjectNode]] = defaultdict(list)
        for node in self.nodes.values():
            forms[node.label].append(node)
            forms[" ".join((*(state.label for state in node.states), node.label))].append(node)
            forms[str(node)].append(node)
        close = difflib.get_close_matches(target, list(forms), n=count, cutoff=0.6)
        similar = (node for form in close for node in sorted(forms[form], key=lambda node: len(node.states)))
        names = dict.fromkeys(render_object(node) for node in (*sharing[:count], *similar))
        return tuple(list(names)[:count])


def _cover(words: Sequence[str], states: Sequence[State]) -> frozenset[str] | None:
    """The state labels that ``words`` spell as consecutive runs, each a distinct state, or None."""
    if not words:
        return frozenset()
    for state in states:
        forms = [state.label.split(" ")]
        if state.related:
            forms.append([*state.label.split(" "), *state.related.split(" ")])
        for form in forms:
            if list(words[:len(form)]) == form:
                rest = _cover(words[len(form):], [other for other in states if other is not state])
                if rest is not None:
                    return rest | {state.label}
    return None
