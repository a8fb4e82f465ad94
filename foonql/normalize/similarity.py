"""Object-to-object similarity from WordNet: one chosen sense per label, Wu-Palmer and path measures.

Each object label stands for one WordNet noun sense, chosen as the
duplicate detector chooses its evidence (:data:`SENSE_LEXNAMES`): the first
sense of the label in a food or artefact lexicographer file, else the first
in a plant, substance or animal file (``onion`` is the food onion.n.03, not
the plant onion.n.01; ``glass`` the container glass.n.02, not the material).
A label WordNet does not know stands for its head: the label without its
first words, as short as needed (``chopped onion`` -> ``onion``). The
choice is recorded in a **senses file** the user may edit, like the alias
file (:mod:`foonql.normalize.aliases`), whose lines win over the automatic
choice, for a label and for the labels it is the head of; one label a line,
two fields separated by a tab::

    # label         synset
    onion           onion.n.03
    soup ladle      ladle.n.01
    chopped onion   -

``-`` says the label has no sense: it is similar to nothing but itself.
foonql ships one (``ontology/senses.tsv``: the FOON-111 labels whose first
food or artefact sense is not the kitchen's, ``plate`` the dish, not home
plate), used unless ``--senses FILE`` names another; ``foonql senses``
writes a whole file for a knowledge base, with each choice and its
alternatives, to edit.

Similarity of two labels is that of their senses: Wu-Palmer (the default,
as the reference tools' ``FOON_generalization.py`` measures it) or path
similarity, ``1 / (1 + the fewest hypernym links between them)``. Both are
computed from the hypernyms kept in the WordNet lookup memo
(:mod:`foonql.normalize.wordnet`), so a warm run never loads nltk's reader,
and scores are kept per pair. Equal labels score 1; a label without a sense
scores 0 with any other.

No word-vector measure is offered: the reference's spaCy vectors
(``en_vectors_web_lg``, ``en_core_web_md/lg``) are not on PyPI (only
unofficial mirrors of the small pipeline, which has no static vectors), and
ConceptNet (its API, ``conceptnet-lite``, Numberbatch) and ``pymagnitude``
fetch their data from the network at run time (docs/expansion.md).

References
----------
.. [1] Z. Wu and M. Palmer, "Verb semantics and lexical selection", ACL 1994.
.. [2] D. Paulius, A. B. Jelodar and Y. Sun, "Functional Object-Oriented
   Network: Construction & Expansion", ICRA 2018 (FOON-EXP, section III).
"""

from __future__ import annotations

import os
from collections.abc import Iterable, Iterator
from dataclasses import dataclass, field

from foonql.data import ONTOLOGY, data_path
from foonql.errors import FoonValueError
from foonql.model import normalize_label
from foonql.normalize._tsv import TsvText, as_text, read_tsv_text, tsv_line
from foonql.normalize.duplicates import SENSE_LEXNAMES, wu_palmer
from foonql.normalize.index import OBJECT
from foonql.normalize.wordnet import NOUN, Sense, WordNet, open_wordnet

__all__ = [
    "MEASURES",
    "NO_SENSE",
    "PREFERRED_LEXNAMES",
    "ChosenSense",
    "SenseFile",
    "Similarity",
    "parse_senses",
    "read_senses",
    "packaged_senses",
    "sense_line",
    "path_similarity",
    "default_similarity",
    "chosen_synset",
    "similarity",
]

MEASURES = ("wup", "path")
NO_SENSE = "-"
#: Lexicographer files tried first when choosing a label's sense; the rest of
#: :data:`SENSE_LEXNAMES` (plant, substance, animal) only when these give none.
PREFERRED_LEXNAMES = ("noun.food", "noun.artifact")


@dataclass(frozen=True, slots=True)
class ChosenSense:
    """The sense a label stands for: ``sense`` (None: no sense), the word looked up, and why.

    ``origin`` is ``"wordnet"`` (the label's own first food or artefact
    sense), ``"head"`` (that of ``word``, the label's head), ``"file"`` (the
    senses file) or ``"none"``.
    """

    label: str
    sense: Sense | None
    word: str
    origin: str

    @property
    def synset(self) -> str | None:
        """The synset's name (``spoon.n.01``), or None."""
        return None if self.sense is None else self.sense.name


@dataclass(frozen=True, slots=True)
class SenseFile:
    """The senses a user chose: label -> synset name (or :data:`NO_SENSE`), with the line of each."""

    choices: dict[str, str] = field(default_factory=dict)
    lines: dict[str, int] = field(default_factory=dict)
    source: str = "<string>"

    def __len__(self) -> int:
        return len(self.choices)


def sense_line(label: str, synset: str | None) -> str:
    """The line of the senses file that makes ``label`` stand for ``synset`` (None: no sense)."""
    return tsv_line((label, synset or NO_SENSE))


def _synset_name_ok(name: str) -> bool:
    word, _, rest = name.rpartition(".n.")
    return bool(word) and rest.isdigit()


