"""Candidate duplicate object and motion labels, each with its evidence and a score.

Rules, each giving a pair of labels a piece of evidence with a score
(docs/normalize.md, "How duplicates are scored"):

========== ===== ==============================================================
rule       score evidence
========== ===== ==============================================================
lemma      0.95  the same WordNet lemma, word by word (``tomatoes``, ``tomato``)
stem       0.85  the same Snowball stems, spaces and hyphens ignored
                 (``corn flour``, ``cornflour``; ``sliced``, ``slice``)
synonym    0.85  a shared WordNet synset of a food, artefact, plant, substance
                 or animal sense (``cilantro``, ``coriander``); 0.6 for motions,
                 whose verb senses are broad (``mix``, ``blend``)
wu-palmer  0.5-  Wu-Palmer similarity of two senses of the same lexicographer
           0.8   file (food, artefact, ...) of at least ``wup_threshold``,
                 scaled from 0.5 at the threshold to 0.8 at 1
spelling   0.7   one letter apart (one deletion from each, labels of 6 letters
                 or more): a typing slip (``cinammon``, ``cinnamon``)
word order 0.6   the same stems in another order (``egg white and yolk``)
========== ===== ==============================================================

A pair's score is its best evidence's score. The canonical label of a pair
is the more frequent one (ties: the one that is its own lemma, the shorter,
the first alphabetically), so proposals never form cycles. Without WordNet
only the stem, spelling and word-order rules run, and the report says so.
"""

from __future__ import annotations

import re
from collections import Counter, defaultdict
from collections.abc import Iterable, Iterator
from dataclasses import dataclass, field
from functools import lru_cache
from itertools import combinations

from foonql.normalize.aliases import alias_line
from foonql.normalize.index import MOTION, OBJECT, LabelIndex
from foonql.normalize.wordnet import NOUN, VERB, LabelSenses, Sense, WordNet

__all__ = [
    "SENSE_LEXNAMES",
    "Evidence",
    "Proposal",
    "DuplicateReport",
    "label_stems",
    "wu_palmer",
    "find_duplicates",
    "generate_proposals",
]

#: The lexicographer files whose senses count as evidence: nouns for objects (synonyms and
#: Wu-Palmer), verbs of physical manipulation for motions (synonyms).
SENSE_LEXNAMES = {
    OBJECT: frozenset({"noun.food", "noun.artifact", "noun.plant", "noun.substance", "noun.animal"}),
    MOTION: frozenset({"verb.contact", "verb.change", "verb.motion", "verb.creation", "verb.consumption"}),
}
_SCORES = {"lemma": 0.95, "stem": 0.85, "synonym": 0.85, "motion synonym": 0.6, "spelling": 0.7,
           "known spelling": 0.5, "word order": 0.6}
_WORDS = re.compile(r"[^\W_]+")
_MIN_SPELLING = 6


@dataclass(frozen=True, slots=True)
class Evidence:
    """Why two labels may be one: the rule, its score, and a sentence a person can check."""

    rule: str
    score: float
    detail: str


@dataclass(frozen=True, slots=True)
class Proposal:
    """A proposed alias: ``alias`` would become ``canonical`` (labels of ``kind``), with the evidence."""

    kind: str
    alias: str
    canonical: str
    score: float
    evidence: tuple[Evidence, ...]
    alias_count: int
    canonical_count: int


@dataclass(frozen=True, slots=True)
class DuplicateReport:
    """The proposals, best first, and whether WordNet was used (``wordnet_note`` says why not)."""

    proposals: tuple[Proposal, ...]
    wordnet_used: bool
    wordnet_note: str
    label_counts: dict[str, int] = field(default_factory=dict)


@lru_cache(maxsize=1)
def _stemmer():
    from nltk.stem.snowball import SnowballStemmer

    return SnowballStemmer("english")


@lru_cache(maxsize=65536)
def label_stems(label: str) -> tuple[str, ...]:
    """The Snowball stems of the words of ``label`` (split at spaces, hyphens and punctuation).

    >>> label_stems("Sliced tomatoes"), label_stems("pick-and-place")
    (('slice', 'tomato'), ('pick', 'and', 'place'))
    """
    stemmer = _stemmer()
    return tuple(stemmer.stem(word) for word in _WORDS.findall(label.casefold()))


def wu_palmer(first: dict[str, tuple[int, int]], second: dict[str, tuple[int, int]]) -> tuple[float, str]:
    """The Wu-Palmer similarity of two senses given their hypernyms, and the subsumer used.

    ``first`` and ``second`` map each hypernym of a sense (itself included)
    to ``(distance, depth)`` as :class:`~foonql.normalize.wordnet.Sense`
    holds them. Over the common hypernyms ``c``, the best of
    ``2 depth(c) / (distance_1(c) + distance_2(c) + 2 depth(c))``: nltk's
    ``wup_similarity`` with the subsumer that gives the highest value.
    Returns ``(0.0, "")`` when they share no hypernym.

    >>> wu_palmer({"a": (1, 3), "b": (0, 4)}, {"a": (0, 3)})
    (0.8571428571428571, 'a')
    """
    best, subsumer = 0.0, ""
    for name in first.keys() & second.keys():
        depth = first[name][1]
        value = 2 * depth / (first[name][0] + second[name][0] + 2 * depth)
        if value > best or (value == best and name < subsumer):
            best, subsumer = value, name
    return best, subsumer


class _Pairs:
    """The evidence found so far, per unordered pair of labels."""

    def __init__(self) -> None:
        self.evidence: dict[frozenset, dict[str, Evidence]] = defaultdict(dict)

    def add(self, first: str, second: str, evidence: Evidence) -> None:
        if first == second:
            return
        found = self.evidence[frozenset((first, second))]
        if evidence.rule not in found or found[evidence.rule].score < evidence.score:
            found[evidence.rule] = evidence

    def add_groups(self, groups: dict, rule: str, describe) -> None:
        """Evidence for every pair of labels that share a key of ``groups`` (key -> labels)."""
        for key, labels in groups.items():
            for first, second in combinations(sorted(set(labels)), 2):
                self.add(first, second, Evidence(rule, _SCORES[rule], describe(key, first, second)))


def _spelling_variants(label: str) -> set[str]:
    return {label[:position] + label[position + 1:] for position in range(len(label))} | {label}


def _text_rules(pairs: _Pairs, labels: list[str]) -> None:
    """The rules that need no WordNet: stems, spelling, word order."""
    joined = defaultdict(list)
    ordered = defaultdict(list)
    variants = defaultdict(list)
    for label in labels:
        stems = label_stems(label)
        if not stems:
            continue
        joined["".join(stems)].append(label)
        ordered[tuple(sorted(stems))].append(label)
        if len(label) >= _MIN_SPELLING:
            for variant in _spelling_variants(label):
                variants[variant].append(label)
    pairs.add_groups(joined, "stem", lambda key, a, b: f"same stems {'+'.join(label_stems(a))} "
                                                       f"and {'+'.join(label_stems(b))} (Snowball)")
    pairs.add_groups(ordered, "word order", lambda key, a, b: f"the same stems {', '.join(key)} in another order")
    pairs.add_groups(variants, "spelling", lambda key, a, b: f"one letter apart: both read {key!r} "
                                                             "with at most one letter left out")
    for key in list(pairs.evidence):
        found = pairs.evidence[key]
        if "word order" in found and "stem" in found:
            del found["word order"]
        if "spelling" in found and "stem" in found:
            del found["spelling"]