def parse_senses(lines: str | Iterable[str], source: str = "<string>") -> SenseFile:
    """Parse the text of a senses file.

    Raises
    ------
    FoonFormatError
        At the first bad line: not two fields, an empty label, a synset that
        is not a noun synset's name (``word.n.NN``) nor ``-``, or a label
        given two senses.
    """
    tsv = TsvText(as_text(lines), source)
    choices: dict[str, str] = {}
    where: dict[str, int] = {}
    for lineno, fields in tsv.rows():
        if len(fields) != 2:
            raise tsv.error(lineno, min(len(fields), 2), "expected 2 fields separated by tabs "
                            f"(label, synset), found {len(fields)}")
        label, synset = normalize_label(fields[0]), fields[1].casefold()
        if not label:
            raise tsv.error(lineno, 0, "expected a label, found an empty field")
        if synset != NO_SENSE and not _synset_name_ok(synset):
            raise tsv.error(lineno, 1, f"expected a noun synset such as `spoon.n.01` or `{NO_SENSE}`, "
                                       f"found {fields[1]!r}")
        if label in choices and choices[label] != synset:
            raise tsv.error(lineno, 1, f"the label {label!r} already stands for {choices[label]!r} "
                                       f"(line {where[label]}), found {synset!r}")
        choices[label] = synset
        where.setdefault(label, lineno)
    return SenseFile(choices, where, source)


def read_senses(path: str | os.PathLike) -> SenseFile:
    """Read the senses file at ``path``."""
    tsv = read_tsv_text(path)
    return parse_senses(tsv.text, tsv.source)


def packaged_senses() -> SenseFile:
    """The senses file foonql ships (``ontology/senses.tsv``), the default choices for kitchen labels."""
    return read_senses(data_path(ONTOLOGY, "senses.tsv"))


def path_similarity(first: dict[str, tuple[int, int]], second: dict[str, tuple[int, int]]) -> float:
    """``1 / (1 + d)``, ``d`` the fewest hypernym links joining two senses through a common hypernym.

    The senses are given by their hypernyms as :class:`Sense` holds them;
    0 when they share none (nltk's ``path_similarity`` for nouns).

    >>> path_similarity({"a": (1, 3), "b": (0, 4)}, {"a": (0, 3)})
    0.5
    """
    common = first.keys() & second.keys()
    if not common:
        return 0.0
    return 1.0 / (1 + min(first[name][0] + second[name][0] for name in common))


def _pick(senses: tuple[Sense, ...]) -> Sense | None:
    """The first sense in a preferred lexicographer file, else the first in another allowed one."""
    for group in (PREFERRED_LEXNAMES, SENSE_LEXNAMES[OBJECT]):
        for sense in senses:
            if sense.lexname in group:
                return sense
    return None