def _wordnet_rules(pairs: _Pairs, kind: str, senses: dict[str, LabelSenses], threshold: float) -> None:
    """Lemma, synonym and (for objects) Wu-Palmer evidence from WordNet's answers."""
    usable = {label: _usable_senses(found, kind) for label, found in senses.items()}
    lemmas = defaultdict(list)
    synsets = defaultdict(list)
    for label, found in senses.items():
        lemmas[found.lemma].append(label)
        for sense in usable[label]:
            synsets[sense.name, sense.lexname].append(label)
    pairs.add_groups(lemmas, "lemma", lambda key, a, b: f"both lemmatise to {key!r} (WordNet)")
    rule = "synonym" if kind == OBJECT else "motion synonym"
    pairs.add_groups(synsets, rule, lambda key, a, b: f"synonyms in WordNet: {key[0]} ({key[1]})")
    if kind == OBJECT:
        _wu_palmer_rule(pairs, usable, threshold)
    for key, found in pairs.evidence.items():
        if "lemma" in found:
            found.pop(rule, None)
            found.pop("spelling", None)
        spelling = found.get("spelling")
        if spelling is not None and all(senses[label].senses for label in key):
            found["spelling"] = Evidence("spelling", _SCORES["known spelling"],
                                         f"{spelling.detail}, but WordNet knows both words")


def _usable_senses(found: LabelSenses, kind: str) -> tuple[Sense, ...]:
    """The senses evidence may use: of the kind's lexicographer files, the first one and the common ones."""
    allowed = [sense for sense in found.senses if sense.lexname in SENSE_LEXNAMES[kind]]
    return tuple(sense for position, sense in enumerate(allowed) if position == 0 or sense.count > 0)


def _wu_palmer_rule(pairs: _Pairs, senses: dict[str, tuple[Sense, ...]], threshold: float) -> None:
    """Pairs of senses with Wu-Palmer similarity >= ``threshold``, found through deep shared hypernyms.

    A hypernym ``c`` at ``distance`` from a sense can only give a value
    >= threshold when ``distance <= 2 depth(c) (1 - threshold) / threshold``;
    senses are grouped under such hypernyms and only pairs within a group
    are measured.
    """
    groups = defaultdict(list)
    for label, found in senses.items():
        for sense in found:
            for name, (distance, depth) in sense.hypernyms.items():
                if distance <= 2 * depth * (1 - threshold) / threshold:
                    groups[sense.lexname, name].append((label, sense))
    best: dict[frozenset, tuple[float, str]] = {}
    for members in groups.values():
        for (first, sense_1), (second, sense_2) in combinations(members, 2):
            if first == second or sense_1.name == sense_2.name:
                continue
            value, subsumer = wu_palmer(sense_1.hypernyms, sense_2.hypernyms)
            key = frozenset((first, second))
            if value >= threshold and value > best.get(key, (0.0,))[0]:
                names = sorted(((first, sense_1.name), (second, sense_2.name)))
                best[key] = (value, f"Wu-Palmer {value:.2f} between {names[0][1]} and {names[1][1]} "
                                    f"(common hypernym {subsumer}, {sense_1.lexname})")
    for key, (value, detail) in best.items():
        first, second = sorted(key)
        pairs.add(first, second, Evidence("wu-palmer", round(0.5 + 0.3 * (value - threshold) / (1 - threshold), 3),
                                          detail))


def _rank(label: str, count: int, senses: LabelSenses | None) -> tuple:
    """Sort key of the canonical label of a pair: smaller is more canonical."""
    base_form = senses is not None and senses.lemma == label
    return (-count, not base_form, len(label), label)


def _proposals(kind: str, pairs: _Pairs, counts: Counter, senses: dict[str, LabelSenses],
               min_score: float) -> list[Proposal]:
    proposals = []
    for key, found in pairs.evidence.items():
        if not found:
            continue
        canonical, alias = sorted(key, key=lambda label: _rank(label, counts[label], senses.get(label)))
        evidence = tuple(sorted(found.values(), key=lambda item: -item.score))
        score = evidence[0].score
        if score >= min_score:
            proposals.append(Proposal(kind, alias, canonical, score, evidence, counts[alias], counts[canonical]))
    return proposals


def find_duplicates(index: LabelIndex, wordnet: WordNet | None = None, *, kinds: Iterable[str] = (OBJECT, MOTION),
                    min_score: float = 0.5, wup_threshold: float = 0.93,
                    progress_bar: bool | None = None) -> DuplicateReport:
    """Propose duplicate labels among the object and motion labels of ``index``.

    Parameters
    ----------
    index : LabelIndex
        The labels and their counts (:func:`~foonql.normalize.build_label_index`).
    wordnet : WordNet, optional
        WordNet lookups (:func:`~foonql.normalize.open_wordnet`); without
        it, or when it is not available, only the stem, spelling and
        word-order rules run.
    kinds : iterable of str
        Which labels to compare: ``object``, ``motion`` or both.
    min_score : float
        Leave out proposals scoring less.
    wup_threshold : float
        The least Wu-Palmer similarity that counts as evidence (0 < t < 1).

    Returns
    -------
    DuplicateReport
        Proposals sorted by score (best first), then kind and alias.
    """
    if not 0 < wup_threshold < 1:
        raise ValueError(f"Expected a Wu-Palmer threshold between 0 and 1, got {wup_threshold!r}.")
    kinds = tuple(kinds)
    if not set(kinds) <= set(SENSE_LEXNAMES):
        raise ValueError(f"Expected kinds among {', '.join(SENSE_LEXNAMES)}, got {', '.join(kinds)}.")
    use_wordnet = wordnet is not None and wordnet.available
    proposals = []
    for kind in kinds:
        counts = index.counts[kind]
        labels = sorted(index.ids[kind])
        pairs = _Pairs()
        _text_rules(pairs, labels)
        senses: dict[str, LabelSenses] = {}
        if use_wordnet:
            senses = wordnet.lookup_all(labels, NOUN if kind == OBJECT else VERB, progress_bar=progress_bar)
            _wordnet_rules(pairs, kind, senses, wup_threshold)
        proposals.extend(_proposals(kind, pairs, counts, senses, min_score))
    if use_wordnet:
        wordnet.save()
        note = f"WordNet {wordnet.version} was used ({wordnet.corpus})"
    else:
        reason = wordnet.reason if wordnet is not None else "no WordNet given"
        note = f"WordNet was not used: {reason}; only the stem, spelling and word-order rules ran"
    proposals.sort(key=lambda item: (-item.score, item.kind, item.alias, item.canonical))
    return DuplicateReport(tuple(proposals), use_wordnet, note,
                           {kind: len(index.ids[kind]) for kind in kinds})


def generate_proposals(report: DuplicateReport, *, min_active: float = 0.8) -> Iterator[str]:
    """Yield the lines of an alias file that proposes ``report``'s merges, for the user to edit.

    Each proposal is a comment with its score, counts and evidence, then
    its alias line. A line is written commented out (``# object ...``) when
    it scores under ``min_active``, or when a better proposal already gives
    its alias a canonical label (an alias has one). Nothing is applied until
    the file is passed to ``foonql normalize --aliases``.
    """
    yield "# Proposed aliases from foonql duplicates, best first: kind<TAB>alias<TAB>canonical."
    yield f"# {report.wordnet_note}."
    yield "# Review each line: delete the merges you do not want, uncomment (remove '# ') those you do,"
    yield "# then run: foonql normalize SRC... -o DIR --aliases THIS_FILE. Nothing is merged before that."
    yield f"# Lines scoring under {min_active} are commented out."
    given: set[tuple[str, str]] = set()
    for proposal in report.proposals:
        yield ""
        yield (f"# {proposal.score:.2f}  {proposal.alias} ({proposal.alias_count}) -> "
               f"{proposal.canonical} ({proposal.canonical_count})")
        for evidence in proposal.evidence:
            yield f"#   {evidence.rule} {evidence.score:.2f}: {evidence.detail}"
        line = alias_line(proposal.kind, proposal.alias, proposal.canonical)
        if (proposal.kind, proposal.alias) in given:
            yield f"#   (a better proposal above already gives {proposal.alias!r} a canonical label)"
            yield f"# {line}"
        elif proposal.score < min_active:
            yield f"# {line}"
        else:
            given.add((proposal.kind, proposal.alias))
            yield line