class Similarity:
    """Similarity of object labels over one chosen WordNet sense each; chosen senses and scores cached.

    Parameters
    ----------
    wordnet : WordNet
        The lookups (:func:`~foonql.normalize.open_wordnet`); when it is not
        available every label has no sense and :attr:`available` is False.
    senses : SenseFile, optional
        The user's choices, which win over the automatic ones.
    """

    def __init__(self, wordnet: WordNet, senses: SenseFile | None = None):
        self.wordnet = wordnet
        self.senses = senses or SenseFile()
        self._chosen: dict[str, ChosenSense] = {}
        self._scores: dict[tuple[str, str, str], float] = {}

    @property
    def available(self) -> bool:
        return self.wordnet.available

    @property
    def reason(self) -> str | None:
        """Why WordNet is not available (None when it is)."""
        return self.wordnet.reason

    def chosen(self, label: str) -> ChosenSense:
        """The sense ``label`` stands for, and where the choice came from.

        Raises
        ------
        FoonValueError
            When the senses file names a synset WordNet does not have.
        """
        label = normalize_label(label)
        found = self._chosen.get(label)
        if found is None:
            found = self._chosen[label] = self._choose(label)
        return found

    def _choose(self, label: str) -> ChosenSense:
        if not self.available:
            return ChosenSense(label, None, label, "none")
        words = label.split()
        for start in range(len(words)):
            word = " ".join(words[start:])
            written = self.senses.choices.get(word)
            if written is not None:
                sense = None if written == NO_SENSE else self._named_sense(written, word)
                return ChosenSense(label, sense, word, "file")
            found = self.wordnet.lookup(word, NOUN)
            if found is not None and found.senses:
                sense = _pick(found.senses)
                return ChosenSense(label, sense, word, "none" if sense is None else
                                   "wordnet" if start == 0 else "head")
        return ChosenSense(label, None, label, "none")

    def _named_sense(self, name: str, label: str) -> Sense:
        """The sense named ``name`` (``word.n.NN``), found among the senses of its own word."""
        word = name.rpartition(".n.")[0].replace("_", " ")
        found = self.wordnet.lookup(word, NOUN)
        for sense in () if found is None else found.senses:
            if sense.name == name:
                return sense
        line = self.senses.lines.get(label)
        where = f"{self.senses.source}:{line}: " if line else ""
        raise FoonValueError(f"{where}WordNet has no noun synset {name!r} (for the label {label!r}); "
                             f"`foonql senses` lists the senses of each label")

    def synset(self, label: str) -> str | None:
        """The name of the synset ``label`` stands for (``spoon.n.01``), or None."""
        return self.chosen(label).synset

    def similarity(self, first: str, second: str, measure: str = "wup") -> float:
        """How similar two labels are, in [0, 1]: 1 for equal labels, 0 when either has no sense."""
        if measure not in MEASURES:
            raise FoonValueError(f"unknown similarity measure {measure!r}; expected one of {', '.join(MEASURES)}")
        first, second = normalize_label(first), normalize_label(second)
        if first == second:
            return 1.0
        key = (min(first, second), max(first, second), measure)
        score = self._scores.get(key)
        if score is None:
            score = self._scores[key] = self._score(first, second, measure)
        return score

    def _score(self, first: str, second: str, measure: str) -> float:
        one, two = self.chosen(first).sense, self.chosen(second).sense
        if one is None or two is None:
            return 0.0
        if one.name == two.name:
            return 1.0
        if measure == "path":
            return path_similarity(one.hypernyms, two.hypernyms)
        return wu_palmer(one.hypernyms, two.hypernyms)[0]

    def similar(self, label: str, candidates: Iterable[str], threshold: float,
                measure: str = "wup") -> list[tuple[str, float]]:
        """The candidates other than ``label`` scoring at least ``threshold``, best first (ties by label)."""
        label = normalize_label(label)
        found = [(other, self.similarity(label, other, measure)) for other in candidates if other != label]
        return sorted(((other, score) for other, score in found if score >= threshold),
                      key=lambda pair: (-pair[1], pair[0]))

    def similar_pairs(self, labels: Iterable[str], threshold: float,
                      measure: str = "wup") -> dict[str, list[tuple[str, float]]]:
        """Every label of ``labels`` with the others scoring at least ``threshold``, best first."""
        labels = sorted({normalize_label(label) for label in labels})
        with_sense = [label for label in labels if self.chosen(label).sense is not None]
        found: dict[str, list[tuple[str, float]]] = {label: [] for label in labels}
        for position, first in enumerate(with_sense):
            for second in with_sense[position + 1:]:
                score = self.similarity(first, second, measure)
                if score >= threshold:
                    found[first].append((second, score))
                    found[second].append((first, score))
        for pairs in found.values():
            pairs.sort(key=lambda pair: (-pair[1], pair[0]))
        return found

    def save(self) -> None:
        """Keep the WordNet lookups made (the memo on disk), so the next run needs no reader."""
        self.wordnet.save()

    def generate_senses(self, labels: Iterable[str]) -> Iterator[str]:
        """Yield the lines of a senses file recording the sense of each label, for the user to edit.

        Each line is preceded by a comment naming where the choice came
        from and the other senses the user may pick instead.
        """
        yield "# Senses of object labels for foonql similarity: label<TAB>synset (- for none)."
        yield f"# Chosen as in docs/expansion.md: the first {' or '.join(PREFERRED_LEXNAMES)} sense, " \
              "else the first plant, substance or animal sense; an unknown label takes its head's."
        yield "# Edit the synset of a line to change what a label means; pass the file with --senses FILE."
        for label in sorted({normalize_label(label) for label in labels}):
            chosen = self.chosen(label)
            found = self.wordnet.lookup(chosen.word, NOUN) if self.available else None
            others = [sense.name for sense in (found.senses if found else ()) if sense.name != chosen.synset
                      and sense.lexname in SENSE_LEXNAMES[OBJECT]]
            why = {"wordnet": "", "head": f" from its head {chosen.word!r}", "file": " from the senses file",
                   "none": " (WordNet has no food or artefact sense)"}[chosen.origin]
            lexname = f" ({chosen.sense.lexname})" if chosen.sense else ""
            comment = f"# {label}: {chosen.synset or NO_SENSE}{lexname}{why}"
            if others:
                comment += f"; others: {', '.join(others)}"
            yield comment
            yield sense_line(label, chosen.synset)


_DEFAULT: list[Similarity] = []


def default_similarity() -> Similarity:
    """The process's shared :class:`Similarity`: WordNet from the cache and the packaged senses file."""
    if not _DEFAULT:
        _DEFAULT.append(Similarity(open_wordnet(), packaged_senses()))
    return _DEFAULT[0]


def chosen_synset(label: str) -> str | None:
    """The name of the synset ``label`` stands for (``spoon.n.01``) by the default choice, or None."""
    return default_similarity().synset(label)


def similarity(first: str, second: str, measure: str = "wup") -> float:
    """How similar two object labels are (Wu-Palmer by default), by the default sense choice."""
    return default_similarity().similarity(first, second, measure)
